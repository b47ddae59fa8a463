// isect/oracle.hpp — exact answers for the inputs the routines take (float32 rays and shapes).
//
// The class and the first hit are decided exactly: triangles and boxes with rational arithmetic
// (CGAL exact predicates, GMP), spheres and patches with exact comparisons of quadratic roots, and
// the t of the first hit is correctly rounded to float32 and to double (MPFR, Ziv's strategy).
// A double-precision filter with a proven error bound answers first; the exact path runs only when
// the filter cannot certify every sign and the rounding of t. No CGAL or GMP type appears here.
#pragma once

#include <cstdint>
#include <vector>

#include "isect/heightfield.hpp"
#include "isect/types.hpp"

namespace isect::oracle {

enum class Class : std::uint8_t {
  interior,    // first hit strictly inside the shape and strictly inside (tmin, tmax)
  boundary,    // first hit on an edge, vertex or tangent point, or t == tmin or t == tmax exactly
  miss,
  degenerate,  // zero-area triangle, or a ray lying in the triangle's plane
  invalid,     // a NaN or infinite input (other than tmax = +inf), or a zero direction
};
const char* class_name(Class c);

// For a triangle boundary hit: which edge or vertex the first hit touches (edge_ab = the edge a-b).
enum class Feature : std::uint8_t { none, edge_ab, edge_bc, edge_ca, vertex_a, vertex_b, vertex_c };
const char* feature_name(Feature f);

struct Answer {
  Class cls = Class::miss;
  Feature feature = Feature::none;  // triangles only
  bool filtered = false;            // answered by the filter; false when the exact path ran
  // The first hit's t, correctly rounded (box: entry t clamped to tmin). 0 when there is no hit.
  float t32 = 0;
  double t64 = 0;
  // Barycentrics of b and c (triangle), or the patch (u, v); correctly rounded. 0 elsewhere.
  float u32 = 0, v32 = 0;
  double u64 = 0, v64 = 0;
  // Box only: the exit t clamped to tmax, correctly rounded.
  float t_exit32 = 0;
  double t_exit64 = 0;
  bool hit() const { return cls == Class::interior || cls == Class::boundary; }
};

// What the caller needs beyond the class (and the feature): campaigns ask only for kT32, which the
// filter can usually certify; eval and explain ask for everything. Fields not asked for are 0.
enum Need : unsigned {
  kClassOnly = 0,
  kT32 = 1u << 0,   // t32 (and t_exit32 for boxes) correctly rounded
  kUV32 = 1u << 1,  // u32, v32 correctly rounded
  kF64 = 1u << 2,   // t64, u64, v64 (t_exit64) correctly rounded
  kAll = kT32 | kUV32 | kF64,
};

// Filtered: fast path first, exact path on doubt. The answer is the same either way (tests check
// it field by field). Triangles and boxes: tmin > tmax is a valid, empty range (miss); a hit has
// tmin <= t <= tmax, and with tmax = +inf a t beyond FLT_MAX rounds to t32 = +inf. A zero-area
// triangle is `degenerate` whatever the ray; a box with lo > hi on some axis is empty (miss).
// The filter for triangles and boxes (docs/oracle-filter.md) certifies interior hits and misses
// with error bounds, and decides everything (boundary, degenerate, kF64) exactly in double when
// the inputs lie on a narrow common grid; the rest comes from the exact path.
Answer triangle(const Ray<float>& ray, const Triangle<float>& tri, unsigned need = kAll);
Answer box(const Ray<float>& ray, const Box<float>& box, unsigned need = kAll);
Answer sphere(const Ray<float>& ray, const Sphere<float>& s, unsigned need = kAll);
Answer patch(const Ray<float>& ray, const Patch<float>& p, unsigned need = kAll);

// The exact path alone (tests check the filter against it; never faster). Always computes kAll.
Answer triangle_exact(const Ray<float>& ray, const Triangle<float>& tri);
Answer box_exact(const Ray<float>& ray, const Box<float>& box);
Answer sphere_exact(const Ray<float>& ray, const Sphere<float>& s);
Answer patch_exact(const Ray<float>& ray, const Patch<float>& p);

// How often the exact paths ran, per calling thread, since the last reset: `calls` counts calls of
// the filtered functions above, `fallbacks` those of them that ran the GMP exact path (the *_exact
// functions), `exact_stage` those answered by the exact double-expansion stage before it
// (triangle, box; docs/oracle-filter.md). Calling a *_exact function directly counts nothing.
struct Stats {
  std::uint64_t calls = 0;
  std::uint64_t fallbacks = 0;
  std::uint64_t exact_stage = 0;
};
Stats stats();
void reset_stats();

// The exact sequence of cells (i, j) a ray's xy projection crosses in a height-field grid, for
// t in [tmin, tmax] clipped to the grid, in order. Grid lines are the exact reals x0 + i*sx and
// y0 + j*sy. A ray through a grid corner visits the corner's diagonal neighbour next (the cells
// touched only at a single point are not visited). A vertical ray visits its one cell.
std::vector<Cell> heightfield_cells(const Ray<float>& ray, const GridSpec<float>& grid);

}  // namespace isect::oracle
