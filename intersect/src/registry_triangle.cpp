// The triangle rows of the registry (explicit float and double instantiations), in name order.
#include "fma_clones.hpp"
#include "isect/registry.hpp"
#include "isect/triangle_badouel.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "isect/triangle_moller_trumbore_fma.hpp"
#include "isect/triangle_segura_feito.hpp"
#include "isect/triangle_segura_feito_accurate.hpp"
#include "isect/triangle_watertight.hpp"
#include "isect/triangle_watertight_accurate.hpp"

namespace isect {
namespace {
using namespace triangle;
constexpr unsigned kBase = kExactShape | kNoNaN;

// moller_trumbore_fma calls std::fma 14 times, the accurate rungs in their double-word
// recomputation: compiled for FMA hardware and for any x86-64 (fma_clones.hpp).
ISECT_FMA_CLONES TriangleHit<float> mt_fma_f32(const Ray<float>& r, const Triangle<float>& t) {
  return moller_trumbore_fma<float>(r, t);
}
ISECT_FMA_CLONES TriangleHit<double> mt_fma_f64(const Ray<double>& r, const Triangle<double>& t) {
  return moller_trumbore_fma<double>(r, t);
}
ISECT_FMA_CLONES TriangleHit<float> sf_acc_f32(const Ray<float>& r, const Triangle<float>& t) {
  return segura_feito_accurate<float>(r, t);
}
ISECT_FMA_CLONES TriangleHit<double> sf_acc_f64(const Ray<double>& r, const Triangle<double>& t) {
  return segura_feito_accurate<double>(r, t);
}
ISECT_FMA_CLONES TriangleHit<float> wt_acc_f32(const Ray<float>& r, const Triangle<float>& t) {
  return watertight_accurate<float>(r, t);
}
ISECT_FMA_CLONES TriangleHit<double> wt_acc_f64(const Ray<double>& r, const Triangle<double>& t) {
  return watertight_accurate<double>(r, t);
}
const TriangleMethod kTriangle[] = {
    {{Primitive::triangle, "badouel",
      "plane hit, then 2D barycentrics on the normal's dominant coordinate plane (Badouel 1990)", kBase},
     &badouel<float>, &badouel<double>},
    {{Primitive::triangle, "moller_trumbore", "Cramer's rule on the edge vectors (Moller & Trumbore 1997)", kBase},
     &moller_trumbore<float>, &moller_trumbore<double>},
    {{Primitive::triangle, "moller_trumbore_fma",
      "moller_trumbore with fused multiply-adds in every cross and dot product (std::fma)", kBase},
     &mt_fma_f32, &mt_fma_f64},
    {{Primitive::triangle, "segura_feito",
      "signs of the signed volumes of ray and edges, t only after a hit (Segura & Feito 2001)", kBase},
     &segura_feito<float>, &segura_feito<double>},
    {{Primitive::triangle, "segura_feito_accurate",
      "segura_feito on float input computed in double, t certified within 1 ULP or recomputed in double-word",
      kBase | kCertifiedT},
     &sf_acc_f32, &sf_acc_f64},
    {{Primitive::triangle, "watertight",
      "shear to ray space, 2D edge functions with exact fallback at 0 (Woop, Benthin & Wald 2013)",
      kBase | kWatertight},
     &watertight<float>, &watertight<double>},
    {{Primitive::triangle, "watertight_accurate",
      "watertight on float input computed in double, t certified within 1 ULP or recomputed in double-word",
      kBase | kWatertight | kCertifiedT},
     &wt_acc_f32, &wt_acc_f64},
};
}  // namespace
MethodList<TriangleMethod> triangle_methods() { return {kTriangle, sizeof kTriangle / sizeof kTriangle[0]}; }
}  // namespace isect
