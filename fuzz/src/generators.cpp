// The case generators. Geometry is aimed in double and each value rounded once to float32; the
// rounding moves a ray off its exact aim by at most half an ULP per coordinate, which is the point:
// the cases land within rounding of the edges, vertices and tangents they aim at.
#include "isect/fuzz/generators.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "isect/fp.hpp"
#include "isect/fuzz/detmath.hpp"
#include "isect/fuzz/rng.hpp"

namespace isect::fuzz {
namespace {

using d3 = glm::dvec3;
using detmath::sincos_turns;
using detmath::SinCos;
constexpr float kFltMax = FLT_MAX;

vec3<float> f3(const d3& v) { return {float(v.x), float(v.y), float(v.z)}; }
d3 D(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }

// Angles are drawn in turns and their sines taken by detmath (no libm: the cases are the same
// bits under any C library).
[[gnu::always_inline]] inline d3 unit_vector(Rng& r) {
  const double z = r.uniform(-1, 1);
  const detmath::Point3 p = detmath::sphere_point(z, r.unit());
  return {p.x, p.y, p.z};
}
// cos(turn) * a + sin(turn) * b.
[[gnu::always_inline]] inline d3 rotate(double turn, const d3& a, const d3& b) {
  const SinCos sc = sincos_turns(turn);
  return sc.cos * a + sc.sin * b;
}
// Draws are taken in the order they are written: C++ leaves the order of a call's arguments and of
// an operator's operands unspecified, so no expression below takes two draws from r but a braced
// list (evaluated left to right).
[[gnu::always_inline]] inline d3 in_cube(Rng& r, double h) { return {r.uniform(-h, h), r.uniform(-h, h), r.uniform(-h, h)}; }
// A unit vector times a length uniform in [lo, hi) (the length drawn first).
[[gnu::always_inline]] inline d3 scaled_unit(Rng& r, double lo, double hi) {
  const double len = r.uniform(lo, hi);
  return len * unit_vector(r);
}
// A unit vector times a length log-uniform in [10^a, 10^b] (the length drawn first).
[[gnu::always_inline]] inline d3 log_scaled_unit(Rng& r, double a, double b) {
  const double len = r.log10_uniform(a, b);
  return len * unit_vector(r);
}
// Any unit vector perpendicular to n (n unit).
[[gnu::always_inline]] inline d3 perpendicular(const d3& n) {
  const d3 a = std::abs(n.x) < 0.6 ? d3(1, 0, 0) : d3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}
// Direction from o towards target, normalised then rounded: a unit vector rounded to float32,
// as the sample suites have it.
[[gnu::always_inline]] inline vec3<float> aim(const d3& o, const d3& target) {
  d3 d = target - o;
  const double len = glm::length(d);
  if (!(len > 0)) return {0.f, 0.f, 1.f};
  return f3(d * (1 / len));
}
[[gnu::always_inline]] inline Ray<float> make_ray(const d3& o, const d3& target, float tmin = 0.f, float tmax = kFltMax) {
  const vec3<float> of = f3(o);
  return {of, aim(D(of), target), tmin, tmax};
}

// A far shape's size, at least 2^7 float ULPs of its distance, so its float32 vertices do not
// collapse into a degenerate shape (the family aims at rounding of the ray, not at zero extent).
double far_size(double size, double dist) { return std::max(size, dist * 0x1p-16); }

// Occasionally a finite tmax near the expected hit distance, so the range ends are exercised.
void maybe_bound(Rng& r, Ray<float>& ray, double dist) {
  if (r.coin(0.125)) ray.tmax = float(dist * r.uniform(0.9, 1.1));
}

// ---- bits: raw patterns -------------------------------------------------------------------
// The raw patterns, one per value of a pick in [0, 13], each from 32 more random bits b:
// bits = base | (b & mask). Case 0 is a quiet NaN, 1 a NaN with payload, 2 -NaN, 3 and 4
// +-infinity, 5 and 6 +-0, 7 and 8 a +- subnormal, 9 +-FLT_MAX, 10 +-FLT_MIN, 11 +-FLT_TRUE_MIN
// (the sign from b's top bit: a coin), 12 and 13 anything at all.
struct Special { std::uint32_t base, mask; };
constexpr Special kSpecial[14] = {
    {0x7fc00000u, 0},          {0x7f800001u, 0x007fffffu}, {0xffc00000u, 0},
    {0x7f800000u, 0},          {0xff800000u, 0},           {0x00000000u, 0},
    {0x80000000u, 0},          {0x00000001u, 0x007fffffu}, {0x80000001u, 0x007fffffu},
    {0x7f7fffffu, 0x80000000u}, {0x00800000u, 0x80000000u}, {0x00000001u, 0x80000000u},
    {0x00000000u, 0xffffffffu}, {0x00000000u, 0xffffffffu}};
constexpr int kSpecialCases = int(sizeof kSpecial / sizeof kSpecial[0]);
// One draw decides a float: its low 32 bits below 2^32/3 replace it (probability 1/3 - 2^-33),
// the low 32 bits mod 14 pick the pattern (uniform within 1e-8 whether replaced or not), the
// high 32 bits are b.
constexpr std::uint32_t kHitBelow = 0x55555555u;
inline float special_of(std::uint64_t draw) {
  const Special& s = kSpecial[std::uint32_t(draw) % std::uint32_t(kSpecialCases)];
  return bits_float(s.base | (std::uint32_t(draw >> 32) & s.mask));
}
// Replace each of n floats with a raw pattern with probability 1/3; at least one is replaced.
// Without branches on the draws.
void scramble(Rng& r, float* v, int n) {
  bool any = false;
  for (int k = 0; k < n; ++k) {
    const std::uint64_t draw = r.next();
    const bool hit = std::uint32_t(draw) < kHitBelow;
    v[k] = hit ? special_of(draw) : v[k];
    any = any | hit;
  }
  if (!any) v[r.range(0, n - 1)] = special_of(r.next());
}
void scramble_ray(Rng& r, Ray<float>& ray, float* shape, int n_shape) {
  float v[8 + 12];
  const float ray_v[8] = {ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, ray.tmin, ray.tmax};
  std::copy(ray_v, ray_v + 8, v);
  std::copy(shape, shape + n_shape, v + 8);
  scramble(r, v, 8 + n_shape);
  ray = {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], v[7]};
  std::copy(v + 8, v + 8 + n_shape, shape);
}

// ---- triangle -----------------------------------------------------------------------------
enum TriFamily { T_RANDOM, T_EDGE, T_VERTEX, T_FAR, T_GRAZING, T_SLIVER, T_SELFHIT, T_SCALE, T_BITS };

d3 bary(const Triangle<float>& t, double u, double v) {
  return (1 - u - v) * D(t.a) + u * D(t.b) + v * D(t.c);
}
Triangle<float> tri_of(const d3& a, const d3& b, const d3& c) { return {f3(a), f3(b), f3(c)}; }
// Three vertices in the cube of half-side h around centre, a then b then c.
Triangle<float> tri_in_cube(Rng& r, const d3& centre, double h) {
  const d3 a = centre + in_cube(r, h), b = centre + in_cube(r, h), c = centre + in_cube(r, h);
  return tri_of(a, b, c);
}
// The point of barycentric (u, v), u uniform in [ulo, uhi) drawn before v in [vlo, vhi).
d3 bary_draw(Rng& r, const Triangle<float>& t, double ulo, double uhi, double vlo, double vhi) {
  const double u = r.uniform(ulo, uhi), v = r.uniform(vlo, vhi);
  return bary(t, u, v);
}

void tri_random(Rng& r, TriangleCase& c) {
  c.tri[0] = tri_in_cube(r, d3(0), 1);
  const d3 o = 3.0 * unit_vector(r);
  const d3 target = bary_draw(r, c.tri[0], -0.2, 1.0, -0.2, 1.0);
  c.ray = make_ray(o, target);
  maybe_bound(r, c.ray, glm::length(target - o));
}

void tri_edge(Rng& r, TriangleCase& c) {
  // Two triangles on opposite sides of the shared edge p-q, folded by up to ±60 degrees.
  const d3 p = in_cube(r, 1), q = p + scaled_unit(r, 0.2, 1.5);
  const d3 e = glm::normalize(q - p);
  const d3 n1 = perpendicular(e), n2 = glm::cross(e, n1);
  const d3 mid = 0.5 * (p + q);
  const double fold = r.uniform(-1.0 / 6, 1.0 / 6);  // turns
  const d3 side1 = n1, side2 = -rotate(fold, n1, n2);
  const double along1 = r.uniform(-0.4, 0.4), out1 = r.uniform(0.1, 1.0);
  const double along2 = r.uniform(-0.4, 0.4), out2 = r.uniform(0.1, 1.0);
  const d3 r1 = mid + along1 * (q - p) + out1 * side1;
  const d3 r2 = mid + along2 * (q - p) + out2 * side2;
  // A quarter of the meshes sit far from the origin, where the rounding of the ray is coarser.
  const d3 off = r.coin(0.25) ? log_scaled_unit(r, 2, 5) : d3(0);
  const d3 pf = D(f3(p + off)), qf = D(f3(q + off));
  c.count = 2;
  c.tri[0] = {f3(pf), f3(qf), f3(r1 + off)};
  c.tri[1] = {f3(qf), f3(pf), f3(r2 + off)};
  // The aim: a point of the float edge, itself rounded (so within an ULP of the edge).
  const d3 x = pf + r.uniform(0.02, 0.98) * (qf - pf);
  // The ray must see both triangles with the same orientation (the pair projects to two sides of
  // the edge, not folded over each other), or the exact union near the edge has holes of its own.
  const d3 na = glm::normalize(glm::cross(qf - pf, D(c.tri[0].c) - pf));
  const d3 nb = glm::normalize(glm::cross(pf - qf, D(c.tri[1].c) - qf));
  const d3 normal = glm::normalize(na + nb);
  d3 dir = normal;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const double across = r.uniform(-1, 1), along = r.uniform(-1, 1);
    const d3 cand = glm::normalize(normal + 0.8 * across * n1 + 0.8 * along * e);
    if (glm::dot(cand, na) > 0.05 && glm::dot(cand, nb) > 0.05) { dir = cand; break; }
  }
  dir *= r.sign();
  c.ray = make_ray(x + r.uniform(0.5, 4) * dir, x);
}

void tri_vertex(Rng& r, TriangleCase& c) {
  // A closed fan of n triangles around v: ring angles with gaps below half a turn, heights off
  // the plane.
  const int n = r.range(4, kMaxGroup);
  const d3 v = in_cube(r, 1), nrm = unit_vector(r);
  const d3 e1 = perpendicular(nrm), e2 = glm::cross(nrm, e1);
  double w[kMaxGroup], sum = 0;
  for (int k = 0; k < n; ++k) sum += (w[k] = r.uniform(0.5, 1.5));
  const d3 off = r.coin(0.25) ? log_scaled_unit(r, 2, 5) : d3(0);
  double radius[kMaxGroup], height[kMaxGroup];
  d3 radial[kMaxGroup];  // in the fan's plane, kept for a flattened rebuild
  double ang = r.unit();  // turns
  const double per_weight = 1 / sum;
  for (int k = 0; k < n; ++k) {
    radius[k] = r.uniform(0.2, 1.0);
    radial[k] = rotate(ang, e1, e2);
    height[k] = r.uniform(-0.3, 0.3);
    ang += w[k] * per_weight;
  }
  const d3 centre = v + off;
  const vec3<float> vf32 = f3(centre);
  const d3 vf = D(vf32);
  c.count = n;
  vec3<float> ring[kMaxGroup];
  auto build = [&](double lift) {
    for (int k = 0; k < n; ++k) ring[k] = f3(centre + radius[k] * (radial[k] + lift * height[k] * nrm));
    for (int k = 0; k < n; ++k) c.tri[k] = {vf32, ring[k], ring[k + 1 == n ? 0 : k + 1]};
  };
  build(1.0);
  // From above the fan (within 70 degrees of its normal), aimed at the vertex, and from a side
  // that sees every triangle with the same orientation: the fan then projects to a disc around
  // the vertex instead of folding over itself. A direction d sees triangle k when the cosine of
  // d and its normal tn[k] is above 0.05: dot(d, tn) > 0.05 |tn| for a unit d, squared so no
  // normal is normalised.
  d3 tn[kMaxGroup];
  double lim[kMaxGroup];
  for (int k = 0; k < n; ++k) {
    tn[k] = glm::cross(D(ring[k]) - vf, D(ring[k + 1 == n ? 0 : k + 1]) - vf);
    lim[k] = 0.0025 * glm::dot(tn[k], tn[k]);
  }
  auto sees_all = [&](const d3& d) {
    bool all = true;
    for (int k = 0; k < n; ++k) {
      const double dt = glm::dot(d, tn[k]);
      all = all & (dt > 0) & (dt * dt > lim[k]);
    }
    return all;
  };
  d3 dir = nrm;
  bool found = false;
  for (int attempt = 0; attempt < 8 && !found; ++attempt) {
    const double tilt = r.uniform(0, 70.0 / 360) * (attempt < 4 ? 1.0 : 0.3);  // turns
    const d3 cand = rotate(tilt, nrm, rotate(r.unit(), e1, e2));
    if (sees_all(cand)) { dir = cand; found = true; }
  }
  // Too wild to see unfolded from anywhere we tried: flatten the fan, view along its normal.
  if (!found && !sees_all(nrm)) build(0.0);
  const double dist = r.uniform(0.5, 4), side = r.sign();
  c.ray = make_ray(vf + dist * side * dir, vf);
}

void tri_far(Rng& r, TriangleCase& c) {
  const d3 centre = log_scaled_unit(r, 3, 7);
  const double size = far_size(r.log10_uniform(-2, 0), glm::length(centre));
  c.tri[0] = tri_in_cube(r, centre, size);
  const d3 o = in_cube(r, 1);
  const d3 target = bary_draw(r, c.tri[0], -0.1, 1.0, -0.1, 1.0);
  c.ray = make_ray(o, target);
}

void tri_grazing(Rng& r, TriangleCase& c) {
  c.tri[0] = tri_in_cube(r, d3(0), 1);
  const d3 a = D(c.tri[0].a), b = D(c.tri[0].b), cc = D(c.tri[0].c);
  d3 n = glm::cross(b - a, cc - a);
  if (!(glm::length(n) > 0)) n = d3(0, 0, 1);
  n = glm::normalize(n);
  const d3 w = perpendicular(n), w2 = glm::cross(n, w);
  const double phi = r.unit(), eps = std::ldexp(1.0, -r.range(4, 26));  // phi in turns
  const d3 dir = glm::normalize(rotate(phi, w, w2) + r.sign() * eps * n);
  const d3 target = bary_draw(r, c.tri[0], -0.05, 0.7, -0.05, 0.7);
  c.ray = make_ray(target - r.uniform(0.5, 3) * dir, target);
}

void tri_sliver(Rng& r, TriangleCase& c) {
  const d3 a = in_cube(r, 1);
  const d3 b = a + scaled_unit(r, 0.5, 2);
  const double tiny = std::ldexp(1.0, -r.range(8, 26));
  d3 cc;
  if (r.coin()) {
    cc = a + tiny * unit_vector(r);  // needle: a and c almost coincide
  } else {
    const d3 e = glm::normalize(b - a);
    cc = a + r.uniform(0.1, 0.9) * (b - a) + tiny * perpendicular(e);  // cap: c almost on a-b
  }
  c.tri[0] = tri_of(a, b, cc);
  const d3 target = bary_draw(r, c.tri[0], 0, 0.9, 0, 0.1);
  const d3 o = target + scaled_unit(r, 1, 3);
  c.ray = make_ray(o, target);
}

void tri_selfhit(Rng& r, TriangleCase& c) {
  c.tri[0] = tri_in_cube(r, d3(0), 1);
  const double u = r.uniform(0.02, 0.9), v = r.uniform(0.02, 0.98 - u);
  const d3 o = bary(c.tri[0], u, v);  // rounded: on, in front of or behind the plane
  const vec3<float> of = f3(o);
  const float tmin = r.coin() ? 0.f : float(std::ldexp(1.0, -r.range(8, 24)));
  c.ray = {of, f3(unit_vector(r)), tmin, kFltMax};
}

void tri_scale(Rng& r, TriangleCase& c) {
  tri_random(r, c);
  // Powers of two scale exactly (until overflow or gradual underflow), so the shape is the same;
  // only the products inside the routines overflow or underflow.
  const int e = r.sign() > 0 ? r.range(44, 100) : -r.range(44, 100);
  const float s = std::ldexp(1.0f, e / 2), s2 = std::ldexp(1.0f, e - e / 2);
  auto sc = [&](vec3<float> p) { return (p * s) * s2; };
  c.tri[0] = {sc(c.tri[0].a), sc(c.tri[0].b), sc(c.tri[0].c)};
  c.ray.o = sc(c.ray.o);
  c.ray.d = c.ray.d * std::ldexp(1.0f, r.range(-20, 20));
  c.ray.tmax = kFltMax;
}

void tri_bits(Rng& r, TriangleCase& c) {
  tri_random(r, c);
  float shape[9] = {c.tri[0].a.x, c.tri[0].a.y, c.tri[0].a.z, c.tri[0].b.x, c.tri[0].b.y,
                    c.tri[0].b.z, c.tri[0].c.x, c.tri[0].c.y, c.tri[0].c.z};
  scramble_ray(r, c.ray, shape, 9);
  c.tri[0] = {{shape[0], shape[1], shape[2]}, {shape[3], shape[4], shape[5]}, {shape[6], shape[7], shape[8]}};
}

// ---- box ----------------------------------------------------------------------------------
enum BoxFamily { B_RANDOM, B_PARALLEL, B_EDGE, B_FLAT, B_FAR, B_BITS };

Box<float> box_random(Rng& r, const d3& centre, double size) {
  const d3 a = centre + in_cube(r, size), b = centre + in_cube(r, size);
  return {f3(glm::min(a, b)), f3(glm::max(a, b))};
}
d3 in_box(Rng& r, const Box<float>& b, double grow) {
  d3 p;
  for (int k = 0; k < 3; ++k) {
    const double lo = b.lo[k], hi = b.hi[k], m = 0.5 * (lo + hi), h = 0.5 * (hi - lo) * grow;
    p[k] = r.uniform(m - h, m + h);
  }
  return p;
}

void box_random_case(Rng& r, BoxCase& c) {
  c.box = box_random(r, d3(0), 1);
  const d3 o = 3.0 * unit_vector(r), target = in_box(r, c.box, 1.3);
  c.ray = make_ray(o, target);
  maybe_bound(r, c.ray, glm::length(target - o));
}

void box_parallel(Rng& r, BoxCase& c) {
  c.box = box_random(r, d3(0), 1);
  const d3 o = 3.0 * unit_vector(r), target = in_box(r, c.box, 1.3);
  c.ray = make_ray(o, target);
  // Zero one or two direction components (either sign of zero) and put the origin on, inside or
  // outside those slabs; sometimes also exactly on a slab plane of a moving axis.
  const int zeros = r.range(1, 2), first = r.range(0, 2);
  for (int z = 0; z < zeros; ++z) {
    const int k = (first + z) % 3;
    c.ray.d[k] = r.coin() ? 0.f : -0.f;
    switch (r.range(0, 3)) {
      case 0: c.ray.o[k] = c.box.lo[k]; break;
      case 1: c.ray.o[k] = c.box.hi[k]; break;
      case 2: c.ray.o[k] = float(in_box(r, c.box, 0.9)[k]); break;
      default: c.ray.o[k] = float(in_box(r, c.box, 2.0)[k]); break;
    }
  }
  if (r.coin(0.25)) {
    const int k = (first + zeros) % 3;  // a non-zero axis
    c.ray.o[k] = r.coin() ? c.box.lo[k] : c.box.hi[k];
  }
}

void box_edge(Rng& r, BoxCase& c) {
  c.box = box_random(r, d3(0), 1);
  d3 target = in_box(r, c.box, 1.0);
  const int fixed = r.range(2, 3), first = r.range(0, 2);  // 2: an edge, 3: a corner
  for (int z = 0; z < fixed; ++z) {
    const int k = (first + z) % 3;
    target[k] = r.coin() ? c.box.lo[k] : c.box.hi[k];
  }
  const d3 o = target + scaled_unit(r, 1, 4);
  c.ray = make_ray(o, target);
}

void box_flat(Rng& r, BoxCase& c) {
  c.box = box_random(r, d3(0), 1);
  const int k = r.range(0, 2);
  if (r.coin()) c.box.hi[k] = c.box.lo[k]; else c.box.lo[k] = c.box.hi[k];
  const d3 o = 3.0 * unit_vector(r), target = in_box(r, c.box, 1.3);
  c.ray = make_ray(o, target);
}

void box_far(Rng& r, BoxCase& c) {
  const d3 centre = log_scaled_unit(r, 3, 7);
  c.box = box_random(r, centre, far_size(r.log10_uniform(-2, 0), glm::length(centre)));
  const d3 o = in_cube(r, 1), target = in_box(r, c.box, 1.3);
  c.ray = make_ray(o, target);
}

void box_bits(Rng& r, BoxCase& c) {
  box_random_case(r, c);
  float s[6] = {c.box.lo.x, c.box.lo.y, c.box.lo.z, c.box.hi.x, c.box.hi.y, c.box.hi.z};
  scramble_ray(r, c.ray, s, 6);
  c.box = {{s[0], s[1], s[2]}, {s[3], s[4], s[5]}};
}

// ---- sphere -------------------------------------------------------------------------------
enum SphereFamily { S_RANDOM, S_FAR, S_GRAZING, S_SELFHIT, S_INSIDE, S_GROUND, S_BITS };

void sphere_random(Rng& r, SphereCase& c) {
  const d3 centre = in_cube(r, 1);
  const double rad = r.uniform(0.1, 1);
  c.sphere = {f3(centre), float(rad)};
  const d3 o = centre + scaled_unit(r, 2, 4), target = centre + in_cube(r, 1.2 * rad);
  c.ray = make_ray(o, target);
  maybe_bound(r, c.ray, glm::length(target - o));
}

void sphere_far(Rng& r, SphereCase& c) {
  const d3 centre = log_scaled_unit(r, 3, 7);
  const double rad = r.log10_uniform(-2, 0);
  c.sphere = {f3(centre), float(rad)};
  const d3 o = in_cube(r, 1), target = D(c.sphere.c) + in_cube(r, 1.2 * rad);
  c.ray = make_ray(o, target);
}

void sphere_grazing(Rng& r, SphereCase& c) {
  const d3 centre = in_cube(r, 1);
  const double rad = r.log10_uniform(-1, 1);
  c.sphere = {f3(centre), float(rad)};
  const d3 cf = D(c.sphere.c), dir = unit_vector(r), side = perpendicular(dir);
  // Aimed past the centre at distance r (1 ± 2^-k): just inside or just outside the tangent.
  const double sgn = r.sign();
  const double off = double(c.sphere.r) * (1 + sgn * std::ldexp(1.0, -r.range(4, 30)));
  const d3 target = cf + off * side;
  c.ray = make_ray(target - r.uniform(2, 5) * rad * dir, target);
}

void sphere_selfhit(Rng& r, SphereCase& c) {
  const d3 centre = in_cube(r, 1);
  const double rad = r.log10_uniform(-1, 1);
  c.sphere = {f3(centre), float(rad)};
  const d3 n = unit_vector(r);
  const vec3<float> o = f3(D(c.sphere.c) + double(c.sphere.r) * n);
  // Leaving the surface (the usual secondary ray) or going back in through it.
  d3 dir = unit_vector(r);
  if (r.coin(0.75) ? glm::dot(dir, n) < 0 : glm::dot(dir, n) > 0) dir = -dir;
  const float tmin = r.coin() ? 0.f : float(std::ldexp(1.0, -r.range(8, 24)));
  c.ray = {o, f3(dir), tmin, kFltMax};
}

void sphere_inside(Rng& r, SphereCase& c) {
  const d3 centre = in_cube(r, 1);
  const double rad = r.log10_uniform(-1, 2);
  c.sphere = {f3(centre), float(rad)};
  // Uniform in the ball: the radius has density 3 s^2 on [0, 1], that of the largest of three
  // uniform draws (the cube root of one, without libm).
  const double s = std::max({r.unit(), r.unit(), r.unit()});
  const d3 o = D(c.sphere.c) + double(c.sphere.r) * s * 0.999 * unit_vector(r);
  c.ray = {f3(o), f3(unit_vector(r)), 0.f, kFltMax};
}

void sphere_ground(Rng& r, SphereCase& c) {
  // A huge sphere as a floor: centre (0, -R, 0), the camera just above its top.
  const double R = r.log10_uniform(3, 7);
  c.sphere = {f3(d3(0, -R, 0)), float(R)};
  const d3 o{r.uniform(-10, 10), r.log10_uniform(-3, 1), r.uniform(-10, 10)};
  const SinCos az = sincos_turns(r.unit());
  const double elev = r.coin(0.8) ? -r.log10_uniform(-4, 0) : r.uniform(0, 0.5);  // mostly down
  const d3 dir = glm::normalize(d3(az.cos, elev, az.sin));
  c.ray = {f3(o), f3(dir), 0.f, kFltMax};
}

void sphere_bits(Rng& r, SphereCase& c) {
  sphere_random(r, c);
  float s[4] = {c.sphere.c.x, c.sphere.c.y, c.sphere.c.z, c.sphere.r};
  scramble_ray(r, c.ray, s, 4);
  c.sphere = {{s[0], s[1], s[2]}, s[3]};
}

// ---- patch --------------------------------------------------------------------------------
enum PatchFamily { P_RANDOM, P_GRAZING, P_EDGE, P_PLANAR, P_FAR, P_SADDLE, P_BITS };

Patch<float> cell(double x0, double y0, double sx, double sy, double h00, double h10, double h01,
                  double h11) {
  const float fx0 = float(x0), fy0 = float(y0), fx1 = float(x0 + sx), fy1 = float(y0 + sy);
  return {{fx0, fy0, float(h00)}, {fx1, fy0, float(h10)}, {fx0, fy1, float(h01)}, {fx1, fy1, float(h11)}};
}
Patch<float> random_cell(Rng& r, const d3& at, double size) {
  const double sx = size * r.uniform(0.3, 1), sy = size * r.uniform(0.3, 1);
  const double h00 = at.z + size * r.uniform(-1, 1), h10 = at.z + size * r.uniform(-1, 1);
  const double h01 = at.z + size * r.uniform(-1, 1), h11 = at.z + size * r.uniform(-1, 1);
  return cell(at.x - sx / 2, at.y - sy / 2, sx, sy, h00, h10, h01, h11);
}
d3 on_patch(const Patch<float>& p, double u, double v) {
  return (1 - u) * (1 - v) * D(p.p00) + u * (1 - v) * D(p.p10) + (1 - u) * v * D(p.p01) +
         u * v * D(p.p11);
}
// The point of (u, v) with u and then v uniform in [lo, hi).
d3 on_patch_draw(Rng& r, const Patch<float>& p, double lo, double hi) {
  const double u = r.uniform(lo, hi), v = r.uniform(lo, hi);
  return on_patch(p, u, v);
}

void patch_random(Rng& r, PatchCase& c) {
  c.patch = random_cell(r, in_cube(r, 0.5), 1);
  const d3 target = on_patch_draw(r, c.patch, -0.2, 1.2);
  const d3 o = target + scaled_unit(r, 2, 4);
  c.ray = make_ray(o, target);
  maybe_bound(r, c.ray, glm::length(target - o));
}

void patch_grazing(Rng& r, PatchCase& c) {
  c.patch = random_cell(r, in_cube(r, 0.5), 1);
  const d3 target = on_patch_draw(r, c.patch, 0, 1);
  const SinCos az = sincos_turns(r.unit());
  const double sgn = r.sign(), eps = sgn * std::ldexp(1.0, -r.range(4, 24));
  const d3 dir = glm::normalize(d3(az.cos, az.sin, eps));
  c.ray = make_ray(target - r.uniform(0.5, 3) * dir, target);
}

void patch_edge(Rng& r, PatchCase& c) {
  c.patch = random_cell(r, in_cube(r, 0.5), 1);
  double u = r.unit(), v = r.unit();
  switch (r.range(0, 2)) {
    case 0: u = r.coin() ? 0 : 1; break;
    case 1: v = r.coin() ? 0 : 1; break;
    default: u = r.coin() ? 0 : 1; v = r.coin() ? 0 : 1; break;  // a corner
  }
  const d3 target = on_patch(c.patch, u, v);
  if (r.coin(1.0 / 3)) {  // vertical ray straight down (or up) through the edge point
    const double s = r.sign();
    const vec3<float> o = f3(target + d3(0, 0, s * r.uniform(1, 3)));
    c.ray = {o, {0.f, 0.f, float(-s)}, 0.f, kFltMax};
  } else {
    c.ray = make_ray(target + scaled_unit(r, 1, 3), target);
  }
}

void patch_planar(Rng& r, PatchCase& c) {
  // Heights are multiples of 2^-10 in [-1, 1], so h11 = h10 + h01 - h00 is exact in float:
  // the patch is exactly planar and the ray's quadratic degenerates to a linear equation.
  auto q = [&] { return std::ldexp(double(r.range(-1024, 1024)), -10); };
  const double x0 = r.uniform(-1, 0), y0 = r.uniform(-1, 0), sx = r.uniform(0.3, 1), sy = r.uniform(0.3, 1);
  const double h00 = q();
  if (r.coin()) {
    c.patch = cell(x0, y0, sx, sy, h00, h00, h00, h00);  // flat
  } else {
    const double h10 = q(), h01 = q();
    c.patch = cell(x0, y0, sx, sy, h00, h10, h01, h10 + h01 - h00);
  }
  const d3 target = on_patch_draw(r, c.patch, -0.2, 1.2);
  c.ray = make_ray(target + scaled_unit(r, 1, 4), target);
}

void patch_far(Rng& r, PatchCase& c) {
  const d3 centre = log_scaled_unit(r, 3, 7);
  c.patch = random_cell(r, centre, far_size(r.log10_uniform(-2, 0), glm::length(centre)));
  const d3 target = on_patch_draw(r, c.patch, -0.1, 1.1);
  c.ray = make_ray(in_cube(r, 1), target);
}

void patch_saddle(Rng& r, PatchCase& c) {
  const double a = r.log10_uniform(-2, 0.3), z = r.uniform(-0.5, 0.5);
  const double x0 = r.uniform(-1, 0), y0 = r.uniform(-1, 0), sx = r.uniform(0.3, 1), sy = r.uniform(0.3, 1);
  auto j = [&] { return r.coin(0.5) ? 0.0 : a * r.uniform(-1e-3, 1e-3); };
  const double j00 = j(), j10 = j(), j01 = j(), j11 = j();
  c.patch = cell(x0, y0, sx, sy, z + a + j00, z - a + j10, z - a + j01, z + a + j11);
  const d3 target = on_patch_draw(r, c.patch, -0.1, 1.1);
  c.ray = make_ray(target + scaled_unit(r, 1, 4), target);
}

void patch_bits(Rng& r, PatchCase& c) {
  patch_random(r, c);
  float s[12] = {c.patch.p00.x, c.patch.p00.y, c.patch.p00.z, c.patch.p10.x, c.patch.p10.y, c.patch.p10.z,
                 c.patch.p01.x, c.patch.p01.y, c.patch.p01.z, c.patch.p11.x, c.patch.p11.y, c.patch.p11.z};
  scramble_ray(r, c.ray, s, 12);
  c.patch = {{s[0], s[1], s[2]}, {s[3], s[4], s[5]}, {s[6], s[7], s[8]}, {s[9], s[10], s[11]}};
}

const std::vector<std::string> kTriangleFamilies = {"random", "edge", "vertex", "far", "grazing",
                                                    "sliver", "selfhit", "scale", "bits"};
const std::vector<std::string> kBoxFamilies = {"random", "parallel", "edge", "flat", "far", "bits"};
const std::vector<std::string> kSphereFamilies = {"random", "far", "grazing", "selfhit", "inside", "ground", "bits"};
const std::vector<std::string> kPatchFamilies = {"random", "grazing", "edge", "planar", "far", "saddle", "bits"};

}  // namespace

const std::vector<std::string>& family_names(Primitive p) {
  switch (p) {
    case Primitive::triangle: return kTriangleFamilies;
    case Primitive::box: return kBoxFamilies;
    case Primitive::sphere: return kSphereFamilies;
    case Primitive::patch: break;
  }
  return kPatchFamilies;
}

int family_index(Primitive p, std::string_view name) {
  const auto& f = family_names(p);
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f[k] == name) return int(k);
  return -1;
}

bool is_group_family(Primitive p, int family) {
  return p == Primitive::triangle && (family == T_EDGE || family == T_VERTEX);
}
bool is_bits_family(Primitive p, int family) {
  return family == int(family_names(p).size()) - 1;  // `bits` is last everywhere
}

void generate(int family, std::uint64_t seed, std::uint64_t index, TriangleCase& c) {
  Rng r(seed, index, 0x100 + unsigned(family));
  c.count = 1;
  switch (family) {
    case T_RANDOM: tri_random(r, c); break;
    case T_EDGE: tri_edge(r, c); break;
    case T_VERTEX: tri_vertex(r, c); break;
    case T_FAR: tri_far(r, c); break;
    case T_GRAZING: tri_grazing(r, c); break;
    case T_SLIVER: tri_sliver(r, c); break;
    case T_SELFHIT: tri_selfhit(r, c); break;
    case T_SCALE: tri_scale(r, c); break;
    default: tri_bits(r, c); break;
  }
}

void generate(int family, std::uint64_t seed, std::uint64_t index, BoxCase& c) {
  Rng r(seed, index, 0x200 + unsigned(family));
  switch (family) {
    case B_RANDOM: box_random_case(r, c); break;
    case B_PARALLEL: box_parallel(r, c); break;
    case B_EDGE: box_edge(r, c); break;
    case B_FLAT: box_flat(r, c); break;
    case B_FAR: box_far(r, c); break;
    default: box_bits(r, c); break;
  }
}

void generate(int family, std::uint64_t seed, std::uint64_t index, SphereCase& c) {
  Rng r(seed, index, 0x300 + unsigned(family));
  switch (family) {
    case S_RANDOM: sphere_random(r, c); break;
    case S_FAR: sphere_far(r, c); break;
    case S_GRAZING: sphere_grazing(r, c); break;
    case S_SELFHIT: sphere_selfhit(r, c); break;
    case S_INSIDE: sphere_inside(r, c); break;
    case S_GROUND: sphere_ground(r, c); break;
    default: sphere_bits(r, c); break;
  }
}

void generate(int family, std::uint64_t seed, std::uint64_t index, PatchCase& c) {
  Rng r(seed, index, 0x400 + unsigned(family));
  switch (family) {
    case P_RANDOM: patch_random(r, c); break;
    case P_GRAZING: patch_grazing(r, c); break;
    case P_EDGE: patch_edge(r, c); break;
    case P_PLANAR: patch_planar(r, c); break;
    case P_FAR: patch_far(r, c); break;
    case P_SADDLE: patch_saddle(r, c); break;
    default: patch_bits(r, c); break;
  }
}

std::string case_id(Primitive p, int family, std::uint64_t index, int member) {
  std::string id = family_names(p)[std::size_t(family)];
  id += std::to_string(index);
  if (member >= 0) id += char('a' + member);
  return id;
}

}  // namespace isect::fuzz
