// The triangle and box filters give exactly the exact path's answer, on random and adversarial
// cases, for every `need`; and they answer most random cases themselves.
#include <catch2/catch.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../oracle/src/filter.hpp"
#include "isect/oracle_families.hpp"
#include "triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;

namespace {

const unsigned kNeeds[] = {oracle::kClassOnly, oracle::kT32, oracle::kT32 | oracle::kUV32, oracle::kUV32,
                           oracle::kAll};

// Extra adversarial variants built from a family's cases (seeded): the whole case scaled by 2^k
// (exact), moved far away (inexact translation, so new inputs), signed zeros, and tmin / tmax put
// exactly on (or one ulp beside) the exact t.
template <class Case, class Exact, class Scale> std::vector<Case> variants(std::vector<Case> base, Exact exact, Scale scale) {
  std::mt19937 rng(99);
  std::vector<Case> out;
  for (const Case& c : base) {
    out.push_back(c);
    const int k = int(rng() % 240) - 130;  // 2^-130 .. 2^109: subnormal to huge
    Case s = c;
    scale(s, [k](float x) { return std::ldexp(x, k); }, false);
    out.push_back(s);
    Case f = c;
    const float off = std::ldexp(1.0f, int(rng() % 40));
    scale(f, [off](float x) { return x + off; }, true);
    out.push_back(f);
    Case z = c;
    scale(z, [](float x) { return x == 0.0f ? -0.0f : x; }, false);
    out.push_back(z);
    const Answer e = exact(c);
    if (e.hit()) {
      for (int w = -1; w <= 1; ++w) {
        Case r = c;
        const float t = w < 0 ? std::nextafter(e.t32, -kInf) : w > 0 ? std::nextafter(e.t32, kInf) : e.t32;
        if (rng() % 2) r.ray.tmin = t;
        else r.ray.tmax = t;
        if (r.ray.tmin > r.ray.tmax) std::swap(r.ray.tmin, r.ray.tmax);
        out.push_back(r);
      }
    }
  }
  return out;
}

template <class F> vec3<float> map(const vec3<float>& v, F f) { return {f(v.x), f(v.y), f(v.z)}; }

struct Tally {
  std::size_t cases = 0, filtered = 0, compared = 0;
};

}  // namespace

TEST_CASE("oracle::triangle: the filter gives the exact path's answer on random and adversarial cases") {
  auto exact = [](const oracle::TriangleCase& c) { return oracle::triangle_exact(c.ray, c.tri); };
  auto scale = [](oracle::TriangleCase& c, auto f, bool points_only) {
    c.tri = {map(c.tri.a, f), map(c.tri.b, f), map(c.tri.c, f)};
    c.ray.o = map(c.ray.o, f);
    if (!points_only) c.ray.d = map(c.ray.d, f);
  };
  for (const std::string fam : oracle::case_families("triangle")) {
    const std::size_t n = fam == "random" ? 4000 : 1500;
    const auto cases = variants(oracle::make_triangle_cases(fam, n, 21), exact, scale);
    Tally tally;
    oracle::reset_stats();
    for (const auto& c : cases) {
      const Answer e = exact(c);
      for (unsigned need : kNeeds) {
        const Answer a = oracle::triangle(c.ray, c.tri, need);
        // Messages built only on failure: these loops run a few hundred thousand times.
        if (!same(a, trimmed(e, need, false))) {
          INFO(fam << " need=" << need << ": " << describe(c.ray) << " " << describe(c.tri));
          INFO("exact:    " << describe(e));
          INFO("filtered: " << describe(a));
          REQUIRE(same(a, trimmed(e, need, false)));
        }
        ++tally.compared;
        if (need == oracle::kT32) {
          ++tally.cases;
          tally.filtered += a.filtered;
        }
      }
    }
    INFO(fam << ": " << tally.filtered << " of " << tally.cases << " answered by the filter");
    CHECK(tally.cases >= 4 * n);
    CHECK(tally.compared == tally.cases * (sizeof kNeeds / sizeof kNeeds[0]));
    // The filter must do its job on random cases, and the adversarial ones must reach the exact
    // stage (tests/oracle/stages.cpp checks each stage on its own).
    if (fam == "random") CHECK(tally.filtered > tally.cases * 9 / 10);
    else CHECK(oracle::stats().exact_stage > 0);
  }
}

TEST_CASE("oracle::box: the filter gives the exact path's answer on random and adversarial cases") {
  auto exact = [](const oracle::BoxCase& c) { return oracle::box_exact(c.ray, c.box); };
  auto scale = [](oracle::BoxCase& c, auto f, bool points_only) {
    c.box = {map(c.box.lo, f), map(c.box.hi, f)};
    c.ray.o = map(c.ray.o, f);
    if (!points_only) c.ray.d = map(c.ray.d, f);
  };
  for (const std::string fam : oracle::case_families("box")) {
    const std::size_t n = fam == "random" ? 4000 : 1500;
    const auto cases = variants(oracle::make_box_cases(fam, n, 23), exact, scale);
    Tally tally;
    oracle::reset_stats();
    for (const auto& c : cases) {
      const Answer e = exact(c);
      for (unsigned need : kNeeds) {
        const Answer a = oracle::box(c.ray, c.box, need);
        // Messages built only on failure: these loops run a few hundred thousand times.
        if (!same(a, trimmed(e, need, true))) {
          INFO(fam << " need=" << need << ": " << describe(c.ray) << " " << describe(c.box));
          INFO("exact:    " << describe(e));
          INFO("filtered: " << describe(a));
          REQUIRE(same(a, trimmed(e, need, true)));
        }
        ++tally.compared;
        if (need == oracle::kT32) {
          ++tally.cases;
          tally.filtered += a.filtered;
        }
      }
    }
    INFO(fam << ": " << tally.filtered << " of " << tally.cases << " answered by the filter");
    CHECK(tally.cases >= 4 * n);
    CHECK(tally.compared == tally.cases * (sizeof kNeeds / sizeof kNeeds[0]));
    // The box filter settles single-point overlaps itself when the differences are exact, so these
    // families need no exact stage (tests/oracle/stages.cpp reaches it with the far-origin edges);
    // none may need the GMP path beyond the float range.
    if (fam == "random") CHECK(tally.filtered > tally.cases * 9 / 10);
    CHECK(oracle::stats().fallbacks <= tally.cases / 100);
  }
}

TEST_CASE("oracle::stats: counts calls, exact-stage answers and fallbacks of the filtered triangle and box per thread") {
  oracle::reset_stats();
  CHECK(oracle::stats().calls == 0);
  const Triangle<float> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Answer in = oracle::triangle(ray({0.25f, 0.25f, 1}, {0, 0, -1}), tri, oracle::kT32);
  // Exactly on the edge a-b, with a direction whose 24-bit significand puts the inputs off any
  // small common grid: the exact stage decides it.
  const Answer edge = oracle::triangle(ray({0.5f, 0, 1}, {0, 0, -0x1.234566p0f}), tri, oracle::kT32);
  CHECK(edge.cls == Class::boundary);
  CHECK(edge.feature == Feature::edge_ab);
  // Exactly on an edge with small grid inputs: the small-grid stage decides it.
  const Answer grid_edge = oracle::triangle(ray({0.5f, 0, 1}, {0, 0, -1}), tri, oracle::kT32);
  CHECK(grid_edge.filtered);
  CHECK(grid_edge.cls == Class::boundary);
  const Answer box = oracle::box(ray({-1, 0.5f, 0.5f}, {1, 0, 0}), Box<float>{{0, 0, 0}, {1, 1, 1}}, oracle::kT32);
  CHECK(in.filtered);  // an interior hit with a float t: the filter certifies it
  CHECK(edge.filtered);
  CHECK(box.filtered);
  // Exactly on the edge again, but at t ~ 2^149 beyond FLT_MAX (t32 = +inf): only the GMP path
  // rounds that.
  const Answer far = oracle::triangle(ray({0.5f, 0, -1}, {0, 0, 0x1p-149f}, 0, kInf), tri, oracle::kT32);
  CHECK_FALSE(far.filtered);
  CHECK(far.cls == Class::boundary);
  CHECK(far.t32 == kInf);
  const oracle::Stats s = oracle::stats();
  CHECK(s.calls == 5);
  CHECK(s.exact_stage == 1);
  CHECK(s.fallbacks == 1);
  oracle::triangle_exact(ray({0.5f, 0, 1}, {0, 0, -1}), tri);  // the exact path called directly: not counted
  CHECK(oracle::stats().calls == 5);
  oracle::reset_stats();
  CHECK(oracle::stats().calls == 0);
  CHECK(oracle::stats().fallbacks == 0);
  CHECK(oracle::stats().exact_stage == 0);
}

TEST_CASE("oracle filter: the outward steps are nextafter towards -inf/+inf, subnormals and zeros included") {
  namespace d = isect::oracle::detail;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, -0x1p-1022,
                            0x1.fffffffffffffp-1023, std::numeric_limits<double>::max(),
                            -std::numeric_limits<double>::max(), inf, -inf, 0x1p-53, 1.5, -3.0};
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t b = rng();
    double x;
    std::memcpy(&x, &b, 8);
    if (std::isfinite(x)) xs.push_back(x);
  }
  for (double x : xs) {
    INFO(hexf(x));
    CHECK(isect::double_bits(d::up(x)) == isect::double_bits(std::nextafter(x, inf)));
    CHECK(isect::double_bits(d::down(x)) == isect::double_bits(std::nextafter(x, -inf)));
  }
}

TEST_CASE("oracle filter: the quotient enclosure contains n/m for every n, m in the given ranges") {
  namespace d = isect::oracle::detail;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const double nv = std::ldexp(u(rng), int(rng() % 200) - 100), mv = std::ldexp(std::fabs(u(rng)) + 0.5, int(rng() % 200) - 100);
    const double ne = std::fabs(nv) * std::ldexp(1.0, -int(rng() % 50)), me = mv * std::ldexp(1.0, -1 - int(rng() % 50));
    const d::Interval q = d::quotient(nv, ne, mv, me);
    // Corners of the box of (n, m) in long double (64-bit significand): the extreme quotients.
    for (long double n : {(long double)nv - ne, (long double)nv + ne})
      for (long double m : {(long double)mv - me, (long double)mv + me}) {
        INFO(hexf(nv) << " +- " << hexf(ne) << " / " << hexf(mv) << " +- " << hexf(me));
        CHECK((long double)q.lo <= n / m * (1 + 0x1p-62L));
        CHECK((long double)q.hi >= n / m * (1 - 0x1p-62L));
      }
  }
}

TEST_CASE("oracle filter: the float32 rounding of an exact quotient resolves double-rounding ties") {
  namespace d = isect::oracle::detail;
  std::mt19937_64 rng(3);
  std::size_t ties_in_double = 0, checked = 0;
  for (int i = 0; i < 200000; ++i) {
    // m: halfway between two adjacent floats (25 significant bits); den: a small integer.
    const float f = std::ldexp(float(0x800000 + rng() % 0x800000) / float(0x800000), int(rng() % 60) - 30);
    const double m = (double(f) + double(std::nextafter(f, 2 * f))) / 2;
    const double den = double(1 + rng() % 1000) * ((rng() & 1) ? 1 : -1);
    double n = m * den;  // exact: 25 + 10 bits
    const int w = int(rng() % 3) - 1;  // n / den exactly m, or one ulp of n beside it
    if (w) n = std::nextafter(n, w * std::numeric_limits<double>::infinity());
    const double q = n / den;
    if (std::fabs(q) == m) ++ties_in_double;
    float got;
    REQUIRE(d::round_quotient_f32(n, den, q, got));
    // Reference: the quotient in long double (64-bit significand) is never a float tie here
    // unless it is the exact tie, so its conversion is the correctly rounded float.
    const float want = static_cast<float>(static_cast<long double>(n) / static_cast<long double>(den));
    if (got != want) {
      INFO(hexf(n) << " / " << hexf(den) << " q=" << hexf(q));
      CHECK(got == want);
    }
    ++checked;
  }
  CHECK(checked == 200000);
  CHECK(ties_in_double > 10000);  // the tie branch is exercised, not just the easy one
}

namespace {
// A float from the whole range: any exponent (subnormals included), any significand, either sign,
// sometimes zero, sometimes a small integer (so that exact coincidences happen).
float wild(std::mt19937_64& rng, int emin, int emax) {
  const unsigned kind = unsigned(rng() % 8);
  if (kind == 0) return (rng() & 1) ? 0.0f : -0.0f;
  if (kind == 1) return float(int(rng() % 9) - 4);
  const float m = float(0x800000 + rng() % 0x800000) / float(0x800000);
  const float x = std::ldexp(m, emin + int(rng() % unsigned(emax - emin + 1)));
  return (rng() & 1) ? -x : x;
}
vec3<float> wild3(std::mt19937_64& rng, int emin, int emax) {
  return {wild(rng, emin, emax), wild(rng, emin, emax), wild(rng, emin, emax)};
}
Ray<float> wild_ray(std::mt19937_64& rng, int emin, int emax) {
  Ray<float> r{wild3(rng, emin, emax), wild3(rng, emin, emax), 0.0f, kFltMax};
  if (rng() % 2) {
    r.tmin = wild(rng, emin, emax);
    r.tmax = (rng() % 4) ? std::fabs(wild(rng, emin, emax)) : kInf;
  }
  return r;
}
}  // namespace

TEST_CASE("oracle::triangle, oracle::box: the filter gives the exact path's answer on inputs from the whole float range") {
  std::mt19937_64 rng(17);
  std::size_t compared = 0, hits = 0;
  // Narrow exponent ranges make hits likely; the widest one reaches subnormals and 2^127.
  const int ranges[][2] = {{-2, 2}, {-30, 30}, {-149, 127}, {100, 127}, {-149, -120}};
  for (const auto& er : ranges) {
    for (int i = 0; i < 6000; ++i) {
      const Ray<float> r = wild_ray(rng, er[0], er[1]);
      const Triangle<float> tri{wild3(rng, er[0], er[1]), wild3(rng, er[0], er[1]), wild3(rng, er[0], er[1])};
      const vec3<float> p = wild3(rng, er[0], er[1]), q = wild3(rng, er[0], er[1]);
      const Box<float> box{glm::min(p, q), glm::max(p, q)};
      const Answer et = oracle::triangle_exact(r, tri), eb = oracle::box_exact(r, box);
      hits += et.hit() + eb.hit();
      for (unsigned need : kNeeds) {
        const Answer at = oracle::triangle(r, tri, need), ab = oracle::box(r, box, need);
        if (!same(at, trimmed(et, need, false)) || !same(ab, trimmed(eb, need, true))) {
          INFO("need=" << need << ": " << describe(r) << " " << describe(tri) << " " << describe(box));
          INFO("triangle exact " << describe(et) << " / filtered " << describe(at));
          INFO("box exact " << describe(eb) << " / filtered " << describe(ab));
          REQUIRE(same(at, trimmed(et, need, false)));
          REQUIRE(same(ab, trimmed(eb, need, true)));
        }
        ++compared;
      }
    }
  }
  CHECK(compared == 5 * 6000 * (sizeof kNeeds / sizeof kNeeds[0]));
  CHECK(hits > 1000);
}

TEST_CASE("oracle::triangle: far, sliver and surface-origin cases: both filter forms give the exact answer") {
  // The edge form of the filter (docs/oracle-filter.md) exists for small triangles far from the
  // ray's origin; the origin form stays for the rest. Adversarial inputs for both: small triangles
  // 10^3..10^7 away with rays aimed inside, outside and within rounding of an edge or vertex;
  // needles; origins rounded onto the triangle (secondary rays); t put on or next to tmin / tmax.
  std::mt19937 rng(4242);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto unit = [&] {
    const double z = uni(-1, 1), phi = uni(0, 6.283185307179586), s = std::sqrt(1 - z * z);
    return glm::dvec3(s * std::cos(phi), s * std::sin(phi), z);
  };
  auto f3 = [](const glm::dvec3& v) { return vec3<float>(float(v.x), float(v.y), float(v.z)); };
  std::size_t far_cases = 0, far_filtered = 0, far_hits = 0;
  for (int i = 0; i < 6000; ++i) {
    const int kind = i % 3;  // 0 far, 1 sliver, 2 origin on the triangle
    oracle::TriangleCase c;
    glm::dvec3 a, b, cc;
    if (kind == 0) {
      const glm::dvec3 centre = std::pow(10.0, uni(3, 7)) * unit();
      const double size = glm::length(centre) * std::ldexp(1.0, -int(rng() % 14) - 3);
      a = centre + size * unit(), b = centre + size * unit(), cc = centre + size * unit();
    } else {
      a = glm::dvec3(uni(-1, 1), uni(-1, 1), uni(-1, 1));
      b = a + uni(0.5, 2) * unit();
      cc = kind == 1 ? (a + b) * 0.5 + std::ldexp(1.0, -int(rng() % 20) - 6) * unit()
                     : glm::dvec3(uni(-1, 1), uni(-1, 1), uni(-1, 1));
    }
    c.tri = {f3(a), f3(b), f3(cc)};
    const glm::dvec3 A(c.tri.a), B(c.tri.b), C(c.tri.c);
    double u = uni(-0.2, 1), v = uni(-0.2, 1);
    if (rng() % 3 == 0) v = 0;           // at an edge (within rounding)
    if (rng() % 5 == 0) u = 1, v = 0;    // at a vertex
    const glm::dvec3 target = A + u * (B - A) + v * (C - A);
    if (kind == 2) {
      c.ray.o = f3(A + uni(0.05, 0.4) * (B - A) + uni(0.05, 0.4) * (C - A));
      c.ray.d = f3(unit());
      c.ray.tmin = rng() % 2 ? 0.0f : std::ldexp(1.0f, -int(rng() % 16) - 8);
    } else {
      const glm::dvec3 o = kind == 0 ? glm::dvec3(uni(-1, 1), uni(-1, 1), uni(-1, 1)) : target + uni(1, 3) * unit();
      c.ray.o = f3(o);
      c.ray.d = f3(glm::normalize(target - o));
      c.ray.tmin = 0;
    }
    c.ray.tmax = kInf;
    const Answer e0 = oracle::triangle_exact(c.ray, c.tri);
    if (e0.hit() && rng() % 4 == 0) {
      float t = e0.t32;
      if (rng() % 2) t = std::nextafter(t, rng() % 2 ? kInf : -kInf);
      if (rng() % 2) c.ray.tmax = t;
      else c.ray.tmin = std::min(t, c.ray.tmax);
    }
    const Answer e = oracle::triangle_exact(c.ray, c.tri);
    for (unsigned need : kNeeds) {
      const Answer got = oracle::triangle(c.ray, c.tri, need);
      if (!same(got, trimmed(e, need, false))) {
        INFO("kind " << kind << " need=" << need << ": " << describe(c.ray) << " " << describe(c.tri));
        INFO("exact:    " << describe(e));
        INFO("filtered: " << describe(got));
        REQUIRE(same(got, trimmed(e, need, false)));
      }
      if (kind == 0 && need == oracle::kT32 && e.cls != Class::boundary) {
        ++far_cases;
        far_filtered += got.filtered;
        far_hits += e.cls == Class::interior;
      }
    }
  }
  INFO(far_filtered << " of " << far_cases << " far non-boundary cases (" << far_hits
                    << " interior) answered by the filter");
  CHECK(far_cases > 1000);
  CHECK(far_hits > far_cases / 4);
  CHECK(far_filtered > far_cases * 9 / 10);
}
