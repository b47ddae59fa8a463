// The certified secondary-ray reference (isect/segment_reference.hpp) against the exact oracle:
// the exact hit point's enclosure holds the oracle's correctly rounded t, and from float-exact
// origins (an axis-parallel ray onto an axis-aligned face) every first_hit answer agrees with the
// oracle's exact class and t for every primitive kind. Plus the cases the levels exist for: a
// point exactly on a coplanar neighbour's edge (exact rationals), a ray into the sphere it leaves
// (the other root), a box left inward (its exit) and outward (nothing), a moving primitive.
#include <catch2/catch.hpp>

#include <cmath>

#include "intersect/test_rng.hpp"
#include "isect/oracle.hpp"
#include "isect/segment_reference.hpp"

using namespace isect;
using oracle::Certain;
using oracle::ExactHit;
using oracle::RefPrim;
using K = RefPrim::Kind;

namespace {

glm::dvec3 D(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
Ray<double> D(const Ray<float>& r) { return {D(r.o), D(r.d), double(r.tmin), double(r.tmax)}; }

RefPrim ref(const Triangle<float>& t) {
  RefPrim q;
  q.kind = K::triangle; q.v[0] = D(t.a); q.v[1] = D(t.b); q.v[2] = D(t.c);
  return q;
}
RefPrim ref(const Sphere<float>& s) {
  RefPrim q;
  q.kind = K::sphere; q.v[0] = D(s.c); q.r0 = double(s.r);
  return q;
}
RefPrim ref(const Box<float>& b) {
  RefPrim q;
  q.kind = K::box; q.v[0] = D(b.lo); q.v[1] = D(b.hi);
  return q;
}
RefPrim ref(const Patch<float>& p) {
  RefPrim q;
  q.kind = K::patch; q.v[0] = D(p.p00); q.v[1] = D(p.p10); q.v[2] = D(p.p01); q.v[3] = D(p.p11);
  return q;
}

vec3<float> rv(test::SplitMix& g, double lo, double hi) { return {g.f(lo, hi), g.f(lo, hi), g.f(lo, hi)}; }

}  // namespace

TEST_CASE("ExactHit: the enclosure of the exact root holds the oracle's t, no root where the oracle misses") {
  test::SplitMix g{11};
  int hits = 0, misses = 0;
  for (int i = 0; i < 3000; ++i) {
    const vec3<float> o = rv(g, -2, 2);
    const Ray<float> r{o, rv(g, -0.5, 0.5) - o, 0.f, HUGE_VALF};  // aimed into the primitives' region
    oracle::Answer a;
    RefPrim q;
    switch (i % 4) {
      case 0: { const Triangle<float> t{rv(g, -1, 1), rv(g, -1, 1), rv(g, -1, 1)}; a = oracle::triangle(r, t); q = ref(t); break; }
      case 1: { const Sphere<float> s{rv(g, -1, 1), g.f(0.1, 1.5)}; a = oracle::sphere(r, s); q = ref(s); break; }
      case 2: {
        vec3<float> l = rv(g, -1, 0.5), h = l + rv(g, 0.1, 1.5);
        const Box<float> b{l, h}; a = oracle::box(r, b); q = ref(b); break;
      }
      default: { const Patch<float> p{rv(g, -1, 1), rv(g, -1, 1), rv(g, -1, 1), rv(g, -1, 1)}; a = oracle::patch(r, p); q = ref(p); break; }
    }
    if (a.cls == oracle::Class::interior) {
      // From inside a box its exact hit is the exit (the oracle's t is the entry clamped to tmin).
      const double t = q.kind == K::box && a.t64 == double(r.tmin) ? a.t_exit64 : a.t64;
      const ExactHit h(D(r), q, t);
      INFO("case " << i);
      REQUIRE(h.status() == ExactHit::Status::ok);
      CHECK(h.t_lo() <= t);
      CHECK(t <= h.t_hi());
      // The point's box holds o + t d (t the rounded t: within a few ulps of the box).
      const glm::dvec3 p = D(r.o) + t * D(r.d);
      for (int c = 0; c < 3; ++c) {
        const double slack = 1e-14 * (1 + std::fabs(p[c]));
        CHECK(h.lo()[c] <= p[c] + slack);
        CHECK(p[c] - slack <= h.hi()[c]);
      }
      ++hits;
    } else if (a.cls == oracle::Class::miss) {
      // For a box the oracle's miss is the ray's [tmin, tmax]; the line may still meet it behind.
      const ExactHit h(D(r), q, 1.0);
      INFO("case " << i);
      CHECK(h.status() == ExactHit::Status::no_root);
      ++misses;
    }
  }
  CHECK(hits > 500);
  CHECK(misses > 500);
}

TEST_CASE("first_hit: from float-exact origins it agrees with the exact oracle, every primitive kind") {
  // The origin x = (x, y, 1) exactly: a vertical ray onto the top face z = 1 of a box. Secondary
  // segments leave upward (outward) against primitives scattered above the face.
  test::SplitMix g{12};
  int yes = 0, no = 0, unknown = 0;
  for (int i = 0; i < 4000; ++i) {
    const float x = g.f(-0.5, 0.5), y = g.f(-0.5, 0.5);
    const Box<float> floor_box{{-1, -1, -1}, {1, 1, 1}};
    const Ray<float> parent{{x, y, 5}, {0, 0, -1}, 0.f, HUGE_VALF};
    const ExactHit from(D(parent), ref(floor_box), 4.0);
    REQUIRE(from.status() == ExactHit::Status::ok);
    const vec3<float> o{x, y, 1};
    const vec3<float> c = o + rv(g, -0.6, 0.6) + vec3<float>(0, 0, 0.7f);
    vec3<float> d = (c + rv(g, -0.4, 0.4)) - o;  // towards the primitive, more or less
    d.z = std::fabs(d.z) + 0.05f;
    const float smax = g.coin() ? HUGE_VALF : g.f(0.2, 3);
    const Ray<float> seg{o, d, 0.f, smax};
    oracle::Answer a;
    RefPrim q;
    switch (i % 4) {
      case 0: { const Triangle<float> t{c + rv(g, -0.6, 0.6), c + rv(g, -0.6, 0.6), c + rv(g, -0.6, 0.6)}; a = oracle::triangle(seg, t); q = ref(t); break; }
      case 1: { const Sphere<float> s{c, g.f(0.05, 0.6)}; a = oracle::sphere(seg, s); q = ref(s); break; }
      case 2: { const vec3<float> l = c - rv(g, 0.05, 0.4); const Box<float> b{l, l + rv(g, 0.05, 0.8)}; a = oracle::box(seg, b); q = ref(b); break; }
      default: { const Patch<float> p{c + rv(g, -0.6, 0.6), c + rv(g, -0.6, 0.6), c + rv(g, -0.6, 0.6), c + rv(g, -0.6, 0.6)}; a = oracle::patch(seg, p); q = ref(p); break; }
    }
    const oracle::SegmentHit h = oracle::first_hit(from, D(d), double(smax), q, false);
    INFO("case " << i << " class " << oracle::class_name(a.cls) << " t64 " << a.t64);
    // A hit exactly at the origin is not a proper one; from inside a box the first proper hit is
    // its exit (the oracle's t is then the entry clamped to tmin = 0).
    // (The oracle clamps the exit to tmax: an exit at smax means "not within (0, smax]".)
    double t = a.t64;
    bool proper = a.hit() && t > 0;
    if (q.kind == K::box && a.hit() && a.t64 == 0) {
      t = a.t_exit64;
      proper = t > 0 && t < double(smax);
    }
    if (h.hit == Certain::unknown) {
      ++unknown;
      CHECK(a.cls == oracle::Class::boundary);  // only exact ties may stay undecided
      continue;
    }
    CHECK((h.hit == Certain::yes) == proper);
    if (h.hit == Certain::yes) {
      ++yes;
      // For a box seen from outside, the first hit is its entry; s encloses the exact t.
      CHECK(h.s_lo <= t);
      CHECK(t <= h.s_hi);
    } else {
      ++no;
    }
  }
  CHECK(yes > 800);
  CHECK(no > 800);
  CHECK(unknown < 10);
}

TEST_CASE("first_hit: the primitive left — planar: nothing, a box inward: its exit, outward: nothing") {
  const Box<float> b{{-1, -1, -1}, {1, 1, 1}};
  const ExactHit from(Ray<double>{{0.25, 0.5, 5}, {0, 0, -1}, 0, HUGE_VAL}, ref(b), 4.0);
  REQUIRE(from.status() == ExactHit::Status::ok);
  // Inward and down-right: the exit through x = 1 at s = 0.75 / 0.5 = 1.5 (z = 1 - 1.5 * 0.25 = 0.625).
  const oracle::SegmentHit in = oracle::first_hit(from, {0.5, 0, -0.25}, HUGE_VAL, ref(b), true);
  REQUIRE(in.hit == Certain::yes);
  CHECK(in.s_lo <= 1.5);
  CHECK(1.5 <= in.s_hi);
  CHECK(oracle::first_hit(from, {0.5, 0, 0.25}, HUGE_VAL, ref(b), true).hit == Certain::no);
  // A triangle left in any direction: never met again.
  const Triangle<float> t{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  const ExactHit ft(Ray<double>{{0.1, 0.2, 3}, {0.01, 0.02, -1}, 0, HUGE_VAL}, ref(t), 3.0);
  REQUIRE(ft.status() == ExactHit::Status::ok);
  for (const glm::dvec3 d : {glm::dvec3(0.3, 0.1, 1), glm::dvec3(0.3, 0.1, -1), glm::dvec3(1, 0, 1e-30)})
    CHECK(oracle::first_hit(ft, d, HUGE_VAL, ref(t), true).hit == Certain::no);
}

TEST_CASE("first_hit: a ray into the sphere it leaves meets the far side (the chord), not the origin") {
  const Sphere<float> s{{0, 0, 0}, 1};
  // The parent ray from (0.3, 0.4, 5) straight down meets the sphere at z = sqrt(1 - 0.25).
  const ExactHit from(Ray<double>{{0.3, 0.4, 5}, {0, 0, -1}, 0, HUGE_VAL}, ref(s), 5 - std::sqrt(0.75));
  REQUIRE(from.status() == ExactHit::Status::ok);
  // Straight down through the sphere: the chord is 2 sqrt(0.75).
  const oracle::SegmentHit h = oracle::first_hit(from, {0, 0, -1}, HUGE_VAL, ref(s), true);
  REQUIRE(h.hit == Certain::yes);
  const double chord = 2 * std::sqrt(0.75);
  CHECK(h.s_lo <= chord * (1 + 1e-14));
  CHECK(chord * (1 - 1e-14) <= h.s_hi);
  CHECK(h.s_hi - h.s_lo < 1e-12);
  // Outward: nothing (the other root is behind).
  CHECK(oracle::first_hit(from, {0, 0, 1}, HUGE_VAL, ref(s), true).hit == Certain::no);
  // Not the parent's sphere but the same shape: its root at s = 0 is exactly 0, not proper, and
  // undecidable by intervals; a curved primitive is never taken to rational arithmetic.
  CHECK(oracle::first_hit(from, {0, 0, 1}, HUGE_VAL, ref(s), false).hit == Certain::unknown);
}

TEST_CASE("first_hit: a point exactly on a neighbour's edge is decided exactly (no hit)") {
  // The Cornell box's wall-ceiling corner: an eye ray of a symmetric camera meets the wall x = 0
  // exactly on its top edge z = 1, which is also an edge of a ceiling triangle (z = 1).
  const Triangle<float> wall{{0, 0, 0}, {0, 1, 1}, {0, 0, 1}}, other{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}};
  const Triangle<float> ceil{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const Ray<float> parent{{0.5f, 0.25f, 0.5f}, {-0.5f, 0.f, 0.5f}, 0.f, HUGE_VALF};  // meets (0, 0.25, 1)
  const ExactHit from(D(parent), ref(wall), 1.0);
  REQUIRE(from.status() == ExactHit::Status::ok);
  // The wall's other triangle does not reach the point: decided at once.
  CHECK(oracle::first_hit(from, {0.5, 0.3, -0.01}, 10.0, ref(other), false).hit == Certain::no);
  // The ceiling triangle has the point on its edge x = 0; the segment leaves its plane at s = 0,
  // so it is not met: no interval around an inexact point can say so, exact arithmetic can.
  for (const glm::dvec3 d : {glm::dvec3(0.5, 0.3, -0.01), glm::dvec3(0.5, 0.3, 0.01)}) {
    const oracle::SegmentHit h = oracle::first_hit(from, d, 10.0, ref(ceil), false);
    CHECK(h.hit == Certain::no);
    CHECK(h.level >= 1);  // double intervals cannot tell; MPFI (exact here) or rationals can
  }
  // Along the ceiling's plane (d.z = 0) into the triangle: the segment lies in its plane, a
  // degenerate contact, not a crossing.
  CHECK(oracle::first_hit(from, {0.5, 0.3, 0}, 10.0, ref(ceil), false).hit != Certain::yes);
}

TEST_CASE("first_hit: a moving primitive is met where vel * time puts it") {
  const Box<float> b{{-1, -1, -1}, {1, 1, 1}};
  const ExactHit from(Ray<double>{{0, 0, 5}, {0, 0, -1}, 0, HUGE_VAL}, ref(b), 4.0);
  Sphere<float> s{{2, 0, 2}, 0.5f};
  RefPrim moving = ref(s);
  moving.vel = {1, 0, 0};
  moving.time = 0.5;  // at (2.5, 0, 2)
  const Sphere<float> there{{2.5f, 0, 2}, 0.5f};
  for (const glm::dvec3 d : {glm::dvec3(2.5, 0, 1), glm::dvec3(2.0, 0, 1), glm::dvec3(3.0, 0, 1), glm::dvec3(1, 0, 1)}) {
    const oracle::SegmentHit h = oracle::first_hit(from, d, HUGE_VAL, moving, false);
    const oracle::SegmentHit e = oracle::first_hit(from, d, HUGE_VAL, ref(there), false);
    CHECK(h.hit == e.hit);
    if (h.hit == Certain::yes) { CHECK(h.s_lo <= e.s_hi); CHECK(e.s_lo <= h.s_hi); }
  }
  CHECK(oracle::first_hit(from, {2.5, 0, 1}, HUGE_VAL, moving, false).hit == Certain::yes);
  CHECK(oracle::first_hit(from, {1, 0, 1}, HUGE_VAL, moving, false).hit == Certain::no);
}
