// oracle/src/quadratic.hpp — exact arithmetic in Q(sqrt D) for the roots of one quadratic, their
// correct rounding (MPFR, Ziv's strategy), and a small outward-rounded double interval type for the
// filters. Private to oracle/src (spheres, patches).
//
// Every quantity the sphere and patch oracles compare is a rational function of one root of a
// quadratic with rational coefficients, i.e. an element p + s*sqrt(D) of the field Q(sqrt D).
// Signs in that field are decided exactly (compare squares with signs), so every decision is exact;
// only the final rounding of t, u, v needs MPFR.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "filter.hpp"
#include "isect/types.hpp"

namespace isect::oracle::detail {

// Inputs the sphere and patch oracles call `invalid`: a NaN anywhere, an infinity other than
// tmax = +inf, or a zero direction. (tmin > tmax is an empty range: a miss, not invalid.)
inline bool ray_invalid(const Ray<float>& r) {
  using std::isfinite;
  if (!isfinite(r.o.x) || !isfinite(r.o.y) || !isfinite(r.o.z)) return true;
  if (!isfinite(r.d.x) || !isfinite(r.d.y) || !isfinite(r.d.z)) return true;
  if (!isfinite(r.tmin) || std::isnan(r.tmax) || r.tmax == -HUGE_VALF) return true;
  return r.d.x == 0 && r.d.y == 0 && r.d.z == 0;
}

inline mpq_class q_of(float x) { return mpq_class(static_cast<double>(x)); }

// (P + S*sqrt(D)) / Q with integers P, S and Q > 0, for the integer D of the Field it came from.
// Kept unreduced (no gcd per operation, which dominated the cost of canonical mpq arithmetic);
// only divisions reduce by the common gcd.
struct QExt {
  mpz_class P = 0, S = 0, Q = 1;
};

class Field {
 public:
  // D >= 0 rational. Internally sqrt(D) = sqrt(Dn*Dd)/Dd with an integer radicand; when that is a
  // perfect square, sqrt(D) is folded into P and every S stays 0.
  explicit Field(const mpq_class& D);

  QExt rational(const mpq_class& p) const { return QExt{p.get_num(), 0, p.get_den()}; }
  // p + s*sqrt(D)
  QExt make(const mpq_class& p, const mpq_class& s) const;

  QExt add(const QExt& a, const QExt& b) const;
  QExt sub(const QExt& a, const QExt& b) const { return add(a, neg(b)); }
  QExt neg(const QExt& a) const { return QExt{-a.P, -a.S, a.Q}; }
  QExt mul(const QExt& a, const QExt& b) const;
  QExt mul(const QExt& a, const mpq_class& q) const {
    return QExt{a.P * q.get_num(), a.S * q.get_num(), a.Q * q.get_den()};
  }
  // b != 0 (checked: throws std::domain_error)
  QExt div(const QExt& a, const QExt& b) const;

  int sign(const QExt& a) const;  // of P + S sqrt(R), since Q > 0
  int cmp(const QExt& a, const QExt& b) const { return sign(sub(a, b)); }
  int cmp(const QExt& a, const mpq_class& q) const { return sign(sub(a, rational(q))); }
  bool is_zero(const QExt& a) const { return sgn(a.P) == 0 && sgn(a.S) == 0; }

  // Correct rounding to nearest-even (subnormals included). Irrational values by Ziv's loop.
  float round32(const QExt& a) const;
  double round64(const QExt& a) const;

 private:
  mpz_class R_;     // the integer radicand Dn*Dd (so sqrt(D) = sqrt(R)/Dd)
  mpz_class Dd_;    // D's denominator
  mpz_class root_;  // sqrt(R) when R is a perfect square
  bool square_ = false;
};


// ---- The filters' interval arithmetic -------------------------------------------------------
// Each operation rounds to nearest and then steps the result one ulp outward on each side
// (down(x) = pred(x), up(x) = succ(x) of filter.hpp, subnormals included; see
// docs/oracle-exact.md): a rounded result is within half an ulp of the exact one, so the interval
// always contains the exact result of the operation on any values of the operands. Infinite or NaN
// bounds make every certainty test below fail (the filter then falls back).
// One ulp is the least step that encloses (half an ulp is not a double), so no step is looser than
// the arithmetic needs. Killing tests (scripts/mutants.list): the product's step (near-tangent
// rays, tests/oracle/sphere.cpp), the quotient's upper step (tests/oracle/sphere.cpp), the sum's
// step and its exactness check, the product's 53-bit exactness check and the square root's steps
// (tests/oracle/interval_steps.cpp: inputs where one operation rounds, everything around it is
// exact, and the exact t is a float32 rounding boundary plus or minus that rounding). sqr's steps
// have none, and cannot matter where it is called: its operands (differences, sums and products
// of the filters) are either points, which take the product's path, or the result of a stepped
// operation, whose ends lie at least half an ulp beyond the exact value; squaring moves such an
// end by at least |x| ulp(x) >= ulp(x^2) / 2, which covers the rounding of the square (and an end
// at 0 is exact). A kill would need an operand with an exact end, which no caller makes.

struct Iv {
  double lo = 0, hi = 0;
  static Iv point(double x) { return Iv{x, x}; }  // an exact double (every float is one)
  bool certainly_pos() const { return lo > 0; }
  bool certainly_neg() const { return hi < 0; }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi); }
  bool is_point() const { return lo == hi; }
  bool is_zero() const { return lo == 0 && hi == 0; }
};

// Sums and products of two exact values stay exact (a point) when TwoSum, or the significands'
// widths, show no rounding happened: planar and axis-aligned
// inputs then give exact zeros the filter can rely on. Division: b must not contain 0 (else the
// result is [-inf, inf]); sqrt_iv takes the non-negative part of its argument.
// The filters are chains of these operations: always inlined (a call each was a third of the
// patch filter's time).
#define ISECT_IV_INLINE inline __attribute__((always_inline))

inline Iv operator-(Iv a) { return Iv{-a.hi, -a.lo}; }
// Significant bits of a normal double (53 minus trailing zeros of the significand); 64 for
// zero, subnormals, Inf and NaN, so they never pass the exactness test below.
inline int sig_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, 8);
  const std::uint64_t e = (b >> 52) & 0x7ff;
  if (e == 0 || e == 0x7ff) return 64;
  const std::uint64_t m = (b & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
  return 53 - __builtin_ctzll(m);
}

// TwoSum (Knuth): s + e == a + b exactly when nothing overflows.
inline bool exact_sum(double a, double b, double* s) {
  *s = a + b;
  if (!std::isfinite(*s)) return false;
  double bb = *s - a;
  double e = (a - (*s - bb)) + (b - bb);
  return e == 0;
}

ISECT_IV_INLINE Iv operator+(Iv a, Iv b) {
  double s;
  if (a.is_point() && b.is_point() && exact_sum(a.lo, b.lo, &s)) return Iv::point(s);
  return Iv{down(a.lo + b.lo), up(a.hi + b.hi)};
}

ISECT_IV_INLINE Iv operator-(Iv a, Iv b) { return a + (-b); }

ISECT_IV_INLINE Iv operator*(Iv a, Iv b) {
  if (a.is_zero() || b.is_zero()) return Iv::point(0);
  if (a.is_point() && b.is_point()) {
    // Exact when the two significands together fit in 53 bits and the product is far from
    // underflow and overflow (cheaper than TwoProduct: std::fma is a library call without -mfma).
    double p = a.lo * b.lo;
    if (sig_bits(a.lo) + sig_bits(b.lo) <= 53 && std::fabs(p) >= 0x1p-960 && std::fabs(p) <= 0x1p960)
      return Iv::point(p);
  }
  // All four end products, no sign branches (data-dependent branches mispredict in the filters).
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  if (std::isnan(p1 + p2 + p3 + p4)) {  // a NaN product (or inf - inf: give up as well)
    double n = std::numeric_limits<double>::quiet_NaN();
    return Iv{n, n};
  }
  const double lo = std::min(std::min(p1, p2), std::min(p3, p4));
  const double hi = std::max(std::max(p1, p2), std::max(p3, p4));
  return Iv{down(lo), up(hi)};
}

ISECT_IV_INLINE Iv operator/(Iv a, Iv b) {
  if (!(b.lo > 0 || b.hi < 0)) {
    double inf = std::numeric_limits<double>::infinity();
    return Iv{-inf, inf};
  }
  if (a.is_point() && b.is_point() && sig_bits(b.lo) == 1) {
    // A division by a power of two is exact unless it underflows (or overflows): keep the point,
    // so that an exact t converts to float32 by one correct rounding (ties included).
    const double q = a.lo / b.lo;
    // (A zero quotient stays an interval: the exact path rounds an exact 0 to +0, and 0 / -1 is -0.)
    if (std::fabs(q) >= 0x1p-1022 && std::fabs(q) <= 0x1p1023) return Iv::point(q);
  }
  double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) {
    double n = std::numeric_limits<double>::quiet_NaN();
    return Iv{n, n};
  }
  return Iv{down(std::min(std::min(p1, p2), std::min(p3, p4))),
            up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}

ISECT_IV_INLINE Iv sqr(Iv a) {
  if (a.is_point()) return a * a;  // keeps exact squares exact
  double l = std::fabs(a.lo), h = std::fabs(a.hi);
  if (std::isnan(l) || std::isnan(h)) return Iv{l + h, l + h};
  double mx = std::max(l, h);
  double mn = (a.lo <= 0 && a.hi >= 0) ? 0.0 : std::min(l, h);
  return Iv{std::max(0.0, down(mn * mn)), up(mx * mx)};
}

inline Iv sqrt_iv(Iv a) {
  double l = a.lo > 0 ? a.lo : 0.0;
  double h = a.hi > 0 ? a.hi : 0.0;
  if (std::isnan(a.lo) || std::isnan(a.hi)) return Iv{a.lo + a.hi, a.lo + a.hi};
  // sqrt is correctly rounded, so widening by one ulp encloses it.
  return Iv{std::max(0.0, down(std::sqrt(l))), up(std::sqrt(h))};
}

inline bool lt(Iv a, Iv b) { return a.hi < b.lo; }  // certainly a < b

// A double interval rounds to one float32 when both ends do (round to nearest is monotone).
// Compared bit for bit: -0 and +0 are different answers (an enclosure of an exact 0 straddles 0).
inline bool one_f32(Iv a) {
  if (!a.finite()) return false;
  const float lo = static_cast<float>(a.lo), hi = static_cast<float>(a.hi);
  return lo == hi && std::signbit(lo) == std::signbit(hi);
}

}  // namespace isect::oracle::detail
