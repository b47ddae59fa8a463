// isect/render_bench.hpp — `isect bench render`: the tracer as `isect render` runs it, beside
// Embree 3 (its own BVH, RTC_GEOMETRY_TYPE_SPHERE_POINT and TRIANGLE) on the same scenes, cameras,
// rays and thread count, the two timed in turn, repetition by repetition.
//
// Rows (RenderBenchOptions::rows; all by default):
//   balls-eye      SPD balls size 4 (7381 spheres), eye rays (--primary-only)
//   terrain-eye    a 131072-triangle OBJ terrain (written by write_terrain_scene), eye rays, watertight
//   mount-eye      builtin mount:8 tessellated into its 2 n^2 = 131072 triangles, eye rays, watertight
//   balls-full, terrain-full, mount-full: the same scenes rendered in full (eye, shadow and
//                  reflection rays); Embree traces every ray the render traced (recorded by a run
//                  beside the timed ones: RenderOptions::ray_log), closest or any hit as traced.
// Our side is render::render() with the options `isect render` would pass for the command the row
// prints, its rays/s what that command prints (total rays / trace time). Each row also gives the
// BVH nodes and primitive tests per ray, and the ratio against its target (bench/src/targets.cpp).
#pragma once

#include <atomic>

#include <iosfwd>
#include <string>
#include <vector>

namespace isect {

// In namespace isect (the CLI's `bench` subcommand names them from isect::cli), and also
// visible as isect::render::RenderBenchOptions / run_render_bench.
struct RenderBenchOptions {
  int width = 512, height = 512, threads = 2;
  int reps = 5;                     // timed repetitions of each side (the median is reported)
  int balls_size = 4, mount_level = 8, terrain_cells = 256;  // the scenes' sizes
  std::vector<std::string> rows;    // empty: every row
  std::string format = "md";        // md, csv or json
  std::string scene_dir;            // where the terrain scene is written; empty: a fresh temp dir
  // The `isect` program: when set, each repetition also runs the row's command, and each row reports
  // the median rays/s that command printed beside the bench's (they measure the same code path).
  std::string isect_binary;
  // Set => the current repetition ends its render at the next tile and no further one starts; the
  // rows with at least one repetition are printed. The BVH builds between them do not poll it.
  const std::atomic<bool>* stop = nullptr;
};

// The row ids, in order.
std::vector<std::string> render_bench_rows();

// Writes DIR/terrain.obj (a fractal terrain of cells x cells quads, 2 triangles each, with vertex
// normals) and DIR/terrain.toml (camera, light, the terrain and four mirror spheres); returns the
// TOML's path.
std::string write_terrain_scene(const std::string& dir, int cells);

// Prints the rows; returns 0, or 1 when the two tracers disagree on more than 0.5% of a row's
// hits (a correctness failure, not a speed one). Throws std::invalid_argument for a bad option.
int run_render_bench(const RenderBenchOptions&, std::ostream& out);

// `isect bench heightfield`: the same terrain (builtin mount:L, n = 2^L cells a side) as a true
// height field (the 2D DDA and bilinear cells) and as its 2 n^2 triangles in the BVH, each a full
// render as `isect render builtin:mount:L [--heightfield triangles]` runs it: build time, memory
// (RenderStats::geometry_bytes), trace time and the two images' difference, per level.
struct HeightfieldBenchOptions {
  std::vector<int> levels = {6, 7, 8, 9, 10, 11};
  int width = 512, height = 512, threads = 2, reps = 3;
  std::string format = "md";  // md or csv
  const std::atomic<bool>* stop = nullptr;  // as RenderBenchOptions::stop
};
int run_heightfield_bench(const HeightfieldBenchOptions&, std::ostream& out);

namespace render {
using ::isect::RenderBenchOptions;
using ::isect::run_render_bench;
}  // namespace render

}  // namespace isect
