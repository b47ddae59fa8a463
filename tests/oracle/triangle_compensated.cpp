// The compensated t stage of the triangle oracle (oracle/src/triangle.cpp, docs/oracle-filter.md,
// "Triangle, t compensated"): on the hits the filter proves interior but whose t it cannot round
// (nearly parallel rays), it gives the GMP path's t32 and answers nearly all of them, so that they
// need no exact arithmetic; and it refuses rays whose leaves (differences of the inputs) round,
// which its exact sums of doubles would not hold.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../../oracle/src/stages.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/oracle_families.hpp"
#include "triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;
namespace od = isect::oracle::detail;

TEST_CASE("oracle::triangle compensated t: the exact t32 on the grazing hits the filter cannot round",
          "[oracle][triangle][compensated]") {
  std::size_t straddling = 0, answered = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    for (const oracle::TriangleCase& c : oracle::make_triangle_cases("grazing", 20000, seed)) {
      Answer f;
      if (od::triangle_filter_stage(c.ray, c.tri, oracle::kT32, f)) continue;
      Answer x;
      if (!od::triangle_exact_t_stage(c.ray, c.tri, oracle::kT32, x)) continue;  // not a proven interior hit
      ++straddling;
      Answer a;
      if (!od::triangle_compensated_t_stage(c.ray, c.tri, oracle::kT32, a)) continue;
      ++answered;
      const Answer e = oracle::triangle_exact(c.ray, c.tri);
      INFO(describe(c.ray) << " " << describe(c.tri));
      INFO("exact: " << describe(e) << "; compensated: " << describe(a));
      REQUIRE(a.cls == Class::interior);
      REQUIRE(e.cls == Class::interior);
      REQUIRE(std::memcmp(&a.t32, &e.t32, 4) == 0);
    }
  }
  INFO(straddling << " proven hits whose t the filter could not round, " << answered << " rounded by the stage");
  CHECK(straddling > 1000);  // ~2.9% of 60000: the stage has work here
  CHECK(answered * 100 >= straddling * 99);
}

// Nearly parallel rays from an origin near the world origin (coordinates ~2^-30, bits down to
// 2^-54) over a triangle of size ~1 whose plane passes within ~2^-25 of it: a - o needs more than
// 53 bits, so the leaves A round, and T = A.(e1 x e2), small next to its terms (the ray grazes),
// carries their error divided by the tilt: ~2^-28 of t, as much as the filter's own.
TEST_CASE("oracle::triangle compensated t: refuses rays whose leaves round", "[oracle][triangle][compensated]") {
  std::mt19937_64 rng(0x7a11);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * (double(rng() >> 11) * 0x1p-53); };
  auto unit = [&] {
    for (;;) {
      const double x = uni(-1, 1), y = uni(-1, 1), z = uni(-1, 1), l = std::sqrt(x * x + y * y + z * z);
      if (l > 0.1 && l < 1) return vec3<double>(x / l, y / l, z / l);
    }
  };
  std::size_t tried = 0, refused = 0;
  for (int i = 0; i < 200000 && tried < 2000; ++i) {
    const vec3<double> N = unit(), w = unit();
    const vec3<double> U0{N.y * w.z - N.z * w.y, N.z * w.x - N.x * w.z, N.x * w.y - N.y * w.x};
    const double ul = std::sqrt(U0.x * U0.x + U0.y * U0.y + U0.z * U0.z);
    if (ul < 0.1) continue;
    const vec3<double> U = U0 / ul, V{N.y * U.z - N.z * U.y, N.z * U.x - N.x * U.z, N.x * U.y - N.y * U.x};
    auto in_plane = [&](double x, double y) {
      const vec3<double> p = U * x + V * y;
      return vec3<float>{float(p.x), float(p.y), float(p.z)};
    };
    const Triangle<float> tri{in_plane(uni(1, 2), uni(-1, 1)), in_plane(uni(2, 3), uni(-1, 1)),
                              in_plane(uni(1, 3), uni(1, 2))};
    const vec3<float> o{float(uni(-1, 1) * 0x1p-30), float(uni(-1, 1) * 0x1p-30), float(uni(-1, 1) * 0x1p-30)};
    const double al = uni(0.2, 0.4), be = uni(0.2, 0.4);
    auto target = [&](double av, double bv, double cv, double ov) { return av + al * (bv - av) + be * (cv - av) - ov; };
    const double dx = target(tri.a.x, tri.b.x, tri.c.x, o.x), dy = target(tri.a.y, tri.b.y, tri.c.y, o.y),
                 dz = target(tri.a.z, tri.b.z, tri.c.z, o.z), len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Ray<float> r = ray(o, {float(dx / len), float(dy / len), float(dz / len)});
    Answer f, x;
    if (od::triangle_filter_stage(r, tri, oracle::kT32, f)) continue;
    if (!od::triangle_exact_t_stage(r, tri, oracle::kT32, x)) continue;  // a proven interior hit only
    ++tried;
    Answer a;
    if (!od::triangle_compensated_t_stage(r, tri, oracle::kT32, a)) {
      ++refused;
      continue;
    }
    const Answer e = oracle::triangle_exact(r, tri);
    INFO(describe(r) << " " << describe(tri));
    INFO("exact: " << describe(e) << "; compensated: " << describe(a));
    REQUIRE(std::memcmp(&a.t32, &e.t32, 4) == 0);
  }
  INFO(tried << " proven interior hits the filter could not round, " << refused << " refused by the stage");
  CHECK(tried >= 2000);
  CHECK(refused * 10 > tried * 9);  // the leaves round in nearly every one
}

// Issue 15's target: at most 2% of the oracle's calls reach exact arithmetic (the expansion
// stages or GMP) on every triangle family, the campaigns' (seed 1, as `isect fuzz triangle`
// asks: kT32) and the benchmark's. Before the compensated t stage: campaign selfhit 22%, grazing
// 5.6%, sliver 2.1%, bench grazing 2.9%.
TEST_CASE("oracle::triangle: at most 2% exact-stage answers on every triangle family", "[oracle][triangle][compensated]") {
  const auto& names = isect::fuzz::family_names(isect::Primitive::triangle);
  auto check = [](const std::string& name) {
    const oracle::Stats s = oracle::stats();
    INFO(name << ": " << s.calls << " calls, " << s.exact_stage << " exact-stage answers, " << s.fallbacks
              << " GMP fallbacks");
    CHECK(s.calls > 0);
    CHECK((s.exact_stage + s.fallbacks) * 50 <= s.calls);
  };
  for (int f = 0; f < int(names.size()); ++f) {
    oracle::reset_stats();
    for (std::uint64_t i = 0; i < 20000; ++i) {
      isect::fuzz::TriangleCase c;
      isect::fuzz::generate(f, 1, i, c);
      for (int j = 0; j < c.count; ++j) (void)oracle::triangle(c.ray, c.tri[j], oracle::kT32);
    }
    check("campaign " + names[std::size_t(f)]);
  }
  for (const std::string& fam : oracle::case_families("triangle")) {
    oracle::reset_stats();
    for (const oracle::TriangleCase& c : oracle::make_triangle_cases(fam, 20000, 1))
      (void)oracle::triangle(c.ray, c.tri, oracle::kT32);
    check("bench " + fam);
  }
}

// The filtered oracle's input check (valid_triangle_input, eight floats at a time) against the
// rule: each of the 21 floats made NaN, +inf or -inf is invalid, except tmax = +inf; a zero
// direction is invalid.
TEST_CASE("oracle::triangle: every non-finite input field is invalid, tmax = +inf is not", "[oracle][triangle]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Ray<float> r0 = ray({0.25f, 0.25f, 1}, {0, 0, -1}, 0, 2);
  const Triangle<float> t0{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  REQUIRE(oracle::triangle(r0, t0, oracle::kT32).cls == Class::interior);
  for (int field = 0; field < 17; ++field) {
    for (float bad : {nan, kInf, -kInf}) {
      Ray<float> r = r0;
      Triangle<float> t = t0;
      float* f = field < 3 ? &r.o[field] : field < 6 ? &r.d[field - 3] : field == 6 ? &r.tmin : field == 7 ? &r.tmax
                 : field < 11 ? &t.a[field - 8] : field < 14 ? &t.b[field - 11] : &t.c[field - 14];
      *f = bad;
      INFO("field " << field << " = " << bad);
      const Class want = field == 7 && bad == kInf ? Class::interior : Class::invalid;
      CHECK(oracle::triangle(r, t, oracle::kT32).cls == want);
    }
  }
  CHECK(oracle::triangle(ray({0.25f, 0.25f, 1}, {0, -0.0f, 0}), t0, oracle::kT32).cls == Class::invalid);
}
