// isect bench [PRIMITIVE...] [--format csv|md] [--family LIST]: every method's cost in time, with
// its peers, on the same case sets; `isect bench oracle` times the oracle against CGAL EPECK;
// `isect bench render` times the tracer (when built).
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <thread>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "common.hpp"
#include "isect/bench.hpp"
#include "isect/files.hpp"
#include "isect/numbers.hpp"
#include "isect/oracle_bench.hpp"
#include "options.hpp"
#include "signals.hpp"

#if defined(ISECT_HAVE_RENDER) && __has_include("isect/render_bench.hpp")
#include "isect/render_bench.hpp"
#define ISECT_CLI_RENDER_BENCH 1
#endif

namespace isect::cli {
namespace {

struct Args {
  std::vector<std::string> targets;
  std::string format, families, output;  // format "" = csv (md for `bench render`)
  std::size_t cases = 2048;
  int reps = 31;
  double min_rep_ms = 0.5;
  std::uint64_t seed = 1;
  bool no_peers = false, no_slow = false, quiet = false;
  bool reps_given = false, cases_given = false;
  // bench render
  std::string rows, scene_dir, levels;
  int width = 512, height = 512, threads = 2;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ','))
    if (!x.empty()) out.push_back(x);
  return out;
}

// Returns whether a signal cut the run short (the families timed are written all the same).
bool run_oracle(const Args& a, std::ostream& os) {
  bench::OracleBenchOptions o;
  o.seed = a.seed;
  if (a.reps_given) o.repetitions = a.reps;
  for (std::size_t i = 1; i < a.targets.size(); ++i) o.primitives.push_back(a.targets[i]);
  o.families = split(a.families);
  if (a.cases_given) o.cases = a.cases;
  o.cgal = !a.no_slow && !a.no_peers;
  StopOnSignal stop;  // SIGINT/SIGTERM: the families timed so far are written, exit 1
  o.stop = stop.flag();
  std::vector<bench::OracleBenchRow> rows;
  try {
    rows = bench::run_oracle_bench(o);
  } catch (const std::invalid_argument& e) {
    throw Exit(2, e.what());
  }
  if (a.format == "md") {
    os << "| primitive | family | engine | cases | ns/case | fallback rate | exact stage rate |\n"
          "|---|---|---|---:|---:|---:|---:|\n";
    for (const auto& r : rows)
      os << "| " << r.primitive << " | " << r.family << " | " << r.engine << " | " << r.cases << " | "
         << r.ns_per_case << " | " << r.fallback_rate << " | " << r.exact_stage_rate << " |\n";
    return stop.stopped();
  }
  os << "primitive,family,engine,cases,ns_per_case,fallback_rate,exact_stage_rate\n";
  for (const auto& r : rows)
    os << r.primitive << ',' << r.family << ',' << r.engine << ',' << r.cases << ',' << r.ns_per_case << ','
       << r.fallback_rate << ',' << r.exact_stage_rate << '\n';
  return stop.stopped();
}

void run_to(Args a, std::ostream& os);

// The output goes to a string first, then to stdout or (checked before the run, renamed into place
// after it) to --output: an error or a signal never leaves half a file.
void run(const Args& a) {
  if (!a.output.empty()) {
    try {
      io::check_output_file(a.output, "--output");
    } catch (const io::FileError& e) {
      throw Exit(2, e.what());
    }
  }
  std::ostringstream os;
  auto flush = [&] {
    if (a.output.empty()) {
      std::cout << os.str() << std::flush;
    } else {
      try {
        io::write_file_atomic(a.output, os.str());
      } catch (const io::FileError& e) {
        throw Exit(1, e.what());
      }
    }
  };
  try {
    run_to(a, os);
  } catch (const Exit& e) {
    if (e.code == 1) flush();  // interrupted: what was measured is kept
    throw;
  }
  flush();
}

void run_to(Args a, std::ostream& os) {
  const bool render = !a.targets.empty() && (a.targets[0] == "render" || a.targets[0] == "heightfield");
  if (a.format.empty()) a.format = render ? "md" : "csv";
  if (a.format == "json" && !render) throw Exit(2, "--format json is for `isect bench render` only");
  if (a.format != "csv" && a.format != "md" && a.format != "json") throw Exit(2, "--format must be csv or md");
  if (!a.targets.empty() && a.targets[0] == "oracle") {
    if (run_oracle(a, os)) throw Exit(1, "bench oracle: interrupted; the families timed were written");
    return;
  }
  if (!a.targets.empty() && a.targets[0] == "heightfield") {
#ifdef ISECT_CLI_RENDER_BENCH
    HeightfieldBenchOptions ho;
    if (a.format == "csv" || a.format == "md") ho.format = a.format;
    ho.width = a.width;
    ho.height = a.height;
    ho.threads = a.threads > 0 ? a.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    ho.reps = a.reps_given ? a.reps : 3;
    if (!a.levels.empty()) {
      ho.levels.clear();
      for (const std::string& l : split(a.levels)) {
        try {
          ho.levels.push_back(int(io::parse_integer(l, 1, 11)));
        } catch (const std::invalid_argument& e) {
          throw Exit(2, std::string("--levels: ") + e.what());
        }
      }
    }
    StopOnSignal stop;  // SIGINT/SIGTERM: the whole rows done are written, exit 1
    ho.stop = stop.flag();
    try {
      run_heightfield_bench(ho, os);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    }
    if (stop.stopped()) throw Exit(1, "bench heightfield: interrupted; the rows done were written");
    return;
#else
    throw Exit(2, "`isect bench heightfield` needs the renderer (configure with -DISECT_BUILD_RENDER=ON)");
#endif
  }
  if (render) {
#ifdef ISECT_CLI_RENDER_BENCH
    RenderBenchOptions ro;
    ro.format = a.format;
    ro.width = a.width;
    ro.height = a.height;
    ro.threads = a.threads > 0 ? a.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    ro.reps = a.reps_given ? a.reps : 5;
    ro.rows = split(a.rows);
    ro.scene_dir = a.scene_dir;
    // Each repetition also runs the row's own `isect render` command (this program).
    std::error_code ec;
    ro.isect_binary = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    StopOnSignal stop;  // SIGINT/SIGTERM: the rows with a repetition done are written, exit 1
    ro.stop = stop.flag();
    int rc = 0;
    try {
      rc = run_render_bench(ro, os);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    }
    if (stop.stopped()) throw Exit(1, "bench render: interrupted; the rows done were written");
    if (rc != 0) throw Exit(rc, "");
    return;
#else
    throw Exit(2, "`isect bench render` needs the renderer (configure with -DISECT_BUILD_RENDER=ON)");
#endif
  }
  bench::BenchOptions o;
  for (const std::string& t : a.targets) o.primitives.push_back(primitive_arg(t));
  o.families = split(a.families);
  o.cases = a.cases;
  o.repetitions = a.reps;
  o.min_rep_ms = a.min_rep_ms;
  o.seed = a.seed;
  o.peers = !a.no_peers;
  o.slow_peers = !a.no_slow;
  o.progress = !a.quiet;
  bench::BenchResult r;
  {
    StopOnSignal stop;  // SIGINT/SIGTERM: the rows timed so far are written, exit 1
    o.stop = stop.flag();
    try {
      r = bench::run_bench(o);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    }
  }
  if (a.format == "md") bench::write_markdown(os, r);
  else bench::write_csv(os, r);
  if (r.interrupted) throw Exit(1, "bench: interrupted; the measurements done were written");
}

void add(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "bench", "Time every method (scalar and batch8, f32 and f64) and its peers on the same cases;\n"
               "`bench oracle`: the oracle against CGAL EPECK; `bench render`: the tracer");
  static Args a;
  cmd->add_option("targets", a.targets, "primitives (default: all), or `oracle [PRIMITIVE...]`, or `render`");
  cmd->add_option("--format", a.format, "csv (default) or md; `bench render`: md (default), csv or json")
      ->check(CLI::IsMember({"csv", "md", "json"}));
  cmd->add_option("--family", a.families,
                  "comma-separated families (default: all of the fuzz generators', and for triangles\n"
                  "random_1x64 and random_1x8: the random triangles 64 or 8 to a ray, for the one-ray kernels)");
  add_size(cmd, "--cases", a.cases, 8, io::kMaxBenchCases, "pairs per case set (default 2048, in cache; `bench oracle`: 20000)")
      ->each([](const std::string&) { a.cases_given = true; });
  add_int(cmd, "--reps", a.reps, 1, io::kMaxBenchReps, "timed repetitions per measurement (default 31; `bench render` and `bench oracle`: 5; `bench heightfield`: 3)")
      ->each([](const std::string&) { a.reps_given = true; });
  add_real(cmd, "--min-rep-ms", a.min_rep_ms, 1e-3, io::kMaxBenchRepMs,
           "minimum length of one repetition in ms (default 0.5: short repetitions, so the median skips the ones another process shared)");
  add_seed(cmd, "--seed", a.seed, "case generator seed (default 1)");
  cmd->add_option("-o,--output", a.output, "write to this file instead of stdout");
  cmd->add_flag("--no-peers", a.no_peers, "only the registry's methods and the batched kernels");
  cmd->add_flag("--no-slow-peers", a.no_slow, "skip the exact path alone and CGAL EPECK");
  cmd->add_flag("-q,--quiet", a.quiet, "no progress lines on stderr");
  cmd->add_option("--rows", a.rows,
                  "`bench render`: comma-separated rows (default all: balls-eye, terrain-eye, mount-eye, balls-full, "
                  "terrain-full, mount-full)");
  add_int(cmd, "--width", a.width, 1, io::kMaxImageSide, "`bench render`: image width (default 512)");
  add_int(cmd, "--height", a.height, 1, io::kMaxImageSide, "`bench render`: image height (default 512)");
  add_threads(cmd, "--threads", a.threads, "`bench render`: threads of both tracers (default 2)");
  cmd->add_option("--levels", a.levels, "`bench heightfield`: comma-separated mount levels L (n = 2^L; default 6..11)");
  cmd->add_option("--scene-dir", a.scene_dir, "`bench render`: where the OBJ terrain scene is written (default: a temp dir)");
  cmd->callback([] { run(a); });
}

}  // namespace
ISECT_REGISTER_COMMAND(60, add);
}  // namespace isect::cli
