// Hand-computed exact answers for boxes, the sample suite, and CGAL's own do_intersect.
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

const Box<float> kUnit{{0, 0, 0}, {1, 1, 1}};

void expect(const Ray<float>& r, const Box<float>& b, Class cls, double t = 0, double t_exit = 0) {
  INFO(describe(r) << " " << describe(b));
  const Answer e = oracle::box_exact(r, b);
  INFO("exact: " << describe(e));
  CHECK(e.cls == cls);
  CHECK(e.feature == Feature::none);
  CHECK(e.t64 == t);
  CHECK(e.t32 == float(t));
  CHECK(e.t_exit64 == t_exit);
  CHECK(e.t_exit32 == float(t_exit));
  CHECK(e.u64 == 0);
  CHECK(e.v64 == 0);
  const Answer a = oracle::box(r, b);
  INFO("filtered: " << describe(a));
  CHECK(same(a, e));
  const Answer a32 = oracle::box(r, b, oracle::kT32);
  CHECK(same(a32, trimmed(e, oracle::kT32, true)));
}

}  // namespace

TEST_CASE("oracle::box_exact: a ray through the inside enters and leaves at the exact slab distances") {
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}), kUnit, Class::interior, 1, 2);
  expect(ray({2, 0.5f, 0.25f}, {-1, 0, 0}), kUnit, Class::interior, 1, 2);
  expect(ray({-1, -1, -1}, {1, 1, 1}), kUnit, Class::interior, 1, 2);  // in at a corner, out at a corner
  expect(ray({-1, 0.25f, 0.5f}, {2, 0.25f, 0}), kUnit, Class::interior, 0.5, 1);
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, kInf), kUnit, Class::interior, 1, 2);
}

TEST_CASE("oracle::box_exact: an origin inside gives t = tmin, the exit clamped to tmax") {
  expect(ray({0.5f, 0.5f, 0.5f}, {1, 0, 0}), kUnit, Class::interior, 0, 0.5);
  expect(ray({0.5f, 0.5f, 0.5f}, {0, 0, -1}, 0.125f, 0.25f), kUnit, Class::interior, 0.125, 0.25);
  expect(ray({0.5f, 0.5f, 0.5f}, {0, 1, 0}, -2, 5), kUnit, Class::interior, -0.5, 0.5);
}

TEST_CASE("oracle::box_exact: rays in a face's plane, along an edge, or touching an edge or corner are boundary") {
  expect(ray({-1, 0, 0.5f}, {1, 0, 0}), kUnit, Class::boundary, 1, 2);        // in the face y = 0
  expect(ray({-1, 1, 0.5f}, {1, 0, 0}), kUnit, Class::boundary, 1, 2);        // in the face y = 1
  expect(ray({-1, -0.0f, 0.5f}, {1, -0.0f, 0}), kUnit, Class::boundary, 1, 2);  // -0 is on y = 0
  expect(ray({-1, 0, 0}, {1, 0, 0}), kUnit, Class::boundary, 1, 2);            // along an edge
  expect(ray({0.5f, 0.5f, 1}, {1, 1, 0}), kUnit, Class::boundary, 0, 0.5);     // in the top face from inside it
  expect(ray({0, 2, 0.5f}, {1, -1, 0}), kUnit, Class::boundary, 1, 1);         // touches the edge x = y = 1
  expect(ray({0, 2, 1}, {1, -1, 0}), kUnit, Class::boundary, 1, 1);            // touches the corner (1,1,1)
  expect(ray({3, 3, -1}, {-1, -1, 1}), kUnit, Class::boundary, 2, 2);          // touches the corner (1,1,1)
  // One ulp further away: misses; one ulp closer: a positive overlap.
  expect(ray({0, std::nextafter(2.0f, 3.0f), 0.5f}, {1, -1, 0}), kUnit, Class::miss);
  expect(ray({-1, std::nextafter(0.0f, -1.0f), 0.5f}, {1, 0, 0}), kUnit, Class::miss);
  const Answer closer = oracle::box_exact(ray({0, std::nextafter(2.0f, 1.0f), 0.5f}, {1, -1, 0}), kUnit);
  CHECK(closer.cls == Class::interior);
}

TEST_CASE("oracle::box_exact: flat boxes are closed: a point overlap is boundary, the plane itself boundary") {
  const Box<float> flat{{0, 0, 0}, {1, 1, 0}};
  expect(ray({0.5f, 0.5f, 1}, {0, 0, -1}), flat, Class::boundary, 1, 1);
  expect(ray({-1, 0.5f, 0}, {1, 0, 0}), flat, Class::boundary, 1, 2);
  expect(ray({-1, 0.5f, std::nextafter(0.0f, 1.0f)}, {1, 0, 0}), flat, Class::miss);
  const Box<float> point{{1, 2, 3}, {1, 2, 3}};
  expect(ray({0, 0, 0}, {1, 2, 3}), point, Class::boundary, 1, 1);
  expect(ray({0, 0, 0}, {1, 2, std::nextafter(3.0f, 4.0f)}), point, Class::miss);
}

TEST_CASE("oracle::box_exact: the range ends: touching at tmin or tmax is boundary, beyond a miss") {
  const vec3<float> o{-1, 0.5f, 0.5f}, d{1, 0, 0};
  expect(ray(o, d, 0, 1), kUnit, Class::boundary, 1, 1);
  expect(ray(o, d, 2, 3), kUnit, Class::boundary, 2, 2);
  expect(ray(o, d, 1.5f, 1.5f), kUnit, Class::boundary, 1.5, 1.5);
  expect(ray(o, d, 0, std::nextafter(1.0f, 0.0f)), kUnit, Class::miss);
  expect(ray(o, d, std::nextafter(2.0f, 3.0f), 5), kUnit, Class::miss);
  expect(ray(o, d, 1.5f, 1.25f), kUnit, Class::miss);  // tmin > tmax
  expect(ray(o, {-1, 0, 0}), kUnit, Class::miss);       // behind
  expect(ray({-1, 2, 0.5f}, {1, 0, 0}), kUnit, Class::miss);  // parallel outside
}

TEST_CASE("oracle::box_exact: an inverted box is empty, NaN, infinite input and a zero direction are invalid") {
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}), Box<float>{{1, 0, 0}, {0, 1, 1}}, Class::miss);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect(ray({-1, nan, 0.5f}, {1, 0, 0}), kUnit, Class::invalid);
  expect(ray({-1, 0.5f, 0.5f}, {0, 0, 0}), kUnit, Class::invalid);
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}, -kInf, 1), kUnit, Class::invalid);
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, -kInf), kUnit, Class::invalid);
  expect(ray({-1, 0.5f, 0.5f}, {1, 0, 0}), Box<float>{{0, 0, 0}, {kInf, 1, 1}}, Class::invalid);
}

TEST_CASE("oracle::box_exact: t is correctly rounded, huge and subnormal scales") {
  const Answer a = oracle::box_exact(ray({-1, 0.5f, 0.5f}, {3, 0, 0}), kUnit);
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 0x1.555556p-2f);
  CHECK(a.t64 == 0x1.5555555555555p-2);
  CHECK(a.t_exit32 == 0x1.555556p-1f);
  CHECK(a.t_exit64 == 0x1.5555555555555p-1);
  const float H = 0x1p120f, S = 0x1p-140f;
  expect(ray({-H, H / 2, H / 2}, {1, 0, 0}), Box<float>{{0, 0, 0}, {H, H, H}}, Class::interior, 0x1p120, 0x1p121);
  expect(ray({-S, S / 2, S / 2}, {1, 0, 0}), Box<float>{{0, 0, 0}, {S, S, S}}, Class::interior, 0x1p-140, 0x1p-139);
  expect(ray({-1, 0.5f, 0.5f}, {0x1p-100f, 0, 0}, 0, kInf), kUnit, Class::interior, 0x1p100, 0x1p101);
  expect(ray({-1, 0.5f, 0.5f}, {0x1p-149f, 0, 0}), kUnit, Class::miss);  // enters at 2^149 > FLT_MAX
}

TEST_CASE("oracle::box: the sample suite's classes and t match exactly") {
  namespace io = isect::io;
  const auto rows = io::read_case_file(ISECT_TEST_DATA "/cases/box.csv", isect::Primitive::box);
  const auto expected = io::read_expected_file(ISECT_TEST_DATA "/cases/box.expected.csv");
  REQUIRE(rows.size() == expected.size());
  REQUIRE(rows.size() >= 25);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto r = io::ray_of(rows[i]);
    const auto b = io::box_of(rows[i]);
    const auto& x = expected[i];
    INFO(rows[i].id << " (" << x.family << "): expected " << x.cls << " " << (x.has_t ? hexf(x.t) : "-"));
    REQUIRE(rows[i].id == x.id);
    for (const Answer& a : {oracle::box_exact(r, b), oracle::box(r, b), oracle::box(r, b, oracle::kT32)}) {
      INFO(describe(a));
      CHECK(std::string(oracle::class_name(a.cls)) == x.cls);
      CHECK(a.hit() == x.has_t);
      if (x.has_t) CHECK(isect::float_bits(a.t32) == isect::float_bits(x.t));
    }
  }
}

TEST_CASE("oracle::box_exact: hit or miss agrees with CGAL's do_intersect on random and adversarial cases") {
  std::size_t compared = 0, hits = 0;
  for (const std::string fam : {"random", "edges", "vertices", "grazing"}) {
    auto cases = oracle::make_box_cases(fam, fam == std::string("random") ? 3000 : 1500, 5);
    std::size_t k = 0;
    for (auto& c : cases) {
      if (++k % 3 == 0) {
        c.ray.tmin = float(k % 7) * 0.25f;
        c.ray.tmax = c.ray.tmin + float(k % 5) * 0.5f + 0.25f;
      }
      const Answer e = oracle::box_exact(c.ray, c.box);
      const bool cgal = isect::oracle::detail::cgal_do_intersect_box(c.ray, c.box);
      if (e.hit() != cgal) {
        INFO(fam << ": " << describe(c.ray) << " " << describe(c.box) << " -> " << describe(e));
        CHECK(e.hit() == cgal);
      }
      ++compared;
      hits += e.hit();
    }
  }
  CHECK(hits > 1000);
  CHECK(compared - hits > 1000);
}

TEST_CASE("oracle::box: an entry at tmin = -0 is t = +0") {
  const Ray<float> r{{0.5f, 0.5f, 0.5f}, {1, 0, 0}, -0.0f, 0.25f};
  for (const Answer& a : {oracle::box_exact(r, kUnit), oracle::box(r, kUnit), oracle::box(r, kUnit, oracle::kT32)}) {
    INFO(describe(a));
    CHECK(a.cls == Class::interior);
    CHECK(isect::float_bits(a.t32) == isect::float_bits(0.0f));
    CHECK(isect::double_bits(a.t64) == isect::double_bits(0.0));
    CHECK(a.t_exit32 == 0.25f);
  }
}
