// What a run counts: per-thread ray and sample counters (integer sums, so the totals do not
// depend on the schedule) and per-pixel map counters.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>

#include "geometry.hpp"
#include "isect/render.hpp"

namespace isect::render::detail {

constexpr int kRayClasses = 7;       // ok, self_hit, acne, leak, false_occlusion, wrong_hit, undecided
constexpr int kRayKinds = 4;         // shadow, reflection, refraction, glossy
constexpr int kUndecidedReasons = kUndecidedCount;  // kUndecidedNames

// The artifact check's counts of one thread: class per ray kind and per primitive kind left, and
// the reasons of the undecided ones (artifact_check.hpp's indices).
struct CheckCounts {
  std::uint64_t by_ray[kRayKinds][kRayClasses] = {};
  std::uint64_t by_prim[kKinds][kRayClasses] = {};
  std::uint64_t reasons[kUndecidedReasons] = {};
  template <class V> void add(const V& v, int ray_kind, int prim_kind) {
    ++by_ray[ray_kind][v.cls];
    ++by_prim[prim_kind][v.cls];
    if (v.reason >= 0) ++reasons[v.reason];
  }
};

struct ThreadStats {
  Counters c;
  CheckCounts check;
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0, glossy = 0, primary_hits = 0;
  std::uint64_t pixel_samples = 0, lens_samples = 0, time_samples = 0, light_samples = 0, glossy_samples = 0;
};

// Per-pixel map counters. Atomic: a sample shared between pixels (adaptive lattice points) is
// credited to one pixel by a fixed rule while another pixel's task may be writing its counters.
struct PixelMaps {
  std::atomic<std::uint64_t> n[kRayClasses] = {};
};

// Adds one thread's counters to the run's statistics; method_name: "triangle" -> "watertight", ...
void add_thread_stats(RenderStats& s, const ThreadStats& t, const std::map<std::string, std::string>& method_name);

}  // namespace isect::render::detail
