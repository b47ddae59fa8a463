// Tests of the bilinear-patch oracle: hand-computed exact answers (flat, planar tilted, planar
// trapezoid with irrational (u,v), saddle with two hits and a tangent, edges, corners, vertical
// rays, rays in the surface), the sample suite, and the filter against the exact path.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <gmpxx.h>
#include <mpfr.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "isect/casefile.hpp"
#include "isect/oracle.hpp"

using namespace isect;
using isect::oracle::Answer;
using isect::oracle::Class;

namespace {

const float kInf = HUGE_VALF;

Ray<float> ray(float ox, float oy, float oz, float dx, float dy, float dz, float tmin = 0,
               float tmax = kInf) {
  return Ray<float>{{ox, oy, oz}, {dx, dy, dz}, tmin, tmax};
}
// A height-field cell over [x0,x1] x [y0,y1] with corner heights.
Patch<float> cell(float x0, float y0, float x1, float y1, float h00, float h10, float h01, float h11) {
  return Patch<float>{{x0, y0, h00}, {x1, y0, h10}, {x0, y1, h01}, {x1, y1, h11}};
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, 8) == 0; }

// (p + s*sqrt(q)) / den at 4000 bits, rounded: a reference for simple quadratic irrationals.
struct Ref {
  float f;
  double d;
};
Ref ref(long p, long s, unsigned long q, long den) {
  mpfr_t x;
  mpfr_init2(x, 4000);
  mpfr_sqrt_ui(x, q, MPFR_RNDN);
  mpfr_mul_si(x, x, s, MPFR_RNDN);
  mpfr_add_si(x, x, p, MPFR_RNDN);
  mpfr_div_si(x, x, den, MPFR_RNDN);
  Ref r{mpfr_get_flt(x, MPFR_RNDN), mpfr_get_d(x, MPFR_RNDN)};
  mpfr_clear(x);
  return r;
}

void check_hit(const Answer& a, Class cls, float t, float u, float v) {
  CHECK(a.cls == cls);
  CHECK(a.t32 == t);
  CHECK(a.u32 == u);
  CHECK(a.v32 == v);
  CHECK(a.t64 == double(t));
  CHECK(a.u64 == double(u));
  CHECK(a.v64 == double(v));
}

const Patch<float> kFlat = cell(0, 0, 1, 1, 0, 0, 0, 0);
const Patch<float> kSaddle = cell(0, 0, 1, 1, 0, 0, 0, 1);  // z = x y

}  // namespace

TEST_CASE("patch_exact: rays into a flat patch (vertical and oblique)") {
  check_hit(oracle::patch_exact(ray(0.25f, 0.5f, 1, 0, 0, -1), kFlat), Class::interior, 1, 0.25f, 0.5f);
  check_hit(oracle::patch_exact(ray(0.25f, 0.5f, 2, 0.125f, 0.125f, -1), kFlat), Class::interior, 2, 0.5f,
            0.75f);
  // From below, and with a non-unit direction (t in units of d).
  check_hit(oracle::patch_exact(ray(0.25f, 0.5f, -1, 0, 0, 4), kFlat), Class::interior, 0.25f, 0.25f, 0.5f);
  CHECK(oracle::patch_exact(ray(1.5f, 0.5f, 1, 0, 0, -1), kFlat).cls == Class::miss);
  CHECK(oracle::patch_exact(ray(0.25f, 0.5f, 1, 0, 0, 1), kFlat).cls == Class::miss);  // behind
  // An origin on the patch with tmin < 0: t = +0 exactly, interior, through the filter as well.
  for (unsigned need : {unsigned(oracle::kT32), unsigned(oracle::kAll)}) {
    const Answer a = oracle::patch(ray(0.25f, 0.5f, 0, 0.125f, 0.25f, -1, -1), kFlat, need);
    CHECK(a.cls == Class::interior);
    CHECK(same_bits(a.t32, 0.0f));
    const Answer b = oracle::patch(ray(0.25f, 0.25f, 0.0625f, 0.5f, 0.25f, -1, -1), kSaddle, need);
    CHECK(b.cls == Class::interior);
    CHECK(same_bits(b.t32, 0.0f));
  }
}

TEST_CASE("patch_exact: rays through an edge or a corner of a patch are boundary hits") {
  check_hit(oracle::patch_exact(ray(1, 0.5f, 1, 0, 0, -1), kFlat), Class::boundary, 1, 1, 0.5f);
  check_hit(oracle::patch_exact(ray(0.5f, 0, 1, 0, 0, -1), kFlat), Class::boundary, 1, 0.5f, 0);
  check_hit(oracle::patch_exact(ray(1, 1, 1, 0, 0, -1), kFlat), Class::boundary, 1, 1, 1);
  check_hit(oracle::patch_exact(ray(0, 0, 1, 0, 0, -1), kFlat), Class::boundary, 1, 0, 0);
  // Oblique through the edge v = 1 of the saddle (z = x there): from (0.5, 2, 1.5) towards (0.5, 1, 0.5).
  check_hit(oracle::patch_exact(ray(0.5f, 2, 1.5f, 0, -1, -1), kSaddle), Class::boundary, 1, 0.5f, 1);
  // Just beside the edge: one float step outside misses, inside hits the interior.
  CHECK(oracle::patch_exact(ray(std::nextafter(1.0f, 2.0f), 0.5f, 1, 0, 0, -1), kFlat).cls == Class::miss);
  CHECK(oracle::patch_exact(ray(std::nextafter(1.0f, 0.0f), 0.5f, 1, 0, 0, -1), kFlat).cls ==
        Class::interior);
}

TEST_CASE("patch_exact: a planar tilted patch (a parallelogram: the linear case)") {
  // z = x + 2y over the unit square.
  const Patch<float> p = cell(0, 0, 1, 1, 0, 1, 2, 3);
  check_hit(oracle::patch_exact(ray(0.5f, 0.25f, 10, 0, 0, -1), p), Class::interior, 9, 0.5f, 0.25f);
  // o = (0,0,5), d = (1/4,1/4,-1): 5 - t = 3t/4 -> t = 20/7, u = v = 5/7 (rational, not dyadic).
  const Answer a = oracle::patch_exact(ray(0, 0, 5, 0.25f, 0.25f, -1), p);
  CHECK(a.cls == Class::interior);
  CHECK(same_bits(a.t32, ref(20, 0, 1, 7).f));
  CHECK(same_bits(a.t64, ref(20, 0, 1, 7).d));
  CHECK(same_bits(a.u32, ref(5, 0, 1, 7).f));
  CHECK(same_bits(a.v64, ref(5, 0, 1, 7).d));
}

TEST_CASE("patch_exact: a planar trapezoid needs the quadratic and gives irrational (u, v)") {
  // p00 = (0,0), p10 = (2,0), p01 = (0,1), p11 = (1,2) in z = 0: x = 2u - uv, y = v + uv.
  // The point (1/2, 1/2): 2u^2 + u - 1/2 = 0, u = (sqrt 5 - 1)/4, v = (3 - sqrt 5)/2; t = 1.
  const Patch<float> p{{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 2, 0}};
  const Answer a = oracle::patch_exact(ray(0.5f, 0.5f, 1, 0, 0, -1), p);
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 1.0f);
  CHECK(same_bits(a.u32, ref(-1, 1, 5, 4).f));
  CHECK(same_bits(a.u64, ref(-1, 1, 5, 4).d));
  CHECK(same_bits(a.v32, ref(3, -1, 5, 2).f));
  CHECK(same_bits(a.v64, ref(3, -1, 5, 2).d));
  // The same point seen obliquely: o = (0, 0, 2) through (1/2, 1/2, 0): t = 1 with d = (1/2,1/2,-2).
  const Answer b = oracle::patch_exact(ray(0, 0, 2, 0.5f, 0.5f, -2), p);
  CHECK(b.cls == Class::interior);
  CHECK(b.t32 == 1.0f);
  CHECK(same_bits(b.u64, a.u64));
  CHECK(same_bits(b.v64, a.v64));
}

TEST_CASE("patch_exact: a saddle crossed twice reports the first hit, a tangent ray is boundary") {
  // z = xy along x = y: z = x^2. The line z = x - 3/16 meets it at x = 1/4 and x = 3/4.
  check_hit(oracle::patch_exact(ray(0, 0, -0.1875f, 1, 1, 1), kSaddle), Class::interior, 0.25f, 0.25f,
            0.25f);
  check_hit(oracle::patch_exact(ray(1, 1, 0.8125f, -1, -1, -1), kSaddle), Class::interior, 0.25f, 0.75f,
            0.75f);
  // With tmin past the first hit, the second one.
  check_hit(oracle::patch_exact(ray(0, 0, -0.1875f, 1, 1, 1, 0.5f), kSaddle), Class::interior, 0.75f, 0.75f,
            0.75f);
  // tmax at the first hit: boundary there.
  check_hit(oracle::patch_exact(ray(0, 0, -0.1875f, 1, 1, 1, 0, 0.25f), kSaddle), Class::boundary, 0.25f,
            0.25f, 0.25f);
  // z = x - 1/4 touches z = x^2 at x = 1/2 only: a double root, boundary.
  check_hit(oracle::patch_exact(ray(0, 0, -0.25f, 1, 1, 1), kSaddle), Class::boundary, 0.5f, 0.5f, 0.5f);
  // Slightly lower: no real root.
  CHECK(oracle::patch_exact(ray(0, 0, -0.25f - 0x1p-20f, 1, 1, 1), kSaddle).cls == Class::miss);
  // Irrational hits: z = x - 1/5 is not a float, use z = x - 3/16 scaled: x^2 - x + 1/8 = 0,
  // x = (2 -+ sqrt 2)/4 with the line z = x - 1/8.
  const Answer a = oracle::patch_exact(ray(0, 0, -0.125f, 1, 1, 1), kSaddle);
  CHECK(a.cls == Class::interior);
  CHECK(same_bits(a.t32, ref(2, -1, 2, 4).f));
  CHECK(same_bits(a.t64, ref(2, -1, 2, 4).d));
  CHECK(same_bits(a.u64, ref(2, -1, 2, 4).d));
  CHECK(same_bits(a.v32, ref(2, -1, 2, 4).f));
}

TEST_CASE("patch_exact: vertical rays into a curved height-field cell") {
  // h = x (1 - y): h10 = 1, others 0.
  const Patch<float> p = cell(0, 0, 1, 1, 0, 1, 0, 0);
  check_hit(oracle::patch_exact(ray(0.5f, 0.5f, 2, 0, 0, -1), p), Class::interior, 1.75f, 0.5f, 0.5f);
  check_hit(oracle::patch_exact(ray(0.5f, 0.5f, -2, 0, 0, 1), p), Class::interior, 2.25f, 0.5f, 0.5f);
  // A cell not at the origin, with a scaled grid: [2,6] x [1,3], heights 0,4,8,0.
  const Patch<float> q = cell(2, 1, 6, 3, 0, 4, 8, 0);
  // (3, 2): u = 1/4, v = 1/2: h = (3/4)(1/2)*0 + (1/4)(1/2)*4 + (3/4)(1/2)*8 + (1/4)(1/2)*0 = 3.5
  check_hit(oracle::patch_exact(ray(3, 2, 10, 0, 0, -1), q), Class::interior, 6.5f, 0.25f, 0.5f);
  CHECK(oracle::patch_exact(ray(1.5f, 2, 10, 0, 0, -1), q).cls == Class::miss);
}

TEST_CASE("patch_exact: rays lying in the surface are degenerate, parallel and off it, a miss") {
  // In the plane of the flat patch, crossing it.
  CHECK(oracle::patch_exact(ray(-1, 0.5f, 0, 1, 0, 0), kFlat).cls == Class::degenerate);
  CHECK(oracle::patch_exact(ray(-1, -1, 0, 1, 1, 0), kFlat).cls == Class::degenerate);
  // Parallel to the flat patch, above it.
  CHECK(oracle::patch_exact(ray(-1, 0.5f, 1, 1, 0, 0), kFlat).cls == Class::miss);
  // Along the edge v = 0 of the saddle (a u-line: every v-line meets it) and the edge u = 0.
  CHECK(oracle::patch_exact(ray(-1, 0, 0, 1, 0, 0), kSaddle).cls == Class::degenerate);
  CHECK(oracle::patch_exact(ray(0, -1, 0, 0, 1, 0), kSaddle).cls == Class::degenerate);
  // Along the line of an edge but with the range ending before the patch: a miss.
  CHECK(oracle::patch_exact(ray(-1, 0, 0, 1, 0, 0, 0, 0.5f), kSaddle).cls == Class::miss);
  // Along an interior ruling of the saddle (u = 1/2: the line x = 1/2, z = y/2).
  CHECK(oracle::patch_exact(ray(0.5f, -1, -0.5f, 0, 1, 0.5f), kSaddle).cls == Class::degenerate);
  // A patch with no area (all corners on one line).
  const Patch<float> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  CHECK(oracle::patch_exact(ray(0.5f, 0, 1, 0, 0, -1), line).cls == Class::degenerate);
}

TEST_CASE("patch_exact: NaN and infinite inputs and zero directions are invalid") {
  const float nan = std::nanf("");
  CHECK(oracle::patch_exact(ray(nan, 0.5f, 1, 0, 0, -1), kFlat).cls == Class::invalid);
  CHECK(oracle::patch_exact(ray(0.5f, 0.5f, 1, 0, 0, 0), kFlat).cls == Class::invalid);
  CHECK(oracle::patch_exact(ray(0.5f, 0.5f, 1, 0, 0, -1, -kInf), kFlat).cls == Class::invalid);
  Patch<float> p = kFlat;
  p.p11.z = kInf;
  CHECK(oracle::patch_exact(ray(0.5f, 0.5f, 1, 0, 0, -1), p).cls == Class::invalid);
  p.p11.z = nan;
  CHECK(oracle::patch(ray(0.5f, 0.5f, 1, 0, 0, -1), p).cls == Class::invalid);
  CHECK(oracle::patch_exact(ray(0.25f, 0.5f, 1, 0, 0, -1, 2, 1), kFlat).cls == Class::miss);  // empty range
}

TEST_CASE("patch_exact: the sample suite matches its independent answers exactly") {
  const auto rows = io::read_case_file(ISECT_TEST_DATA "/cases/patch.csv", Primitive::patch);
  const auto expected = io::read_expected_file(ISECT_TEST_DATA "/cases/patch.expected.csv");
  std::map<std::string, io::Expected> by_id;
  for (const auto& e : expected) by_id[e.id] = e;
  REQUIRE(rows.size() == expected.size());
  REQUIRE(!rows.empty());
  for (const auto& row : rows) {
    INFO("case " << row.id << " (line " << row.line << ")");
    REQUIRE(by_id.count(row.id) == 1);
    const io::Expected& e = by_id[row.id];
    const Answer a = oracle::patch_exact(io::ray_of(row), io::patch_of(row));
    CHECK(std::string(oracle::class_name(a.cls)) == e.cls);
    CHECK(a.hit() == e.has_t);
    if (e.has_t) CHECK(same_bits(a.t32, e.t));
    const Answer f = oracle::patch(io::ray_of(row), io::patch_of(row), oracle::kT32);
    CHECK(f.cls == a.cls);
    CHECK(same_bits(f.t32, a.t32));
  }
}

namespace {

struct PatchGen {
  std::mt19937_64 rng;
  explicit PatchGen(std::uint64_t seed) : rng(seed) {}
  float uni(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  float dyadic(int lo, int hi, int bits) {
    return std::ldexp(float(std::uniform_int_distribution<int>(lo, hi)(rng)), -bits);
  }
  vec3<float> bilerp(const Patch<float>& p, float u, float v) {
    return (1 - u) * (1 - v) * p.p00 + u * (1 - v) * p.p10 + (1 - u) * v * p.p01 + u * v * p.p11;
  }
  // family: 0 random height-field cell, 1 random general patch, 2 aim near an edge, 3 aim at a
  // corner, 4 planar (parallelogram) cells, 5 vertical rays, 6 far, 7 huge, 8 tiny,
  // 9 near-tangent on saddles, 10 exact dyadic hits on edges, 11 tmin/tmax at the hit,
  // 12 coordinates near 1e37 (squares near FLT_MAX^2), 13 subnormal coordinates.
  void make(int family, Ray<float>* r, Patch<float>* p) {
    const float scale = family == 7 ? 1e30f : family == 8 ? 1e-30f : family == 12 ? 1e37f : family == 13 ? 1e-41f : 1.0f;
    const float x0 = uni(-1, 1), y0 = uni(-1, 1), sx = uni(0.1f, 1), sy = uni(0.1f, 1);
    *p = cell(x0, y0, x0 + sx, y0 + sy, uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1));
    if (family == 1) {
      p->p00 = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
      p->p10 = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
      p->p01 = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
      p->p11 = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
    }
    if (family == 4) p->p11.z = p->p10.z + p->p01.z - p->p00.z;  // usually exact in float
    if (family == 9) {  // saddle z = xy-like with a ray close to tangent
      *p = cell(0, 0, 1, 1, 0, 0, 0, 1);
    }
    const bool exact_edge = family == 10 || family == 11;  // 11 puts tmin/tmax on these exact hits
    if (exact_edge) *p = cell(dyadic(-64, 64, 6), dyadic(-64, 64, 6), 1, 1.5f, dyadic(-64, 64, 6),
                                dyadic(-64, 64, 6), dyadic(-64, 64, 6), dyadic(-64, 64, 6));
    float u = uni(-0.2f, 1.2f), v = uni(-0.2f, 1.2f);
    if (family == 2) (rng() % 2 ? u : v) = float(rng() % 2);
    if (family == 3) {
      u = float(rng() % 2);
      v = float(rng() % 2);
    }
    if (exact_edge) {
      u = dyadic(0, 8, 3);
      v = float(rng() % 2);
    }
    vec3<float> target = bilerp(*p, u, v);
    r->o = target + vec3<float>{uni(-2, 2), uni(-2, 2), uni(1, 3)};
    if (rng() % 4 == 0) r->o.z = target.z - (r->o.z - target.z);
    if (family == 5) r->o = {target.x, target.y, target.z + uni(1, 3)};
    if (family == 6) r->o = target + vec3<float>{uni(-1, 1), uni(-1, 1), 1} * 1e5f;
    if (family == 9) {
      // The line z = x - c along x = y touches z = x^2 at c = 1/4; vary c around it.
      const float c = 0.25f + uni(-1, 1) * 0x1p-18f * float(rng() % 3);
      r->o = {0, 0, -c};
      target = {1, 1, 1 - c};
    }
    if (exact_edge) r->o = target + vec3<float>{dyadic(-64, 64, 5), dyadic(-64, 64, 5), 2};
    r->d = target - r->o;
    if (family == 5) r->d = {0, 0, r->d.z};
    r->tmin = 0;
    r->tmax = kInf;
    if (family == 11) {
      const Answer a = oracle::patch_exact(*r, *p);
      if (a.hit()) {
        if (rng() % 2) r->tmax = a.t32; else r->tmin = a.t32;
      }
    }
    p->p00 *= scale;
    p->p10 *= scale;
    p->p01 *= scale;
    p->p11 *= scale;
    r->o *= scale;
  }
};

}  // namespace

TEST_CASE("patch: the filter equals the exact path on random and adversarial cases") {
  PatchGen gen(2024);
  const char* names[] = {"cell", "general", "near-edge", "corner", "planar", "vertical", "far",
                         "huge", "tiny", "near-tangent", "dyadic-edge", "at-range-end",
                         "near-max", "subnormal"};
  for (int family = 0; family < 14; ++family) {
    oracle::reset_stats();
    int hits = 0, boundary = 0, cases = 600;
    for (int i = 0; i < cases; ++i) {
      Ray<float> r;
      Patch<float> p;
      gen.make(family, &r, &p);
      INFO(names[family] << " case " << i);
      const Answer e = oracle::patch_exact(r, p);
      const Answer f = oracle::patch(r, p, oracle::kT32);
      CHECK(f.cls == e.cls);
      CHECK(same_bits(f.t32, e.t32));
      if (e.hit()) {
        ++hits;
        CHECK(e.t32 >= r.tmin);
        CHECK(e.t32 <= r.tmax);
        CHECK(e.u32 >= 0);
        CHECK(e.u32 <= 1);
        CHECK(e.v32 >= 0);
        CHECK(e.v32 <= 1);
        // The rounded hit lies on the ray and on the patch, up to the rounding of t, u, v.
        const glm::dvec3 on_ray = glm::dvec3(r.o) + e.t64 * glm::dvec3(r.d);
        const double u = e.u64, v = e.v64;
        const glm::dvec3 on_patch = (1 - u) * (1 - v) * glm::dvec3(p.p00) + u * (1 - v) * glm::dvec3(p.p10) +
                                    (1 - u) * v * glm::dvec3(p.p01) + u * v * glm::dvec3(p.p11);
        const glm::dvec3 diff = on_ray - on_patch;
        const double size = std::fabs(r.o.x) + std::fabs(r.o.y) + std::fabs(r.o.z) + std::fabs(p.p00.x) +
                            std::fabs(p.p00.y) + std::fabs(p.p00.z) + std::fabs(p.p11.x) + std::fabs(p.p11.y) +
                            std::fabs(p.p11.z) + std::fabs(e.t64) * (std::fabs(r.d.x) + std::fabs(r.d.y) +
                                                                      std::fabs(r.d.z));
        CHECK(std::fabs(diff.x) + std::fabs(diff.y) + std::fabs(diff.z) <= 1e-9 * size);
      }
      if (e.cls == Class::boundary) ++boundary;
      CHECK(oracle::patch(r, p, oracle::kClassOnly).cls == e.cls);
      const Answer g = oracle::patch(r, p, oracle::kAll);
      CHECK(g.cls == e.cls);
      CHECK(same_bits(g.t64, e.t64));
      CHECK(same_bits(g.u32, e.u32));
      CHECK(same_bits(g.v64, e.v64));
    }
    const oracle::Stats st = oracle::stats();
    INFO(names[family] << ": " << hits << " hits, " << boundary << " boundary, " << st.exact_stage
                       << " exact-stage answers, " << st.fallbacks << " fallbacks of " << st.calls);
    CHECK(st.calls == std::uint64_t(3 * cases));
    // Every kAll call gets past the interval filter (the cell stage or the GMP path answers it).
    CHECK(st.exact_stage + st.fallbacks >= std::uint64_t(cases));
    if (family == 13) CHECK(hits > 0);
    if (family == 0 || family == 1 || family == 5 || family == 7 || family == 8 || family == 12) {
      CHECK(hits > cases / 10);
      // the interval filter does the work for kT32 and kClassOnly
      CHECK(st.exact_stage + st.fallbacks - cases < std::uint64_t(cases / 10));
    }
    if (family == 3 || family == 10) CHECK(boundary > cases / 4);  // corners and exact edges
    // t == tmin or tmax exactly (unless the ray crossed the patch elsewhere first, at an
    // irrational t: then tmin/tmax sit one rounding away from it)
    if (family == 11) CHECK(boundary > hits * 9 / 10);
  }
}

TEST_CASE("patch: vertical rays through cell edges and corners equal the exact path and rarely need it") {
  // The vertical-ray stage (docs/oracle-filter.md): rays straight up or down exactly on an edge or
  // a corner of an axis-aligned cell, one float off it, inside and outside; cells in either
  // orientation; t at or next to tmin and tmax; directions of any length.
  std::mt19937 rng(77);
  auto uni = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  auto pick = [&](int n) { return int(rng() % unsigned(n)); };
  int boundary = 0, filtered_boundary = 0, cases = 6000;
  oracle::reset_stats();
  for (int i = 0; i < cases; ++i) {
    float x0 = uni(-2, 2), x1 = uni(-2, 2), y0 = uni(-2, 2), y1 = uni(-2, 2);
    if (i % 7 == 0) {  // small dyadic cells: exact lerps
      x0 = float(pick(8)) / 8, x1 = x0 + 0.5f, y0 = float(pick(8)) / 8, y1 = y0 + 0.25f;
    }
    if (x0 == x1 || y0 == y1) continue;
    const float h[4] = {uni(-1, 1), uni(-1, 1), uni(-1, 1), pick(3) == 0 ? 0.0f : uni(-1, 1)};
    const Patch<float> p = cell(x0, y0, x1, y1, h[0], h[1], h[2], h[3]);
    auto coord = [&](float a, float b) {
      switch (pick(6)) {
        case 0: return a;
        case 1: return b;
        case 2: return std::nextafter(a, pick(2) ? b : -b);
        case 3: return std::nextafter(b, pick(2) ? a : -a);
        case 4: return uni(std::min(a, b), std::max(a, b));
        default: return uni(-3, 3);
      }
    };
    const float ox = coord(x0, x1), oy = coord(y0, y1);
    const float sgn = pick(2) ? 1.0f : -1.0f;
    const float dz = pick(3) == 0 ? sgn * uni(0.001f, 100) : sgn;
    const float oz = -sgn * uni(1.5f, 3);
    Ray<float> r = ray(ox, oy, oz, 0, 0, dz);
    if (pick(4) == 0) {  // put tmin or tmax on (or next to) the exact hit's t
      const Answer e = oracle::patch_exact(r, p);
      if (e.hit()) {
        float t = e.t32;
        if (pick(2)) t = std::nextafter(t, pick(2) ? 1e30f : -1e30f);
        if (pick(2)) r.tmin = t;
        else r.tmax = t;
      }
    }
    INFO("case " << i << ": o " << ox << " " << oy << " " << oz << " dz " << dz << " cell " << x0 << " "
                 << x1 << " " << y0 << " " << y1);
    const Answer e = oracle::patch_exact(r, p);
    const oracle::Stats before = oracle::stats();
    const Answer f = oracle::patch(r, p, oracle::kT32);
    const bool fell_back = oracle::stats().fallbacks > before.fallbacks;
    CHECK(f.cls == e.cls);
    CHECK(same_bits(f.t32, e.t32));
    CHECK(oracle::patch(r, p, oracle::kClassOnly).cls == e.cls);
    if (e.cls == Class::boundary) {
      ++boundary;
      filtered_boundary += !fell_back;
    }
  }
  INFO(boundary << " boundary hits, " << filtered_boundary << " decided without the exact path");
  CHECK(boundary > cases / 5);
  CHECK(filtered_boundary > boundary * 95 / 100);  // ties of t at corners included (exact points)
}

TEST_CASE("patch_exact: agrees with a t-quadratic reference on random height-field cells") {
  // Independent reference: for a cell, z(t) = h(x(t), y(t)) is a quadratic in t; solved in long
  // double and trusted only where it is clearly a hit or clearly a miss.
  PatchGen gen(99);
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray<float> r;
    Patch<float> p;
    gen.make(0, &r, &p);
    using L = long double;
    const L x0 = p.p00.x, y0 = p.p00.y, sx = L(p.p10.x) - x0, sy = L(p.p01.y) - y0;
    const L h00 = p.p00.z, h10 = p.p10.z, h01 = p.p01.z, h11 = p.p11.z;
    // u(t) = (ox + t dx - x0)/sx = u0 + t ud, v likewise.
    const L u0 = (L(r.o.x) - x0) / sx, ud = L(r.d.x) / sx, v0 = (L(r.o.y) - y0) / sy, vd = L(r.d.y) / sy;
    const L A = h00, B = h10 - h00, C = h01 - h00, E = h11 - h10 - h01 + h00;  // h = A + Bu + Cv + Euv
    // oz + t dz - h(u(t), v(t)) = q2 t^2 + q1 t + q0
    const L q2 = -E * ud * vd;
    const L q1 = L(r.d.z) - B * ud - C * vd - E * (u0 * vd + v0 * ud);
    const L q0 = L(r.o.z) - A - B * u0 - C * v0 - E * u0 * v0;
    L roots[2];
    int n = 0;
    if (std::fabs(q2) > 1e-12L) {
      const L D = q1 * q1 - 4 * q2 * q0;
      if (D < -1e-12L) {
        n = 0;
      } else if (D < 1e-12L) {
        continue;  // near a double root: not clear
      } else {
        const L s = std::sqrt(D);
        roots[n++] = (-q1 - s) / (2 * q2);
        roots[n++] = (-q1 + s) / (2 * q2);
      }
    } else {
      continue;  // nearly linear: leave to the hand-computed tests
    }
    bool unclear = false, hit = false;
    L best = 0;
    for (int k = 0; k < n; ++k) {
      const L t = roots[k], u = u0 + t * ud, v = v0 + t * vd;
      const L m = 1e-9L;
      if (t < -m || u < -m || u > 1 + m || v < -m || v > 1 + m) continue;
      if (t < m || u < m || u > 1 - m || v < m || v > 1 - m) unclear = true;
      if (!hit || t < best) best = t;
      hit = true;
    }
    if (unclear) continue;
    const Answer a = oracle::patch_exact(r, p);
    INFO("case " << i);
    CHECK(a.hit() == hit);
    if (hit && a.hit()) CHECK(std::fabs(L(a.t64) - best) <= 1e-12L * (1 + std::fabs(best)));
    ++compared;
  }
  CHECK(compared > 1500);
}
