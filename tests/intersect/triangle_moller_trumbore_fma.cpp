// Tests of isect::triangle::moller_trumbore_fma (include/isect/triangle_moller_trumbore_fma.hpp): the
// textbook cases, overflow, float against double with moller_trumbore's t bound (which the FMA
// variant keeps, docs/bounds/triangle.md), and that it is a different function from the unfused one.
#include "triangle_common.hpp"

#include "isect/triangle_moller_trumbore.hpp"
#include "isect/triangle_moller_trumbore_fma.hpp"

using namespace tri_test;

namespace {
const Fn<float> f32 = &isect::triangle::moller_trumbore_fma<float>;
const Fn<double> f64 = &isect::triangle::moller_trumbore_fma<double>;
}  // namespace

TEST_CASE("triangle::moller_trumbore_fma: straight hit through the interior has exact t, u, v", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { straight_hit<float>(f32); }
  SECTION("double") { straight_hit<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: rays beside the triangle or pointing away miss", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { misses<float>(f32); }
  SECTION("double") { misses<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: a triangle behind the origin is a miss unless tmin admits negative t", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { behind_origin<float>(f32); }
  SECTION("double") { behind_origin<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: tmax clips (closed at tmax)", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { tmax_clipping<float>(f32); }
  SECTION("double") { tmax_clipping<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: tmin clips (closed at tmin), an empty range never hits", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { tmin_clipping<float>(f32); }
  SECTION("double") { tmin_clipping<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: a ray parallel to the plane misses, off the plane and in it", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { parallel_ray<float>(f32); }
  SECTION("double") { parallel_ray<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: degenerate triangles (collinear or coincident vertices) are a miss", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { degenerate_triangle<float>(f32); }
  SECTION("double") { degenerate_triangle<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: NaN or Inf in any input is a miss, except tmax = +inf (unbounded ray)", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { nan_inf_inputs<float>(f32); }
  SECTION("double") { nan_inf_inputs<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: a zero direction is a miss", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { zero_direction<float>(f32); }
  SECTION("double") { zero_direction<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: t is in units of a non-unit direction, u, v do not change", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { non_unit_direction<float>(f32); }
  SECTION("double") { non_unit_direction<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: both windings hit, swapping b and c swaps u and v", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { both_windings<float>(f32); }
  SECTION("double") { both_windings<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: triangles in each coordinate plane, seen from both sides", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { axis_planes<float>(f32); }
  SECTION("double") { axis_planes<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: rays exactly through an edge or a vertex hit the closed triangle", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { closed_boundary<float>(f32); }
  SECTION("double") { closed_boundary<double>(f64); }
}

TEST_CASE("triangle::moller_trumbore_fma: overflowing products give a well-formed answer, never NaN", "[triangle][moller_trumbore_fma]") {
  SECTION("float") { overflow_inputs<float>(f32, true); }
  SECTION("double") { overflow_inputs<double>(f64, true); }
}

TEST_CASE("triangle::moller_trumbore_fma: float and double agree away from edges, t within the stated bound",
          "[triangle][moller_trumbore_fma][property]") {
  const PropertyStats st = float_vs_double(f32, f64, &bounds_moller_trumbore, 0x311E7u, 20000, 10000);
  INFO("cases " << st.cases << ", compared " << st.compared << ", skipped near an edge " << st.skipped
                << ", hits " << st.hits << ", t bound checked " << st.t_checked);
  // Not vacuous: most near cases are compared and thousands of hits have their bound checked.
  CHECK(st.compared > 15000);
  CHECK(st.t_checked > 8000);
}
TEST_CASE("triangle::moller_trumbore_fma: leaks through shared edges and vertices (watertight tests are not vacuous)",
          "[triangle][moller_trumbore_fma][groups]") {
  // The same kind of seeded groups as the watertight test (exact union hit by construction).
  // Moller-Trumbore decides each triangle from its own first vertex, so some rays fall between.
  const std::vector<Group> groups = seeded_groups(0x57A7E5u, 20000, 8000);
  const Leaks l32 = count_leaks<float>(f32, groups);
  INFO("float: " << l32.edge << " edge and " << l32.vertex << " vertex holes in " << l32.groups << " groups");
  CHECK(l32.total() > 0);
}

TEST_CASE("triangle::moller_trumbore_fma: differs from moller_trumbore on rounding, agrees on clear cases",
          "[triangle][moller_trumbore_fma]") {
  // The variant is not an alias: the fused products change some roundings of t, u and v, while
  // hit/miss agree wherever the pair is not within rounding of an edge.
  std::mt19937_64 rng(0xF3A);
  std::uniform_real_distribution<float> U(-1.0f, 1.0f);
  int hits = 0, t_differs = 0, decision_differs = 0;
  for (int i = 0; i < 20000; ++i) {
    const Triangle<float> tr{{U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}, {U(rng), U(rng), U(rng)}};
    const isect::vec3<float> target = tr.a + 0.3f * (tr.b - tr.a) + 0.3f * (tr.c - tr.a);
    const isect::vec3<float> o{U(rng) * 4, U(rng) * 4, U(rng) * 4};
    const Ray<float> r{o, target - o, 0.0f, INFINITY};
    const auto a = isect::triangle::moller_trumbore<float>(r, tr);
    const auto b = f32(r, tr);
    hits += b.hit;
    decision_differs += a.hit != b.hit;
    if (a.hit && b.hit && a.t != b.t) ++t_differs;
  }
  INFO("hits " << hits << ", t differs " << t_differs << ", decision differs " << decision_differs);
  CHECK(hits > 19000);              // aimed at (0.3, 0.3): inside, far from every edge
  CHECK(decision_differs == 0);     // ... so both decide alike
  CHECK(t_differs > 200);           // but the roundings are not the same
}
