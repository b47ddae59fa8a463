// Tests of isect::triangle::segura_feito (include/isect/triangle_segura_feito.hpp): the textbook cases, overflow,
// and float against double on seeded random cases with the t bound of docs/bounds/triangle.md.
#include "triangle_common.hpp"

#include "isect/triangle_segura_feito.hpp"

using namespace tri_test;

namespace {
const Fn<float> f32 = &isect::triangle::segura_feito<float>;
const Fn<double> f64 = &isect::triangle::segura_feito<double>;
}  // namespace

TEST_CASE("triangle::segura_feito: straight hit through the interior has exact t, u, v", "[triangle][segura_feito]") {
  SECTION("float") { straight_hit<float>(f32); }
  SECTION("double") { straight_hit<double>(f64); }
}

TEST_CASE("triangle::segura_feito: rays beside the triangle or pointing away miss", "[triangle][segura_feito]") {
  SECTION("float") { misses<float>(f32); }
  SECTION("double") { misses<double>(f64); }
}

TEST_CASE("triangle::segura_feito: a triangle behind the origin is a miss unless tmin admits negative t", "[triangle][segura_feito]") {
  SECTION("float") { behind_origin<float>(f32); }
  SECTION("double") { behind_origin<double>(f64); }
}

TEST_CASE("triangle::segura_feito: tmax clips (closed at tmax)", "[triangle][segura_feito]") {
  SECTION("float") { tmax_clipping<float>(f32); }
  SECTION("double") { tmax_clipping<double>(f64); }
}

TEST_CASE("triangle::segura_feito: tmin clips (closed at tmin), an empty range never hits", "[triangle][segura_feito]") {
  SECTION("float") { tmin_clipping<float>(f32); }
  SECTION("double") { tmin_clipping<double>(f64); }
}

TEST_CASE("triangle::segura_feito: a ray parallel to the plane misses, off the plane and in it", "[triangle][segura_feito]") {
  SECTION("float") { parallel_ray<float>(f32); }
  SECTION("double") { parallel_ray<double>(f64); }
}

TEST_CASE("triangle::segura_feito: degenerate triangles (collinear or coincident vertices) are a miss", "[triangle][segura_feito]") {
  SECTION("float") { degenerate_triangle<float>(f32); }
  SECTION("double") { degenerate_triangle<double>(f64); }
}

TEST_CASE("triangle::segura_feito: NaN or Inf in any input is a miss, except tmax = +inf (unbounded ray)", "[triangle][segura_feito]") {
  SECTION("float") { nan_inf_inputs<float>(f32); }
  SECTION("double") { nan_inf_inputs<double>(f64); }
}

TEST_CASE("triangle::segura_feito: a zero direction is a miss", "[triangle][segura_feito]") {
  SECTION("float") { zero_direction<float>(f32); }
  SECTION("double") { zero_direction<double>(f64); }
}

TEST_CASE("triangle::segura_feito: t is in units of a non-unit direction, u, v do not change", "[triangle][segura_feito]") {
  SECTION("float") { non_unit_direction<float>(f32); }
  SECTION("double") { non_unit_direction<double>(f64); }
}

TEST_CASE("triangle::segura_feito: both windings hit, swapping b and c swaps u and v", "[triangle][segura_feito]") {
  SECTION("float") { both_windings<float>(f32); }
  SECTION("double") { both_windings<double>(f64); }
}

TEST_CASE("triangle::segura_feito: triangles in each coordinate plane, seen from both sides", "[triangle][segura_feito]") {
  SECTION("float") { axis_planes<float>(f32); }
  SECTION("double") { axis_planes<double>(f64); }
}

TEST_CASE("triangle::segura_feito: rays exactly through an edge or a vertex hit the closed triangle", "[triangle][segura_feito]") {
  SECTION("float") { closed_boundary<float>(f32); }
  SECTION("double") { closed_boundary<double>(f64); }
}

TEST_CASE("triangle::segura_feito: overflowing products give a well-formed answer, never NaN", "[triangle][segura_feito]") {
  SECTION("float") { overflow_inputs<float>(f32, true); }
  SECTION("double") { overflow_inputs<double>(f64, true); }
}

TEST_CASE("triangle::segura_feito: float and double agree away from edges, t within the stated bound",
          "[triangle][segura_feito][property]") {
  const PropertyStats st = float_vs_double(f32, f64, &bounds_segura_feito, 0x5E6F17u, 20000, 10000);
  INFO("cases " << st.cases << ", compared " << st.compared << ", skipped near an edge " << st.skipped
                << ", hits " << st.hits << ", t bound checked " << st.t_checked);
  // Not vacuous: most near cases are compared and thousands of hits have their bound checked.
  CHECK(st.compared > 15000);
  CHECK(st.t_checked > 8000);
}
TEST_CASE("triangle::segura_feito: a ray through a shared edge hits at least one of the two triangles",
          "[triangle][segura_feito][groups]") {
  // The contract's edge claim: an edge's volume is bitwise negated in the neighbour, so the pair
  // cannot both reject. No claim at vertices (those holes are counted in triangle_all.cpp).
  const std::vector<Group> groups = seeded_groups(0x5E6EDu, 20000, 0);
  const Leaks l32 = count_leaks<float>(f32, groups);
  const Leaks l64 = count_leaks<double>(f64, groups);
  INFO("float " << l32.edge << " and double " << l64.edge << " edge holes in " << l32.groups << " groups");
  CHECK(l32.edge == 0);
  CHECK(l64.edge == 0);
}
