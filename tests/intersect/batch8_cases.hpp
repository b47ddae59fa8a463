// tests/intersect/batch8_cases.hpp — the adversarial pair generators and lane-by-lane comparisons
// shared by the batched kernels' tests (batch8.cpp, batch8_accurate.cpp), which are compiled twice:
// into test_intersect (portable backend) and test_batch8_avx2 (AVX2).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "box_widening_cases.hpp"
#include "isect/batch8.hpp"
#include "isect/batch8_double.hpp"  // TriangleHitsD8 lanes, read by the comparisons below
#include "isect/fp.hpp"

namespace batch8_test {


using isect::Ray;
using isect::Triangle;
using isect::vec3;

// Adversarial float32 inputs: every value is drawn so that rounding is in play.
struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
  double sym() { return 2.0 * unit() - 1.0; }
  int pick(int n) { return int(rng() % std::uint64_t(n)); }
  float bits_float() {
    std::uint32_t b = std::uint32_t(rng());
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  }
  float special() {
    static const float v[] = {std::numeric_limits<float>::quiet_NaN(), INFINITY, -INFINITY, 0.0f, -0.0f,
                              std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(),
                              -std::numeric_limits<float>::max(), 1e30f, -1e-30f, 1.0f};
    return v[pick(int(sizeof v / sizeof v[0]))];
  }
  vec3<float> vec(double scale) { return {float(sym() * scale), float(sym() * scale), float(sym() * scale)}; }
  double scale() {
    switch (pick(6)) {
      case 0: return std::pow(10.0, 60.0 * unit() - 30.0);  // 1e-30 .. 1e30, overflow included
      case 1: return 1e-6;
      case 2: return 1e6;
      default: return 1.0;
    }
  }
  // A ray aimed at the point p, from a random origin around it (or grazing the plane through n).
  Ray<float> ray_at(const vec3<double>& p, double s, const vec3<double>* grazing_n) {
    vec3<double> o{sym() * s * 3, sym() * s * 3, sym() * s * 3};
    o += p;
    vec3<double> d = p - o;
    if (grazing_n) {  // remove the normal component, keep a tiny bit
      const vec3<double>& n = *grazing_n;
      const double nn = n.x * n.x + n.y * n.y + n.z * n.z;
      if (nn > 0) d -= n * ((d.x * n.x + d.y * n.y + d.z * n.z) / nn) * (1.0 - std::ldexp(1.0, -pick(30)));
      o = p - d;
    }
    Ray<float> r{{float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)}, 0.0f, INFINITY};
    switch (pick(8)) {
      case 0: r.tmax = 1.0f; break;                                    // t near 1: the range end
      case 1: r.tmin = 1.0f; r.tmax = 1.0f; break;                     // a single point
      case 2: r.tmin = float(unit()); r.tmax = r.tmin * 0.5f; break;   // empty range
      case 3: r.tmin = -INFINITY; break;                                // invalid
      case 4: r.tmax = std::numeric_limits<float>::max(); break;
      default: break;
    }
    return r;
  }
  void plant_specials(float* f, int n) {  // NaN/Inf/extremes in one or two random inputs
    const int k = 1 + pick(2);
    for (int i = 0; i < k; ++i) f[pick(n)] = special();
  }
};

inline vec3<double> dv(const vec3<float>& v) { return {v.x, v.y, v.z}; }

inline Triangle<float> random_triangle(Gen& g, double s) {
  const vec3<float> c = g.vec(s * 4);
  Triangle<float> t{c + g.vec(s), c + g.vec(s), c + g.vec(s)};
  if (g.pick(8) == 0) {  // sliver: c on the line a-b (rounded)
    const double w = g.unit();
    const vec3<double> p = dv(t.a) * (1 - w) + dv(t.b) * w;
    t.c = {float(p.x), float(p.y), float(p.z)};
  }
  if (g.pick(16) == 0) t.c = t.b;  // zero area
  return t;
}

// One (ray, triangle) pair of a random kind: interior, edge, vertex, grazing, specials, raw bits.
inline void triangle_case(Gen& g, Ray<float>& r, Triangle<float>& t) {
  const double s = g.scale();
  t = random_triangle(g, s);
  const int kind = g.pick(9);
  if (kind == 8) {  // raw bits everywhere
    float* rf = &r.o.x;
    for (int i = 0; i < 8; ++i) rf[i] = g.bits_float();
    float* tf = &t.a.x;
    for (int i = 0; i < 9; ++i) tf[i] = g.bits_float();
    return;
  }
  double u = g.unit(), v = g.unit();
  if (u + v > 1) { u = 1 - u; v = 1 - v; }
  switch (kind) {
    case 1: v = 0; break;           // edge a-b
    case 2: u = 0; break;           // edge a-c
    case 3: v = 1 - u; break;       // edge b-c
    case 4: u = double(g.pick(2)); v = u > 0 ? 0 : double(g.pick(2)); break;  // a vertex
    case 5: u = 1.5 * g.sym(); v = 1.5 * g.sym(); break;  // around, mostly outside
    default: break;
  }
  const vec3<double> a = dv(t.a), b = dv(t.b), c = dv(t.c);
  const vec3<double> p = a + (b - a) * u + (c - a) * v;
  const vec3<double> n{(b - a).y * (c - a).z - (b - a).z * (c - a).y, (b - a).z * (c - a).x - (b - a).x * (c - a).z,
                       (b - a).x * (c - a).y - (b - a).y * (c - a).x};
  r = g.ray_at(p, s, kind == 6 ? &n : nullptr);
  if (g.pick(6) == 0) {  // an exact zero direction component, or an axis-aligned ray
    (&r.d.x)[g.pick(3)] = 0.0f;
  }
  if (kind == 7) {
    if (g.pick(2)) g.plant_specials(&r.o.x, 8);
    else g.plant_specials(&t.a.x, 9);
  }
}

// batch8_cases' triangle pairs, and one pair in four moved where the double t is hard: the origin
// on the triangle's plane (a rounded barycentric point: t ~ 0), or the triangle shrunk to a tiny
// one far from the origin, or the ray turned to graze the plane.
inline void accurate_triangle_case(Gen& g, Ray<float>& r, Triangle<float>& t) {
  triangle_case(g, r, t);
  switch (g.pick(8)) {
    case 0: {  // origin on the plane
      double u = g.unit(), v = g.unit();
      if (u + v > 1) { u = 1 - u; v = 1 - v; }
      const vec3<double> p = dv(t.a) + (dv(t.b) - dv(t.a)) * u + (dv(t.c) - dv(t.a)) * v;
      r.o = {float(p.x), float(p.y), float(p.z)};
      if (g.pick(2)) r.tmin = 0.0f;
      break;
    }
    case 1: {  // a tiny triangle 2^10 .. 2^30 of its size away
      const double k = std::ldexp(1.0, -10 - g.pick(20));
      const vec3<double> c = (dv(t.a) + dv(t.b) + dv(t.c)) / 3.0;
      auto shrink = [&](const vec3<float>& p) {
        const vec3<double> q = c + (dv(p) - c) * k;
        return vec3<float>{float(q.x), float(q.y), float(q.z)};
      };
      t = {shrink(t.a), shrink(t.b), shrink(t.c)};
      const vec3<double> d = c - dv(r.o);
      r.d = {float(d.x), float(d.y), float(d.z)};
      break;
    }
    default: break;
  }
}

inline bool same_bits(float a, float b) { return isect::float_bits(a) == isect::float_bits(b); }
inline bool same_bits(double a, double b) { return isect::double_bits(a) == isect::double_bits(b); }

template <class Hit> bool same_hit(const Hit& a, const Hit& b) {
  return a.hit == b.hit && same_bits(a.t, b.t) && same_bits(a.u, b.u) && same_bits(a.v, b.v);
}

inline std::string describe(const Ray<float>& r, const Triangle<float>& t) {
  std::ostringstream os;
  os << std::hexfloat << "o=(" << r.o.x << "," << r.o.y << "," << r.o.z << ") d=(" << r.d.x << "," << r.d.y << ","
     << r.d.z << ") tmin=" << r.tmin << " tmax=" << r.tmax << " a=(" << t.a.x << "," << t.a.y << "," << t.a.z
     << ") b=(" << t.b.x << "," << t.b.y << "," << t.b.z << ") c=(" << t.c.x << "," << t.c.y << "," << t.c.z << ")";
  return os.str();
}

// Runs `batches` batches of 8 adversarial pairs (drawn by `make`, triangle_case by default) through
// the batched kernel and the scalar twin; returns the number of lanes that differ (and reports the
// first), and counts hits so the test can check the case mix is not all misses.
using TriangleMake = void (*)(Gen&, Ray<float>&, Triangle<float>&);
template <class Batched, class Scalar>
inline int compare_triangles(std::uint64_t seed, int batches, Batched batched, Scalar scalar, int& hits,
                             TriangleMake make = &triangle_case) {
  Gen g(seed);
  int bad = 0;
  hits = 0;
  for (int b = 0; b < batches; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    Ray<float> r[8];
    Triangle<float> t[8];
    for (int i = 0; i < 8; ++i) {
      make(g, r[i], t[i]);
      isect::batch8::set_lane(rays, i, r[i]);
      isect::batch8::set_lane(tris, i, t[i]);
    }
    const auto h = batched(rays, tris);  // TriangleHits8, or TriangleHitsD8 for a double twin
    for (int i = 0; i < 8; ++i) {
      const auto want = scalar(r[i], t[i]);
      const auto got = isect::batch8::get_lane(h, i);
      hits += want.hit;
      if (!same_hit(want, got)) {
        if (bad == 0)
          FAIL_CHECK("lane " << i << " differs: " << describe(r[i], t[i]) << std::hexfloat << " scalar {" << want.hit
                             << "," << want.t << "," << want.u << "," << want.v << "} batch8 {" << got.hit << ","
                             << got.t << "," << got.u << "," << got.v << "}");
        ++bad;
      }
    }
  }
  return bad;
}

template <class Hit> bool same_any(const Hit& a, const Hit& b);
inline bool same_any(const isect::TriangleHit<float>& a, const isect::TriangleHit<float>& b) { return same_hit(a, b); }
inline bool same_any(const isect::PatchHit<float>& a, const isect::PatchHit<float>& b) { return same_hit(a, b); }
inline bool same_any(const isect::SphereHit<float>& a, const isect::SphereHit<float>& b) {
  return a.hit == b.hit && same_bits(a.t, b.t);
}
inline bool same_any(const isect::BoxHit<float>& a, const isect::BoxHit<float>& b) {
  return a.hit == b.hit && same_bits(a.t, b.t) && same_bits(a.t_exit, b.t_exit);
}
inline std::string hexs(const float* f, int n) {
  std::ostringstream os;
  os << std::hexfloat;
  for (int i = 0; i < n; ++i) os << (i ? "," : "") << f[i];
  return os.str();
}

// The generic comparison: `make(g, ray, shape)` draws one pair; Pack is the SoA type.
template <class Shape, class Pack, class Make, class Batched, class Scalar>
inline int compare_all(std::uint64_t seed, int batches, Make make, Batched batched, Scalar scalar, int& hits) {
  Gen g(seed);
  int bad = 0;
  hits = 0;
  for (int b = 0; b < batches; ++b) {
    isect::batch8::Rays8 rays;
    Pack shapes;
    Ray<float> r[8];
    Shape s[8];
    for (int i = 0; i < 8; ++i) {
      make(g, r[i], s[i]);
      isect::batch8::set_lane(rays, i, r[i]);
      isect::batch8::set_lane(shapes, i, s[i]);
    }
    const auto h = batched(rays, shapes);
    for (int i = 0; i < 8; ++i) {
      const auto want = scalar(r[i], s[i]);
      const auto got = isect::batch8::get_lane(h, i);
      hits += want.hit;
      if (!same_any(want, got)) {
        if (bad == 0)
          FAIL_CHECK("lane " << i << " differs: ray " << hexs(&r[i].o.x, 8) << " shape "
                             << hexs(reinterpret_cast<const float*>(&s[i]), int(sizeof(Shape) / 4)) << std::hexfloat
                             << " scalar {" << want.hit << "," << want.t << "} batch8 {" << got.hit << "," << got.t
                             << "}");
        ++bad;
      }
    }
  }
  return bad;
}

// Adversarial boxes: rays through faces, edges and corners, parallel to faces, from inside,
// flat boxes, lo > hi, zero direction components, specials, raw bits.
inline void box_case(Gen& g, Ray<float>& r, isect::Box<float>& b) {
  const double s = g.scale();
  const vec3<float> c = g.vec(s * 4), h = g.vec(s);
  b.lo = {std::min(c.x, c.x + h.x), std::min(c.y, c.y + h.y), std::min(c.z, c.z + h.z)};
  b.hi = {std::max(c.x, c.x + h.x), std::max(c.y, c.y + h.y), std::max(c.z, c.z + h.z)};
  const int kind = g.pick(10);
  if (kind == 9) {
    float* f = &r.o.x;
    for (int i = 0; i < 8; ++i) f[i] = g.bits_float();
    float* bf = &b.lo.x;
    for (int i = 0; i < 6; ++i) bf[i] = g.bits_float();
    return;
  }
  if (kind == 1) b.hi.x = b.lo.x;                  // flat
  if (kind == 2) std::swap(b.lo.y, b.hi.y);        // lo > hi (unless equal)
  vec3<double> p{b.lo.x + (b.hi.x - double(b.lo.x)) * g.unit(), b.lo.y + (b.hi.y - double(b.lo.y)) * g.unit(),
                 b.lo.z + (b.hi.z - double(b.lo.z)) * g.unit()};
  if (kind == 3 || kind == 4) {  // a face, an edge or a corner exactly
    for (int k = 0; k < 3; ++k)
      if (g.pick(2)) (&p.x)[k] = g.pick(2) ? (&b.lo.x)[k] : (&b.hi.x)[k];
  }
  if (kind == 5) p = p * 1.5;  // mostly outside
  r = g.ray_at(p, s, nullptr);
  if (kind == 6) {  // parallel to a face, origin on or beside a slab plane
    const int k = g.pick(3);
    (&r.d.x)[k] = g.pick(2) ? 0.0f : -0.0f;
    (&r.o.x)[k] = g.pick(2) ? (&b.lo.x)[k] : (&b.hi.x)[k];
  }
  if (kind == 7) {  // origin inside (or on the surface), sometimes with a range of signed zeros
    r.o = {float(p.x), float(p.y), float(p.z)};
    if (g.pick(2)) { r.tmin = -0.0f; r.tmax = g.pick(2) ? 0.0f : -0.0f; }
  }
  if (kind == 8) {
    if (g.pick(2)) g.plant_specials(&r.o.x, 8);
    else g.plant_specials(&b.lo.x, 6);
  }
}

// Adversarial spheres: grazing, through the centre, from inside or on the surface, far away,
// tiny and huge radii, specials, raw bits.
inline void sphere_case(Gen& g, Ray<float>& r, isect::Sphere<float>& sp) {
  const double s = g.scale();
  sp.c = g.vec(s * 4);
  sp.r = float(s * (0.01 + g.unit()));
  const int kind = g.pick(9);
  if (kind == 8) {
    float* f = &r.o.x;
    for (int i = 0; i < 8; ++i) f[i] = g.bits_float();
    float* sf = &sp.c.x;
    for (int i = 0; i < 4; ++i) sf[i] = g.bits_float();
    return;
  }
  // A random unit vector n: the target is c + k r n with k near 1 (tangent), 0 (centre), or more.
  vec3<double> n{g.sym(), g.sym(), g.sym()};
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  n = len > 0 ? n / len : vec3<double>{1, 0, 0};
  double k = g.unit();
  if (kind == 1) k = 1.0;
  if (kind == 2) k = 0.0;
  if (kind == 3) k = 1.0 + g.sym() * 1e-6;
  const vec3<double> p = dv(sp.c) + n * (k * sp.r);
  vec3<double> nn = n;
  r = g.ray_at(p, s, kind == 1 || kind == 3 ? &nn : nullptr);
  if (kind == 4) r.o = {float(p.x), float(p.y), float(p.z)};  // on (or near) the surface
  if (kind == 5) r.o = sp.c;                                  // at the centre
  if (kind == 6) {
    if (g.pick(2)) g.plant_specials(&r.o.x, 8);
    else g.plant_specials(&sp.c.x, 4);
  }
  if (kind == 7) sp.r = g.pick(2) ? -sp.r : 0.0f;
}

// Height-field cells (and a few general patches, which the twin rejects): rays at the corners,
// edges and interior, grazing a flat cell, specials, raw bits.
inline void patch_case(Gen& g, Ray<float>& r, isect::Patch<float>& p) {
  const double s = g.scale();
  const float x0 = float(g.sym() * s), y0 = float(g.sym() * s);
  const float x1 = float(x0 + s * (0.1 + g.unit())), y1 = float(y0 + s * (0.1 + g.unit()));
  auto h = [&] { return float(g.sym() * s * 0.5); };
  p = {{x0, y0, h()}, {x1, y0, h()}, {x0, y1, h()}, {x1, y1, h()}};
  const int kind = g.pick(10);
  if (kind == 9) {
    float* f = &r.o.x;
    for (int i = 0; i < 8; ++i) f[i] = g.bits_float();
    float* pf = &p.p00.x;
    for (int i = 0; i < 12; ++i) pf[i] = g.bits_float();
    return;
  }
  if (kind == 1) p.p11.z = p.p10.z + p.p01.z - p.p00.z;  // (nearly) planar: A == 0
  if (kind == 2) p.p00.z = p.p10.z = p.p01.z = p.p11.z = 0.0f;
  double u = g.unit(), v = g.unit();
  if (kind == 3) u = double(g.pick(2));
  if (kind == 4) { u = double(g.pick(2)); v = double(g.pick(2)); }
  if (kind == 5) { u = 1.5 * g.sym(); v = 1.5 * g.sym(); }
  const vec3<double> P = dv(p.p00) * ((1 - u) * (1 - v)) + dv(p.p10) * (u * (1 - v)) + dv(p.p01) * ((1 - u) * v) +
                         dv(p.p11) * (u * v);
  const vec3<double> up{0, 0, 1};
  r = g.ray_at(P, s, kind == 6 ? &up : nullptr);
  if (kind == 7) {
    if (g.pick(2)) g.plant_specials(&r.o.x, 8);
    else g.plant_specials(&p.p00.x, 12);
  }
  if (kind == 8) p.p11.x = float(p.p11.x + s * 0.01);  // not a height-field cell
}


// A NaN or Inf planted in each of the 17 inputs of one lane of a batch that hits everywhere else.
template <class Batch, class Twin> void nan_inf_planted(Batch batch, Twin twin) {
  for (int k = 0; k < 17 * 8; ++k) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    // A ray straight through the middle of a unit triangle: a hit without the planted value.
    for (int i = 0; i < 8; ++i) {
      isect::batch8::set_lane(rays, i, {{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY});
      isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    }
    const int field = k % 17, lane = (k / 17) % 8;
    const float bad = (k / 17) % 2 ? std::numeric_limits<float>::quiet_NaN() : ((k / 34) % 2 ? INFINITY : -INFINITY);
    if (field < 8) (&rays.ox[0])[field * 8 + lane] = bad;
    else (&tris.ax[0])[(field - 8) * 8 + lane] = bad;
    const auto h = batch(rays, tris);
    const auto ray = isect::batch8::get_lane(rays, lane);
    const auto want = twin(ray, isect::batch8::get_lane(tris, lane));
    const auto got = isect::batch8::get_lane(h, lane);
    INFO("field " << field << " value " << bad);
    CHECK(same_hit(want, got));
    // +inf tmax is an unbounded ray, still a hit; everything else planted is a miss.
    if (!(field == 7 && bad == INFINITY)) {
      CHECK_FALSE(got.hit);
      CHECK(isect::float_bits(got.t) == 0u);
    }
    // The other lanes still hit.
    CHECK(__builtin_popcount(h.mask | (1u << lane)) == 8);
  }
}

// One ray against eight triangles: the ray and triangle of one adversarial pair (at an edge, a
// vertex, grazing, specials, raw bits, ...), the three triangles that share an edge with it (the
// opposite winding, as in a mesh: a ray at an edge meets two of them), the triangle itself with
// the other winding, and three unrelated triangles; the lanes rotated at random.
inline Triangle<float> across(const vec3<float>& a, const vec3<float>& b, const vec3<float>& c) {
  const vec3<double> p = dv(a) + dv(b) - dv(c);  // c reflected through the edge's midpoint
  return {b, a, {float(p.x), float(p.y), float(p.z)}};
}
template <class Batched, class Scalar>
inline int compare_one_ray(std::uint64_t seed, int batches, Batched batched, Scalar scalar, int& hits) {
  Gen g(seed);
  int bad = 0;
  hits = 0;
  for (int b = 0; b < batches; ++b) {
    Ray<float> r, unused;
    Triangle<float> t0, t[8];
    triangle_case(g, r, t0);
    const Triangle<float> mine[5] = {t0, across(t0.a, t0.b, t0.c), across(t0.b, t0.c, t0.a),
                                     across(t0.c, t0.a, t0.b), {t0.a, t0.c, t0.b}};
    const int rot = g.pick(8);
    for (int i = 0; i < 8; ++i) {
      Triangle<float>& x = t[(i + rot) % 8];
      if (i < 5) x = mine[i];
      else triangle_case(g, unused, x);
    }
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i) isect::batch8::set_lane(tris, i, t[i]);
    const isect::batch8::TriangleHits8 h = batched(r, tris);
    for (int i = 0; i < 8; ++i) {
      const isect::TriangleHit<float> want = scalar(r, t[i]);
      const isect::TriangleHit<float> got = isect::batch8::get_lane(h, i);
      hits += want.hit;
      if (!same_hit(want, got)) {
        if (bad == 0)
          FAIL_CHECK("lane " << i << " differs: " << describe(r, t[i]) << std::hexfloat << " scalar {" << want.hit
                             << "," << want.t << "," << want.u << "," << want.v << "} batch8 {" << got.hit << ","
                             << got.t << "," << got.u << "," << got.v << "}");
        ++bad;
      }
    }
    if (h.mask != [&] { unsigned m = 0; for (int i = 0; i < 8; ++i) m |= unsigned(scalar(r, t[i]).hit) << i; return m; }())
      FAIL_CHECK("mask differs from the lanes' hits");
  }
  return bad;
}

// A NaN or Inf planted in each of the 8 ray inputs (then every lane is a miss with zeros, except
// for tmax = +inf: an unbounded ray) and in each of the 9 inputs of one triangle lane (that lane
// misses, the other seven hit).
template <class Batch, class Twin> void nan_inf_planted_one_ray(Batch batch, Twin twin) {
  for (int k = 0; k < 17 * 8; ++k) {
    Ray<float> ray{{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY};
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i) isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int field = k % 17, lane = (k / 17) % 8;
    const float bad = (k / 17) % 2 ? std::numeric_limits<float>::quiet_NaN() : ((k / 34) % 2 ? INFINITY : -INFINITY);
    if (field < 8) (&ray.o.x)[field] = bad;
    else (&tris.ax[0])[(field - 8) * 8 + lane] = bad;
    const auto h = batch(ray, tris);
    INFO("field " << field << " value " << bad);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(twin(ray, isect::batch8::get_lane(tris, i)), isect::batch8::get_lane(h, i)));
    if (field == 7 && bad == INFINITY) CHECK(h.mask == 0xffu);
    else if (field < 8) CHECK(h.mask == 0u);
    else CHECK(h.mask == (0xffu & ~(1u << lane)));
  }
}

// Box cases (anything with .ray and .box) through a batched box kernel, 8 lanes at a time (a tail
// of fewer than 8 is left out): visit(case, lane result) for each lane.
template <class Case, class Kernel, class Visit>
void boxes_batched(const std::vector<Case>& cases, Kernel kernel, Visit visit) {
  for (std::size_t k = 0; k + 8 <= cases.size(); k += 8) {
    isect::batch8::Rays8 rays;
    isect::batch8::Boxes8 boxes;
    for (int i = 0; i < 8; ++i) {
      isect::batch8::set_lane(rays, i, cases[k + i].ray);
      isect::batch8::set_lane(boxes, i, cases[k + i].box);
    }
    const isect::batch8::BoxHits8 h = kernel(rays, boxes);
    for (int i = 0; i < 8; ++i) visit(cases[k + i], isect::batch8::get_lane(h, i));
  }
}

// The far-origin edges (box_widening_cases.hpp, where the widening matters) through a batched box
// kernel: how many lanes miss, and how many differ from the scalar twin.
template <class Kernel, class Twin> void far_origin_edges_batched(Kernel kernel, Twin twin, int& missed, int& differ) {
  missed = differ = 0;
  boxes_batched(isect::test::far_origin_edges<float>(0x5eed0101, 20000), kernel, [&](const auto& c, const auto& got) {
    missed += !got.hit;
    differ += !same_any(got, twin(c.ray, c.box));
  });
}

}  // namespace batch8_test
