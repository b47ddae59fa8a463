// isect/hit_point.hpp — hit points with a bound on their error, for the `error-bound` offset
// strategy (pbrt-v4's approach): each function computes the point of a primitive's surface that a
// routine's answer stands for, in T, and a per-component bound on how far the computed point can
// be from that exact surface point.
//
// Contract (derivations: docs/bounds/offset.md, "error-bound")
// - SurfacePoint::p is computed in T; X is the exact surface point the inputs stand for:
//     triangle_point(tri, u, v):  X = a + u (b - a) + v (c - a)  (exactly on the plane for any u, v)
//     patch_point(patch, u, v):   X = the bilinear patch P(u, v) (exactly on the patch)
//     sphere_point(sphere, q):    X = c + r (q - c) / |q - c|    (the exact radial projection of q)
//     box_point(box, q):          X = q with its nearest face's coordinate set to the face's value
//   and |p_c - X_c| <= p_error_c for each component c (p_error computed in T, rounded so that it
//   still bounds the exact error).
// - n is the computed geometric normal (unit length up to rounding); n_error bounds the sine of
//   the angle between n and the exact surface normal at X (for the triangle: its plane's normal;
//   sphere: (X - c) / r; patch: dP/du x dP/dv at (u, v); box: the face's axis, exact).
// - curvature: a bound k with dist(Y, tangent plane at X) <= k |Y - X|^2 for surface points Y near X
//   (0 for planes; 1/(2r) for a sphere; for a patch from its twist vector, see the doc).
// - Each constant below is the least the evaluation in T admits (the argument beside it; the full
//   derivations in docs/bounds/hit_point.md). tests/oracle/hit_point_edges.cpp pins inputs, found
//   by scripts/hit-point-edges.cpp, whose exact error exceeds half of each p_error bound (each
//   term of the sphere's), of the triangle's and the sphere's n_error (with its edge and rounding
//   terms) and of the patch normal's c2 and c3 each, so halving any of them fails a test. The parts
//   that no input is known to reach at half (the patch's curvature, direction_error's evaluation
//   factors) say why where they are computed.
// - The bounds assume no overflow or underflow in the operations (finite inputs of magnitude
//   within about 2^±60 for float, 2^±500 for double). Non-finite inputs give a non-finite p, so
//   the ray built from it fails valid_ray.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect {

template <class T> struct SurfacePoint {
  vec3<T> p{T(0)};        // the hit point
  vec3<T> n{T(0)};        // the geometric normal (any length, either side)
  vec3<T> p_error{T(0)};  // |p_c - X_c| <= p_error_c for the exact surface point X (0: not known)
  T n_error = T(0);       // sine of the angle between n and the exact normal at X (bound)
  T curvature = T(0);     // distance of the surface from X's tangent plane <= curvature |Y - X|^2
};

namespace detail {
template <class T> vec3<T> vabs(const vec3<T>& v) { return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}; }

// A bound on |fl(a x b) - (A x B)| per component, where |a_c - A_c| <= ea_c and |b_c - B_c| <= eb_c.
// The two products and the difference round to at most (2u + u^2) M, M = |a_i b_j| + |a_j b_i|
// (the difference's rounding is within u of its result, itself at most (1 + u) M). M's evaluation
// here (two products, a sum, the product by the constant and the final sum) loses at most
// (1 - u)^4, so the constant 2u (1 + 8u) (exact in T) covers it: 2u (1 + 8u) (1 - u)^4 > 2u + u^2;
// 2u alone does not. The propagated input errors P (first and second order) are evaluated with 6
// roundings of positive terms: (1 + gamma(7)) P covers (1 - u)^-6 on its own, whatever P is next
// to M.
template <class T> vec3<T> cross_error(const vec3<T>& a, const vec3<T>& ea, const vec3<T>& b, const vec3<T>& eb) {
  const vec3<T> aa = vabs(a), ab = vabs(b);
  constexpr T rounding = T(2) * unit_roundoff<T>() * (T(1) + T(8) * unit_roundoff<T>());
  auto term = [&](int i, int j) {
    return rounding * (aa[i] * ab[j] + aa[j] * ab[i]) +
           (T(1) + gamma<T>(7)) * ((ea[i] * ab[j] + aa[i] * eb[j] + ea[i] * eb[j]) +
                                   (ea[j] * ab[i] + aa[j] * eb[i] + ea[j] * eb[i]));
  };
  return {term(1, 2), term(2, 0), term(0, 1)};
}

// The sine of the angle between n (computed) and the exact N with |n_c - N_c| <= e_c: at most
// |e| / (|n| - |e|) (the exact normal lies in the ball of radius |e| around n). 1 when the ball
// reaches the origin (the direction is not known). The gamma(4) factors make the T evaluation a
// bound: |e| is computed with 3.5 roundings ((1 - u)^3.5 at worst), covered by 1 + gamma(4) =
// 1 + 4u, the least T value above (1 - u)^-3.5 in float (1 + gamma(2) = 1 + 2u is below it);
// 1 - gamma(4) likewise for |n| and the final 1 + gamma(4) for the difference and the quotient.
// They correct the bound by a relative O(u) of itself, which no input can tell from half as much:
// the computed bound takes every component's worst case at once.
template <class T> T direction_error(const vec3<T>& n, const vec3<T>& e) {
  const T ln = glm::length(n), le = glm::length(e) * (T(1) + gamma<T>(4));
  if (!(ln > le * T(2)) || !std::isfinite(ln)) return T(1);
  return std::min(T(1), le / (ln * (T(1) - gamma<T>(4)) - le) * (T(1) + gamma<T>(4)));
}
}  // namespace detail

// The point a + u (b - a) + v (c - a) of the triangle's plane (barycentrics of b and c).
// p = fl(fl(a + fl(u e1)) + fl(v e2)) with e1 = fl(b - a), e2 = fl(c - a): |p - X| <=
// gamma(2)|a| + gamma(4)|u||b - a| + gamma(3)|v||c - a| per component, and |b - a| <= |e1| (1 + u)
// (a rounding to nearest is within u of its result): at most 4u (1 + 5u) S, S = |a| + |u e1| +
// |v e2|. S, its product with gamma and gamma itself round 5 times (a relative (1 - u)^5), so
// gamma(5) S is the least gamma(n) S that bounds the error (gamma(4) (1 - u)^5 < 4u). Reached:
// 0.76 of the bound (3.8u S) on the pinned edge cases.
template <class T> SurfacePoint<T> triangle_point(const Triangle<T>& tri, T u, T v) {
  using detail::vabs;
  SurfacePoint<T> s;
  const vec3<T> e1 = tri.b - tri.a, e2 = tri.c - tri.a;
  s.p = (tri.a + u * e1) + v * e2;
  s.p_error = gamma<T>(5) * ((vabs(tri.a) + std::fabs(u) * vabs(e1)) + std::fabs(v) * vabs(e2));
  s.n = glm::cross(e1, e2);
  // e1, e2 carry one rounding each: |e - E| <= u |e| (exact: a power-of-two scaling). The pinned
  // triangles of tests/oracle/hit_point_edges.cpp turn n beyond n_error with this term or
  // cross_error's rounding term halved.
  const vec3<T> ee1 = unit_roundoff<T>() * vabs(e1), ee2 = unit_roundoff<T>() * vabs(e2);
  s.n_error = detail::direction_error(s.n, detail::cross_error(e1, ee1, e2, ee2));
  return s;
}

// The bilinear patch's point P(u, v) = p00 + u e10 + v e01 + u v q (e10 = p10 - p00,
// e01 = p01 - p00, q = p11 - p10 - p01 + p00, each computed in T). The twist q carries up to
// gamma(3) m_q (m_q = |p11| + |p10| + |p01| + |p00|). Per term of p: |p00| three sums (3u), u e10
// its edge's rounding, the product and three sums (5u, with |E10| <= |e10| (1 + u)), v e01 4u,
// uv q the product uv, the product and one sum (3u) plus |uv| gamma(3) m_q: at most 5u (1 + O(u))
// of S = |p00| + |u e10| + |v e01| + |uv| (|q| + m_q). The 5u terms' evaluation rounds 6 times
// (two sums after the product, the product with gamma, gamma's own; m_q's coefficient is only 3u),
// so gamma(6) S is the least gamma(n) S that bounds the error. Reached: 0.75 of it (4.5u S).
// The normal is dP/du x dP/dv at (u, v) with dP/du = e10 + v q, dP/dv = e01 + u q.
template <class T> SurfacePoint<T> patch_point(const Patch<T>& pt, T u, T v) {
  using detail::vabs;
  SurfacePoint<T> s;
  const vec3<T> e10 = pt.p10 - pt.p00, e01 = pt.p01 - pt.p00;
  const vec3<T> s1 = pt.p11 - pt.p10, s2 = s1 - pt.p01, q = s2 + pt.p00;
  const T uv = u * v;
  s.p = ((pt.p00 + u * e10) + v * e01) + uv * q;
  // |q - Q| <= gamma(3) (|p11| + |p10| + |p01| + |p00|): kept apart from the sum's own rounding.
  const vec3<T> mq = ((vabs(pt.p11) + vabs(pt.p10)) + vabs(pt.p01)) + vabs(pt.p00);
  s.p_error = gamma<T>(6) * (((vabs(pt.p00) + std::fabs(u) * vabs(e10)) + std::fabs(v) * vabs(e01)) +
                              std::fabs(uv) * (vabs(q) + mq));
  const vec3<T> du = e10 + v * q, dv = e01 + u * q;
  // du = fl(e10 + fl(v q)) against the exact E10 + v Q: e10's rounding, the product's and the sum's,
  // each within u of its result, give 2u (1 + u) (|e10| + |v| |q|); q's three roundings, within u
  // of each partial sum s1 = fl(p11 - p10), s2 = fl(s1 - p01) and q, give |v| u (|s1| + |s2| + |q|)
  // (exact, no first-order step). The first part's evaluation (a product, a sum, the product by the
  // constant and the last sum) loses (1 - u)^4, covered by c2 = 2u (1 + 8u); the second's (two
  // sums, two products, the last sum) (1 - u)^5, covered by c3 = u (1 + 6u); both are exact in T,
  // and u (1 + 4u) would not cover it. The partial sums make c3's term exact where q cancels (s1
  // and s2 large, q small): the pinned patches of tests/oracle/hit_point_edges.cpp turn n beyond
  // the bound with c3 alone halved there, with c2 alone halved at tiny (u, v), and with both.
  constexpr T c2 = T(2) * unit_roundoff<T>() * (T(1) + T(8) * unit_roundoff<T>());
  constexpr T c3 = unit_roundoff<T>() * (T(1) + T(6) * unit_roundoff<T>());
  const vec3<T> sq = (vabs(s1) + vabs(s2)) + vabs(q);
  auto derivative_error = [&](const vec3<T>& e, T w) {
    return c2 * (vabs(e) + std::fabs(w) * vabs(q)) + c3 * (std::fabs(w) * sq);
  };
  const vec3<T> edu = derivative_error(e10, v), edv = derivative_error(e01, u);
  s.n = glm::cross(du, dv);
  s.n_error = detail::direction_error(s.n, detail::cross_error(du, edu, dv, edv));
  // Curvature: P(u + a, v + b) = X + a Pu + b Pv + a b Q exactly, so a surface point Y is |a b| |Q.N|
  // off X's tangent plane (N the unit normal), and near X, where |Y - X|^2 = |a Pu + b Pv|^2
  // (1 + O(|a| + |b|)), the ratio of the two is at most its supremum over the directions b / a:
  // |Q.N| / (2 (|Pu| |Pv| - |Pu.Pv|)) = |Q.N| (|Pu| |Pv| + |Pu.Pv|) / (2 |Pu x Pv|^2). Each exact
  // quantity is bounded from the computed ones: |Q.N| <= |q.n| / |n| + 2 n_error |q| + |gamma(3) m_q|
  // (|n/|n| -+ N| <= 2 n_error below 30 degrees; q's own error), |Pu| <= |(|du| + edu)|, |Pu.Pv| <=
  // |du.dv| + sum (edu |dv| + |du| edv + edu edv), |Pu x Pv| >= |n| / (1 + n_error) (the error ball
  // of direction_error). The 1/2 is dropped: a factor 2 of room for the O(|a| + |b|) terms near X
  // and the evaluation's roundings. Infinite when the normal's direction is not known (n_error >=
  // 1/2; the offset then does not use it). In the offset it enters as about k rho^2 with rho about
  // p_error, O(u) of the offset itself for a patch of unit scale, so no input resolves the factor 2;
  // tests/oracle/hit_point_edges.cpp checks the bound against the exact ratio near X, both ways.
  const T ln = glm::length(s.n), lq = glm::length(q);
  const vec3<T> adu = vabs(du), adv = vabs(dv);
  const T twist = std::fabs(glm::dot(q, s.n)) / ln + T(2) * s.n_error * lq + glm::length(gamma<T>(3) * mq);
  const T shape = glm::length(adu + edu) * glm::length(adv + edv) + std::fabs(glm::dot(du, dv)) +
                  glm::dot(edu, adv + edv) + glm::dot(adu, edv);
  const T grow = T(1) + s.n_error;
  s.curvature = ln > T(0) && s.n_error < T(0.5) ? twist * (shape / ln) / ln * (grow * grow)
                                                : std::numeric_limits<T>::infinity();
  return s;
}

// The radial projection of a point q (near the sphere) onto it: p = c + r (q - c) / |q - c|.
// With w = fl(q - c) (one rounding per component), |w| = fl(sqrt(fl(w.w))) (the squares' and sums'
// roundings, with w's, make w.w = |W|^2 (1 +- u)^5; the root halves that and rounds once:
// (1 +- u)^3.5) and the division, each n_c = N_c (1 + eta), |eta| <= (1 + u)^5.5 - 1 (N the exact
// unit radial direction of q); p_c = fl(c_c + fl(r n_c)): |p_c - X_c| <= u |c_c| + 7.5u (1 + O(u))
// r |n_c|. The second term's evaluation rounds 4 times, so gamma(8) r |n_c| is the least gamma(n)
// that covers it; the first is u exactly (the sum's rounding, within u of the sum), evaluated with
// two roundings: u (1 + 4u) (exact in T) covers (1 - u)^-2, u (1 + 2u) does not. Reached: 0.72 of
// the bound (5.8u) where r |n_c| dominates, 0.99 where |c_c| does (c far from 0 against r: one
// ULP of c is the whole error); the pinned edge cases of tests/oracle/hit_point_edges.cpp.
template <class T> SurfacePoint<T> sphere_point(const Sphere<T>& sp, const vec3<T>& q) {
  using detail::vabs;
  SurfacePoint<T> s;
  const vec3<T> w = q - sp.c;
  const T len = glm::length(w);
  s.n = w / len;
  s.p = sp.c + sp.r * s.n;
  constexpr T kc = unit_roundoff<T>() * (T(1) + T(4) * unit_roundoff<T>());
  s.p_error = kc * vabs(sp.c) + gamma<T>(8) * (sp.r * vabs(s.n));
  // The direction of n is that of (W_c (1 + e_c)), |e_c| <= 2u + u^2 (w's rounding and the
  // division's; |w| scales every component alike, so its error does not turn n): the sine is at most
  // (2u + u^2) / (1 - 2u - u^2) < gamma(3). Reached: 0.55 of it (1.6u).
  s.n_error = gamma<T>(3);
  // The surface is exactly |Y - X|^2 / (2r) off X's tangent plane; fl(1 / (2r)) may be half an ULP
  // below that, its successor is not (the least T value that always bounds it).
  s.curvature = next_up(T(1) / (T(2) * sp.r));
  return s;
}

// A point q on (or near) the box's surface snapped onto its nearest face: that coordinate is the
// face's value exactly, so the error along the face's normal is 0 (the others do not matter for
// an offset along an axis). n: the face's outward axis.
template <class T> SurfacePoint<T> box_point(const Box<T>& b, const vec3<T>& q) {
  SurfacePoint<T> s;
  s.p = q;
  T best = std::numeric_limits<T>::infinity();
  int axis = 0;
  bool hi = false;
  for (int a = 0; a < 3; ++a) {
    const T dl = std::fabs(q[a] - b.lo[a]), dh = std::fabs(q[a] - b.hi[a]);
    if (dl < best) { best = dl; axis = a; hi = false; }
    if (dh < best) { best = dh; axis = a; hi = true; }
  }
  s.p[axis] = hi ? b.hi[axis] : b.lo[axis];
  s.n[axis] = hi ? T(1) : T(-1);
  return s;
}

}  // namespace isect
