// bench/src/internal.hpp — the pieces of the benchmark shared by its translation units.
#pragma once

#include <atomic>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "isect/batch8.hpp"
#include "isect/bench.hpp"
#include "isect/types.hpp"

namespace isect::bench {

// One case set: the pairs as scalar arrays (float and the exact double copies) and as SoA packs.
template <class Shape, class Pack> struct CaseSet {
  std::string family;
  std::vector<Ray<float>> rays;
  std::vector<Shape> shapes;
  std::vector<batch8::Rays8> rays8;
  std::vector<Pack> packs;
  std::size_t size() const { return rays.size(); }
  void pack() {
    rays8.assign(rays.size() / 8, {});
    packs.assign(rays.size() / 8, {});
    for (std::size_t i = 0; i + 8 <= rays.size(); i += 8)
      for (int k = 0; k < 8; ++k) {
        batch8::set_lane(rays8[i / 8], k, rays[i + std::size_t(k)]);
        batch8::set_lane(packs[i / 8], k, shapes[i + std::size_t(k)]);
      }
  }
};
using TriangleSet = CaseSet<Triangle<float>, batch8::Triangles8>;
using BoxSet = CaseSet<Box<float>, batch8::Boxes8>;
using SphereSet = CaseSet<Sphere<float>, batch8::Spheres8>;
using PatchSet = CaseSet<Patch<float>, batch8::Patches8>;

// Case sets from the fuzz generators (group families flattened to their member pairs).
TriangleSet triangle_set(const std::string& family, std::size_t n, std::uint64_t seed);
BoxSet box_set(const std::string& family, std::size_t n, std::uint64_t seed);
SphereSet sphere_set(const std::string& family, std::size_t n, std::uint64_t seed);
PatchSet patch_set(const std::string& family, std::size_t n, std::uint64_t seed);
// The fuzz generators' families, and for triangles also the one-ray sets (after random).
std::vector<std::string> families_of(Primitive p);
// One ray against many triangles, the layout of the OneRay kernels (batch8.hpp): the random
// family's triangles, each run of `group` pairs against the ray of its first pair. random_1x64
// (8 packs per ray, the ray's preparation amortised as over a BVH traversal) is the set the
// targets read; random_1x8 (a pack per ray) shows what the preparation costs when it is not.
inline constexpr const char* kOneRayFamily = "random_1x64";
inline constexpr std::size_t kOneRayGroup = 64;
inline constexpr const char* kOneRayFamily8 = "random_1x8";
// The group of a one-ray family (64 or 8), or 0 for any other family.
std::size_t one_ray_group(const std::string& family);
TriangleSet triangle_one_ray_set(std::size_t group, std::size_t n, std::uint64_t seed);

struct Timing {
  double ns_per_case = 0, ns_spread = 0;
};
// Times sweep() (one pass over `pairs` pairs, returning something to keep the work alive):
// warm-up, calibration to >= min_rep_ms per repetition, then `reps` repetitions; median and IQR.
Timing time_sweeps(const std::function<std::uint64_t()>& sweep, std::size_t pairs, int reps, double min_rep_ms);
// Several sweeps over the same `pairs` pairs, each calibrated on its own, then timed in turn within
// every repetition (sweep 0, 1, ..., then again): one Timing per sweep, all under the same drift.
std::vector<Timing> time_interleaved(const std::vector<std::function<std::uint64_t()>>& sweeps, std::size_t pairs,
                                     int reps, double min_rep_ms);
// The stop flag of the run (BenchOptions::stop): the timing loops check it after every sweep and
// throw Interrupted, so a signal ends a benchmark within one sweep.
struct Interrupted {};
void set_stop_flag(const std::atomic<bool>* stop);
// Throws std::invalid_argument unless reps and min_rep_ms are within the documented caps.
void check_timing_options(int reps, double min_rep_ms);

// Peers in their own translation units. Each returns false when it cannot run (not built).
struct PeerTiming {
  std::string method, precision;
  std::size_t cases = 0;
  Timing timing;
};
std::vector<PeerTiming> cgal_triangle_peers(const TriangleSet& s, int reps, double min_rep_ms, bool slow);
std::vector<PeerTiming> cgal_box_peers(const BoxSet& s, int reps, double min_rep_ms, bool slow);
std::vector<PeerTiming> cgal_sphere_peers(const SphereSet& s, int reps, double min_rep_ms, bool slow);
std::vector<PeerTiming> embree_triangle_peers(const TriangleSet& s, int reps, double min_rep_ms);
std::vector<PeerTiming> embree_sphere_peers(const SphereSet& s, int reps, double min_rep_ms);
std::string embree_version();  // empty when not built with Embree
std::string cgal_version();

// The targets (targets.cpp): a kernel ratio num.ns_per_case / den.ns_per_case (f32 rows), and the
// tracer's rays/s over Embree's per `isect bench render` row.
struct RowKey { std::string primitive, method, mode, family; };
struct KernelTarget {
  std::string what;
  RowKey num, den;
  std::string op;  // ">=" or "<="
  double value;
};
const std::vector<KernelTarget>& kernel_targets();
extern const double kAchievedLimitTarget;
struct RenderTarget {
  std::string row, op;
  double value;
};
const std::vector<RenderTarget>& render_targets();
bool meets(const std::string& op, double v, double target);
// "target: WHAT = V (want OP TARGET): met" (or "NOT met").
std::string target_text(const std::string& what, double v, const std::string& op, double target);

}  // namespace isect::bench

namespace isect {
// The render benches' shared helpers (render_bench.cpp): "Machine: CPU, N hardware threads;
// compiler; build (flags).", the median (0 for none) and printf of one number.
std::string machine_line();
double median(std::vector<double> v);
std::string fmt(const char* f, double x);
}  // namespace isect
