// isect/oracle_bench.hpp — timing of the filtered oracle against CGAL's exact-constructions kernel
// (`isect bench oracle`), and the seeded case families it times (tests reuse them).
#pragma once

#include <atomic>

#include <cstdint>
#include <string>
#include <vector>

#include "isect/oracle.hpp"
#include "isect/types.hpp"

namespace isect::oracle {

struct OracleBenchOptions {
  std::uint64_t cases = 20000;          // per primitive and family
  int repetitions = 5;                  // timed passes after one warm-up pass; the median is kept
  std::uint64_t seed = 1;
  unsigned need = kT32;                 // what the isect engine is asked for (a campaign's need)
  std::vector<std::string> primitives;  // empty: every primitive the oracle has
  bool cgal = true;                     // also time the cgal_epeck engine (triangle, box)
  const std::atomic<bool>* stop = nullptr;  // set => no further family is started (the rows done are kept)
};

// One line of `isect bench oracle`: engine `isect` (the filtered oracle) or `cgal_epeck`
// (CGAL's Exact_predicates_exact_constructions_kernel, Ray_3 do_intersect + intersection() and t
// from the point, rounded to float32: the same class + t job). fallback_rate: the share of calls
// that ran the GMP exact path (isect); exact_stage_rate: the share answered by the exact
// double-expansion stage before it (docs/oracle-filter.md); both 0 for cgal_epeck, which is exact
// on every call.
struct OracleBenchRow {
  std::string primitive, family, engine;
  std::uint64_t cases = 0;
  double ns_per_case = 0;
  double fallback_rate = 0;
  double exact_stage_rate = 0;
};
std::vector<OracleBenchRow> run_oracle_bench(const OracleBenchOptions& options);

// The case families (float32 inputs from a seeded RNG; the same seed gives the same cases):
//   random    shapes in [-1,1]^3, origins in [-3,3]^3 aimed at points near the shape
//   edges     rays exactly through a point of an edge (triangle, patch) or a box edge, half of them
//             moved by one ulp
//   vertices  rays exactly through a vertex / box corner, half of them moved by one ulp
//   grazing   rays (nearly or exactly) parallel to the triangle's plane, in a box face's plane,
//             along a patch
//   tangent   (sphere) rays exactly tangent, half of them moved by one ulp
std::vector<std::string> bench_families(const std::string& primitive);

struct TriangleCase { Ray<float> ray; Triangle<float> tri; };
struct BoxCase { Ray<float> ray; Box<float> box; };
struct SphereCase { Ray<float> ray; Sphere<float> sphere; };
struct PatchCase { Ray<float> ray; Patch<float> patch; };
// Throw std::invalid_argument for a family the primitive does not have.
std::vector<TriangleCase> make_triangle_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<BoxCase> make_box_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<SphereCase> make_sphere_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<PatchCase> make_patch_cases(const std::string& family, std::size_t n, std::uint64_t seed);

}  // namespace isect::oracle
