// The isect program as a user runs it: exit codes, CSV shape, errors that name file, line, column.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "isect/casefile.hpp"
#include "isect/registry.hpp"
#include "run.hpp"

namespace {

using isect::test::lines;
using isect::test::run;
using isect::test::Run;
using isect::test::scratch;

const std::string kCases = std::string(ISECT_TEST_DATA) + "/cases/";

}  // namespace

TEST_CASE("isect --help: lists the subcommands and exits 0", "[cli]") {
  const Run r = run("--help");
  CHECK(r.code == 0);
  for (const char* sub : {"methods", "eval", "explain", "report"}) CHECK_THAT(r.out, Catch::Contains(sub));
}

TEST_CASE("isect methods: every registered method with its precisions", "[cli]") {
  const Run r = run("methods");
  REQUIRE(r.code == 0);
  for (auto p : {isect::Primitive::triangle, isect::Primitive::box, isect::Primitive::sphere, isect::Primitive::patch})
    for (std::size_t i = 0; i < isect::method_count(p); ++i)
      CHECK_THAT(r.out, Catch::Contains(isect::method_info(p, i).name));
  for (const char* name : {"badouel", "moller_trumbore", "segura_feito", "watertight", "slab_naive", "slab",
                           "slab_robust", "geometric", "algebraic", "stable", "bilinear", "reshetov",
                           "two_triangles", "nearest"})
    CHECK_THAT(r.out, Catch::Contains(name));
  // Aligned columns: the precisions column starts at the header's position on every line, also
  // after the longest method name (moller_trumbore_fma overflowed a fixed width once).
  std::istringstream lines(r.out);
  std::string header, line;
  std::getline(lines, header);
  const std::size_t col = header.find("precisions");
  REQUIRE(col != std::string::npos);
  int rows = 0;
  while (std::getline(lines, line)) {
    INFO(line);
    CHECK((line.compare(col, 7, "f32,f64") == 0 || line.compare(col, 5, "exact") == 0));
    CHECK(line[col - 1] == ' ');
    ++rows;
  }
  CHECK(rows > 15);
  const Run box = run("methods box");
  CHECK(box.code == 0);
  CHECK_THAT(box.out, Catch::Contains("slab_robust") && !Catch::Contains("watertight"));
  CHECK(run("methods cube").code == 2);
}

TEST_CASE("isect eval: one row per case, method and precision, header first", "[cli]") {
  for (const char* prim : {"triangle", "box", "sphere", "patch"}) {
    const auto p = *isect::io::parse_primitive(prim);
    const std::size_t ncases = isect::io::read_case_file(kCases + prim + ".csv", p).size();
    const Run r = run(std::string("eval ") + prim + " --input " + kCases + prim + ".csv");
    INFO(prim << ": " << r.err);
    REQUIRE(r.code == 0);
    const auto l = lines(r.out);
    REQUIRE(!l.empty());
    CHECK(l[0].rfind("id,method,precision,hit,t", 0) == 0);
    CHECK(l.size() == 1 + ncases * (isect::method_count(p) * 2 + 1));
  }
  const Run one = run("eval sphere --input " + kCases + "sphere.csv --methods stable --precision f32");
  REQUIRE(one.code == 0);
  const auto l = lines(one.out);
  CHECK(l[0] == "id,method,precision,hit,t,class");
  // s_random0 is an interior hit at 0x1.72f068p+1 (sphere.expected.csv); float `stable` is close.
  CHECK(l[1].rfind("s_random0,stable,f32,1,0x1.72f0", 0) == 0);
}

TEST_CASE("isect eval: the exact method prints the class and the correctly rounded t", "[cli]") {
  const Run r = run("eval triangle --input " + kCases + "triangle.csv --methods exact");
  REQUIRE(r.code == 0);
  const auto l = lines(r.out);
  const auto expected = isect::io::read_expected_file(kCases + "triangle.expected.csv");
  REQUIRE(l.size() == expected.size() + 1);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto f = isect::io::split_csv(l[i + 1]);
    REQUIRE(f.size() == 8);
    CHECK(std::string(f[0]) == expected[i].id);
    CHECK(std::string(f[2]) == "exact");
    CHECK(std::string(f[7]) == expected[i].cls);
    if (expected[i].has_t) CHECK(isect::io::parse_float32(f[4]) == expected[i].t);
  }
}

TEST_CASE("isect eval: a malformed file stops with exit 2, names file, line and column, prints nothing", "[cli]") {
  const std::string path = scratch("bad.csv");
  {
    std::ifstream in(kCases + "box.csv");
    std::ofstream out(path);
    std::string line;
    for (int i = 0; std::getline(in, line) && i < 5; ++i) {
      if (i == 3) line.replace(line.find(',') + 1, 0, "x");  // corrupt ox on line 4
      out << line << '\n';
    }
  }
  const Run r = run("eval box --input " + path);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains(path + ":4:2") && Catch::Contains("(ox)"));

  const Run wrong = run("eval sphere --input " + kCases + "box.csv");
  CHECK(wrong.code == 2);
  CHECK(wrong.out.empty());
  CHECK_THAT(wrong.err, Catch::Contains("box.csv:1:10"));

  CHECK(run("eval box --input /nonexistent.csv").code == 2);
  CHECK(run("eval box --input " + kCases + "box.csv --methods nope").code == 2);
  CHECK(run("eval box --input " + kCases + "box.csv --precision f16").code == 2);
  CHECK(run("eval box").code == 2);
}

TEST_CASE("isect explain: every method beside the exact answer", "[cli]") {
  const Run r = run("explain sphere 0,0,-5,0,0,1,0,inf,0,0,0,1");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("exact: interior") && Catch::Contains("0x1p+2"));
  CHECK_THAT(r.out, Catch::Contains("stable") && Catch::Contains("right"));
  const Run bad = run("explain sphere 0,0,-5");
  CHECK(bad.code == 2);
}

TEST_CASE("isect report suites: the sample suites' table covers every primitive and method", "[cli]") {
  const Run r = run("report suites");
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* s : {"## triangle", "## box", "## sphere", "## patch", "watertight f32", "slab_robust f64"})
    CHECK_THAT(r.out, Catch::Contains(s));
}

#ifdef ISECT_HAVE_BENCH  // bench and table cost: only where the bench module is built
TEST_CASE("isect bench: --format is checked, and `bench render` takes md, csv and json", "[cli]") {
  CHECK(run("bench triangle --format json").code == 2);  // json is for `bench render` only
  CHECK(run("bench triangle --format xml").code != 0);
  // One small row: the formats' shape, not the speed (tests/bench/render_bench.cpp checks the rows).
  const std::string small = "bench render --rows balls-eye --width 16 --height 16 --reps 1";
  const Run r = run(small + " --format json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.front() == '{');
  CHECK_THAT(r.out, Catch::Contains("\"ratio\":") && Catch::Contains("\"embree_rays_per_s\":"));
  const Run c = run(small + " --format csv");
  REQUIRE(c.code == 0);
  CHECK(c.out.rfind("row,command,methods,rays,rays_per_s,ns_per_ray,nodes_per_ray,tests_per_ray,embree_rays_per_s,ratio,", 0) == 0);
  CHECK(run("bench render --rows nope").code == 2);
}
#endif

#ifdef ISECT_HAVE_BENCH  // bench and table cost: only where the bench module is built
TEST_CASE("isect bench: the CSV holds every triangle method in both precisions, the batched kernels and the peers",
          "[cli]") {
  // A short run: the shape of the output is checked, not its times (benchmarks are not tests).
  const Run r = run("bench triangle --family random,random_1x64,random_1x8 --cases 128 --reps 3 --min-rep-ms 0.05 --no-slow-peers -q");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::vector<std::string> ls = lines(r.out);
  std::vector<std::vector<std::string>> rows;
  bool header = false, probe = false, identical = false, embree = true;
  for (const std::string& l : ls) {
    if (l == "primitive,method,precision,mode,family,cases,ns_per_case,ns_spread") header = true;
    if (l.rfind("# pipe probe", 0) == 0) probe = l.find("compare") != std::string::npos && l.find("blend") != std::string::npos;
    if (l.find("embree: not built") != std::string::npos) embree = false;
    const std::string same = "# batch8 answers identical to the scalar twins: ";
    if (l.rfind(same, 0) == 0) {
      // "K/N lanes": every lane of every batched kernel matched its scalar twin when K == N > 0.
      const std::string f = l.substr(same.size(), l.find(" lanes") - same.size());
      const std::size_t slash = f.find('/');
      identical = slash != std::string::npos && f.substr(0, slash) == f.substr(slash + 1) && f[0] != '0';
    }
    if (l.empty() || l[0] == '#' || l.rfind("primitive,", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    REQUIRE(cells.size() == 8);
    const double ns = std::stod(cells[6]);
    CHECK(ns > 0);
    CHECK(ns < 1e9);
    rows.push_back(cells);
  }
  CHECK(header);
  CHECK(probe);
  CHECK(identical);
  auto has = [&](const std::string& method, const char* precision, const char* mode, const char* family = "random") {
    for (const auto& c : rows)
      if (c[0] == "triangle" && c[1] == method && c[2] == precision && c[3] == mode && c[4] == family) return true;
    return false;
  };
  // The one-ray set: the one-ray kernels, with the 8-ray kernels and the scalar twins on the same
  // pairs, and the two one-ray targets.
  for (const char* k : {"moller_trumbore_1ray", "moller_trumbore_fma_1ray", "watertight_1ray", "moller_trumbore",
                        "moller_trumbore_fma", "watertight"})
    CHECK(has(k, "f32", "batch8", "random_1x64"));
  for (const char* k : {"moller_trumbore", "moller_trumbore_fma", "watertight"}) CHECK(has(k, "f32", "scalar", "random_1x64"));
  CHECK_FALSE(has("watertight_1ray", "f32", "batch8"));  // one-ray rows only on the one-ray sets
  for (const char* k : {"moller_trumbore_1ray", "watertight_1ray", "moller_trumbore"})
    CHECK(has(k, "f32", "batch8", "random_1x8"));
  CHECK(r.out.find("# information: with a ray per pack (random_1x8), batch8 watertight_1ray / batch8 moller_trumbore = ") !=
        std::string::npos);
  CHECK(r.out.find("# target: batch8 watertight_1ray / batch8 moller_trumbore (random_1x64) = ") != std::string::npos);
  CHECK(r.out.find("# target: batch8 watertight_1ray / batch8 moller_trumbore_1ray (random_1x64) = ") !=
        std::string::npos);
  for (const isect::TriangleMethod& m : isect::triangle_methods()) {
    INFO(m.info.name);
    CHECK(has(m.info.name, "f32", "scalar"));
    CHECK(has(m.info.name, "f64", "scalar"));
  }
  for (const char* k : {"moller_trumbore", "moller_trumbore_fma", "watertight"}) CHECK(has(k, "f32", "batch8"));
  for (const char* p : {"moller_trumbore_avx2_handwritten", "moller_trumbore_fma_avx2_handwritten"})
    CHECK(has(p, "f32", "peer"));
  CHECK(has("exact_filtered", "exact", "peer"));
  CHECK(has("cgal_epick_do_intersect", "exact", "peer"));
  if (embree)
    for (const char* p : {"embree_rtcIntersect1_one", "embree_rtcIntersect8_group8", "embree_rtcIntersect1_mesh",
                          "embree_rtcIntersect8_mesh", "embree_rtcIntersect1_one_robust"})
      CHECK(has(p, "f32", "peer"));
}
#endif

#ifdef ISECT_HAVE_BENCH
TEST_CASE("isect table cost: a campaign and a bench CSV give cost.md, cost.csv and the PNG and SVG plots", "[cli]") {
  const std::string dir = scratch("cost");
  REQUIRE(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()) == 0);
  REQUIRE(run("fuzz triangle -n 4000 -q -o " + dir + "/camp").code == 0);
  REQUIRE(run("bench triangle --family random,random_1x64 --cases 128 --reps 3 --min-rep-ms 0.05 --no-peers -q -o " +
              dir + "/bench.csv")
              .code == 0);
  const Run r = run("table cost triangle --from " + dir + "/camp --bench " + dir + "/bench.csv -o " + dir + "/cost");
  INFO(r.err);
  REQUIRE(r.code == 0);
  using isect::test::slurp;
  for (const char* what : {"error", "bits"}) {
    const std::string png = slurp(dir + "/cost/cost-triangle-" + what + ".png");
    const std::string svg = slurp(dir + "/cost/cost-triangle-" + what + ".svg");
    CHECK(png.size() > 1000);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("watertight_1ray") != std::string::npos);  // a point label
  }
  CHECK(slurp(dir + "/cost/cost.md").find("| watertight_1ray | f32 | batch8 |") != std::string::npos);
  // A one-ray kernel answers bit for bit as its twin: its accuracy columns are the twin's, only its
  // time differs. Columns 6.. of cost.csv: checks, false miss/hit rates, leaks, groups, bits.
  std::map<std::string, std::string> acc;
  for (const std::string& l : lines(slurp(dir + "/cost/cost.csv"))) {
    std::vector<std::string> c;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c.size() < 13 || c[0] != "triangle" || c[2] != "f32" || c[3] != "batch8") continue;
    std::string tail;
    for (std::size_t i = 6; i < 13; ++i) tail += c[i] + ",";
    acc[c[1]] = tail;
  }
  REQUIRE(acc.count("watertight_1ray"));
  REQUIRE(acc.count("watertight"));
  CHECK(acc["watertight_1ray"] == acc["watertight"]);
  CHECK(acc["moller_trumbore_1ray"] == acc["moller_trumbore"]);
  const std::string checks = acc["watertight"].substr(0, acc["watertight"].find(','));
  CHECK(!checks.empty());  // the campaign's counts are there (not an empty join)
  CHECK(std::atoll(checks.c_str()) > 0);
  std::system(("rm -rf '" + dir + "'").c_str());
}
#endif
