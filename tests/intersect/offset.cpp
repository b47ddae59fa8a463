// Ray-origin offsets: names, exact rtg6 steps, side selection, NaN safety, and self-intersection
// on seeded triangles (Möller–Trumbore) and spheres.
#include <catch2/catch.hpp>

#include <cfloat>
#include <iterator>

#include "isect/offset.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "patch_test_util.hpp"

using namespace isect;
using namespace isect::test;

TEST_CASE("offset_strategy: names round-trip and unknown names are rejected", "[offset]") {
  const char* names[] = {"none", "eps-ray", "eps-normal", "scaled-eps", "rtg6", "error-bound",
                         "skip-self", "skip-self+rtg6", "skip-self+error-bound"};
  int k = 0;
  for (OffsetStrategy s : kOffsetStrategies) {
    REQUIRE(k < 9);
    CHECK(std::string(offset_strategy_name(s)) == names[k++]);
    const auto back = parse_offset_strategy(offset_strategy_name(s));
    REQUIRE(back.has_value());
    CHECK(*back == s);
  }
  CHECK(k == 9);
  CHECK_FALSE(parse_offset_strategy("eps_ray").has_value());
  CHECK_FALSE(parse_offset_strategy("RTG6").has_value());
  CHECK_FALSE(parse_offset_strategy("").has_value());
}

TEST_CASE("secondary_ray: none, eps-ray and eps-normal with side selection", "[offset]") {
  const vec3<float> p(1, 2, 3), n(0, 0, 2);  // n not unit: normalized
  auto r = secondary_ray(OffsetStrategy::none, p, n, vec3<float>(0, 0, 1), 0.5f);
  CHECK(r.o == p);
  CHECK(r.tmin == 0.0f);
  CHECK(std::isinf(r.tmax));
  r = secondary_ray(OffsetStrategy::eps_ray, p, n, vec3<float>(0, 0, 1), 0.5f, 10.0f);
  CHECK(r.o == p);
  CHECK(r.tmin == 0.5f);
  CHECK(r.tmax == 10.0f);
  r = secondary_ray(OffsetStrategy::eps_normal, p, n, vec3<float>(1, 0, 1), 0.5f);
  CHECK(r.o == vec3<float>(1, 2, 3.5f));  // same side as the normal
  CHECK(r.tmin == 0.0f);
  r = secondary_ray(OffsetStrategy::eps_normal, p, n, vec3<float>(1, 0, -1), 0.5f);
  CHECK(r.o == vec3<float>(1, 2, 2.5f));  // transmission: the other side
  CHECK(r.d == vec3<float>(1, 0, -1));
  // eps beyond tmax: nothing in range, and every routine misses such a ray
  r = secondary_ray(OffsetStrategy::eps_ray, p, n, vec3<float>(0, 0, 1), 2.0f, 1.0f);
  CHECK_FALSE(valid_ray(r));
}

TEST_CASE("offset_point_rtg6: integer ULP steps away from 0, fixed steps near 0", "[offset]") {
  // float: |p| >= 1/32 moves by int(256 n) ULPs; -3 + 256 ulp(3) = -3 + 2^-14
  auto q = offset_point_rtg6(vec3<float>(1, 2, -3), vec3<float>(0, 0, 1));
  CHECK(q.x == 1.0f);
  CHECK(q.y == 2.0f);
  CHECK(q.z == -3.0f + 0x1p-14f);
  q = offset_point_rtg6(vec3<float>(1, 2, -3), vec3<float>(0, 0, -1));
  CHECK(q.z == -3.0f - 0x1p-14f);  // the magnitude grows by the same 256 ULPs
  q = offset_point_rtg6(vec3<float>(0.01f, -0.02f, 0), vec3<float>(0.6f, 0, 0.8f));
  CHECK(q.x == 0.01f + 0.6f / 65536.0f);
  CHECK(q.y == -0.02f);
  CHECK(q.z == 0.8f / 65536.0f);
  // double: the same ULP count, the fixed step 2^-45
  const auto qd = offset_point_rtg6(vec3<double>(1, 0.001, -1), vec3<double>(0, 1, -1));
  CHECK(qd.x == 1.0);
  CHECK(qd.y == 0.001 + 0x1p-45);
  CHECK(qd.z == -1.0 - 256 * 0x1p-52);
  // the finite range is never left
  const auto big = offset_point_rtg6(vec3<float>(FLT_MAX, -FLT_MAX, 1), vec3<float>(1, -1, 0));
  CHECK(big.x == FLT_MAX);
  CHECK(big.y == -FLT_MAX);
  CHECK(std::isfinite(big.x));
}

// rtg6's three constants at the edge where each matters: a hit point whose error puts it on the
// wrong side of the surface by just under the offset (95 %) must come out on the right side. Away
// from 0 the offset is int(int_scale n_c) ULPs of p_c; below |p_c| = origin it is float_scale n_c;
// and between origin / 2 and origin the fixed step is far larger than the ULP step would be (256
// ULPs of 1/40 is 2^-22 in float, 2^-50 in double; the fixed step 2^-16, 2^-45), so halving any of
// the three, in float or in double, leaves such points on the wrong side (scripts/mutants.list).
namespace {
// The paper's constants as the contract states them (offset.hpp), not read from the header: the
// errors are sized by what the offset must cover.
template <class T> struct Rtg6Paper;
template <> struct Rtg6Paper<float> {
  static constexpr double int_scale = 256, float_scale = 0x1p-16, origin = 1.0 / 32;
};
template <> struct Rtg6Paper<double> {
  static constexpr double int_scale = 256, float_scale = 0x1p-45, origin = 1.0 / 32;
};
}  // namespace
TEMPLATE_TEST_CASE("offset_point_rtg6: errors just under the offset are corrected, in each of its regimes",
                   "[offset]", float, double) {
  using T = TestType;
  using K = Rtg6Paper<T>;
  Rng rng(8086);
  int cases[3] = {0, 0, 0};
  for (int k = 0; k < 3000; ++k) {
    const int regime = k % 3;  // 0: ULP steps (|p| >= origin), 1: fixed steps (|p| < origin / 2), 2: between
    glm::dvec3 w;
    do w = glm::dvec3(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1));
    while (glm::length(w) < 0.2 || glm::length(w) > 1);
    const vec3<T> n(glm::normalize(w));
    vec3<T> x, p;  // the exact surface point and the computed one, off by 95 % of the offset
    for (int c = 0; c < 3; ++c) {
      const double sign = rng.uni(-1, 1) < 0 ? -1 : 1;
      const double mag = regime == 0 ? std::pow(2.0, rng.uni(-5, 10)) : regime == 1 ? rng.uni(0, 1.0 / 64) : rng.uni(1.0 / 63, 1.0 / 33);
      x[c] = T(sign * mag);
      if (regime == 0) {
        const int steps = int(K::int_scale * n[c]);  // rtg6 moves x[c] by `steps` ULPs towards n
        p[c] = detail::step_ulps(x[c], -std::int64_t(std::trunc(0.95 * steps)));
      } else {
        p[c] = T(double(x[c]) - 0.95 * K::float_scale * double(n[c]));
      }
    }
    if (regime != 0) {  // the fixed regime holds only while every component stays below origin
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && std::fabs(p[c]) < K::origin && std::fabs(x[c]) < K::origin;
      if (!ok) continue;
    }
    const vec3<T> q = offset_point_rtg6(p, n);
    // The offset is per component: each must end on n's side of x (the error and the step are
    // both along n_c), so the point is on the right side of any surface through x with normal n.
    // Fixed steps far below an ULP of x are rounding noise in both p and q: not checked. (The
    // sign of a rounded difference or product is exact, so the checks are exact in double too.)
    double side = 0;
    for (int c = 0; c < 3; ++c) {
      if (regime == 0 && int(K::int_scale * n[c]) == 0) continue;  // no step: nothing to check
      const double ulp = double(next_up(std::fabs(x[c]))) - std::fabs(x[c]);
      if (regime != 0 && std::fabs(K::float_scale * n[c]) < 64 * ulp) continue;
      INFO("regime " << regime << " component " << c << std::hexfloat << " x " << x[c] << " p " << p[c] << " q "
                     << q[c] << " n " << n[c]);
      CHECK((double(q[c]) - double(x[c])) * double(n[c]) > 0);
      side += (double(q[c]) - double(x[c])) * double(n[c]);
    }
    CHECK(side > 0);
    ++cases[regime];
  }
  CHECK(cases[0] > 900);
  CHECK(cases[1] > 500);
  CHECK(cases[2] > 500);
}

TEST_CASE("secondary_ray: NaN/Inf inputs never produce a usable-looking ray", "[offset]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const vec3<float> p(1, 2, 3), n(0, 0, 1), d(0, 0, 1);
  for (OffsetStrategy s : kOffsetStrategies) {
    INFO(offset_strategy_name(s));
    CHECK_FALSE(valid_ray(secondary_ray(s, vec3<float>(nan, 2, 3), n, d, 1e-3f)));
    CHECK_FALSE(valid_ray(secondary_ray(s, vec3<float>(1, inf, 3), n, d, 1e-3f)));
    CHECK_FALSE(valid_ray(secondary_ray(s, p, n, vec3<float>(0, nan, 1), 1e-3f)));
    CHECK_FALSE(valid_ray(secondary_ray(s, p, n, vec3<float>(0, 0, 0), 1e-3f)));
    // a bad normal or eps cannot move the origin, but leaves a valid ray from p
    for (const vec3<float>& bad_n : {vec3<float>(nan, 0, 1), vec3<float>(0, 0, inf), vec3<float>(0, 0, 0)}) {
      const Ray<float> r = secondary_ray(s, p, bad_n, d, 1e-3f);
      CHECK(valid_ray(r));
      CHECK(all_finite(r.o));
      if (s != OffsetStrategy::eps_ray) CHECK(r.o == p);
    }
    const Ray<float> r = secondary_ray(s, p, n, d, nan);
    CHECK(valid_ray(r));
    CHECK(r.tmin == 0.0f);
  }
}

namespace {
struct Counts {
  int rehit = 0, wrong_side = 0, cases = 0;
};
}  // namespace

// The hit point is computed the two ways a tracer does: from the barycentrics, a + u e1 + v e2
// (rounding error relative to the vertex coordinates: what Wächter & Binder assume), and as
// o + t d (error relative to |o| + |t d|, which can exceed the 256-ULP offset of a small component).
TEST_CASE("secondary_ray: rtg6 never re-hits the triangle it leaves, none does, measurably", "[offset]") {
  Rng rng(606);
  Counts c[std::size(kOffsetStrategies)], otd;
  int otd_none_rehit = 0;
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, rng.uni(-1, 3));  // scenes from 0.1 to 1000 units
    const glm::dvec3 center(rng.uni(-1, 1) * scale, rng.uni(-1, 1) * scale, rng.uni(-1, 1) * scale);
    Triangle<float> tri;
    for (vec3<float>* v : {&tri.a, &tri.b, &tri.c})
      *v = vec3<float>(center + scale * glm::dvec3(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1)));
    // a primary ray at a random interior point
    const double b1 = rng.uni(0.05, 0.9), b2 = rng.uni(0.05, 0.95 - b1);
    const glm::dvec3 target = glm::dvec3(tri.a) + b1 * glm::dvec3(tri.b - tri.a) + b2 * glm::dvec3(tri.c - tri.a);
    const glm::dvec3 o = target + 3 * scale * glm::normalize(glm::dvec3(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1)));
    const Ray<float> primary{vec3<float>(o), vec3<float>(glm::normalize(target - o)), 0, FLT_MAX};
    const auto h = triangle::moller_trumbore(primary, tri);
    if (!h.hit) continue;
    const vec3<float> p = tri.a + h.u * (tri.b - tri.a) + h.v * (tri.c - tri.a);
    const vec3<float> p_otd = primary.o + h.t * primary.d;
    const vec3<float> n = glm::cross(tri.b - tri.a, tri.c - tri.a);
    const glm::dvec3 nd = glm::cross(glm::dvec3(tri.b) - glm::dvec3(tri.a), glm::dvec3(tri.c) - glm::dvec3(tri.a));
    // a new direction on either side (reflection or transmission), some of them grazing
    const double towards = glm::dot(glm::dvec3(primary.d), nd) < 0 ? 1 : -1;  // the side the ray came from
    glm::dvec3 w;
    do w = glm::dvec3(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1));
    while (glm::length(w) > 1 || glm::length(w) < 0.1);
    const double side = (k % 4 == 3 ? -towards : towards) * glm::length(nd);
    if (glm::dot(w, nd) * side < 0) w = -w;
    const vec3<float> dir(glm::normalize(w));
    // the origin's side of the plane, in double (the offsets are hundreds of float ULPs, far above
    // the double rounding of this test)
    auto wrong_side = [&](const vec3<float>& q) {
      return !(glm::dot(glm::dvec3(q) - glm::dvec3(tri.a), nd) * glm::dot(glm::dvec3(dir), nd) > 0);
    };
    for (OffsetStrategy s : kOffsetStrategies) {
      Counts& cs = c[int(s)];
      const Ray<float> r = secondary_ray(s, p, n, dir, float(1e-4 * scale));
      ++cs.cases;
      cs.rehit += triangle::moller_trumbore(r, tri).hit;
      cs.wrong_side += wrong_side(r.o);
    }
    const Ray<float> r = secondary_ray(OffsetStrategy::rtg6, p_otd, n, dir, 0.0f);
    ++otd.cases;
    otd.rehit += triangle::moller_trumbore(r, tri).hit;
    otd.wrong_side += wrong_side(r.o);
    otd_none_rehit += triangle::moller_trumbore(secondary_ray(OffsetStrategy::none, p_otd, n, dir, 0.0f), tri).hit;
  }
  const Counts &none = c[int(OffsetStrategy::none)], &eps_ray = c[int(OffsetStrategy::eps_ray)],
               &eps_normal = c[int(OffsetStrategy::eps_normal)], &rtg6 = c[int(OffsetStrategy::rtg6)];
  INFO("barycentric p: re-hits none " << none.rehit << ", eps-ray " << eps_ray.rehit << ", eps-normal "
                                      << eps_normal.rehit << ", rtg6 " << rtg6.rehit << " of " << rtg6.cases
                                      << "; origin on the wrong side: none " << none.wrong_side << ", rtg6 "
                                      << rtg6.wrong_side << ". p = o + t d: rtg6 re-hits " << otd.rehit
                                      << " (none " << otd_none_rehit << ")");
  REQUIRE(rtg6.cases > 15000);
  CHECK(none.rehit > none.cases / 20);  // no offset: self-intersection is real (about half in theory)
  CHECK(rtg6.rehit == 0);
  CHECK(rtg6.wrong_side == 0);
  CHECK(eps_normal.rehit == 0);  // eps = 1e-4 of the scene size is plenty for these well-shaped triangles
  // from o + t d the point can be off by more than rtg6's offset (see docs/bounds/offset.md);
  // still far better than no offset
  CHECK(otd.rehit * 100 < otd_none_rehit);
}

TEST_CASE("secondary_ray: rtg6 puts the origin on the right side of a sphere, none often does not", "[offset]") {
  Rng rng(6060);
  int none_inside = 0, rtg6_wrong = 0, cases = 0;
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, rng.uni(-1, 3));
    const vec3<float> c(glm::dvec3(rng.uni(-2, 2), rng.uni(-2, 2), rng.uni(-2, 2)) * scale);
    const float rad = float(rng.uni(0.2, 1) * scale);
    // a point on the sphere, rounded to float, as a tracer computes it (o + t d in float)
    const glm::dvec3 u = glm::normalize(glm::dvec3(rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1)));
    const glm::dvec3 o = glm::dvec3(c) + 4.0 * double(rad) * glm::normalize(u + glm::dvec3(rng.uni(-0.5, 0.5), 0, 0));
    const glm::dvec3 target = glm::dvec3(c) + double(rad) * u;
    const vec3<float> of(o), df(glm::normalize(target - o));
    // float ray/sphere (geometric form) for t
    const vec3<float> m = of - c;
    const float b = glm::dot(m, df), cc = glm::dot(m, m) - rad * rad;
    const float disc = b * b - glm::dot(df, df) * cc;
    if (!(disc >= 0)) continue;
    const float t = (-b - std::sqrt(disc)) / glm::dot(df, df);
    const vec3<float> p = of + t * df;
    const vec3<float> n = p - c;
    const bool outward = k % 2 == 0;  // reflection leaves outward, transmission inward
    glm::dvec3 w = glm::dvec3(n) + glm::dvec3(rng.uni(-0.9, 0.9), rng.uni(-0.9, 0.9), rng.uni(-0.9, 0.9)) * double(rad);
    if (!outward) w = -w;
    if (glm::dot(w, glm::dvec3(n)) * (outward ? 1 : -1) <= 0) continue;
    const vec3<float> dir(glm::normalize(w));
    ++cases;
    auto inside = [&](const vec3<float>& q) {
      const glm::dvec3 e = glm::dvec3(q) - glm::dvec3(c);  // exact-enough in double at these ranges
      return glm::dot(e, e) < double(rad) * double(rad);
    };
    const Ray<float> r0 = secondary_ray(OffsetStrategy::none, p, n, dir, 0.0f);
    if (outward == inside(r0.o)) ++none_inside;  // starting on the wrong side: it re-hits the sphere
    const Ray<float> r6 = secondary_ray(OffsetStrategy::rtg6, p, n, dir, 0.0f);
    if (outward == inside(r6.o)) ++rtg6_wrong;
  }
  INFO("cases " << cases << ", none on the wrong side " << none_inside << ", rtg6 " << rtg6_wrong);
  REQUIRE(cases > 10000);
  CHECK(none_inside > cases / 20);
  CHECK(rtg6_wrong == 0);
}

TEST_CASE("offset strategies: which take epsilon, which skip the primitive left, their origin rules", "[offset]") {
  using S = OffsetStrategy;
  for (S s : kOffsetStrategies) {
    const bool eps = s == S::eps_ray || s == S::eps_normal || s == S::scaled_eps;
    CHECK(offset_uses_epsilon(s) == eps);
    const bool skip = s == S::skip_self || s == S::skip_self_rtg6 || s == S::skip_self_error_bound;
    CHECK(skips_self(s) == skip);
    CHECK_FALSE(skips_self(origin_rule(s)));
  }
  CHECK(origin_rule(S::skip_self) == S::none);
  CHECK(origin_rule(S::skip_self_rtg6) == S::rtg6);
  CHECK(origin_rule(S::skip_self_error_bound) == S::error_bound);
  // skip-self+rtg6 builds rtg6's ray, skip-self none's.
  const vec3<float> p(3, -2, 7), n(0, 0, 1), d(0.3f, 0.1f, 1);
  const Ray<float> a = secondary_ray(S::skip_self_rtg6, p, n, d, 0.f), b = secondary_ray(S::rtg6, p, n, d, 0.f);
  CHECK(a.o == b.o);
  CHECK(secondary_ray(S::skip_self, p, n, d, 0.f).o == p);
}

TEST_CASE("scaled-eps: the step along the normal is eps * max(1, |p|_inf)", "[offset]") {
  const vec3<float> n(0, 0, 2), d(0, 0.2f, 1);
  const Ray<float> near = secondary_ray(OffsetStrategy::scaled_eps, vec3<float>(0.25f, 0.5f, 0), n, d, 0.01f);
  CHECK(near.o.z == 0.01f);  // |p| < 1: eps itself
  const Ray<float> far = secondary_ray(OffsetStrategy::scaled_eps, vec3<float>(-1000, 5, 0), n, d, 0.01f);
  CHECK(far.o.z == 10.0f);   // 0.01 * 1000
  CHECK(far.o.x == -1000.0f);
  const Ray<float> below = secondary_ray(OffsetStrategy::scaled_eps, vec3<float>(4, 0, 0), n, -d, 0.5f);
  CHECK(below.o.z == -2.0f);  // turned to the side of dir
  CHECK(below.tmin == 0.f);
}

TEST_CASE("error-bound without a bound: a one-ULP step off p, towards dir's side", "[offset]") {
  const vec3<float> p(1, 2, 3), n(0, 0, 1);
  const Ray<float> up = secondary_ray(OffsetStrategy::error_bound, p, n, vec3<float>(0, 0, 1), 0.f);
  CHECK(up.o.z == std::nextafter(3.0f, 4.0f));
  CHECK(up.o.x == 1.0f);
  const Ray<float> down = secondary_ray(OffsetStrategy::error_bound, p, n, vec3<float>(0, 0, -1), 0.f);
  CHECK(down.o.z == std::nextafter(3.0f, 2.0f));
}
