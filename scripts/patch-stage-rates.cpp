// The patch oracle's stage shares and cost per family: for each campaign family (fuzz::generate,
// the cases `isect fuzz patch` checks) and each benchmark family (oracle::make_patch_cases, the
// cases of `isect bench oracle patch`), the share of oracle::patch(kT32) calls answered by the
// expansion stage and by the GMP path (oracle::stats()), and the median ns per call over 5 timed
// passes after a warm-up. campaign.json counts only the GMP path, and `bench oracle` only its own
// families; this program is not part of the build. Time it under the exclusive CPU lock:
//   g++ -std=c++17 -O2 -ffp-contract=off -DNDEBUG -Iintersect/include -Ioracle/include -Ifuzz/include \
//     scripts/patch-stage-rates.cpp build/release/fuzz/libisect_fuzz.a build/release/io/libisect_io.a \
//     build/release/oracle/libisect_oracle.a build/release/intersect/libisect_intersect.a \
//     -lmpfi -lmpfr -lgmpxx -lgmp -lpthread -o /tmp/psr &&
//   flock -x -w 3600 /tmp/isect-cpu.lock /tmp/psr [CAMPAIGN CASES (default 50000)] [SEED (default 1)]
// (the benchmark's families take 20000 cases, as `bench oracle` does).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "isect/fuzz/generators.hpp"
#include "isect/oracle.hpp"
#include "isect/oracle_families.hpp"

namespace {

struct Case {
  isect::Ray<float> ray;
  isect::Patch<float> p;
};

volatile unsigned g_sink;

void row(const std::string& name, const std::vector<Case>& cs) {
  namespace oracle = isect::oracle;
  oracle::reset_stats();
  unsigned acc = 0;
  for (const Case& c : cs) acc += unsigned(oracle::patch(c.ray, c.p, oracle::kT32).cls);
  const oracle::Stats s = oracle::stats();
  std::vector<double> ns;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const Case& c : cs) acc += unsigned(oracle::patch(c.ray, c.p, oracle::kT32).cls);
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(cs.size()));
  }
  g_sink = g_sink + acc;
  std::sort(ns.begin(), ns.end());
  std::printf("| %s | %llu | %.5f | %.5f | %.1f |\n", name.c_str(), (unsigned long long)s.calls,
              double(s.exact_stage) / double(s.calls), double(s.fallbacks) / double(s.calls), ns[2]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::stoul(argv[1]) : 50000;
  const std::uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 1;
  std::printf("| family | calls | exact-stage rate | GMP rate | ns per call |\n|---|--:|--:|--:|--:|\n");
  const auto& names = isect::fuzz::family_names(isect::Primitive::patch);
  for (int f = 0; f < int(names.size()); ++f) {
    std::vector<Case> cs(n);
    for (std::size_t i = 0; i < n; ++i) {
      isect::fuzz::PatchCase c;
      isect::fuzz::generate(f, seed, i, c);
      cs[i] = {c.ray, c.patch};
    }
    row("campaign " + names[std::size_t(f)], cs);
  }
  for (const std::string& fam : isect::oracle::case_families("patch")) {
    std::vector<Case> cs;
    for (const auto& c : isect::oracle::make_patch_cases(fam, 20000, seed)) cs.push_back({c.ray, c.patch});
    row("bench " + fam, cs);
  }
}
