// isect/triangle_moller_trumbore.hpp — Möller & Trumbore 1997,
// "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1).
//
// Precision contract
// - Method: Cramer's rule on [-d, e1, e2] (t, u, v)^T = o - a with e1 = b - a, e2 = c - a;
//   det = e1 · (d × e2). Two-sided (no back-face culling).
// - Guarantee: none at shared edges. u, v and t come from three independently rounded triple
//   products, taken relative to the triangle's first vertex a, so a ray through an edge shared by
//   two triangles can miss both (a "leak"; tests/intersect/triangle_moller_trumbore.cpp finds some).
// - Errors (docs/bounds/triangle.md, "Möller–Trumbore"): s = o - a, p = d × e2, q = s × e1,
//   det = e1·p, with the named terms (exact values; "|x|×|y|" is the cross-product pattern with
//   absolute values and sums) D̃ = Σ|e1_i| (|d|×|e2|)_i, Ñ_t = Σ|e2_i| (|s|×|e1|)_i,
//   Ñ_u = Σ|s_i| (|d|×|e2|)_i, Ñ_v = Σ|d_i| (|s|×|e1|)_i:   |det^ - det| <= gamma(7) D̃ and
//       |t̂ - t| <= (gamma(8) Ñ_t + |t| gamma(7) D̃) / (|det| - gamma(7) D̃) + gamma(2) |t̂|,
//       |û - u| <= (gamma(7) Ñ_u + |u| gamma(7) D̃) / (|det| - gamma(7) D̃) + gamma(2) |û|
//   (v likewise with Ñ_v), valid while |det| > gamma(7) D̃. gamma(2): the reciprocal and the
//   product by it.
// - det is compared with exact 0, not with a fixed epsilon: a fixed epsilon is a scale-dependent
//   false miss for small triangles (the original code's EPSILON = 1e-6).
// - Degenerate triangle or ray in the plane: det == 0 -> miss; a det that only rounds away from 0
//   gives whatever the rounding gives (measured by the fuzz families `sliver` and `grazing`).
// - NaN/Inf input or zero direction: miss. Overflow in the products (|coords| beyond ~1e12 in float)
//   -> non-finite t -> miss. Never a NaN t, never a t outside [tmin, tmax].
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

namespace detail {
// The method on given cross and dot products: glm's here, fused ones in moller_trumbore_fma.
template <class T, class Cross, class Dot>
inline TriangleHit<T> moller_trumbore_with(const Ray<T>& ray, const Triangle<T>& tri, Cross cross, Dot dot) {
  TriangleHit<T> miss;
  if (!valid_ray(ray) || !all_finite(tri.a) || !all_finite(tri.b) || !all_finite(tri.c)) return miss;
  const vec3<T> e1 = tri.b - tri.a;
  const vec3<T> e2 = tri.c - tri.a;
  const vec3<T> p = cross(ray.d, e2);
  const T det = dot(e1, p);
  if (det == T(0) || !std::isfinite(det)) return miss;
  const T inv = T(1) / det;
  const vec3<T> s = ray.o - tri.a;
  const T u = dot(s, p) * inv;
  if (!(u >= T(0) && u <= T(1))) return miss;  // written so a NaN u is a miss
  const vec3<T> q = cross(s, e1);
  const T v = dot(ray.d, q) * inv;
  if (!(v >= T(0) && u + v <= T(1))) return miss;
  const T t = dot(e2, q) * inv;
  if (!(t >= ray.tmin && t <= ray.tmax) || !std::isfinite(t)) return miss;
  return {true, t, u, v};
}
}  // namespace detail

template <class T> TriangleHit<T> moller_trumbore(const Ray<T>& ray, const Triangle<T>& tri) {
  return detail::moller_trumbore_with(
      ray, tri, [](const vec3<T>& x, const vec3<T>& y) { return glm::cross(x, y); },
      [](const vec3<T>& x, const vec3<T>& y) { return glm::dot(x, y); });
}

}  // namespace isect::triangle
