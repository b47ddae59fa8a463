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

struct ThreadStats {
  Counters c;
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0, glossy = 0, primary_hits = 0;
  std::uint64_t pixel_samples = 0, lens_samples = 0, time_samples = 0, light_samples = 0, glossy_samples = 0;
};

// Per-pixel map counters. Atomic: a sample shared between pixels (adaptive lattice points) is
// credited to one pixel by a fixed rule while another pixel's task may be writing its counters.
struct PixelMaps {
  std::atomic<std::uint64_t> sec{0}, self{0}, sh{0}, acne{0};
};

// Adds one thread's counters to the run's statistics; method_name: "triangle" -> "watertight", ...
void add_thread_stats(RenderStats& s, const ThreadStats& t, const std::map<std::string, std::string>& method_name);

}  // namespace isect::render::detail
