// The self-hit check of the maps: whether a secondary ray's first hit is the primitive it left,
// for the rays where that can only be an error.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "surface.hpp"

namespace isect::render::detail {

// The ray o + t d against the bilinear surface P(u,v) = p00 + u e10 + v e01 + uv q in double:
// two planes through the ray (normals n1, n2 perpendicular to d) give a_k + b_k u + c_k v + d_k uv
// = 0; eliminating v leaves A u^2 + B u + C = 0. One root is the ray's own origin (the smallest
// |t|: the origin lies on the surface up to the offset); the ray leaves for good when the other
// root is absent, outside the patch, or behind the origin / beyond tmax. Doubtful cases (no real
// root, an identically vanishing quadratic) are not checkable, so a legitimate re-hit is never
// counted as an artifact.
template <class T> bool leaves_patch(const Geometry<T>& g, const Patch<T>& pt, const Ray<T>& r, std::uint32_t object, T time) {
  dvec3 o = D(r.o);
  if (g.moving[object]) o -= D(g.velocity[object]) * double(time);  // the patch's own frame
  const dvec3 d = D(r.d);
  const dvec3 p00 = D(pt.p00), e10 = D(pt.p10) - p00, e01 = D(pt.p01) - p00,
              q = D(pt.p11) - D(pt.p10) - D(pt.p01) + p00;
  const dvec3 w = glm::normalize(d);
  const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
  const dvec3 n1 = glm::normalize(glm::cross(w, a)), n2 = glm::cross(w, n1);
  const dvec3 po = p00 - o;
  const double a1 = glm::dot(n1, po), b1 = glm::dot(n1, e10), c1 = glm::dot(n1, e01), d1 = glm::dot(n1, q);
  const double a2 = glm::dot(n2, po), b2 = glm::dot(n2, e10), c2 = glm::dot(n2, e01), d2 = glm::dot(n2, q);
  const double A = b2 * d1 - d2 * b1, B = a2 * d1 + b2 * c1 - c2 * b1 - d2 * a1, C = a2 * c1 - c2 * a1;
  const double scale = std::max({std::fabs(A), std::fabs(B), std::fabs(C)});
  if (!(scale > 0)) return false;
  double us[2];
  int nu = 0;
  if (std::fabs(A) <= 1e-12 * scale) {
    if (std::fabs(B) <= 1e-12 * scale) return false;
    us[nu++] = -C / B;
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc < 0) return false;
    const double sq = std::sqrt(disc), qq = -0.5 * (B + (B < 0 ? -sq : sq));
    us[nu++] = qq / A;
    if (qq != 0) us[nu++] = C / qq;
  }
  struct Root { double u, v, t; };
  Root roots[2];
  for (int k = 0; k < nu; ++k) {
    const double u = us[k];
    const double den1 = c1 + d1 * u, den2 = c2 + d2 * u;
    const double v = std::fabs(den1) >= std::fabs(den2) ? -(a1 + b1 * u) / den1 : -(a2 + b2 * u) / den2;
    const dvec3 P = p00 + u * e10 + v * e01 + u * v * q;
    roots[k] = {u, v, glm::dot(P - o, d) / glm::dot(d, d)};
  }
  if (nu < 2) return true;
  const Root& other = std::fabs(roots[0].t) <= std::fabs(roots[1].t) ? roots[1] : roots[0];
  const double slack = 1e-9;  // borderline points count as inside: doubt makes the ray uncheckable
  const bool inside = other.u >= -slack && other.u <= 1 + slack && other.v >= -slack && other.v <= 1 + slack;
  return !(inside && other.t > -slack * (1 + std::fabs(other.t)) && other.t <= double(r.tmax));
}

// Whether the ray r leaving this surface can only re-hit its own primitive by error: triangles
// (flat) always; spheres and boxes (convex) when the ray points outward; patches and height-field
// cells when, solved in double, the ray meets the patch's bilinear surface nowhere else in the
// patch within (0, r.tmax] (the other root of the quadratic).
template <class T> bool checkable(const Geometry<T>& g, const Surface<T>& s, const Ray<T>& r, T time) {
  if (s.kind == kTriangle) return true;
  if (s.convex) return glm::dot(s.n, r.d) > T(0);
  if (s.kind == kPatch) return leaves_patch(g, g.patches[s.index], r, s.object, time);
  if (s.kind == kHeightField) return leaves_patch(g, g.hfields[s.index].cell(s.ci, s.cj), r, s.object, time);
  return false;
}

// The first hit of a ray that left s is s's own primitive (for a height field: its own cell).
template <class T> bool own_hit(const Surface<T>& s, const PrimHit<T>& h) {
  if (!h.hit || h.prim != s.prim) return false;
  return s.kind != kHeightField || (h.ci == s.ci && h.cj == s.cj);
}

// Whether the shadow ray r is blocked by s's own primitive (height field: its own cell only).
template <class T> bool blocked_by_own(const Geometry<T>& g, const Surface<T>& s, const Ray<T>& r, Counters& c, T time) {
  if (s.kind != kHeightField) return g.test(s.prim, r, time, c).hit;
  Ray<T> q = r;
  if (g.moving[s.object]) q.o = q.o - g.velocity[s.object] * time;
  ++c.tests[kHeightField];
  ++c.tests[kPatch];  // cells count under both, as in the traversal
  const auto ph = g.hf_method(q, g.hfields[s.index].cell(s.ci, s.cj));
  return ph.hit && ph.t >= q.tmin && ph.t <= q.tmax;
}

}  // namespace isect::render::detail
