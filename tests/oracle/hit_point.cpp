// error-bound's hit points (isect/hit_point.hpp) against exact arithmetic: the exact surface point
// each stands for lies inside its bound (GMP rationals for triangles and patches, MPFR at 256 bits
// for the sphere's radial projection); the exact normal within n_error; and the origin
// secondary_ray(error-bound) builds lies strictly on the ray's side of the exact surface, so the
// exact oracle sees no re-hit of the primitive left.
#include <catch2/catch.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <cmath>

#include "intersect/test_rng.hpp"
#include "isect/hit_point.hpp"
#include "isect/offset.hpp"
#include "isect/oracle.hpp"
#include "isect/patch_bilinear.hpp"
#include "isect/sphere_stable.hpp"
#include "isect/triangle_watertight.hpp"

using namespace isect;

namespace {

struct Q3 {
  mpq_class x, y, z;
};
Q3 q3(const vec3<float>& v) { return {mpq_class(double(v.x)), mpq_class(double(v.y)), mpq_class(double(v.z))}; }
Q3 operator-(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Q3 operator+(const Q3& a, const Q3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Q3 operator*(const mpq_class& s, const Q3& a) { return {s * a.x, s * a.y, s * a.z}; }
mpq_class dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Q3 cross(const Q3& a, const Q3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
const mpq_class& at(const Q3& v, int c) { return c == 0 ? v.x : c == 1 ? v.y : v.z; }

// |p_c - X_c| <= e_c for every component, exactly.
bool inside(const vec3<float>& p, const vec3<float>& e, const Q3& X) {
  for (int c = 0; c < 3; ++c) {
    mpq_class d = mpq_class(double(p[c])) - at(X, c);
    if (d < 0) d = -d;
    if (d > mpq_class(double(e[c]))) return false;
  }
  return true;
}

vec3<float> rv(test::SplitMix& g, double lo, double hi) { return {g.f(lo, hi), g.f(lo, hi), g.f(lo, hi)}; }

// A triangle of size `size` centred at `at`, a ray from a random side hitting it (watertight).
struct TriCase {
  Triangle<float> t;
  Ray<float> r;
  TriangleHit<float> h;
};
// far / size stays below 2^16, so the triangle keeps some 8 bits of its shape in float.
TriCase tri_case(test::SplitMix& g, double size, double far) {
  TriCase c;
  far = std::min(far, size * 65536);
  const vec3<float> ctr = rv(g, -far, far);
  for (int tries = 0;; ++tries) {
    REQUIRE(tries < 1000);
    c.t = {ctr + float(size) * rv(g, -1, 1), ctr + float(size) * rv(g, -1, 1), ctr + float(size) * rv(g, -1, 1)};
    const vec3<float> target = (c.t.a + c.t.b + c.t.c) / 3.f + float(size) * 0.3f * rv(g, -1, 1);
    const vec3<float> o = target + float(size) * 4.f * rv(g, -1, 1);
    c.r = {o, target - o, 0.f, HUGE_VALF};
    c.h = triangle::watertight<float>(c.r, c.t);
    if (c.h.hit) return c;
  }
}

}  // namespace

TEST_CASE("triangle_point: the exact plane point at the routine's (u, v) lies inside the bound, the normal within n_error") {
  test::SplitMix g{21};
  for (int i = 0; i < 3000; ++i) {
    const double size = std::pow(10.0, g.uniform(-3, 3)), far = g.coin() ? size : std::pow(10.0, g.uniform(0, 6));
    const TriCase c = tri_case(g, size, far);
    const SurfacePoint<float> sp = triangle_point(c.t, c.h.u, c.h.v);
    const Q3 a = q3(c.t.a), e1 = q3(c.t.b) - a, e2 = q3(c.t.c) - a;
    const Q3 X = a + mpq_class(double(c.h.u)) * e1 + mpq_class(double(c.h.v)) * e2;
    INFO("case " << i);
    CHECK(inside(sp.p, sp.p_error, X));
    // sin(angle(n, N)) <= n_error: |n x N|^2 <= n_error^2 |n|^2 |N|^2.
    const Q3 N = cross(e1, e2), n = q3(sp.n);
    const Q3 x = cross(n, N);
    const mpq_class lhs = dot(x, x), rhs = mpq_class(double(sp.n_error)) * mpq_class(double(sp.n_error)) * dot(n, n) * dot(N, N);
    CHECK(lhs <= rhs);
  }
}

TEST_CASE("patch_point: the exact bilinear point at (u, v) lies inside the bound") {
  test::SplitMix g{22};
  int n = 0;
  for (int i = 0; i < 6000 && n < 2000; ++i) {
    const double size = std::pow(10.0, g.uniform(-2, 3));
    const double far = std::min(size * 65536, g.coin() ? size : std::pow(10.0, g.uniform(0, 5)));
    const vec3<float> ctr = rv(g, -far, far);
    const Patch<float> p{ctr + float(size) * rv(g, -1, 1), ctr + float(size) * rv(g, -1, 1),
                         ctr + float(size) * rv(g, -1, 1), ctr + float(size) * rv(g, -1, 1)};
    const float u = g.f(0, 1), v = g.f(0, 1);
    const SurfacePoint<float> sp = patch_point(p, u, v);
    const Q3 p00 = q3(p.p00), p10 = q3(p.p10), p01 = q3(p.p01), p11 = q3(p.p11);
    const mpq_class U{double(u)}, V{double(v)}, one{1};
    const Q3 X = ((one - U) * (one - V)) * p00 + (U * (one - V)) * p10 + ((one - U) * V) * p01 + (U * V) * p11;
    INFO("case " << i);
    CHECK(inside(sp.p, sp.p_error, X));
    ++n;
  }
  CHECK(n == 2000);
}

TEST_CASE("sphere_point: the exact radial projection of the point lies inside the bound") {
  test::SplitMix g{23};
  mpfr_t s, t, w[3];
  mpfr_inits2(256, s, t, w[0], w[1], w[2], (mpfr_ptr)nullptr);
  for (int i = 0; i < 3000; ++i) {
    const double r = std::pow(10.0, g.uniform(-2, 4));
    const double far = std::min(r * 65536, g.coin() ? r : std::pow(10.0, g.uniform(0, 6)));
    const Sphere<float> sph{rv(g, -far, far), float(r)};
    // A point near the surface: the stable routine's hit of a ray aimed at the sphere.
    const vec3<float> o = sph.c + float(3 * r) * glm::normalize(rv(g, -1, 1) + vec3<float>(0.01f));
    const Ray<float> ray{o, sph.c + float(0.5 * r) * rv(g, -1, 1) - o, 0.f, HUGE_VALF};
    const SphereHit<float> h = sphere::stable<float>(ray, sph);
    if (!h.hit) continue;
    const vec3<float> q = ray.o + h.t * ray.d;
    const SurfacePoint<float> sp = sphere_point(sph, q);
    // X = c + r (q - c) / |q - c| in MPFR (256 bits: error ~1e-70 relative, far below any bound).
    mpfr_set_zero(s, 1);
    for (int c = 0; c < 3; ++c) {
      mpfr_set_d(w[c], double(q[c]), MPFR_RNDN);
      mpfr_sub_d(w[c], w[c], double(sph.c[c]), MPFR_RNDN);
      mpfr_sqr(t, w[c], MPFR_RNDN);
      mpfr_add(s, s, t, MPFR_RNDN);
    }
    mpfr_sqrt(s, s, MPFR_RNDN);
    INFO("case " << i);
    for (int c = 0; c < 3; ++c) {
      mpfr_div(t, w[c], s, MPFR_RNDN);
      mpfr_mul_d(t, t, double(sph.r), MPFR_RNDN);
      mpfr_add_d(t, t, double(sph.c[c]), MPFR_RNDN);  // X_c
      mpfr_sub_d(t, t, double(sp.p[c]), MPFR_RNDN);    // X_c - p_c
      mpfr_abs(t, t, MPFR_RNDN);
      CHECK(mpfr_cmp_d(t, double(sp.p_error[c]) * (1 - 1e-30)) <= 0);
    }
  }
  mpfr_clears(s, t, w[0], w[1], w[2], (mpfr_ptr)nullptr);
}

TEST_CASE("error-bound: the offset origin is strictly on the ray's side of the exact surface, no exact re-hit") {
  test::SplitMix g{24};
  int tri = 0, sph = 0;
  for (int i = 0; i < 2000; ++i) {
    const double size = std::pow(10.0, g.uniform(-2, 3)), far = g.coin() ? size : std::pow(10.0, g.uniform(0, 6));
    const TriCase c = tri_case(g, size, far);
    const SurfacePoint<float> sp = triangle_point(c.t, c.h.u, c.h.v);
    if (!(sp.n_error < 0.25f)) continue;  // the contract's condition
    // A direction off the surface on a random side (not grazing: the side of dir must be the
    // side of the exact normal too).
    vec3<float> dir = rv(g, -1, 1);
    const vec3<float> nu = glm::normalize(sp.n);
    const float dn = glm::dot(dir, nu);
    if (std::fabs(dn) < 0.05f * glm::length(dir)) continue;
    const Ray<float> out = secondary_ray(OffsetStrategy::error_bound, sp, dir, 0.f);
    // Exact side: sign((o - a) . N) == sign(dir . N), and never 0.
    const Q3 a = q3(c.t.a), N = cross(q3(c.t.b) - a, q3(c.t.c) - a);
    const mpq_class side = dot(q3(out.o) - a, N), want = dot(q3(dir), N);
    INFO("case " << i);
    CHECK(sgn(side) != 0);
    CHECK(sgn(side) == sgn(want));
    CHECK_FALSE(oracle::triangle(out, c.t).hit());
    ++tri;
  }
  for (int i = 0; i < 2000; ++i) {
    const double r = std::pow(10.0, g.uniform(-2, 3));
    const double far = std::min(r * 65536, g.coin() ? r : std::pow(10.0, g.uniform(0, 5)));
    const Sphere<float> s{rv(g, -far, far), float(r)};
    const vec3<float> o = s.c + float(3 * r) * glm::normalize(rv(g, -1, 1) + vec3<float>(0.01f));
    const Ray<float> ray{o, s.c + float(0.5 * r) * rv(g, -1, 1) - o, 0.f, HUGE_VALF};
    const SphereHit<float> h = sphere::stable<float>(ray, s);
    if (!h.hit) continue;
    const SurfacePoint<float> sp = sphere_point(s, ray.o + h.t * ray.d);
    const bool outward = g.coin();
    vec3<float> dir = rv(g, -1, 1);
    if (glm::dot(dir, sp.n) < 0 == outward) dir = -dir;
    if (std::fabs(glm::dot(dir, sp.n)) < 0.05f * glm::length(dir)) continue;
    const Ray<float> out = secondary_ray(OffsetStrategy::error_bound, sp, dir, 0.f);
    const Q3 w = q3(out.o) - q3(s.c);
    const mpq_class d2 = dot(w, w), r2 = mpq_class(double(s.r)) * mpq_class(double(s.r));
    INFO("case " << i);
    CHECK((outward ? d2 > r2 : d2 < r2));
    if (outward) CHECK_FALSE(oracle::sphere(out, s).hit());
    ++sph;
  }
  CHECK(tri > 1000);
  CHECK(sph > 1000);
}

TEST_CASE("error-bound: pinned spheres far from 0 whose inward origin needs the bend term") {
  // Found by scripts/hit-point-edges.cpp offset-sphere (bend scale 0): centres 2^12 to 2^21 from 0
  // against radii 2^-4 to 2^5, so p's error u |c| is up to 2^-4 r and the surface bends away from
  // X's tangent plane by k rho^2 within the error ball. The ray goes in (dir = -n); the certified
  // origin lies inside the exact sphere, and without the bend term 1.32 of its margin
  // R^2 - |o - c|^2 is lost (outside: mutant `error-bound bend dropped`). Halving the bend loses at
  // most 0.81 of it on the search's inputs (docs/bounds/offset.md, "The bend").
  const float cases[][7] = {
      {0x1.00004p+21f, 0x1.e53354p+1f, -0x1.0fc8bep-2f, 0x1.ffff4cp+4f, 0x1.000042p+21f, -0x1.000224p+17f, 0x1.0003c4p+18f},
      {0x1.a9dca2p+2f, 0x1.f07p-8f, 0x1p+21f, 0x1.00008p+5f, -0x1.00a7b2p+15f, 0x1.6bce3ep+18f, 0x1.ffffeep+20f},
      {-0x1.00014cp-2f, 0x1.000038p+19f, 0x1.c1b7fep-9f, 0x1.f56d44p+2f, -0x1.46f81ep+10f, 0x1.00003cp+19f, -0x1.fffed4p+14f},
      {0x1p+12f, -0x1.24f69ap-6f, -0x1.db3c28p-11f, 0x1.0000b4p-4f, 0x1.fffffep+11f, 0x1.fff072p+7f, -0x1.2ee548p+4f},
  };
  for (const auto& x : cases) {
    const Sphere<float> s{{x[0], x[1], x[2]}, x[3]};
    const SurfacePoint<float> sp = sphere_point(s, vec3<float>{x[4], x[5], x[6]});
    const vec3<float> dir = -sp.n;
    REQUIRE(error_bound_step(sp, glm::normalize(dir)).certified);
    const Ray<float> out = secondary_ray(OffsetStrategy::error_bound, sp, dir, 0.f);
    const Q3 w = q3(out.o) - q3(s.c);
    const mpq_class margin = mpq_class(double(s.r)) * mpq_class(double(s.r)) - dot(w, w);
    INFO("margin / r^2 = " << mpq_class(margin / (mpq_class(double(s.r)) * mpq_class(double(s.r)))).get_d());
    CHECK(margin > 0);
  }
}
