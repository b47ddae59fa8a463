// isect/sweep.hpp — the epsilon lab's sweep: every combination of scene, offset strategy, epsilon,
// scale, distance from the origin and precision rendered small with the artifact check on, and
// what it found as a table (sweep.csv, sweep.md), a contact sheet per scene and precision, and
// plots (gnuplot): acne + self-hit and leak + false-occlusion rates against epsilon (one curve per
// scale), and every strategy's failure rate against scale and against distance.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "isect/render.hpp"

namespace isect::render {

struct SweepConfig {
  std::vector<std::string> scenes;   // scene specs (builtin:NAME, .toml, .nff)
  std::vector<Offset> offsets;       // strategies
  std::vector<double> epsilons;      // for the strategies that take one (offset_uses_epsilon)
  std::vector<double> scales;        // the scene scaled by S about the origin ...
  std::vector<double> distances;     // ... then moved by (D, D, D)
  std::vector<bool> f64;             // precisions: false = f32, true = f64
  int width = 64, height = 48;
  int threads = 0;
  std::uint64_t seed = 1;
  std::string out_dir = "sweep";
  bool with_times = true;            // render times in sweep.csv / sweep.md (off: byte-reproducible)
  bool progress = true;              // a progress line on stderr
  const std::atomic<bool>* cancel = nullptr;
  // The default grid of `isect sweep` with no arguments.
  static SweepConfig defaults();
};

struct SweepRow {
  std::string scene, strategy, precision;
  double epsilon = -1;  // -1: the strategy takes none
  double scale = 1, distance = 0;
  ClassCounts counts;   // every judged secondary ray, by class
  double seconds = 0;   // render time (trace + build)
  bool resolved = true; // the precision check (false: the warning applies)
};

struct SweepResult {
  std::vector<SweepRow> rows;
  bool interrupted = false;
  std::vector<std::string> files;   // what was written, relative to out_dir
  std::vector<std::string> notes;   // e.g. gnuplot missing
};

// Runs the sweep and writes its files into cfg.out_dir (created). Throws std::invalid_argument
// for an empty list or a bad value, std::runtime_error when a file cannot be written.
SweepResult run_sweep(const SweepConfig& cfg);

}  // namespace isect::render
