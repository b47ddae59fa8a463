// The lanes twins (lane_twins.hpp). Built with the tracer's AVX2 flags when ISECT_AVX2 is on (the
// SIMD layer's portable backend otherwise), as the kernels' other callers are.
#include "lane_twins.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <type_traits>

#include "isect/batch8.hpp"
#include "isect/batch8_accurate.hpp"
#include "isect/batch8_double.hpp"
#include "isect/batch8_patch.hpp"

namespace isect::fuzz {
namespace {

template <class Hits, class T> void answers(const Hits& h, int n, unsigned& hits, T* t) {
  hits = h.mask & ((1u << n) - 1u);
  for (int i = 0; i < n; ++i) t[i] = h.t[i];
}

template <class Shape> using Shapes8Of =
    std::conditional_t<std::is_same_v<Shape, Triangle<float>>, batch8::Triangles8,
    std::conditional_t<std::is_same_v<Shape, Box<float>>, batch8::Boxes8,
    std::conditional_t<std::is_same_v<Shape, Sphere<float>>, batch8::Spheres8, batch8::Patches8>>>;
// The pairs of p as batch8's objects, made in p.packed by the first twin that reads them (the same
// layout: a copy of the bytes, no per-lane work).
template <class Shape> struct Packed {
  batch8::Rays8 r;
  Shapes8Of<Shape> s;
};
template <class Shape> const Packed<Shape>& packed(const Pairs8<Shape>& p) {
  static_assert(sizeof(Packed<Shape>) == sizeof p.packed && alignof(Packed<Shape>) <= 32, "batch8's layout");
  static_assert(std::is_trivially_copyable_v<Packed<Shape>> && std::is_trivially_destructible_v<Packed<Shape>>);
  if (!p.has_packed) {
    Packed<Shape>* q = new (p.packed) Packed<Shape>;
    std::memcpy(&q->r, p.ray, sizeof q->r);
    std::memcpy(&q->s, p.shape, sizeof q->s);
    p.has_packed = true;
  }
  return *std::launder(reinterpret_cast<const Packed<Shape>*>(p.packed));
}
// A LanesFn (T = float) or LanesFn64 (T = double) calling the kernel `K` (K(r, s, p): a Rays8
// overload, or one of the wrappers below).
#define ISECT_LANES(Shape, T, K)                                   \
  [](const Pairs8<Shape>& p, int n, unsigned& hits, T* t) {       \
    const Packed<Shape>& q = packed(p);                            \
    answers(K(q.r, q.s, p), n, hits, t);                           \
  }
// A kernel of (Rays8, shapes) as one of (Rays8, shapes, pairs).
#define ISECT_RS(K) [](const batch8::Rays8& r, const auto& s, const auto&) { return K(r, s); }
// The pairs' plane t (computed once, for the rows that read it), and the rows that read it.
batch8::PlaneT8 plane_of(const batch8::Rays8& r, const batch8::Triangles8& s, const Pairs8<Triangle<float>>& p) {
  batch8::PlaneT8 q;
  static_assert(sizeof q.x == sizeof p.plane, "eight lanes");
  if (p.has_plane) {
    std::memcpy(q.x, p.plane, sizeof q.x);
  } else {
    q = batch8::triangle::plane_t_dw(r, s);
    std::memcpy(p.plane, q.x, sizeof q.x);
    p.has_plane = true;
  }
  return q;
}
batch8::TriangleHits8 sf_acc_f(const batch8::Rays8& r, const batch8::Triangles8& s, const Pairs8<Triangle<float>>& p) {
  return batch8::triangle::segura_feito_accurate(r, s, plane_of(r, s, p));
}
batch8::TriangleHits8 wt_acc_f(const batch8::Rays8& r, const batch8::Triangles8& s, const Pairs8<Triangle<float>>& p) {
  return batch8::triangle::watertight_accurate(r, s, plane_of(r, s, p));
}
batch8::TriangleHitsD8 sf_acc_d(const batch8::Rays8& r, const batch8::Triangles8& s, const Pairs8<Triangle<float>>& p) {
  return batch8::triangle::segura_feito_accurate_d(r, s, plane_of(r, s, p));
}
batch8::TriangleHitsD8 wt_acc_d(const batch8::Rays8& r, const batch8::Triangles8& s, const Pairs8<Triangle<float>>& p) {
  return batch8::triangle::watertight_accurate_d(r, s, plane_of(r, s, p));
}
}  // namespace

LanesFn<Triangle<float>> triangle_lanes_f32(std::string_view name) {
  using S = Triangle<float>;
  if (name == "badouel") return ISECT_LANES(S, float, ISECT_RS(batch8::triangle::badouel));
  if (name == "moller_trumbore") return ISECT_LANES(S, float, ISECT_RS(batch8::triangle::moller_trumbore));
  if (name == "moller_trumbore_fma") return ISECT_LANES(S, float, ISECT_RS(batch8::triangle::moller_trumbore_fma));
  if (name == "segura_feito") return ISECT_LANES(S, float, ISECT_RS(batch8::triangle::segura_feito));
  if (name == "segura_feito_accurate") return ISECT_LANES(S, float, sf_acc_f);
  if (name == "watertight") return ISECT_LANES(S, float, ISECT_RS(batch8::triangle::watertight));
  if (name == "watertight_accurate") return ISECT_LANES(S, float, wt_acc_f);
  return nullptr;
}
LanesFn64<Triangle<float>> triangle_lanes_f64(std::string_view name) {
  using S = Triangle<float>;
  if (name == "badouel") return ISECT_LANES(S, double, ISECT_RS(batch8::triangle::badouel_d));
  if (name == "moller_trumbore") return ISECT_LANES(S, double, ISECT_RS(batch8::triangle::moller_trumbore_d));
  if (name == "moller_trumbore_fma") return ISECT_LANES(S, double, ISECT_RS(batch8::triangle::moller_trumbore_fma_d));
  if (name == "segura_feito") return ISECT_LANES(S, double, ISECT_RS(batch8::triangle::segura_feito_d));
  if (name == "segura_feito_accurate") return ISECT_LANES(S, double, sf_acc_d);
  if (name == "watertight") return ISECT_LANES(S, double, ISECT_RS(batch8::triangle::watertight_d));
  if (name == "watertight_accurate") return ISECT_LANES(S, double, wt_acc_d);
  return nullptr;
}
LanesFn<Box<float>> box_lanes_f32(std::string_view name) {
  using S = Box<float>;
  if (name == "slab_robust") return ISECT_LANES(S, float, ISECT_RS(batch8::box::slab_robust));
  if (name == "slab_robust_accurate") return ISECT_LANES(S, float, ISECT_RS(batch8::box::slab_robust_accurate));
  return nullptr;
}
LanesFn<Sphere<float>> sphere_lanes_f32(std::string_view name) {
  using S = Sphere<float>;
  if (name == "stable") return ISECT_LANES(S, float, ISECT_RS(batch8::sphere::stable));
  if (name == "stable_accurate") return ISECT_LANES(S, float, ISECT_RS(batch8::sphere::stable_accurate));
  return nullptr;
}
LanesFn<Patch<float>> patch_lanes_f32(std::string_view name) {
  using S = Patch<float>;
  if (name == "bilinear") return ISECT_LANES(S, float, ISECT_RS(batch8::patch::bilinear));
  if (name == "reshetov") return ISECT_LANES(S, float, ISECT_RS(batch8::patch::reshetov));
  if (name == "two_triangles") return ISECT_LANES(S, float, ISECT_RS(batch8::patch::two_triangles));
  if (name == "nearest") return ISECT_LANES(S, float, ISECT_RS(batch8::patch::nearest));
  return nullptr;
}
LanesFn64<Patch<float>> patch_lanes_f64(std::string_view name) {
  using S = Patch<float>;
  if (name == "bilinear") return ISECT_LANES(S, double, ISECT_RS(batch8::patch::bilinear_d));
  if (name == "reshetov") return ISECT_LANES(S, double, ISECT_RS(batch8::patch::reshetov_d));
  if (name == "two_triangles") return ISECT_LANES(S, double, ISECT_RS(batch8::patch::two_triangles_d));
  if (name == "nearest") return ISECT_LANES(S, double, ISECT_RS(batch8::patch::nearest_d));
  return nullptr;
}

#undef ISECT_LANES
#undef ISECT_RS

}  // namespace isect::fuzz
