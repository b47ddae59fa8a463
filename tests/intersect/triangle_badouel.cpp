// Tests of isect::triangle::badouel (include/isect/triangle_badouel.hpp): the textbook cases, overflow,
// and float against double on seeded random cases with the t bound of docs/bounds/triangle.md.
#include "triangle_common.hpp"

#include "isect/triangle_badouel.hpp"

using namespace tri_test;

namespace {
const Fn<float> f32 = &isect::triangle::badouel<float>;
const Fn<double> f64 = &isect::triangle::badouel<double>;
}  // namespace

TEST_CASE("triangle::badouel: straight hit through the interior has exact t, u, v", "[triangle][badouel]") {
  SECTION("float") { straight_hit<float>(f32); }
  SECTION("double") { straight_hit<double>(f64); }
}

TEST_CASE("triangle::badouel: rays beside the triangle or pointing away miss", "[triangle][badouel]") {
  SECTION("float") { misses<float>(f32); }
  SECTION("double") { misses<double>(f64); }
}

TEST_CASE("triangle::badouel: a triangle behind the origin is a miss unless tmin admits negative t", "[triangle][badouel]") {
  SECTION("float") { behind_origin<float>(f32); }
  SECTION("double") { behind_origin<double>(f64); }
}

TEST_CASE("triangle::badouel: tmax clips (closed at tmax)", "[triangle][badouel]") {
  SECTION("float") { tmax_clipping<float>(f32); }
  SECTION("double") { tmax_clipping<double>(f64); }
}

TEST_CASE("triangle::badouel: tmin clips (closed at tmin), an empty range never hits", "[triangle][badouel]") {
  SECTION("float") { tmin_clipping<float>(f32); }
  SECTION("double") { tmin_clipping<double>(f64); }
}

TEST_CASE("triangle::badouel: a ray parallel to the plane misses, off the plane and in it", "[triangle][badouel]") {
  SECTION("float") { parallel_ray<float>(f32); }
  SECTION("double") { parallel_ray<double>(f64); }
}

TEST_CASE("triangle::badouel: degenerate triangles (collinear or coincident vertices) are a miss", "[triangle][badouel]") {
  SECTION("float") { degenerate_triangle<float>(f32); }
  SECTION("double") { degenerate_triangle<double>(f64); }
}

TEST_CASE("triangle::badouel: NaN or Inf in any input is a miss, except tmax = +inf (unbounded ray)", "[triangle][badouel]") {
  SECTION("float") { nan_inf_inputs<float>(f32); }
  SECTION("double") { nan_inf_inputs<double>(f64); }
}

TEST_CASE("triangle::badouel: a zero direction is a miss", "[triangle][badouel]") {
  SECTION("float") { zero_direction<float>(f32); }
  SECTION("double") { zero_direction<double>(f64); }
}

TEST_CASE("triangle::badouel: t is in units of a non-unit direction, u, v do not change", "[triangle][badouel]") {
  SECTION("float") { non_unit_direction<float>(f32); }
  SECTION("double") { non_unit_direction<double>(f64); }
}

TEST_CASE("triangle::badouel: both windings hit, swapping b and c swaps u and v", "[triangle][badouel]") {
  SECTION("float") { both_windings<float>(f32); }
  SECTION("double") { both_windings<double>(f64); }
}

TEST_CASE("triangle::badouel: triangles in each coordinate plane, seen from both sides", "[triangle][badouel]") {
  SECTION("float") { axis_planes<float>(f32); }
  SECTION("double") { axis_planes<double>(f64); }
}

TEST_CASE("triangle::badouel: rays exactly through an edge or a vertex hit the closed triangle", "[triangle][badouel]") {
  SECTION("float") { closed_boundary<float>(f32); }
  SECTION("double") { closed_boundary<double>(f64); }
}

TEST_CASE("triangle::badouel: overflowing products give a well-formed answer, never NaN", "[triangle][badouel]") {
  SECTION("float") { overflow_inputs<float>(f32, true); }
  SECTION("double") { overflow_inputs<double>(f64, true); }
}

TEST_CASE("triangle::badouel: float and double agree away from edges, t within the stated bound",
          "[triangle][badouel][property]") {
  const PropertyStats st = float_vs_double(f32, f64, &bounds_badouel, 0xBAD0E1u, 20000, 10000);
  INFO("cases " << st.cases << ", compared " << st.compared << ", skipped near an edge " << st.skipped
                << ", hits " << st.hits << ", t bound checked " << st.t_checked);
  // Not vacuous: most near cases are compared and thousands of hits have their bound checked.
  CHECK(st.compared > 15000);
  CHECK(st.t_checked > 8000);
}
