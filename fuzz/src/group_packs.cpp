// The group packs (group_packs.hpp). Built with the tracer's AVX2 flags when ISECT_AVX2 is on (the
// SIMD layer's portable backend otherwise), as the kernels' other callers are.
#include "group_packs.hpp"

#include <algorithm>
#include <type_traits>

#include "isect/batch8.hpp"
#include "isect/batch8_accurate.hpp"
#include "isect/batch8_double.hpp"

namespace isect::fuzz {
namespace {

// Packs of eight; the unused lanes of the last one repeat its first triangle (answers dropped).
template <class Kernel>
void packs(const Triangle<float>* tri, int n, bool* hit, float* t, Kernel kernel) {
  for (int base = 0; base < n; base += batch8::kWidth) {
    const int m = std::min(batch8::kWidth, n - base);
    batch8::Triangles8 s;
    for (int i = 0; i < batch8::kWidth; ++i) batch8::set_lane(s, i, tri[base + (i < m ? i : 0)]);
    const batch8::TriangleHits8 h = kernel(s);
    for (int i = 0; i < m; ++i) {
      hit[base + i] = ((h.mask >> i) & 1u) != 0;
      t[base + i] = h.t[i];
    }
  }
}

void moller_trumbore(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, float* t) {
  const batch8::OneRay r = batch8::one_ray(ray);
  packs(tri, n, hit, t, [&](const batch8::Triangles8& s) { return batch8::triangle::moller_trumbore(r, s); });
}
void moller_trumbore_fma(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, float* t) {
  const batch8::OneRay r = batch8::one_ray(ray);
  packs(tri, n, hit, t, [&](const batch8::Triangles8& s) { return batch8::triangle::moller_trumbore_fma(r, s); });
}
void watertight(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, float* t) {
  const batch8::WatertightOneRay r(ray);
  packs(tri, n, hit, t, [&](const batch8::Triangles8& s) { return batch8::triangle::watertight(r, s); });
}
void watertight_accurate(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, float* t) {
  const batch8::WatertightAccurateOneRay r(ray);
  packs(tri, n, hit, t, [&](const batch8::Triangles8& s) { return batch8::triangle::watertight_accurate(r, s); });
}

// n <= 8 pairs in one Rays8 pack; the unused lanes repeat the first pair (answers dropped).
template <class Shapes8, class Shape, class Kernel, class T>
void lanes(const Ray<float>* rays, const Shape* shapes, int n, bool* hit, T* t, Kernel kernel) {
  batch8::Rays8 r;
  Shapes8 s;
  for (int i = 0; i < batch8::kWidth; ++i) {
    batch8::set_lane(r, i, rays[i < n ? i : 0]);
    batch8::set_lane(s, i, shapes[i < n ? i : 0]);
  }
  const auto h = kernel(r, s);
  for (int i = 0; i < n; ++i) {
    hit[i] = ((h.mask >> i) & 1u) != 0;
    t[i] = h.t[i];
  }
}
template <class Shape> using Shapes8Of =
    std::conditional_t<std::is_same_v<Shape, Triangle<float>>, batch8::Triangles8,
    std::conditional_t<std::is_same_v<Shape, Box<float>>, batch8::Boxes8,
    std::conditional_t<std::is_same_v<Shape, Sphere<float>>, batch8::Spheres8, batch8::Patches8>>>;
// A LanesFn calling the kernel `K` (a Rays8 overload of batch8).
#define ISECT_LANES(Shape, K)                                                                          \
  [](const Ray<float>* rays, const Shape* shapes, int n, bool* hit, float* t) {                        \
    lanes<Shapes8Of<Shape>>(rays, shapes, n, hit, t,                                                   \
                            [](const batch8::Rays8& r, const Shapes8Of<Shape>& s) { return K(r, s); }); \
  }

}  // namespace

LanesFn<Triangle<float>> triangle_lanes_f32(std::string_view name) {
  using T = Triangle<float>;
  if (name == "moller_trumbore") return ISECT_LANES(T, batch8::triangle::moller_trumbore);
  if (name == "moller_trumbore_fma") return ISECT_LANES(T, batch8::triangle::moller_trumbore_fma);
  if (name == "watertight") return ISECT_LANES(T, batch8::triangle::watertight);
  if (name == "watertight_accurate") return ISECT_LANES(T, batch8::triangle::watertight_accurate);
  if (name == "segura_feito_accurate") return ISECT_LANES(T, batch8::triangle::segura_feito_accurate);
  if (name == "segura_feito") return ISECT_LANES(T, batch8::triangle::segura_feito);
  if (name == "badouel") return ISECT_LANES(T, batch8::triangle::badouel);
  return nullptr;
}
LanesFn64<Triangle<float>> triangle_lanes_f64(std::string_view name) {
  using T = Triangle<float>;
#define ISECT_LANES64(K)                                                                                    \
  [](const Ray<float>* rays, const T* shapes, int n, bool* hit, double* t) {                                 \
    lanes<batch8::Triangles8>(rays, shapes, n, hit, t,                                                       \
                              [](const batch8::Rays8& r, const batch8::Triangles8& s) { return K(r, s); }); \
  }
  if (name == "badouel") return ISECT_LANES64(batch8::triangle::badouel_d);
  if (name == "moller_trumbore") return ISECT_LANES64(batch8::triangle::moller_trumbore_d);
  if (name == "moller_trumbore_fma") return ISECT_LANES64(batch8::triangle::moller_trumbore_fma_d);
  if (name == "segura_feito") return ISECT_LANES64(batch8::triangle::segura_feito_d);
  if (name == "segura_feito_accurate") return ISECT_LANES64(batch8::triangle::segura_feito_accurate_d);
  if (name == "watertight") return ISECT_LANES64(batch8::triangle::watertight_d);
  if (name == "watertight_accurate") return ISECT_LANES64(batch8::triangle::watertight_accurate_d);
#undef ISECT_LANES64
  return nullptr;
}
LanesFn<Box<float>> box_lanes_f32(std::string_view name) {
  using T = Box<float>;
  if (name == "slab_robust") return ISECT_LANES(T, batch8::box::slab_robust);
  if (name == "slab_robust_accurate") return ISECT_LANES(T, batch8::box::slab_robust_accurate);
  return nullptr;
}
LanesFn<Sphere<float>> sphere_lanes_f32(std::string_view name) {
  using T = Sphere<float>;
  if (name == "stable") return ISECT_LANES(T, batch8::sphere::stable);
  if (name == "stable_accurate") return ISECT_LANES(T, batch8::sphere::stable_accurate);
  return nullptr;
}
LanesFn<Patch<float>> patch_lanes_f32(std::string_view name) {
  using T = Patch<float>;
  if (name == "bilinear") return ISECT_LANES(T, batch8::patch::bilinear);
  return nullptr;
}

// A group through an eight-ray kernel: the group's ray in every lane.
template <class Kernel, class T>
void packs_rays8(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, T* t, Kernel kernel) {
  batch8::Rays8 r;
  for (int i = 0; i < batch8::kWidth; ++i) batch8::set_lane(r, i, ray);
  for (int base = 0; base < n; base += batch8::kWidth) {
    const int m = std::min(batch8::kWidth, n - base);
    batch8::Triangles8 s;
    for (int i = 0; i < batch8::kWidth; ++i) batch8::set_lane(s, i, tri[base + (i < m ? i : 0)]);
    const auto h = kernel(r, s);
    for (int i = 0; i < m; ++i) {
      hit[base + i] = ((h.mask >> i) & 1u) != 0;
      t[base + i] = h.t[i];
    }
  }
}
#define ISECT_PACK_RAYS8(T, K)                                                                  \
  [](const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, T* t) {               \
    packs_rays8(ray, tri, n, hit, t,                                                            \
                [](const batch8::Rays8& r, const batch8::Triangles8& s) { return K(r, s); }); \
  }

TrianglePackFn triangle_pack_f32(std::string_view name) {
  if (name == "moller_trumbore") return &moller_trumbore;
  if (name == "moller_trumbore_fma") return &moller_trumbore_fma;
  if (name == "watertight") return &watertight;
  if (name == "watertight_accurate") return &watertight_accurate;
  if (name == "badouel") return ISECT_PACK_RAYS8(float, batch8::triangle::badouel);
  if (name == "segura_feito") return ISECT_PACK_RAYS8(float, batch8::triangle::segura_feito);
  if (name == "segura_feito_accurate") return ISECT_PACK_RAYS8(float, batch8::triangle::segura_feito_accurate);
  return nullptr;
}
TrianglePackFn64 triangle_pack_f64(std::string_view name) {
  if (name == "badouel") return ISECT_PACK_RAYS8(double, batch8::triangle::badouel_d);
  if (name == "moller_trumbore") return ISECT_PACK_RAYS8(double, batch8::triangle::moller_trumbore_d);
  if (name == "moller_trumbore_fma") return ISECT_PACK_RAYS8(double, batch8::triangle::moller_trumbore_fma_d);
  if (name == "segura_feito") return ISECT_PACK_RAYS8(double, batch8::triangle::segura_feito_d);
  if (name == "segura_feito_accurate") return ISECT_PACK_RAYS8(double, batch8::triangle::segura_feito_accurate_d);
  if (name == "watertight") return ISECT_PACK_RAYS8(double, batch8::triangle::watertight_d);
  if (name == "watertight_accurate") return ISECT_PACK_RAYS8(double, batch8::triangle::watertight_accurate_d);
  return nullptr;
}
#undef ISECT_PACK_RAYS8

}  // namespace isect::fuzz
