// oracle/src/stages.hpp — the stages of the filtered oracle one by one, so that tests can check
// each against the exact path (tests/oracle/stages.cpp). Private to oracle/src. A stage returns
// true with the answer (class, feature and the fields `need` asks for; filtered is left to the
// caller) when it can prove it, false otherwise; the public functions (oracle.hpp) run them in order.
#pragma once

#include "isect/oracle.hpp"

namespace isect::oracle::detail {

// Triangle (triangle.cpp): the bounded-error double filter, the small-grid exact double stage, the
// exact expansion stage. Valid input only (the public function checks it first).
bool triangle_filter_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans);
bool triangle_grid_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans);
bool triangle_exact_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans);
// The compensated rounding of t alone (double arithmetic with a proven bound, no expansion),
// after the filter proved an interior hit (need without kUV32 and kF64); not an exact-stage answer.
bool triangle_compensated_t_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans);
// The exact stage's rounding of t alone, after a filter form proved an interior hit (need without
// kUV32 and kF64); counted as an exact-stage answer.
bool triangle_exact_t_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans);

// Box (box.cpp): the interval filter and the exact expansion stage.
bool box_filter_stage(const Ray<float>& ray, const Box<float>& box, unsigned need, Answer& ans);
bool box_exact_stage(const Ray<float>& ray, const Box<float>& box, unsigned need, Answer& ans);

// Sphere (sphere.cpp): the exact expansion stage after the interval filter. Valid input with
// tmin <= tmax only.
bool sphere_exact_stage(const Ray<float>& ray, const Sphere<float>& s, unsigned need, Answer& ans);

// Patch (patch.cpp): the exact expansion stage for height-field cells (p00 = (x0, y0, .),
// p10 = (x1, y0, .), p01 = (x0, y1, .), p11 = (x1, y1, .), x0 != x1, y0 != y1); false for any other
// patch. Valid input with tmin <= tmax only.
bool patch_cell_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans);
// Patch (patch.cpp): the small-grid stage for height-field cells (their inputs on a grid of at most
// 11 bits: exact doubles); class only or kT32, false otherwise and for irrational roots.
bool patch_grid_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans);
// Patch (patch.cpp): the interval filter of a height-field cell (its quadratic in t), class only or
// kT32; false when in doubt, for kUV32 or kF64 and for any other patch.
bool patch_cell_filter_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans);
// Patch (patch.cpp): the bracketing stage of a height-field cell (its quadratic in t in plain
// double with the error lemma's bounds), class only or kT32; false when in doubt, for kUV32 or kF64
// and for any other patch.
bool patch_bracket_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans);
// Patch (patch.cpp): the hull test, for any patch: a miss when the ray's line certainly misses the
// convex hull of the corners (every need: a miss has no other field); false otherwise.
bool patch_hull_stage(const Ray<float>& ray, const Patch<float>& p, Answer& ans);

}  // namespace isect::oracle::detail
