// bench/src/cgal_epeck_engine.hpp — the `cgal_epeck` peer of `isect bench oracle` and of the cost
// table: CGAL's Exact_predicates_exact_constructions_kernel doing the same job as the oracle with
// need = kT32: Ray_3 (from o + tmin d) against Triangle_3 / Iso_cuboid_3 with do_intersect +
// intersection(), t from the intersection point (checked against tmax exactly) and rounded
// correctly to float32 (the lazy number's interval first, its exact value only when the interval
// does not round to one float), and the class. One difference from the oracle: a ray in the
// triangle's plane that misses the triangle is a CGAL miss, not degenerate. Invalid input (the
// oracle's rule, oracle/src/cgal_engine.hpp) is Class::invalid.
#pragma once

#include "isect/oracle.hpp"

namespace isect::bench {

struct EngineAnswer {
  oracle::Class cls = oracle::Class::miss;
  float t32 = 0;
};
EngineAnswer cgal_epeck_triangle(const Ray<float>& ray, const Triangle<float>& tri);
EngineAnswer cgal_epeck_box(const Ray<float>& ray, const Box<float>& box);

}  // namespace isect::bench
