// The seeded case families of the oracle (see isect/oracle_families.hpp).
//
// The adversarial families are built on small integer grids (scaled by powers of two), where the
// point on the edge/vertex, the origin and the direction are all exact float32 values, so the ray
// goes exactly through the feature at t = 1; half of them are then moved by one ulp.
#include "isect/oracle_families.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>

namespace isect::oracle {
namespace {

constexpr float kFltMax = std::numeric_limits<float>::max();

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * (double(g_() >> 11) * 0x1p-53); }
  int integer(int lo, int hi) { return lo + int(g_() % std::uint64_t(hi - lo + 1)); }
  bool coin() { return (g_() >> 63) != 0; }
  vec3<float> point(double lo, double hi) {
    return {float(uniform(lo, hi)), float(uniform(lo, hi)), float(uniform(lo, hi))};
  }
  vec3<float> grid(int lo, int hi, float scale) {
    return {float(integer(lo, hi)) * scale, float(integer(lo, hi)) * scale, float(integer(lo, hi)) * scale};
  }

 private:
  std::mt19937_64 g_;
};

vec3<double> dvec(const vec3<float>& v) { return {v.x, v.y, v.z}; }

// A unit direction from o towards target, rounded to float32 (as the sample suites do).
vec3<float> aim(const vec3<float>& o, const vec3<double>& target) {
  vec3<double> d = target - dvec(o);
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (len == 0) return {0, 0, 1};
  return {float(d.x / len), float(d.y / len), float(d.z / len)};
}

Ray<float> unbounded(const vec3<float>& o, const vec3<float>& d) { return {o, d, 0.0f, kFltMax}; }

// Move one component of the origin or the direction by one ulp, either way.
void nudge(Rng& rng, Ray<float>& r) {
  float* v = rng.coin() ? &r.o[rng.integer(0, 2)] : &r.d[rng.integer(0, 2)];
  *v = std::nextafter(*v, rng.coin() ? kFltMax : -kFltMax);
}

float pow2(Rng& rng, int lo, int hi) { return std::ldexp(1.0f, rng.integer(lo, hi)); }

bool flat_int_triangle(const vec3<float>& a, const vec3<float>& b, const vec3<float>& c) {
  const vec3<double> e1 = dvec(b) - dvec(a), e2 = dvec(c) - dvec(a);
  const vec3<double> n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
  return n.x == 0 && n.y == 0 && n.z == 0;  // exact: small integers
}

// A ray from a grid origin exactly through p at t = 1 (p - o is exact on these small grids).
Ray<float> through(Rng& rng, const vec3<float>& p, float scale) {
  vec3<float> o;
  do o = rng.grid(-24, 24, scale);
  while (o == p);
  return unbounded(o, p - o);
}

}  // namespace

std::vector<std::string> case_families(const std::string& primitive) {
  if (primitive == "triangle" || primitive == "box" || primitive == "patch")
    return {"random", "edges", "vertices", "grazing"};
  if (primitive == "sphere") return {"random", "grazing", "tangent"};
  return {};
}

std::vector<TriangleCase> make_triangle_cases(const std::string& family, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<TriangleCase> out;
  out.reserve(n);
  while (out.size() < n) {
    TriangleCase c;
    if (family == "random") {
      c.tri = {rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)};
      const vec3<double> centre = (dvec(c.tri.a) + dvec(c.tri.b) + dvec(c.tri.c)) / 3.0;
      const vec3<float> o = rng.point(-3, 3);
      const vec3<double> target = centre + vec3<double>(rng.uniform(-.5, .5), rng.uniform(-.5, .5), rng.uniform(-.5, .5));
      c.ray = unbounded(o, aim(o, target));
    } else if (family == "edges" || family == "vertices") {
      const float s = pow2(rng, -6, 6);
      c.tri = {rng.grid(-8, 8, s), rng.grid(-8, 8, s), rng.grid(-8, 8, s)};
      if (flat_int_triangle(c.tri.a, c.tri.b, c.tri.c)) continue;
      const vec3<float>* v[3] = {&c.tri.a, &c.tri.b, &c.tri.c};
      const int e = rng.integer(0, 2);
      vec3<float> p = *v[e];
      if (family == "edges") {
        const float lambda = float(rng.integer(1, 7)) / 8.0f;  // exact on the scaled grid
        p = *v[e] + (*v[(e + 1) % 3] - *v[e]) * lambda;
      }
      c.ray = through(rng, p, s);
      if (rng.coin()) nudge(rng, c.ray);
    } else if (family == "grazing") {
      const int kind = rng.integer(0, 2);
      if (kind == 0) {
        // Exactly parallel: a triangle in a plane z = h, a direction with dz = 0, the origin in the
        // plane (degenerate) or off it by a little (miss).
        const float h = float(rng.uniform(-1, 1));
        c.tri = {rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)};
        c.tri.a.z = c.tri.b.z = c.tri.c.z = h;
        vec3<float> o = rng.point(-3, 3);
        o.z = rng.coin() ? h : std::nextafter(h, rng.coin() ? 2.0f : -2.0f);
        vec3<float> d = aim(o, vec3<double>(rng.uniform(-1, 1), rng.uniform(-1, 1), h));
        d.z = 0;
        if (d.x == 0 && d.y == 0) continue;
        c.ray = unbounded(o, d);
      } else {
        // Nearly parallel: an in-plane direction tilted out of the plane by 2^-k.
        c.tri = {rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)};
        const vec3<double> a = dvec(c.tri.a), e1 = dvec(c.tri.b) - a, e2 = dvec(c.tri.c) - a;
        vec3<double> nrm{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
        const double nl = std::sqrt(nrm.x * nrm.x + nrm.y * nrm.y + nrm.z * nrm.z);
        if (!(nl > 1e-6)) continue;
        nrm /= nl;
        const double al = rng.uniform(-1, 1), be = rng.uniform(-1, 1);
        const vec3<double> inplane = e1 * al + e2 * be;
        const double tilt = std::ldexp(rng.coin() ? 1.0 : -1.0, -rng.integer(8, 40));
        const vec3<double> start = a + e1 * rng.uniform(-.2, .6) + e2 * rng.uniform(-.2, .6) - inplane * 2.0;
        const vec3<float> o{float(start.x + nrm.x * tilt), float(start.y + nrm.y * tilt), float(start.z + nrm.z * tilt)};
        c.ray = unbounded(o, aim(o, dvec(o) + inplane - nrm * (tilt * rng.uniform(0, 2))));
      }
    } else {
      throw std::invalid_argument("no triangle family '" + family + "'");
    }
    out.push_back(c);
  }
  return out;
}

std::vector<BoxCase> make_box_cases(const std::string& family, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<BoxCase> out;
  out.reserve(n);
  while (out.size() < n) {
    BoxCase c;
    if (family == "random") {
      const vec3<float> p = rng.point(-1, 1), q = rng.point(-1, 1);
      c.box = {glm::min(p, q), glm::max(p, q)};
      const vec3<double> centre = (dvec(c.box.lo) + dvec(c.box.hi)) * 0.5;
      const vec3<double> half = (dvec(c.box.hi) - dvec(c.box.lo)) * 0.75;
      const vec3<float> o = rng.point(-3, 3);
      const vec3<double> target = centre + vec3<double>(half.x * rng.uniform(-1, 1), half.y * rng.uniform(-1, 1),
                                                        half.z * rng.uniform(-1, 1));
      c.ray = unbounded(o, aim(o, target));
    } else if (family == "edges" || family == "vertices" || family == "grazing") {
      const float s = pow2(rng, -6, 6);
      vec3<float> lo = rng.grid(-8, 7, s), hi;
      for (int i = 0; i < 3; ++i) hi[i] = lo[i] + float(rng.integer(1, 8)) * s;
      c.box = {lo, hi};
      vec3<float> p;  // a point on the box's surface
      for (int i = 0; i < 3; ++i) p[i] = rng.coin() ? lo[i] : hi[i];  // a corner
      if (family == "edges") {
        const int i = rng.integer(0, 2);
        p[i] = lo[i] + (hi[i] - lo[i]) * (float(rng.integer(1, 7)) / 8.0f);
      }
      if (family == "grazing") {
        // In a face's plane: d_i = 0 and o_i on the bound (half of them moved by one ulp).
        const int i = rng.integer(0, 2);
        for (int j = 0; j < 3; ++j)
          if (j != i) p[j] = lo[j] + (hi[j] - lo[j]) * (float(rng.integer(-4, 12)) / 8.0f);
        c.ray = through(rng, p, s);
        c.ray.d[i] = 0;
        c.ray.o[i] = p[i];
        if (c.ray.d.x == 0 && c.ray.d.y == 0 && c.ray.d.z == 0) continue;
        if (rng.coin()) c.ray.o[i] = std::nextafter(p[i], rng.coin() ? kFltMax : -kFltMax);
      } else {
        c.ray = through(rng, p, s);
        if (rng.coin()) nudge(rng, c.ray);
      }
    } else {
      throw std::invalid_argument("no box family '" + family + "'");
    }
    out.push_back(c);
  }
  return out;
}

std::vector<SphereCase> make_sphere_cases(const std::string& family, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<SphereCase> out;
  out.reserve(n);
  while (out.size() < n) {
    SphereCase c;
    if (family == "random") {
      c.sphere = {rng.point(-1, 1), float(rng.uniform(0.05, 1))};
      const vec3<float> o = rng.point(-3, 3);
      const double r = c.sphere.r * 1.2;
      c.ray = unbounded(o, aim(o, dvec(c.sphere.c) + vec3<double>(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r))));
    } else if (family == "tangent" || family == "grazing") {
      // Exactly tangent: centre and radius on a grid, the direction a (3,4,0) or (1,0,0) pattern,
      // the origin offset from the centre by r along a unit normal of d (exact on the grid).
      const float s = pow2(rng, -6, 6);
      const int k = rng.integer(1, 6);
      const bool pyth = rng.coin();
      const float r = float(pyth ? 5 * k : k) * s;
      vec3<float> d = pyth ? vec3<float>(3, 4, 0) : vec3<float>(1, 0, 0);
      vec3<float> off = pyth ? vec3<float>(4.0f * k * s, -3.0f * k * s, 0) : vec3<float>(0, r, 0);
      const int perm = rng.integer(0, 2);
      auto rot = [perm](vec3<float> v) { return perm == 0 ? v : perm == 1 ? vec3<float>(v.z, v.x, v.y) : vec3<float>(v.y, v.z, v.x); };
      d = rot(d) * (rng.coin() ? 1.0f : -1.0f);
      off = rot(off) * (rng.coin() ? 1.0f : -1.0f);
      c.sphere = {rng.grid(-8, 8, s), r};
      const float back = float(rng.integer(2, 12));
      const vec3<float> o = c.sphere.c + off - d * (back * s);
      c.ray = unbounded(o, d);
      if (family == "tangent") {
        if (rng.coin()) nudge(rng, c.ray);
      } else {
        // Nearly tangent: the radius changed by a relative 2^-k.
        c.sphere.r = float(double(r) * (1.0 + std::ldexp(rng.coin() ? 1.0 : -1.0, -rng.integer(10, 22))));
      }
    } else {
      throw std::invalid_argument("no sphere family '" + family + "'");
    }
    out.push_back(c);
  }
  return out;
}

std::vector<PatchCase> make_patch_cases(const std::string& family, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<PatchCase> out;
  out.reserve(n);
  while (out.size() < n) {
    PatchCase c;
    if (family == "random") {
      c.patch = {rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1), rng.point(-1, 1)};
      const vec3<double> centre = (dvec(c.patch.p00) + dvec(c.patch.p10) + dvec(c.patch.p01) + dvec(c.patch.p11)) / 4.0;
      const vec3<float> o = rng.point(-3, 3);
      c.ray = unbounded(o, aim(o, centre + vec3<double>(rng.uniform(-.5, .5), rng.uniform(-.5, .5), rng.uniform(-.5, .5))));
    } else if (family == "edges" || family == "vertices" || family == "grazing") {
      // A height-field cell on a grid; the patch edges are straight segments between corners.
      const float s = pow2(rng, -6, 6);
      const float x0 = float(rng.integer(-8, 7)) * s, y0 = float(rng.integer(-8, 7)) * s;
      const float x1 = x0 + float(rng.integer(1, 8)) * s, y1 = y0 + float(rng.integer(1, 8)) * s;
      auto h = [&] { return float(rng.integer(-8, 8)) * s; };
      if (family == "grazing") {
        const float z = h();
        c.patch = {{x0, y0, z}, {x1, y0, z}, {x0, y1, z}, {x1, y1, z}};  // a flat cell
        vec3<float> o = rng.grid(-24, 24, s);
        o.z = rng.coin() ? z : std::nextafter(z, rng.coin() ? kFltMax : -kFltMax);
        vec3<float> target{x0 + (x1 - x0) * 0.5f, y0 + (y1 - y0) * 0.5f, z};
        vec3<float> d = target - o;
        d.z = rng.coin() ? 0.0f : std::ldexp(d.z == 0 ? 1.0f : d.z, -rng.integer(10, 30));
        if (d.x == 0 && d.y == 0) continue;
        c.ray = unbounded(o, d);
      } else {
        c.patch = {{x0, y0, h()}, {x1, y0, h()}, {x0, y1, h()}, {x1, y1, h()}};
        const vec3<float>* corners[4] = {&c.patch.p00, &c.patch.p10, &c.patch.p11, &c.patch.p01};
        const int e = rng.integer(0, 3);
        vec3<float> p = *corners[e];
        if (family == "edges") {
          const float lambda = float(rng.integer(1, 7)) / 8.0f;
          p = *corners[e] + (*corners[(e + 1) % 4] - *corners[e]) * lambda;
        }
        c.ray = through(rng, p, s);
        if (rng.coin()) nudge(rng, c.ray);
      }
    } else {
      throw std::invalid_argument("no patch family '" + family + "'");
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace isect::oracle
