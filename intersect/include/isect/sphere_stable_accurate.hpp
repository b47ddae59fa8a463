// isect/sphere_stable_accurate.hpp — the accurate rung of the stable sphere test: float (or
// double) input, Haines et al.'s stable form computed in double, each root certified within one
// ULP or recomputed in double-word arithmetic.
//
// Precision contract
// - Decision: exactly sphere::stable<double> on the input converted to double (exact), the range
//   test aside: the same f = o - c, a, b, Hearn–Baker discriminant disc = a (r^2 - l.l), c = f.f
//   - r^2, the same misses (disc < 0, overflow, r <= 0, NaN/Inf). With double roundoff the
//   discriminant's error is ~a [2 gamma(13) |f||l| + ...] (docs/bounds/sphere.md with u = 2^-53), so
//   a float sphere is missed only by rays within ~2^-50 relative of its tangent cone, at any D/r
//   a float input can express.
// - t: each root, t0 <= t1 (c/q and q/a, q = -(b + sign(b) sqrt(disc))), is kept as the double
//   value rounded to T when the test of docs/bounds/accurate.md ("stable_accurate") proves it
//   within one float ULP of the correctly rounded root; otherwise (and always for T = double) both
//   roots are recomputed in double-word arithmetic from the exact f (two_sum) and certified there
//   (flag kCertifiedT). Uncertified, reported as the double-word value: rays tangent to ~2^-50
//   relative (the root's condition is 1/sqrt(disc)), and disc < 0 in double words where double
//   said >= 0 (then the double-word tangent point). The cases the float method loses — a huge
//   ground sphere seen from near its surface (c = f.f - r^2 cancels, and f = o - c itself is
//   inexact in double when o and c differ by 2^29 in scale), small spheres far away — pass through
//   the double-word path and are certified.
// - The reported t is the first root whose unrounded value (double, or the double word's high
//   part) passes accurate::in_range (origin inside: the exit root). A zero t is +0.
// - Invalid input: NaN/Inf anywhere, zero direction, tmin > tmax: miss. r <= 0 or NaN: miss.
//   Overflow in double (double input only): miss. Never a NaN t, never outside [tmin, tmax].
// - Batched twin: batch8::sphere::stable_accurate (batch8_accurate.hpp), bit-identical.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

#include <glm/geometric.hpp>

#include "isect/certified_t.hpp"
#include "isect/double_word.hpp"
#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::sphere {

namespace detail {

// The double roots' test (docs/bounds/accurate.md, "stable_accurate"): from the computed a, f.f,
// l.l, disc, sqrt(disc), q and c, the bounds e_c >= |c - c_exact| and e_q >= |q - q_exact| sqrt(disc)
// and whether the near root c/q and the far root q/a are each within one float ULP. Strict
// comparisons: false for NaN or infinite values (and for sqrt(disc) = 0).
// The constants, in units of u = 2^-53, are the derived first-order coefficients (18, 5, 243 u and
// 4 for e_disc, 4 and 2 for e_q, 5 and 1 for e_c) plus 1/4 (2^-45 = 256 u for the 243 u), which
// covers their higher-order terms and the roundings of this evaluation. Shared with the batched
// twin (batch8_accurate.hpp), so both perform the same operations.
// No input makes a halved constant (or k doubled) certify a root more than one ULP off: the test
// then passes errors below 2^-25 at most, and two ULPs need 2^-24 (the tolerance 2^-26 is kept
// for the range contract, docs/bounds/accurate.md "Why k").
struct StAccConst {
  static constexpr double u = 0x1p-53;
  static constexpr double disc_lf = 18.25, disc_ll = 5.25, disc_ff = 0x1p-45, disc_disc = 4.25;
  static constexpr double q_fd = 4.25 * u, q_qs = 2.25 * u;
  static constexpr double c_ff = 5.25 * u, c_c = 1.25 * u;
  // Lemma U's 2^-26 (1 - 2^-52) less the final roundings: a root whose two relative errors sum
  // below k is within (k + 3u) (1 + 2^-25) < 2^-26 (1 - 2^-52) of its double value.
  static constexpr double k = 0x1p-26 - 0x1p-44;
};
struct StAccBounds {
  double e_c, e_q, qs;  // qs = |q| sqrt(disc): the near test is e_c qs + e_q |c| < k |c| qs
};
inline StAccBounds st_acc_bounds(double a, double ff, double ll, double disc, double sq, double q, double c) {
  using K = StAccConst;
  const double fd = std::sqrt(ff * a);  // >= |f||d| (1 - 5u): inside the 1/4
  const double lf = std::sqrt(ll * ff);
  const double e_disc = ((a * ((K::disc_lf * lf + K::disc_ll * ll) + K::disc_ff * ff)) + K::disc_disc * disc) * K::u;
  const double qs = std::fabs(q) * sq;
  const double e_q = ((fd * K::q_fd) * sq + e_disc) + qs * K::q_qs;  // (error of q) * sqrt(disc)
  const double e_c = ff * K::c_ff + std::fabs(c) * K::c_c;
  return {e_c, e_q, qs};
}
struct StAccCert {
  bool near_ok, far_ok;
};
inline StAccCert st_acc_certified(double a, double ff, double ll, double disc, double sq, double q, double c) {
  const StAccBounds e = st_acc_bounds(a, ff, ll, disc, sq, q, c);
  const double ac = std::fabs(c), k = StAccConst::k;
  return {(e.e_c * e.qs + e.e_q * ac) < (k * ac) * e.qs, e.e_q < k * e.qs};
}

// Both roots in double-word arithmetic, ordered, each certified.
template <class T> struct StAccRoots {
  T t0 = 0, t1 = 0;
  double x0 = 0, x1 = 0;  // the double words' high parts (the range test reads them)
  bool c0 = false, c1 = false;
};
template <class T> StAccRoots<T> st_acc_roots_dw(const Ray<T>& ray, const Sphere<T>& s) {
  using dw::DW;
  const double o[3] = {double(ray.o.x), double(ray.o.y), double(ray.o.z)};
  const double d[3] = {double(ray.d.x), double(ray.d.y), double(ray.d.z)};
  const double cen[3] = {double(s.c.x), double(s.c.y), double(s.c.z)};
  const double r = double(s.r);
  DW f[3];
  for (int i = 0; i < 3; ++i) f[i] = dw::exact_sum(o[i], -cen[i]);
  const DW a = dw::add(dw::add(dw::exact_prod(d[0], d[0]), dw::exact_prod(d[1], d[1])), dw::exact_prod(d[2], d[2]));
  const DW b = dw::add(dw::add(dw::mul(f[0], d[0]), dw::mul(f[1], d[1])), dw::mul(f[2], d[2]));
  const DW ff = dw::add(dw::add(dw::mul(f[0], f[0]), dw::mul(f[1], f[1])), dw::mul(f[2], f[2]));
  const DW rr = dw::exact_prod(r, r);
  const DW c = dw::sub(ff, rr);
  DW disc = dw::sub(dw::mul(b, b), dw::mul(a, c));
  if (disc.hi < 0) disc = {0, 0};  // double decided a hit; the double-word tangent point
  const DW sq = dw::sqrt(disc);
  const DW q = dw::neg(dw::add(b, b.hi < 0 ? dw::neg(sq) : sq));
  StAccRoots<T> out;
  if (q.hi == 0) return out;  // b == 0 and disc == 0: the double root 0, uncertified
  DW tn = dw::div(c, q), tf = dw::div(q, a);
  // Bounds with gamma'(k) (double_word.hpp), from the high parts, times the margin below.
  const double bm = (std::fabs(f[0].hi * d[0]) + std::fabs(f[1].hi * d[1])) + std::fabs(f[2].hi * d[2]);
  const double e_b = dw::gamma_dw(3) * bm;
  const double e_c = dw::gamma_dw(4) * (ff.hi + rr.hi);
  const double e_disc = dw::gamma_dw(8) * (bm * bm + a.hi * (ff.hi + rr.hi));
  const double e_sq = sq.hi > 0 ? e_disc / sq.hi + dw::gamma_dw(1) * sq.hi : INFINITY;
  const double e_q = e_b + e_sq + dw::gamma_dw(1) * std::fabs(q.hi);
  const double rel_q = e_q / std::fabs(q.hi);
  const double rel_n = e_c / std::fabs(c.hi) + rel_q + dw::gamma_dw(1);
  const double rel_f = rel_q + dw::gamma_dw(3);
  // What the evaluation from high parts and the quotients' second-order terms need
  // (docs/bounds/accurate.md, "Sphere roots"): 1 + 3.01 * 2^-26 + 25u for float, 1 + 26u for double.
  constexpr double margin = std::is_same_v<T, float> ? 1 + 0x1p-22 : 1 + 0x1p-46;
  auto cert = [](const DW& t, double rel) {
    double e = rel * std::fabs(t.hi);
    // Float rounds t.hi, so |t.lo| is added (before the margin, which covers that sum's rounding);
    // double reports t.hi = RN(t.hi + t.lo), the double word correctly rounded: no |lo| (as in
    // triangle_plane_t.hpp; docs/bounds/accurate.md, "Why double adds no |lo|").
    if constexpr (std::is_same_v<T, float>) e += std::fabs(t.lo);
    e *= margin;
    return std::isfinite(t.hi) && std::isfinite(e) && accurate::within_one_ulp<T>(t.hi, e);
  };
  bool cn = cert(tn, rel_n), cf = cert(tf, rel_f);
  if (tn.hi > tf.hi) {
    std::swap(tn, tf);
    std::swap(cn, cf);
  }
  out.t0 = dw::round_to<T>(tn);
  out.t1 = dw::round_to<T>(tf);
  out.x0 = tn.hi;
  out.x1 = tf.hi;
  // Magnitudes within double's comfortable range (always, for float input).
  auto ok = [](double x) { return x == 0 || (std::fabs(x) >= 0x1p-300 && std::fabs(x) <= 0x1p300); };
  bool ranges = ok(r);
  for (int i = 0; i < 3; ++i) ranges = ranges && ok(f[i].hi) && ok(d[i]);
  out.c0 = ranges && cn;
  out.c1 = ranges && cf;
  return out;
}

}  // namespace detail

template <class T> SphereHit<T> stable_accurate(const Ray<T>& ray, const Sphere<T>& s) {
  SphereHit<T> miss;
  if (!valid_ray(ray) || !all_finite(s.c) || !std::isfinite(s.r) || !(s.r > T(0))) return miss;
  const vec3<double> d(ray.d);
  const vec3<double> f = vec3<double>(ray.o) - vec3<double>(s.c);
  const double r = double(s.r);
  const double a = glm::dot(d, d);
  if (!(a > 0) || !std::isfinite(a)) return miss;
  const double b = glm::dot(f, d);
  const vec3<double> l = f - (b / a) * d;
  const double ll = glm::dot(l, l);
  const double rr = r * r;
  const double disc = a * (rr - ll);
  if (!(disc >= 0) || !std::isfinite(disc)) return miss;
  const double ff = glm::dot(f, f);
  const double c = ff - rr;
  if (!std::isfinite(c)) return miss;
  const double sq = std::sqrt(disc);
  const double q = -(b + std::copysign(sq, b));
  double t0 = 0, t1 = 0;
  bool c0 = false, c1 = false;
  if (q != 0) {
    t0 = c / q;
    t1 = q / a;
    if constexpr (std::is_same_v<T, float>) {
      const detail::StAccCert k = detail::st_acc_certified(a, ff, ll, disc, sq, q, c);
      c0 = k.near_ok;
      c1 = k.far_ok;
    }
    if (t0 > t1) {
      std::swap(t0, t1);
      std::swap(c0, c1);
    }
  }
  detail::StAccRoots<T> dwr;
  bool have_dw = false;
  // Root k as (unrounded value, T value): the double root, or the double word's.
  auto root = [&](int k, double& x) {
    if (k == 0 ? c0 : c1) {
      x = k == 0 ? t0 : t1;
      return T(x);
    }
    if (!have_dw) {
      dwr = detail::st_acc_roots_dw(ray, s);
      have_dw = true;
    }
    x = k == 0 ? dwr.x0 : dwr.x1;
    return k == 0 ? dwr.t0 : dwr.t1;
  };
  double x = 0;
  const T r0 = root(0, x);
  if (accurate::in_range(x, ray.tmin, ray.tmax)) return {true, r0 + T(0)};  // + 0: a zero t is +0
  const T r1 = root(1, x);
  if (accurate::in_range(x, ray.tmin, ray.tmax)) return {true, r1 + T(0)};
  return miss;
}

}  // namespace isect::sphere
