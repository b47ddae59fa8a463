// `isect bench render` and `isect bench heightfield` (bench/src/render_bench.cpp,
// heightfield_bench.cpp): the tracer as `isect render` runs it beside Embree 3 on the same scenes
// and rays, and a terrain as height field and as triangles. Small sizes: these check the rows'
// contents, not the speed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "isect/render.hpp"
#include "isect/render_bench.hpp"

using namespace isect;

namespace {
std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
std::vector<std::string> fields(const std::string& line) {  // CSV, quoted fields without commas inside quotes
  std::vector<std::string> f;
  std::string cur;
  bool q = false;
  for (char c : line) {
    if (c == '"') q = !q;
    else if (c == ',' && !q) { f.push_back(cur); cur.clear(); }
    else cur += c;
  }
  f.push_back(cur);
  return f;
}
}  // namespace

TEST_CASE("run_render_bench: every row, both tracers on the same rays, the CSV columns filled") {
  RenderBenchOptions b;
  b.width = b.height = 32;
  b.balls_size = 2;
  b.mount_level = 4;
  b.terrain_cells = 16;
  b.reps = 1;
  b.format = "csv";
  const std::string dir = (std::filesystem::temp_directory_path() / "isect-test-bench-render").string();
  std::filesystem::remove_all(dir);
  b.scene_dir = dir;
  std::ostringstream out;
  CHECK(run_render_bench(b, out) == 0);
  INFO(out.str());
  const auto ls = lines(out.str());
  REQUIRE(ls.size() == 7);
  const auto head = fields(ls[0]);
  auto col = [&](const std::vector<std::string>& row, const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return row[i];
    FAIL("no column " << name);
    return std::string();
  };
  const std::vector<std::string> ids = render_bench_rows();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto row = fields(ls[i + 1]);
    REQUIRE(row.size() == head.size());
    CHECK(row[0] == ids[i]);
    CHECK(std::stod(col(row, "rays_per_s")) > 0);
    CHECK(std::stod(col(row, "embree_rays_per_s")) > 0);
    CHECK(std::stod(col(row, "nodes_per_ray")) > 0);
    CHECK(std::stod(col(row, "tests_per_ray")) > 0);
    CHECK(!col(row, "target").empty());
    CHECK(col(row, "command").find("isect render") == 0);
    // Eye rows trace exactly the pixels; full rows more (shadow and reflection rays).
    if (ids[i].find("-eye") != std::string::npos) CHECK(std::stoull(col(row, "rays")) == 32u * 32u);
    else CHECK(std::stoull(col(row, "rays")) > 32u * 32u + 100u);
    // Full rows compare isect's replay of the recorded rays with Embree's (ratio = replay / Embree).
    if (ids[i].find("-full") != std::string::npos) {
      CHECK(std::stod(col(row, "replay_rays_per_s")) > 0);
      CHECK(std::stod(col(row, "ratio")) ==
            Approx(std::stod(col(row, "replay_rays_per_s")) / std::stod(col(row, "embree_rays_per_s"))).epsilon(0.01));
    }
    CHECK(col(row, "methods").find("leaves=batched") != std::string::npos);
  }
  CHECK(std::filesystem::exists(dir + "/terrain.obj"));
  const render::Scene t = render::load_scene(dir + "/terrain.toml");
  std::size_t tris = 0;
  for (const render::Object& o : t.objects) tris += o.triangles.size() / 3;
  CHECK(tris == 2u * 16u * 16u);
  std::filesystem::remove_all(dir);
}

TEST_CASE("run_render_bench: unknown rows and bad sizes are refused") {
  RenderBenchOptions b;
  b.rows = {"nope"};
  std::ostringstream out;
  CHECK_THROWS_AS(run_render_bench(b, out), std::invalid_argument);
  b.rows = {};
  b.reps = 0;
  CHECK_THROWS_AS(run_render_bench(b, out), std::invalid_argument);
}

static std::uint64_t any_hits(const render::RayLog& log) {
  std::uint64_t n = 0;
  for (const render::RayRecord& x : log.rays) n += x.hit;
  return n;
}

TEST_CASE("render: the ray log holds every traced ray with the run's answer") {
  const render::Scene sc = render::builtin_scene("balls", 1);
  render::RenderOptions o;
  o.width = o.height = 24;
  o.threads = 2;
  render::RayLog log;
  o.ray_log = &log;
  const render::RenderResult r = render::render(sc, o);
  CHECK(log.rays.size() <= r.stats.total_rays());
  CHECK(log.rays.size() >= r.stats.primary + r.stats.reflection);
  std::uint64_t any = 0, closest_hits = 0;
  for (const render::RayRecord& x : log.rays) {
    any += x.any_hit;
    closest_hits += !x.any_hit && x.hit;
  }
  CHECK(any > 0);
  CHECK(closest_hits >= r.stats.primary_hits);
  CHECK(!log.thread_begin.empty());
  o.ray_log = nullptr;
  CHECK(render::render(sc, o).rgb == r.rgb);  // recording changes nothing
  // The replay traces the records again through the same geometry: the same answers, ray for ray.
  const render::ReplayResult rp = render::replay(sc, o, log);
  CHECK(rp.rays == log.rays.size());
  CHECK(rp.disagree == 0);
  CHECK(rp.hits == any_hits(log));
  CHECK(rp.nodes > 0);
  CHECK(rp.tests > 0);
  CHECK(rp.t_trace > 0);
  o.f64 = true;
  CHECK_THROWS_AS(render::replay(sc, o, log), std::invalid_argument);
}

TEST_CASE("run_heightfield_bench: a row per level, the triangles' memory and image beside the height field's") {
  HeightfieldBenchOptions h;
  h.levels = {3, 4};
  h.width = h.height = 32;
  h.reps = 1;
  h.format = "csv";
  std::ostringstream out;
  CHECK(run_heightfield_bench(h, out) == 0);
  const auto ls = lines(out.str());
  INFO(out.str());
  REQUIRE(ls.size() == 3);
  const auto r4 = fields(ls[2]);
  CHECK(r4[0] == "16");
  CHECK(r4[1] == "512");
  CHECK(std::stoull(r4[5]) > std::stoull(r4[4]));  // triangles take more memory than heights
  CHECK(std::stod(r4[10]) < 0.2);                   // the same terrain: the images are close
  h.levels = {12};
  CHECK_THROWS_AS(run_heightfield_bench(h, out), std::invalid_argument);
}
