// oracle/src/filter.hpp — small double-precision tools of the triangle/box filters (see
// docs/oracle-filter.md for the error analysis). Private to oracle/src.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "isect/types.hpp"

namespace isect::oracle::detail {

// The bound on the error of a quantity whose monomials carry at most k roundings, per unit of its
// magnitude sum evaluated from the rounded leaves: |x^ - x| <= fl(err_coeff(k) * P^).
// gamma(k) <= k u (1 + 1.01 k u) bounds the roundings (Higham, Lemma 3.1); P^ is below the exact P
// by at most (1 - u)^-3 (1 - gamma(7))^-1 <= 1 + 11u (three rounded leaves per monomial, seven
// roundings in P^ itself), and the final product loses one more u: together below 1 + 24u for
// k <= 11 (1 + 23.2u), which the factor 1 + 2^-48 covers, the least power of two above 24u: a
// larger one only loosens the bound, by a part of itself no input can tell (docs/oracle-filter.md).
// k u (1 + 2^-48) is exact in double (at most 4 + 48 significant bits), so nothing else is rounded.
// A sign test needs one rounding fewer: the last operation's rounding cannot carry a value across
// a double bound (monotone rounding), so the triangle filter tests signs with c_(k-1) and encloses
// values with c_k (docs/oracle-filter.md, "The last rounding of a sign test").
// Not halvable by proof. A wrong sign needs the computed value on the wrong side of zero by more
// than the divided bound: every rounding of the leaves, products and sums near its worst and
// aligned while the exact value is zero. Rays through a vertex with the leaves rounding
// (scripts/triangle-filter-edges.cpp) reach 0.585 of c_6 P^ for the triangle's weights and 0.411
// of c_8 for its range test; tests/oracle/triangle_filter_edges.cpp pins them, so a halved weight
// bound or a quartered range bound fails there. The other bounds (den, T, the enclosures) have no
// known killing input; why, in docs/oracle-filter.md, "Why not less".
constexpr double err_coeff(int k) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  return k * u * (1 + 0x1p-48);
}

// One step outward after a round-to-nearest operation gives a safe bound on its exact result.
// The step works on the bits (std::nextafter is an out-of-line libm call, far too slow here); the
// same results as nextafter towards -inf / +inf for every finite x; infinities and NaN pass through.
inline double up(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, 8);
  // Selects, not branches (the signs are data): away from zero for x > 0, towards it for x < 0.
  std::uint64_t n = std::int64_t(b) >= 0 ? b + 1 : b - 1;
  n = x == 0 ? std::uint64_t(1) : n;                                    // +-0 -> the smallest subnormal
  n = x < std::numeric_limits<double>::infinity() ? n : b;              // +inf and NaN pass through
  std::memcpy(&x, &n, 8);
  return x;
}
inline double down(double x) { return -up(-x); }

// An enclosure [lo, hi] of an exact real.
struct Interval {
  double lo, hi;
};

// The outward steps are what the proof needs (ne and me exceed the proven error bounds by about
// 2^-51 of themselves, less than half an ulp of the ends); no test kills them: a kill needs the exact
// quotient within a few ulps of an end, i.e. the errors of n and m at their whole bound at once
// (docs/oracle-filter.md, "Why not less").
// Enclosure of n / m for n in [nv - ne, nv + ne] and m in [mv - me, mv + me], mv > 0; the whole
// line when m's enclosure reaches 0 (the triangle filter certifies den's sign with a smaller bound
// than its enclosure's, so mv - me <= 0 can happen).
inline Interval quotient(double nv, double ne, double mv, double me) {
  const double n_lo = down(nv - ne), n_hi = up(nv + ne);
  const double m_lo = down(mv - me), m_hi = up(mv + me);
  if (!(m_lo > 0)) return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return {down(n_lo / (n_lo >= 0 ? m_hi : m_lo)), up(n_hi / (n_hi >= 0 ? m_lo : m_hi))};
}

// Rounding to float32 is monotone: when both ends of an enclosure round to the same float, so does
// every value inside it. "The same" is bitwise: an enclosure straddling 0 ends in -0 and +0 and
// proves nothing about the sign of a tiny t (the exact path rounds a tiny negative t to -0).
// A point enclosure [0, 0] is an exact zero, which the exact path rounds to +0.
inline bool rounds_to_one_float(const Interval& i, float& out) {
  const float a = static_cast<float>(i.lo), b = static_cast<float>(i.hi);
  std::uint32_t ba, bb;
  std::memcpy(&ba, &a, 4);
  std::memcpy(&bb, &b, 4);
  if (ba != bb) return false;
  out = (i.lo == 0 && i.hi == 0) ? 0.0f : a;
  return true;
}

// ---- the small-grid stage ---------------------------------------------------------------------
//
// When every input is an integer multiple of 2^lo of magnitude below 2^hi with hi - lo small, the
// double evaluation is exact (every intermediate is an integer multiple of a power of two with
// fewer than 53 significant bits), so the signs are exact, zeros included, and the filter can
// decide edges, vertices, parallel and coplanar rays itself. docs/oracle-filter.md gives the bounds.

// Whether values (floats, widened) are integer multiples of 2^lo with every |x| < 2^hi for some
// hi - lo <= bits: the largest magnitude gives hi (its exponent plus one), and x is a multiple of
// 2^lo = 2^(hi - bits) exactly when adding and subtracting C = 1.5 2^(52 + lo) returns x (C's ulp is
// 2^lo, |x| < 2^(lo + bits) keeps x + C in C's binade, and the subtraction is exact). No bit of any
// input needs reading (an earlier form took each input's lowest and highest set bit, a third of the
// grid stage's time). Zeros are multiples of everything; all zero is on every grid.
// grid_rounder is C for the largest magnitude m > 0 (a float); the triangle's on_small_grid
// (triangle.cpp) takes the maximum and runs the 15 tests.
inline double grid_rounder(double m, int bits) {
  std::uint64_t b;
  std::memcpy(&b, &m, 8);
  const int hi = int((b >> 52) & 0x7ff) - 1022;  // m in [2^(hi-1), 2^hi): m is a float, a normal double
  const std::uint64_t cb = (std::uint64_t(52 + hi - bits + 1023) << 52) | (std::uint64_t(1) << 51);
  double c;
  std::memcpy(&c, &cb, 8);
  return c;
}

// The float32 nearest to n / d (ties to even), given q = fl(n / d) with n, d exact doubles and no
// underflow. q is within half a double ulp of n / d, so only when q is exactly halfway between two
// floats can the conversion of q differ from the rounding of n / d; then the exact residual
// q d - n (representable, computed exactly by the FMA) tells on which side n / d lies.
// False when |q| is not below FLT_MAX (let the exact path handle overflow).
inline bool round_quotient_f32(double n, double d, double q, float& out) {
  if (!(std::fabs(q) < double(std::numeric_limits<float>::max()))) return false;
  const float f = static_cast<float>(q);
  if (static_cast<double>(f) == q) {
    out = f + 0.0f;
    return true;
  }
  // The float next to f towards q, on the bits (std::nextafter is an out-of-line libm call): f has
  // q's sign (-0 for a tiny negative q), so one step away from zero when |q| > |f|, else towards it.
  std::uint32_t fb;
  std::memcpy(&fb, &f, 4);
  const std::uint32_t ob = std::fabs(q) > std::fabs(static_cast<double>(f)) ? fb + 1 : fb - 1;
  float other;
  std::memcpy(&other, &ob, 4);
  const double mid = (static_cast<double>(f) + static_cast<double>(other)) / 2;  // exact: 25 bits
  if (q != mid) {
    out = f;
    return true;
  }
  const double r = std::fma(q, d, -n);  // FMA variant: the exact remainder of the division
  if (r == 0) {
    out = f;  // n / d is the tie itself: even, as the conversion chose
    return true;
  }
  const bool below = (r > 0) == (d > 0);  // n / d = q - r / d
  out = below ? std::min(f, other) : std::max(f, other);
  return true;
}

}  // namespace isect::oracle::detail
