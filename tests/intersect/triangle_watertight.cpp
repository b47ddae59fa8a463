// Tests of isect::triangle::watertight (include/isect/triangle_watertight.hpp): the textbook cases, overflow,
// and float against double on seeded random cases with the t bound of docs/bounds/triangle.md.
#include "triangle_common.hpp"

#include "isect/triangle_watertight.hpp"

using namespace tri_test;

namespace {
const Fn<float> f32 = &isect::triangle::watertight<float>;
const Fn<double> f64 = &isect::triangle::watertight<double>;
}  // namespace

TEST_CASE("triangle::watertight: straight hit through the interior has exact t, u, v", "[triangle][watertight]") {
  SECTION("float") { straight_hit<float>(f32); }
  SECTION("double") { straight_hit<double>(f64); }
}

TEST_CASE("triangle::watertight: rays beside the triangle or pointing away miss", "[triangle][watertight]") {
  SECTION("float") { misses<float>(f32); }
  SECTION("double") { misses<double>(f64); }
}

TEST_CASE("triangle::watertight: a triangle behind the origin is a miss unless tmin admits negative t", "[triangle][watertight]") {
  SECTION("float") { behind_origin<float>(f32); }
  SECTION("double") { behind_origin<double>(f64); }
}

TEST_CASE("triangle::watertight: tmax clips (closed at tmax)", "[triangle][watertight]") {
  SECTION("float") { tmax_clipping<float>(f32); }
  SECTION("double") { tmax_clipping<double>(f64); }
}

TEST_CASE("triangle::watertight: tmin clips (closed at tmin), an empty range never hits", "[triangle][watertight]") {
  SECTION("float") { tmin_clipping<float>(f32); }
  SECTION("double") { tmin_clipping<double>(f64); }
}

TEST_CASE("triangle::watertight: a ray parallel to the plane misses, off the plane and in it", "[triangle][watertight]") {
  SECTION("float") { parallel_ray<float>(f32); }
  SECTION("double") { parallel_ray<double>(f64); }
}

TEST_CASE("triangle::watertight: degenerate triangles (collinear or coincident vertices) are a miss", "[triangle][watertight]") {
  SECTION("float") { degenerate_triangle<float>(f32); }
  SECTION("double") { degenerate_triangle<double>(f64); }
}

TEST_CASE("triangle::watertight: NaN or Inf in any input is a miss, except tmax = +inf (unbounded ray)", "[triangle][watertight]") {
  SECTION("float") { nan_inf_inputs<float>(f32); }
  SECTION("double") { nan_inf_inputs<double>(f64); }
}

TEST_CASE("triangle::watertight: a zero direction is a miss", "[triangle][watertight]") {
  SECTION("float") { zero_direction<float>(f32); }
  SECTION("double") { zero_direction<double>(f64); }
}

TEST_CASE("triangle::watertight: t is in units of a non-unit direction, u, v do not change", "[triangle][watertight]") {
  SECTION("float") { non_unit_direction<float>(f32); }
  SECTION("double") { non_unit_direction<double>(f64); }
}

TEST_CASE("triangle::watertight: both windings hit, swapping b and c swaps u and v", "[triangle][watertight]") {
  SECTION("float") { both_windings<float>(f32); }
  SECTION("double") { both_windings<double>(f64); }
}

TEST_CASE("triangle::watertight: triangles in each coordinate plane, seen from both sides", "[triangle][watertight]") {
  SECTION("float") { axis_planes<float>(f32); }
  SECTION("double") { axis_planes<double>(f64); }
}

TEST_CASE("triangle::watertight: rays exactly through an edge or a vertex hit the closed triangle", "[triangle][watertight]") {
  SECTION("float") { closed_boundary<float>(f32); }
  SECTION("double") { closed_boundary<double>(f64); }
}

TEST_CASE("triangle::watertight: overflowing products give a well-formed answer, never NaN", "[triangle][watertight]") {
  // float: the exact double path recomputes U, V, W and finds the true hit; double: miss.
  SECTION("float") { overflow_inputs<float>(f32, false); }
  SECTION("double") { overflow_inputs<double>(f64, true); }
}

TEST_CASE("triangle::watertight: float and double agree away from edges, t within the stated bound",
          "[triangle][watertight][property]") {
  const PropertyStats st = float_vs_double(f32, f64, &bounds_watertight, 0xA7E77u, 20000, 10000);
  INFO("cases " << st.cases << ", compared " << st.compared << ", skipped near an edge " << st.skipped
                << ", hits " << st.hits << ", t bound checked " << st.t_checked);
  // Not vacuous: most near cases are compared and thousands of hits have their bound checked.
  CHECK(st.compared > 15000);
  CHECK(st.t_checked > 8000);
}
// ---------------------------------------------------------------------------------------------
// Watertightness and the exact fallback.

TEST_CASE("triangle::watertight: a ray through a shared edge or vertex hits at least one triangle",
          "[triangle][watertight][groups]") {
  // 20000 edge pairs and 8000 closed vertex fans (3 to 8 triangles), offsets up to 2^14, rays aimed
  // exactly at (or within 2^-18 of) the shared feature; the exact union is hit by construction.
  const std::vector<Group> groups = seeded_groups(0x57A7E5u, 20000, 8000);
  const Leaks l32 = count_leaks<float>(f32, groups);
  const Leaks l64 = count_leaks<double>(f64, groups);
  INFO("float: " << l32.edge << " edge and " << l32.vertex << " vertex holes; double: " << l64.edge << " and "
                 << l64.vertex);
  CHECK(l32.groups == 28000);
  CHECK(l32.total() == 0);
  CHECK(l64.total() == 0);
}

TEST_CASE("triangle::watertight: the sample mesh groups of tests/data have no hole", "[triangle][watertight]") {
  // edge0a/edge0b of tests/data/cases/triangle.csv (float32 hex values copied): one ray, two
  // triangles sharing an edge, exact union hit (boundary class in triangle.expected.csv).
  const Ray<float> r{{-0x1.2459e0p+1f, -0x1.bef342p+1f, -0x1.1e17c0p+0f},
                     {0x1.70c4cep-1f, 0x1.28b0a2p-1f, 0x1.868800p-2f}, 0.0f, 0x1.fffffep+127f};
  const Triangle<float> a{{0x1.02b53ep+0f, -0x1.d1b8d6p+0f, 0x1.033838p-1f},
                          {0x1.a2c218p-1f, -0x1.437460p-3f, 0x1.41b4d0p-1f},
                          {0x1.2a791cp+0f, -0x1.92373cp-1f, -0x1.8ba3e2p-2f}};
  const Triangle<float> b{{0x1.a2c218p-1f, -0x1.437460p-3f, 0x1.41b4d0p-1f},
                          {0x1.02b53ep+0f, -0x1.d1b8d6p+0f, 0x1.033838p-1f},
                          {0x1.82e3d0p-1f, -0x1.1019eap+0f, 0x1.461464p+0f}};
  CHECK((f32(r, a).hit || f32(r, b).hit));
}

// Sheared coordinates (ray along +z from the origin, so shear and translation are exact) where
// the float products Cx*By and Cy*Bx round to the same value although they differ by e^2.
template <class T> static void rounding_to_zero_edge(T e) {
  const vec3<T> B{T(-1), -(T(1) + e), T(1)};
  const vec3<T> C{T(1) + e, T(1) + T(2) * e, T(1)};
  const Ray<T> r{{0, 0, 0}, {0, 0, 1}, T(0), inf<T>()};
  // Precondition of the case: plain arithmetic in T gives U = 0 for edge BC.
  const T p = C.x * B.y, q = C.y * B.x;
  REQUIRE(p - q == T(0));
  // Exactly, U = Cx By - Cy Bx = -e^2 < 0: the origin lies outside edge BC, on the side of A2.
  const Triangle<T> t1{{T(1), T(-1), T(1)}, B, C};    // V, W > 0, U < 0: exactly a miss
  const Triangle<T> t2{{T(-1), T(1), T(1)}, C, B};    // the neighbour across BC: exactly a hit
  const auto h1 = isect::triangle::watertight(r, t1);
  const auto h2 = isect::triangle::watertight(r, t2);
  CHECK_FALSE(h1.hit);  // without the fallback U = 0 would count as on the edge: a false hit
  REQUIRE(h2.hit);
  CHECK(h2.t == T(1));
  check_well_formed(h2, r);
}

TEST_CASE("triangle::watertight: an edge function that rounds to 0 is decided exactly by the fallback",
          "[triangle][watertight]") {
  SECTION("float: recomputed in double") { rounding_to_zero_edge<float>(0x1p-23f); }
  SECTION("double: Kahan's difference of products") { rounding_to_zero_edge<double>(0x1p-52); }
}

// End to end: a ray along +z from the origin sees the vertices' x, y as its sheared coordinates, so
// an edge B, C whose two products round to the same double (U = 0 in plain double arithmetic) with
// both products inexact is decided by the fallback alone; the exact sign of U is that of the
// products' rounding errors' difference (computed here with std::fma). Kahan's correction term is
// what gets it right when the two errors have the same sign (without it the fallback keeps one
// error and the wrong sign half the time).
TEST_CASE("triangle::watertight (double): edges whose products round alike are decided by their exact sign",
          "[triangle][watertight]") {
  std::mt19937_64 g(0xCAFEu);
  std::uniform_real_distribution<double> uni(0.5, 2.0);
  int checked = 0, misses = 0, hits = 0;
  for (int i = 0; i < 200000 && checked < 400; ++i) {
    // B and C on opposite sides of the origin, nearly on one line through it (U = Cx By - Cy Bx ~ 0).
    const double bx = uni(g), by = -uni(g), cx = -uni(g);
    // cy with cx by and cy bx rounding to the same double: cy near cx by / bx, a few ulps either way.
    double cy = (cx * by) / bx;
    for (int k = int(g() % 9) - 4; k != 0; k += k > 0 ? -1 : 1) cy = std::nextafter(cy, k > 0 ? 4.0 : -4.0);
    const double p = cx * by, q = cy * bx;
    if (p != q) continue;
    const double ep = std::fma(cx, by, -p), eq = std::fma(cy, bx, -q);
    if (ep == 0 || eq == 0 || (ep > 0) != (eq > 0) || ep == eq) continue;  // the case Kahan's term decides
    const int u_sign = (ep - eq) > 0 ? 1 : -1;  // exact: U = (p + ep) - (q + eq), p == q
    const vec3<double> B{bx, by, 1}, C{cx, cy, 1};
    // A off the line, perpendicular to B: V = -3 B.C > 0 and W = 3 |B|^2 > 0, far from 0; then the
    // hit is U's sign against theirs.
    const vec3<double> A{-3 * by, 3 * bx, 1};
    const double V = A.x * C.y - A.y * C.x, W = B.x * A.y - B.y * A.x;  // far from 0: signs certain
    REQUIRE(std::fabs(V) > 0.1);
    REQUIRE(std::fabs(W) > 0.1);
    REQUIRE((V > 0) == (W > 0));
    const bool hit = (u_sign > 0) == (V > 0);
    const Ray<double> r{{0, 0, 0}, {0, 0, 1}, 0, inf<double>()};
    INFO(std::hexfloat << "B " << bx << ' ' << by << " C " << cx << ' ' << cy << " ep " << ep << " eq " << eq);
    CHECK(isect::triangle::watertight(r, Triangle<double>{A, B, C}).hit == hit);
    CHECK(isect::triangle::watertight(r, Triangle<double>{A, C, B}).hit == hit);  // the other winding
    ++checked;
    hits += hit;
    misses += !hit;
  }
  CHECK(checked == 400);
  CHECK(hits > 50);
  CHECK(misses > 50);
}

TEST_CASE("triangle::watertight: the canonical difference of products is antisymmetric and exact in sign",
          "[triangle][watertight]") {
  namespace d = isect::triangle::detail;
  std::mt19937 g(0xD0Bu);
  int nonzero_plain_zero = 0;
  for (int i = 0; i < 20000; ++i) {
    // Nearly equal products so that a*b - c*d cancels: c*d is a*b perturbed by a few ulps.
    const double a = uniform(g, -2, 2), b = uniform(g, -2, 2);
    double c = a * (1 + std::ldexp(uniform(g, -4, 4), -52)), dd = b;
    if (i % 3 == 0) std::swap(c, dd);
    const double r1 = d::canonical_diff_of_products(a, b, c, dd);
    const double r2 = d::canonical_diff_of_products(c, dd, a, b);
    CHECK(r1 == -r2);
    // The sign against a reference: long double (x87: 64-bit significand) holds each product of
    // doubles to within 2^-64 relative; compare only where that cannot get the sign wrong.
    const long double ex = (long double)a * b - (long double)c * dd;
    const long double scale = std::fabs((long double)a * b) + std::fabs((long double)c * dd);
    if (std::numeric_limits<long double>::digits >= 64 && std::fabs(ex) > scale * 0x1p-60L) {
      CHECK((r1 > 0) == (ex > 0));
      CHECK((r1 < 0) == (ex < 0));
    }
    if (a * b - c * dd == 0 && r1 != 0) ++nonzero_plain_zero;
  }
  // The fallback matters: cases where plain double gives 0 and the exact value is not 0.
  CHECK(nonzero_plain_zero > 100);
}
