// Tests of the sphere oracle: hand-computed exact answers, the sample suite, and the filter
// against the exact path on random and adversarial cases.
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
#include "isect/fuzz/generators.hpp"
#include "isect/oracle.hpp"
#include "isect/oracle_families.hpp"

using namespace isect;
using isect::oracle::Answer;
using isect::oracle::Class;

namespace {

const float kInf = HUGE_VALF;

Ray<float> ray(float ox, float oy, float oz, float dx, float dy, float dz, float tmin = 0,
               float tmax = kInf) {
  return Ray<float>{{ox, oy, oz}, {dx, dy, dz}, tmin, tmax};
}
Sphere<float> sph(float cx, float cy, float cz, float r) { return Sphere<float>{{cx, cy, cz}, r}; }

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, 8) == 0; }

// p + s*sqrt(D) at 4000 bits, rounded to float / double: an independent reference for values that
// are nowhere near a rounding midpoint (simple quadratic irrationals are not).
struct Ref {
  float f;
  double d;
};
Ref ref_root(double p, double s, double D) {
  mpfr_t x, y;
  mpfr_init2(x, 4000);
  mpfr_init2(y, 4000);
  mpfr_set_d(x, D, MPFR_RNDN);
  mpfr_sqrt(x, x, MPFR_RNDN);
  mpfr_set_d(y, s, MPFR_RNDN);
  mpfr_mul(x, x, y, MPFR_RNDN);
  mpfr_set_d(y, p, MPFR_RNDN);
  mpfr_add(x, x, y, MPFR_RNDN);
  Ref r{mpfr_get_flt(x, MPFR_RNDN), mpfr_get_d(x, MPFR_RNDN)};
  mpfr_clear(x);
  mpfr_clear(y);
  return r;
}

void check_same(const Answer& a, const Answer& b) {
  CHECK(a.cls == b.cls);
  CHECK(same_bits(a.t32, b.t32));
}

}  // namespace

TEST_CASE("sphere_exact: a ray tangent to the sphere is a boundary hit at the tangent point") {
  const Answer a = oracle::sphere_exact(ray(1, 0, -5, 0, 0, 1), sph(0, 0, 0, 1));
  CHECK(a.cls == Class::boundary);
  CHECK(a.t32 == 5.0f);
  CHECK(a.t64 == 5.0);
  // One ulp of radius more or less: a proper hit, or a miss.
  CHECK(oracle::sphere_exact(ray(1, 0, -5, 0, 0, 1), sph(0, 0, 0, std::nextafter(1.0f, 2.0f))).cls ==
        Class::interior);
  CHECK(oracle::sphere_exact(ray(1, 0, -5, 0, 0, 1), sph(0, 0, 0, std::nextafter(1.0f, 0.0f))).cls ==
        Class::miss);
  // Tangent with an irrational-looking geometry: c = (3,4,0), r = 5 seen along x from (0,0,-1)...
  // the ray (0,0,z) has distance 5 from c: tangent at z = 0, t = 1 with d = (0,0,1).
  const Answer b = oracle::sphere_exact(ray(0, 0, -1, 0, 0, 1), sph(3, 4, 0, 5));
  CHECK(b.cls == Class::boundary);
  CHECK(b.t32 == 1.0f);
}

TEST_CASE("sphere_exact: an origin inside the sphere hits the exit root") {
  Answer a = oracle::sphere_exact(ray(0, 0, 0, 0, 0, 1), sph(0, 0, 0, 2));
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 2.0f);
  a = oracle::sphere_exact(ray(0, 0, 0, 0, 0, 0.5f), sph(0, 0, 0, 2));  // t in units of d
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 4.0f);
  // Off-centre: o = (0.5, 0, 0), along z: exit at t = sqrt(4 - 0.25) = sqrt(3.75).
  a = oracle::sphere_exact(ray(0.5f, 0, 0, 0, 0, 1), sph(0, 0, 0, 2));
  const Ref r = ref_root(0, 1, 3.75);
  CHECK(a.cls == Class::interior);
  CHECK(same_bits(a.t32, r.f));
  CHECK(same_bits(a.t64, r.d));
}

TEST_CASE("sphere_exact: an origin on the surface hits at t = tmin = 0 (boundary)") {
  // Inward: roots 0 and 2; outward: roots -2 and 0. Both first hits are t = 0 = tmin.
  Answer a = oracle::sphere_exact(ray(0, 0, -1, 0, 0, 1), sph(0, 0, 0, 1));
  CHECK(a.cls == Class::boundary);
  CHECK(same_bits(a.t32, 0.0f));
  a = oracle::sphere_exact(ray(0, 0, -1, 0, 0, -1), sph(0, 0, 0, 1));
  CHECK(a.cls == Class::boundary);
  CHECK(same_bits(a.t32, 0.0f));
  // With tmin just above 0: inward reaches the far side, outward misses.
  a = oracle::sphere_exact(ray(0, 0, -1, 0, 0, 1, 0x1p-20f), sph(0, 0, 0, 1));
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 2.0f);
  CHECK(oracle::sphere_exact(ray(0, 0, -1, 0, 0, -1, 0x1p-20f), sph(0, 0, 0, 1)).cls == Class::miss);
  // With tmin < 0 the hit at t = 0 is interior, and its t is +0 exactly, also through the filter
  // (whose enclosure of 0 straddles -0 and +0).
  for (unsigned need : {unsigned(oracle::kT32), unsigned(oracle::kAll)}) {
    a = oracle::sphere(ray(0, 0, -1, 0, 0, -1, -1), sph(0, 0, 0, 1), need);
    CHECK(a.cls == Class::interior);
    CHECK(same_bits(a.t32, 0.0f));
    a = oracle::sphere(ray(0, 0, -1, 0, 0, 1, -1), sph(0, 0, 0, 1), need);
    CHECK(a.cls == Class::interior);
    CHECK(same_bits(a.t32, 0.0f));
  }
}

TEST_CASE("sphere_exact: t equal to tmin or tmax exactly is a boundary hit") {
  const Sphere<float> s = sph(0, 0, 0, 1);  // roots 4 and 6 from z = -5
  Answer a = oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 0, 4), s);
  CHECK(a.cls == Class::boundary);
  CHECK(a.t32 == 4.0f);
  a = oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 4, kInf), s);
  CHECK(a.cls == Class::boundary);
  CHECK(a.t32 == 4.0f);
  a = oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 4.5f, kInf), s);
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == 6.0f);
  a = oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 6, 6), s);
  CHECK(a.cls == Class::boundary);
  CHECK(a.t32 == 6.0f);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 0, 3.5f), s).cls == Class::miss);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 6.5f, kInf), s).cls == Class::miss);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 5, 4), s).cls == Class::miss);  // empty range
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 0, 0x1.fffffep+127f), s).t32 == 4.0f);
}

TEST_CASE("sphere_exact: an irrational first root is correctly rounded to float and double") {
  // o = (0.5, 0, -3), d = z: roots 3 -+ sqrt(0.75).
  const Answer a = oracle::sphere_exact(ray(0.5f, 0, -3, 0, 0, 1), sph(0, 0, 0, 1));
  const Ref r = ref_root(3, -1, 0.75);
  CHECK(a.cls == Class::interior);
  CHECK(same_bits(a.t32, r.f));
  CHECK(same_bits(a.t64, r.d));
  // A non-unit direction: d = (0, 0, 3): t = (3 - sqrt(0.75)) / 3 = 1 - sqrt(0.75)/3 = 1 - sqrt(1/12).
  const Answer b = oracle::sphere_exact(ray(0.5f, 0, -3, 0, 0, 3), sph(0, 0, 0, 1));
  // 1/12 is not a double: evaluate sqrt(1/12) = sqrt(3)/6 at 4000 bits instead.
  mpfr_t x;
  mpfr_init2(x, 4000);
  mpfr_sqrt_ui(x, 3, MPFR_RNDN);
  mpfr_div_ui(x, x, 6, MPFR_RNDN);
  mpfr_ui_sub(x, 1, x, MPFR_RNDN);
  CHECK(same_bits(b.t32, mpfr_get_flt(x, MPFR_RNDN)));
  CHECK(same_bits(b.t64, mpfr_get_d(x, MPFR_RNDN)));
  mpfr_clear(x);
}

TEST_CASE("sphere_exact: NaN, infinite and negative inputs are invalid, r = 0 is a point") {
  const Sphere<float> s = sph(0, 0, 0, 1);
  const float nan = std::nanf("");
  CHECK(oracle::sphere_exact(ray(nan, 0, -5, 0, 0, 1), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, kInf, 1), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 0), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, -kInf, kInf), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 0, nan), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1, 0, -kInf), s).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, 0, 0, -1)).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, 0, 0, nan)).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, 0, 0, kInf)).cls == Class::invalid);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, kInf, 0, 1)).cls == Class::invalid);
  // The filtered entry point agrees without running the exact path.
  CHECK(oracle::sphere(ray(nan, 0, -5, 0, 0, 1), s).cls == Class::invalid);
  // r = 0: the ray through the centre touches it (a double root), any other ray misses.
  Answer a = oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, 0, 0, 0));
  CHECK(a.cls == Class::boundary);
  CHECK(a.t32 == 5.0f);
  CHECK(oracle::sphere_exact(ray(0x1p-100f, 0, -5, 0, 0, 1), sph(0, 0, 0, 0)).cls == Class::miss);
  CHECK(oracle::sphere_exact(ray(0, 0, -5, 0, 0, 1), sph(0, 0, 0, -0.0f)).cls == Class::boundary);
}

TEST_CASE("sphere_exact: the sample suite matches its independent answers exactly") {
  const auto rows = io::read_case_file(ISECT_TEST_DATA "/cases/sphere.csv", Primitive::sphere);
  const auto expected = io::read_expected_file(ISECT_TEST_DATA "/cases/sphere.expected.csv");
  std::map<std::string, io::Expected> by_id;
  for (const auto& e : expected) by_id[e.id] = e;
  REQUIRE(rows.size() == expected.size());
  REQUIRE(!rows.empty());
  for (const auto& row : rows) {
    INFO("case " << row.id << " (line " << row.line << ")");
    REQUIRE(by_id.count(row.id) == 1);
    const io::Expected& e = by_id[row.id];
    const Answer a = oracle::sphere_exact(io::ray_of(row), io::sphere_of(row));
    CHECK(std::string(oracle::class_name(a.cls)) == e.cls);
    CHECK(a.hit() == e.has_t);
    if (e.has_t) CHECK(same_bits(a.t32, e.t));
    const Answer f = oracle::sphere(io::ray_of(row), io::sphere_of(row), oracle::kT32);
    check_same(f, a);
  }
}

namespace {

// Random and adversarial sphere cases (float inputs).
struct SphereGen {
  std::mt19937_64 rng;
  explicit SphereGen(std::uint64_t seed) : rng(seed) {}
  float uni(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  vec3<float> unit() {
    for (;;) {
      vec3<float> v{uni(-1, 1), uni(-1, 1), uni(-1, 1)};
      float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      if (l > 0.1f && l <= 1) return v / l;
    }
  }
  // The ray aims at a random point near the sphere; scale moves everything (far, huge, tiny).
  void make(int family, Ray<float>* r, Sphere<float>* s) {
    const float scale = family == 2 ? 1e30f : family == 3 ? 1e-30f : family == 8 ? 1e37f : family == 9 ? 1e-41f : 1.0f;
    s->c = vec3<float>{uni(-1, 1), uni(-1, 1), uni(-1, 1)} * scale;
    s->r = uni(0.1f, 1) * scale;
    r->tmin = 0;
    r->tmax = kInf;
    vec3<float> target = s->c + unit() * (s->r * uni(0, 1.2f));
    if (family == 1) {  // far: 1e5 radii away
      r->o = s->c + unit() * (s->r * 1e5f);
    } else if (family == 4) {  // origin on (the float rounding of a point on) the surface
      r->o = s->c + unit() * s->r;
    } else {
      r->o = s->c + unit() * (s->r * uni(1.5f, 4));
    }
    r->d = target - r->o;
    if (family == 5) {  // near-tangent: the radius is the distance to the ray line, rounded
      glm::dvec3 f = glm::dvec3(r->o) - glm::dvec3(s->c), d = glm::dvec3(r->d);
      glm::dvec3 c = glm::cross(f, d);
      double dist = std::sqrt(glm::dot(c, c) / glm::dot(d, d));
      s->r = static_cast<float>(dist);
      int k = static_cast<int>(rng() % 5) - 2;  // nudge by up to 2 ulps
      for (; k > 0; --k) s->r = std::nextafter(s->r, kInf);
      for (; k < 0; ++k) s->r = std::nextafter(s->r, 0.0f);
    }
    if (family == 7) {  // exactly tangent: dyadic centre and radius, offset along a (4,-3,0)-like normal
      auto dyadic = [&](int lo, int hi) { return float(std::uniform_int_distribution<int>(lo, hi)(rng)) / 1024; };
      s->c = vec3<float>{dyadic(-1024, 1024), dyadic(-1024, 1024), dyadic(-1024, 1024)};
      const float k = dyadic(1, 1024);
      s->r = 5 * k;
      const int axis = int(rng() % 3);
      vec3<float> d{0, 0, 0}, w{0, 0, 0};
      d[axis] = 3;
      d[(axis + 1) % 3] = 4;
      w[axis] = 4 * k;
      w[(axis + 1) % 3] = -3 * k;
      const float back = dyadic(1024, 8192);
      r->d = d * (rng() % 2 ? 1.0f : -1.0f);
      r->o = s->c + w - r->d * back;  // every operation exact: small dyadics
    }
    if (family == 6) {  // tmin/tmax placed at an exact (dyadic) root
      auto dyadic = [&](int lo, int hi) { return float(std::uniform_int_distribution<int>(lo, hi)(rng)) / 1024; };
      s->c = vec3<float>{dyadic(-1024, 1024), dyadic(-1024, 1024), dyadic(-1024, 1024)};
      s->r = dyadic(1, 1024);
      vec3<float> d{0, 0, 0};
      d[int(rng() % 3)] = rng() % 2 ? 1.0f : -1.0f;
      r->d = d;
      r->o = s->c - d * dyadic(-2048, 4096);
      r->tmin = 0;
      r->tmax = kInf;
      Answer a = oracle::sphere_exact(*r, *s);
      if (a.hit()) {
        if (rng() % 2) r->tmax = a.t32; else r->tmin = a.t32;
      }
    }
  }
};

}  // namespace

TEST_CASE("sphere: the filter equals the exact path on random and adversarial cases") {
  SphereGen gen(12345);
  const char* names[] = {"random",       "far",          "huge",    "tiny",      "on-surface",
                         "near-tangent", "at-range-end", "tangent", "near-max", "subnormal"};
  for (int family = 0; family < 10; ++family) {
    oracle::reset_stats();
    int hits = 0, boundary = 0, cases = 1500;
    for (int i = 0; i < cases; ++i) {
      Ray<float> r;
      Sphere<float> s;
      gen.make(family, &r, &s);
      INFO(names[family] << " case " << i);
      const Answer e = oracle::sphere_exact(r, s);
      const Answer f = oracle::sphere(r, s, oracle::kT32);
      check_same(f, e);
      if (e.cls == Class::boundary) ++boundary;
      if (e.hit()) {
        ++hits;
        CHECK(e.t32 >= r.tmin);
        CHECK(e.t32 <= r.tmax);
      }
      CHECK(oracle::sphere(r, s, oracle::kClassOnly).cls == e.cls);
      // Full answers through the filtered entry point are the exact ones (the interval filter
      // never answers kF64; the exact stage or the GMP path does).
      const Answer g = oracle::sphere(r, s, oracle::kAll);
      check_same(g, e);
      CHECK(same_bits(g.t64, e.t64));
    }
    const oracle::Stats st = oracle::stats();
    INFO(names[family] << ": " << hits << " hits, " << st.exact_stage << " exact-stage answers, "
                       << st.fallbacks << " fallbacks of " << st.calls);
    CHECK(st.calls == std::uint64_t(3 * cases));
    CHECK(st.exact_stage >= std::uint64_t(cases) - st.fallbacks);  // every kAll call gets past the filter
    if (family <= 3 || family == 8) CHECK(hits > cases / 10);
    if (family == 9) CHECK(hits > 0);  // subnormal inputs: coarse, but still hits
    // On plain random cases the interval filter answers nearly everything asked without kF64.
    if (family == 0 || family == 2 || family == 3)
      CHECK(st.exact_stage + st.fallbacks - cases < std::uint64_t(cases / 20));
    if (family == 6) CHECK(boundary == hits);  // t == tmin or tmax exactly
    if (family == 6) CHECK(hits > cases / 2);
    // Exact tangents (an exact zero discriminant, the interval filter's point [0, 0]) are decided
    // by the filter, as boundary hits equal to the exact path's (check_same above); only the kAll
    // calls go on.
    if (family == 7) CHECK(st.exact_stage + st.fallbacks == std::uint64_t(cases));
    if (family == 7) CHECK(boundary == cases);
  }
}

TEST_CASE("sphere_exact: t agrees with a direct 4000-bit evaluation on random hits") {
  SphereGen gen(777);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    Ray<float> r;
    Sphere<float> s;
    gen.make(0, &r, &s);
    const Answer a = oracle::sphere_exact(r, s);
    if (!a.hit()) continue;
    // Exact coefficients, then t = (-b -+ sqrt(D)) / a at 4000 bits.
    mpq_class fx = mpq_class(double(r.o.x)) - double(s.c.x), fy = mpq_class(double(r.o.y)) - double(s.c.y),
              fz = mpq_class(double(r.o.z)) - double(s.c.z);
    mpq_class dx = double(r.d.x), dy = double(r.d.y), dz = double(r.d.z), rr = double(s.r);
    mpq_class A = dx * dx + dy * dy + dz * dz, B = fx * dx + fy * dy + fz * dz;
    mpq_class C = fx * fx + fy * fy + fz * fz - rr * rr, D = B * B - A * C;
    mpfr_t x, y;
    mpfr_init2(x, 4000);
    mpfr_init2(y, 4000);
    mpfr_set_q(x, D.get_mpq_t(), MPFR_RNDN);
    mpfr_sqrt(x, x, MPFR_RNDN);
    if (sgn(C) > 0) mpfr_neg(x, x, MPFR_RNDN);  // outside: the near root; inside: the far one
    mpq_class mb = -B;
    mpfr_set_q(y, mb.get_mpq_t(), MPFR_RNDN);
    mpfr_add(x, x, y, MPFR_RNDN);
    mpfr_set_q(y, A.get_mpq_t(), MPFR_RNDN);
    mpfr_div(x, x, y, MPFR_RNDN);
    INFO("case " << i);
    CHECK(same_bits(a.t32, mpfr_get_flt(x, MPFR_RNDN)));
    CHECK(same_bits(a.t64, mpfr_get_d(x, MPFR_RNDN)));
    mpfr_clear(x);
    mpfr_clear(y);
    ++checked;
  }
  CHECK(checked > 50);
}

// The interval filter at the edge where its outward steps and its certainty tests matter: rays
// along +x past a sphere at the origin with D = r^2 - fy^2 - fz^2 within a few double ulps of zero
// (either sign, or zero), built from floats r, fz = r - k ulps and fy = the float nearest
// sqrt(r^2 - fz^2) (fz^2 + fy^2 then needs more than 53 bits: its double sum is rounded, and the
// computed D can land on either side of zero unless the sum's enclosure is stepped outward).
TEST_CASE("sphere: near-tangent rays with a discriminant within rounding of zero equal the exact path",
          "[sphere][margin]") {
  std::mt19937_64 g(0x7A9u);
  std::uniform_real_distribution<float> one_two(1.0f, 2.0f);
  int found_neg = 0, found_pos = 0, found_zero = 0;
  for (int i = 0; i < 4000000 && (found_neg < 40 || found_pos < 40); ++i) {
    const float r = one_two(g);
    std::uint32_t bits;
    std::memcpy(&bits, &r, 4);
    bits -= 1 + std::uint32_t(g() % 2000);  // fz: 1..2000 ulps below r
    float fz;
    std::memcpy(&fz, &bits, 4);
    const double target = double(r) * r - double(fz) * fz;  // exact: Sterbenz
    const float fy = float(std::sqrt(target));
    const double D = target - double(fy) * fy;  // exact (both near r^2 - fz^2)
    if (std::fabs(D) > 0x1p-51 * double(r) * r) continue;  // not within a few ulps of zero
    if (D < 0) ++found_neg;
    else if (D > 0) ++found_pos;
    else ++found_zero;
    const Ray<float> ray{{-10.0f, fy, fz}, {1, 0, 0}, 0.0f, kInf};
    const Sphere<float> s{{0, 0, 0}, r};
    const Answer e = oracle::sphere_exact(ray, s);
    INFO(std::hexfloat << "r " << r << " fy " << fy << " fz " << fz << " D " << D);
    REQUIRE(e.cls == (D < 0 ? Class::miss : D == 0 ? Class::boundary : Class::interior));
    for (unsigned need : {unsigned(oracle::kClassOnly), unsigned(oracle::kT32)}) {
      const Answer f = oracle::sphere(ray, s, need);
      CHECK(f.cls == e.cls);
      if (need == oracle::kT32) CHECK(same_bits(f.t32, e.t32));
    }
  }
  CHECK(found_neg >= 40);
  CHECK(found_pos >= 40);
}

// The filter's answer for one call, and whether it came without exact arithmetic.
struct Filtered {
  Answer a;
  bool by_filter;
};
Filtered filtered_t32(const Ray<float>& r, const Sphere<float>& s) {
  oracle::reset_stats();
  const Answer a = oracle::sphere(r, s, oracle::kT32);
  const oracle::Stats st = oracle::stats();
  return {a, st.exact_stage == 0 && st.fallbacks == 0};
}

// docs/oracle-filter.md, "Sphere filter: subnormal directions": a ray x = -1 along y, tangent to
// the unit sphere, whose direction gets an x component L = 0x1.fffffp-127 (a float32 subnormal,
// the largest multiple of 4 ulps below 2^-126), from o = (-1, e, 0) with e = -+0.75 L:
// D = L^2 - 2 e L - e^2 L^2 (exactly), 2.5 L^2 > 0 (a hit at t = (1.75 - sqrt 2.5) L) or -0.5 L^2 < 0
// (a miss). The direct D's enclosure is 2^-52 wide and straddles 0; the split decides both, and
// with X.Y counted once (not twice) both answers would be wrong.
TEST_CASE("sphere: a tangent ray turned by a subnormal direction component is decided by the filter",
          "[sphere][margin]") {
  const float L = 0x1.fffffp-127f;
  const Sphere<float> s{{0, 0, 0}, 1};
  for (float e : {-0.75f * L, 0.75f * L}) {
    REQUIRE(e == std::ldexp(std::ldexp(double(L), 149) * 0.75 * (e < 0 ? -1 : 1), -149));  // exact
    const Ray<float> ray{{-1, e, 0}, {L, 1, 0}, 0.0f, kInf};
    const Answer x = oracle::sphere_exact(ray, s);
    REQUIRE(x.cls == (e < 0 ? Class::interior : Class::miss));
    const Filtered f = filtered_t32(ray, s);
    INFO(std::hexfloat << "e " << e << " exact t " << x.t32 << " filter t " << f.a.t32);
    CHECK(f.by_filter);
    check_same(f.a, x);
    if (e < 0) CHECK(std::fabs(double(x.t32) / L - (1.75 - std::sqrt(2.5))) < 1e-5);
  }
}

// docs/oracle-filter.md, "Sphere filter: the near root": a ray straight down onto the top of a
// sphere of radius R = 2^23 + 1 centred at (0, -R, 0) from height h = 3 2^-40, whose o - c = R + h
// rounds to R (TwoSum's error e = h): cc = 2 R h + h^2 (from the 2 g e term alone), and the hit is
// at t = h exactly. The direct cc's enclosure straddles 0; the tight one gives h, and without the
// factor 2 it would give h / 2.
TEST_CASE("sphere: an origin just above a huge sphere, o - c inexact, is decided by the filter", "[sphere][margin]") {
  const float R = 8388609.0f, h = 0x3p-40f;
  const Sphere<float> s{{0, -R, 0}, R};
  REQUIRE(double(h) - double(-R) == double(R));  // o - c rounds: the TwoSum error is h
  const Ray<float> ray{{0, h, 0}, {0, -1, 0}, 0.0f, kInf};
  const Answer x = oracle::sphere_exact(ray, s);
  REQUIRE(x.cls == Class::interior);
  REQUIRE(x.t32 == h);
  const Filtered f = filtered_t32(ray, s);
  CHECK(f.by_filter);
  check_same(f.a, x);
}

// Issue 15's target: the filter alone (no exact stage, no GMP) decides at least 90% of every sphere
// family asked for t32, the benchmark's (`isect bench oracle`) and the campaigns' (`isect fuzz
// sphere`), and every answer is the exact path's.
TEST_CASE("sphere: the filter decides at least 90% of every family, as the exact path does", "[sphere][rate]") {
  const int n = 3000;
  auto run = [&](const std::string& name, auto&& make) {
    int undecided = 0;
    for (int i = 0; i < n; ++i) {
      Ray<float> r;
      Sphere<float> s;
      make(i, r, s);
      const Filtered f = filtered_t32(r, s);
      const Answer x = oracle::sphere_exact(r, s);
      INFO(name << " case " << i);
      check_same(f.a, x);
      undecided += f.by_filter ? 0 : 1;
    }
    INFO(name << ": " << undecided << " of " << n << " past the filter");
    CHECK(undecided <= n / 10);
  };
  for (const std::string fam : {"random", "grazing", "tangent"}) {
    const auto cases = oracle::make_sphere_cases(fam, std::size_t(n), 1);
    run("bench " + fam, [&](int i, Ray<float>& r, Sphere<float>& s) {
      r = cases[std::size_t(i)].ray;
      s = cases[std::size_t(i)].sphere;
    });
  }
  const auto& names = fuzz::family_names(Primitive::sphere);
  for (int fi = 0; fi < int(names.size()); ++fi)
    run("campaign " + names[std::size_t(fi)], [&](int i, Ray<float>& r, Sphere<float>& s) {
      fuzz::SphereCase c;
      fuzz::generate(fi, 1, std::uint64_t(i), c);
      r = c.ray;
      s = c.sphere;
    });
}

// The bounded-error stage (docs/oracle-filter.md, "Sphere filter: the bounded-error stage") where
// its error bounds matter: origins within 2^-8..2^-60 (relative) of the surface, outside or inside
// (cc cancels), rays within as much of a tangent (D cancels), far spheres (f x d cancels), rays
// nearly perpendicular to o - c (b cancels), near the surface and tangential (both), with t at all scales and tmax sometimes just around
// the hit. Every answer must be the exact path's; the stage must decide a good share of each kind
// (so the cases test it, not the interval filter behind it).
TEST_CASE("sphere: the bounded-error stage equals the exact path where its bounds are tight", "[sphere][margin]") {
  std::mt19937_64 g(0x5F3u);
  std::uniform_real_distribution<double> U(-1, 1), P(0, 1);
  auto unit = [&] {
    for (;;) {
      const glm::dvec3 v(U(g), U(g), U(g));
      const double l = glm::length(v);
      if (l > 0.1 && l < 1) return v / l;
    }
  };
  auto f3 = [](glm::dvec3 v) { return vec3<float>(float(v.x), float(v.y), float(v.z)); };
  const char* kinds[] = {"near surface, outside", "near surface, inside", "near tangent", "far", "b near 0",
                         "near surface, tangential", "far, near tangent"};
  for (int kind = 0; kind < 7; ++kind) {
    int decided = 0, hits = 0;
    const int n = 6000;
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 c(U(g), U(g), U(g));
      const double r = std::ldexp(1.0 + P(g), int(g() % 8) - 4);
      const double eps = std::ldexp(1.0 + P(g), -int(8 + g() % 53));
      const glm::dvec3 nrm = unit();
      Sphere<float> s{f3(c), float(r)};
      glm::dvec3 o, d;
      if (kind == 0 || kind == 1) {
        o = glm::dvec3(s.c) + double(s.r) * (1 + (kind == 0 ? eps : -eps)) * nrm;
        d = kind == 0 ? -nrm + 0.9 * unit() : unit();
      } else if (kind == 2) {
        const glm::dvec3 dir = unit(), side = glm::normalize(glm::cross(dir, unit()));
        const glm::dvec3 target = glm::dvec3(s.c) + double(s.r) * (1 + (g() % 2 ? eps : -eps)) * side;
        o = target - (2 + 3 * P(g)) * r * dir;
        d = dir;
      } else if (kind == 3) {
        s.c = f3(std::pow(10.0, 3 + 4 * P(g)) * nrm);
        s.r = float(std::pow(10.0, -2 + 2 * P(g)));
        o = glm::dvec3(U(g), U(g), U(g));
        d = glm::dvec3(s.c) + 1.2 * double(s.r) * glm::dvec3(U(g), U(g), U(g)) - o;
      } else if (kind == 6) {
        // A float ray past a far centre, and r the float nearest its distance from the line (in
        // long double, good to ~2^-34 here) or one float off: D is within ~2^-23 of a r^2, below
        // the cross products' rounding (|o - c| / r ~ 2^20..2^30 times u).
        s.c = f3(std::pow(10.0, 3 + 4 * P(g)) * nrm);
        o = glm::dvec3(f3(glm::dvec3(U(g), U(g), U(g))));
        const glm::dvec3 side = glm::normalize(glm::cross(glm::dvec3(s.c) - o, unit()));
        d = glm::dvec3(f3(glm::dvec3(s.c) + std::pow(10.0, -2 + 2 * P(g)) * side - o));
        long double F[3], Dv[3];
        for (int k = 0; k < 3; ++k) {
          F[k] = (long double)o[k] - (long double)s.c[k];
          Dv[k] = (long double)d[k];
        }
        const long double X = F[1] * Dv[2] - F[2] * Dv[1], Y = F[2] * Dv[0] - F[0] * Dv[2],
                          Z = F[0] * Dv[1] - F[1] * Dv[0];
        const long double dist = std::sqrt((X * X + Y * Y + Z * Z) / (Dv[0] * Dv[0] + Dv[1] * Dv[1] + Dv[2] * Dv[2]));
        s.r = float(dist);
        const int k = int(g() % 3);
        if (k) s.r = std::nextafter(s.r, k == 1 ? 0.0f : kInf);
      } else if (kind == 4) {
        o = glm::dvec3(s.c) + (1.5 + P(g)) * r * nrm;
        d = glm::normalize(glm::cross(nrm, unit())) + eps * U(g) * nrm;
      } else {
        o = glm::dvec3(s.c) + double(s.r) * (1 + eps * U(g)) * nrm;
        d = glm::normalize(glm::cross(nrm, unit())) + std::ldexp(U(g), -int(g() % 40)) * nrm;
      }
      Ray<float> ray{f3(o), f3(d), 0.0f, kInf};
      if (g() % 4 == 0) ray.tmin = float(std::ldexp(P(g), -int(g() % 30)));
      const Answer x = oracle::sphere_exact(ray, s);
      if (x.hit() && g() % 3 == 0) {  // tmax next to the hit: on it, one float below or above
        const int k = int(g() % 3);
        ray.tmax = k == 0 ? x.t32 : k == 1 ? std::nextafter(x.t32, 0.0f) : std::nextafter(x.t32, kInf);
      }
      const Answer e = oracle::sphere_exact(ray, s);
      const Filtered f = filtered_t32(ray, s);
      INFO(kinds[kind] << " case " << i << std::hexfloat << ": o " << ray.o.x << " " << ray.o.y << " " << ray.o.z
                       << " d " << ray.d.x << " " << ray.d.y << " " << ray.d.z << " tmin " << ray.tmin << " tmax "
                       << ray.tmax << " c " << s.c.x << " " << s.c.y << " " << s.c.z << " r " << s.r);
      check_same(f.a, e);
      CHECK(oracle::sphere(ray, s, oracle::kClassOnly).cls == e.cls);
      decided += f.by_filter ? 1 : 0;
      hits += e.hit() ? 1 : 0;
    }
    INFO(kinds[kind] << ": " << decided << " decided by the filters, " << hits << " hits of " << n);
    CHECK(decided > n / 2);
  }
}

// The bounded-error stage's domain: with tmin < 0 a ray leaving an outside origin can hit behind it
// (t = -3 here, then -1), which the stage's "outside and away: both roots below tmin >= 0" would call a
// miss; inside, the near root (t = -1) is in range too.
TEST_CASE("sphere: a negative tmin takes hits behind the origin", "[sphere][margin]") {
  const Sphere<float> s{{0, 0, 0}, 1};
  const Ray<float> out{{2, 0, 0}, {1, 0, 0}, -10.0f, kInf};
  const Answer a = oracle::sphere(out, s, oracle::kT32);
  CHECK(a.cls == Class::interior);
  CHECK(a.t32 == -3.0f);
  const Ray<float> in{{0, 0, 0}, {1, 0, 0}, -10.0f, kInf};
  const Answer b = oracle::sphere(in, s, oracle::kT32);
  CHECK(b.cls == Class::interior);
  CHECK(b.t32 == -1.0f);
  check_same(a, oracle::sphere_exact(out, s));
  check_same(b, oracle::sphere_exact(in, s));
}
