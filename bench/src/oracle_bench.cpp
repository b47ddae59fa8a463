// bench/src/oracle_bench.cpp — `isect bench oracle` (see isect/oracle_bench.hpp).
#include "isect/oracle_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include "cgal_epeck_engine.hpp"
#include "isect/oracle_families.hpp"

namespace isect::bench {
namespace {

std::uint64_t sink_of(const oracle::Answer& a) {
  std::uint32_t bits;
  std::memcpy(&bits, &a.t32, 4);
  return std::uint64_t(a.cls) * 1000003u + bits;
}
std::uint64_t sink_of(const EngineAnswer& a) {
  std::uint32_t bits;
  std::memcpy(&bits, &a.t32, 4);
  return std::uint64_t(a.cls) * 1000003u + bits;
}

volatile std::uint64_t g_sink;  // keeps the timed calls from being optimised away

// One warm-up pass, then `reps` timed passes; the median ns per case.
template <class Cases, class Fn> double time_cases(const Cases& cases, int reps, Fn fn) {
  std::uint64_t acc = 0;
  for (const auto& c : cases) acc += sink_of(fn(c));
  std::vector<double> ns;
  for (int r = 0; r < std::max(1, reps); ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& c : cases) acc += sink_of(fn(c));
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(cases.size()));
  }
  g_sink = g_sink + acc;
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

// The shares of calls that ran the GMP path and the exact stage, in one untimed pass.
struct Rates {
  double fallback = 0, exact_stage = 0;
};
template <class Cases, class Fn> Rates path_rates(const Cases& cases, Fn fn) {
  oracle::reset_stats();
  std::uint64_t acc = 0;
  for (const auto& c : cases) acc += sink_of(fn(c));
  g_sink = g_sink + acc;
  const oracle::Stats s = oracle::stats();
  if (!s.calls) return {};
  return {double(s.fallbacks) / double(s.calls), double(s.exact_stage) / double(s.calls)};
}

bool wanted(const OracleBenchOptions& o, const std::string& p) {
  return o.primitives.empty() || std::find(o.primitives.begin(), o.primitives.end(), p) != o.primitives.end();
}
// The primitive's families the run times (opt.families, or all).
std::vector<std::string> families_of(const OracleBenchOptions& o, const std::string& p) {
  std::vector<std::string> out;
  for (const std::string& f : oracle::case_families(p))
    if (o.families.empty() || std::find(o.families.begin(), o.families.end(), f) != o.families.end()) out.push_back(f);
  return out;
}

}  // namespace

std::vector<OracleBenchRow> run_oracle_bench(const OracleBenchOptions& opt) {
  static const char* const kPrimitives[] = {"triangle", "box", "sphere", "patch"};
  for (const std::string& p : opt.primitives)
    if (std::find(std::begin(kPrimitives), std::end(kPrimitives), p) == std::end(kPrimitives))
      throw std::invalid_argument("bench oracle: unknown primitive '" + p + "' (triangle, box, sphere or patch)");
  for (const std::string& f : opt.families) {
    bool known = false;
    std::string all;
    for (const char* p : kPrimitives) {
      if (!wanted(opt, p)) continue;
      for (const std::string& g : oracle::case_families(p)) {
        known = known || g == f;
        all += (all.empty() ? "" : ", ") + g;
      }
    }
    if (!known) throw std::invalid_argument("--family: '" + f + "' is not a family of the primitives timed (" + all + ")");
  }
  std::vector<OracleBenchRow> rows;
  const std::size_t n = std::size_t(std::max<std::uint64_t>(1, opt.cases));
  const unsigned need = opt.need;
  auto add = [&](const std::string& prim, const std::string& fam, const char* engine, double ns, Rates r) {
    rows.push_back({prim, fam, engine, n, ns, r.fallback, r.exact_stage});
  };
  auto stopped = [&] { return opt.stop && opt.stop->load(); };
  if (wanted(opt, "triangle")) {
    for (const std::string& fam : families_of(opt, "triangle")) {
      if (stopped()) break;
      const auto cases = oracle::make_triangle_cases(fam, n, opt.seed);
      auto isect_fn = [need](const oracle::TriangleCase& c) { return oracle::triangle(c.ray, c.tri, need); };
      add("triangle", fam, "isect", time_cases(cases, opt.repetitions, isect_fn), path_rates(cases, isect_fn));
      if (opt.cgal && !stopped()) {
        auto cgal_fn = [](const oracle::TriangleCase& c) { return cgal_epeck_triangle(c.ray, c.tri); };
        add("triangle", fam, "cgal_epeck", time_cases(cases, opt.repetitions, cgal_fn), Rates{});
      }
    }
  }
  if (wanted(opt, "box")) {
    for (const std::string& fam : families_of(opt, "box")) {
      if (stopped()) break;
      const auto cases = oracle::make_box_cases(fam, n, opt.seed);
      auto isect_fn = [need](const oracle::BoxCase& c) { return oracle::box(c.ray, c.box, need); };
      add("box", fam, "isect", time_cases(cases, opt.repetitions, isect_fn), path_rates(cases, isect_fn));
      if (opt.cgal && !stopped()) {
        auto cgal_fn = [](const oracle::BoxCase& c) { return cgal_epeck_box(c.ray, c.box); };
        add("box", fam, "cgal_epeck", time_cases(cases, opt.repetitions, cgal_fn), Rates{});
      }
    }
  }
  if (wanted(opt, "sphere")) {
    for (const std::string& fam : families_of(opt, "sphere")) {
      if (stopped()) break;
      const auto cases = oracle::make_sphere_cases(fam, n, opt.seed);
      auto isect_fn = [need](const oracle::SphereCase& c) { return oracle::sphere(c.ray, c.sphere, need); };
      add("sphere", fam, "isect", time_cases(cases, opt.repetitions, isect_fn), path_rates(cases, isect_fn));
    }
  }
  if (wanted(opt, "patch")) {
    for (const std::string& fam : families_of(opt, "patch")) {
      if (stopped()) break;
      const auto cases = oracle::make_patch_cases(fam, n, opt.seed);
      auto isect_fn = [need](const oracle::PatchCase& c) { return oracle::patch(c.ray, c.patch, need); };
      add("patch", fam, "isect", time_cases(cases, opt.repetitions, isect_fn), path_rates(cases, isect_fn));
    }
  }
  return rows;
}

}  // namespace isect::bench
