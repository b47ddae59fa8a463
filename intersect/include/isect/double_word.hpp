// isect/double_word.hpp — error-free transformations and double-word ("double-double") arithmetic:
// a value is an unevaluated sum hi + lo of two doubles with hi = RN(hi + lo), about 106 bits.
//
// Precision contract
// - two_sum(a, b): s + e == a + b exactly (Knuth). two_prod(a, b): p + e == a b exactly; the FMA
//   (std::fma, the only FMA here) yields the exact rounding error of the product. Both need no
//   overflow; two_prod also needs |a b| >= 2^-969 or a b == 0 (the error must be representable).
// - Double-word operations (Joldes, Muller & Popescu, "Tight and rigorous error bounds for basic
//   building blocks of double-word arithmetic", ACM TOMS 44(2), 2017; the square root from
//   Lefèvre, Louvet, Muller, Picot & Rideau, "Accurate calculation of Euclidean norms using
//   double-word arithmetic", ACM TOMS 49(1), 2023): every result is the exact result of the
//   operation on its (double-word) operands times (1 + δ) with |δ| <= kRelErr = 16 u^2
//   (u = 2^-53); the published bounds are 3u^2 + 13u^3 (add, AccurateDWPlusDW), 2u^2 (times a
//   double, DWTimesFP3), 4u^2 (times a double word, DWTimesDW3), 15u^2 + 56u^3 (divide, DWDivDW2)
//   and 25u^2/8 (square root, SQRTDWtoDW). Same no-overflow / no-underflow conditions as above.
//   kRelErr plays the role of u in the usual gamma(n) analysis (docs/bounds/accurate.md).
// - Deterministic: the same operations in the same order everywhere, no contraction
//   (-ffp-contract=off), so the results are the same on every IEEE-754 machine.
#pragma once

#include <cmath>

namespace isect::dw {

constexpr double kU = 0x1p-53;             // unit roundoff of double
// The bound on every double-word operation's relative error: the least power of two above the
// largest published bound (the division's 15u^2 + 56u^3), so that gamma_dw stays exact to evaluate;
// halved it would be below the division's and the sum's bounds. No input kills it halved: it sizes
// only the double-word certificates, whose actual errors are far below the bounds they feed.
constexpr double kRelErr = 16 * kU * kU;
// gamma'(n) = n kRelErr / (1 - n kRelErr): n double-word roundings, as gamma(n) for n roundings.
constexpr double gamma_dw(int n) { return (n * kRelErr) / (1 - n * kRelErr); }

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}
// s + e == a + b exactly when |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}
inline void two_prod(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

struct DW {
  double hi = 0, lo = 0;
};
inline DW from(double a) { return {a, 0.0}; }
inline DW exact_sum(double a, double b) {  // a + b, exactly
  DW r;
  two_sum(a, b, r.hi, r.lo);
  return r;
}
inline DW exact_prod(double a, double b) {  // a b, exactly
  DW r;
  two_prod(a, b, r.hi, r.lo);
  return r;
}
inline DW neg(DW x) { return {-x.hi, -x.lo}; }

// AccurateDWPlusDW.
inline DW add(DW x, DW y) {
  double sh, sl, th, tl, vh, vl;
  two_sum(x.hi, y.hi, sh, sl);
  two_sum(x.lo, y.lo, th, tl);
  const double c = sl + th;
  fast_two_sum(sh, c, vh, vl);
  const double w = tl + vl;
  DW r;
  fast_two_sum(vh, w, r.hi, r.lo);
  return r;
}
inline DW sub(DW x, DW y) { return add(x, neg(y)); }

// DWTimesFP3.
inline DW mul(DW x, double y) {
  double ch, cl1;
  two_prod(x.hi, y, ch, cl1);
  const double cl3 = std::fma(x.lo, y, cl1);
  DW r;
  fast_two_sum(ch, cl3, r.hi, r.lo);
  return r;
}

// DWTimesDW3.
inline DW mul(DW x, DW y) {
  double ch, cl1;
  two_prod(x.hi, y.hi, ch, cl1);
  const double tl0 = x.lo * y.lo;
  const double tl1 = std::fma(x.hi, y.lo, tl0);
  const double cl2 = std::fma(x.lo, y.hi, tl1);
  const double cl3 = cl1 + cl2;
  DW r;
  fast_two_sum(ch, cl3, r.hi, r.lo);
  return r;
}

// DWTimesFP1 (the product DWDivDW2 is proved with).
inline DW mul_fp1(DW x, double y) {
  double ch, cl1, th, tl1;
  two_prod(x.hi, y, ch, cl1);
  const double cl2 = x.lo * y;
  fast_two_sum(ch, cl2, th, tl1);
  const double tl2 = tl1 + cl1;
  DW r;
  fast_two_sum(th, tl2, r.hi, r.lo);
  return r;
}

// DWDivDW2 (y != 0).
inline DW div(DW x, DW y) {
  const double th = x.hi / y.hi;
  const DW r = mul_fp1(y, th);
  const double pih = x.hi - r.hi;
  const double dl = x.lo - r.lo;
  const double d = pih + dl;
  const double tl = d / y.hi;
  DW z;
  fast_two_sum(th, tl, z.hi, z.lo);
  return z;
}

// SQRTDWtoDW (x >= 0; sqrt(0) = 0).
inline DW sqrt(DW x) {
  if (x.hi == 0) return {0.0, 0.0};
  const double sh = std::sqrt(x.hi);
  const double r1 = std::fma(-sh, sh, x.hi);
  const double r2 = x.lo + r1;
  const double sl = r2 / (2 * sh);
  DW z;
  fast_two_sum(sh, sl, z.hi, z.lo);
  return z;
}

// x.hi + x.lo rounded to T: for T = double that is x.hi; for float the rounding of x.hi (one
// rounding of a value within 2^-53 relative of x; callers count that distance in their bounds).
template <class T> inline T round_to(DW x) { return T(x.hi); }

}  // namespace isect::dw
