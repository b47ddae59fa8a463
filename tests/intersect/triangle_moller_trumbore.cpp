// Tests of isect::triangle::moller_trumbore (include/isect/triangle_moller_trumbore.hpp): the textbook cases, overflow,
// and float against double on seeded random cases with the t bound of docs/bounds/triangle.md.
#include "triangle_common.hpp"

#include "isect/triangle_moller_trumbore.hpp"

using namespace tri_test;

namespace {
const Fn<float> f32 = &isect::triangle::moller_trumbore<float>;
const Fn<double> f64 = &isect::triangle::moller_trumbore<double>;
}  // namespace

TEST_CASE("triangle::moller_trumbore: straight hit through the interior has exact t, u, v", "[triangle][moller_trumbore]") {
  SECTION("float") { straight_hit<float>(f32); }
  SECTION("double") { straight_hit<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: rays beside the triangle or pointing away miss", "[triangle][moller_trumbore]") {
  SECTION("float") { misses<float>(f32); }
  SECTION("double") { misses<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: a triangle behind the origin is a miss unless tmin admits negative t", "[triangle][moller_trumbore]") {
  SECTION("float") { behind_origin<float>(f32); }
  SECTION("double") { behind_origin<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: tmax clips (closed at tmax)", "[triangle][moller_trumbore]") {
  SECTION("float") { tmax_clipping<float>(f32); }
  SECTION("double") { tmax_clipping<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: tmin clips (closed at tmin), an empty range never hits", "[triangle][moller_trumbore]") {
  SECTION("float") { tmin_clipping<float>(f32); }
  SECTION("double") { tmin_clipping<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: a ray parallel to the plane misses, off the plane and in it", "[triangle][moller_trumbore]") {
  SECTION("float") { parallel_ray<float>(f32); }
  SECTION("double") { parallel_ray<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: degenerate triangles (collinear or coincident vertices) are a miss", "[triangle][moller_trumbore]") {
  SECTION("float") { degenerate_triangle<float>(f32); }
  SECTION("double") { degenerate_triangle<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: NaN or Inf in any input is a miss, except tmax = +inf (unbounded ray)", "[triangle][moller_trumbore]") {
  SECTION("float") { nan_inf_inputs<float>(f32); }
  SECTION("double") { nan_inf_inputs<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: a zero direction is a miss", "[triangle][moller_trumbore]") {
  SECTION("float") { zero_direction<float>(f32); }
  SECTION("double") { zero_direction<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: t is in units of a non-unit direction, u, v do not change", "[triangle][moller_trumbore]") {
  SECTION("float") { non_unit_direction<float>(f32); }
  SECTION("double") { non_unit_direction<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: both windings hit, swapping b and c swaps u and v", "[triangle][moller_trumbore]") {
  SECTION("float") { both_windings<float>(f32); }
  SECTION("double") { both_windings<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: triangles in each coordinate plane, seen from both sides", "[triangle][moller_trumbore]") {
  SECTION("float") { axis_planes<float>(f32); }
  SECTION("double") { axis_planes<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: rays exactly through an edge or a vertex hit the closed triangle", "[triangle][moller_trumbore]") {
  SECTION("float") { closed_boundary<float>(f32); }
  SECTION("double") { closed_boundary<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore: overflowing products give a well-formed answer, never NaN", "[triangle][moller_trumbore]") {
  SECTION("float") { overflow_inputs<float>(f32, true); }
  SECTION("double") { overflow_inputs<double>(f64, true); }
}

TEST_CASE("triangle::moller_trumbore: float and double agree away from edges, t within the stated bound",
          "[triangle][moller_trumbore][property]") {
  const PropertyStats st = float_vs_double(f32, f64, &bounds_moller_trumbore, 0x311E7u, 20000, 10000);
  INFO("cases " << st.cases << ", compared " << st.compared << ", skipped near an edge " << st.skipped
                << ", hits " << st.hits << ", t bound checked " << st.t_checked);
  // Not vacuous: most near cases are compared and thousands of hits have their bound checked.
  CHECK(st.compared > 15000);
  CHECK(st.t_checked > 8000);
}
TEST_CASE("triangle::moller_trumbore: leaks through shared edges and vertices (watertight tests are not vacuous)",
          "[triangle][moller_trumbore][groups]") {
  // The same kind of seeded groups as the watertight test (exact union hit by construction).
  // Moller-Trumbore decides each triangle from its own first vertex, so some rays fall between.
  const std::vector<Group> groups = seeded_groups(0x57A7E5u, 20000, 8000);
  const Leaks l32 = count_leaks<float>(f32, groups);
  INFO("float: " << l32.edge << " edge and " << l32.vertex << " vertex holes in " << l32.groups << " groups");
  CHECK(l32.total() > 0);
}
