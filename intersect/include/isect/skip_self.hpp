// isect/skip_self.hpp — what a secondary ray ignores of the primitive it leaves, for the
// skip-self strategies (isect/offset.hpp): production tracers skip the primitive by id. A planar
// primitive cannot be met again by a ray that leaves it, so every hit on it is skipped; a curved
// one can (a refracted ray crosses a sphere and leaves through its far side), so only the root at
// the ray's origin is skipped: the own primitive then counts only for t beyond the midpoint
// between the origin's root and the next root along the ray.
//
// Per primitive (r: the secondary ray, o its origin on or near the primitive):
//   triangle  every hit (planar);
//   box       outward (dot(n, d) > 0 for the face's outward normal n): every hit (convex);
//             inward: hits before the midpoint of the slab entry and exit, i.e. only the exit face;
//   sphere    hits before the chord's midpoint t_m = -((o - c).d) / (d.d); every hit when
//             t_m <= 0 (the ray leaves outward: the other root is behind the origin);
//   patch     the two roots of the ray with the patch's bilinear surface, in double; hits before
//             the midpoint of the root nearest the origin and the other one; every hit when there is
//             no other root ahead (no real second root, or behind the origin);
//   height-field cell: the patch rule for the cell left (other cells are other primitives).
// Contract: a pure function of the ray and the primitive (no state), computed in double from T
// inputs; non-finite inputs give `all` (nothing of the own primitive is accepted).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "isect/types.hpp"

namespace isect {

template <class T> struct SelfSkip {
  bool all = false;  // skip every hit on the primitive
  T tmin = T(0);     // otherwise accept hits on it only with t >= tmin
};

namespace detail {
inline glm::dvec3 dv(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
inline glm::dvec3 dv(const vec3<double>& v) { return v; }
template <class T> SelfSkip<T> beyond(double t) {
  if (!(t > 0) || !std::isfinite(t)) return {true, T(0)};
  T m = T(t);
  return {false, m};
}
}  // namespace detail

template <class T> SelfSkip<T> self_skip(const Triangle<T>&, const Ray<T>&) { return {true, T(0)}; }

template <class T> SelfSkip<T> self_skip(const Sphere<T>& s, const Ray<T>& r) {
  const glm::dvec3 oc = detail::dv(r.o) - detail::dv(s.c), d = detail::dv(r.d);
  return detail::beyond<T>(-glm::dot(oc, d) / glm::dot(d, d));
}

// n: the outward normal of the face the ray leaves (any length).
template <class T> SelfSkip<T> self_skip(const Box<T>& b, const Ray<T>& r, const vec3<T>& n) {
  const glm::dvec3 o = detail::dv(r.o), d = detail::dv(r.d);
  if (!(glm::dot(detail::dv(n), d) < 0)) return {true, T(0)};
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) continue;
    double x = (double(b.lo[a]) - o[a]) / d[a], y = (double(b.hi[a]) - o[a]) / d[a];
    if (x > y) std::swap(x, y);
    t0 = std::max(t0, x);
    t1 = std::min(t1, y);
  }
  if (!(t1 > 0) || !std::isfinite(t1)) return {true, T(0)};
  return detail::beyond<T>(0.5 * (std::max(t0, 0.0) + t1));
}

// The ray's roots with the patch's bilinear surface P(u,v) = p00 + u e10 + v e01 + uv q, solved in
// double: two planes through the ray (normals n1, n2 perpendicular to d) give
// a_k + b_k u + c_k v + d_k uv = 0; eliminating v leaves A u^2 + B u + C = 0. Returns how many
// roots (0..2) and their t in t_out (any order; roots outside the patch's [0,1]^2 included).
template <class T> int patch_line_roots(const Patch<T>& pt, const Ray<T>& r, double t_out[2]) {
  using glm::dvec3;
  const dvec3 o = detail::dv(r.o), d = detail::dv(r.d);
  const dvec3 p00 = detail::dv(pt.p00), e10 = detail::dv(pt.p10) - p00, e01 = detail::dv(pt.p01) - p00,
              q = detail::dv(pt.p11) - detail::dv(pt.p10) - detail::dv(pt.p01) + p00;
  const double ld = glm::length(d);
  if (!(ld > 0) || !std::isfinite(ld)) return 0;
  const dvec3 w = d / ld;
  const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
  const dvec3 n1 = glm::normalize(glm::cross(w, a)), n2 = glm::cross(w, n1);
  const dvec3 po = p00 - o;
  const double a1 = glm::dot(n1, po), b1 = glm::dot(n1, e10), c1 = glm::dot(n1, e01), d1 = glm::dot(n1, q);
  const double a2 = glm::dot(n2, po), b2 = glm::dot(n2, e10), c2 = glm::dot(n2, e01), d2 = glm::dot(n2, q);
  const double A = b2 * d1 - d2 * b1, B = a2 * d1 + b2 * c1 - c2 * b1 - d2 * a1, C = a2 * c1 - c2 * a1;
  const double scale = std::max({std::fabs(A), std::fabs(B), std::fabs(C)});
  if (!(scale > 0)) return 0;
  double us[2];
  int nu = 0;
  if (std::fabs(A) <= 1e-12 * scale) {
    if (std::fabs(B) <= 1e-12 * scale) return 0;
    us[nu++] = -C / B;
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc < 0) return 0;
    const double sq = std::sqrt(disc), qq = -0.5 * (B + (B < 0 ? -sq : sq));
    us[nu++] = qq / A;
    if (qq != 0) us[nu++] = C / qq;
  }
  for (int k = 0; k < nu; ++k) {
    const double u = us[k];
    const double den1 = c1 + d1 * u, den2 = c2 + d2 * u;
    const double v = std::fabs(den1) >= std::fabs(den2) ? -(a1 + b1 * u) / den1 : -(a2 + b2 * u) / den2;
    const dvec3 P = p00 + u * e10 + v * e01 + u * v * q;
    t_out[k] = glm::dot(P - o, d) / glm::dot(d, d);
  }
  return nu;
}

template <class T> SelfSkip<T> self_skip(const Patch<T>& p, const Ray<T>& r) {
  double t[2];
  const int n = patch_line_roots(p, r, t);
  if (n < 2) return {true, T(0)};
  const double near = std::fabs(t[0]) <= std::fabs(t[1]) ? t[0] : t[1];
  const double other = std::fabs(t[0]) <= std::fabs(t[1]) ? t[1] : t[0];
  if (!(other > 0)) return {true, T(0)};
  return detail::beyond<T>(0.5 * (near + other));
}

}  // namespace isect
