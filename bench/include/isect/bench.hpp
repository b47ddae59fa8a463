// isect/bench.hpp — what accuracy costs in time: every method, scalar and batched, in both
// precisions, with its peers (the exact oracle, CGAL, Embree 3, a hand-written AVX2
// Möller–Trumbore), on the same case sets, in one run (`isect bench`), and the cost table that
// joins the timings with a fuzz campaign's accuracy (`isect table cost`).
//
// Timing: a case set (random, or one of the fuzz generators' adversarial families) of `cases`
// (ray, shape) pairs, small enough to stay in cache, is swept repeatedly; one warm-up sweep, then
// the number of sweeps per repetition is calibrated to last >= `min_rep_ms`, then `repetitions`
// timed repetitions. ns_per_case is the median over the repetitions, ns_spread their
// interquartile range (p75 - p25), both per (ray, shape) pair.
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "isect/registry.hpp"

namespace isect::bench {

struct BenchOptions {
  std::vector<Primitive> primitives;  // empty: all four
  std::vector<std::string> families;  // empty: every family of the fuzz generators (random first)
  std::size_t cases = 2048;           // pairs per case set (a multiple of 8)
  int repetitions = 31;
  double min_rep_ms = 0.5;
  std::uint64_t seed = 1;
  bool peers = true;    // oracle, CGAL, Embree, the hand-written AVX2 kernel
  bool slow_peers = true;  // CGAL EPECK and the exact path: fewer cases (they take microseconds)
  bool progress = true;  // one line per case set on stderr
  const std::atomic<bool>* stop = nullptr;  // set (by a signal handler) to end the run early
};

struct BenchRow {
  std::string primitive, method, precision, mode, family;  // mode: scalar, batch8 or peer
  std::size_t cases = 0;
  double ns_per_case = 0, ns_spread = 0;
};

// One batched kernel on one case set: its measured vector-operation count (simd8's counting
// backend over the same cases), the time the machine's measured FMA rate allows for that many
// operations, and whether every lane matched the scalar twin bit for bit.
struct KernelNote {
  std::string primitive, method, family;
  double ops_per_case = 0;      // vector operations per (ray, shape) pair (8 pairs share one op)
  double mul_ops_per_case = 0;  // of which multiply-class (simd8.hpp, counting)
  double add_ops_per_case = 0;  // of which add-class
  double limit_ns = 0;          // the port-class bound (kernel_limit)
  std::string bound;            // the class that sets it
  double achieved = 0;          // limit_ns / measured ns_per_case (1 = at the limit)
  std::size_t mismatches = 0;   // lanes differing from the scalar twin
  std::size_t checked = 0;
};

// An operation timed interleaved 1:1 with FMAs and with additions (8-wide ops per ns), and the
// class the limit model gives it (simd8.hpp, counting).
struct PipeProbe {
  const char* op = "";
  double with_fma = 0, with_add = 0;
  const char* model = "";
};
// Peak vector rates of one core, 8-wide operations per ns, each the best of 15 repetitions.
struct PeakRates {
  double fma = 0, fma_spread = 0;
  double add = 0;      // additions alone
  double fma_add = 0;  // FMAs and additions interleaved 1:1
  double all = 0;      // FMAs, additions and ands 1:1:1
  std::vector<PipeProbe> probe;
};
// The pipe probe as one line: per operation its two rates and the pipes it was measured to share.
std::string pipe_probe_text(const PeakRates& p);

struct Machine {
  std::string cpu, compiler, flags, build_type, simd_backend, embree, cgal;
  int cores = 0;
  int pinned_cpu = -1;  // the CPU the timing thread was pinned to (-1: not pinned)
  double peak_vfma_per_ns = 0;  // 8-wide float FMAs per ns, one core, independent chains
  double peak_spread = 0;
  PeakRates peaks;
};

struct BenchResult {
  Machine machine;
  std::vector<BenchRow> rows;
  std::vector<KernelNote> kernels;
  std::vector<std::string> notes;  // free-text lines (target checks, skipped peers)
  bool interrupted = false;        // the stop flag ended the run: rows holds what was timed
};

// Measures the machine's peak vector-FMA rate (a loop of independent _mm256_fmadd_ps chains).
double measure_peak_vfma(double* spread = nullptr);
PeakRates measure_peaks();
// The kernel's lower bound on ns per pair from its operation counts and the peak rates.
void kernel_limit(KernelNote& k, const PeakRates& p);
Machine describe_machine();

BenchResult run_bench(const BenchOptions& options);

// The CSV columns primitive,method,precision,mode,family,cases,ns_per_case,ns_spread, preceded
// by `# ` lines (machine, compiler, flags, peak rate) and followed by `# ` lines (kernel notes,
// target checks).
void write_csv(std::ostream& os, const BenchResult& r);
void write_markdown(std::ostream& os, const BenchResult& r);
// Reads a CSV written by write_csv (the `# ` lines are skipped). Throws std::runtime_error.
std::vector<BenchRow> read_csv(const std::string& path);

// The cost table (`isect table cost`): one row per method, precision and mode with the campaign's
// accuracy beside the benchmark's time on the `random` family (ns) and the mean over all families
// (ns_all), sorted by cost within each primitive; peers without accuracy figures have empty
// accuracy columns. Writes cost.csv, cost.md and per primitive cost-<primitive>.{dat,gp,png,svg}
// into out_dir; returns the Markdown.
struct CostOptions {
  std::string campaign_dir;  // holds summary.csv; empty: run a small default campaign into out_dir
  std::string bench_csv;     // a `isect bench --format csv` output; empty: run a quick benchmark
  std::string out_dir = "cost";
  std::vector<Primitive> primitives;  // empty: all four
  std::uint64_t default_cases = 20000;  // the small default campaign's cases per primitive
  bool plot = true;
};
std::string run_cost_table(const CostOptions& options, std::ostream& log);

}  // namespace isect::bench
