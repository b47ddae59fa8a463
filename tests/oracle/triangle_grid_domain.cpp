// The triangle oracle's small-grid stage (oracle/src/triangle.cpp) answers only when all 15
// geometric inputs are integer multiples of 2^lo below 2^hi with hi - lo <= 15 (its exactness
// proof, docs/oracle-filter.md, "The small-grid stage"): one component off that grid, or the
// spread one bit wider, must leave the case to the exact stages, and the limit itself must be taken.
#include <catch2/catch.hpp>

#include <cmath>

#include "../../oracle/src/stages.hpp"
#include "isect/oracle.hpp"

namespace oracle = isect::oracle;
using isect::Ray;
using isect::Triangle;

namespace {

// A unit-grid hit: every input a multiple of 1, the largest 4 (hi = 3, so lo = -12).
struct GridCase {
  float v[15] = {1, 1, -4, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 4, 0};  // o, d, a, b, c
  Ray<float> ray() const { return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, 0.0f, INFINITY}; }
  Triangle<float> tri() const { return {{v[6], v[7], v[8]}, {v[9], v[10], v[11]}, {v[12], v[13], v[14]}}; }
};

bool same(const oracle::Answer& a, const oracle::Answer& b) {
  return a.cls == b.cls && a.feature == b.feature && a.t32 == b.t32;
}

}  // namespace

TEST_CASE("oracle::triangle grid stage: it takes inputs on a 15-bit grid and nothing wider", "[oracle][stages]") {
  const GridCase base;
  oracle::Answer a;
  REQUIRE(oracle::detail::triangle_grid_stage(base.ray(), base.tri(), oracle::kT32, a));
  CHECK(a.cls == oracle::Class::interior);
  CHECK(a.t32 == 4.0f);

  SECTION("one component off the grid: every input is checked") {
    for (int i = 0; i < 15; ++i) {
      GridCase c = base;
      c.v[i] += 0x1p-20f;  // exact (4 has ulp 2^-21); not a multiple of 2^-12; hi stays 3
      INFO("component " << i);
      oracle::Answer g;
      CHECK_FALSE(oracle::detail::triangle_grid_stage(c.ray(), c.tri(), oracle::kT32, g));
    }
  }
  SECTION("the spread at 15 bits is taken, at 16 it is not") {
    GridCase at = base, wide = base;
    at.v[0] += 0x1p-12f;    // a multiple of 2^lo = 2^-12: 15 bits below 2^3
    wide.v[0] += 0x1p-13f;  // 16 bits
    oracle::Answer g;
    REQUIRE(oracle::detail::triangle_grid_stage(at.ray(), at.tri(), oracle::kT32, g));
    const oracle::Answer e = oracle::triangle_exact(at.ray(), at.tri());
    CHECK(same(g, e));
    CHECK_FALSE(oracle::detail::triangle_grid_stage(wide.ray(), wide.tri(), oracle::kT32, g));
  }
}
