// `isect bench oracle` (bench/src/oracle_bench.cpp) and its cgal_epeck peer
// (bench/src/cgal_epeck_engine.cpp): the peer does the oracle's job (the same class and t32 as the
// exact path on the oracle's case families), and the bench's rows are complete. Small sizes: these
// check contents, not speed.
#include <catch2/catch.hpp>

#include <string>

#include "../../bench/src/cgal_epeck_engine.hpp"
#include "isect/oracle_bench.hpp"
#include "isect/oracle_families.hpp"
#include "oracle/triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;
namespace bench = isect::bench;

TEST_CASE("bench cgal_epeck engine: the triangle does the same job (class, t32)") {
  std::size_t compared = 0;
  for (const std::string fam : {"random", "edges", "vertices"}) {
    for (const auto& c : oracle::make_triangle_cases(fam, 1000, 11)) {
      const Answer e = oracle::triangle_exact(c.ray, c.tri);
      const auto g = bench::cgal_epeck_triangle(c.ray, c.tri);
      if (g.cls != e.cls || g.t32 != e.t32) {
        INFO(fam << ": " << describe(c.ray) << " " << describe(c.tri) << " -> " << describe(e));
        CHECK(g.cls == e.cls);
        CHECK(g.t32 == e.t32);
      }
      ++compared;
    }
  }
  CHECK(compared == 3000);
}

TEST_CASE("bench cgal_epeck engine: the box does the same job (class, t32)") {
  std::size_t compared = 0;
  for (const std::string fam : {"random", "edges", "vertices", "grazing"}) {
    for (const auto& c : oracle::make_box_cases(fam, 1000, 13)) {
      const Answer e = oracle::box_exact(c.ray, c.box);
      const auto g = bench::cgal_epeck_box(c.ray, c.box);
      if (g.cls != e.cls || g.t32 != e.t32) {
        INFO(fam << ": " << describe(c.ray) << " " << describe(c.box) << " -> " << describe(e));
        CHECK(g.cls == e.cls);
        CHECK(g.t32 == e.t32);
      }
      ++compared;
    }
  }
  CHECK(compared == 4000);
}

TEST_CASE("bench oracle: times triangle and box with both engines on every family") {
  bench::OracleBenchOptions opt;
  opt.cases = 200;
  opt.repetitions = 1;
  opt.primitives = {"triangle", "box"};
  const auto rows = bench::run_oracle_bench(opt);
  REQUIRE(rows.size() == 2 * (oracle::case_families("triangle").size() + oracle::case_families("box").size()));
  for (const auto& r : rows) {
    INFO(r.primitive << "," << r.family << "," << r.engine);
    CHECK((r.engine == "isect" || r.engine == "cgal_epeck"));
    CHECK(r.cases == 200);
    CHECK(r.ns_per_case > 0);
    CHECK(r.fallback_rate >= 0);
    CHECK(r.exact_stage_rate >= 0);
    CHECK(r.fallback_rate + r.exact_stage_rate <= 1);
    if (r.engine == "cgal_epeck") CHECK(r.fallback_rate + r.exact_stage_rate == 0);
  }
}

TEST_CASE("bench oracle: --family and --no-slow-peers select rows, unknown names are errors") {
  bench::OracleBenchOptions opt;
  opt.cases = 100;
  opt.repetitions = 1;
  opt.primitives = {"box"};
  const std::string fam = oracle::case_families("box").front();
  opt.families = {fam};
  opt.cgal = false;
  const auto rows = bench::run_oracle_bench(opt);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].primitive == "box");
  CHECK(rows[0].family == fam);
  CHECK(rows[0].engine == "isect");
  CHECK(rows[0].cases == 100);
  opt.families = {"no_such_family"};
  CHECK_THROWS_WITH(bench::run_oracle_bench(opt), Catch::Contains("no_such_family") && Catch::Contains(fam));
  opt.families = {};
  opt.primitives = {"cone"};
  CHECK_THROWS_WITH(bench::run_oracle_bench(opt), Catch::Contains("unknown primitive 'cone'"));
}
