// The sphere and patch filters' interval arithmetic (oracle/src/quadratic.hpp) at the edge where
// its exactness checks and outward steps matter: inputs built so that one operation rounds while
// everything around it is exact, and the exact t is a float32 rounding boundary plus or minus that
// rounding. The filters keep such a rounded result an interval (a point only when it is exact), so
// their t enclosures straddle the boundary and the exact stages answer; an interval sum trusted
// as exact (or left without its outward step, which turns a rounded sum of two points into a
// point), a product of 54 significant bits taken as exact, or a square root without its steps
// makes a point of the wrong side, which rounds to the wrong float32.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cmath>

#include "isect/oracle.hpp"

namespace oracle = isect::oracle;
using isect::Patch;
using isect::Ray;
using isect::Sphere;

namespace {

// The one rounding case: the exact t32 is the wrong side's neighbour of what a point would give.
void check_patch(const Ray<float>& ray, const Patch<float>& p, float exact_t32, float point_t32) {
  const oracle::Answer e = oracle::patch_exact(ray, p);
  REQUIRE(e.cls == oracle::Class::interior);
  REQUIRE(e.t32 == exact_t32);
  REQUIRE(exact_t32 != point_t32);
  const oracle::Answer a = oracle::patch(ray, p, oracle::kT32);
  CHECK(a.cls == e.cls);
  CHECK(a.t32 == e.t32);
}

}  // namespace

TEST_CASE("interval steps: a vertical ray whose u = (ox - x0) / (x1 - x0) rounds in its difference",
          "[oracle][filter][margins]") {
  // ox - x0 = 2^40 + 2^-10 + 2^-33 rounds to 2^40 + 2^-10 in double; x1 - x0 = 2^41 and every
  // later operation is exact, and h10 - h00 = 2^50 brings the lost 2^-33 up to z = 1/2 + 2^-24
  // (the cancellation -2^49 + 2^49): t = 1 - z = 1/2 - 2^-24 exactly, a float, while the rounded
  // difference taken as a point gives t = 1/2.
  const float x0 = -0x1p40f, x1 = 0x1p40f;
  const Patch<float> p{{x0, 0, -0x1p49f}, {x1, 0, 0x1p49f}, {x0, 1, -0x1p49f}, {x1, 1, 0x1p49f}};
  const Ray<float> ray{{0x1.000002p-10f, 0.5f, 1}, {0, 0, -1}, 0, INFINITY};
  // The construction, in rationals.
  const mpq_class u = (mpq_class(double(ray.o.x)) - double(x0)) / (mpq_class(double(x1)) - double(x0));
  REQUIRE(mpq_class(-0x1p49) + u * 0x1p50 == mpq_class(0.5 + 0x1p-24));
  check_patch(ray, p, 0.5f - 0x1p-24f, 0.5f);
}

TEST_CASE("interval steps: a vertical ray whose product u (h10 - h00) needs 54 bits",
          "[oracle][filter][margins]") {
  // u = 1 - 2^-25 (25 bits, exact) times h10 - h00 = 3 2^27 + 1 (29 bits, exact) is
  // 3 2^27 - 11 - 2^-25: half an ulp off the double 3 2^27 - 11 (a tie, to even). Then
  // t = h00 + u (h10 - h00) - oz = 3 2^27 - 16 - 2^-25 exactly, just below the float32 midpoint
  // 3 2^27 - 16: the exact t32 is 3 2^27 - 32, the rounded product taken as a point gives the tie
  // t = 3 2^27 - 16 and t32 = 3 2^27 (even).
  const float x0 = -0x1p20f, x1 = 0x1p20f, h0 = -1, h1 = 0x1.8p28f;
  const Patch<float> p{{x0, 0, h0}, {x1, 0, h1}, {x0, 1, h0}, {x1, 1, h1}};
  const Ray<float> ray{{0x1p20f - 0x1p-4f, 0.5f, 4}, {0, 0, 1}, 0, INFINITY};
  const mpq_class u = (mpq_class(double(ray.o.x)) - double(x0)) / (mpq_class(double(x1)) - double(x0));
  REQUIRE(u == mpq_class(1 - 0x1p-25));
  REQUIRE(mpq_class(double(h0)) + u * (mpq_class(double(h1)) - double(h0)) - 4 == mpq_class(0x1.8p28 - 16) - mpq_class(0x1p-25));
  check_patch(ray, p, 0x1.8p28f - 32, 0x1.8p28f);
}

TEST_CASE("interval steps: a sphere whose discriminant is exact and its square root is not",
          "[oracle][filter][margins]") {
  // d = (1, 0, 0), f = o - c = (-(9/4 + 2^-24), 0, 2^-26), r = 5/4: a = 1, b = f.d, and
  // D = a r^2 - |f x d|^2 = 25/16 - 2^-52 are exact, sqrt(D) = 5/4 - 0.4 2^-52 rounds to 5/4 (half
  // an ulp is 0.5 2^-52). The near root -b - sqrt(D) = 1 + 2^-24 + 0.4 2^-52 lies just above the
  // float32 midpoint 1 + 2^-24: the exact t32 is 1 + 2^-23, a rounded root taken as a point gives
  // the tie and t32 = 1 (even).
  const Sphere<float> s{{2.25f, 0, 0}, 1.25f};
  const Ray<float> ray{{-0x1p-24f, 0, 0x1p-26f}, {1, 0, 0}, 0, INFINITY};
  const oracle::Answer e = oracle::sphere_exact(ray, s);
  REQUIRE(e.cls == oracle::Class::interior);
  REQUIRE(e.t32 == 1 + 0x1p-23f);
  const oracle::Answer a = oracle::sphere(ray, s, oracle::kT32);
  CHECK(a.cls == e.cls);
  CHECK(a.t32 == e.t32);
}
