// Tests of the generators' own sine, cosine and power of ten (isect/fuzz/detmath.hpp) against
// long double references, over dense grids and edge arguments: the ULP bounds of the header.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "isect/fuzz/detmath.hpp"
#include "isect/fuzz/rng.hpp"

using namespace isect::fuzz;
using detmath::ten_to;
using detmath::sincos_turns;

namespace {

// |got - want| in ULPs of the double nearest want (want != 0; subnormals have ULP 2^-1074).
double ulps(double got, long double want) {
  const double w = double(want);
  const double ulp = std::max(std::ldexp(1.0, std::ilogb(w) - 52), 0x1p-1074);
  return double(std::fabs((long double)got - want) / ulp);
}

struct Ref { long double s, c; };
// sin and cos of 2 pi t in long double: the quarter-turn reduction again in long double (exact:
// 4t has at most 53 bits), then sinl and cosl of an angle below pi/4 (relative error ~2^-63).
Ref ref_turns(double t) {
  const long double q = 4.0L * t, n = std::nearbyint(q), x = q - n;
  const long double theta = x * (3.14159265358979323846264338327950288L / 2);
  const long double s = std::sin(theta), c = std::cos(theta);
  switch (int(std::fmod(n, 4.0L) + 4) % 4) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

// The worst error seen and where; `bad` counts results that break an exact rule (a zero that is
// not zero, a magnitude above 1).
struct Worst { double ulps = 0; double at = 0; int bad = 0; };
void check_turn(double t, Worst& ws, Worst& wc) {
  const detmath::SinCos got = sincos_turns(t);
  const Ref want = ref_turns(t);
  if (want.s == 0) ws.bad += got.sin != 0;
  else if (const double e = ulps(got.sin, want.s); e > ws.ulps) ws = {e, t, ws.bad};
  if (want.c == 0) wc.bad += got.cos != 0;
  else if (const double e = ulps(got.cos, want.c); e > wc.ulps) wc = {e, t, wc.bad};
  ws.bad += !(std::fabs(got.sin) <= 1.0);
  wc.bad += !(std::fabs(got.cos) <= 1.0);
}

}  // namespace

TEST_CASE("detmath::sincos_turns: within 1.7 ULPs of sin and cos of 2 pi t on dense grids", "[fuzz][detmath]") {
  Worst ws, wc;
  // Dense: every multiple of 2^-18 turn in [-1, 1] and its neighbours, which covers each octant
  // and quadrant boundary with 2^15 points.
  for (int k = -(1 << 18); k <= (1 << 18); ++k) {
    const double t = std::ldexp(double(k), -18);
    check_turn(t, ws, wc);
    check_turn(std::nextafter(t, 2.0), ws, wc);
    check_turn(std::nextafter(t, -2.0), ws, wc);
  }
  // The unit draws the generators pass, and turns far from zero (the reduction stays exact).
  Rng r(3, 4, 5);
  for (int i = 0; i < 200000; ++i) check_turn(r.unit(), ws, wc);
  for (int i = 0; i < 20000; ++i) check_turn(std::ldexp(r.uniform(-1, 1), r.range(-60, 48)), ws, wc);
  for (double t : {0x1p-1074, 0x1p-1022, 1e-300, 1e-20, 1e-8, 0.125, 0.25, 0.375, 0.5, 0.75, 1.0,
                   70.0 / 360, 1.0 / 6, 0x1p48, 0x1p48 - 0.25, 12345.125, 0x1.fffffffffffffp-1})
    for (double sgn : {1.0, -1.0}) check_turn(sgn * t, ws, wc);
  INFO("worst sin " << ws.ulps << " ULPs at " << std::hexfloat << ws.at << ", cos " << std::defaultfloat
                    << wc.ulps << " at " << std::hexfloat << wc.at);
  CHECK(ws.ulps <= 1.7);  // measured 1.59: a lost Taylor term (0.6 u) shows
  CHECK(wc.ulps <= 1.7);
  CHECK(ws.bad == 0);
  CHECK(wc.bad == 0);
  // Exact at quarter turns, odd and even, and sin^2 + cos^2 = 1 to rounding.
  for (int k = -8; k <= 8; ++k) {
    const detmath::SinCos q = sincos_turns(0.25 * k);
    const int m = ((k % 4) + 4) % 4;
    CHECK(q.sin == (m == 1 ? 1.0 : m == 3 ? -1.0 : 0.0));
    CHECK(q.cos == (m == 0 ? 1.0 : m == 2 ? -1.0 : 0.0));
  }
  int odd = 0, pythagoras = 0, libm = 0;
  for (int i = 0; i < 10000; ++i) {
    const double t = r.uniform(-3, 3);
    const detmath::SinCos a = sincos_turns(t), b = sincos_turns(-t);
    odd += !(b.sin == -a.sin && b.cos == a.cos);
    pythagoras += !(std::fabs(a.sin * a.sin + a.cos * a.cos - 1) <= 0x1p-51);
    // And it is sin at all: libm's sin of 2 pi t (its argument rounded) agrees to ~1e-15.
    libm += !(std::fabs(a.sin - std::sin(6.283185307179586 * t)) < 4e-15);
  }
  CHECK(odd == 0);
  CHECK(pythagoras == 0);
  CHECK(libm == 0);
  // Outside the domain: NaN, not a wrong number.
  CHECK(std::isnan(sincos_turns(0x1p49).sin));
  CHECK(std::isnan(sincos_turns(-0x1p49).cos));
  CHECK(std::isnan(sincos_turns(std::numeric_limits<double>::quiet_NaN()).sin));
  CHECK(std::isnan(sincos_turns(std::numeric_limits<double>::infinity()).cos));
}

TEST_CASE("detmath::ten_to: within 3 ULPs of 10^y on dense grids, exact at integers, bounded beside them", "[fuzz][detmath]") {
  double worst = 0, at = 0;
  auto check = [&](double y) {
    const double got = ten_to(y);
    const long double want = std::pow(10.0L, (long double)y);
    const double e = ulps(got, want);
    if (e > worst) { worst = e; at = y; }
  };
  for (int k = -10 * (1 << 13); k <= 10 * (1 << 13); ++k) {  // every 2^-13 in [-10, 10]
    const double y = std::ldexp(double(k), -13);
    check(y);
    if (k > -10 * (1 << 13)) check(std::nextafter(y, -11.0));
    if (k < 10 * (1 << 13)) check(std::nextafter(y, 11.0));
  }
  Rng r(6, 7, 8);
  for (int i = 0; i < 200000; ++i) check(r.uniform(-10, 10));
  INFO("worst " << worst << " ULPs at " << std::hexfloat << at);
  CHECK(worst <= 3.0);
  const double pow10[21] = {1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1,
                            1e1,   1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10};
  for (int n = -10; n <= 10; ++n) {
    INFO("n = " << n);
    const double y = n, p = pow10[n + 10];
    CHECK(ten_to(y) == p);
    double below = y, above = y;
    for (int step = 0; step < 64; ++step) {  // the 64 doubles on either side
      below = std::nextafter(below, -11.0);
      above = std::nextafter(above, 11.0);
      if (n > -10) CHECK(ten_to(below) <= p);
      if (n < 10) CHECK(ten_to(above) >= p);
    }
    // And a coarser walk away from the integer, through the first table step (1/64).
    for (double d = 0x1p-40; d < 0.05; d *= 1.37) {
      if (n > -10) CHECK(ten_to(y - d) <= p);
      if (n < 10) CHECK(ten_to(y + d) >= p);
    }
  }
  CHECK(std::isnan(ten_to(10.000000000000002)));
  CHECK(std::isnan(ten_to(-10.000000000000002)));
  CHECK(std::isnan(ten_to(std::numeric_limits<double>::quiet_NaN())));
}

TEST_CASE("fuzz::Rng::log10_uniform: log-uniform between its bounds, both inclusive", "[fuzz][detmath]") {
  const double top = 0x1.fffffffffffffp-1;  // the largest unit draw, 1 - 2^-53
  // The bounds the generators use.
  const double pairs[][2] = {{3, 7}, {-2, 0}, {-1, 1}, {2, 5}, {-1, 2}, {-3, 1}, {-4, 0}, {-2, 0.3}};
  Rng r(9, 10, 11);
  for (const auto& ab : pairs) {
    const double a = ab[0], b = ab[1], lo = ten_to(a), hi = ten_to(b);
    INFO("[" << a << ", " << b << "]");
    CHECK(Rng::log10_of(0.0, a, b) == lo);
    CHECK(Rng::log10_of(top, a, b) <= hi);
    CHECK(Rng::log10_of(top, a, b) > 0.999999 * hi);
    CHECK(lo == std::pow(10.0, a));  // the bounds are the doubles nearest 10^a, 10^b
    if (b == std::floor(b)) CHECK(hi == std::pow(10.0, b));
    int below_mid = 0, outside = 0;
    const double mid = ten_to(0.5 * (a + b));
    for (int i = 0; i < 20000; ++i) {
      const double v = r.log10_uniform(a, b);
      outside += !(v >= lo && v <= hi);
      below_mid += v < mid;
    }
    CHECK(outside == 0);
    CHECK(std::abs(below_mid - 10000) < 400);  // half the draws below the geometric mid-point
    // The last 2^16 draws below 1 and the first above 0 (the non-integer bound 0.3 of the
    // saddle family holds by this walk, the integer ones by ten_to's construction too).
    int over = 0, under = 0;
    for (int i = 0; i <= (1 << 16); ++i) {
      const double u = top - std::ldexp(double(i), -53), u0 = std::ldexp(double(i), -53);
      over += Rng::log10_of(u, a, b) > hi;
      under += Rng::log10_of(u0, a, b) < lo;
    }
    CHECK(over == 0);
    CHECK(under == 0);
  }
}

TEST_CASE("detmath::sphere_point: unit length within 4u, poles and equator exact", "[fuzz][detmath]") {
  double worst = 0;
  int moved = 0;
  for (int i = -2048; i <= 2048; ++i)
    for (int j = 0; j < 512; ++j) {
      const double z = std::ldexp(double(i), -11), t = std::ldexp(double(j), -9);
      const detmath::Point3 p = detmath::sphere_point(z, t);
      const long double len = std::sqrt((long double)p.x * p.x + (long double)p.y * p.y + (long double)p.z * p.z);
      worst = std::max(worst, double(std::fabs(len - 1)));
      moved += p.z != z;
    }
  CHECK(moved == 0);
  INFO("worst | |p| - 1 | = " << worst);
  CHECK(worst <= 4 * 0x1p-53);
  CHECK(detmath::sphere_point(1, 0.3).x == 0);
  CHECK(detmath::sphere_point(-1, 0.3).y == 0);
  CHECK(detmath::sphere_point(0, 0.25).y == 1);
}
