// Searches for hit-point inputs at the edge of isect/hit_point.hpp's p_error bounds: inputs whose
// exact error |p_c - X_c| exceeds half the bound (so a halved bound fails on them). Hill climbing
// over the low bits of float inputs, objective |p_c - X_c| / p_error_c with X_c in __float128
// (exact for the triangle and patch at these magnitudes; 113-bit sqrt for the sphere). The test
// (tests/oracle/hit_point_edges.cpp) pins the found inputs as hex floats and re-checks them with
// GMP / MPFR, so this program only finds candidates; it is not part of the build. offset-sphere
// scores error-bound's inward origin instead (the share of its margin inside the exact sphere lost
// with the curvature scaled by [scale], 0.5 unless given; pinned in tests/oracle/hit_point.cpp).
//   g++ -std=c++17 -O2 -ffp-contract=off -Iintersect/include scripts/hit-point-edges.cpp \
//       -lquadmath -o /tmp/hpe && /tmp/hpe [triangle|triangle-normal|patch|patch-normal|patch-normal-c2|
//       patch-normal-c3|sphere|sphere-normal|offset-sphere] [restarts] [scale]
#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "isect/hit_point.hpp"
#include "isect/offset.hpp"
#include "search_rng.hpp"

using namespace isect;
using Q = __float128;

namespace {

// A float near a power of two (just above it) or anywhere in its binade, random sign.
float pick(Rng& g, int emin, int emax) {
  const int e = emin + g.below(emax - emin + 1);
  float m = g.below(2) ? float(1 + g.below(64) * 0x1p-23) : float(1 + g.uni());
  if (g.below(2)) m = -m;
  return std::ldexp(m, e);
}
float nudge(Rng& g, float x) {
  const int k = g.below(16) - 8;
  float r = x;
  for (int i = 0; i < std::abs(k); ++i) r = k > 0 ? std::nextafter(r, HUGE_VALF) : std::nextafter(r, -HUGE_VALF);
  return r;
}

// The objective for one candidate: the ratio for component 0 (the others are filled arbitrarily).
using Vec = std::vector<float>;
double tri_ratio(const Vec& x) {
  const Triangle<float> t{{x[0], 1, 2}, {x[1], 3, 1}, {x[2], 2, 5}};
  const float u = x[3], v = x[4];
  if (!(u >= 0 && v >= 0 && double(u) + double(v) <= 1)) return 0;
  const SurfacePoint<float> s = triangle_point(t, u, v);
  const Q X = Q(x[0]) + Q(u) * (Q(x[1]) - Q(x[0])) + Q(v) * (Q(x[2]) - Q(x[0]));
  return double(fabsq(Q(s.p.x) - X) / Q(s.p_error.x));
}
double patch_ratio(const Vec& x) {
  const Patch<float> p{{x[0], 0, 0}, {x[1], 1, 0}, {x[2], 0, 1}, {x[3], 1, 1}};
  const float u = x[4], v = x[5];
  if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return 0;
  const SurfacePoint<float> s = patch_point(p, u, v);
  const Q U = u, V = v;
  const Q X = (1 - U) * (1 - V) * Q(x[0]) + U * (1 - V) * Q(x[1]) + (1 - U) * V * Q(x[2]) + U * V * Q(x[3]);
  return double(fabsq(Q(s.p.x) - X) / Q(s.p_error.x));
}
int sphere_comp = 0;
bool sphere_normal = false;
double sphere_ratio(const Vec& x) {
  const Sphere<float> sp{{x[0], x[1], x[2]}, x[3]};
  if (!(x[3] > 0)) return 0;
  const vec3<float> q{x[4], x[5], x[6]};
  const SurfacePoint<float> s = sphere_point(sp, q);
  Q w[3], n2 = 0;
  for (int c = 0; c < 3; ++c) { w[c] = Q(q[c]) - Q(sp.c[c]); n2 += w[c] * w[c]; }
  const Q len = sqrtq(n2);
  if (fabsq(len - Q(sp.r)) > Q(sp.r) * Q(0x1p-10)) return 0;  // q near the sphere
  if (sphere_normal) {
    // sin(angle(n, W))^2 = |n x W|^2 / (|n|^2 |W|^2), against n_error^2.
    const Q n[3] = {s.n.x, s.n.y, s.n.z};
    const Q x = n[1] * w[2] - n[2] * w[1], y = n[2] * w[0] - n[0] * w[2], z = n[0] * w[1] - n[1] * w[0];
    const Q s2 = (x * x + y * y + z * z) / ((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * n2);
    return double(sqrtq(s2) / Q(s.n_error));
  }
  double best = 0;
  for (int c = 0; c < 3; ++c) {
    const Q X = Q(sp.c[c]) + Q(sp.r) * w[c] / len;
    const double r = double(fabsq(Q(s.p[c]) - X) / Q(s.p_error[c]));
    if (r > best) { best = r; sphere_comp = c; }
  }
  return best;
}

// The triangle's normal: sin(angle(n, N)) / n_error, N = (b - a) x (c - a) exactly.
double trin_ratio(const Vec& x) {
  const Triangle<float> t{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}};
  const SurfacePoint<float> s = triangle_point(t, 0.25f, 0.25f);
  if (!(s.n_error < 1)) return 0;
  Q e1[3], e2[3], n[3] = {s.n.x, s.n.y, s.n.z};
  for (int c = 0; c < 3; ++c) { e1[c] = Q(x[3 + c]) - Q(x[c]); e2[c] = Q(x[6 + c]) - Q(x[c]); }
  const Q N[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const Q cx = n[1] * N[2] - n[2] * N[1], cy = n[2] * N[0] - n[0] * N[2], cz = n[0] * N[1] - n[1] * N[0];
  const Q s2 = (cx * cx + cy * cy + cz * cz) / ((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (N[0] * N[0] + N[1] * N[1] + N[2] * N[2]));
  return double(sqrtq(s2) / Q(s.n_error));
}
// The patch's normal: sin(angle(n, N)) / n_error, N = dP/du x dP/dv at (u, v) exactly.
double patchn_ratio(const Vec& x) {
  const Patch<float> p{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}, {x[9], x[10], x[11]}};
  const float u = x[12], v = x[13];
  if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return 0;
  const SurfacePoint<float> s = patch_point(p, u, v);
  if (!(s.n_error < 1)) return 0;
  Q du[3], dv[3], n[3] = {s.n.x, s.n.y, s.n.z};
  for (int c = 0; c < 3; ++c) {
    const Q e10 = Q(x[3 + c]) - Q(x[c]), e01 = Q(x[6 + c]) - Q(x[c]), q = Q(x[9 + c]) - Q(x[3 + c]) - Q(x[6 + c]) + Q(x[c]);
    du[c] = e10 + Q(v) * q;
    dv[c] = e01 + Q(u) * q;
  }
  const Q N[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  const Q cx = n[1] * N[2] - n[2] * N[1], cy = n[2] * N[0] - n[0] * N[2], cz = n[0] * N[1] - n[1] * N[0];
  const Q s2 = (cx * cx + cy * cy + cz * cz) / ((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (N[0] * N[0] + N[1] * N[1] + N[2] * N[2]));
  return double(sqrtq(s2) / Q(s.n_error));
}
// The same angle against n_error recomputed with patch_point's c2 or c3 (derivative_error's two
// terms) scaled by half: an input above 1 here is one on which that constant alone halved fails.
double patch_c2_scale = 1, patch_c3_scale = 1;
double patchn_mut_ratio(const Vec& x) {
  const double r = patchn_ratio(x);
  if (r == 0) return 0;
  const Patch<float> p{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}, {x[9], x[10], x[11]}};
  const float u = x[12], v = x[13];
  const SurfacePoint<float> s = patch_point(p, u, v);
  using detail::vabs;
  const vec3<float> e10 = p.p10 - p.p00, e01 = p.p01 - p.p00;
  const vec3<float> s1 = p.p11 - p.p10, s2 = s1 - p.p01, q = s2 + p.p00;
  const vec3<float> sq = (vabs(s1) + vabs(s2)) + vabs(q);
  const float c2 = float(patch_c2_scale) * 2 * 0x1p-24f * (1 + 8 * 0x1p-24f);
  const float c3 = float(patch_c3_scale) * 0x1p-24f * (1 + 6 * 0x1p-24f);
  auto de = [&](const vec3<float>& e, float w) { return c2 * (vabs(e) + std::fabs(w) * vabs(q)) + c3 * (std::fabs(w) * sq); };
  const vec3<float> du = e10 + v * q, dv = e01 + u * q;
  const float ne = detail::direction_error(s.n, detail::cross_error(du, de(e10, v), dv, de(e01, u)));
  return r * double(s.n_error) / double(ne);
}
// c2's share: tiny u and v make the c3 term (|w| m_q) vanish while fl(e + fl(w q)) still rounds.
Vec patchn_c2_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(14);
  for (int i = 0; i < 12; ++i) x[i] = pick(g, e - 6, e);
  x[12] = std::fabs(pick(g, -30, -10));
  x[13] = std::fabs(pick(g, -30, -10));
  if (g.below(2)) x[12] = float(g.uni());
  return x;
}
// c3's share: q's roundings are largest against |q| where q cancels: per component p11 and p10 of
// opposite signs (s1 = p11 - p10 no cancellation), p01 near s1 (s2 = s1 - p01 still large when
// p01 is about half of it) and p00 near -s2 (q small); e10 = p10 - p00 small in that component
// (du's c2 term small), du and dv carried by the other components; u tiny (dv free of q), v anywhere.
Vec patchn_c3_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(14);
  for (int i = 0; i < 12; ++i) x[i] = pick(g, e - 3, e);
  const int c = g.below(3);
  const float a = std::fabs(pick(g, e, e)), b = std::fabs(pick(g, e, e));
  x[9 + c] = a;                                  // p11
  x[3 + c] = -b;                                 // p10
  x[6 + c] = float(0.5 * (double(a) + double(b)) * (1 + 0.01 * g.uni()));  // p01
  const float s1c = a + b, s2c = s1c - x[6 + c];
  x[c] = nudge(g, -s2c);                         // p00: q = s2 + p00 small
  x[3 + c] = nudge(g, x[c]);                     // p10 near p00: e10 small (s1 shifts accordingly)
  x[12] = std::fabs(pick(g, -30, -14));
  x[13] = float(g.uni());
  return x;
}
Vec patchn_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(14);
  for (int i = 0; i < 12; ++i) x[i] = pick(g, e - 6, e);
  x[12] = float(g.uni());
  x[13] = float(g.uni());
  return x;
}
Vec trin_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(9);
  for (int i = 0; i < 9; ++i) x[i] = pick(g, e - 6, e);
  return x;
}
Vec tri_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(5);
  x[1] = pick(g, e, e);                       // b: sets the scale
  x[0] = g.below(3) ? pick(g, e - 26, e - 20) : pick(g, e - 8, e);  // a: tiny or comparable
  x[2] = pick(g, e - 30, e);                   // c
  x[3] = g.below(2) ? float(0.5 + 0.5 * g.uni()) : pick(g, -3, -1);
  if (x[3] < 0) x[3] = -x[3];
  x[4] = std::fabs(pick(g, -30, -4));
  return x;
}
Vec patch_start(Rng& g) {
  const int e = g.below(20) - 10;
  Vec x(6);
  for (int i = 0; i < 4; ++i) x[i] = g.below(3) ? pick(g, e, e) : pick(g, e - 26, e);
  x[4] = float(g.uni());
  x[5] = float(g.uni());
  return x;
}
// q = c + r dir (rounded), dir a random unit vector: a point near the sphere.
void sphere_q(Rng& g, Vec& x) {
  double d[3], l = 0;
  for (double& c : d) { c = g.uni() * 2 - 1; l += c * c; }
  for (int i = 0; i < 3; ++i) x[4 + i] = float(double(x[i]) + double(x[3]) * d[i] / std::sqrt(l));
}
Vec sphere_start(Rng& g) {
  const int e = g.below(16) - 8;
  Vec x(7);
  for (int i = 0; i < 3; ++i) x[i] = g.below(2) ? pick(g, e - 28, e - 20) : pick(g, e - 4, e + 4);
  x[3] = std::fabs(pick(g, e, e));
  sphere_q(g, x);
  return x;
}
// error-bound's offset into a sphere (dir = -n, the side where the bend matters): how much of the
// origin's margin inside the exact sphere, R^2 - |r - c|^2, is lost when the bend term is halved
// (the curvature halved, which halves it to first order): 1 - margin_half / margin_full, above 1
// on an input where the halved bend puts the origin outside. Centres far from 0 against r make
// k rho large (the error of p is u |c|).
float offset_bend_scale = 0.5f;
double offset_sphere_ratio(const Vec& x) {
  const Sphere<float> sp{{x[0], x[1], x[2]}, x[3]};
  if (!(x[3] > 0)) return 0;
  SurfacePoint<float> s = sphere_point(sp, vec3<float>{x[4], x[5], x[6]});
  if (!all_finite(s.n) || !(s.n_error < 0.25f)) return 0;
  const vec3<float> dir = -s.n;
  if (!error_bound_step(s, glm::normalize(dir)).certified) return 0;  // no claim to test
  auto margin = [&](const SurfacePoint<float>& t) {
    const Ray<float> r = secondary_ray(OffsetStrategy::error_bound, t, dir, 0.f);
    Q d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += (Q(r.o[c]) - Q(sp.c[c])) * (Q(r.o[c]) - Q(sp.c[c]));
    return Q(sp.r) * Q(sp.r) - d2;
  };
  const Q full = margin(s);
  if (!(full > 0)) return 1e9;  // the bound itself fails: report loudly
  s.curvature *= offset_bend_scale;
  return double(1 - margin(s) / full);
}
Vec offset_sphere_start(Rng& g) {
  const int e = g.below(16) - 8;
  Vec x(7);
  for (int i = 0; i < 3; ++i) x[i] = g.below(3) ? pick(g, e + 8, e + 20) : pick(g, e - 4, e + 2);
  x[3] = std::fabs(pick(g, e, e));
  sphere_q(g, x);
  return x;
}
}  // namespace

int main(int argc, char** argv) {
  std::string what = argc > 1 ? argv[1] : "triangle";
  if (what == "sphere-normal") { what = "sphere"; sphere_normal = true; }
  const int restarts = argc > 2 ? std::atoi(argv[2]) : 200;
  std::function<double(const Vec&)> f = what == "patch" ? patch_ratio : what == "sphere" ? sphere_ratio
                                        : what == "triangle-normal" ? trin_ratio
                                        : what == "patch-normal" ? patchn_ratio : tri_ratio;
  std::function<Vec(Rng&)> start = what == "patch" ? patch_start : what == "sphere" ? sphere_start
                                   : what == "triangle-normal" ? trin_start
                                   : what == "patch-normal" ? patchn_start : tri_start;
  if (what == "offset-sphere") {
    f = offset_sphere_ratio;
    if (argc > 3) offset_bend_scale = float(std::atof(argv[3]));
    start = offset_sphere_start;
  }
  if (what == "patch-normal-c2" || what == "patch-normal-c3") {
    (what == "patch-normal-c2" ? patch_c2_scale : patch_c3_scale) = 0.5;
    f = patchn_mut_ratio;
    start = what == "patch-normal-c2" ? patchn_c2_start : patchn_c3_start;
  }
  Rng g{12345};
  double best = 0;
  Vec bx;
  for (int r = 0; r < restarts; ++r) {
    Vec x = start(g);
    double fx = f(x);
    for (int it = 0; it < 4000; ++it) {
      Vec y = x;
      const int i = g.below(int(y.size()));
      if (g.below(8)) y[i] = nudge(g, y[i]);
      else if ((what != "sphere" && what != "offset-sphere") || i < 4) y[i] = start(g)[i];
      else sphere_q(g, y);
      const double fy = f(y);
      if (fy >= fx) { x = y; fx = fy; }
    }
    if (fx > best) { best = fx; bx = x; }
    if (fx > 0.5) {
      std::printf("%.4f", fx);
      for (float v : x) std::printf(" %a", double(v));
      if (what == "sphere") { f(x); std::printf(" comp %d", sphere_comp); }
      if (what.rfind("patch-normal-c", 0) == 0) std::printf(" unmutated %.4f", patchn_ratio(x));
      std::printf("\n");
    }
  }
  std::printf("best %.4f\n", best);
}
