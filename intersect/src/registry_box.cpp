// The box rows of the registry (explicit float and double instantiations).
#include "isect/box_slab.hpp"
#include "isect/box_slab_naive.hpp"
#include "isect/box_slab_rcp.hpp"
#include "isect/box_slab_robust.hpp"
#include "isect/box_slab_robust_accurate.hpp"
#include "isect/registry.hpp"

namespace isect {
namespace {
using namespace box;
constexpr unsigned kBase = kExactShape | kNoNaN;
const BoxMethod kBox[] = {
    {{Primitive::box, "slab_naive",
      "plain slab loop with 1/d and no parallel-ray handling (0*inf = NaN on a face plane)", kBase},
     &slab_naive<float>, &slab_naive<double>},
    {{Primitive::box, "slab", "slab test with exact parallel-ray branch (d_i == 0) and division", kBase},
     &slab<float>, &slab<double>},
    {{Primitive::box, "slab_robust",
      "conservative slab test (Ize 2013, Williams 2005): wide slab t, far t widened by 1+2gamma(3)",
      kBase | kConservative},
     &slab_robust<float>, &slab_robust<double>},
    {{Primitive::box, "slab_robust_accurate",
      "conservative slab test in double (float input), widened by 4 eps of the wider type, exit rounded up",
      kBase | kConservative | kCertifiedT},
     &slab_robust_accurate<float>, &slab_robust_accurate<double>},
    // The BVH node tests (isect/bvh_node.hpp runs them on 4 or 8 children at a time).
    {{Primitive::box, "slab_robust_rcp",
      "BVH node test: slab_robust with per-ray reciprocals in the wider type, interval widened by 8 u",
      kBase | kConservative},
     &slab_robust_rcp<float>, &slab_robust_rcp<double>},
    {{Primitive::box, "slab_robust_rcp_folded",
      "BVH node test: slab_robust_rcp with the widening folded into the reciprocals (tmin >= 0)",
      kBase | kConservative},
     &slab_robust_rcp_folded<float>, &slab_robust_rcp_folded<double>},
    {{Primitive::box, "slab_robust_rcp_narrow",
      "BVH node test: the folded form in the input precision, in its no-overflow range",
      kBase | kConservative},
     &slab_robust_rcp_narrow<float>, &slab_robust_rcp_narrow<double>},
};
}  // namespace
MethodList<BoxMethod> box_methods() { return {kBox, sizeof kBox / sizeof kBox[0]}; }
}  // namespace isect
