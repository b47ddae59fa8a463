// The box filter's tie test (oracle/src/box.cpp): fl(q d) == s proves q = s / d only when q has at
// most 30 significant bits (docs/oracle-filter.md, "Ties at an exact quotient"). Here q has 31:
// q d needs 55 bits and rounds to s, q = RN(s / d) and still q != s / d. The ray enters the box on
// y at exactly t = q (d_y = 1) and leaves it on x at s / d, just before or just after q: a miss,
// and an overlap of positive length, where a test of 31 bits would see a single point.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cmath>

#include "../../oracle/src/stages.hpp"
#include "isect/oracle.hpp"

namespace oracle = isect::oracle;
using isect::Box;
using isect::Ray;

namespace {

struct TieRay {
  float ox, oy, dx, hi_x, lo_y;  // s = hi_x - ox on x, q = lo_y - oy on y
  oracle::Class cls;
};

}  // namespace

TEST_CASE("oracle::box filter: tied ends whose quotient has 31 bits are not a single point",
          "[oracle][filter][margins]") {
  static const TieRay cases[] = {
      {0x1.70ae6ap-24f, -0x1.6p-27f, 0x1.7859c6p+0f, 0x1.13672cp+1f, 0x1.76aadcp+0f, oracle::Class::miss},
      {0x1.7e130ep-24f, -0x1.78p-25f, 0x1.e4d9e2p+0f, 0x1.89aaeep+1f, 0x1.9fb5f8p+0f, oracle::Class::interior},
  };
  for (const TieRay& k : cases) {
    // The construction: both differences exact in double, q = RN(s / d) = the exact lo_y - oy, a
    // 31-bit double, fl(q d) == s while q d != s.
    const double s = double(k.hi_x) - k.ox, q = double(k.lo_y) - k.oy;
    REQUIRE(mpq_class(s) == mpq_class(double(k.hi_x)) - double(k.ox));
    REQUIRE(mpq_class(q) == mpq_class(double(k.lo_y)) - double(k.oy));
    REQUIRE(s / k.dx == q);
    REQUIRE(q * k.dx == s);
    REQUIRE(mpq_class(q) * double(k.dx) != mpq_class(s));
    REQUIRE(std::ilogb(q) == 0);
    REQUIRE(std::fmod(std::ldexp(q, 30), 2.0) == 1.0);  // 31 significant bits: not 30
    const Ray<float> ray{{k.ox, k.oy, 0}, {k.dx, 1, 0}, 0, INFINITY};
    const Box<float> box{{-1, k.lo_y, -1}, {k.hi_x, 4, 1}};
    const oracle::Answer e = oracle::box_exact(ray, box);
    REQUIRE(e.cls == k.cls);
    for (unsigned need : {unsigned(oracle::kClassOnly), unsigned(oracle::kT32)}) {
      INFO("need " << need);
      oracle::Answer f;
      if (oracle::detail::box_filter_stage(ray, box, need, f)) CHECK(f.cls == e.cls);
      const oracle::Answer a = oracle::box(ray, box, need);
      CHECK(a.cls == e.cls);
      if (need & oracle::kT32) CHECK(a.t32 == e.t32);
    }
  }
}
