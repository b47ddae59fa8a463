// isect/triangle_watertight.hpp — Woop, Benthin & Wald 2013, "Watertight Ray/Triangle
// Intersection", Journal of Computer Graphics Techniques 2(1), pp. 65–82.
//
// Precision contract
// - Method: kz = the axis of the largest |d_k| (first on ties), kx < ky the other two axes (no
//   cyclic order and no winding swap: the test is two-sided, and a reflection of the 2D plane
//   negates U, V, W and det together, which changes neither the decision nor t, u, v). Shear
//   constants from one reciprocal, the same for every triangle of a ray: Sz = 1/d[kz],
//   Sx = d[kx] Sz, Sy = d[ky] Sz. Each vertex is translated and sheared (P' = P - o):
//       Px = P'[kx] - Sx P'[kz],   Py = P'[ky] - Sy P'[kz]   (and Pz = Sz P'[kz], applied in T)
//   so the ray becomes the z axis through (0, 0). 2D edge functions
//       U = Cx By - Cy Bx,   V = Ax Cy - Ay Cx,   W = Bx Ay - By Ax.
//   Strictly mixed signs among U, V, W: a miss (decided first, exactly, as one compare of
//   g = max(min(U, V, W), -max(U, V, W)) with 0: see the code and below). Otherwise
//   det = (U + V) + W, T' = (U A'z + V B'z) + W C'z with the unscaled P'z = P'[kz] (Sz is
//   factored out: T = Sz T'), r = 1/det, t = T' (Sz r), u = V r (weight of b), v = W r (weight
//   of c); that float result stands when U, V, W are all non-zero and det and t are finite (then
//   every sheared coordinate is finite too: a non-finite one makes two edge functions, hence
//   det, or T', hence t, non-finite).
// - Cost: the axis choice is branch-free (kz of random rays is unpredictable), one division per
//   ray setup and one per test, one unpredictable branch (the sign test) on the usual path.
// - The fallback (the paper's double-precision path), taken when an edge function is exactly 0 or
//   det or t is not finite, after a check that all sheared coordinates are finite (else: miss):
//   * T = float: U, V, W are recomputed in double from the float sheared coordinates. A product of
//     two floats is exact in double (48 significant bits; no overflow or underflow, the exponent
//     range of double covers any float product), so U_d = RN_double(Cx By - Cy Bx) has the exact
//     sign of the float-coordinate 2D determinant and is 0 only when it is exactly 0. The rest
//     (det, T, t, u, v) is then evaluated in double and rounded to float at the end (the paper
//     rounds U, V, W back to float; we keep double, which cannot underflow them to 0). An overflow
//     of det, T or t in float takes the same double path.
//   * T = double (no wider type): U, V, W are recomputed by Kahan's difference of products with an
//     FMA (w = c d; e = fma(-c, d, w); f = fma(a, b, -w); f + e), whose relative error is at most
//     2u (Jeannerod, Louvet & Muller 2013) as long as no product underflows (|products| >= 2^-969,
//     or exactly 0) and none overflows: the sign is then exact. The operands are put in a canonical
//     order first so that the result for an edge is bitwise the negation of the result for the
//     reversed edge, even in the underflow range where the sign may be wrong.
//   * Without the fallback the sign is already right whenever the rounded U is not 0 (nor NaN):
//     rounding is monotone, so RN(p) - RN(q) (and its rounding, an overflow to +-inf included)
//     never has the opposite sign of p - q. Hence strictly mixed signs are a miss without any
//     fallback, and only the non-mixed cases with a 0 (or NaN) need the exact recomputation.
// - Guarantee (what watertight means here): let A*, B*, C* be the translated, sheared vertices as
//   computed in T. They depend only on the vertex and the ray, so triangles sharing a vertex share
//   its A*. The hit decision is the exact closed point-in-triangle test of (0, 0) against the 2D
//   triangle (A*x, A*y), (B*x, B*y), (C*x, C*y) — for float always, for double away from underflow
//   (see above). Hence neighbours sharing an edge see one and the same edge, oppositely oriented,
//   and a closed fan around a shared vertex stays a closed fan: a ray through a shared edge or
//   vertex, whose exact union is hit, hits at least one of the triangles (a double hit is possible,
//   a hole is not). Exceptions, which do not depend on being near an edge: a sheared coordinate
//   that overflows (coordinates near FLT_MAX relative to the origin, or |d[kz]| so small that
//   1/d[kz] overflows) -> miss; det == 0 (the sheared triangle has no area) -> miss; and the range
//   test on t (each triangle's own t̂ against [tmin, tmax]).
// - Limit of that guarantee: it is about the moved (sheared, rounded) mesh. It covers rays whose
//   exact crossing point is surrounded by the group in projection (neighbours on both sides of the
//   shared edge, a fan going around the vertex), the usual case. At a silhouette edge (both
//   neighbours on the same side in projection) a ray that passes the edge on the covered side by
//   less than the vertex displacement below can miss both; in a scratch measurement on such
//   grazing silhouette rays (2^-14..2^-30 of the edge length off the edge, exact union hit by GMP)
//   float watertight left holes in ~8% of them, Moller-Trumbore in ~3%.
// - Not exact with respect to the true triangle: the shear moves each vertex by its rounding,
//   |Âx - Ax| <= gamma(5) Ãx with Ãx = |P'[kx]| + |Sx P'[kz]| (docs/bounds/triangle.md,
//   "Watertight"; Sx = d[kx] (1/d[kz]) carries two roundings), and the decision is exact for the
//   moved triangle, not the input one.
// - t error (docs/bounds/triangle.md): with Ũ = C̃x B̃y + C̃y B̃x (likewise Ṽ, W̃), D̃ = Ũ + Ṽ + W̃,
//   T̃ = |Sz| (Ũ|A'z| + Ṽ|B'z| + W̃|C'z|) (exact values),   |Û - U| <= gamma(12) Ũ,
//       |t̂ - t| <= (gamma(16) T̃ + |t| gamma(14) D̃) / (|det| - gamma(14) D̃) + gamma(4) |t̂|,
//       |û - u| <= (gamma(12) Ṽ + |u| gamma(14) D̃) / (|det| - gamma(14) D̃) + gamma(2) |û|
//   (gamma(4) for t: Sz, 1/det, Sz r and the product; gamma(2) for u: 1/det and the product).
// - Degenerate triangle: exactly collinear sheared vertices give U = V = W = 0 -> det == 0 -> miss;
//   a triangle degenerate in exact arithmetic whose sheared vertices round off the line is a
//   sliver of rounding size (never NaN). Ray in the triangle's plane: the sheared triangle is a
//   segment through (0, 0), det == 0 -> miss (or, after rounding, a sliver).
// - NaN/Inf input, zero direction, tmin > tmax (valid_ray): miss. Never a NaN t; a hit has
//   tmin <= t <= tmax and finite t, u, v.
// - Build: the consistency above needs Cx*By - Cy*Bx evaluated unfused (a contracted
//   fma(Cx, By, -Cy*Bx) is not antisymmetric in the edge). isect::intersect gives its consumers
//   -ffp-contract=off; the only FMAs here are the explicit std::fma calls of the double fallback.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

namespace detail {

// Kahan's a*b - c*d: w = RN(c d), e = w - c d exactly (FMA), f = RN(a b - w) (FMA), RN(f + e).
template <class T> inline T kahan_diff_of_products(T a, T b, T c, T d) {
  const T w = c * d;
  const T e = std::fma(-c, d, w);
  const T f = std::fma(a, b, -w);
  return f + e;
}

// a*b - c*d through Kahan's algorithm with the two products in a canonical order, so that
// dop(a, b, c, d) == -dop(c, d, a, b) bitwise (Kahan's algorithm alone treats its two products
// asymmetrically). The order compares the unordered pairs {a, b} and {c, d}; Kahan's result does
// not depend on the order inside a pair (both the products and the FMAs are commutative there).
template <class T> inline T canonical_diff_of_products(T a, T b, T c, T d) {
  const T lo1 = a < b ? a : b, hi1 = a < b ? b : a;
  const T lo2 = c < d ? c : d, hi2 = c < d ? d : c;
  const bool swap = lo2 < lo1 || (lo2 == lo1 && hi2 < hi1);
  return swap ? -kahan_diff_of_products(c, d, a, b) : kahan_diff_of_products(a, b, c, d);
}

// a < b ? a : b and a > b ? a : b (vminss/vmaxss: b when either is NaN).
template <class T> inline T wt_min(T a, T b) { return a < b ? a : b; }
template <class T> inline T wt_max(T a, T b) { return a > b ? a : b; }

// Translated and sheared vertices (ray along +z from (0, 0)); z is P'[kz], not yet times Sz.
template <class T> struct Sheared { T ax, ay, az, bx, by, bz, cx, cy, cz; };

// The axes: kz = the axis of the largest |d_k| (first on ties), kx < ky the other two. Tables on
// the three comparisons, so that no branch depends on the (unpredictable) axis. (batch8.hpp
// computes the same kz as: 2 where max(|dy|, |dx|) < |dz|, else 0 where |dx| >= |dy|, else 1.)
struct WtAxes { int x, y, z; };
template <class T> inline WtAxes wt_axes(const vec3<T>& d) {
  const T ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  // bit 0: |dx| >= |dy|, bit 1: |dx| >= |dz|, bit 2: |dy| >= |dz|;
  // kz = bit0 ? (bit1 ? 0 : 2) : (bit2 ? 1 : 2), kx = kz == 0 ? 1 : 0, ky = kz == 2 ? 1 : 2.
  static constexpr unsigned char kz_of[8] = {2, 2, 2, 0, 1, 2, 1, 0};
  static constexpr unsigned char kx_of[8] = {0, 0, 0, 1, 0, 0, 0, 1};
  static constexpr unsigned char ky_of[8] = {1, 1, 1, 2, 2, 1, 2, 2};
  const int i = int(ax >= ay) | int(ax >= az) << 1 | int(ay >= az) << 2;
  return {kx_of[i], ky_of[i], kz_of[i]};
}

// Component k of a vec3 (three packed scalars, as GLM lays them out): an indexed load.
template <class T> inline T wt_at(const vec3<T>& v, int k) {
  static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3 is three packed scalars");
  return (&v.x)[k];
}

// The per-ray shear: axes, Sx, Sy, Sz (one reciprocal) and the origin's components on the axes.
template <class T> struct WtRay {
  WtAxes k;
  T sx, sy, sz;
  T ox, oy, oz;
};
template <class T> inline WtRay<T> wt_ray(const Ray<T>& ray) {
  const WtAxes k = wt_axes(ray.d);
  const T sz = T(1) / wt_at(ray.d, k.z);
  return {k,
          wt_at(ray.d, k.x) * sz,
          wt_at(ray.d, k.y) * sz,
          sz,
          wt_at(ray.o, k.x),
          wt_at(ray.o, k.y),
          wt_at(ray.o, k.z)};
}
template <class T> inline void wt_shear(const WtRay<T>& w, const vec3<T>& p, T& x, T& y, T& z) {
  const T qz = wt_at(p, w.k.z) - w.oz;
  x = (wt_at(p, w.k.x) - w.ox) - w.sx * qz;
  y = (wt_at(p, w.k.y) - w.oy) - w.sy * qz;
  z = qz;  // unscaled: t = T' Sz / det with T' on these (two multiplications instead of four)
}

// Sign test, det, t and barycentrics in the evaluation type E (T, or double for T = float), for
// the fallback: a miss where anything is not finite (no wider type left to retry in).
template <class E, class T>
TriangleHit<T> wt_finish(E U, E V, E W, E az, E bz, E cz, E sz, const Ray<T>& ray) {
  if ((U < E(0) || V < E(0) || W < E(0)) && (U > E(0) || V > E(0) || W > E(0))) return {};
  const E det = (U + V) + W;
  if (det == E(0) || !std::isfinite(det)) return {};  // U = V = W = 0: no area in the sheared plane
  const E tn = (U * az + V * bz) + W * cz;
  const E inv = E(1) / det;
  const E t = tn * (sz * inv);
  if (!std::isfinite(t)) return {};
  const T tt = T(t);  // for E = double, T = float: one more rounding (may overflow to inf)
  if (!std::isfinite(tt) || !(tt >= ray.tmin && tt <= ray.tmax)) return {};
  return {true, tt, T(V * inv), T(W * inv)};
}

template <class T> inline TriangleHit<T> wt_double_path(const Sheared<T>& s, T sz, const Ray<T>& ray) {
  static_assert(std::is_same<T, float>::value, "the exact double path is for float input");
  // Products of floats are exact in double; each difference is rounded once (exact sign).
  const double U = double(s.cx) * double(s.by) - double(s.cy) * double(s.bx);
  const double V = double(s.ax) * double(s.cy) - double(s.ay) * double(s.cx);
  const double W = double(s.bx) * double(s.ay) - double(s.by) * double(s.ax);
  return wt_finish<double, T>(U, V, W, s.az, s.bz, s.cz, sz, ray);
}

// The rare path: an edge function exactly 0, or an overflow in the edge functions, det or t.
template <class T> TriangleHit<T> wt_fallback(const Sheared<T>& s, T sz, T U, T V, T W, const Ray<T>& ray) {
  const T all[9] = {s.ax, s.ay, s.az, s.bx, s.by, s.bz, s.cx, s.cy, s.cz};
  for (T x : all)
    if (!std::isfinite(x)) return {};  // overflow in translation/shear (or 1/d[kz], via Sx, Sy)
  if constexpr (std::is_same<T, float>::value) {
    (void)U, (void)V, (void)W;
    return wt_double_path(s, sz, ray);
  } else {
    if (!std::isfinite(U) || !std::isfinite(V) || !std::isfinite(W)) return {};  // no wider type
    if (U == T(0) || V == T(0) || W == T(0)) {
      U = canonical_diff_of_products(s.cx, s.by, s.cy, s.bx);
      V = canonical_diff_of_products(s.ax, s.cy, s.ay, s.cx);
      W = canonical_diff_of_products(s.bx, s.ay, s.by, s.ax);
    }
    return wt_finish<T, T>(U, V, W, s.az, s.bz, s.cz, sz, ray);
  }
}

// The shear and the edge functions of a (ray, triangle) pair.
template <class T> struct WtEdges {
  T sz;
  Sheared<T> s;
  T U, V, W;
};
#if defined(__GNUC__)
#define ISECT_WT_INLINE inline __attribute__((always_inline))
#define ISECT_WT_COLD __attribute__((noinline))
#else
#define ISECT_WT_INLINE inline
#define ISECT_WT_COLD
#endif
template <class T> ISECT_WT_INLINE WtEdges<T> wt_edges(const Ray<T>& ray, const Triangle<T>& tri) {
  const WtRay<T> w = wt_ray(ray);
  WtEdges<T> e;
  e.sz = w.sz;
  wt_shear(w, tri.a, e.s.ax, e.s.ay, e.s.az);
  wt_shear(w, tri.b, e.s.bx, e.s.by, e.s.bz);
  wt_shear(w, tri.c, e.s.cx, e.s.cy, e.s.cz);
  e.U = e.s.cx * e.s.by - e.s.cy * e.s.bx;
  e.V = e.s.ax * e.s.cy - e.s.ay * e.s.cx;
  e.W = e.s.bx * e.s.ay - e.s.by * e.s.ax;
  return e;
}

// Out of line and recomputing the shear (the same operations, the same values), so that the
// usual path keeps the sheared coordinates in registers instead of storing them for this call.
// Not marked cold: on rays through vertices or at tiny scales a quarter of the calls come here.
template <class T> ISECT_WT_COLD TriangleHit<T> wt_slow(const Ray<T>& ray, const Triangle<T>& tri) {
  const WtEdges<T> e = wt_edges(ray, tri);
  return wt_fallback(e.s, e.sz, e.U, e.V, e.W, ray);
}

}  // namespace detail

template <class T> TriangleHit<T> watertight(const Ray<T>& ray, const Triangle<T>& tri) {
  if (!valid_ray(ray) || !all_finite(tri.a) || !all_finite(tri.b) || !all_finite(tri.c)) return {};
  const detail::WtEdges<T> e = detail::wt_edges(ray, tri);
  const T U = e.U, V = e.V, W = e.W;
  const detail::Sheared<T>& s = e.s;
  // The sign test in one value: g = max(min(U, V, W), -max(U, V, W)) with min/max as
  // vminss/vmaxss (a < b ? a : b; the second operand when either is NaN). g < 0 is min < 0 < max:
  // strictly mixed signs, outside, exactly (min and max are values of U, V, W, so they are mixed
  // in the comparisons too, which count 0 and NaN as neither sign). g > 0 is all of U, V, W
  // strictly of one sign: inside, exactly. g == 0: not mixed, with a 0 among them; g NaN: a NaN,
  // which also makes det NaN. Those two go to the exact fallback.
  const T mn = detail::wt_min(detail::wt_min(U, V), W), mx = detail::wt_max(detail::wt_max(U, V), W);
  const T g = detail::wt_max(mn, -mx);
  if (g < T(0)) return {};
  if (!(g > T(0))) return detail::wt_slow(ray, tri);  // a 0 (or a NaN) among U, V, W
  const T det = (U + V) + W;
  const T tn = (U * s.az + V * s.bz) + W * s.cz;  // T / Sz
  const T inv = T(1) / det;
  const T t = tn * (e.sz * inv);
  // One sign, so |det| >= |U|, |V|, |W|: a finite det means finite edge functions.
  // (unsigned &: both compares without a branch between them; clang warns on & of two bools)
  const bool finite = (unsigned(std::fabs(det) <= std::numeric_limits<T>::max()) &
                       unsigned(std::fabs(t) <= std::numeric_limits<T>::max())) != 0;
  if (!finite) return detail::wt_slow(ray, tri);  // an overflow: the exact fallback
  if (!(t >= ray.tmin && t <= ray.tmax)) return {};
  return {true, t, V * inv, W * inv};
}

}  // namespace isect::triangle
