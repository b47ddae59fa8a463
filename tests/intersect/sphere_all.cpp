// Every registered sphere method, both precisions: the registry rows, the textbook cases, NaN/Inf
// in every input position, and float-vs-double agreement on seeded random cases within a stated
// first-order error bound.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <string>
#include <type_traits>

#include "isect/fp.hpp"
#include "isect/registry.hpp"
#include "isect/sphere_algebraic.hpp"
#include "isect/sphere_geometric.hpp"
#include "isect/sphere_stable.hpp"
#include "intersect/test_rng.hpp"

using namespace isect;

namespace {

template <class T> SphereFn<T> pick(const SphereMethod& m) {
  if constexpr (std::is_same_v<T, float>) return m.f32; else return m.f64;
}

template <class T> Ray<T> ray(vec3<T> o, vec3<T> d, T tmin = 0, T tmax = std::numeric_limits<T>::max()) {
  return {o, d, tmin, tmax};
}

template <class T> const Sphere<T> kS{{0, 0, 5}, 1};  // unit sphere on the z axis, 4 <= z_hit <= 6

using Rng = isect::test::SplitMix;

}  // namespace

TEST_CASE("sphere registry: names and order are geometric, algebraic, stable, stable_accurate", "[sphere][registry]") {
  const auto list = sphere_methods();
  REQUIRE(list.size() == 4);
  CHECK(std::string(list[0].info.name) == "geometric");
  CHECK(std::string(list[1].info.name) == "algebraic");
  CHECK(std::string(list[2].info.name) == "stable");
  CHECK(std::string(list[3].info.name) == "stable_accurate");
  CHECK(method_count(Primitive::sphere) == 4);
  for (const auto& m : list) {
    CHECK(m.info.primitive == Primitive::sphere);
    CHECK(m.f32 != nullptr);
    CHECK(m.f64 != nullptr);
    CHECK(std::string(m.info.description).size() > 10);
    CHECK((m.info.contract & kNoNaN) != 0);
    CHECK((m.info.contract & kConservative) == 0);
    CHECK(((m.info.contract & kCertifiedT) != 0) == (std::string(m.info.name) == "stable_accurate"));
  }
  CHECK(list[0].f32 == &sphere::geometric<float>);
  CHECK(list[1].f64 == &sphere::algebraic<double>);
  CHECK(list[2].f32 == &sphere::stable<float>);
}

TEMPLATE_TEST_CASE("sphere (all methods): textbook hits, misses, clipping and the tangent", "[sphere]", float, double) {
  using T = TestType;
  for (const auto& m : sphere_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    // Straight hit: every intermediate is exact, so t is.
    auto h = f(ray<T>({0, 0, 0}, {0, 0, 1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(4));
    // Non-unit direction: t in units of d.
    h = f(ray<T>({0, 0, 0}, {0, 0, 2}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(2));
    // Miss: parallel to the axis, 2 away.
    CHECK_FALSE(f(ray<T>({2, 0, 0}, {0, 0, 1}), kS<T>).hit);
    // Behind the origin: a miss from tmin = 0, the first root (-6) from tmin = -10.
    CHECK_FALSE(f(ray<T>({0, 0, 0}, {0, 0, 1}), Sphere<T>{{0, 0, -5}, 1}).hit);
    h = f(ray<T>({0, 0, 0}, {0, 0, 1}, -10), Sphere<T>{{0, 0, -5}, 1});
    REQUIRE(h.hit);
    CHECK(h.t == T(-6));
    // tmax clipping: before the entry -> miss; at the entry -> hit (closed range).
    CHECK_FALSE(f(ray<T>({0, 0, 0}, {0, 0, 1}, 0, 3.5), kS<T>).hit);
    h = f(ray<T>({0, 0, 0}, {0, 0, 1}, 0, 4), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(4));
    // tmin clipping: past the entry -> the exit root; past the exit -> miss.
    h = f(ray<T>({0, 0, 0}, {0, 0, 1}, 4.5), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(6));
    CHECK_FALSE(f(ray<T>({0, 0, 0}, {0, 0, 1}, 6.5), kS<T>).hit);
    // tmax = +inf is an unbounded ray.
    h = f(ray<T>({0, 0, 0}, {0, 0, 1}, 0, std::numeric_limits<T>::infinity()), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(4));
    // Tangent: disc == 0 exactly, the double root is a hit.
    h = f(ray<T>({1, 0, 0}, {0, 0, 1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(5));
    CHECK_FALSE(f(ray<T>({1, 0, 0}, {0, 0, 1}, 0, 4.5), kS<T>).hit);
  }
}

TEMPLATE_TEST_CASE("sphere (all methods): origin inside, on the surface, and the early-reject cases", "[sphere]",
                   float, double) {
  using T = TestType;
  for (const auto& m : sphere_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    // Origin at the centre: the exit root.
    auto h = f(ray<T>({0, 0, 5}, {0, 0, 1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(1));
    // Origin inside, moving away from the centre (b < 0 in the seed's terms): hit on exit.
    h = f(ray<T>({0, 0, 5.5}, {0, 0, 1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(0.5));
    // Origin inside moving towards the centre: exit on the far side.
    h = f(ray<T>({0, 0, 5.5}, {0, 0, -1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(1.5));
    // Origin outside moving away (the seed's early reject): miss.
    CHECK_FALSE(f(ray<T>({0, 0, 7}, {0, 0, 1}), kS<T>).hit);
    CHECK_FALSE(f(ray<T>({0, 0, 7}, {0.25, 0.5, 0}), kS<T>).hit);  // b == 0: centre abeam
    // Origin exactly on the surface moving in: t == 0 (the self-hit tmin > 0 avoids), then 2.
    h = f(ray<T>({0, 0, 4}, {0, 0, 1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(0));
    h = f(ray<T>({0, 0, 4}, {0, 0, 1}, T(1e-3)), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(2));
    // On the surface moving out: touched at t == 0 only.
    h = f(ray<T>({0, 0, 4}, {0, 0, -1}), kS<T>);
    REQUIRE(h.hit);
    CHECK(h.t == T(0));
    CHECK_FALSE(f(ray<T>({0, 0, 4}, {0, 0, -1}, T(1e-3)), kS<T>).hit);
    // A zero t is +0 (stable's c / q would be 0 / negative = -0 here), also from tmin = -0.
    for (T tmin : {T(0), -T(0)})
      for (T dz : {T(1), T(-1)}) {
        h = f(ray<T>({0, 0, 4}, {0, 0, dz}, tmin), kS<T>);
        REQUIRE(h.hit);
        CHECK(h.t == T(0));
        CHECK_FALSE(std::signbit(h.t));
      }
  }
}

TEMPLATE_TEST_CASE("sphere (all methods): invalid input and degenerate spheres are defined misses", "[sphere]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Ray<T> good = ray<T>({0.125, -0.25, 0}, {0, 0, 1});
  for (const auto& m : sphere_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    REQUIRE(f(good, kS<T>).hit);
    for (T bad : {nan, inf, -inf}) {
      INFO("bad value " << bad);
      for (int i = 0; i < 3; ++i) {
        INFO("component " << i);
        Ray<T> r = good;
        r.o[i] = bad;
        CHECK_FALSE(f(r, kS<T>).hit);
        r = good;
        r.d[i] = bad;
        CHECK_FALSE(f(r, kS<T>).hit);
        Sphere<T> s = kS<T>;
        s.c[i] = bad;
        CHECK_FALSE(f(good, s).hit);
      }
      Sphere<T> s = kS<T>;
      s.r = bad;
      CHECK_FALSE(f(good, s).hit);
      Ray<T> r = good;
      r.tmin = bad;
      CHECK_FALSE(f(r, kS<T>).hit);
    }
    Ray<T> r = good;
    r.tmax = nan;
    CHECK_FALSE(f(r, kS<T>).hit);
    r.tmax = -inf;
    CHECK_FALSE(f(r, kS<T>).hit);
    r = good;
    r.tmin = 5;
    r.tmax = 4;
    CHECK_FALSE(f(r, kS<T>).hit);
    CHECK_FALSE(f(ray<T>({0, 0, 0}, {0, 0, 0}), kS<T>).hit);
    CHECK_FALSE(f(ray<T>({0, 0, 0}, {-T(0), T(0), -T(0)}), kS<T>).hit);
    // r = 0 (a point, even one exactly on the ray), r < 0, r = -0: miss.
    CHECK_FALSE(f(good, Sphere<T>{{0.125, -0.25, 5}, 0}).hit);
    CHECK_FALSE(f(good, Sphere<T>{{0.125, -0.25, 5}, -T(0)}).hit);
    CHECK_FALSE(f(good, Sphere<T>{{0, 0, 5}, -1}).hit);
    // Every miss has hit == false and t == 0.
    const auto mh = f(ray<T>({2, 0, 0}, {0, 0, 1}), kS<T>);
    CHECK_FALSE(mh.hit);
    CHECK(mh.t == T(0));
  }
}

namespace {
// First-order error bound of the computed root (docs/bounds/sphere.md, "a bound for all three"),
// in the half-b form t = (-beta ± s) / a, evaluated from long double reference values and the unit
// roundoff of the precision under test. Valid when the disc error is below disc / 2.
struct Ref {
  bool hit = false;
  long double t = 0, tol32 = 0, tol64 = 0;
  bool decided = false;  // far enough from a grazing ray, a range end and the surface
};
Ref reference(const Ray<float>& r, const Sphere<float>& s) {
  using L = long double;
  Ref out;
  const L fx = L(r.o.x) - s.c.x, fy = L(r.o.y) - s.c.y, fz = L(r.o.z) - s.c.z;
  const L a = L(r.d.x) * r.d.x + L(r.d.y) * r.d.y + L(r.d.z) * r.d.z;
  const L beta = fx * r.d.x + fy * r.d.y + fz * r.d.z;
  const L ff = fx * fx + fy * fy + fz * fz, rr = L(s.r) * s.r;
  const L disc = beta * beta - a * (ff - rr);
  const L fn = std::sqrt(ff), dn = std::sqrt(a);
  auto bound = [&](L u, L sq, L* tol, L* ddisc) {
    auto g = [u](int n) { return n * u / (1 - n * u); };
    *ddisc = g(12) * a * (2 * ff + rr);
    *tol = 2 * (g(4) * fn * dn + *ddisc / std::max(sq, std::sqrt(*ddisc)) + g(5) * (std::fabs(beta) + sq)) / a;
  };
  const L sq = disc > 0 ? std::sqrt(disc) : 0;
  L ddisc32, ddisc64;
  bound(L(unit_roundoff<float>()), sq, &out.tol32, &ddisc32);
  bound(L(unit_roundoff<double>()), sq, &out.tol64, &ddisc64);
  const bool clear_disc = std::fabs(disc) > 4 * ddisc32;
  const bool clear_surface = std::fabs(ff - rr) > 1e-3L * rr;
  bool clear_range = true;
  out.hit = false;
  if (disc > 0) {
    const L t0 = (-beta - sq) / a, t1 = (-beta + sq) / a;
    for (L t : {t0, t1})
      if (std::fabs(t - r.tmin) <= 4 * out.tol32 || std::fabs(t - r.tmax) <= 4 * out.tol32) clear_range = false;
    if (t0 >= r.tmin && t0 <= r.tmax) {
      out.hit = true;
      out.t = t0;
    } else if (t1 >= r.tmin && t1 <= r.tmax) {
      out.hit = true;
      out.t = t1;
    }
  }
  out.decided = clear_disc && clear_surface && clear_range;
  return out;
}
}  // namespace

TEST_CASE("sphere (all methods): float and double agree away from boundaries, t within the first-order bound",
          "[sphere][property]") {
  Rng g{0x5b0e5eed};
  int decided = 0, hits = 0;
  for (int n = 0; n < 50000; ++n) {
    Sphere<float> s{{g.f(-4, 4), g.f(-4, 4), g.f(-4, 4)}, g.f(0.25, 2)};
    Ray<float> r;
    for (int i = 0; i < 3; ++i) r.o[i] = g.f(-8, 8);
    // Aim at a point within 2r of the centre, so about half hit; length of d in [0.25, 4].
    const float len = g.f(0.25, 4);
    vec3<float> d;
    for (int i = 0; i < 3; ++i) d[i] = s.c[i] + g.f(-2 * s.r, 2 * s.r) - r.o[i];
    const float dn = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (!(dn > 0)) continue;
    r.d = d * (len / dn);
    r.tmin = (g.next() % 4 == 0) ? g.f(0, 2) : 0.0f;
    r.tmax = (g.next() % 4 == 0) ? g.f(0, 8) : std::numeric_limits<float>::max();
    const Ref ref = reference(r, s);
    if (!ref.decided) continue;
    ++decided;
    hits += ref.hit;
    const Ray<double> rd{vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
    const Sphere<double> sd{vec3<double>(s.c), double(s.r)};
    for (const auto& m : sphere_methods()) {
      const auto h32 = m.f32(r, s);
      const auto h64 = m.f64(rd, sd);
      INFO("method " << m.info.name << " case " << n << std::hexfloat << " o " << r.o.x << ' ' << r.o.y << ' '
                      << r.o.z << " d " << r.d.x << ' ' << r.d.y << ' ' << r.d.z << " t " << r.tmin << ' ' << r.tmax
                      << " c " << s.c.x << ' ' << s.c.y << ' ' << s.c.z << " r " << s.r << std::defaultfloat << std::setprecision(17)
                      << " ref.t " << double(ref.t) << " t32 " << h32.t << " t64 " << h64.t << " tol32 "
                      << double(ref.tol32));
      REQUIRE(h32.hit == ref.hit);
      REQUIRE(h64.hit == ref.hit);
      if (!ref.hit) continue;
      REQUIRE(std::fabs((long double)h32.t - ref.t) <= ref.tol32);
      REQUIRE(std::fabs((long double)h64.t - ref.t) <= ref.tol64);
      REQUIRE(std::fabs(double(h32.t) - h64.t) <= double(ref.tol32 + ref.tol64));
      REQUIRE(h32.t >= r.tmin);
      REQUIRE(h32.t <= r.tmax);
    }
  }
  CHECK(decided > 30000);
  CHECK(hits > decided / 5);
  CHECK(hits < decided - decided / 5);
}

TEST_CASE("sphere (all methods): scaling d by a power of two scales t exactly", "[sphere][property]") {
  // Every step of every method is homogeneous in d with power-of-two factors (a by 4, b by 2, disc
  // by 4, sqrt by 2, ...), so barring over/underflow t(2d) == t(d) / 2 bit for bit.
  Rng g{0x2d2d2d};
  int hits = 0;
  for (int n = 0; n < 5000; ++n) {
    const Sphere<float> s{{g.f(-4, 4), g.f(-4, 4), g.f(-4, 4)}, g.f(0.25, 2)};
    const vec3<float> o{g.f(-8, 8), g.f(-8, 8), g.f(-8, 8)};  // braces: left-to-right
    vec3<float> d;
    for (int i = 0; i < 3; ++i) d[i] = s.c[i] + g.f(-2 * s.r, 2 * s.r) - o[i];
    for (const auto& m : sphere_methods()) {
      const auto h1 = m.f32(Ray<float>{o, d, 0, 1e30f}, s);
      const auto h2 = m.f32(Ray<float>{o, d * 2.0f, 0, 1e30f}, s);
      INFO("method " << m.info.name << " case " << n);
      REQUIRE(h1.hit == h2.hit);
      if (h1.hit) REQUIRE(h2.t == h1.t / 2);
      hits += h1.hit;
    }
  }
  CHECK(hits > 3000);
}
