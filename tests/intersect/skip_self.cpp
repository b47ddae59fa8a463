// skip-self's rules (isect/skip_self.hpp): what a ray ignores of the primitive it leaves, and that
// the routines then find exactly the hits a tracer wants: a planar primitive never again, a curved
// one only beyond the root at the origin (the far side of a sphere a refracted ray crosses).
#include <catch2/catch.hpp>

#include <cmath>

#include "isect/box_slab_robust.hpp"
#include "isect/patch_reshetov.hpp"
#include "isect/skip_self.hpp"
#include "isect/sphere_stable.hpp"

using namespace isect;

TEST_CASE("skip_self: a triangle is skipped whole", "[skip_self]") {
  const Triangle<float> t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const vec3<float> d : {vec3<float>(0, 0, 1), vec3<float>(0, 0, -1), vec3<float>(1, 1, 1e-3f)})
    CHECK(self_skip(t, Ray<float>{{0.2f, 0.2f, 0}, d, 0, HUGE_VALF}).all);
}

TEST_CASE("skip_self: a sphere — outward every hit, inward only past the chord's midpoint", "[skip_self]") {
  const Sphere<float> s{{0, 0, 0}, 2};
  const vec3<float> p(0, 0, 2);  // on the sphere (the top)
  CHECK(self_skip(s, Ray<float>{p, {0.3f, 0, 1}, 0, HUGE_VALF}).all);  // outward
  const Ray<float> in{p, {0, 0.6f, -0.8f}, 0, HUGE_VALF};               // inward: chord 2 * 2 * 0.8 = 3.2
  const SelfSkip<float> k = self_skip(s, in);
  REQUIRE_FALSE(k.all);
  CHECK(k.tmin == Approx(1.6f));
  Ray<float> q = in;
  q.tmin = k.tmin;
  const SphereHit<float> h = sphere::stable<float>(q, s);
  REQUIRE(h.hit);
  CHECK(h.t == Approx(3.2f));  // the far side
  // Without the skip, a ray from a point rounded just inside meets the origin's root at t ~ 0 or
  // the far side; with it, only the far side whatever side of the surface the origin is on.
  for (float dz : {-1e-6f, 0.f, 1e-6f}) {
    const Ray<float> r{{0, 0, 2 + dz}, {0, 0.6f, -0.8f}, 0, HUGE_VALF};
    Ray<float> rr = r;
    rr.tmin = self_skip(s, r).tmin;
    const SphereHit<float> hh = sphere::stable<float>(rr, s);
    REQUIRE(hh.hit);
    CHECK(hh.t > 3.f);
  }
}

TEST_CASE("skip_self: a box — outward every hit, inward only the exit", "[skip_self]") {
  const Box<float> b{{-1, -1, -1}, {1, 1, 1}};
  const vec3<float> top(0.5f, 0.25f, 1), n(0, 0, 1);
  CHECK(self_skip(b, Ray<float>{top, {0.2f, 0.1f, 1}, 0, HUGE_VALF}, n).all);
  const Ray<float> in{top, {1, 0, -1}, 0, HUGE_VALF};  // exits through x = 1 at t = 0.5
  const SelfSkip<float> k = self_skip(b, in, n);
  REQUIRE_FALSE(k.all);
  CHECK(k.tmin == Approx(0.25f));
  Ray<float> q = in;
  q.tmin = k.tmin;
  const BoxHit<float> h = box::slab_robust<float>(q, b);
  REQUIRE(h.hit);
  CHECK(h.t_exit == Approx(0.5f).epsilon(1e-5));
}

TEST_CASE("skip_self: a patch — the root at the origin skipped, the other one kept if ahead", "[skip_self]") {
  // A saddle z = x y on [-1, 1]^2 (p00 (-1,-1,1), p10 (1,-1,-1), p01 (-1,1,-1), p11 (1,1,1)).
  const Patch<float> p{{-1, -1, 1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, 1}};
  // From (0.5, 0.5, 0.25) on the saddle along (-1, -1, -0.2): z - x y = 0.8 s - s^2 along the
  // line, so it meets the saddle again at s = 0.8, at (-0.3, -0.3, 0.09), inside the patch.
  const vec3<float> o(0.5f, 0.5f, 0.25f);
  const Ray<float> r{o, {-1, -1, -0.2f}, 0, HUGE_VALF};
  double t[2];
  REQUIRE(patch_line_roots(p, r, t) == 2);
  const double near = std::fabs(t[0]) < std::fabs(t[1]) ? t[0] : t[1], other = std::fabs(t[0]) < std::fabs(t[1]) ? t[1] : t[0];
  CHECK(std::fabs(near) < 1e-6);
  CHECK(other == Approx(0.8).epsilon(1e-5));
  const SelfSkip<float> k = self_skip(p, r);
  REQUIRE_FALSE(k.all);
  Ray<float> q = r;
  q.tmin = k.tmin;
  const PatchHit<float> h = patch::reshetov<float>(q, p);
  REQUIRE(h.hit);
  CHECK(h.t == Approx(other).epsilon(1e-4));
  // Upward out of the saddle: no other root ahead, every hit skipped.
  CHECK(self_skip(p, Ray<float>{o, {0, 0, 1}, 0, HUGE_VALF}).all);
}
