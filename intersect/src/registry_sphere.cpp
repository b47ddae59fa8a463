// The sphere rows of the registry (explicit float and double instantiations).
#include "fma_clones.hpp"
#include "isect/registry.hpp"
#include "isect/sphere_algebraic.hpp"
#include "isect/sphere_geometric.hpp"
#include "isect/sphere_stable.hpp"
#include "isect/sphere_stable_accurate.hpp"

namespace isect {
namespace {
using namespace sphere;
constexpr unsigned kBase = kExactShape | kNoNaN;
ISECT_FMA_CLONES SphereHit<float> st_acc_f32(const Ray<float>& r, const Sphere<float>& s) { return stable_accurate<float>(r, s); }
ISECT_FMA_CLONES SphereHit<double> st_acc_f64(const Ray<double>& r, const Sphere<double>& s) { return stable_accurate<double>(r, s); }
const SphereMethod kSphere[] = {
    {{Primitive::sphere, "geometric", "m = c-o, b = m.d, early reject when outside and b <= 0, then the discriminant",
      kBase},
     &geometric<float>, &geometric<double>},
    {{Primitive::sphere, "algebraic", "textbook quadratic (-b +- sqrt(b^2-4ac))/2a", kBase},
     &algebraic<float>, &algebraic<double>},
    {{Primitive::sphere, "stable",
      "Hearn-Baker discriminant and the stable root pair (Ray Tracing Gems ch. 7)", kBase},
     &stable<float>, &stable<double>},
    {{Primitive::sphere, "stable_accurate",
      "stable on float input computed in double, each root certified within 1 ULP or recomputed in double-word",
      kBase | kCertifiedT},
     &st_acc_f32, &st_acc_f64},
};
}  // namespace
MethodList<SphereMethod> sphere_methods() { return {kSphere, sizeof kSphere / sizeof kSphere[0]}; }
}  // namespace isect
