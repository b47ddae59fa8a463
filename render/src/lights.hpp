// Lights: sample points on point and area lights, and the area lights a ray sees (lights are not
// in the BVH and cast no shadows; rects and discs are seen from both sides).
#pragma once

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "frame.hpp"
#include "sampling.hpp"

namespace isect::render::detail {

// The point of light l for the sample (u, v) in the unit square, seen from p.
inline dvec3 light_point(const Light& l, double u, double v, const dvec3& p) {
  switch (l.kind) {
    case LightKind::point: return l.position;
    case LightKind::rect: return l.position + u * l.edge1 + v * l.edge2;
    case LightKind::disc: {
      double x, y;
      concentric_disc(u, v, x, y);
      const dvec3 w = glm::normalize(l.normal);
      const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
      const dvec3 t1 = glm::normalize(glm::cross(w, a)), t2 = glm::cross(w, t1);
      return l.position + l.radius * (x * t1 + y * t2);
    }
    case LightKind::sphere: {
      // Uniform by area over the hemisphere that faces p.
      dvec3 w = p - l.position;
      const double wl = glm::length(w);
      w = wl > 0 ? w / wl : dvec3(0, 0, 1);
      const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
      const dvec3 t1 = glm::normalize(glm::cross(w, a)), t2 = glm::cross(w, t1);
      const double z = u, rr = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * 3.14159265358979323846 * v;
      return l.position + l.radius * (rr * std::cos(phi) * t1 + rr * std::sin(phi) * t2 + z * w);
    }
  }
  return l.position;
}

// The nearest area light whose shape the ray meets within (tmin, tmax), in the ray's t (double).
template <class T> const Light* light_hit(const Scene& sc, const Ray<T>& r, double tmax, double& t_out) {
  const dvec3 o = D(r.o), d = D(r.d);
  const double tmin = double(r.tmin);
  const Light* best = nullptr;
  double bt = tmax;
  for (const Light& l : sc.lights) {
    double t = -1;
    switch (l.kind) {
      case LightKind::point: continue;
      case LightKind::rect: {
        const dvec3 n = glm::cross(l.edge1, l.edge2);
        const double dd = glm::dot(d, n);
        if (dd == 0) continue;
        t = glm::dot(l.position - o, n) / dd;
        const dvec3 q = o + t * d - l.position;
        const double e11 = glm::dot(l.edge1, l.edge1), e12 = glm::dot(l.edge1, l.edge2), e22 = glm::dot(l.edge2, l.edge2);
        const double q1 = glm::dot(q, l.edge1), q2 = glm::dot(q, l.edge2), det = e11 * e22 - e12 * e12;
        if (!(det > 0)) continue;
        const double u = (q1 * e22 - q2 * e12) / det, v = (q2 * e11 - q1 * e12) / det;
        if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) continue;
        break;
      }
      case LightKind::disc: {
        const dvec3 n = glm::normalize(l.normal);
        const double dd = glm::dot(d, n);
        if (dd == 0) continue;
        t = glm::dot(l.position - o, n) / dd;
        const dvec3 q = o + t * d - l.position;
        if (!(glm::dot(q, q) <= l.radius * l.radius)) continue;
        break;
      }
      case LightKind::sphere: {
        const dvec3 oc = o - l.position;
        const double A = glm::dot(d, d), hb = glm::dot(oc, d), C = glm::dot(oc, oc) - l.radius * l.radius;
        const double disc = hb * hb - A * C;
        if (!(disc >= 0) || !(A > 0)) continue;
        const double sq = std::sqrt(disc);
        t = (-hb - sq) / A;
        if (!(t > tmin)) t = (-hb + sq) / A;
        break;
      }
    }
    if (t > tmin && t < bt) { bt = t; best = &l; }
  }
  t_out = bt;
  return best;
}

}  // namespace isect::render::detail
