// isect/triangle_moller_trumbore_fma.hpp — Möller & Trumbore 1997 with fused multiply-adds:
// the variant a hand-written AVX2/FMA kernel computes (cross products as fmsub, dot products as
// fmadd chains), named so that its answers are never confused with the textbook method's.
//
// Precision contract
// - Method: moller_trumbore (triangle_moller_trumbore.hpp), the same operations in the same
//   order, except that every product summed into a cross or dot product is fused with the sum
//   that consumes it (std::fma: one rounding, on every target; no contraction is left to the
//   compiler):
//     (x × y)_x = fma(x.y, y.z, -(y.y x.z)), likewise y and z;
//     x · y     = fma(x.x, y.x, fma(x.y, y.y, x.z y.z)).
// - Guarantee: none at shared edges, as moller_trumbore (u, v, t are still three independently
//   rounded triple products taken from the first vertex).
// - Errors: the bounds of moller_trumbore hold unchanged (docs/bounds/triangle.md,
//   "Möller–Trumbore with FMA"): every product term passes through at most as many roundings as
//   in the unfused evaluation (a fused product is rounded once with its sum), so the same
//   gamma(n) counts bound it; the FMA only removes roundings from some terms.
// - Degenerate, NaN/Inf and overflow: as moller_trumbore (det == 0 or non-finite -> miss;
//   NaN/Inf input or zero direction -> miss; never a NaN t, never a t outside [tmin, tmax]).
// - Cost: std::fma is one instruction where the build targets FMA (-mfma, -march=x86-64-v3);
//   otherwise a libm call (the registry's entries are compiled for both and pick at load time).
#pragma once

#include <cmath>

#include "isect/fp.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

namespace detail {
template <class T> inline vec3<T> cross_fma(const vec3<T>& x, const vec3<T>& y) {
  return {std::fma(x.y, y.z, -(y.y * x.z)), std::fma(x.z, y.x, -(y.z * x.x)), std::fma(x.x, y.y, -(y.x * x.y))};
}
template <class T> inline T dot_fma(const vec3<T>& x, const vec3<T>& y) {
  return std::fma(x.x, y.x, std::fma(x.y, y.y, x.z * y.z));
}
}  // namespace detail

template <class T> TriangleHit<T> moller_trumbore_fma(const Ray<T>& ray, const Triangle<T>& tri) {
  return detail::moller_trumbore_with(
      ray, tri, [](const vec3<T>& x, const vec3<T>& y) { return detail::cross_fma(x, y); },
      [](const vec3<T>& x, const vec3<T>& y) { return detail::dot_fma(x, y); });
}

}  // namespace isect::triangle
