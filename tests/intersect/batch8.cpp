// Tests of isect/batch8.hpp: every batched kernel is bit-identical to its scalar twin.
// This file is compiled twice: into test_intersect (no -mavx2: the portable backend) and into
// test_batch8_avx2 (bench/extra.cmake, -mavx2 -mfma: the AVX2 backend). The test names carry no
// backend; the ctest prefix does (intersect/ vs intersect/avx2/).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "isect/batch8.hpp"
#include "isect/fp.hpp"
#include "box_widening_cases.hpp"
#include "triangle_common.hpp"


namespace {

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

vec3<double> dv(const vec3<float>& v) { return {v.x, v.y, v.z}; }

Triangle<float> random_triangle(Gen& g, double s) {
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
void triangle_case(Gen& g, Ray<float>& r, Triangle<float>& t) {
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

bool same_bits(float a, float b) { return isect::float_bits(a) == isect::float_bits(b); }

template <class Hit> bool same_hit(const Hit& a, const Hit& b) {
  return a.hit == b.hit && same_bits(a.t, b.t) && same_bits(a.u, b.u) && same_bits(a.v, b.v);
}

std::string describe(const Ray<float>& r, const Triangle<float>& t) {
  std::ostringstream os;
  os << std::hexfloat << "o=(" << r.o.x << "," << r.o.y << "," << r.o.z << ") d=(" << r.d.x << "," << r.d.y << ","
     << r.d.z << ") tmin=" << r.tmin << " tmax=" << r.tmax << " a=(" << t.a.x << "," << t.a.y << "," << t.a.z
     << ") b=(" << t.b.x << "," << t.b.y << "," << t.b.z << ") c=(" << t.c.x << "," << t.c.y << "," << t.c.z << ")";
  return os.str();
}

// Runs `batches` batches of 8 adversarial pairs through the batched kernel and the scalar twin;
// returns the number of lanes that differ (and reports the first), and counts hits so the test can
// check the case mix is not all misses.
template <class Batched, class Scalar>
int compare_triangles(std::uint64_t seed, int batches, Batched batched, Scalar scalar, int& hits) {
  Gen g(seed);
  int bad = 0;
  hits = 0;
  for (int b = 0; b < batches; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    Ray<float> r[8];
    Triangle<float> t[8];
    for (int i = 0; i < 8; ++i) {
      triangle_case(g, r[i], t[i]);
      isect::batch8::set_lane(rays, i, r[i]);
      isect::batch8::set_lane(tris, i, t[i]);
    }
    const isect::batch8::TriangleHits8 h = batched(rays, tris);
    for (int i = 0; i < 8; ++i) {
      const isect::TriangleHit<float> want = scalar(r[i], t[i]);
      const isect::TriangleHit<float> got = isect::batch8::get_lane(h, i);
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
bool same_any(const isect::TriangleHit<float>& a, const isect::TriangleHit<float>& b) { return same_hit(a, b); }
bool same_any(const isect::PatchHit<float>& a, const isect::PatchHit<float>& b) { return same_hit(a, b); }
bool same_any(const isect::SphereHit<float>& a, const isect::SphereHit<float>& b) {
  return a.hit == b.hit && same_bits(a.t, b.t);
}
bool same_any(const isect::BoxHit<float>& a, const isect::BoxHit<float>& b) {
  return a.hit == b.hit && same_bits(a.t, b.t) && same_bits(a.t_exit, b.t_exit);
}
std::string hexs(const float* f, int n) {
  std::ostringstream os;
  os << std::hexfloat;
  for (int i = 0; i < n; ++i) os << (i ? "," : "") << f[i];
  return os.str();
}

// The generic comparison: `make(g, ray, shape)` draws one pair; Pack is the SoA type.
template <class Shape, class Pack, class Make, class Batched, class Scalar>
int compare_all(std::uint64_t seed, int batches, Make make, Batched batched, Scalar scalar, int& hits) {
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
void box_case(Gen& g, Ray<float>& r, isect::Box<float>& b) {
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
void sphere_case(Gen& g, Ray<float>& r, isect::Sphere<float>& sp) {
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
void patch_case(Gen& g, Ray<float>& r, isect::Patch<float>& p) {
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

}  // namespace

namespace {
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
}  // namespace

TEST_CASE("batch8::triangle::moller_trumbore: bit-identical to triangle::moller_trumbore<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed0001, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(r, t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);  // the mix must exercise the hit path, not only misses
}

TEST_CASE("batch8::triangle::moller_trumbore: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore<float>(r, t); });
}

TEST_CASE("batch8::triangle::moller_trumbore_fma: bit-identical to triangle::moller_trumbore_fma<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed00f1, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(r, t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::triangle::moller_trumbore_fma: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight: bit-identical to triangle::watertight<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed0002, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::watertight(r, t); },
      [](auto& r, auto& t) { return isect::triangle::watertight<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

// One ray against eight triangles: the ray and triangle of one adversarial pair (at an edge, a
// vertex, grazing, specials, raw bits, ...), the three triangles that share an edge with it (the
// opposite winding, as in a mesh: a ray at an edge meets two of them), the triangle itself with
// the other winding, and three unrelated triangles; the lanes rotated at random.
Triangle<float> across(const vec3<float>& a, const vec3<float>& b, const vec3<float>& c) {
  const vec3<double> p = dv(a) + dv(b) - dv(c);  // c reflected through the edge's midpoint
  return {b, a, {float(p.x), float(p.y), float(p.z)}};
}
template <class Batched, class Scalar>
int compare_one_ray(std::uint64_t seed, int batches, Batched batched, Scalar scalar, int& hits) {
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

TEST_CASE("batch8::one_ray: valid exactly when fp.hpp's valid_ray says so") {
  // valid_ray_bitwise is valid_ray without branches; the one-ray kernels trust its answer.
  Gen g(0x5eed0015);
  int valid = 0;
  for (int k = 0; k < 400000; ++k) {
    Ray<float> r{g.vec(1.0), g.vec(1.0), 0.0f, INFINITY};
    float* f = &r.o.x;
    switch (g.pick(4)) {
      case 0: for (int i = 0; i < 8; ++i) f[i] = g.bits_float(); break;
      case 1: g.plant_specials(f, 8); break;
      case 2: r.d = {g.pick(2) ? 0.0f : -0.0f, g.pick(2) ? 0.0f : -0.0f, g.pick(2) ? 0.0f : g.special()}; break;
      default: r.tmin = g.special(); r.tmax = g.special(); break;
    }
    INFO(hexs(f, 8));
    REQUIRE(isect::batch8::valid_ray_bitwise(r) == isect::valid_ray(r));
    CHECK(isect::batch8::one_ray(r).valid == isect::valid_ray(r));
    CHECK(isect::batch8::watertight_one_ray(r).valid == isect::valid_ray(r));
    valid += isect::valid_ray(r);
  }
  CHECK(valid > 50000);     // both answers are exercised
  CHECK(valid < 350000);
}

TEST_CASE("batch8::triangle::moller_trumbore(OneRay): bit-identical to triangle::moller_trumbore<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0011, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(isect::batch8::one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::moller_trumbore_fma(OneRay): bit-identical to triangle::moller_trumbore_fma<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0012, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(isect::batch8::one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): bit-identical to triangle::watertight<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0013, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::watertight<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): a ray through a shared edge or vertex hits at least one triangle") {
  // The twin's watertightness test (tests/intersect/triangle_watertight.cpp) with each group in one
  // pack: 20000 edge pairs and 8000 closed vertex fans (3 to 8 triangles), rays aimed exactly at
  // the shared feature, the exact union hit by construction. Unused lanes hold a triangle far away.
  const std::vector<tri_test::Group> groups = tri_test::seeded_groups(0x57A7E5u, 20000, 8000);
  int holes = 0, packs = 0;
  for (const tri_test::Group& grp : groups) {
    REQUIRE(grp.tris.size() <= 8);
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i)
      isect::batch8::set_lane(tris, i, std::size_t(i) < grp.tris.size() ? grp.tris[std::size_t(i)]
                                                                           : Triangle<float>{{1e30f, 0, 0}, {1e30f, 1, 0}, {1e30f, 0, 1}});
    const auto h = isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(grp.ray), tris);
    const unsigned used = (1u << grp.tris.size()) - 1u;
    ++packs;
    if ((h.mask & used) == 0) ++holes;
    CHECK((h.mask & ~used) == 0u);
  }
  CHECK(packs == 28000);
  CHECK(holes == 0);
}

TEST_CASE("batch8::triangle::moller_trumbore(OneRay): NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(isect::batch8::one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore<float>(r, t); });
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(isect::batch8::one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::watertight<float>(r, t); });
}

// The cases where the widening matters (box_widening_cases.hpp): every lane hits, as its twin does.
TEST_CASE("batch8::box::slab_robust: hits every far-origin edge, as its twin") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  const auto cases = isect::test::far_origin_edges<float>(0x5eed0101, 20000);
  int missed = 0, differ = 0;
  for (std::size_t k = 0; k + 8 <= cases.size(); k += 8) {
    isect::batch8::Rays8 rays;
    isect::batch8::Boxes8 boxes;
    for (int i = 0; i < 8; ++i) {
      isect::batch8::set_lane(rays, i, cases[k + i].ray);
      isect::batch8::set_lane(boxes, i, cases[k + i].box);
    }
    const isect::batch8::BoxHits8 h = isect::batch8::box::slab_robust(rays, boxes);
    for (int i = 0; i < 8; ++i) {
      const auto got = isect::batch8::get_lane(h, i);
      missed += !got.hit;
      differ += !same_any(got, isect::box::slab_robust<float>(cases[k + i].ray, cases[k + i].box));
    }
  }
  CHECK(missed == 0);
  CHECK(differ == 0);
}

TEST_CASE("batch8::box::slab_robust: bit-identical to box::slab_robust<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Box<float>, isect::batch8::Boxes8>(
      0x5eed0003, 40000, box_case, [](auto& r, auto& b) { return isect::batch8::box::slab_robust(r, b); },
      [](auto& r, auto& b) { return isect::box::slab_robust<float>(r, b); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::sphere::stable: bit-identical to sphere::stable<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Sphere<float>, isect::batch8::Spheres8>(
      0x5eed0004, 40000, sphere_case, [](auto& r, auto& s) { return isect::batch8::sphere::stable(r, s); },
      [](auto& r, auto& s) { return isect::sphere::stable<float>(r, s); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::patch::bilinear: bit-identical to patch::bilinear<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Patch<float>, isect::batch8::Patches8>(
      0x5eed0005, 40000, patch_case, [](auto& r, auto& p) { return isect::batch8::patch::bilinear(r, p); },
      [](auto& r, auto& p) { return isect::patch::bilinear<float>(r, p); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8: the counting backend gives the native backend's answers") {
  Gen g(11);
  for (int b = 0; b < 2000; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i) {
      Ray<float> r;
      Triangle<float> t;
      triangle_case(g, r, t);
      isect::batch8::set_lane(rays, i, r);
      isect::batch8::set_lane(tris, i, t);
    }
    isect::batch8::TriangleHits8 a, c;
    isect::simd8::counting::ops() = 0;
    isect::batch8::detail::watertight<isect::simd8::counting::Backend>(rays, tris, c);
    CHECK(isect::simd8::counting::ops() > 0);
    isect::batch8::detail::watertight<isect::simd8::Native>(rays, tris, a);
    REQUIRE(a.mask == c.mask);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(isect::batch8::get_lane(a, i), isect::batch8::get_lane(c, i)));
  }
}

TEST_CASE("batch8: the counting backend sorts moller_trumbore's operations into the port classes docs/cost.md quotes") {
  // One batch of clear hits: the kernel is branch-free, so the counts are those of any batch.
  isect::batch8::Rays8 rays;
  isect::batch8::Triangles8 tris;
  for (int i = 0; i < 8; ++i) {
    isect::batch8::set_lane(rays, i, {{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY});
    isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  }
  namespace c = isect::simd8::counting;
  isect::batch8::TriangleHits8 h;
  c::reset();
  isect::batch8::detail::moller_trumbore<c::Backend>(rays, tris, h);
  // 27 mul, 1 div | 9 + 6 + 8 sub/add, u + v, t - tmax, 6 compares, 1 min | 5 ands, 3 keeps,
  // 1 movemask
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 32);
  CHECK(c::ops() == 69);
  c::reset();
  isect::batch8::detail::moller_trumbore_fma<c::Backend>(rays, tris, h);
  // the 14 fused operations leave the add class: 6 cross-product fms and 8 dot-product fma
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 18);
  CHECK(c::ops() == 55);
  CHECK(h.mask == 0xffu);
}

TEST_CASE("batch8: the counting backend's counts of the one-ray kernels, which docs/cost.md quotes") {
  const Ray<float> ray{{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY};
  isect::batch8::Triangles8 tris;
  for (int i = 0; i < 8; ++i) isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  namespace c = isect::simd8::counting;
  isect::batch8::TriangleHits8 h;
  c::reset();
  isect::batch8::detail::moller_trumbore_1ray<c::Backend>(isect::batch8::one_ray(ray), tris, h);
  // the 8-ray kernel less its tmin compare and one and (tmin is finite in a valid ray)
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 31);
  CHECK(c::ops() == 67);
  CHECK(h.mask == 0xffu);
  c::reset();
  isect::batch8::detail::moller_trumbore_fma_1ray<c::Backend>(isect::batch8::one_ray(ray), tris, h);
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 17);
  CHECK(c::ops() == 53);
  CHECK(h.mask == 0xffu);
  c::reset();
  isect::batch8::detail::watertight_1ray<c::Backend>(isect::batch8::watertight_one_ray(ray), tris, h);
  // no blends and no per-lane ray setup: 17 mul, 2 mul for u and v, 1 div | 15 + 3 + 2 + 2 + 1
  // sub/add, 5 min/max, 5 compares | 1 negation, 3 ands, 3 keeps, 1 or, 1 abs, 2 movemasks
  CHECK(c::mul_ops() == 20);
  CHECK(c::add_ops() == 33);
  CHECK(c::ops() == 64);
  CHECK(h.mask == 0xffu);
}
