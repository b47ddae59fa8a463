// `isect bench render` (isect/render_bench.hpp): the tracer as `isect render` runs it beside
// Embree 3 on the same scenes, cameras, rays and thread count.
#include "isect/render_bench.hpp"

#if defined(ISECT_HAVE_RENDER)

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "internal.hpp"
#include "isect/arena_start.hpp"
#include "isect/render.hpp"

#ifdef ISECT_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace isect {
namespace {
using namespace isect::render;

struct RowSpec {
  std::string id;
  std::string scene;       // a load_scene() spec ("terrain" is the written TOML)
  bool eye = false;        // --primary-only
  bool tessellate = false; // --heightfield triangles
};

std::vector<RowSpec> row_specs(const RenderBenchOptions& o, const std::string& terrain) {
  const std::string balls = "builtin:balls:" + std::to_string(o.balls_size);
  const std::string mount = "builtin:mount:" + std::to_string(o.mount_level);
  return {{"balls-eye", balls, true, false},      {"terrain-eye", terrain, true, false},
          {"mount-eye", mount, true, true},       {"balls-full", balls, false, false},
          {"terrain-full", terrain, false, false}, {"mount-full", mount, false, true}};
}

// The options `isect render SCENE ...` passes for the row (cli/cmd_render.cpp's defaults: --aa
// none, rtg6, stratified light sampling, f32, the scene's depth, batched leaves).
RenderOptions options_of(const RowSpec& r, const RenderBenchOptions& o) {
  RenderOptions ro;
  ro.width = o.width;
  ro.height = o.height;
  ro.threads = o.threads;
  ro.primary_only = r.eye;
  ro.triangle = "watertight";
  return ro;
}

std::string command_of(const RowSpec& r, const RenderBenchOptions& o) {
  std::string c = "isect render " + r.scene + " --width " + std::to_string(o.width) + " --height " +
                  std::to_string(o.height) + " --threads " + std::to_string(o.threads) + " --triangle watertight";
  if (r.eye) c += " --primary-only";
  if (r.tessellate) c += " --heightfield triangles";
  return c + " --quiet";
}

Scene load(const RowSpec& r) {
  Scene s = load_scene(r.scene);
  if (r.tessellate) tessellate_heightfields(s);
  return s;
}

// ------------------------------------------------------------------------------------ Embree 3
struct EmbreeRun {
  double build_s = 0, trace_s = 0;
  std::uint64_t rays = 0, hits = 0, disagree = 0;
};

#ifdef ISECT_HAVE_EMBREE
struct EmbreeScene {
  RTCDevice dev = nullptr;
  RTCScene scene = nullptr;
  double build_s = 0;
  EmbreeScene(const Scene& sc, int threads) {
    dev = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
    if (!dev) throw std::runtime_error("embree: rtcNewDevice failed");
    const auto t0 = std::chrono::steady_clock::now();
    scene = rtcNewScene(dev);
    std::vector<float> sph, tri;
    for (const Object& o : sc.objects) {
      switch (o.kind) {
        case ShapeKind::sphere:
          for (double x : {o.center.x, o.center.y, o.center.z, o.radius}) sph.push_back(float(x));
          break;
        case ShapeKind::mesh:
          for (const dvec3& p : o.triangles)
            for (double x : {p.x, p.y, p.z}) tri.push_back(float(x));
          break;
        default:
          throw std::invalid_argument("embree side: scene '" + sc.name + "' has a shape other than spheres and triangles");
      }
      if (o.velocity != dvec3(0.0)) throw std::invalid_argument("embree side: moving objects");
    }
    if (!sph.empty()) {
      RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), sph.size() / 4));
      std::copy(sph.begin(), sph.end(), v);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    if (!tri.empty()) {
      const std::size_t nv = tri.size() / 3;
      RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
      auto* ix = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nv / 3));
      std::copy(tri.begin(), tri.end(), v);
      for (std::size_t i = 0; i < nv; ++i) ix[i] = unsigned(i);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
    build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(dev);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
};

RTCRayHit embree_ray(const float o[3], const float d[3], float tmin, float tmax) {
  RTCRayHit rh{};
  rh.ray.org_x = o[0]; rh.ray.org_y = o[1]; rh.ray.org_z = o[2];
  rh.ray.dir_x = d[0]; rh.ray.dir_y = d[1]; rh.ray.dir_z = d[2];
  rh.ray.tnear = tmin;
  rh.ray.tfar = tmax;
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// The eye rays of the image through each pixel centre, as `--aa none`: the tracer's primary tiles
// make the same rays with the same function (CameraModel::centre_dirs_f32; the lens is never on in
// the bench's scenes, as the tracer's eye rows require). trace(ctx, origin, dx, dy, dz, n) traces
// n <= 64 consecutive rays of a row and returns their hits.
template <class Trace>
EmbreeRun embree_eye_rows(const EmbreeScene& es, const Scene& sc, int W, int H, int threads, Trace&& trace) {
  EmbreeRun res;
  const CameraModel cam(sc.camera, W, H);
  if (cam.lens) throw std::invalid_argument("bench render: the eye rows take a pinhole camera");
  std::vector<std::uint64_t> row_hits(std::size_t(H), 0);
  tbb::task_arena arena(threads);
  start_arena_threads(arena);  // as the tracer's scheduler: timed with its threads running
  const auto t0 = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(0, H, [&](int y) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      std::uint64_t hits = 0;
      const float of[3] = {float(cam.cam.from.x), float(cam.cam.from.y), float(cam.cam.from.z)};
      constexpr int kRow = 64;
      float dx[kRow], dy[kRow], dz[kRow];
      for (int x0 = 0; x0 < W; x0 += kRow) {
        const int n = std::min(kRow, W - x0);
        cam.centre_dirs_f32(x0, y, n, dx, dy, dz);  // the tracer's eye rows make them so too
        hits += trace(ctx, of, dx, dy, dz, n);
      }
      row_hits[std::size_t(y)] = hits;
    });
  });
  res.trace_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto h : row_hits) res.hits += h;
  res.rays = std::uint64_t(W) * std::uint64_t(H);
  res.build_s = es.build_s;
  return res;
}

// The eye rays one at a time (rtcIntersect1).
EmbreeRun embree_eye(const EmbreeScene& es, const Scene& sc, int W, int H, int threads) {
  return embree_eye_rows(es, sc, W, H, threads,
                         [&](RTCIntersectContext& ctx, const float* of, const float* dx, const float* dy,
                             const float* dz, int n) {
                           std::uint64_t hits = 0;
                           for (int k = 0; k < n; ++k) {
                             const float df[3] = {dx[k], dy[k], dz[k]};
                             RTCRayHit rh = embree_ray(of, df, 0.f, INFINITY);
                             rtcIntersect1(es.scene, &ctx, &rh);
                             hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                           }
                           return hits;
                         });
}

// The same eye rays eight consecutive ones of a row at a time through Embree's packet API
// (rtcIntersect8, a row's last packet with its unused lanes invalid): Embree at its best on
// coherent rays, a second yardstick beside rtcIntersect1.
EmbreeRun embree_eye_packets(const EmbreeScene& es, const Scene& sc, int W, int H, int threads) {
  return embree_eye_rows(es, sc, W, H, threads,
                         [&](RTCIntersectContext& ctx, const float* of, const float* dx, const float* dy,
                             const float* dz, int n) {
                           std::uint64_t hits = 0;
                           for (int k0 = 0; k0 < n; k0 += 8) {
                             alignas(32) RTCRayHit8 p;
                             alignas(32) int valid[8];
                             for (int i = 0; i < 8; ++i) {
                               const int k = std::min(k0 + i, n - 1);
                               valid[i] = k0 + i < n ? -1 : 0;
                               p.ray.org_x[i] = of[0]; p.ray.org_y[i] = of[1]; p.ray.org_z[i] = of[2];
                               p.ray.dir_x[i] = dx[k]; p.ray.dir_y[i] = dy[k]; p.ray.dir_z[i] = dz[k];
                               p.ray.tnear[i] = 0.f;
                               p.ray.tfar[i] = INFINITY;
                               p.ray.time[i] = 0.f;
                               p.ray.mask[i] = 0xffffffffu;
                               p.ray.id[i] = 0;
                               p.ray.flags[i] = 0;
                               p.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                               p.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
                             }
                             rtcIntersect8(valid, es.scene, &ctx, &p);
                             for (int i = 0; i < 8 && k0 + i < n; ++i) hits += p.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
                           }
                           return hits;
                         });
}

// Every recorded ray, closest (rtcIntersect1) or any hit (rtcOccluded1) as the tracer traced it,
// in blocks of consecutive rays (the tracer's order) spread over the threads.
EmbreeRun embree_replay(const EmbreeScene& es, const RayLog& log, int threads) {
  EmbreeRun res;
  constexpr std::size_t kBlock = 1024;
  const std::size_t n = log.rays.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::uint64_t> hits(blocks, 0), disagree(blocks, 0);
  tbb::task_arena arena(threads);
  start_arena_threads(arena);  // as the tracer's scheduler: timed with its threads running
  const auto t0 = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      std::uint64_t h = 0, dis = 0;
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        const RayRecord& r = log.rays[i];
        RTCRayHit rh = embree_ray(r.o, r.d, std::max(r.tmin, 0.f), r.tmax);
        bool hit;
        if (r.any_hit) {
          rtcOccluded1(es.scene, &ctx, &rh.ray);
          hit = rh.ray.tfar < 0;  // Embree's occluded mark: tfar = -inf
        } else {
          rtcIntersect1(es.scene, &ctx, &rh);
          hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        h += hit;
        dis += hit != r.hit;
      }
      hits[b] = h;
      disagree[b] = dis;
    });
  });
  res.trace_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t b = 0; b < blocks; ++b) { res.hits += hits[b]; res.disagree += disagree[b]; }
  res.rays = n;
  res.build_s = es.build_s;
  return res;
}
#endif

// ------------------------------------------------------------------------- `isect render` itself
// Runs the row's command (the `isect` program) once into a fresh directory and reads the rays/s it
// wrote to its statistics JSON; 0 when it could not run.
double cli_rays_per_second(const std::string& binary, const RowSpec& r, const RenderBenchOptions& o,
                           const std::string& dir) {
  const std::string out = dir + "/cli-" + r.id + ".exr", json = dir + "/cli-" + r.id + ".json";
  std::vector<std::string> args = {binary, "render", r.scene, "--width", std::to_string(o.width), "--height",
                                   std::to_string(o.height), "--threads", std::to_string(o.threads), "--triangle",
                                   "watertight", "--quiet", "--out", out};
  if (r.eye) args.push_back("--primary-only");
  if (r.tessellate) { args.push_back("--heightfield"); args.push_back("triangles"); }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 0;
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return 0;
  std::ifstream in(json);
  if (!in) return 0;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.value("rays_per_second", 0.0);
  } catch (const std::exception&) {
    return 0;
  }
}

// ---------------------------------------------------------------------------------------- rows
struct Row {
  RowSpec spec;
  std::string command, methods;
  std::uint64_t rays = 0, hits = 0, nodes = 0, tests = 0;
  double ours = 0, embree = 0, cli = 0;  // rays/s (medians): the render, Embree's side, the CLI's render
  double replay = 0;                     // full rows: rays/s of isect's replay of the recorded rays (median)
  double embree8 = 0;                    // eye rows: Embree's rays/s through rtcIntersect8 packets (median)
  std::uint64_t embree8_disagree = 0;    // eye rows: |isect's hits - the packets' hits|
  std::uint64_t replay_disagree = 0;
  double ours_build = 0, embree_build = 0;
  std::uint64_t embree_rays = 0, embree_hits = 0, disagree = 0;
  const bench::RenderTarget* target = nullptr;
  // Against Embree, like with like: eye rows the render (eye rays, their hits and colours) against
  // Embree's eye rays; full rows isect's replay of the recorded rays against Embree's replay of them.
  double compared() const { return spec.eye ? ours : replay; }
  double ratio() const { return embree > 0 ? compared() / embree : 0; }
  double render_ratio() const { return embree > 0 ? ours / embree : 0; }
};

std::uint64_t primitive_tests(const RenderStats& s) {
  std::uint64_t n = 0;
  for (const auto& [k, v] : s.tests)
    if (k.rfind("bvh-box/", 0) != 0 && k.rfind("patch/", 0) != 0) n += v;  // cells count under both
  return n;
}

Row run_row(const RowSpec& spec, const RenderBenchOptions& o, const std::string& dir) {
  Row row;
  row.spec = spec;
  row.command = command_of(spec, o);
  for (const bench::RenderTarget& t : bench::render_targets())
    if (t.row == spec.id) row.target = &t;
  const Scene sc = load(spec);
  RenderOptions ro = options_of(spec, o);
  RayLog log;
  if (!spec.eye) {  // the rays the render traces, recorded by a run of their own (not timed)
    RenderOptions rec = ro;
    rec.ray_log = &log;
    render::render(sc, rec);
  }
#ifdef ISECT_HAVE_EMBREE
  const EmbreeScene es(sc, o.threads);
#endif
  // Per repetition: our side, Embree's, then the row's own `isect render` command (a process of
  // its own, as a user runs it), so that all three see the same machine.
  std::vector<double> ours, theirs, theirs8, cli, replays;
  ro.cancel = o.stop;
  for (int i = 0; i < o.reps; ++i) {
    if (o.stop && o.stop->load()) break;
    const RenderResult r = render::render(sc, ro);
    if (r.stats.interrupted) break;  // a cut-short render is not a repetition
    ours.push_back(r.stats.rays_per_second);
    if (i == 0) {
      row.methods = r.methods;
      row.rays = r.stats.total_rays();
      row.hits = spec.eye ? r.stats.primary_hits : 0;
      row.nodes = r.stats.bvh_nodes;
      row.tests = primitive_tests(r.stats);
      row.ours_build = r.stats.t_build;
    }
    if (!spec.eye) {  // isect's side of the like-with-like replay: the same records, blocks and threads
      const ReplayResult rp = render::replay(sc, ro, log);
      replays.push_back(rp.t_trace > 0 ? double(rp.rays) / rp.t_trace : 0);
      row.replay_disagree = rp.disagree;
    }
#ifdef ISECT_HAVE_EMBREE
    const EmbreeRun e = spec.eye ? embree_eye(es, sc, r.width, r.height, o.threads) : embree_replay(es, log, o.threads);
    theirs.push_back(e.trace_s > 0 ? double(e.rays) / e.trace_s : 0);
    row.embree_rays = e.rays;
    row.embree_hits = e.hits;
    row.embree_build = e.build_s;
    row.disagree = spec.eye ? std::uint64_t(std::llabs(std::int64_t(row.hits) - std::int64_t(e.hits))) : e.disagree;
    if (spec.eye) {
      const EmbreeRun e8 = embree_eye_packets(es, sc, r.width, r.height, o.threads);
      theirs8.push_back(e8.trace_s > 0 ? double(e8.rays) / e8.trace_s : 0);
      row.embree8_disagree = std::uint64_t(std::llabs(std::int64_t(row.hits) - std::int64_t(e8.hits)));
    }
#endif
    if (!o.isect_binary.empty() && !(o.stop && o.stop->load()))
      cli.push_back(cli_rays_per_second(o.isect_binary, spec, o, dir));
  }
  row.ours = median(ours);
  row.embree = median(theirs);
  row.replay = median(replays);
  row.embree8 = median(theirs8);
  // A command that failed to run (0) makes the column 0 ("-"), never a median of the others.
  if (!cli.empty() && std::find(cli.begin(), cli.end(), 0.0) == cli.end()) row.cli = median(cli);
  return row;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

std::string machine_line() {
  const bench::Machine m = bench::describe_machine();
  return "Machine: " + m.cpu + ", " + std::to_string(m.cores) + " hardware threads; " + m.compiler + "; " +
         m.build_type + " build (" + m.flags + ").";
}

std::vector<std::string> render_bench_rows() {
  std::vector<std::string> ids;
  for (const RowSpec& r : row_specs(RenderBenchOptions{}, "")) ids.push_back(r.id);
  return ids;
}

int run_render_bench(const RenderBenchOptions& o, std::ostream& out) {
  if (o.width < 1 || o.height < 1 || o.threads < 1 || o.reps < 1)
    throw std::invalid_argument("bench render: width, height, threads and reps must be >= 1");
  const std::vector<std::string> all = render_bench_rows();
  for (const std::string& id : o.rows)
    if (std::find(all.begin(), all.end(), id) == all.end())
      throw std::invalid_argument("bench render: unknown row '" + id + "'");
  auto wanted = [&](const std::string& id) {
    return o.rows.empty() || std::find(o.rows.begin(), o.rows.end(), id) != o.rows.end();
  };
  std::string dir = o.scene_dir;
  if (dir.empty()) {
    char tmpl[] = "/tmp/isect-bench-render-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("bench render: cannot create a temporary directory");
    dir = tmpl;
  }
  std::string terrain;
  for (const RowSpec& r : row_specs(o, "terrain"))
    if (wanted(r.id) && r.scene == "terrain") terrain = write_terrain_scene(dir, o.terrain_cells);
  std::vector<Row> rows;
  for (const RowSpec& r : row_specs(o, terrain)) {
    if (o.stop && o.stop->load()) break;
    if (!wanted(r.id)) continue;
    Row row = run_row(r, o, dir);
    if (row.rays) rows.push_back(std::move(row));  // rays: its first repetition was completed
  }

  int rc = 0;
  for (const Row& r : rows)
    if (r.rays && (double(r.disagree) > 0.005 * double(r.spec.eye ? r.rays : r.embree_rays) ||
                   double(r.embree8_disagree) > 0.005 * double(r.rays)))
      rc = 1;
  auto per_ray = [](std::uint64_t n, const Row& r) { return r.rays ? double(n) / double(r.rays) : 0; };
  const std::string embree = bench::embree_version();
  if (o.format == "csv") {
    out << "row,command,methods,rays,rays_per_s,ns_per_ray,nodes_per_ray,tests_per_ray,embree_rays_per_s,ratio,"
           "target,met,cli_rays_per_s,hit_disagreements,replay_rays_per_s,render_ratio,replay_disagreements,"
           "embree_rtcintersect8_rays_per_s,ratio_rtcintersect8\n";
    for (const Row& r : rows)
      out << r.spec.id << ",\"" << r.command << "\",\"" << r.methods << "\"," << r.rays << ',' << fmt("%.0f", r.ours)
          << ',' << fmt("%.2f", r.ours > 0 ? 1e9 / r.ours : 0) << ',' << fmt("%.2f", per_ray(r.nodes, r)) << ','
          << fmt("%.2f", per_ray(r.tests, r)) << ',' << fmt("%.0f", r.embree) << ',' << fmt("%.3f", r.ratio()) << ','
          << (r.target ? r.target->op + fmt("%.2f", r.target->value) : "") << ','
          << (r.target ? (bench::meets(r.target->op, r.ratio(), r.target->value) ? "yes" : "no") : "") << ','
          << fmt("%.0f", r.cli) << ',' << r.disagree << ',' << fmt("%.0f", r.replay) << ','
          << fmt("%.3f", r.render_ratio()) << ',' << r.replay_disagree << ',' << fmt("%.0f", r.embree8) << ','
          << fmt("%.3f", r.embree8 > 0 ? r.ours / r.embree8 : 0) << '\n';
  } else if (o.format == "json") {
    nlohmann::ordered_json j;
    j["width"] = o.width;
    j["height"] = o.height;
    j["threads"] = o.threads;
    j["reps"] = o.reps;
    j["embree"] = embree;
    for (const Row& r : rows) {
      nlohmann::ordered_json x;
      x["row"] = r.spec.id;
      x["command"] = r.command;
      x["methods"] = r.methods;
      x["rays"] = r.rays;
      x["rays_per_s"] = r.ours;
      x["ns_per_ray"] = r.ours > 0 ? 1e9 / r.ours : 0;
      x["nodes_per_ray"] = per_ray(r.nodes, r);
      x["tests_per_ray"] = per_ray(r.tests, r);
      x["build_s"] = r.ours_build;
      if (!r.spec.eye) x["replay_rays_per_s"] = r.replay;
      x["embree_rays_per_s"] = r.embree;
      x["embree_build_s"] = r.embree_build;
      x["ratio"] = r.ratio();
      x["render_ratio"] = r.render_ratio();
      if (r.target) x["target"] = r.target->op + " " + fmt("%.2f", r.target->value);
      x["cli_rays_per_s"] = r.cli;
      x["hit_disagreements"] = r.disagree;
      if (!r.spec.eye) x["replay_disagreements"] = r.replay_disagree;
      if (r.spec.eye) {
        x["embree_rtcintersect8_rays_per_s"] = r.embree8;
        x["ratio_rtcintersect8"] = r.embree8 > 0 ? r.ours / r.embree8 : 0;
      }
      j["rows"].push_back(x);
    }
    out << j.dump(1) << "\n";
  } else {
    out << "isect bench render: " << o.width << "x" << o.height << ", " << o.threads << " threads, median of " << o.reps
        << " repetitions per side, the sides in turn; Embree " << (embree.empty() ? "(not built)" : embree)
        << " with its defaults (RTC_SCENE_FLAG_NONE). isect render: render::render() with the options of the row's"
           " command, rays/s = rays / trace time as isect render prints it (ns/ray = 1e9 / (rays/s), wall clock over"
           " the threads; nodes and tests per ray from its counters). Eye rows: isect's side is that render (pixel-centre"
           " eye rays, closest hits, normal colours; two rays' traversals interleaved), Embree's the same eye rays through"
           " rtcIntersect1, one at a time (ray generation included, no colours); the notes give Embree's rtcIntersect8"
           " packets of eight consecutive eye rays too. Full rows: the render records every ray it traces (eye, shadow, reflection) with"
           " its segment; isect replay (Geometry::closest / occluded) and Embree (rtcIntersect1 / rtcOccluded1) trace"
           " those records as traced, in blocks of 1024 on the same threads, and isect/embree is replay against"
           " Embree (the same ray work); the whole render against Embree's replay is in the notes. isect render (CLI):"
           " the row's command run as a process of its own in each repetition, its printed rays/s (median; in"
           " brackets against the bench's render).\n\n"
        << machine_line() << "\n\n"
        << "| row | rays | isect render rays/s | ns/ray | nodes/ray | tests/ray | isect replay rays/s | embree3 rays/s |"
           " isect/embree | target | isect render (CLI) rays/s |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
    for (const Row& r : rows) {
      out << "| " << r.spec.id << " | " << r.rays << " | " << fmt("%.3g", r.ours) << " | "
          << fmt("%.1f", r.ours > 0 ? 1e9 / r.ours : 0) << " | " << fmt("%.2f", per_ray(r.nodes, r)) << " | "
          << fmt("%.2f", per_ray(r.tests, r)) << " | " << (r.spec.eye ? std::string("-") : fmt("%.3g", r.replay))
          << " | " << fmt("%.3g", r.embree) << " | " << fmt("%.2f", r.ratio()) << " | ";
      if (r.target)
        out << r.target->op << " " << fmt("%.1f", r.target->value) << ": "
            << (bench::meets(r.target->op, r.ratio(), r.target->value) ? "met" : "NOT met");
      out << " | " << (r.cli > 0 ? fmt("%.3g", r.cli) + " (" + fmt("%.0f", 100 * r.cli / r.ours) + "%)" : "-") << " |\n";
    }
    out << "\n";
    for (const Row& r : rows) {
      out << "- " << r.spec.id << ": `" << r.command << "`; " << r.methods << "; build " << fmt("%.3f", r.ours_build)
          << " s (embree " << fmt("%.3f", r.embree_build) << " s)";
      if (!r.spec.eye)
        out << "; the whole render against Embree's replay: " << fmt("%.2f", r.render_ratio())
            << "; replay answers differing from the render's: " << r.replay_disagree;
      if (r.spec.eye && r.embree8 > 0)
        out << "; Embree rtcIntersect8 packets: " << fmt("%.3g", r.embree8) << " rays/s, isect against them "
            << fmt("%.2f", r.ours / r.embree8);
      if (r.disagree) out << "; hits differing from Embree's: " << r.disagree;
      if (r.embree8_disagree) out << "; hits differing from Embree's packets: " << r.embree8_disagree;
      out << "\n";
    }
  }
  if (rc) out << "hit counts disagree with Embree's (rtcIntersect1 or rtcIntersect8) on more than 0.5% of a row's rays\n";
  for (const Row& r : rows)
    if (r.replay_disagree) {
      out << r.spec.id << ": isect's replay answered " << r.replay_disagree << " rays otherwise than the render\n";
      rc = 1;
    }
  return rc;
}

}  // namespace isect

#endif  // ISECT_HAVE_RENDER
