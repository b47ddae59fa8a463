// isect/certified_t.hpp — when is a computed t within one ULP of the correctly rounded t?
//
// Precision contract
// - within_one_ulp<T>(x, e): given x (the value the routine rounds to T, a double) and e >= |t - x|
//   (a proven bound on its distance from the exact t), true only if RN_T(x) is within one T ULP of
//   RN_T(t). The test is e <= |x| 2^-(p+2) (1 - 2^-52), p = 24 (float) or 53 (double) significand
//   bits: then t lies strictly between the two neighbours of f = RN_T(x), which are more than
//   |x| 2^-(p+2) away from x (docs/bounds/accurate.md, "The one-ULP test"). For x = 0 it needs
//   e = 0 (then t = 0 exactly). NaN or infinite e or x: false.
// - in_range<T>(x, tmin, tmax): the rungs' range test, on x rather than on its rounding.
// - The accurate rungs (triangle watertight_accurate / segura_feito_accurate, sphere
//   stable_accurate) all report t through this test: a t that passes is reported as computed, one
//   that does not is recomputed in double-word arithmetic (and passes that test, or is reported as
//   the double-word value, uncertified, in the rare cases the contracts name).
#pragma once

#include <cmath>
#include <type_traits>

namespace isect::accurate {

// 2^-(p+2) (1 - 2^-52) for T's p significand bits: |x| < 2^(k+1) when 2^k <= |RN_T(x)|, so
// e < 2^(k-p-1), Lemma U's hypothesis; 1 - 2^-52 absorbs the rounding of |x| one_ulp_rel. One ULP
// alone would allow 2^-p; 2^-(p+2) is also the range contract's 2^-26 (docs/bounds/accurate.md).
template <class T> constexpr double one_ulp_rel() {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "float or double");
  return (std::is_same_v<T, float> ? 0x1p-26 : 0x1p-55) * (1 - 0x1p-52);
}

template <class T> inline bool within_one_ulp(double x, double e) {
  return e <= std::fabs(x) * one_ulp_rel<T>();  // false for NaN; |x| = inf needs e finite, see callers
}

// The range test of the accurate rungs, on the unrounded value x (not on RN_T(x): an exact t a
// quarter ULP above tmax is a miss, and x, within 2^-26 relative of it, says so): tmin <= x <= tmax
// and RN_T(x) finite. Then RN_T(x) lies in [tmin, tmax] too (rounding is monotone, tmin and tmax
// are T values). For float, RN(x) is finite exactly when |x| < 0x1.ffffffp127 (the midpoint between
// FLT_MAX and 2^128 rounds to 2^128: FLT_MAX's last bit is odd).
constexpr double kFloatOverflow = 0x1.ffffffp127;
template <class T> inline bool in_range(double x, T tmin, T tmax) {
  const bool fits = std::is_same_v<T, float> ? x < kFloatOverflow : x <= 0x1.fffffffffffffp1023;
  return x >= double(tmin) && x <= double(tmax) && fits;
}

}  // namespace isect::accurate
