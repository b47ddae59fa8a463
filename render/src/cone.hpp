// The open truncated cone (NFF's `c`: cylinder or cone, no end caps) and its ray intersection,
// render-internal (the registry has no cone family). The routine works in double for both run
// precisions: the cone's data are rounded to the run's precision once (like every primitive),
// then the quadratic is solved in double and t rounded back (so it is not a float-precision
// study of cones, only an honest primitive for SPD scenes).
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "isect/skip_self.hpp"
#include "isect/types.hpp"

namespace isect::render::detail {

template <class T> struct Cone {
  vec3<T> base, apex;  // axis end points
  T r0 = 0, r1 = 0;    // radius at base and apex (>= 0, not both 0)
};

struct ConeHit {
  bool hit = false;
  double t = 0;
};

// The cone's frame in double: unit axis a, height h, slope k = (r1 - r0) / h.
struct ConeFrame {
  glm::dvec3 b, a;
  double h, r0, k;
  template <class T> explicit ConeFrame(const Cone<T>& c) {
    b = glm::dvec3(double(c.base.x), double(c.base.y), double(c.base.z));
    const glm::dvec3 ap(double(c.apex.x), double(c.apex.y), double(c.apex.z));
    h = glm::length(ap - b);
    a = (ap - b) / h;
    r0 = double(c.r0);
    k = (double(c.r1) - r0) / h;
  }
  // Outward unit normal at a point p on (or near) the side: the gradient of |q| - (r0 + k s).
  glm::dvec3 normal(const glm::dvec3& p) const {
    const glm::dvec3 w = p - b;
    const glm::dvec3 q = w - glm::dot(w, a) * a;
    const double ql = glm::length(q);
    if (!(ql > 0)) return -a;  // on the axis: only a cone's apex point, any direction will do
    return glm::normalize(q / ql - k * a);
  }
  // The point of the side nearest-ish to p: same axial coordinate, radius r(s) (rtg6's re-projection).
  glm::dvec3 project(const glm::dvec3& p) const {
    const glm::dvec3 w = p - b;
    const double s = glm::dot(w, a);
    const glm::dvec3 q = w - s * a;
    const double ql = glm::length(q);
    if (!(ql > 0)) return p;
    return b + s * a + (r0 + k * s) * (q / ql);
  }
};

// Nearest t in [r.tmin, r.tmax] where o + t d meets the side: |q(t)| = r0 + k s(t) with
// s(t) in [0, h] the axial coordinate and q(t) the radial part. Squaring gives
// A t^2 + 2 B t + C = 0 (A = |qd|^2 - K^2, B = qw.qd - R0 K, C = |qw|^2 - R0^2, R(t) = R0 + K t);
// roots on the other nappe (R(t) < 0) are discarded. NaN/Inf rays miss.
template <class T> ConeHit intersect_cone(const Ray<T>& r, const Cone<T>& c) {
  ConeHit out;
  const ConeFrame f(c);
  const glm::dvec3 o(double(r.o.x), double(r.o.y), double(r.o.z)), d(double(r.d.x), double(r.d.y), double(r.d.z));
  const glm::dvec3 w = o - f.b;
  const double dw = glm::dot(w, f.a), dd = glm::dot(d, f.a);
  const glm::dvec3 qw = w - dw * f.a, qd = d - dd * f.a;
  const double R0 = f.r0 + f.k * dw, K = f.k * dd;
  const double A = glm::dot(qd, qd) - K * K, B = glm::dot(qw, qd) - R0 * K, C = glm::dot(qw, qw) - R0 * R0;
  double ts[2];
  int n = 0;
  const double scale = std::fabs(A) + std::fabs(B) + std::fabs(C);
  if (!(scale > 0) || !std::isfinite(scale)) return out;
  if (std::fabs(A) <= 1e-14 * scale) {  // the ray parallel to a line of the cone: one root
    if (B == 0) return out;
    ts[n++] = -C / (2 * B);
  } else {
    const double disc = B * B - A * C;
    if (disc < 0) return out;
    const double q = -(B + std::copysign(std::sqrt(disc), B));
    ts[n++] = q / A;
    if (q != 0) ts[n++] = C / q;
    if (n == 2 && ts[1] < ts[0]) std::swap(ts[0], ts[1]);
  }
  const double tmin = double(r.tmin), tmax = double(r.tmax);
  for (int i = 0; i < n; ++i) {
    const double t = ts[i];
    if (!(t >= tmin && t <= tmax)) continue;
    const double s = dw + t * dd;
    if (!(s >= 0 && s <= f.h) || R0 + K * t < 0) continue;
    out.hit = true;
    out.t = t;
    return out;
  }
  return out;
}

// skip-self on a cone's side (isect/skip_self.hpp's rule for a curved primitive): outward
// (dot(n, d) > 0, n the outward normal at the origin) every hit, since the side bounds a convex
// frustum; inward, hits before the midpoint -B/A of the side's two roots (the origin's and the far one).
template <class T> SelfSkip<T> cone_self_skip(const Ray<T>& r, const Cone<T>& c, const glm::dvec3& n) {
  const ConeFrame f(c);
  const glm::dvec3 o(double(r.o.x), double(r.o.y), double(r.o.z)), d(double(r.d.x), double(r.d.y), double(r.d.z));
  if (!(glm::dot(n, d) < 0)) return {true, T(0)};
  const glm::dvec3 w = o - f.b;
  const double dw = glm::dot(w, f.a), dd = glm::dot(d, f.a);
  const glm::dvec3 qw = w - dw * f.a, qd = d - dd * f.a;
  const double R0 = f.r0 + f.k * dw, K = f.k * dd;
  const double A = glm::dot(qd, qd) - K * K, B = glm::dot(qw, qd) - R0 * K;
  const double mid = -B / A;
  if (!(mid > 0) || !std::isfinite(mid)) return {true, T(0)};
  return {false, T(mid)};
}

}  // namespace isect::render::detail
