// Hand-computed exact answers for triangles, the sample suite, and CGAL's own do_intersect.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "../../oracle/src/cgal_engine.hpp"
#include "isect/casefile.hpp"
#include "isect/oracle_families.hpp"
#include "triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;

namespace {

const Triangle<float> kUnit{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // u = x, v = y of the hit point

// Check the exact path and the filtered function (all fields, and t32 only) against a hand answer.
void expect(const Ray<float>& r, const Triangle<float>& tri, Class cls, Feature f = Feature::none, double t = 0,
            double u = 0, double v = 0) {
  INFO(describe(r) << " " << describe(tri));
  const Answer e = oracle::triangle_exact(r, tri);
  INFO("exact: " << describe(e));
  CHECK(e.cls == cls);
  CHECK(e.feature == f);
  CHECK(e.t64 == t);
  CHECK(e.t32 == float(t));  // the hand values are exact floats or 1/3-like (checked separately)
  CHECK(e.u64 == u);
  CHECK(e.v64 == v);
  CHECK_FALSE(e.filtered);
  const Answer a = oracle::triangle(r, tri);
  INFO("filtered: " << describe(a));
  CHECK(same(a, e));
  const Answer a32 = oracle::triangle(r, tri, oracle::kT32);
  CHECK(same(a32, trimmed(e, oracle::kT32, false)));
}

}  // namespace

TEST_CASE("oracle::triangle_exact: a ray through the inside hits at the exact t and barycentrics") {
  expect(ray({0.25f, 0.25f, 1}, {0, 0, -1}), kUnit, Class::interior, Feature::none, 1, 0.25, 0.25);
  expect(ray({0.25f, 0.5f, 3}, {0, 0, -2}), kUnit, Class::interior, Feature::none, 1.5, 0.25, 0.5);
  // From below, direction not axis-aligned: o + 2 d = (0.125, 0.375, 0).
  expect(ray({-0.875f, 1.375f, -2}, {0.5f, -0.5f, 1}), kUnit, Class::interior, Feature::none, 2, 0.125, 0.375);
  // tmax = +inf is an unbounded ray, not invalid.
  expect(ray({0.25f, 0.25f, 1}, {0, 0, -1}, 0, kInf), kUnit, Class::interior, Feature::none, 1, 0.25, 0.25);
}

TEST_CASE("oracle::triangle_exact: rays exactly through an edge or a vertex are boundary with the feature") {
  expect(ray({0.5f, 0, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::edge_ab, 1, 0.5, 0);
  expect(ray({0.5f, 0.5f, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::edge_bc, 1, 0.5, 0.5);
  expect(ray({0, 0.75f, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::edge_ca, 1, 0, 0.75);
  expect(ray({0, 0, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::vertex_a, 1, 0, 0);
  expect(ray({1, 0, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::vertex_b, 1, 1, 0);
  expect(ray({0, 1, 1}, {0, 0, -1}), kUnit, Class::boundary, Feature::vertex_c, 1, 0, 1);
  // Slanted ray through the edge b-c at its midpoint: o + 4 d = (0.5, 0.5, 0).
  expect(ray({-1.5f, 2.5f, 4}, {0.5f, -0.5f, -1}), kUnit, Class::boundary, Feature::edge_bc, 4, 0.5, 0.5);
  // -0 is 0: a ray through x = -0 is on the edge c-a.
  expect(ray({-0.0f, 0.5f, 1}, {-0.0f, -0.0f, -1}), kUnit, Class::boundary, Feature::edge_ca, 1, 0, 0.5);
}

TEST_CASE("oracle::triangle_exact: one ulp outside an edge or vertex is a miss, one ulp inside interior") {
  const float out = std::nextafter(0.0f, -1.0f), in = std::nextafter(0.0f, 1.0f);
  expect(ray({out, 0.5f, 1}, {0, 0, -1}), kUnit, Class::miss);
  expect(ray({0.5f, out, 1}, {0, 0, -1}), kUnit, Class::miss);
  expect(ray({out, out, 1}, {0, 0, -1}), kUnit, Class::miss);
  expect(ray({std::nextafter(0.5f, 1.0f), 0.5f, 1}, {0, 0, -1}), kUnit, Class::miss);
  // One subnormal step inside the corner a: u = v = 2^-149 exactly.
  expect(ray({in, in, 1}, {0, 0, -1}), kUnit, Class::interior, Feature::none, 1, 0x1p-149, 0x1p-149);
}

TEST_CASE("oracle::triangle_exact: t equal to tmin or tmax is boundary, just outside the range a miss") {
  const vec3<float> o{0.25f, 0.25f, 1}, d{0, 0, -1};
  expect(ray(o, d, 1, 2), kUnit, Class::boundary, Feature::none, 1, 0.25, 0.25);
  expect(ray(o, d, 0, 1), kUnit, Class::boundary, Feature::none, 1, 0.25, 0.25);
  expect(ray(o, d, 1, 1), kUnit, Class::boundary, Feature::none, 1, 0.25, 0.25);
  expect(ray(o, d, 0, std::nextafter(1.0f, 0.0f)), kUnit, Class::miss);
  expect(ray(o, d, std::nextafter(1.0f, 2.0f), 5), kUnit, Class::miss);
  expect(ray(o, d, 2, 1), kUnit, Class::miss);  // tmin > tmax: an empty range
  // Behind the origin.
  expect(ray(o, {0, 0, 1}), kUnit, Class::miss);
  // The origin on the triangle, tmin = 0: t = 0 = tmin.
  expect(ray({0.25f, 0.25f, 0}, {0, 0, 1}), kUnit, Class::boundary, Feature::none, 0, 0.25, 0.25);
  // Negative tmin reaches behind the origin.
  expect(ray(o, {0, 0, 1}, -3, 0), kUnit, Class::interior, Feature::none, -1, 0.25, 0.25);
}

TEST_CASE("oracle::triangle_exact: parallel rays miss off the plane and are degenerate in it") {
  expect(ray({0.2f, 0.2f, 1}, {1, 0, 0}), kUnit, Class::miss);
  expect(ray({0.2f, 0.2f, std::nextafter(0.0f, 1.0f)}, {1, 1, 0}), kUnit, Class::miss);
  expect(ray({0.2f, 0.2f, 0}, {1, 0, 0}), kUnit, Class::degenerate);
  expect(ray({5, 5, 0}, {1, 2, 0}), kUnit, Class::degenerate);  // in the plane, away from the triangle
  // A slanted plane: x + y + z = 1 through (1,0,0), (0,1,0), (0,0,1); d in the plane.
  const Triangle<float> slant{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  expect(ray({1, 0, 0}, {-1, 1, 0}), slant, Class::degenerate);
  expect(ray({1, 0, 0.5f}, {-1, 1, 0}), slant, Class::miss);
  expect(ray({0, 0, 0}, {1, 1, 1}), slant, Class::interior, Feature::none, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
}

TEST_CASE("oracle::triangle_exact: zero-area triangles are degenerate") {
  const vec3<float> o{0.25f, 0.25f, 1}, d{0, 0, -1};
  expect(ray(o, d), Triangle<float>{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}, Class::degenerate);
  expect(ray(o, d), Triangle<float>{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}}, Class::degenerate);
  expect(ray(o, d), Triangle<float>{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, Class::degenerate);
  // Collinear only in exact arithmetic with a tiny offset: not degenerate.
  const Triangle<float> sliver{{0, 0, 0}, {1, 1, 0}, {2, std::nextafter(2.0f, 3.0f), 0}};
  expect(ray({0.5f, 0.25f, 1}, d), sliver, Class::miss);
  expect(ray({0.5f, 0.5f, 1}, d), sliver, Class::boundary, Feature::edge_ab, 1, 0.5, 0);
}

TEST_CASE("oracle::triangle_exact: NaN, infinite inputs and a zero direction are invalid") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const vec3<float> o{0.25f, 0.25f, 1}, d{0, 0, -1};
  expect(ray({nan, 0.25f, 1}, d), kUnit, Class::invalid);
  expect(ray(o, {0, kInf, -1}), kUnit, Class::invalid);
  expect(ray(o, {0, 0, 0}), kUnit, Class::invalid);
  expect(ray(o, {-0.0f, 0, -0.0f}), kUnit, Class::invalid);
  expect(ray(o, d, -kInf, 1), kUnit, Class::invalid);
  expect(ray(o, d, 0, nan), kUnit, Class::invalid);
  expect(ray(o, d, 0, -kInf), kUnit, Class::invalid);
  expect(ray(o, d), Triangle<float>{{0, 0, 0}, {kInf, 0, 0}, {0, 1, 0}}, Class::invalid);
  expect(ray(o, d), Triangle<float>{{0, 0, 0}, {1, 0, 0}, {0, nan, 0}}, Class::invalid);
}

TEST_CASE("oracle::triangle_exact: t and barycentrics are correctly rounded, huge and subnormal scales") {
  // t = 1/3: float32 and double each the nearest to 1/3.
  const Answer a = oracle::triangle_exact(ray({0.25f, 0.25f, 1}, {0, 0, -3}), kUnit);
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 0x1.555556p-2f);
  CHECK(a.t64 == 0x1.5555555555555p-2);
  // t = 1/5 through the inside: u = v = 1/5 as well for the slanted triangle scaled by 3/5... use
  // (0.2, 0.2, 0.2) on x + y + z = 0.6: o = 0, d = (1,1,1), triangle scaled by 0.6f (not exact 3/5).
  const float s = 0.6f;  // 0x1.333334p-1, so t = s/3 exactly in rationals
  const Answer b = oracle::triangle_exact(ray({0, 0, 0}, {1, 1, 1}), Triangle<float>{{s, 0, 0}, {0, s, 0}, {0, 0, s}});
  CHECK(b.cls == Class::interior);
  CHECK(b.t64 == double(s) / 3.0);  // s/3: IEEE division of exact operands is correctly rounded
  CHECK(b.u64 == 1.0 / 3.0);
  CHECK(b.v64 == 1.0 / 3.0);
  // Huge: a triangle of size 2^100, hit at t = 2^100.
  const float H = 0x1p100f;
  expect(ray({H / 4, H / 4, H}, {0, 0, -1}), Triangle<float>{{0, 0, 0}, {H, 0, 0}, {0, H, 0}}, Class::interior,
         Feature::none, 0x1p100, 0.25, 0.25);
  // Tiny: a subnormal triangle of size 2^-140, hit at t = 2^-140 (a subnormal float32).
  const float S = 0x1p-140f;
  expect(ray({S / 4, S / 4, S}, {0, 0, -1}), Triangle<float>{{0, 0, 0}, {S, 0, 0}, {0, S, 0}}, Class::interior,
         Feature::none, 0x1p-140, 0.25, 0.25);
  // Far: the triangle 2^24 away along a tiny direction: t = 2^24 / 2^-100 = 2^124.
  expect(ray({0.25f, 0.25f, 0x1p24f}, {0, 0, -0x1p-100f}), kUnit, Class::interior, Feature::none, 0x1p124, 0.25, 0.25);
}

TEST_CASE("oracle::triangle: the sample suite's classes and t match exactly") {
  namespace io = isect::io;
  const auto rows = io::read_case_file(ISECT_TEST_DATA "/cases/triangle.csv", isect::Primitive::triangle);
  const auto expected = io::read_expected_file(ISECT_TEST_DATA "/cases/triangle.expected.csv");
  REQUIRE(rows.size() == expected.size());
  REQUIRE(rows.size() >= 40);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = io::ray_of(rows[i]);
    const auto tri = io::triangle_of(rows[i]);
    const auto& x = expected[i];
    INFO(rows[i].id << " (" << x.family << "): expected " << x.cls << " " << (x.has_t ? hexf(x.t) : "-"));
    REQUIRE(rows[i].id == x.id);
    for (const Answer& a : {oracle::triangle_exact(r, tri), oracle::triangle(r, tri), oracle::triangle(r, tri, oracle::kT32)}) {
      INFO(describe(a));
      CHECK(std::string(oracle::class_name(a.cls)) == x.cls);
      CHECK(a.hit() == x.has_t);
      if (x.has_t) CHECK(isect::float_bits(a.t32) == isect::float_bits(x.t));
    }
  }
}

TEST_CASE("oracle::triangle_exact: hit or miss agrees with CGAL's do_intersect on random and adversarial cases") {
  std::size_t compared = 0, hits = 0;
  for (const std::string fam : {"random", "edges", "vertices", "grazing"}) {
    auto cases = oracle::make_triangle_cases(fam, fam == std::string("random") ? 3000 : 1500, 7);
    std::size_t k = 0;
    for (auto& c : cases) {
      // A third with a bounded range around the hit, so the segment ends matter too.
      if (++k % 3 == 0) {
        c.ray.tmin = float(k % 7) * 0.25f;
        c.ray.tmax = c.ray.tmin + float(k % 5) * 0.5f + 0.25f;
      }
      const Answer e = oracle::triangle_exact(c.ray, c.tri);
      if (e.cls == Class::degenerate || e.cls == Class::invalid) continue;  // CGAL preconditions
      const bool cgal = isect::oracle::detail::cgal_do_intersect_triangle(c.ray, c.tri);
      if (e.hit() != cgal) {
        INFO(fam << ": " << describe(c.ray) << " " << describe(c.tri) << " -> " << describe(e));
        CHECK(e.hit() == cgal);
      }
      ++compared;
      hits += e.hit();
    }
  }
  CHECK(compared > 6000);
  CHECK(hits > 1000);  // both outcomes are exercised
  CHECK(compared - hits > 1000);
}

TEST_CASE("oracle::triangle: a tiny negative t rounds to -0 in float32, an exact zero t to +0") {
  // The plane z = 0 behind the origin by 2^-151 (d = 4, o.z = 2^-149): t = -2^-151, below half the
  // smallest subnormal, so t32 = -0 while t64 keeps the value.
  const Ray<float> r{{0.25f, 0.25f, 0x1p-149f}, {0, 0, 4}, -1, 1};
  for (const Answer& a : {oracle::triangle_exact(r, kUnit), oracle::triangle(r, kUnit), oracle::triangle(r, kUnit, oracle::kT32)}) {
    INFO(describe(a));
    CHECK(a.cls == Class::interior);
    CHECK(isect::float_bits(a.t32) == isect::float_bits(-0.0f));
  }
  CHECK(oracle::triangle_exact(r, kUnit).t64 == -0x1p-151);
  // The origin on the triangle with tmin = -1: t is exactly 0, rounded to +0.
  const Ray<float> z{{0.25f, 0.25f, 0}, {0, 0, -0x1.234566p0f}, -1, 1};
  for (const Answer& a : {oracle::triangle_exact(z, kUnit), oracle::triangle(z, kUnit), oracle::triangle(z, kUnit, oracle::kT32)}) {
    INFO(describe(a));
    CHECK(a.cls == Class::interior);
    CHECK(isect::float_bits(a.t32) == isect::float_bits(0.0f));
    CHECK(isect::double_bits(a.t64) == isect::double_bits(0.0));
  }
}

TEST_CASE("oracle::triangle: with tmax = +inf a hit beyond FLT_MAX has t32 = +inf and the exact t64") {
  const Ray<float> r{{0.25f, 0.25f, 0x1p100f}, {0, 0, -0x1p-100f}, 0, kInf};  // t = 2^200
  for (const Answer& a : {oracle::triangle_exact(r, kUnit), oracle::triangle(r, kUnit), oracle::triangle(r, kUnit, oracle::kT32)}) {
    INFO(describe(a));
    CHECK(a.cls == Class::interior);
    CHECK(a.t32 == kInf);
  }
  CHECK(oracle::triangle_exact(r, kUnit).t64 == 0x1p200);
  // With the largest finite tmax instead, the same ray misses.
  CHECK(oracle::triangle(Ray<float>{r.o, r.d, 0, kFltMax}, kUnit).cls == Class::miss);
}
