// isect/fuzz/detmath.hpp — the generators' own sine, cosine and power of ten, in plain double
// + and * (no libm call, no FMA: the build has -ffp-contract=off), so a generated case is the
// same bits whatever the C library, compiler version or CPU (IEEE double, round to nearest).
//
// Precision contract (u = 2^-53; a relative error of k u is at most k ULPs):
//   sincos_turns(t): sin and cos of 2*pi*t for |t| <= 2^48 (NaN beyond), each within 3 ULPs of
//     the exact value. The reduction to a quarter turn is exact (t is in turns, not radians), so
//     the bound holds for every t of the domain, near the zeros of sin and cos too; sin(-t) is
//     -sin(t), both are exact at multiples of a quarter turn (0, +-1), and |sin|, |cos| <= 1.
//   ten_to(y): 10^y for |y| <= 10 (NaN beyond), within 5.1 ULPs; exact (the double nearest 10^y)
//     at every integer y, at most 10^n on the left of an integer n and at least 10^n on its
//     right, so log10-uniform draws between integers stay inside their bounds.
// Why: sin = x (pi/2 + x^2 S) on |x| <= 1/2 (x = 1 is a quarter turn): the constant pi/2 is
// 0.35 u off, the add rounds by at most 0.71 u of the sum (>= 1.41), x^2 S (below 0.16, ~4 u
// of its own) brings at most 0.5 u, the product u: 2.6 u. cos = 1 + x^2 C (>= 0.69, x^2 C above
// -0.31, ~4 u of its own): 0.72 u for the add, 1.8 u from the term: 2.5 u. The Taylor
// truncations (degree 17 and 16) are below 2^-60. ten_to = (10^n * 10^(j/32)) * p(g) rounds
// five times: the two correctly rounded table entries, the two products, and p = 1 + g(...)
// with |g| <= 1/64 (1.1 u: its terms after the first are below 0.04). Measured over dense grids
// against long double: sin 1.59, cos 1.59, ten_to 2.96 ULPs at most (tests/fuzz/detmath.cpp
// holds them to 1.7, 1.7 and 3 there).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace isect::fuzz::detmath {

// x rounded to the nearest integer (ties to even) for |x| <= 2^51: adding and taking away
// 1.5 * 2^52 pushes the fraction out of the last place.
inline double round_near(double x) {
  constexpr double k = 0x1.8p52;
  return (x + k) - k;
}

inline std::uint64_t bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline double double_of(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

struct SinCos { double sin, cos; };

// sin and cos of 2*pi*t (t in turns).
inline SinCos sincos_turns(double t) {
  if (!(t >= -0x1p48 && t <= 0x1p48)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  // t = (n + x) / 4 with n an integer and |x| <= 1/2, both exact: 4t is exact and the nearest
  // integer is within a factor 2 of it (Sterbenz) or x = 4t.
  const double q = 4 * t, n = round_near(q), x = q - n, x2 = x * x;
  // sin(pi/2 x) = x (S0 + x^2 S(x^2)) and cos(pi/2 x) = 1 + x^2 C(x^2) with the Taylor
  // coefficients, (pi/2)^k / k!, rounded to nearest; S and C in pairs and quadruples (Estrin),
  // so their chains are short, and the leading term added last.
  const double x4 = x2 * x2, x8 = x4 * x4;
  const double sq = ((-0x1.4abbce625be53p-1 + x2 * 0x1.466bc6775aae2p-4) +
                     x4 * (-0x1.32d2cce62bd86p-8 + x2 * 0x1.50783487ee782p-13)) +
                    x8 * ((-0x1.e3074fde8871fp-19 + x2 * 0x1.e8f434d018d63p-25) +
                          x4 * (-0x1.6fadb9f155744p-31 + x2 * 0x1.aaec32af93359p-38));
  const double cq = ((-0x1.3bd3cc9be45dep+0 + x2 * 0x1.03c1f081b5ac4p-2) +
                     x4 * (-0x1.55d3c7e3cbffap-6 + x2 * 0x1.e1f506891babbp-11)) +
                    x8 * ((-0x1.a6d1f2a204a8cp-16 + x2 * 0x1.f9d38a3763cc3p-22) +
                          x4 * (-0x1.b6e24f44b128fp-28 + x2 * 0x1.20c62c2f2d7f5p-34));
  const double s = x * (0x1.921fb54442d18p+0 + x2 * sq);
  const double c = 1 + x2 * cq;
  // Quadrant n mod 4 rotates (s, c) by n quarter turns: (s, c), (c, -s), (-s, -c), (-c, s).
  // On the bits, without branches (n is random) or memory.
  const std::uint64_t quad = std::uint64_t(std::int64_t(n)), swap = 0 - (quad & 1u);
  const std::uint64_t sb = bits_of(s), cb = bits_of(c);
  const std::uint64_t sin_b = ((sb & ~swap) | (cb & swap)) ^ ((quad & 2u) << 62);
  const std::uint64_t cos_b = ((cb & ~swap) | (sb & swap)) ^ (((quad + 1) & 2u) << 62);
  return {double_of(sin_b), double_of(cos_b)};
}

// The point of the unit sphere at height z in [-1, 1] and azimuth `turn` (in turns): uniform on
// the sphere when z and turn are uniform (Archimedes). Its length is 1 within 4u (sqrt is IEEE's
// correctly rounded square root, not a libm approximation).
struct Point3 { double x, y, z; };
inline Point3 sphere_point(double z, double turn) {
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  const SinCos a = sincos_turns(turn);
  return {s * a.cos, s * a.sin, z};
}

// 10^j and 10^(j/32), correctly rounded.
constexpr double kPow10[21] = {1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1,
                               1e1,   1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10};
constexpr double kPow10_32[32] = {
    0x1.0000000000000p+0, 0x1.13197fa6aa677p+0, 0x1.279fcaca404e6p+0, 0x1.3dae18daccd3ep+0,
    0x1.5561a91ba8144p+0, 0x1.6ed9e96becb66p+0, 0x1.8a389ff3ab1cfp+0, 0x1.a7a217ed1e165p+0,
    0x1.c73d51c54470ep+0, 0x1.e93436d3b1239p+0, 0x1.06d9e87713534p+1, 0x1.1a764310d7fa1p+1,
    0x1.2f892c7034a03p+1, 0x1.462e967c89878p+1, 0x1.5e8488d9f1e22p+1, 0x1.78ab48bb6f451p+1,
    0x1.94c583ada5b53p+1, 0x1.b2f87d92e6cc1p+1, 0x1.d36c420d863bep+1, 0x1.f64bd999fe9ecp+1,
    0x1.0de2c14fa8852p+2, 0x1.22057760a5640p+2, 0x1.37a8c26300ebcp+2, 0x1.4ee953b2f4f99p+2,
    0x1.67e600b234626p+2, 0x1.82bfebaae8b9dp+2, 0x1.9f9aafbf9b7cbp+2, 0x1.be9c90224ddfdp+2,
    0x1.dfeeaad15b500p+2, 0x1.01de978eb73ffp+3, 0x1.151bcc206af5cp+3, 0x1.29c8762af4cf5p+3};

// 10^y.
inline double ten_to(double y) {
  if (!(y >= -10 && y <= 10)) return std::numeric_limits<double>::quiet_NaN();
  // y = n + j/32 + g with 0 <= j < 32 and |g| <= 1/64: 32y is exact, so is its distance to the
  // nearest integer m = 32n + j.
  const double q = 32 * y, m = round_near(q), g = (q - m) * 0x1p-5;
  const std::int64_t mi = std::int64_t(m), j = mi & 31, n = (mi - j) / 32;
  // 10^g = e^(g ln 10): the Taylor coefficients (ln 10)^k / k!, rounded to nearest.
  const double p = 1 + g * (0x1.26bb1bbb55516p+1 +
                   g * (0x1.53524c73cea69p+1 +
                   g * (0x1.0470591de2ca4p+1 +
                   g * (0x1.2bd7609fd98c4p+0 +
                   g * (0x1.1429ffd1d4d76p-1 +
                   g * (0x1.a7ed70847c8b6p-3 +
                   g * (0x1.16e4dfc333a87p-4 +
                   g * 0x1.4116b05fdaa5dp-6)))))));
  return (kPow10[n + 10] * kPow10_32[j]) * p;
}

}  // namespace isect::fuzz::detmath
