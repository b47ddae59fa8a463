// `isect bench heightfield` (isect/render_bench.hpp): a terrain as a height field and as its
// triangles, side by side.
#include "isect/render_bench.hpp"

#if defined(ISECT_HAVE_RENDER)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "internal.hpp"
#include "isect/render.hpp"

namespace isect {
namespace {
using namespace isect::render;

struct Side {
  double build_s = 0, trace_s = 0, rays_per_s = 0;
  std::uint64_t bytes = 0, rays = 0, cells = 0, tris = 0;
  std::string methods;
  std::vector<float> rgb;
  bool complete = false;  // at least one repetition rendered in full
};

Side run_side(const Scene& sc, const HeightfieldBenchOptions& o) {
  RenderOptions ro;  // `isect render builtin:mount:L` with --width/--height/--threads
  ro.width = o.width;
  ro.height = o.height;
  ro.threads = o.threads;
  Side s;
  std::vector<double> build, trace, rate;
  ro.cancel = o.stop;
  for (int i = 0; i < o.reps; ++i) {
    if (o.stop && o.stop->load()) break;
    RenderResult r = render::render(sc, ro);
    if (r.stats.interrupted) break;  // a cut-short render is not a repetition
    s.complete = true;
    build.push_back(r.stats.t_build);
    trace.push_back(r.stats.t_trace);
    rate.push_back(r.stats.rays_per_second);
    if (i == 0) {
      s.bytes = r.stats.geometry_bytes;
      s.rays = r.stats.total_rays();
      s.methods = r.methods;
      for (const auto& [k, v] : r.stats.tests) {
        if (k.rfind("heightfield-cells/", 0) == 0) s.cells = v;
        if (k.rfind("triangle/", 0) == 0) s.tris = v;
      }
      s.rgb = std::move(r.rgb);
    }
  }
  s.build_s = median(build);
  s.trace_s = median(trace);
  s.rays_per_s = median(rate);
  return s;
}

}  // namespace

int run_heightfield_bench(const HeightfieldBenchOptions& o, std::ostream& out) {
  if (o.width < 1 || o.height < 1 || o.threads < 1 || o.reps < 1)
    throw std::invalid_argument("bench heightfield: width, height, threads and reps must be >= 1");
  for (int l : o.levels)
    if (l < 1 || l > 11) throw std::invalid_argument("bench heightfield: levels are 1..11");
  if (o.format == "csv")
    out << "n,triangles,hf_build_s,tri_build_s,hf_bytes,tri_bytes,hf_trace_s,tri_trace_s,hf_rays_per_s,tri_rays_per_s,"
           "rgb_rmse,rgb_max_diff,pixels_differing\n";
  else
    out << machine_line() << "\n\n| n | triangles | build s (height field / triangles) | memory MB (height field / triangles) | trace s "
           "(height field / triangles) | rays/s (height field / triangles) | image RMSE | max difference | pixels "
           "differing |\n|---:|---:|---|---|---|---|---:|---:|---:|\n";
  for (int l : o.levels) {
    const Scene hf = builtin_scene("mount", l);
    Scene tri = hf;
    tessellate_heightfields(tri);
    if (o.stop && o.stop->load()) break;
    const Side a = run_side(hf, o), b = run_side(tri, o);
    if (!a.complete || !b.complete) break;  // interrupted: only whole rows are printed
    // The images' difference, linear RGB: RMSE over every channel, the largest channel
    // difference, and the share of pixels with a channel differing by more than 1/256.
    double se = 0, mx = 0;
    std::size_t differ = 0;
    const std::size_t px = a.rgb.size() / 3;
    for (std::size_t i = 0; i < px; ++i) {
      bool d = false;
      for (int c = 0; c < 3; ++c) {
        const double x = double(a.rgb[3 * i + std::size_t(c)]) - double(b.rgb[3 * i + std::size_t(c)]);
        se += x * x;
        mx = std::max(mx, std::fabs(x));
        d = d || std::fabs(x) > 1.0 / 256;
      }
      differ += d;
    }
    const double rmse = std::sqrt(se / double(3 * px)), share = double(differ) / double(px);
    const long n = 1L << l;
    if (o.format == "csv") {
      out << n << ',' << 2 * n * n << ',' << a.build_s << ',' << b.build_s << ',' << a.bytes << ',' << b.bytes << ','
          << a.trace_s << ',' << b.trace_s << ',' << fmt("%.0f", a.rays_per_s) << ',' << fmt("%.0f", b.rays_per_s) << ','
          << rmse << ',' << mx << ',' << share << '\n';
    } else {
      out << "| " << n << " | " << 2 * n * n << " | " << fmt("%.3f", a.build_s) << " / " << fmt("%.3f", b.build_s)
          << " | " << fmt("%.1f", a.bytes / 1048576.0) << " / " << fmt("%.1f", b.bytes / 1048576.0) << " | "
          << fmt("%.3f", a.trace_s) << " / " << fmt("%.3f", b.trace_s) << " | " << fmt("%.3g", a.rays_per_s) << " / "
          << fmt("%.3g", b.rays_per_s) << " | " << fmt("%.4f", rmse) << " | " << fmt("%.3f", mx) << " | "
          << fmt("%.2f", 100 * share) << "% |\n";
    }
  }
  return 0;
}

}  // namespace isect

#endif  // ISECT_HAVE_RENDER
