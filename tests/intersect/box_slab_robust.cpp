// box::slab_robust: never a false miss. Every case is judged by an exact rational check written
// here (error-free transformations in double, exact for float inputs), over random and adversarial
// families: rays through edges and corners, flat boxes, far boxes, origins on slab planes, ±0 and
// subnormal direction components, coordinates near the largest float, tmin/tmax at the entry.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "isect/box_slab.hpp"
#include "isect/box_slab_naive.hpp"
#include "isect/box_slab_robust.hpp"
#include "isect/box_slab_robust_accurate.hpp"
#include "isect/fp.hpp"
#include "intersect/box_widening_cases.hpp"
#include "intersect/test_rng.hpp"

using namespace isect;

namespace {

// ---- Exact arithmetic on float inputs --------------------------------------------------------
// Every float is a double exactly. two_sum and two_prod (with std::fma) are error-free in
// round-to-nearest as long as nothing overflows and the error of a product is not below the
// double subnormal range: our magnitudes are <= 2^129 * 2^128 and every non-zero term is
// >= 2^-149 * 2^-149 * 2^-53, far inside double's range.
void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}
void two_prod(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// An exact sum of up to 16 doubles (Shewchuk's Grow-Expansion: each new term is added with
// two_sum along a non-overlapping expansion); its sign is the sign of the largest non-zero part.
struct Expansion {
  std::array<double, 17> h{};
  int n = 0;
  void add(double b) {
    double q = b;
    for (int i = 0; i < n; ++i) {
      double s, e;
      two_sum(q, h[i], s, e);
      h[i] = e;
      q = s;
    }
    h[n++] = q;
  }
  int sign() const {
    for (int i = n - 1; i >= 0; --i)
      if (h[i] != 0) return h[i] > 0 ? 1 : -1;
    return 0;
  }
};

// The exact rational p / q with p = a - b (a, b floats, kept exactly as s + e) and q a non-zero
// float (q = 1 for tmin, tmax).
struct Frac {
  double s, e, q;
};
Frac frac(float a, float b, float q) {
  Frac f;
  two_sum(double(a), -double(b), f.s, f.e);
  f.q = q;
  return f;
}

// x <= y exactly: p1/q1 <= p2/q2  <=>  sign(p1 q2 - p2 q1) * sign(q1 q2) <= 0.
bool leq(const Frac& x, const Frac& y) {
  Expansion ex;
  double p, e;
  two_prod(x.s, y.q, p, e); ex.add(p); ex.add(e);
  two_prod(x.e, y.q, p, e); ex.add(p); ex.add(e);
  two_prod(-y.s, x.q, p, e); ex.add(p); ex.add(e);
  two_prod(-y.e, x.q, p, e); ex.add(p); ex.add(e);
  const int sq = ((x.q > 0) == (y.q > 0)) ? 1 : -1;
  return ex.sign() * sq <= 0;
}

// Does the closed box meet {o + t d : tmin <= t <= tmax} in exact arithmetic?
bool exact_hit(const Ray<float>& r, const Box<float>& b) {
  std::vector<Frac> enter{frac(r.tmin, 0.0f, 1.0f)}, leave;
  if (std::isfinite(r.tmax)) leave.push_back(frac(r.tmax, 0.0f, 1.0f));
  for (int i = 0; i < 3; ++i) {
    if (!(b.lo[i] <= b.hi[i])) return false;
    if (r.d[i] == 0.0f) {
      if (r.o[i] < b.lo[i] || r.o[i] > b.hi[i]) return false;
      continue;
    }
    const Frac fl = frac(b.lo[i], r.o[i], r.d[i]), fh = frac(b.hi[i], r.o[i], r.d[i]);
    enter.push_back(r.d[i] > 0 ? fl : fh);
    leave.push_back(r.d[i] > 0 ? fh : fl);
  }
  for (const Frac& a : enter)
    for (const Frac& z : leave)
      if (!leq(a, z)) return false;
  return true;
}

// ---- Case generation ---------------------------------------------------------------------------
using Rng = isect::test::SplitMix;

struct Case {
  Ray<float> r;
  Box<float> b;
};

float fmax_f() { return std::numeric_limits<float>::max(); }

Box<float> random_box(Rng& g, double c, double ext) {
  Box<float> b;
  for (int i = 0; i < 3; ++i) {
    const float x = g.f(c - ext, c + ext), y = g.f(c - ext, c + ext);
    b.lo[i] = std::min(x, y);
    b.hi[i] = std::max(x, y);
  }
  return b;
}

vec3<float> random_dir(Rng& g) {
  vec3<float> d;
  do {
    for (int i = 0; i < 3; ++i) d[i] = g.f(-1, 1);
  } while (d.x == 0 && d.y == 0 && d.z == 0);
  return d;
}

// Origin = target - s d, rounded: the ray passes within rounding of the target point, on either
// side; the exact check decides which.
Ray<float> aim_at(Rng& g, const vec3<float>& target, const vec3<float>& d, double dist) {
  Ray<float> r;
  const float s = g.f(0.25 * dist, dist);
  for (int i = 0; i < 3; ++i) r.o[i] = target[i] - s * d[i];
  r.d = d;
  r.tmin = 0;
  r.tmax = fmax_f();
  return r;
}

// A point on an edge (two coordinates on box planes) or a corner (three), the rest inside.
vec3<float> edge_or_corner(Rng& g, const Box<float>& b, bool corner) {
  vec3<float> p;
  const int free_axis = corner ? -1 : g.below(3);
  for (int i = 0; i < 3; ++i)
    p[i] = (i == free_axis) ? g.f(b.lo[i], b.hi[i]) : (g.coin() ? b.lo[i] : b.hi[i]);
  return p;
}

std::vector<Case> family(const std::string& name, std::uint64_t seed, int n) {
  Rng g{seed};
  std::vector<Case> out;
  out.reserve(std::size_t(n));
  while (int(out.size()) < n) {
    Case c;
    if (name == "random") {
      c.b = random_box(g, 0, 2);
      c.r.o = {g.f(-4, 4), g.f(-4, 4), g.f(-4, 4)};
      for (int i = 0; i < 3; ++i) c.r.d[i] = g.f(c.b.lo[i] - 0.5, c.b.hi[i] + 0.5) - c.r.o[i];  // about half hit
      for (int i = 0; i < 3; ++i)
        if (g.below(8) == 0) c.r.d[i] = g.coin() ? 0.0f : -0.0f;
      c.r.tmin = 0;
      c.r.tmax = fmax_f();
    } else if (name == "edge" || name == "corner") {
      c.b = random_box(g, g.uniform(-2, 2), 2);
      // Named temporaries: the order of draws must not depend on argument evaluation order.
      const vec3<float> p = edge_or_corner(g, c.b, name == "corner");
      const vec3<float> d = random_dir(g);
      c.r = aim_at(g, p, d, 4);
    } else if (name == "flat") {
      c.b = random_box(g, 0, 1);
      const int k = g.below(3);
      c.b.hi[k] = c.b.lo[k];
      if (g.coin()) c.b.hi[(k + 1) % 3] = c.b.lo[(k + 1) % 3];
      vec3<float> p;
      for (int i = 0; i < 3; ++i) p[i] = g.f(c.b.lo[i], c.b.hi[i]);
      if (g.coin()) p = edge_or_corner(g, c.b, g.coin());
      c.r = aim_at(g, p, random_dir(g), 3);
    } else if (name == "far") {
      // Small boxes far from the origin (up to ~1e30) and far from each other's scale.
      const double scale = std::ldexp(1.0, 10 + g.below(90));
      Box<float> b;
      for (int i = 0; i < 3; ++i) {
        const float lo = g.f(-scale, scale);
        b.lo[i] = lo;
        float hi = lo;
        for (int k = g.below(6); k > 0; --k) hi = next_up(hi);  // a few ULPs wide
        if (g.coin()) hi = float(lo + std::fabs(lo) * g.uniform(0, 1e-5));
        b.hi[i] = std::max(lo, hi);
      }
      c.b = b;
      vec3<float> p = edge_or_corner(g, b, g.coin());
      if (g.coin())
        for (int i = 0; i < 3; ++i) p[i] = g.f(b.lo[i], b.hi[i]);
      const vec3<float> d = random_dir(g);
      if (g.coin()) {
        c.r = aim_at(g, p, d, scale);  // origin as far as the box
      } else {
        c.r = aim_at(g, p, d, 8);  // origin near the box, far from the world origin
      }
    } else if (name == "on_plane") {
      // The origin exactly on one or more slab planes; directions with ±0, tiny or normal parts.
      c.b = random_box(g, 0, 2);
      for (int i = 0; i < 3; ++i) {
        const int w = g.below(4);
        c.r.o[i] = w == 0 ? c.b.lo[i] : w == 1 ? c.b.hi[i] : g.f(c.b.lo[i] - 1, c.b.hi[i] + 1);
        const int v = g.below(5);
        const float sgn = g.coin() ? 1.0f : -1.0f;
        c.r.d[i] = v == 0 ? sgn * 0.0f
                   : v == 1 ? sgn * std::numeric_limits<float>::denorm_min() * float(1 + g.below(1000))
                            : g.f(-1, 1);
      }
      if (c.r.d.x == 0 && c.r.d.y == 0 && c.r.d.z == 0) continue;
      c.r.tmin = g.coin() ? 0.0f : -g.f(0, 2);
      c.r.tmax = g.coin() ? fmax_f() : g.f(0, 4);
    } else if (name == "extreme") {
      // Huge and tiny magnitudes: lo - o can overflow float, 1/d would overflow, t can be beyond
      // the float range, coordinates near ±FLT_MAX.
      const float M = fmax_f();
      auto pick = [&](void) -> float {
        switch (g.below(7)) {
          case 0: return g.coin() ? M : -M;
          case 1: return g.f(-1, 1) * M;
          case 2: return (g.coin() ? 1 : -1) * std::numeric_limits<float>::denorm_min() * float(1 + g.below(64));
          case 3: return 0.0f;
          case 4: return g.f(-1, 1) * 1e-30f;
          default: return g.f(-4, 4);
        }
      };
      for (int i = 0; i < 3; ++i) {
        const float x = pick(), y = pick();
        c.b.lo[i] = std::min(x, y);
        c.b.hi[i] = std::max(x, y);
        c.r.o[i] = g.coin() ? pick() : (g.coin() ? c.b.lo[i] : c.b.hi[i]);
        c.r.d[i] = pick();
      }
      if (c.r.d.x == 0 && c.r.d.y == 0 && c.r.d.z == 0) continue;
      c.r.tmin = g.coin() ? 0.0f : pick();
      c.r.tmax = g.coin() ? M : (g.coin() ? std::numeric_limits<float>::infinity() : pick());
      if (!(c.r.tmin <= c.r.tmax)) std::swap(c.r.tmin, c.r.tmax);
      if (!std::isfinite(c.r.tmin)) c.r.tmin = 0;
    } else if (name == "range_end") {
      // tmin or tmax placed at the exact entry/exit rounded to float, and one ULP either side.
      c.b = random_box(g, 0, 2);
      const vec3<float> p{g.f(c.b.lo.x, c.b.hi.x), g.f(c.b.lo.y, c.b.hi.y), g.f(c.b.lo.z, c.b.hi.z)};
      const vec3<float> d = random_dir(g);
      c.r = aim_at(g, p, d, 4);
      double tn = -INFINITY, tf = INFINITY;
      for (int i = 0; i < 3; ++i) {
        if (c.r.d[i] == 0) continue;
        double t0 = (double(c.b.lo[i]) - c.r.o[i]) / c.r.d[i], t1 = (double(c.b.hi[i]) - c.r.o[i]) / c.r.d[i];
        if (t0 > t1) std::swap(t0, t1);
        tn = std::max(tn, t0);
        tf = std::min(tf, t1);
      }
      if (!(tn <= tf) || tn < 0) continue;
      float v = g.coin() ? float(tn) : float(tf);
      const int k = g.below(3);
      if (k == 0) v = next_down(v);
      if (k == 1) v = next_up(v);
      if (g.coin()) {
        c.r.tmax = v;  // the segment ends at (about) the entry or the exit
      } else {
        c.r.tmin = v;  // the segment starts at (about) the entry or the exit
      }
    } else {
      FAIL("unknown family " << name);
    }
    if (c.r.d.x == 0 && c.r.d.y == 0 && c.r.d.z == 0) continue;  // not a ray
    out.push_back(c);
  }
  return out;
}

Ray<double> to_double(const Ray<float>& r) {
  return {vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
}
Box<double> to_double(const Box<float>& b) { return {vec3<double>(b.lo), vec3<double>(b.hi)}; }

}  // namespace

TEST_CASE("exact box check (test helper): agrees with hand-made cases", "[box][robust][helper]") {
  const Box<float> b{{0, 0, 0}, {1, 1, 1}};
  const float M = fmax_f();
  CHECK(exact_hit({{0.5f, 0.5f, -2}, {0, 0, 1}, 0, M}, b));
  CHECK_FALSE(exact_hit({{0.5f, 0.5f, -2}, {0, 0, 1}, 0, 1.5f}, b));
  CHECK(exact_hit({{0.5f, 0.5f, -2}, {0, 0, 1}, 0, 2}, b));  // touches at tmax
  CHECK(exact_hit({{0, -1, 0.5f}, {-0.0f, 1, 0}, 0, M}, b));  // in the face plane x = 0
  CHECK_FALSE(exact_hit({{-1e-30f, -1, 0.5f}, {0, 1, 0}, 0, M}, b));
  // Through the edge x = 1, y = 0 exactly: o + 2 d = (1, 0, 0.5).
  CHECK(exact_hit({{0, 1, 0.5f}, {0.5f, -0.5f, 0}, 0, M}, b));
  // Missing the corner (1,1,1) by the smallest float amount in x: exact miss.
  CHECK_FALSE(exact_hit({{next_up(1.0f), 2, 2}, {0, -1, -1}, 0, M}, b));
  // A ratio comparison needing more than double precision: entry x at (2^-30)/(1+2^-23) vs exit.
  const float e = 0x1p-23f;
  CHECK(exact_hit({{-0x1p-30f, 0.5f, 0.5f}, {1 + e, 0, 0}, 0, M}, b));
  // Box far away along a subnormal direction: exact hit at t ~ 2^149 (the exact check has no range).
  CHECK(exact_hit({{0.5f, 0.5f, -1}, {0, 0, std::numeric_limits<float>::denorm_min()}, 0,
                   std::numeric_limits<float>::infinity()}, b));
}

TEST_CASE("box::slab_robust: never a false miss on random and adversarial families (f32 and f64)",
          "[box][robust][property]") {
  const char* families[] = {"random", "edge", "corner", "flat", "far", "on_plane", "extreme", "range_end"};
  int total_exact_hits = 0, slab_false_misses = 0, naive_false_misses = 0;
  std::uint64_t seed = 0x5eed0001;
  for (const char* fam : families) {
    const auto cases = family(fam, seed++, 20000);
    int exact_hits = 0, false_hits = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Case& c = cases[k];
      const bool ex = exact_hit(c.r, c.b);
      const auto h32 = box::slab_robust(c.r, c.b);
      const auto h64 = box::slab_robust(to_double(c.r), to_double(c.b));
      // Output rules hold for every hit.
      for (const auto& [hit, t, te] : {std::tuple<bool, double, double>{h32.hit, h32.t, h32.t_exit},
                                       std::tuple<bool, double, double>{h64.hit, h64.t, h64.t_exit}}) {
        if (!hit) continue;
        REQUIRE(std::isfinite(t));
        REQUIRE_FALSE(std::isnan(te));
        REQUIRE(t >= double(c.r.tmin));
        REQUIRE(te <= double(c.r.tmax));
        REQUIRE(t <= te);
      }
      if (ex) {
        ++exact_hits;
        INFO("family " << fam << " case " << k << std::hexfloat << " o " << c.r.o.x << ' ' << c.r.o.y << ' '
                       << c.r.o.z << " d " << c.r.d.x << ' ' << c.r.d.y << ' ' << c.r.d.z << " t " << c.r.tmin
                       << ' ' << c.r.tmax << " lo " << c.b.lo.x << ' ' << c.b.lo.y << ' ' << c.b.lo.z << " hi "
                       << c.b.hi.x << ' ' << c.b.hi.y << ' ' << c.b.hi.z);
        REQUIRE(h32.hit);
        REQUIRE(h64.hit);
        slab_false_misses += !box::slab(c.r, c.b).hit;
        naive_false_misses += !box::slab_naive(c.r, c.b).hit;
      } else if (h32.hit) {
        // A conservative false hit must be a near miss: the exact (long double, ~1e-19) clipped
        // interval is empty by at most 9 u_W max(|tn|, |tf|) (docs/bounds/box.md), u_W = 2^-53.
        ++false_hits;
        long double tn = c.r.tmin, tf = c.r.tmax;
        for (int i = 0; i < 3; ++i) {
          if (c.r.d[i] == 0) continue;  // the parallel test is exact: it cannot cause a false hit
          long double t0 = ((long double)c.b.lo[i] - c.r.o[i]) / c.r.d[i];
          long double t1 = ((long double)c.b.hi[i] - c.r.o[i]) / c.r.d[i];
          if (c.r.d[i] < 0) std::swap(t0, t1);
          tn = std::max(tn, t0);
          tf = std::min(tf, t1);
        }
        INFO("false hit, family " << fam << " case " << k << " gap " << double(tn - tf));
        REQUIRE(tn - tf <= 9.5L * 0x1p-53L * std::max(std::fabs(tn), std::fabs(tf)));
      }
    }
    INFO("family " << fam << ": " << exact_hits << " exact hits, " << false_hits << " conservative false hits");
    CHECK(exact_hits > 1000);  // each family exercises hits, not only misses
    if (std::string(fam) == "random") CHECK(false_hits == 0);  // widening only matters at boundaries
    total_exact_hits += exact_hits;
  }
  // The families are adversarial: the non-conservative methods do miss some exact hits.
  INFO("slab false misses " << slab_false_misses << ", slab_naive " << naive_false_misses << " of "
                            << total_exact_hits);
  CHECK(slab_false_misses > 0);
  CHECK(naive_false_misses > slab_false_misses);
}

TEST_CASE("box::slab_robust: no false miss on the sample suite tests/data/cases/box.csv", "[box][robust][data]") {
  std::ifstream cases(ISECT_TEST_DATA "/cases/box.csv"), expected(ISECT_TEST_DATA "/cases/box.expected.csv");
  REQUIRE(cases.good());
  REQUIRE(expected.good());
  std::map<std::string, std::string> cls, texact;
  std::string line;
  std::getline(expected, line);  // header
  while (std::getline(expected, line)) {
    std::stringstream ss(line);
    std::string id, fam, c, t;
    std::getline(ss, id, ',');
    std::getline(ss, fam, ',');
    std::getline(ss, c, ',');
    std::getline(ss, t, ',');
    cls[id] = c;
    texact[id] = t;
  }
  std::getline(cases, line);
  REQUIRE(line == "id,ox,oy,oz,dx,dy,dz,tmin,tmax,minx,miny,minz,maxx,maxy,maxz");
  int n = 0, hits = 0;
  while (std::getline(cases, line)) {
    std::stringstream ss(line);
    std::string id, cell;
    std::getline(ss, id, ',');
    float v[14];
    for (float& x : v) {
      REQUIRE(std::getline(ss, cell, ','));
      char* end = nullptr;
      x = std::strtof(cell.c_str(), &end);
      REQUIRE(*end == '\0');
    }
    const Ray<float> r{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], v[7]};
    const Box<float> b{{v[8], v[9], v[10]}, {v[11], v[12], v[13]}};
    REQUIRE(cls.count(id) == 1);
    const bool hit_expected = cls[id] == "interior" || cls[id] == "boundary";
    INFO("case " << id);
    CHECK(exact_hit(r, b) == hit_expected);  // our exact check agrees with the independent answers
    if (hit_expected) {
      ++hits;
      const auto h = box::slab_robust(r, b);
      CHECK(h.hit);
      CHECK(box::slab_robust(to_double(r), to_double(b)).hit);
      // The reported entry is unwidened and rounded once from double: within 1 ULP of the
      // correctly rounded exact entry (on this suite it is bit-exact).
      if (h.hit) CHECK(ulp_distance(h.t, std::strtof(texact[id].c_str(), nullptr)) <= 1);
    }
    ++n;
  }
  CHECK(n == 30);
  CHECK(hits > 10);
}

TEST_CASE("box::slab_robust: runs in a wider type for float, and for double on this platform", "[box][robust]") {
  CHECK(box::slab_robust_unconditional<float>());
#if defined(__x86_64__) || defined(__i386__)
  // x87 80-bit long double: 64-bit significand, 15-bit exponent -> the double guarantee is unconditional.
  CHECK(box::slab_robust_unconditional<double>());
#endif
  // A double case the exact float check cannot express: coordinates near DBL_MAX with opposite
  // signs (lo - o overflows double) and a subnormal direction component.
  const double M = std::numeric_limits<double>::max();
  const Box<double> b{{-M, -1, -1}, {M, 1, 1}};
  const auto h = box::slab_robust(Ray<double>{{M, 0, 0}, {-M, 0, 0}, 1, M}, b);
  REQUIRE(h.hit);
  CHECK(h.t == 1.0);
  CHECK(h.t_exit >= 2.0);
  CHECK(h.t_exit <= 2.0 * (1 + 3 * gamma<double>(3)));
  CHECK_FALSE(box::slab_robust(Ray<double>{{M, 0, 0}, {-M, 0, 0}, 3, M}, b).hit);
  const double tiny = std::numeric_limits<double>::denorm_min();
  const auto g = box::slab_robust(Ray<double>{{-tiny, 0.5, 0.5}, {tiny, 0, 0}, 0, M}, Box<double>{{0, 0, 0}, {1, 1, 1}});
  REQUIRE(g.hit);
  CHECK(g.t == 1.0);
}

namespace {
// A case's inputs in hex, for the failure message.
template <class C> std::string case_text(const C& c) {
  std::ostringstream s;
  s << std::hexfloat << "o " << c.ray.o.x << ' ' << c.ray.o.y << ' ' << c.ray.o.z << " d " << c.ray.d.x << ' '
    << c.ray.d.y << ' ' << c.ray.d.z << " lo " << c.box.lo.x << ' ' << c.box.lo.y << ' ' << c.box.lo.z << " hi "
    << c.box.hi.x << ' ' << c.box.hi.y << ' ' << c.box.hi.z;
  return s.str();
}
}  // namespace

// The widening of slab_robust is 1.5 u_W (docs/bounds/box.md): enough, and not halvable. On the
// far-origin edges (exact touching hits where lo - o is rounded in W) the unwidened near t comes out
// above the far t on a few percent of the rays; every one must still be a hit. With the constant
// halved, 0.75 u_W leaves ends near the bottom of a binade unmoved and a third of those rays are
// missed (scripts/mutants.list: "slab_robust widening halved").
TEST_CASE("box::slab_robust: the widening covers the far-origin edges (f32 and f64) and wide range ends (f64)",
          "[box][robust][margin]") {
  {
    const auto cases = test::far_origin_edges<float>(0x5eed0101, 20000);
    int raw_misses = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const auto& c = cases[k];
      INFO("f32 case " << k << ": " << case_text(c));
      REQUIRE(exact_hit(c.ray, c.box));  // the construction is exact: a touching hit
      double tn, tf;
      test::raw_slab_interval(c.ray, c.box, tn, tf);
      raw_misses += tn > tf;
      REQUIRE(box::slab_robust(c.ray, c.box).hit);
      REQUIRE(box::slab_robust(to_double(c.ray), to_double(c.box)).hit);
    }
    INFO("f32: " << raw_misses << " of 20000 need the widening");
    CHECK(raw_misses > 100);
  }
  if (box::slab_robust_unconditional<double>()) {
    using W = long double;
    const auto cases = test::far_origin_edges<double>(0x5eed0102, 20000);
    int raw_misses = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const auto& c = cases[k];
      INFO("f64 case " << k << ": " << case_text(c));
      W tn, tf;
      test::raw_slab_interval(c.ray, c.box, tn, tf);
      raw_misses += tn > tf;
      REQUIRE(box::slab_robust(c.ray, c.box).hit);
    }
    INFO("f64 edges: " << raw_misses << " of 20000 need the widening");
    if (std::numeric_limits<W>::digits == 64) CHECK(raw_misses > 100);  // the cases are built for x87
    const auto ends = test::range_end_wide(0x5eed0103, 20000);
    int above = 0;
    for (std::size_t k = 0; k < ends.size(); ++k) {
      const auto& c = ends[k];
      INFO("f64 range end " << k << std::hexfloat << " o.x " << c.ray.o.x << " d.x " << c.ray.d.x << " tmax "
                            << c.ray.tmax << " lo.x " << c.box.lo.x << " hi.x " << c.box.hi.x);
      W tn, tf;
      test::raw_slab_interval(c.ray, c.box, tn, tf);
      above += tn > W(c.ray.tmax);
      REQUIRE(box::slab_robust(c.ray, c.box).hit);
    }
    INFO("f64 range ends: " << above << " of 20000 enter above tmax before the widening");
    if (std::numeric_limits<W>::digits == 64) CHECK(above > 100);
  }
}

// slab_robust_accurate widens by slab_robust's 1.5 u_W (the same W computation, docs/bounds/box.md):
// the same far-origin edges and range ends need it, and halved it misses some of them
// (scripts/mutants.list: "slab_robust_accurate widening halved").
TEST_CASE("box::slab_robust_accurate: the widening covers the far-origin edges (f32 and f64) and wide range ends (f64)",
          "[box][robust][margin]") {
  int missed = 0;
  for (const auto& c : test::far_origin_edges<float>(0x5eed0101, 20000)) {
    const BoxHit<float> h = box::slab_robust_accurate(c.ray, c.box);
    missed += !h.hit;
    if (h.hit) CHECK((h.t <= h.t_exit && h.t_exit <= c.ray.tmax));
  }
  CHECK(missed == 0);
  if (box::slab_robust_unconditional<double>()) {
    for (const auto& c : test::far_origin_edges<double>(0x5eed0102, 20000)) missed += !box::slab_robust_accurate(c.ray, c.box).hit;
    for (const auto& c : test::range_end_wide(0x5eed0103, 20000)) missed += !box::slab_robust_accurate(c.ray, c.box).hit;
    CHECK(missed == 0);
  }
}

// t_exit is never below the exact exit: exits just above a T value (box_widening_cases.hpp,
// exits_above_a_value), where the exit rounded to nearest falls below the exact one, need the
// outward step s = u_T (1 + 2 u_T) + 8 u_W, and half of it, or the subnormal term dropped, leaves
// some below (scripts/mutants.list: "slab_robust_accurate exit step halved", "... subnormal").
// t_exit d_x - hi has the exact sign of t_exit - exit: exact in double for float, one fma for double.
TEMPLATE_TEST_CASE("box::slab_robust_accurate: t_exit encloses exits just above a T value (f32 and f64)",
                   "[box][robust][margin]", float, double) {
  using T = TestType;
  const auto cases = test::exits_above_a_value<T>(2000);
  int below = 0, needs = 0;
  for (const auto& c : cases) {
    const BoxHit<T> h = box::slab_robust_accurate(c.ray, c.box);
    REQUIRE(h.hit);
    const T d = std::fabs(c.ray.d.x);
    auto above_exit = [&](T t) { return std::fma(double(t), double(d), -double(c.exit_hi)) >= 0; };
    if constexpr (std::is_same_v<T, double>)
      needs += !(std::fma(T(c.exit_hi / d), d, -c.exit_hi) >= 0);  // to nearest: below the exit
    else
      needs += !above_exit(T(double(c.exit_hi) / double(d)));
    INFO(std::hexfloat << "hi " << c.exit_hi << " d " << c.ray.d.x << " t_exit " << h.t_exit);
    const bool ok = std::is_same_v<T, double> ? std::fma(h.t_exit, d, -c.exit_hi) >= 0 : above_exit(h.t_exit);
    below += !ok;
    CHECK(ok);
    // and at most two ULPs above the exit rounded to nearest
    CHECK(h.t_exit <= next_up(next_up(T(c.exit_hi / d))));
  }
  CHECK(below == 0);
  CHECK(needs > int(cases.size()) / 4);
}
