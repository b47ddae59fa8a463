// isect/render_bench.hpp — `isect bench render`: SPD balls (size factor 4 = 7381 spheres),
// 512x512, eye rays only, 2 threads, through our BVH + registry routines and through Embree 3's
// own BVH and sphere primitive (RTC_GEOMETRY_TYPE_SPHERE_POINT) on the same rays, in one run.
#pragma once

#include <iosfwd>
#include <string>

namespace isect {

// In namespace isect (the CLI's `bench` subcommand names them from isect::cli), and also
// visible as isect::render::RenderBenchOptions / run_render_bench.
struct RenderBenchOptions {
  int width = 512, height = 512, threads = 2, size_factor = 4;
  std::string format = "md";  // md, csv or json
};

// Prints rays/s of both (and whether their hit counts agree); returns 0, or 1 when the two
// disagree on more than 0.1% of the rays (a correctness failure, not a speed one).
int run_render_bench(const RenderBenchOptions&, std::ostream& out);

namespace render {
using ::isect::RenderBenchOptions;
using ::isect::run_render_bench;
}  // namespace render

}  // namespace isect
