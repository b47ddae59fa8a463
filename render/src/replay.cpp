// replay(): a RayLog's rays traced again through the run's geometry, with nothing else of the
// run (isect/render.hpp). The blocks, the arena and its start are those of the bench's Embree
// replay (bench/src/render_bench.cpp), so that the two sides do the same ray work the same way.
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "isect/arena_start.hpp"
#include "isect/render.hpp"
#include "scene_convert.hpp"

namespace isect::render {

ReplayResult replay(const Scene& sc, const RenderOptions& opt, const RayLog& log) {
  using namespace detail;
  validate(opt);
  if (opt.f64) throw std::invalid_argument("replay: the ray log is f32; replay an f32 run");
  Frame<float> fr(sc, opt);
  build_scene(fr);
  const Geometry<float>& g = fr.g;
  const float tau = float(sc.shutter_open);  // the recorded rays carry no time: the shutter's opening
  constexpr std::size_t kBlock = 1024;
  const std::size_t n = log.rays.size(), blocks = (n + kBlock - 1) / kBlock;
  struct Block { std::uint64_t hits = 0, disagree = 0, nodes = 0, tests = 0; };
  std::vector<Block> out(blocks);
  const int threads = std::max(1, opt.threads > 0 ? opt.threads : tbb::this_task_arena::max_concurrency());
  tbb::task_arena arena(threads);
  start_arena_threads(arena);
  ReplayResult res;
  const auto t0 = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
      Counters c;
      Block& o = out[b];
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        const RayRecord& q = log.rays[i];
        const Ray<float> r{{q.o[0], q.o[1], q.o[2]}, {q.d[0], q.d[1], q.d[2]}, q.tmin, q.tmax};
        const bool hit = q.any_hit ? g.occluded(r, tau, c) : g.closest(r, tau, c).hit;
        o.hits += hit;
        o.disagree += hit != q.hit;
      }
      o.nodes = c.nodes;
      for (int k = 0; k < kKinds; ++k)
        if (k != kPatch) o.tests += c.tests[k];  // height-field cells count under both kinds
    });
  });
  res.t_trace = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.rays = n;
  for (const Block& b : out) {
    res.hits += b.hits;
    res.disagree += b.disagree;
    res.nodes += b.nodes;
    res.tests += b.tests;
  }
  return res;
}

}  // namespace isect::render
