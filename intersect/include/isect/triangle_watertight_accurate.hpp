// isect/triangle_watertight_accurate.hpp — the accurate rung of watertight: float (or double)
// input, Woop, Benthin & Wald's test computed in double, t certified within one ULP.
//
// Precision contract
// - Decision: exactly triangle::watertight<double> on the input converted to double (exact), the
//   range test aside: the same axes, shear, edge functions, sign test and, where an edge function
//   is 0 or something overflows, the same exact fallback (Kahan's difference of products). So the
//   guarantee of triangle_watertight.hpp holds with double's vertex displacement,
//   |P̂x - Px| <= gamma_double(5) (|P'kx| + |Sx P'kz|): a ray through a shared edge or vertex hits at
//   least one triangle of the group (contract flag kWatertight), with the exceptions listed there
//   (a sheared coordinate overflowing, det == 0, and each triangle's own range test).
// - t: within one ULP (of T) of the correctly rounded t of the exact ray-plane intersection (flag
//   kCertifiedT). For T = float the double t (t = T' (Sz r), as in watertight) is kept when the
//   test of docs/bounds/accurate.md ("watertight_accurate") proves it within one float ULP:
//       (|Sz| diam + |t|) (diam + |t| |d_kz| 2^-23)^2 < 2^17 |t| |det|,
//   diam the triangle's extent (the largest over the axes of max - min of its vertices'
//   coordinates, in float). It fails for rays grazing the plane (|det| small against diam^2),
//   origins close to the plane (t small against the triangle's size: self-intersection) and
//   triangles much smaller than their distance's rounding (diam below ~2^-31 of |t d|); then, and
//   always for T = double, t is recomputed by triangle::plane_t_dw (double-word arithmetic), which
//   certifies it unless the ray is parallel to the plane or the origin on it to ~2^-100 relative
//   (then the double-word value is reported, uncertified; see triangle_plane_t.hpp).
// - u, v: the double u = V r, v = W r rounded to T (the bound of docs/bounds/triangle.md with
//   double roundoff, plus one rounding).
// - Range: decided on the unrounded value (the double t, or the double word's high part), which
//   is within 2^-26 relative of the exact t (accurate::in_range): an exact t outside [tmin, tmax]
//   by more than that is a miss; the reported t lies in [tmin, tmax].
// - Degenerate triangle (det == 0 after shearing in double) -> miss. NaN/Inf input, zero
//   direction, tmin > tmax (valid_ray): miss. Never a NaN t; a hit has finite t, u, v.
// - Batched twins: batch8::triangle::watertight_accurate (batch8_accurate.hpp) for float,
//   batch8::triangle::watertight_accurate_d (batch8_double.hpp) for double on float input; bit-identical.
// - Cost: about twice the float method's operations in double, plus the test; the double-word
//   recomputation (~300 operations) on the lanes the test rejects.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "isect/certified_t.hpp"
#include "isect/fp.hpp"
#include "isect/triangle_plane_t.hpp"
#include "isect/triangle_watertight.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

namespace detail {

// The triangle's extent in T: max over the axes of (max - min) of the three vertices (min/max as
// vminps/vmaxps; the batched kernel does the same operations).
template <class T> inline T wt_acc_diam(const Triangle<T>& t) {
  auto ext = [](T a, T b, T c) { return wt_max(wt_max(a, b), c) - wt_min(wt_min(a, b), c); };
  return wt_max(wt_max(ext(t.a.x, t.b.x, t.c.x), ext(t.a.y, t.b.y, t.c.y)), ext(t.a.z, t.b.z, t.c.z));
}

// The one-float-ULP test of the double t (docs/bounds/accurate.md, "watertight_accurate"). The
// per-ray factors: asz = |Sz|, cz = |d_kz| 2^-23 (exact). Strict: false for an infinite or NaN t.
// 2^17 is the largest power of two the proof supports (it bounds the error by 2^-26.27 |t|, under
// the one-ULP tolerance K ~ 2^-26; 2^18 would allow 2^-25.2): no input is known that a larger
// constant would certify wrongly, the proof's worst case needs every rounding at its bound at once.
// And none could: doubled, the proven error stays below 2^-25 and a t rounded more than one ULP off
// is 2^-24 away (docs/bounds/accurate.md, "The one-ULP test"). kWtAccFar = 2^-23 is q's weight
// of |t| |d_kz|, the shear's share of M; halved, the implied bounds on ŵ^2 and ε double at most, and
// the error bound with them. Both constants are read by the batched twin too.
constexpr double kWtAccCert = 0x1p17, kWtAccFar = 0x1p-23;
inline bool wt_acc_certified(double t, double det, double asz, double cz, double diam) {
  const double at = std::fabs(t);
  const double q = diam + at * cz;
  const double p = asz * diam + at;
  return p * (q * q) < (at * std::fabs(det)) * kWtAccCert;
}

// A hit when x (the unrounded t) passes the range test (accurate::in_range); t is RN_T(x).
template <class T> inline TriangleHit<T> wt_acc_result(const Ray<T>& ray, double x, T t, double u, double v) {
  if (!accurate::in_range(x, ray.tmin, ray.tmax)) return {};
  return {true, t, T(u), T(v)};
}

// The t of a hit whose double t did not pass the test (or T = double): the double-word plane t,
// or the method's own t where the plane t does not exist in double words (D == 0). With its
// unrounded value (the double word's high part).
template <class T> inline PlaneT<T> wt_acc_refined_t(const Ray<T>& ray, const Triangle<T>& tri, double t) {
  PlaneT<T> p = plane_t_dw(ray, tri);
  if (std::isnan(p.x)) {
    p.x = t;
    p.t = T(t);
  }
  return p;
}

template <class T> inline Ray<double> wt_acc_widen(const Ray<T>& r) {
  return {vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
}
template <class T> inline Triangle<double> wt_acc_widen(const Triangle<T>& t) {
  return {vec3<double>(t.a), vec3<double>(t.b), vec3<double>(t.c)};
}

// An edge function exactly 0 (or NaN), or det or t not finite: watertight<double>'s exact fallback.
template <class T> ISECT_WT_COLD TriangleHit<T> wt_acc_slow(const Ray<T>& ray, const Triangle<T>& tri);

}  // namespace detail

template <class T> TriangleHit<T> watertight_accurate(const Ray<T>& ray, const Triangle<T>& tri) {
  if (!valid_ray(ray) || !all_finite(tri.a) || !all_finite(tri.b) || !all_finite(tri.c)) return {};
  const Ray<double> r = detail::wt_acc_widen(ray);
  const detail::WtEdges<double> e = detail::wt_edges(r, detail::wt_acc_widen(tri));
  const double U = e.U, V = e.V, W = e.W;
  // watertight<T>'s sign test in one value (see there).
  const double g = detail::wt_max(detail::wt_min(detail::wt_min(U, V), W), -detail::wt_max(detail::wt_max(U, V), W));
  if (g < 0) return {};
  if (!(g > 0)) return detail::wt_acc_slow(ray, tri);
  const detail::Sheared<double>& s = e.s;
  const double det = (U + V) + W;
  const double tn = (U * s.az + V * s.bz) + W * s.cz;
  const double inv = 1 / det;
  const double t = tn * (e.sz * inv);
  const bool finite = (unsigned(std::fabs(det) <= std::numeric_limits<double>::max()) &
                       unsigned(std::fabs(t) <= std::numeric_limits<double>::max())) != 0;
  if (!finite) return detail::wt_acc_slow(ray, tri);
  if constexpr (std::is_same_v<T, float>) {
    const double dkz = detail::wt_at(r.d, detail::wt_axes(r.d).z);
    if (detail::wt_acc_certified(t, det, std::fabs(e.sz), std::fabs(dkz) * detail::kWtAccFar, double(detail::wt_acc_diam(tri))))
      return detail::wt_acc_result(ray, t, T(t), V * inv, W * inv);
  }
  const PlaneT<T> p = detail::wt_acc_refined_t(ray, tri, t);
  return detail::wt_acc_result(ray, p.x, p.t, V * inv, W * inv);
}

namespace detail {
template <class T> TriangleHit<T> wt_acc_slow(const Ray<T>& ray, const Triangle<T>& tri) {
  // watertight<double>'s exact fallback decides, over an unbounded range (the range test is on
  // the certified t below). The shear is recomputed (the same operations and values), as in
  // watertight's wt_slow.
  Ray<double> unbounded = wt_acc_widen(ray);
  const WtEdges<double> e = wt_edges(unbounded, wt_acc_widen(tri));
  unbounded.tmin = -std::numeric_limits<double>::infinity();
  unbounded.tmax = std::numeric_limits<double>::infinity();
  const TriangleHit<double> h = wt_fallback(e.s, e.sz, e.U, e.V, e.W, unbounded);
  if (!h.hit) return {};
  const PlaneT<T> p = wt_acc_refined_t(ray, tri, h.t);
  return wt_acc_result(ray, p.x, p.t, h.u, h.v);
}
}  // namespace detail

}  // namespace isect::triangle
