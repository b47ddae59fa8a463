// Every registered box method, both precisions: the registry rows, the textbook cases, NaN/Inf in
// every input position, and float-vs-double agreement on seeded random cases.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "isect/box_slab.hpp"
#include "isect/box_slab_naive.hpp"
#include "isect/box_slab_robust.hpp"
#include "isect/box_slab_rcp.hpp"
#include "isect/box_slab_robust_accurate.hpp"
#include "isect/fp.hpp"
#include "isect/registry.hpp"
#include "intersect/test_rng.hpp"

using namespace isect;

namespace {

template <class T> BoxFn<T> pick(const BoxMethod& m) {
  if constexpr (std::is_same_v<T, float>) return m.f32; else return m.f64;
}

template <class T> Ray<T> ray(vec3<T> o, vec3<T> d, T tmin = 0, T tmax = std::numeric_limits<T>::max()) {
  return {o, d, tmin, tmax};
}

template <class T> const Box<T> kUnit{{0, 0, 0}, {1, 1, 1}};

// The conservative ones (slab_robust, its accurate rung and the BVH node tests slab_robust_rcp*):
// the exit is widened, never lowered.
bool robust(const BoxMethod& m) {
  const std::string n = m.info.name;
  return n == "slab_robust" || n == "slab_robust_accurate" || n.rfind("slab_robust_rcp", 0) == 0;
}
// The node tests report the conservative entry (lowered by their widening, a few ULPs at most);
// the others the entry itself.
bool lowered(const BoxMethod& m) { return std::string(m.info.name).rfind("slab_robust_rcp", 0) == 0; }
template <class T> bool entry_is(const BoxMethod& m, T t, T want) {
  if (!lowered(m)) return t == want;
  return t <= want && std::fabs(double(t) - double(want)) <= 16 * double(unit_roundoff<T>()) * std::fabs(double(want));
}

using Rng = isect::test::SplitMix;

}  // namespace

TEST_CASE("box registry: names and order are slab_naive, slab, slab_robust, slab_robust_accurate, the node tests",
          "[box][registry]") {
  const auto list = box_methods();
  REQUIRE(list.size() == 7);
  const char* names[] = {"slab_naive", "slab", "slab_robust", "slab_robust_accurate", "slab_robust_rcp",
                         "slab_robust_rcp_folded", "slab_robust_rcp_narrow"};
  for (std::size_t i = 0; i < 7; ++i) CHECK(std::string(list[i].info.name) == names[i]);
  CHECK(method_count(Primitive::box) == 7);
  for (const auto& m : list) {
    CHECK(m.info.primitive == Primitive::box);
    CHECK(m.f32 != nullptr);
    CHECK(m.f64 != nullptr);
    CHECK(std::string(m.info.description).size() > 10);
    CHECK((m.info.contract & kNoNaN) != 0);
    CHECK(((m.info.contract & kConservative) != 0) == robust(m));
    CHECK(((m.info.contract & kCertifiedT) != 0) == (std::string(m.info.name) == "slab_robust_accurate"));
  }
  CHECK(list[3].f32 == &box::slab_robust_accurate<float>);
  CHECK(list[3].f64 == &box::slab_robust_accurate<double>);
  CHECK(list.find("slab_robust") == &list[2]);
  CHECK(list[2].f32 == &box::slab_robust<float>);
  CHECK(list[0].f64 == &box::slab_naive<double>);
  CHECK(list[4].f32 == &box::slab_robust_rcp<float>);
  CHECK(list[6].f64 == &box::slab_robust_rcp_narrow<double>);
}

TEMPLATE_TEST_CASE("box (all methods): textbook hits, misses and clipping", "[box]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  for (const auto& m : box_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    const bool rb = robust(m);
    // Straight hit along z: entry and exit are exact (the robust exit is widened, never lowered).
    auto h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(2)));
    if (rb) {
      CHECK(h.t_exit >= T(3));
      // slab_robust: widened by 1.5 u of the wide type, at most one ULP of T above the exit;
      // slab_robust_accurate: the exit rounded upwards to T, at most two ULPs (its contract); the
      // node tests (the narrow form widens in T): within 3 gamma(3).
      const std::string name = m.info.name;
      const T cap = name == "slab_robust"            ? next_up(T(3))
                    : name == "slab_robust_accurate" ? next_up(next_up(T(3)))
                                                     : T(3) * (1 + 3 * gamma<T>(3));
      CHECK(h.t_exit <= cap);
    } else {
      CHECK(h.t_exit == T(3));
    }
    // Non-unit direction: t in units of d.
    h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 4}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0.5)));
    // Oblique hit through the face z = 0 at (0.5, 0.5): t exact.
    h = f(ray<T>({-0.5, 0.25, -1}, {1, 0.25, 1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(1)));
    // Misses: parallel outside the x slab, and an oblique ray passing above the box.
    CHECK_FALSE(f(ray<T>({2, 0.5, -2}, {0, 0, 1}), kUnit<T>).hit);
    CHECK_FALSE(f(ray<T>({0.5, 3, -2}, {0, 0.125, 1}), kUnit<T>).hit);
    // Behind the origin: a miss from tmin = 0, a hit at the (negative) entry with tmin = -10.
    CHECK_FALSE(f(ray<T>({0.5, 0.5, 5}, {0, 0, 1}), kUnit<T>).hit);
    h = f(ray<T>({0.5, 0.5, 5}, {0, 0, 1}, -10), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(-5)));
    // tmax clipping: before the entry -> miss; inside -> t_exit == tmax.
    CHECK_FALSE(f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}, 0, 1.5), kUnit<T>).hit);
    h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}, 0, 2.5), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(2)));
    CHECK(h.t_exit == T(2.5));
    // tmin clipping: t == tmin inside, a miss beyond the exit.
    h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}, 2.5), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(2.5)));
    CHECK_FALSE(f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}, 3.5), kUnit<T>).hit);
    // tmax = +inf is an unbounded ray.
    h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}, 0, inf), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(2)));
    CHECK(std::isfinite(h.t_exit));
  }
}

TEMPLATE_TEST_CASE("box (all methods): origin inside, on a face, and parallel rays", "[box]", float, double) {
  using T = TestType;
  for (const auto& m : box_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    // Origin inside: t == tmin.
    auto h = f(ray<T>({0.5, 0.5, 0.5}, {0, 0, 1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0)));
    CHECK(h.t_exit >= T(0.5));
    h = f(ray<T>({0.5, 0.5, 0.5}, {0.25, -1, 0.5}, T(0.125)), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0.125)));
    // Origin exactly on the face z = 0, moving in and moving out (the closed box is touched at t=0).
    h = f(ray<T>({0.5, 0.5, 0}, {0, 0, 1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0)));
    h = f(ray<T>({0.5, 0.5, 0}, {0, 0, -1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0)));
    CHECK(h.t_exit >= T(0));
    // Origin on the face z = 0 moving out with an oblique direction: still touched at t = 0 only.
    h = f(ray<T>({0.5, 0.5, 0}, {0.25, 0.5, -1}), kUnit<T>);
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(0)));
    // Parallel rays with ±0 components, origin strictly inside / outside the parallel slabs.
    for (T zx : {T(0), -T(0)})
      for (T zy : {T(0), -T(0)}) {
        h = f(ray<T>({0.5, 0.75, -1}, {zx, zy, 1}), kUnit<T>);
        REQUIRE(h.hit);
        CHECK(entry_is(m, h.t, T(1)));
        h = f(ray<T>({0.5, 0.75, 3}, {zx, zy, -2}), kUnit<T>);
        REQUIRE(h.hit);
        CHECK(entry_is(m, h.t, T(1)));
        CHECK_FALSE(f(ray<T>({1.5, 0.75, -1}, {zx, zy, 1}), kUnit<T>).hit);
        CHECK_FALSE(f(ray<T>({0.5, -0.25, -1}, {zx, zy, 1}), kUnit<T>).hit);
      }
  }
}

TEMPLATE_TEST_CASE("box (all methods): invalid input and degenerate boxes are defined misses", "[box]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Ray<T> good = ray<T>({0.5, 0.5, -2}, {0.0625, 0.125, 1});
  for (const auto& m : box_methods()) {
    INFO("method " << m.info.name);
    const auto f = pick<T>(m);
    REQUIRE(f(good, kUnit<T>).hit);
    for (T bad : {nan, inf, -inf}) {
      INFO("bad value " << bad);
      for (int i = 0; i < 3; ++i) {
        INFO("component " << i);
        Ray<T> r = good;
        r.o[i] = bad;
        CHECK_FALSE(f(r, kUnit<T>).hit);
        r = good;
        r.d[i] = bad;
        CHECK_FALSE(f(r, kUnit<T>).hit);
        Box<T> b = kUnit<T>;
        b.lo[i] = bad;
        CHECK_FALSE(f(good, b).hit);
        b = kUnit<T>;
        b.hi[i] = bad;
        CHECK_FALSE(f(good, b).hit);
      }
      Ray<T> r = good;
      r.tmin = bad;
      CHECK_FALSE(f(r, kUnit<T>).hit);
    }
    Ray<T> r = good;
    r.tmax = nan;
    CHECK_FALSE(f(r, kUnit<T>).hit);
    r.tmax = -inf;
    CHECK_FALSE(f(r, kUnit<T>).hit);
    r = good;
    r.tmin = 3;
    r.tmax = 2;  // tmin > tmax
    CHECK_FALSE(f(r, kUnit<T>).hit);
    // Zero direction, either sign of zero.
    CHECK_FALSE(f(ray<T>({0.5, 0.5, 0.5}, {0, 0, 0}), kUnit<T>).hit);
    CHECK_FALSE(f(ray<T>({0.5, 0.5, 0.5}, {-T(0), T(0), -T(0)}), kUnit<T>).hit);
    // lo > hi on one axis: a miss even for a ray that would hit the other two slabs.
    CHECK_FALSE(f(good, Box<T>{{0, 0, 1}, {1, 1, 0}}).hit);
    CHECK_FALSE(f(good, Box<T>{{0.5, 0, 0}, {0.25, 1, 1}}).hit);
    // A flat box (zero extent in z) is a closed square: hit at the plane.
    auto h = f(ray<T>({0.5, 0.5, -2}, {0, 0, 1}), Box<T>{{0, 0, 0.5}, {1, 1, 0.5}});
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(2.5)));
    CHECK(h.t_exit >= T(2.5));
    // A degenerate point box hit exactly.
    h = f(ray<T>({-1, -1, -1}, {1, 1, 1}), Box<T>{{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}});
    REQUIRE(h.hit);
    CHECK(entry_is(m, h.t, T(1.5)));
    // A zero t is +0, also for tmin = -0 and for an exit at -0 (origin on a face, moving out).
    h = f(ray<T>({0.5, 0.5, 0.5}, {0, 0, 1}, -T(0)), kUnit<T>);
    REQUIRE(h.hit);
    CHECK_FALSE(std::signbit(h.t));
    h = f(ray<T>({0.5, 0.5, 0}, {0.25, 0.5, -1}, -T(0), 0), kUnit<T>);
    REQUIRE(h.hit);
    CHECK_FALSE(std::signbit(h.t));
    CHECK_FALSE(std::signbit(h.t_exit));
    // Every miss has hit == false and t == t_exit == 0.
    const auto mh = f(ray<T>({2, 0.5, -2}, {0, 0, 1}), kUnit<T>);
    CHECK_FALSE(mh.hit);
    CHECK(mh.t == T(0));
    CHECK(mh.t_exit == T(0));
  }
}

namespace {
// Reference slab interval in long double (64-bit significand on x86-64: all products and
// quotients of these float inputs carry ~1e-19 relative error), before [tmin, tmax].
struct RefInterval { long double tn, tf; bool empty_parallel; };
RefInterval reference(const Ray<float>& r, const Box<float>& b) {
  RefInterval ri{-INFINITY, INFINITY, false};
  for (int i = 0; i < 3; ++i) {
    if (r.d[i] == 0.0f) {
      if (r.o[i] < b.lo[i] || r.o[i] > b.hi[i]) ri.empty_parallel = true;
      continue;
    }
    long double t0 = ((long double)b.lo[i] - r.o[i]) / r.d[i];
    long double t1 = ((long double)b.hi[i] - r.o[i]) / r.d[i];
    if (r.d[i] < 0) std::swap(t0, t1);
    ri.tn = std::max(ri.tn, t0);
    ri.tf = std::min(ri.tf, t1);
  }
  return ri;
}
}  // namespace

TEST_CASE("box (all methods): float and double agree away from boundaries, t within 2 gamma(3)", "[box][property]") {
  Rng rng{20261213};
  int decided = 0, hits = 0;
  for (int n = 0; n < 50000; ++n) {
    Box<float> b;
    for (int i = 0; i < 3; ++i) {
      float x = rng.f(-4, 4), y = rng.f(-4, 4);
      b.lo[i] = std::min(x, y);
      b.hi[i] = std::max(x, y);
    }
    Ray<float> r;
    for (int i = 0; i < 3; ++i) {
      r.o[i] = rng.f(-8, 8);
      // Aim roughly at the box so that about half the cases hit; some components exactly ±0.
      const float target = rng.f(b.lo[i] - 1.0, b.hi[i] + 1.0);
      r.d[i] = (rng.next() % 16 == 0) ? ((rng.next() & 1) ? 0.0f : -0.0f) : target - r.o[i];
    }
    if (r.d.x == 0 && r.d.y == 0 && r.d.z == 0) continue;
    r.tmin = 0;
    r.tmax = (rng.next() % 4 == 0) ? rng.f(0, 2) : std::numeric_limits<float>::max();
    const RefInterval ri = reference(r, b);
    const long double enter = std::max<long double>(ri.tn, r.tmin);
    const long double exit = std::min<long double>(ri.tf, r.tmax);
    const long double scale = std::max({std::fabs(enter), std::fabs(exit), 1.0L});
    const bool exact_hit = !ri.empty_parallel && enter <= exit;
    // Away from boundaries: the clipped interval is long, or empty by a clear gap, and the
    // parallel-slab test is not decided by an origin on a plane.
    bool away = std::fabs(exit - enter) > 1e-3L * scale;
    for (int i = 0; i < 3; ++i)
      if (r.d[i] == 0 && (r.o[i] == b.lo[i] || r.o[i] == b.hi[i])) away = false;
    if (!away) continue;
    ++decided;
    hits += exact_hit;
    const Ray<double> rd{vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
    const Box<double> bd{vec3<double>(b.lo), vec3<double>(b.hi)};
    for (const auto& m : box_methods()) {
      const auto h32 = m.f32(r, b);
      const auto h64 = m.f64(rd, bd);
      INFO("method " << m.info.name << " case " << n);
      REQUIRE(h32.hit == exact_hit);
      REQUIRE(h64.hit == exact_hit);
      if (!exact_hit) continue;
      // |t32 - t64| <= 2 gamma_f(3) |t64|: float carries <= gamma(3) (naive), gamma(2) (slab) or one
      // rounding of a double value (robust); double is ~1e-16 off the exact entry. The node tests'
      // entry is lowered besides (the narrow form: by 2 u_f and three roundings), hence twice that.
      const double tol_t = (lowered(m) ? 4 : 2) * gamma<float>(3) * std::fabs(h64.t) + 1e-300;
      REQUIRE(std::fabs(double(h32.t) - h64.t) <= tol_t);
      // The exit likewise; slab_robust's is also widened, by 1.5 u of its wide type (about 1e-16
      // relative for float, far inside the tolerance); the node tests' is raised besides (the
      // narrow form: by 2 u_f and three roundings), hence twice that, as for the entry.
      const double tol_e = (lowered(m) ? 4 : 2) * gamma<float>(3) * std::fabs(h64.t_exit) + 1e-300;
      REQUIRE(std::fabs(double(h32.t_exit) - h64.t_exit) <= tol_e);
      REQUIRE(h32.t >= r.tmin);
      REQUIRE(h32.t_exit <= r.tmax);
      REQUIRE(h32.t <= h32.t_exit);
    }
  }
  // The generator must actually exercise both outcomes.
  CHECK(decided > 40000);
  CHECK(hits > decided / 5);
  CHECK(hits < decided - decided / 5);
}
