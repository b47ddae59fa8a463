// `isect sweep SCENE...`: the epsilon lab's sweep (isect/sweep.hpp).
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "isect/numbers.hpp"
#include "options.hpp"
#include "signals.hpp"

#ifdef ISECT_HAVE_RENDER
#include "isect/sweep.hpp"

namespace {

using isect::cli::Exit;

struct SweepArgs {
  std::vector<std::string> scenes;
  std::string offsets, epsilons, scales, distances, precision, out = "sweep";
  int width = 64, height = 48, threads = 0;
  std::uint64_t seed = 1;
  bool no_times = false, quiet = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

double real(const std::string& opt, const std::string& text, double lo, double hi) {
  try {
    return isect::io::parse_real(text, lo, hi);
  } catch (const std::invalid_argument& e) {
    throw Exit(2, opt + ": " + isect::io::quoted(text) + ": " + e.what());
  }
}

std::vector<double> reals(const std::string& opt, const std::string& list, double lo, double hi) {
  std::vector<double> out;
  for (const std::string& t : split(list)) out.push_back(real(opt, t, lo, hi));
  if (out.empty()) throw Exit(2, opt + ": an empty list");
  return out;
}

// "A..B": one value per decade from A to B (A, B > 0); "A..B:N": N values spaced evenly in log.
std::vector<double> epsilon_list(const std::string& text) {
  const auto dots = text.find("..");
  if (dots == std::string::npos) return reals("--epsilons", text, 0, 1e300);
  std::string rest = text.substr(dots + 2);
  int n = 0;
  if (const auto colon = rest.find(':'); colon != std::string::npos) {
    try {
      n = int(isect::io::parse_integer(rest.substr(colon + 1), 2, 1000));
    } catch (const std::invalid_argument& e) {
      throw Exit(2, "--epsilons: the count after ':' in " + isect::io::quoted(text) + ": " + e.what());
    }
    rest = rest.substr(0, colon);
  }
  const double a = real("--epsilons", text.substr(0, dots), 1e-300, 1e300), b = real("--epsilons", rest, 1e-300, 1e300);
  if (!(b > a)) throw Exit(2, "--epsilons: in A..B, B must be larger than A (" + isect::io::quoted(text) + ")");
  if (n == 0) n = int(std::floor(std::log10(b / a) + 1e-9)) + 1;
  if (n < 2) n = 2;
  std::vector<double> out;
  for (int k = 0; k < n; ++k) {
    const double e = a * std::pow(b / a, double(k) / double(n - 1));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", e);  // round, so that the table reads 1e-05, not 9.99999e-06
    out.push_back(std::atof(buf));
  }
  return out;
}

void run(const SweepArgs& a) {
  using namespace isect::render;
  SweepConfig c = SweepConfig::defaults();
  if (!a.scenes.empty()) c.scenes = a.scenes;
  if (!a.offsets.empty()) {
    c.offsets.clear();
    for (const std::string& n : split(a.offsets)) {
      Offset o;
      if (!parse(n, o)) {
        std::string all;
        for (Offset s : isect::kOffsetStrategies) all += (all.empty() ? "" : ", ") + std::string(name_of(s));
        throw Exit(2, "--offsets: unknown strategy " + isect::io::quoted(n) + " (" + all + ")");
      }
      c.offsets.push_back(o);
    }
    if (c.offsets.empty()) throw Exit(2, "--offsets: an empty list");
  }
  if (!a.epsilons.empty()) c.epsilons = epsilon_list(a.epsilons);
  if (!a.scales.empty()) c.scales = reals("--scales", a.scales, 0x1p-1000, 1e300);
  if (!a.distances.empty()) c.distances = reals("--distances", a.distances, -1e300, 1e300);
  if (!a.precision.empty()) {
    c.f64.clear();
    for (const std::string& p : split(a.precision)) {
      if (p != "f32" && p != "f64") throw Exit(2, "--precision: f32, f64 or f32,f64 (got " + isect::io::quoted(p) + ")");
      c.f64.push_back(p == "f64");
    }
  }
  c.width = a.width;
  c.height = a.height;
  c.threads = a.threads;
  c.seed = a.seed;
  c.out_dir = a.out;
  c.with_times = !a.no_times;
  c.progress = !a.quiet;
  isect::cli::StopOnSignal stop;
  c.cancel = stop.flag();
  SweepResult r;
  try {
    r = run_sweep(c);
  } catch (const SceneError& e) {
    throw Exit(2, std::string("bad scene: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw Exit(2, e.what());
  }
  for (const std::string& n : r.notes) std::cerr << "note: " << n << "\n";
  std::cout << "sweep: " << r.rows.size() << " renders; wrote " << r.files.size() << " files in " << a.out
            << " (sweep.md, sweep.csv, contact sheets, plots/)\n";
  if (r.interrupted) throw Exit(1, "interrupted: the renders that finished are in the table");
}

void add(CLI::App& root) {
  auto a = std::make_shared<SweepArgs>();
  const isect::render::SweepConfig d = isect::render::SweepConfig::defaults();
  auto join = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", x);
      s += (s.empty() ? "" : ",") + std::string(b);
    }
    return s;
  };
  std::string scenes;
  for (const std::string& s : d.scenes) scenes += (scenes.empty() ? "" : " ") + s;
  CLI::App* c = root.add_subcommand(
      "sweep", "Render every combination of scene, offset strategy, epsilon, scale, distance and precision with "
               "the artifact check on; write sweep.csv, sweep.md, contact sheets and plots");
  c->add_option("scene", a->scenes, "scenes (default: " + scenes + ")");
  c->add_option("--offsets", a->offsets, "strategies, comma-separated (default: all)");
  c->add_option("--epsilons", a->epsilons,
                "epsilons of eps-ray, eps-normal, scaled-eps: a list, A..B (one per decade) or A..B:N (default: " +
                    join(d.epsilons) + ")");
  c->add_option("--scales", a->scales, "scene scales (default: " + join(d.scales) + ")");
  c->add_option("--distances", a->distances,
                "offsets D of the scene from the origin, moved by (D, D, D) after scaling (default: " +
                    join(d.distances) + ")");
  c->add_option("--precision", a->precision, "f32, f64 or f32,f64 (default: f32,f64)");
  isect::cli::add_int(c, "--width", a->width, 1, 4096, "width of each render (default 64)");
  isect::cli::add_int(c, "--height", a->height, 1, 4096, "height of each render (default 48)");
  isect::cli::add_threads(c, "--threads", a->threads, "threads (0 = all)");
  isect::cli::add_seed(c, "--seed", a->seed, "seed of every sample stream (default 1)");
  c->add_option("--out", a->out, "output directory (default: sweep)");
  c->add_flag("--no-times", a->no_times, "leave render times out of the table (byte-identical outputs)");
  c->add_flag("--quiet", a->quiet, "no progress on stderr");
  c->callback([a] { run(*a); });
}

}  // namespace

ISECT_REGISTER_COMMAND(75, add);
#endif
