// isect/oracle_bench.hpp — `isect bench oracle`: the filtered oracle timed against CGAL's
// exact-constructions kernel doing the same job, on the oracle's case families
// (isect/oracle_families.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "isect/oracle.hpp"

namespace isect::bench {

struct OracleBenchOptions {
  std::uint64_t cases = 20000;          // per primitive and family
  int repetitions = 5;                  // timed passes after one warm-up pass; the median is kept
  std::uint64_t seed = 1;
  unsigned need = oracle::kT32;         // what the isect engine is asked for (a campaign's need)
  std::vector<std::string> primitives;  // empty: every primitive the oracle has
  std::vector<std::string> families;    // empty: every family of each primitive
  bool cgal = true;                     // also time the cgal_epeck engine (triangle, box)
  const std::atomic<bool>* stop = nullptr;  // set => no further family is started (the rows done are kept)
};

// One line of `isect bench oracle`: engine `isect` (the filtered oracle) or `cgal_epeck`
// (CGAL's Exact_predicates_exact_constructions_kernel, Ray_3 do_intersect + intersection() and t
// from the point, rounded to float32: the same class + t job, bench/src/cgal_epeck_engine.hpp).
// fallback_rate: the share of calls that ran the GMP exact path (isect); exact_stage_rate: the
// share answered by the exact double-expansion stage before it (docs/oracle-filter.md); both 0 for
// cgal_epeck, which is exact on every call.
struct OracleBenchRow {
  std::string primitive, family, engine;
  std::uint64_t cases = 0;
  double ns_per_case = 0;
  double fallback_rate = 0;
  double exact_stage_rate = 0;
};
std::vector<OracleBenchRow> run_oracle_bench(const OracleBenchOptions& options);

}  // namespace isect::bench
