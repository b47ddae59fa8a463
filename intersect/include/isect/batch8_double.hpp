// isect/batch8_double.hpp — the triangle methods that had no batched twin, batched on float
// input: the double-precision rows (T = double on float32-exact input, as campaigns and suites
// run them: every input widened exactly) and the float rows of badouel and segura_feito. Eight
// (ray, triangle) pairs at a time in the Rays8 / Triangles8 layout of batch8.hpp; double lanes are
// two 4 x f64 halves (simd8.hpp's d8).
//
// Precision contract (every kernel here)
// - Bit-identical to its scalar twin, a registry method: lane i returns exactly what
//   triangle::M<double>(widen(ray_i), widen(tri_i)) returns (hit, t, u, v, a miss's zeros
//   included) for the double kernels, and triangle::M<float>(ray_i, tri_i) for the float ones.
//   Widening float to double is exact, so the double twin's input is the float input itself; the
//   kernels convert once and then do the twin's IEEE operations in the twin's order (glm::cross and
//   glm::dot as spelled out at batch8.hpp's moller_trumbore; std::fma only where the twin calls it,
//   as simd8's fma/fms, which are correctly rounded on both backends).
// - The twins' input test (valid_ray and finite vertices) is done explicitly, in float lanes (the
//   widened values are finite, non-zero and ordered exactly when the float ones are); the twins'
//   early returns become masks over values computed for every lane.
// - A lane the twin finishes on a rare path (watertight's exact fallback: an edge function exactly
//   0 or NaN, an overflow) is answered by the twin itself.
// - watertight_accurate<double> and segura_feito_accurate<double> always take their t from
//   triangle::plane_t_dw<double>; plane_t_dw8 below is that routine's double-word arithmetic,
//   operation for operation, on eight lanes (its certificate is not computed: those twins read only
//   its t and unrounded value).
// tests/intersect/batch8_double.cpp checks every kernel against its twin on random and adversarial
// input (edges, vertices, grazing rays, origins on the plane, tiny far triangles, NaN/Inf planted
// in every input, raw bits) on both backends.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "isect/batch8.hpp"
#include "isect/simd8.hpp"
#include "isect/triangle_badouel.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "isect/triangle_moller_trumbore_fma.hpp"
#include "isect/triangle_plane_t.hpp"
#include "isect/triangle_segura_feito.hpp"
#include "isect/triangle_segura_feito_accurate.hpp"
#include "isect/triangle_watertight.hpp"
#include "isect/triangle_watertight_accurate.hpp"
#include "isect/types.hpp"

namespace isect::batch8 {
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

struct alignas(32) TriangleHitsD8 {
  double t[8], u[8], v[8];
  unsigned mask = 0;  // bit i set: lane i hit
};
inline TriangleHit<double> get_lane(const TriangleHitsD8& h, int i) {
  return {((h.mask >> i) & 1u) != 0, h.t[i], h.u[i], h.v[i]};
}
// Lane i widened: the double twins' input.
inline Ray<double> get_lane_double(const Rays8& r, int i) {
  return {{double(r.ox[i]), double(r.oy[i]), double(r.oz[i])},
          {double(r.dx[i]), double(r.dy[i]), double(r.dz[i])}, double(r.tmin[i]), double(r.tmax[i])};
}
inline Triangle<double> get_lane_double(const Triangles8& s, int i) {
  return {{double(s.ax[i]), double(s.ay[i]), double(s.az[i])},
          {double(s.bx[i]), double(s.by[i]), double(s.bz[i])},
          {double(s.cx[i]), double(s.cy[i]), double(s.cz[i])}};
}

namespace detail {

// The lanes of a kernel in T (float: f8, double: d8), loaded from the float arrays (converted
// exactly for double), and the output pack of T.
template <class B, class T> struct LanesOf {
  static constexpr bool kDouble = std::is_same_v<T, double>;
  using V = std::conditional_t<kDouble, typename B::D, typename B::F>;
  using MV = std::conditional_t<kDouble, typename B::MD, typename B::M>;
  using Hits = std::conditional_t<kDouble, TriangleHitsD8, TriangleHits8>;
  static V load(const float* p) {
    if constexpr (kDouble) return to_double(B::load(p));
    else return B::load(p);
  }
  static V splat(T x) {
    if constexpr (kDouble) return B::splatd(x);
    else return B::splat(x);
  }
  static MV mask(typename B::M m) {  // a float-lane mask in T's lanes
    if constexpr (kDouble) return to_double(m);
    else return m;
  }
  static void store(T* p, V a) {
    if constexpr (kDouble) B::stored(p, a);
    else B::store(p, a);
  }
};

// The twins' first test (valid_ray, finite vertices), per lane, in float lanes.
template <class B> inline typename B::M valid_pairs(const Rays8& r, const Triangles8& s) {
  return valid_rays<B>(r) & all_finite<B>(B::load(s.ax), B::load(s.ay), B::load(s.az), B::load(s.bx), B::load(s.by),
                                          B::load(s.bz), B::load(s.cx), B::load(s.cy), B::load(s.cz));
}

// Lanes `hit` of (t, u, v) stored, the others +0 (the twins' miss); any pack of T's t, u, v and
// mask (the triangles' and batch8_patch.hpp's).
template <class B, class T, class Hits>
ISECT_BATCH8_KERNEL unsigned store_hits(typename LanesOf<B, T>::MV hit, typename LanesOf<B, T>::V t,
                                        typename LanesOf<B, T>::V u, typename LanesOf<B, T>::V v, Hits& out) {
  using L = LanesOf<B, T>;
  L::store(out.t, keep(hit, t));
  L::store(out.u, keep(hit, u));
  L::store(out.v, keep(hit, v));
  return out.mask = bits(hit);
}

// Twin: triangle::moller_trumbore<T> (Fused: moller_trumbore_fma<T>), every test of the twin a
// mask: det != 0 and finite, 0 <= u <= 1, v >= 0, u + v <= 1, tmin <= t <= tmax, t finite.
template <class B, class T, bool Fused>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_t(const Rays8& r, const Triangles8& s, typename LanesOf<B, T>::Hits& out) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  auto dop = [](V a, V b, V c, V d) {  // cross's a*b - c*d (cross_fma: fma(a, b, -(c*d)))
    if constexpr (Fused) return fms(a, b, c * d);
    else return a * b - c * d;
  };
  auto dot = [](V x1, V y1, V x2, V y2, V x3, V y3) {
    if constexpr (Fused) return fma(x1, y1, fma(x2, y2, x3 * y3));
    else return (x1 * y1 + x2 * y2) + x3 * y3;
  };
  const V zero = L::splat(0), one = L::splat(1);
  const V ax = L::load(s.ax), ay = L::load(s.ay), az = L::load(s.az);
  const V e1x = L::load(s.bx) - ax, e1y = L::load(s.by) - ay, e1z = L::load(s.bz) - az;
  const V e2x = L::load(s.cx) - ax, e2y = L::load(s.cy) - ay, e2z = L::load(s.cz) - az;
  const V dx = L::load(r.dx), dy = L::load(r.dy), dz = L::load(r.dz);
  const V px = dop(dy, e2z, e2y, dz), py = dop(dz, e2x, e2z, dx), pz = dop(dx, e2y, e2x, dy);
  const V det = dot(e1x, px, e1y, py, e1z, pz);
  const V inv = one / det;
  const V sx = L::load(r.ox) - ax, sy = L::load(r.oy) - ay, sz = L::load(r.oz) - az;
  const V u = dot(sx, px, sy, py, sz, pz) * inv;
  const V qx = dop(sy, e1z, e1y, sz), qy = dop(sz, e1x, e1z, sx), qz = dop(sx, e1y, e1x, sy);
  const V v = dot(dx, qx, dy, qy, dz, qz) * inv;
  const V t = dot(e2x, qx, e2y, qy, e2z, qz) * inv;
  const auto hit = L::mask(valid_pairs<B>(r, s)) & (det != zero) & finite(det) & (u >= zero) & (u <= one) &
                   (v >= zero) & ((u + v) <= one) & (t >= L::load(r.tmin)) & (t <= L::load(r.tmax)) & finite(t);
  return store_hits<B, T>(hit, t, u, v, out);
}

// segura_feito<T>'s decision (as segura_feito_accurate<T>'s, batch8_accurate.hpp): the volumes,
// the sign test (the twin's early out on wa, wb is part of its full test), S, V and t = V / S; ok
// where the twin gets past its tests on them (valid input, no strictly mixed signs, finite
// volumes, S != 0 and finite, finite t).
template <class B, class T> struct SfVolumes {
  typename LanesOf<B, T>::V wb, wc, S, t;
  typename LanesOf<B, T>::MV ok;
};
template <class B, class T> ISECT_BATCH8_KERNEL SfVolumes<B, T> sf_volumes(const Rays8& r, const Triangles8& s) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  const V zero = L::splat(0);
  const V ox = L::load(r.ox), oy = L::load(r.oy), oz = L::load(r.oz);
  const V dx = L::load(r.dx), dy = L::load(r.dy), dz = L::load(r.dz);
  const V Ax = L::load(s.ax) - ox, Ay = L::load(s.ay) - oy, Az = L::load(s.az) - oz;
  const V Bx = L::load(s.bx) - ox, By = L::load(s.by) - oy, Bz = L::load(s.bz) - oz;
  const V Cx = L::load(s.cx) - ox, Cy = L::load(s.cy) - oy, Cz = L::load(s.cz) - oz;
  const V BCx = By * Cz - Cy * Bz, BCy = Bz * Cx - Cz * Bx, BCz = Bx * Cy - Cx * By;
  const V CAx = Cy * Az - Ay * Cz, CAy = Cz * Ax - Az * Cx, CAz = Cx * Ay - Ax * Cy;
  const V ABx = Ay * Bz - By * Az, ABy = Az * Bx - Bz * Ax, ABz = Ax * By - Bx * Ay;
  const V wa = (dx * BCx + dy * BCy) + dz * BCz;
  const V wb = (dx * CAx + dy * CAy) + dz * CAz;
  const V wc = (dx * ABx + dy * ABy) + dz * ABz;
  const auto neg = (wa < zero) | (wb < zero) | (wc < zero);
  const auto pos = (wa > zero) | (wb > zero) | (wc > zero);
  const V S = (wa + wb) + wc;
  const V Vol = (Ax * BCx + Ay * BCy) + Az * BCz;
  const V t = Vol / S;
  const auto ok = andnot(neg & pos, L::mask(valid_pairs<B>(r, s)) & finite(wa) & finite(wb) & finite(wc) &
                                        (S != zero) & finite(S) & finite(t));
  return {wb, wc, S, t, ok};
}

// Twin: triangle::segura_feito<T>: its decision, then tmin <= t <= tmax.
template <class B, class T>
ISECT_BATCH8_KERNEL unsigned segura_feito_t(const Rays8& r, const Triangles8& s, typename LanesOf<B, T>::Hits& out) {
  using L = LanesOf<B, T>;
  const SfVolumes<B, T> v = sf_volumes<B, T>(r, s);
  const auto hit = v.ok & (v.t >= L::load(r.tmin)) & (v.t <= L::load(r.tmax));
  return store_hits<B, T>(hit, v.t, v.wb / v.S, v.wc / v.S, out);
}

// Twin: triangle::badouel<T>: the plane t, then the dominant axis k of n per lane (the twin's
// comparisons: k = 0 where |nx| >= |ny| and |nx| >= |nz|, else 1 where |ny| >= |nz| and not
// |nx| >= |ny|, else 2) and the components i = k+1, j = k+2 (mod 3) picked by blends.
template <class B, class T>
ISECT_BATCH8_KERNEL unsigned badouel_t(const Rays8& r, const Triangles8& s, typename LanesOf<B, T>::Hits& out) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  const V zero = L::splat(0), one = L::splat(1);
  const V ax = L::load(s.ax), ay = L::load(s.ay), az = L::load(s.az);
  const V e1x = L::load(s.bx) - ax, e1y = L::load(s.by) - ay, e1z = L::load(s.bz) - az;
  const V e2x = L::load(s.cx) - ax, e2y = L::load(s.cy) - ay, e2z = L::load(s.cz) - az;
  const V nx = e1y * e2z - e2y * e1z, ny = e1z * e2x - e2z * e1x, nz = e1x * e2y - e2x * e1y;
  const V ox = L::load(r.ox), oy = L::load(r.oy), oz = L::load(r.oz);
  const V dx = L::load(r.dx), dy = L::load(r.dy), dz = L::load(r.dz);
  const V den = (nx * dx + ny * dy) + nz * dz;
  const V num = (nx * (ax - ox) + ny * (ay - oy)) + nz * (az - oz);
  const V t = num / den;
  const V anx = abs(nx), any_ = abs(ny), anz = abs(nz);
  const auto xy = anx >= any_;
  const auto k0 = xy & (anx >= anz);
  const auto k1 = andnot(xy, any_ >= anz);
  // The value of k = 0, 1, 2 (select(m, a, b) is b where m).
  auto pick = [&](V v0, V v1, V v2) { return select(k0, select(k1, v2, v1), v0); };
  const V det2 = pick(nx, ny, nz);
  const V pi = pick(oy, oz, ox) + t * pick(dy, dz, dx);
  const V pj = pick(oz, ox, oy) + t * pick(dz, dx, dy);
  const V u0 = pi - pick(ay, az, ax), v0 = pj - pick(az, ax, ay);
  const V u1 = pick(e1y, e1z, e1x), v1 = pick(e1z, e1x, e1y);
  const V u2 = pick(e2y, e2z, e2x), v2 = pick(e2z, e2x, e2y);
  const V u = (u0 * v2 - v0 * u2) / det2;
  const V v = (u1 * v0 - v1 * u0) / det2;
  const auto hit = L::mask(valid_pairs<B>(r, s)) & (den != zero) & finite(den) & finite(t) &
                   (t >= L::load(r.tmin)) & (t <= L::load(r.tmax)) & (u >= zero) & (u <= one) & (v >= zero) &
                   ((u + v) <= one);
  return store_hits<B, T>(hit, t, u, v, out);
}

// ---- double words on eight double lanes: double_word.hpp's algorithms, operation for operation
template <class D> struct DW8 { D hi, lo; };
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_two_sum(D a, D b) {
  const D s = a + b;
  const D bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_fast_two_sum(D a, D b) {
  const D s = a + b;
  return {s, b - (s - a)};
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_two_prod(D a, D b) {
  const D p = a * b;
  return {p, fms(a, b, p)};  // std::fma(a, b, -p)
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_add(DW8<D> x, DW8<D> y) {  // AccurateDWPlusDW
  const DW8<D> s = dw_two_sum(x.hi, y.hi), t = dw_two_sum(x.lo, y.lo);
  const DW8<D> v = dw_fast_two_sum(s.hi, s.lo + t.hi);
  return dw_fast_two_sum(v.hi, t.lo + v.lo);
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_sub(DW8<D> x, DW8<D> y) { return dw_add(x, DW8<D>{-y.hi, -y.lo}); }
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_mul(DW8<D> x, D y) {  // DWTimesFP3
  const DW8<D> c = dw_two_prod(x.hi, y);
  return dw_fast_two_sum(c.hi, fma(x.lo, y, c.lo));
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_mul(DW8<D> x, DW8<D> y) {  // DWTimesDW3
  const DW8<D> c = dw_two_prod(x.hi, y.hi);
  const D tl0 = x.lo * y.lo;
  const D tl1 = fma(x.hi, y.lo, tl0);
  const D cl2 = fma(x.lo, y.hi, tl1);
  return dw_fast_two_sum(c.hi, c.lo + cl2);
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_mul_fp1(DW8<D> x, D y) {  // DWTimesFP1
  const DW8<D> c = dw_two_prod(x.hi, y);
  const DW8<D> t = dw_fast_two_sum(c.hi, x.lo * y);
  return dw_fast_two_sum(t.hi, t.lo + c.lo);
}
template <class D> ISECT_BATCH8_KERNEL DW8<D> dw_div(DW8<D> x, DW8<D> y) {  // DWDivDW2
  const D th = x.hi / y.hi;
  const DW8<D> r = dw_mul_fp1(y, th);
  const D d = (x.hi - r.hi) + (x.lo - r.lo);
  return dw_fast_two_sum(th, d / y.hi);
}

// triangle::plane_t_dw<double>'s value on eight pairs of float input: its double word q = N / D
// (high part: its t and unrounded value for T = double), NaN where D's high part is 0 (as the
// scalar routine's t and x). The certificate is not computed.
template <class B> ISECT_BATCH8_KERNEL typename B::D plane_t_dw8(const Rays8& r, const Triangles8& s) {
  using D = typename B::D;
  using W = DW8<D>;
  auto ld = [](const float* p) { return to_double(B::load(p)); };
  const D o[3] = {ld(r.ox), ld(r.oy), ld(r.oz)};
  const D d[3] = {ld(r.dx), ld(r.dy), ld(r.dz)};
  const D a[3] = {ld(s.ax), ld(s.ay), ld(s.az)};
  const D b[3] = {ld(s.bx), ld(s.by), ld(s.bz)};
  const D c[3] = {ld(s.cx), ld(s.cy), ld(s.cz)};
  W e1[3], e2[3], f[3], n[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = dw_two_sum(b[i], -a[i]);
    e2[i] = dw_two_sum(c[i], -a[i]);
    f[i] = dw_two_sum(a[i], -o[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    n[i] = dw_sub(dw_mul(e1[j], e2[k]), dw_mul(e1[k], e2[j]));
  }
  const W Dn = dw_add(dw_add(dw_mul(n[0], d[0]), dw_mul(n[1], d[1])), dw_mul(n[2], d[2]));
  const W N = dw_add(dw_add(dw_mul(f[0], n[0]), dw_mul(f[1], n[1])), dw_mul(f[2], n[2]));
  const D q = dw_div(N, Dn).hi;
  return select(Dn.hi == B::splatd(0.0), q, B::splatd(std::numeric_limits<double>::quiet_NaN()));
}

// accurate::in_range<double> on the double x.
template <class B> inline typename B::MD in_range_d(typename B::D x, const Rays8& r) {
  return (x >= to_double(B::load(r.tmin))) & (x <= to_double(B::load(r.tmax))) &
         (x <= B::splatd(std::numeric_limits<double>::max()));
}

// Twin: triangle::segura_feito_accurate<double>: segura_feito's decision in double (as the float
// rung's batched kernel, batch8_accurate.hpp), t always from plane_t_dw<double> (or V / S where
// that is NaN), the range test on it. plane: the pairs' plane_t_dw8, or null to compute it here.
template <class B>
ISECT_BATCH8_KERNEL unsigned segura_feito_accurate_d(const Rays8& r, const Triangles8& s, const PlaneT8* plane,
                                                     TriangleHitsD8& out) {
  using D = typename B::D;
  const SfVolumes<B, double> v = sf_volumes<B, double>(r, s);
  if (!any(v.ok)) {
    const D z = B::splatd(0.0);
    B::stored(out.t, z); B::stored(out.u, z); B::stored(out.v, z);
    return out.mask = 0;
  }
  const D p = plane ? B::loadd(plane->x) : plane_t_dw8<B>(r, s);
  const D x = select(p != p, p, v.t);  // isnan(p.x) ? t : p.x (and p.t == p.x for double)
  return store_hits<B, double>(v.ok & in_range_d<B>(x, r), x, v.wb / v.S, v.wc / v.S, out);
}

// Twin: triangle::watertight<double> (Accurate: watertight_accurate<double>) on the widened
// input: the per-lane axes chosen on the float direction (the twin's comparisons on the exact
// conversion) and the components picked in float before their conversion, as batch8_accurate's
// watertight_accurate kernel; then the twin's double shear, edge functions, sign test, det, T', t,
// u and v. Lanes with g == 0 or NaN, or det or t not finite, go to the twin (its exact fallback).
// watertight<double> tests tmin <= t <= tmax on t; watertight_accurate<double> replaces t by
// plane_t_dw<double> (where that is not NaN) and tests accurate::in_range on it.
// plane (Accurate): the pairs' plane_t_dw8, or null to compute it here.
template <class B, bool Accurate>
ISECT_BATCH8_KERNEL unsigned watertight_d(const Rays8& r, const Triangles8& s, const PlaneT8* plane, TriangleHitsD8& out) {
  using F = typename B::F;
  using M = typename B::M;
  using D = typename B::D;
  const F dx = B::load(r.dx), dy = B::load(r.dy), dz = B::load(r.dz);
  const F adx = abs(dx), ady = abs(dy), adz = abs(dz);
  const M xy = adx >= ady;
  const M k2 = max(ady, adx) < adz;
  const M k0 = andnot(k2, xy);
  auto cx = [&](F x, F y) { return select(k0, x, y); };
  auto cy = [&](F y, F z) { return select(k2, z, y); };
  auto cz = [&](F x, F y, F z) { return select(k2, select(xy, y, x), z); };
  const D dkz = to_double(cz(dx, dy, dz));
  const D sz = B::splatd(1.0) / dkz;
  const D sx = to_double(cx(dx, dy)) * sz, sy = to_double(cy(dy, dz)) * sz;
  const F fox = B::load(r.ox), foy = B::load(r.oy), foz = B::load(r.oz);
  const D ox = to_double(cx(fox, foy)), oy = to_double(cy(foy, foz)), oz = to_double(cz(fox, foy, foz));
  auto shear = [&](const float* px, const float* py, const float* pz) {
    const F X = B::load(px), Y = B::load(py), Z = B::load(pz);
    const D qz = to_double(cz(X, Y, Z)) - oz;
    return WtSheared8<D>{(to_double(cx(X, Y)) - ox) - sx * qz, (to_double(cy(Y, Z)) - oy) - sy * qz, qz};
  };
  const WtSheared8<D> A = shear(s.ax, s.ay, s.az), Bv = shear(s.bx, s.by, s.bz), C = shear(s.cx, s.cy, s.cz);
  const D zero = B::splatd(0.0);
  const D U = C.x * Bv.y - C.y * Bv.x;
  const D V = A.x * C.y - A.y * C.x;
  const D W = Bv.x * A.y - Bv.y * A.x;
  const D g = max(min(min(U, V), W), -max(max(U, V), W));
  const auto valid = to_double(valid_pairs<B>(r, s));
  const auto mixed = g < zero;
  const D det = (U + V) + W;
  const D tn = (U * A.z + V * Bv.z) + W * C.z;
  const D inv = B::splatd(1.0) / det;
  const D t = tn * (sz * inv);
  const D big = B::splatd(std::numeric_limits<double>::max());
  const auto fast = valid & (g > zero) & (abs(det) <= big) & (abs(t) <= big);
  D x = t;
  typename B::MD hit;
  if constexpr (Accurate) {
    if (any(fast)) x = select(fast, x, plane ? B::loadd(plane->x) : plane_t_dw8<B>(r, s));
    x = select(x != x, x, t);  // isnan(p.x) ? t : p.x
    hit = fast & in_range_d<B>(x, r);
  } else {
    hit = fast & (t >= to_double(B::load(r.tmin))) & (t <= to_double(B::load(r.tmax)));
  }
  unsigned mask = store_hits<B, double>(hit, x, V * inv, W * inv, out);
  const unsigned sl = bits(andnot(mixed | fast, valid));  // the twin's exact fallback
  for (unsigned m = sl; m; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const Ray<double> ri = get_lane_double(r, i);
    const Triangle<double> ti = get_lane_double(s, i);
    const TriangleHit<double> h = Accurate ? isect::triangle::watertight_accurate<double>(ri, ti)
                                           : isect::triangle::watertight<double>(ri, ti);
    out.t[i] = h.t; out.u[i] = h.u; out.v[i] = h.v;
    mask = (mask & ~(1u << i)) | (unsigned(h.hit) << i);
  }
  return out.mask = mask;
}

}  // namespace detail

namespace triangle {
// Lane i is triangle::M<double>(widen(ray i), widen(triangle i)).
inline TriangleHitsD8 moller_trumbore_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::moller_trumbore_t<simd8::Native, double, false>(r, s, h);
  return h;
}
inline TriangleHitsD8 moller_trumbore_fma_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::moller_trumbore_t<simd8::Native, double, true>(r, s, h);
  return h;
}
inline TriangleHitsD8 segura_feito_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::segura_feito_t<simd8::Native, double>(r, s, h);
  return h;
}
inline TriangleHitsD8 segura_feito_accurate_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::segura_feito_accurate_d<simd8::Native>(r, s, nullptr, h);
  return h;
}
// The same with the pairs' plane t computed beforehand (plane_t_dw below): the accurate double
// rows share it.
inline TriangleHitsD8 segura_feito_accurate_d(const Rays8& r, const Triangles8& s, const PlaneT8& plane) {
  TriangleHitsD8 h;
  detail::segura_feito_accurate_d<simd8::Native>(r, s, &plane, h);
  return h;
}
inline TriangleHitsD8 badouel_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::badouel_t<simd8::Native, double>(r, s, h);
  return h;
}
inline TriangleHitsD8 watertight_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::watertight_d<simd8::Native, false>(r, s, nullptr, h);
  return h;
}
inline TriangleHitsD8 watertight_accurate_d(const Rays8& r, const Triangles8& s) {
  TriangleHitsD8 h;
  detail::watertight_d<simd8::Native, true>(r, s, nullptr, h);
  return h;
}
inline TriangleHitsD8 watertight_accurate_d(const Rays8& r, const Triangles8& s, const PlaneT8& plane) {
  TriangleHitsD8 h;
  detail::watertight_d<simd8::Native, true>(r, s, &plane, h);
  return h;
}
// Lane i is triangle::plane_t_dw<double>(widen(ray i), widen(triangle i)).x.
inline PlaneT8 plane_t_dw(const Rays8& r, const Triangles8& s) {
  PlaneT8 p;
  simd8::Native::stored(p.x, detail::plane_t_dw8<simd8::Native>(r, s));
  return p;
}
// Lane i is triangle::M<float>(ray i, triangle i).
inline TriangleHits8 segura_feito(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::segura_feito_t<simd8::Native, float>(r, s, h);
  return h;
}
inline TriangleHits8 badouel(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::badouel_t<simd8::Native, float>(r, s, h);
  return h;
}
}  // namespace triangle

}  // inline namespace avx2 / portable
}  // namespace isect::batch8
