// Searches for inputs at the edge of the accurate triangle rungs' one-ULP certificates
// (docs/bounds/accurate.md): rays grazing the plane, origins near the plane, tiny triangles far
// away; for stable_accurate, ground spheres seen from near their surface, small far spheres and
// near-tangent rays. For each case it evaluates the rung's double t̂ and the certificate's ratio
// R = lhs / (|t̂| |det|) (the test is R < C), and the error of t̂ against the plane t in __float128.
// It prints, per rung, the largest err / R seen (err relative to |t̂|): a constant C' can certify a
// t̂ off by more than one float ULP (err >= ~2^-26) only on an input with err / R >= 2^-26 / C',
// so 2^-26 / max(err / R) is the least constant at which the searched inputs could kill a mutant;
// and it counts the cases certified by 2C that round more than one ULP off. Candidates only (quad
// is not exact on the most ill-conditioned cases); not part of the build.
//   g++ -std=c++17 -O2 -ffp-contract=off -Iintersect/include scripts/accurate-cert-search.cpp \
//       -lquadmath -o /tmp/acs && /tmp/acs [cases]   (docs quote 10000000)
#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "isect/sphere_stable_accurate.hpp"
#include "isect/triangle_segura_feito_accurate.hpp"
#include "isect/triangle_watertight_accurate.hpp"

using namespace isect;
using Q = __float128;

namespace {
struct Rng {
  std::mt19937_64 e;
  double uni() { return std::uniform_real_distribution<double>(0, 1)(e); }
  double sym() { return 2 * uni() - 1; }
};

vec3<double> rvec(Rng& g) { return {g.sym(), g.sym(), g.sym()}; }
vec3<float> tof(const vec3<double>& v) { return {float(v.x), float(v.y), float(v.z)}; }

// The exact plane t in quad: float inputs, differences exact in quad at these exponent gaps.
Q plane_t(const Ray<float>& r, const Triangle<float>& t) {
  const Q ax = t.a.x, ay = t.a.y, az = t.a.z;
  const Q e1x = Q(t.b.x) - ax, e1y = Q(t.b.y) - ay, e1z = Q(t.b.z) - az;
  const Q e2x = Q(t.c.x) - ax, e2y = Q(t.c.y) - ay, e2z = Q(t.c.z) - az;
  const Q nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const Q fx = ax - r.o.x, fy = ay - r.o.y, fz = az - r.o.z;
  return (fx * nx + fy * ny + fz * nz) / (Q(r.d.x) * nx + Q(r.d.y) * ny + Q(r.d.z) * nz);
}

// One ULP: RN_f(x) and RN_f(t) at most one float apart.
bool within_one(double x, Q t) {
  const float a = float(x), b = float(double(t));
  return a == b || std::nextafter(a, b) == b;
}

struct Stat {
  double worst = 0;  // max err / R
  long cases = 0, certified = 0, near = 0, bad2 = 0;
  Ray<float> wr;
  Triangle<float> wt;
  Sphere<float> ws;
  bool tri = false;
  template <class Shape> void add(double err, double R, double C, bool ok, const Ray<float>& r, const Shape& t) {
    if (!(R > 0) || !std::isfinite(R)) return;
    ++cases;
    if (R < C) ++certified;
    if (R < 4 * C) ++near;
    if (R < 2 * C && !ok) ++bad2;
    if (err / R > worst) {
      worst = err / R;
      wr = r;
      if constexpr (std::is_same_v<Shape, Triangle<float>>) wt = t, tri = true;
      else ws = t;
    }
  }
  void print(const char* name, double C) const {
    std::printf("%s: C = 2^%g, certified %ld of %ld, cases with R < 4C: %ld, certified by 2C and > 1 ulp off: %ld, "
                "max err/R = 2^%.2f (a kill needs a constant >= 2^%.2f)\n",
                name, std::log2(C), certified, cases, near, bad2, std::log2(worst), -26 - std::log2(worst));
    std::printf("  worst: o %a %a %a d %a %a %a", wr.o.x, wr.o.y, wr.o.z, wr.d.x, wr.d.y, wr.d.z);
    if (tri)
      std::printf(" a %a %a %a b %a %a %a c %a %a %a\n", wt.a.x, wt.a.y, wt.a.z, wt.b.x, wt.b.y, wt.b.z, wt.c.x, wt.c.y,
                  wt.c.z);
    else
      std::printf(" centre %a %a %a r %a\n", ws.c.x, ws.c.y, ws.c.z, ws.r);
  }
};

void watertight_case(const Ray<float>& ray, const Triangle<float>& tri, Q tq, Stat& st) {
  using namespace triangle::detail;
  const Ray<double> r = wt_acc_widen(ray);
  const WtEdges<double> e = wt_edges(r, wt_acc_widen(tri));
  const double U = e.U, V = e.V, W = e.W;
  const double g = wt_max(wt_min(wt_min(U, V), W), -wt_max(wt_max(U, V), W));
  if (!(g > 0)) return;
  const Sheared<double>& s = e.s;
  const double det = (U + V) + W;
  const double tn = (U * s.az + V * s.bz) + W * s.cz;
  const double t = tn * (e.sz * (1 / det));
  const double dkz = wt_at(r.d, wt_axes(r.d).z);
  const double at = std::fabs(t), diam = double(wt_acc_diam(tri));
  const double q = diam + at * (std::fabs(dkz) * kWtAccFar), p = std::fabs(e.sz) * diam + at;
  const double R = p * (q * q) / (at * std::fabs(det));
  const double err = double(fabsq(Q(t) - tq)) / at;
  st.add(err, R, kWtAccCert, within_one(t, tq), ray, tri);
}

void segura_case(const Ray<float>& ray, const Triangle<float>& tri, Q tq, Stat& st) {
  const vec3<double> o(ray.o), d(ray.d);
  const vec3<double> A = vec3<double>(tri.a) - o, B = vec3<double>(tri.b) - o, C = vec3<double>(tri.c) - o;
  const vec3<double> BC = glm::cross(B, C);
  const double wa = glm::dot(d, BC), wb = glm::dot(d, glm::cross(C, A)), wc = glm::dot(d, glm::cross(A, B));
  if ((wa < 0 || wb < 0 || wc < 0) && (wa > 0 || wb > 0 || wc > 0)) return;
  const double S = wa + wb + wc;
  if (S == 0 || !std::isfinite(S)) return;
  const double t = glm::dot(A, BC) / S;
  using triangle::detail::sf_acc_max;
  using triangle::detail::sf_acc_norm_inf;
  const double M = sf_acc_max(sf_acc_max(sf_acc_norm_inf(A), sf_acc_norm_inf(B)), sf_acc_norm_inf(C));
  const double d1 = (std::fabs(d.x) + std::fabs(d.y)) + std::fabs(d.z);
  const double at = std::fabs(t);
  const double R = (M * M) * (M + at * d1) / (at * std::fabs(S));
  const double err = double(fabsq(Q(t) - tq)) / at;
  st.add(err, R, triangle::detail::kSfAccCert, within_one(t, tq), ray, tri);
}
// The double roots of stable_accurate and their test's ratios (left side over k, near and far),
// against the roots in quad.
void sphere_case(const Ray<float>& ray, const Sphere<float>& sp, Stat& st) {
  const vec3<double> d(ray.d);
  const vec3<double> f = vec3<double>(ray.o) - vec3<double>(sp.c);
  const double a = glm::dot(d, d), b = glm::dot(f, d);
  const vec3<double> l = f - (b / a) * d;
  const double ll = glm::dot(l, l), rr = double(sp.r) * double(sp.r);
  const double disc = a * (rr - ll);
  if (!(disc > 0)) return;
  const double ff = glm::dot(f, f), c = ff - rr, sq = std::sqrt(disc);
  const double q = -(b + std::copysign(sq, b));
  if (q == 0) return;
  const double tn = c / q, tf = q / a;
  // The test's ratios from st_acc_certified's own bounds (near: (e_c qs + e_q |c|) / (|c| qs)).
  const sphere::detail::StAccBounds e = sphere::detail::st_acc_bounds(a, ff, ll, disc, sq, q, c);
  const double ac = std::fabs(c), qs = e.qs, e_c = e.e_c, e_q = e.e_q;
  const double k = sphere::detail::StAccConst::k;
  const double Rn = (e_c * qs + e_q * ac) / (ac * qs) / k, Rf = e_q / qs / k;
  // Quad roots.
  const Q fx = Q(ray.o.x) - Q(sp.c.x), fy = Q(ray.o.y) - Q(sp.c.y), fz = Q(ray.o.z) - Q(sp.c.z);
  const Q A = Q(ray.d.x) * ray.d.x + Q(ray.d.y) * ray.d.y + Q(ray.d.z) * ray.d.z;
  const Q Bq = fx * ray.d.x + fy * ray.d.y + fz * ray.d.z;
  const Q Cq = (fx * fx + fy * fy + fz * fz) - Q(sp.r) * Q(sp.r);
  const Q D = Bq * Bq - A * Cq;
  if (!(D > 0)) return;
  const Q qq = -(Bq + (Bq < 0 ? -sqrtq(D) : sqrtq(D)));
  const Q qn = Cq / qq, qf = qq / A;
  // Match each double root to the quad root of the same formula (c/q near, q/a far).
  const double en = double(fabsq(Q(tn) - qn)) / std::fabs(tn), ef = double(fabsq(Q(tf) - qf)) / std::fabs(tf);
  if (c != 0) st.add(en, Rn, 1.0, within_one(tn, qn), ray, sp);
  st.add(ef, Rf, 1.0, within_one(tf, qf), ray, sp);
}
}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 300000;
  Rng g{std::mt19937_64(12345)};
  Stat wt, sf;
  for (long i = 0; i < n; ++i) {
    const int kind = int(i % 3);
    // A triangle of size s centred at distance D; s / D from 2^-2 to 2^-40.
    const double D = std::ldexp(1.0, int(g.uni() * 40) - 10);
    const double s = D * std::ldexp(1.0, -2 - int(g.uni() * 38));
    const vec3<double> cen = D * glm::normalize(rvec(g));
    Triangle<float> tri{tof(cen + s * rvec(g)), tof(cen + s * rvec(g)), tof(cen + s * rvec(g))};
    const vec3<double> a(tri.a), b(tri.b), c(tri.c);
    vec3<double> nrm = glm::cross(b - a, c - a);
    if (!(glm::length(nrm) > 0)) continue;
    nrm = glm::normalize(nrm);
    // A target point inside the triangle.
    double w1 = g.uni(), w2 = g.uni();
    if (w1 + w2 > 1) w1 = 1 - w1, w2 = 1 - w2;
    const vec3<double> target = a + w1 * (b - a) + w2 * (c - a);
    vec3<double> o, d;
    if (kind == 0) {  // far: origin near 0
      o = 0.01 * rvec(g);
      d = target - o;
    } else if (kind == 1) {  // grazing: the direction nearly in the plane
      const vec3<double> inplane = glm::normalize(glm::cross(nrm, rvec(g)));
      const double eps = std::ldexp(1.0, -int(g.uni() * 30));
      d = inplane + eps * nrm;
      o = target - s * (1 + 8 * g.uni()) * d;
    } else {  // origin near the plane, ray to the target
      const double h = s * std::ldexp(1.0, -int(g.uni() * 30));
      o = target + s * 4 * rvec(g);
      o = o - glm::dot(o - a, nrm) * nrm + h * (g.uni() < 0.5 ? 1 : -1) * nrm;
      d = target - o;
    }
    const Ray<float> ray{tof(o), tof(d), 0.0f, INFINITY};
    const Q tq = plane_t(ray, tri);
    if (!(fabsq(tq) > 0)) continue;
    watertight_case(ray, tri, tq, wt);
    segura_case(ray, tri, tq, sf);
  }
  Stat sph;  // R in units of k: certified when R < 1
  for (long i = 0; i < n; ++i) {
    const int kind = int(i % 3);
    Sphere<float> sp;
    vec3<double> o, d;
    if (kind == 0) {  // ground: radius 2^10..2^30, origin at height R 2^-(0..40)
      const double R = std::ldexp(1.0, 10 + int(g.uni() * 20));
      sp = {vec3<float>(0.0f, float(-R), 0.0f), float(R)};
      const double h = R * std::ldexp(1.0, -int(g.uni() * 40));
      o = {g.sym() * 10, h, g.sym() * 10};
      d = glm::normalize(vec3<double>(g.sym(), -g.uni(), g.sym()));
    } else if (kind == 1) {  // small and far: r / D from 2^-2 to 2^-30
      const double D = std::ldexp(1.0, int(g.uni() * 40) - 10);
      const double r = D * std::ldexp(1.0, -2 - int(g.uni() * 28));
      const vec3<double> cen = D * glm::normalize(rvec(g));
      sp = {tof(cen), float(r)};
      o = 0.01 * rvec(g);
      d = cen + r * g.uni() * glm::normalize(rvec(g)) - o;
    } else {  // near-tangent: aimed at a point at distance r (1 - 2^-(0..30)) from the centre
      const double r = std::ldexp(1.0, int(g.uni() * 20) - 10);
      sp = {tof(r * rvec(g)), float(r)};
      o = vec3<double>(sp.c) + 8 * r * glm::normalize(rvec(g));
      vec3<double> side = glm::normalize(glm::cross(o - vec3<double>(sp.c), rvec(g)));
      d = vec3<double>(sp.c) + r * (1 - std::ldexp(1.0, -int(g.uni() * 30))) * side - o;
    }
    sphere_case(Ray<float>{tof(o), tof(d), 0.0f, INFINITY}, sp, sph);
  }
  wt.print("watertight_accurate", triangle::detail::kWtAccCert);
  sf.print("segura_feito_accurate", triangle::detail::kSfAccCert);
  sph.print("stable_accurate (R in units of k)", 1.0);
}
