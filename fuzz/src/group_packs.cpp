// The group packs (group_packs.hpp). Built with the tracer's AVX2 flags when ISECT_AVX2 is on (the
// SIMD layer's portable backend otherwise), as the kernels' other callers are.
#include "group_packs.hpp"

#include <algorithm>

#include "isect/batch8.hpp"
#include "isect/batch8_accurate.hpp"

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

}  // namespace

TrianglePackFn triangle_pack_f32(std::string_view name) {
  if (name == "moller_trumbore") return &moller_trumbore;
  if (name == "moller_trumbore_fma") return &moller_trumbore_fma;
  if (name == "watertight") return &watertight;
  if (name == "watertight_accurate") return &watertight_accurate;
  return nullptr;
}

}  // namespace isect::fuzz
