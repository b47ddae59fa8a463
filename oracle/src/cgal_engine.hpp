// oracle/src/cgal_engine.hpp — the CGAL side of the triangle/box oracle, behind plain types.
// Private to oracle/src (tests reach it by a relative include); no CGAL or GMP type appears here so
// that only cgal.cpp pays CGAL's compile time.
#pragma once

#include <cmath>

#include "isect/oracle.hpp"

namespace isect::oracle::detail {

// The validity rule shared by every triangle/box path (filter, exact, engines): every input finite
// except tmax, which may be +inf (an unbounded ray) but not NaN or -inf; and a non-zero direction.
// tmin > tmax is valid input with an empty range (a miss).
// Without a branch per value (they cost the triangle filter a fifth of its time): x - x is +0 for
// a finite x and NaN for an infinity or a NaN, and a sum with a NaN is NaN.
inline float nonfinite_probe(const vec3<float>& v) { return ((v.x - v.x) + (v.y - v.y)) + (v.z - v.z); }
inline bool finite3(const vec3<float>& v) { return nonfinite_probe(v) == 0; }
inline bool valid_ray_input(const Ray<float>& r) {
  const float probe = (nonfinite_probe(r.o) + nonfinite_probe(r.d)) + (r.tmin - r.tmin);
  const bool nonzero_d = (r.d.x != 0.0f) | (r.d.y != 0.0f) | (r.d.z != 0.0f);
  return (probe == 0) & (r.tmax == r.tmax) & (r.tmax != -INFINITY) & nonzero_d;
}

// The exact paths (CGAL exact predicates on the float inputs, GMP integers and rationals for t and
// the barycentrics). They round only what `need` asks for (the other fields stay 0) and set
// filtered = false; triangle_exact / box_exact call them with kAll.
Answer triangle_exact_cgal(const Ray<float>& ray, const Triangle<float>& tri, unsigned need = kAll);
Answer box_exact_cgal(const Ray<float>& ray, const Box<float>& box, unsigned need = kAll);

// Test only: CGAL's own do_intersect (EPECK) of the closed segment o + [tmin, tmax] d (a Ray_3 when
// tmax = +inf) with the closed triangle / box. Valid, non-degenerate input only (a zero-area
// triangle is a CGAL precondition violation); tmin < tmax.
bool cgal_do_intersect_triangle(const Ray<float>& ray, const Triangle<float>& tri);
bool cgal_do_intersect_box(const Ray<float>& ray, const Box<float>& box);

}  // namespace isect::oracle::detail
