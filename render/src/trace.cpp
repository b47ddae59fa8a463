// render(): a run from the scene to the image. Builds the run's Frame (scene_convert.hpp), then
// schedules the pixels (schedule.hpp): for `corners` and `adaptive` first the (W+1)(H+1)
// pixel-corner samples, one task per corner row, each traced once and shared by the up to four
// pixels that touch it; then the tiles. Statistics are summed per thread (trace_stats.hpp).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <tbb/enumerable_thread_specific.h>

#include "isect/numbers.hpp"
#include "isect/render.hpp"
#include "pixel_sampler.hpp"
#include "scene_convert.hpp"
#include "precision_check.hpp"
#include "schedule.hpp"

namespace isect::render {
namespace {
using namespace detail;

long peak_rss_kb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

// t_start: when the tracing began (after the buffers and the threads were set up).
template <class T> void run(Frame<T>& fr, RenderResult& res, std::chrono::steady_clock::time_point& t_start) {
  const RenderOptions& opt = fr.opt;
  const int W = fr.W, H = fr.H;
  res.width = W; res.height = H; res.plan = fr.plan;
  res.notes = fr.sc.notes;
  res.rgb.assign(std::size_t(W) * H * 3, 0.f);
  res.spp.assign(std::size_t(W) * H, 0.f);
  std::vector<PixelMaps> maps(opt.maps ? std::size_t(W) * H : 0);
  tbb::enumerable_thread_specific<ThreadStats> tls;
  const int ts = std::max(4, opt.tile);
  const int tx = (W + ts - 1) / ts, ty = (H + ts - 1) / ts;
  const bool corners = opt.aa == PixelSampling::corners, adaptive = opt.aa == PixelSampling::adaptive;
  const bool lattice = corners || adaptive;
  const int corner_tasks = lattice ? H : 0, tile_tasks = corners ? 0 : tx * ty;
  Scheduler sched(opt, corner_tasks + tile_tasks);
  Integrator<T> integrator(fr);
  PixelSampler<T> sampler(fr, integrator, sched.stop());
  sampler.set_maps(maps.empty() ? nullptr : maps.data());

  std::vector<char> corner_row_done(lattice ? std::size_t(H) + 1 : 0, 0);
  std::vector<char> tile_done(std::size_t(tile_tasks), 0);
  sched.start();
  t_start = std::chrono::steady_clock::now();
  auto corner_row = [&](int row) {
    ThreadStats& st = tls.local();
    // Rows H-1 and H go to one task: both are credited to pixel row H-1 in the maps.
    for (int j = row; j <= (row == H - 1 ? H : row); ++j) {
      sampler.corner_row(j, st);
      // An interrupted row is incomplete: the pixels that need it are left out.
      if (!sched.stopped()) corner_row_done[std::size_t(j)] = 1;  // one task per row: no two tasks write one element
    }
  };
  // Eye rays through pixel centres, primary_only, no lens or time samples: the tile's hits first,
  // then their colours (see primary_tile).
  const bool flat_tiles = opt.primary_only && opt.aa == PixelSampling::none && !fr.plan.lens && !fr.plan.time;
  auto tile_body = [&](int tile) {
    ThreadStats& st = tls.local();
    const int x0 = (tile % tx) * ts, y0 = (tile / tx) * ts;
    tile_done[std::size_t(tile)] = 1;  // set before the work: only read after an uncancelled task ran
    if (flat_tiles) {
      sampler.primary_tile(x0, y0, std::min(W, x0 + ts), std::min(H, y0 + ts), res, st);
      return;
    }
    for (int y = y0; y < std::min(H, y0 + ts); ++y)
      for (int x = x0; x < std::min(W, x0 + ts); ++x) {
        if (sched.stopped()) return;
        const std::size_t pi = std::size_t(y) * W + x;
        int n = 0;
        const dvec3 c = sampler.pixel(x, y, st, n);
        if (sched.stopped()) return;  // a pixel the stop interrupted is left out (spp 0)
        res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
        res.spp[pi] = float(n);
      }
  };
  sched.run(corner_tasks, corner_row);
  // Refinement needs every corner; after a cancelled corner pass the loop below fills in what it can.
  if (!sched.stopped()) sched.run(tile_tasks, tile_body);
  if (lattice) {
    // corners: every pixel is the mean of its four corners. adaptive, interrupted: a pixel its
    // tile did not reach, whose four corners were traced, gets that mean too (the unrefined
    // estimate), so a Ctrl-C in the corner pass still writes the rows it finished. spp 1: the
    // pixel's share of the (W+1)(H+1) corner rays.
    for (int y = 0; y < H; ++y) {
      if (!corner_row_done[std::size_t(y)] || !corner_row_done[std::size_t(y) + 1]) continue;
      for (int x = 0; x < W; ++x) {
        const std::size_t pi = std::size_t(y) * W + x;
        if (adaptive && tile_done[std::size_t((y / ts) * tx + x / ts)] && res.spp[pi] > 0) continue;
        const dvec3 c = 0.25 * (sampler.corner(x, y) + sampler.corner(x + 1, y) + sampler.corner(x, y + 1) +
                                sampler.corner(x + 1, y + 1));
        res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
        res.spp[pi] = 1.f;
      }
    }
  }
  RenderStats& s = res.stats;
  s.interrupted = sched.stopped();
  for (const ThreadStats& t : tls) add_thread_stats(s, t, fr.method_name);
  if (!maps.empty()) {
    CheckStats& ck = s.check;
    ck.on = true;
    for (const ThreadStats& t : tls) {
      for (int k = 0; k < kRayKinds; ++k)
        for (int c = 0; c < kRayClasses; ++c) { ck.by_ray[k].n[c] += t.check.by_ray[k][c]; ck.all.n[c] += t.check.by_ray[k][c]; }
      for (int k = 0; k < kKinds; ++k)
        for (int c = 0; c < kRayClasses; ++c) ck.by_prim[k].n[c] += t.check.by_prim[k][c];
      for (int r = 0; r < kUndecidedReasons; ++r) ck.undecided[r] += t.check.reasons[r];
    }
    res.secondary.assign(maps.size(), 0.f);
    for (auto& m : res.class_rate) m.assign(maps.size(), 0.f);
    for (std::size_t i = 0; i < maps.size(); ++i) {
      std::uint64_t n = 0;
      for (int c = 0; c < kRayClasses; ++c) n += maps[i].n[c];
      res.secondary[i] = float(n);
      if (n)
        for (int c = 0; c < kRayClasses; ++c) res.class_rate[c][i] = float(double(maps[i].n[c]) / double(n));
    }
  }
}

template <class T> RenderResult render_t(const Scene& sc, const RenderOptions& opt) {
  RenderResult res;
  Frame<T> fr(sc, opt);
  // The image size cap (isect/numbers.hpp) on the size the options and the scene give, before
  // anything is allocated.
  if (std::uint64_t(fr.W) * std::uint64_t(fr.H) > io::kMaxImagePixels || fr.W > io::kMaxImageSide || fr.H > io::kMaxImageSide)
    throw std::invalid_argument("render: a " + std::to_string(fr.W) + "x" + std::to_string(fr.H) +
                                " image is larger than the limit of " + std::to_string(io::kMaxImagePixels) +
                                " pixels, " + std::to_string(io::kMaxImageSide) + " a side (--width, --height)");
  if (fr.max_depth < 1 || fr.max_depth > io::kMaxDepth)
    throw std::invalid_argument("ray-tree depth " + std::to_string(fr.max_depth) + " outside 1.." +
                                std::to_string(io::kMaxDepth));
  const auto t0 = std::chrono::steady_clock::now();
  build_scene(fr);
  res.methods = fr.methods;
  res.precision = precision_check(fr);
  const auto t1 = std::chrono::steady_clock::now();
  auto t_start = t1;
  run(fr, res, t_start);
  const auto t2 = std::chrono::steady_clock::now();
  res.stats.t_load = opt.load_seconds;
  res.stats.t_build = std::chrono::duration<double>(t1 - t0).count();
  res.stats.t_setup = std::chrono::duration<double>(t_start - t1).count();
  res.stats.geometry_bytes = fr.g.bytes();
  res.stats.t_trace = std::chrono::duration<double>(t2 - t_start).count();
  res.stats.rays_per_second = res.stats.t_trace > 0 ? double(res.stats.total_rays()) / res.stats.t_trace : 0;
  res.stats.peak_rss_kb = peak_rss_kb();
  if (opt.ray_log) {
    opt.ray_log->rays.clear();
    opt.ray_log->thread_begin.clear();
    for (const std::vector<RayRecord>& v : fr.recorder) {
      opt.ray_log->thread_begin.push_back(opt.ray_log->rays.size());
      opt.ray_log->rays.insert(opt.ray_log->rays.end(), v.begin(), v.end());
    }
  }
  return res;
}

}  // namespace

RenderResult render(const Scene& sc, const RenderOptions& opt) {
  validate(opt);
  if (opt.maps && !kArtifactCheck)
    throw std::invalid_argument("--maps: this build has no artifact check (configured with ISECT_ARTIFACT_CHECK=OFF)");
  return opt.f64 ? render_t<double>(sc, opt) : render_t<float>(sc, opt);
}

}  // namespace isect::render
