// Certified first hits of segments that start at an exact hit point (isect/segment_reference.hpp;
// the argument: docs/epsilon-lab.md). Every geometric test is one template over the interval type:
// DI (double, outward rounding) first, MI (MPFI) at 128 and 1024 bits where DI cannot decide.
#include "isect/segment_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "interval.hpp"

namespace isect::oracle {
namespace {

using detail::DI;
using detail::MI;
using detail::QN;
using Kind = RefPrim::Kind;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr mpfr_prec_t kLevelBits[3] = {53, 128, 1024};

thread_local SegmentStats tl_stats;

template <class I> I make(double l, double h);
template <> DI make<DI>(double l, double h) { return DI(l, h); }
template <> MI make<MI>(double l, double h) { return detail::mi_interval(l, h); }
template <> QN make<QN>(double l, double h) { return l == h ? QN(l) : QN::all(); }

// Planar primitives: their exact points and their tests are rational, so level 3 (exact) applies.
bool planar(const RefPrim& p) { return p.kind == Kind::triangle || p.kind == Kind::box; }

template <class I> struct V3 {
  I c[3];
  I& operator[](int i) { return c[i]; }
  const I& operator[](int i) const { return c[i]; }
};
template <class I> V3<I> v3(const glm::dvec3& v) { return {{I(v.x), I(v.y), I(v.z)}}; }
template <class I> V3<I> operator+(const V3<I>& a, const V3<I>& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
template <class I> V3<I> operator-(const V3<I>& a, const V3<I>& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
template <class I> V3<I> operator*(const I& s, const V3<I>& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
template <class I> I dot(const V3<I>& a, const V3<I>& b) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
template <class I> V3<I> cross(const V3<I>& a, const V3<I>& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

using detail::sign;
using detail::is_zero;
using detail::lo;
using detail::hi;

// x > 0: exactly 0 is "no" (a root at s = 0 is not a proper hit).
template <class I> Certain gt0(const I& x) {
  if (sign(x) > 0) return Certain::yes;
  if (sign(x) < 0 || is_zero(x)) return Certain::no;
  return Certain::unknown;
}
template <class I> Certain le(const I& x, double m) {
  if (m == kInf) return std::isnan(hi(x)) ? Certain::unknown : Certain::yes;
  if (hi(x) <= m) return Certain::yes;
  if (lo(x) > m) return Certain::no;
  return Certain::unknown;
}
template <class I> Certain ge(const I& x, double m) {
  if (lo(x) >= m) return Certain::yes;
  if (hi(x) < m) return Certain::no;
  return Certain::unknown;
}
template <class I> Certain in01(const I& x) {
  if (lo(x) >= 0 && hi(x) <= 1) return Certain::yes;
  if (hi(x) < 0 || lo(x) > 1) return Certain::no;
  return Certain::unknown;
}
Certain both(Certain a, Certain b) {
  if (a == Certain::no || b == Certain::no) return Certain::no;
  if (a == Certain::yes && b == Certain::yes) return Certain::yes;
  return Certain::unknown;
}
bool whole(double l, double h) { return !(l > -kInf) || !(h < kInf); }

// One root of a primitive along a line X + s D: its parameter s, whether its point lies on the
// (closed) primitive and the root exists, and (boxes) the face it lies on.
template <class I> struct Root {
  I s;
  Certain on = Certain::unknown;
  int axis = -1;  // box: the axis of the root's face, -1 when not isolated
  bool hi_face = false;
  bool origin = false;  // the root at X of the primitive X lies on (excluded from proper hits)
};
template <class I> struct Roots {
  int n = 0;
  Root<I> r[2];
  void add(const Root<I>& x) { r[n++] = x; }
};

// ------------------------------------------------------------------ the roots per primitive
template <class I> Roots<I> triangle_roots(const V3<I>& X, const V3<I>& D, const RefPrim& q, bool own) {
  Roots<I> out;
  if (own) return out;  // planar: the line from a point of the plane meets it only there
  const V3<I> A = v3<I>(q.v[0]) - X, B = v3<I>(q.v[1]) - X, C = v3<I>(q.v[2]) - X;
  const I ea = dot(D, cross(B, C)), eb = dot(D, cross(C, A)), ec = dot(D, cross(A, B));
  const int sa = sign(ea), sb = sign(eb), sc = sign(ec);
  const bool pos = sa > 0 || sb > 0 || sc > 0, neg = sa < 0 || sb < 0 || sc < 0;
  if (pos && neg) return out;  // the line passes outside an edge
  Root<I> r;
  // Inside the closed triangle when every edge function has one sign (zeros allowed); exactly
  // zero everywhere is the line in the plane (degenerate: not a crossing).
  const bool all_nonneg = lo(ea) >= 0 && lo(eb) >= 0 && lo(ec) >= 0;
  const bool all_nonpos = hi(ea) <= 0 && hi(eb) <= 0 && hi(ec) <= 0;
  const I den = (ea + eb) + ec;
  r.on = (all_nonneg || all_nonpos) && sign(den) != 0 ? Certain::yes : Certain::unknown;
  r.s = dot(A, cross(B, C)) / den;
  out.add(r);
  return out;
}

template <class I> Roots<I> sphere_roots(const V3<I>& X, const V3<I>& D, const RefPrim& q, bool own) {
  Roots<I> out;
  const V3<I> W = X - v3<I>(q.v[0]);
  const I a = dot(D, D), b = dot(W, D);
  if (own) {  // X on the sphere: the roots are 0 and -2b/a exactly
    Root<I> o;
    o.s = I(0.0);
    o.on = Certain::yes;
    o.origin = true;
    out.add(o);
    Root<I> r;
    r.s = (I(-2.0) * b) / a;
    r.on = Certain::yes;
    out.add(r);
    return out;
  }
  const I rr = I(q.r0);
  const I cc = dot(W, W) - rr * rr;
  const I disc = b * b - a * cc;
  if (sign(disc) < 0) return out;
  const I sq = detail::sqrt(disc);
  const Certain on = sign(disc) > 0 || is_zero(disc) ? Certain::yes : Certain::unknown;
  Root<I> r1, r2;
  r1.s = (-b - sq) / a;
  r2.s = (-b + sq) / a;
  r1.on = r2.on = on;
  out.add(r1);
  out.add(r2);
  return out;
}

template <class I> Roots<I> box_roots(const V3<I>& X, const V3<I>& D, const RefPrim& q, const glm::dvec3& Dd) {
  Roots<I> out;
  I entry = I(-kInf), exit = I(kInf);
  I nears[3], fars[3];
  bool has[3] = {false, false, false};
  Certain inside = Certain::yes;
  for (int a = 0; a < 3; ++a) {
    if (Dd[a] == 0) {
      inside = both(inside, both(ge(X[a] - I(q.v[0][a]), 0.0), le(X[a] - I(q.v[1][a]), 0.0)));
      if (inside == Certain::no) return out;
      continue;
    }
    const I t1 = (I(q.v[0][a]) - X[a]) / D[a], t2 = (I(q.v[1][a]) - X[a]) / D[a];
    nears[a] = Dd[a] > 0 ? t1 : t2;
    fars[a] = Dd[a] > 0 ? t2 : t1;
    has[a] = true;
    entry = detail::imax(entry, nears[a]);
    exit = detail::imin(exit, fars[a]);
  }
  // The line meets the closed box when entry <= exit.
  Certain meets = hi(entry) <= lo(exit) ? Certain::yes : lo(entry) > hi(exit) ? Certain::no : Certain::unknown;
  meets = both(meets, inside);
  if (meets == Certain::no) return out;
  auto face = [&](const I* v, bool want_max, Root<I>& r) {
    // The axis whose value is the max (near) / min (far), when it is certainly alone in that place.
    int best = -1;
    for (int a = 0; a < 3; ++a) {
      if (!has[a]) continue;
      bool alone = true;
      for (int b = 0; b < 3; ++b) {
        if (b == a || !has[b]) continue;
        if (want_max ? !(lo(v[a]) > hi(v[b])) : !(hi(v[a]) < lo(v[b]))) alone = false;
      }
      if (alone) best = a;
    }
    r.axis = best;
    if (best >= 0) r.hi_face = want_max ? Dd[best] < 0 : Dd[best] > 0;
  };
  Root<I> r1, r2;
  r1.s = entry;
  r2.s = exit;
  r1.on = r2.on = meets;
  face(nears, true, r1);
  face(fars, false, r2);
  out.add(r1);
  out.add(r2);
  return out;
}

template <class I> Roots<I> patch_roots(const V3<I>& X, const V3<I>& D, const RefPrim& q, const glm::dvec3& Dd) {
  Roots<I> out;
  // Two planes through the line, with exact normals: n1 = D x e_k (k the smallest |D_k|), n2 = D x n1.
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(Dd[a]) < std::fabs(Dd[k])) k = a;
  V3<I> ek{{I(0.0), I(0.0), I(0.0)}};
  ek[k] = I(1.0);
  const V3<I> n1 = cross(D, ek), n2 = cross(D, n1);
  const V3<I> p00 = v3<I>(q.v[0]), p10 = v3<I>(q.v[1]), p01 = v3<I>(q.v[2]), p11 = v3<I>(q.v[3]);
  const V3<I> P0 = p00 - X, E10 = p10 - p00, E01 = p01 - p00, Q = ((p11 - p10) - p01) + p00;
  const I a1 = dot(n1, P0), b1 = dot(n1, E10), c1 = dot(n1, E01), d1 = dot(n1, Q);
  const I a2 = dot(n2, P0), b2 = dot(n2, E10), c2 = dot(n2, E01), d2 = dot(n2, Q);
  const I A = b2 * d1 - d2 * b1, B = (a2 * d1 + b2 * c1) - (c2 * b1 + d2 * a1), C = a2 * c1 - c2 * a1;
  I us[2];
  Certain exist[2] = {Certain::unknown, Certain::unknown};
  int nu = 0;
  if (sign(A) != 0) {
    const I disc = B * B - I(4.0) * A * C;
    if (sign(disc) < 0) return out;
    const Certain e = sign(disc) > 0 || is_zero(disc) ? Certain::yes : Certain::unknown;
    const I sq = detail::sqrt(disc);
    us[0] = (-B - sq) / (I(2.0) * A);
    us[1] = (-B + sq) / (I(2.0) * A);
    exist[0] = exist[1] = e;
    nu = 2;
  } else if (sign(B) != 0) {
    // A may be 0: the small root C/q is well defined; the other, q/A, lies outside [0, 1] when
    // |q| > |A| for sure (then it is dropped).
    const I disc = B * B - I(4.0) * A * C;
    if (sign(disc) < 0) return out;
    const I sq = detail::sqrt(disc);
    const I qq = sign(B) > 0 ? I(-0.5) * (B + sq) : I(-0.5) * (B - sq);
    us[0] = C / qq;
    exist[0] = sign(disc) > 0 || is_zero(disc) ? Certain::yes : Certain::unknown;
    nu = 1;
    if (!(lo(detail::iabs(qq)) > hi(detail::iabs(A)))) {
      us[1] = qq / A;
      exist[1] = exist[0];
      nu = 2;
    }
  } else {
    // No usable quadratic: every root unknown.
    Root<I> r;
    r.s = make<I>(-kInf, kInf);
    out.add(r);
    return out;
  }
  for (int i = 0; i < nu; ++i) {
    const I& u = us[i];
    const I den1 = c1 + d1 * u, den2 = c2 + d2 * u;
    Root<I> r;
    I v;
    const bool ok1 = sign(den1) != 0, ok2 = sign(den2) != 0;
    if (!ok1 && !ok2) {
      r.s = make<I>(-kInf, kInf);
      out.add(r);
      continue;
    }
    const bool use1 = ok1 && (!ok2 || lo(detail::iabs(den1)) >= lo(detail::iabs(den2)));
    v = use1 ? -(a1 + b1 * u) / den1 : -(a2 + b2 * u) / den2;
    const V3<I> PX = ((P0 + u * E10) + v * E01) + (u * v) * Q;  // P(u, v) - X
    r.s = dot(PX, D) / dot(D, D);
    r.on = both(exist[i], both(in01(u), in01(v)));
    out.add(r);
  }
  return out;
}

template <class I> Roots<I> cone_roots(const V3<I>& X, const V3<I>& D, const RefPrim& q, bool own) {
  Roots<I> out;
  const V3<I> base = v3<I>(q.v[0]), Ax = v3<I>(q.v[1]) - base;
  const I L2 = dot(Ax, Ax);
  const V3<I> W = X - base;
  const I s0 = dot(W, Ax), sd = dot(D, Ax), kk = I(q.r1) - I(q.r0);
  const I R0 = I(q.r0) * L2 + kk * s0, K = kk * sd;
  // L^2 |q(s)|^2 = L^2 |w(s)|^2 - sigma(s)^2; the side: L^2 (L^2 |w|^2 - sigma^2) = R(s)^2 with
  // R(s) = r0 L^2 + (r1 - r0) sigma(s): a s^2 + 2 b s + c = 0.
  const I a = L2 * (L2 * dot(D, D) - sd * sd) - K * K;
  const I b = L2 * (L2 * dot(W, D) - s0 * sd) - R0 * K;
  auto root = [&](const I& s, Certain exists) {
    Root<I> r;
    r.s = s;
    const I sig = s0 + s * sd, R = R0 + s * K;
    r.on = both(exists, both(both(ge(sig, 0.0), le(sig - L2, 0.0)), ge(R, 0.0)));
    return r;
  };
  if (own) {
    Root<I> o;
    o.s = I(0.0);
    o.on = Certain::yes;
    o.origin = true;
    out.add(o);
    if (sign(a) != 0) out.add(root((I(-2.0) * b) / a, Certain::yes));
    else out.add(root(make<I>(-kInf, kInf), Certain::unknown));
    return out;
  }
  const I c = L2 * (L2 * dot(W, W) - s0 * s0) - R0 * R0;
  if (sign(a) != 0) {
    const I disc = b * b - a * c;
    if (sign(disc) < 0) return out;
    const Certain e = sign(disc) > 0 || is_zero(disc) ? Certain::yes : Certain::unknown;
    const I sq = detail::sqrt(disc);
    out.add(root((-b - sq) / a, e));
    out.add(root((-b + sq) / a, e));
  } else if (sign(b) != 0) {
    out.add(root(-c / (I(2.0) * b), Certain::unknown));  // a may be tiny: a second root may exist
    out.add(root(make<I>(-kInf, kInf), Certain::unknown));
  } else {
    out.add(root(make<I>(-kInf, kInf), Certain::unknown));
  }
  return out;
}

// The roots of q along X + s D, in q's own frame (a moving q: X moved back by vel * time).
template <class I> Roots<I> roots_of(V3<I> X, const glm::dvec3& Dd, const RefPrim& q, bool own) {
  if (q.vel != glm::dvec3(0.0) && q.time != 0) X = X - I(q.time) * v3<I>(q.vel);
  const V3<I> D = v3<I>(Dd);
  switch (q.kind) {
    case Kind::triangle: return triangle_roots(X, D, q, own);
    case Kind::sphere: return sphere_roots(X, D, q, own);
    case Kind::box: {
      Roots<I> r = box_roots(X, D, q, Dd);
      if (own)  // X on a face: the root there is exactly 0 (X's face coordinate is exact)
        for (int i = 0; i < r.n; ++i)
          if (lo(r.r[i].s) <= 0 && hi(r.r[i].s) >= 0) { r.r[i].origin = true; break; }
      return r;
    }
    case Kind::patch: {
      Roots<I> r = patch_roots(X, D, q, Dd);
      if (own) {
        int k = -1, nz = 0;
        for (int i = 0; i < r.n; ++i)
          if (lo(r.r[i].s) <= 0 && hi(r.r[i].s) >= 0) { k = i; ++nz; }
        if (nz == 1) r.r[k].origin = true;
        else if (nz > 1)  // both roots near the origin: a tangent; nothing is certain
          for (int i = 0; i < r.n; ++i) { r.r[i].on = Certain::unknown; r.r[i].origin = false; }
      }
      return r;
    }
    case Kind::cone: return cone_roots(X, D, q, own);
  }
  return {};
}

// ------------------------------------------------------------------ the exact hit point
// Which root of the parent's line is its exact hit, at one level: the root index, its enclosure,
// or why not.
struct Pick {
  ExactHit::Status status = ExactHit::Status::no_root;
  int root = -1;
  double t_lo = 0, t_hi = 0;
  int axis = -1;
  bool hi_face = false;
};

template <class I> Pick pick_root(const Ray<double>& ray, const RefPrim& prim, double t_hint) {
  Pick p;
  const Roots<I> rs = roots_of(v3<I>(ray.o), ray.d, prim, false);
  int cand[2], nc = 0;
  for (int i = 0; i < rs.n; ++i) {
    const Root<I>& r = rs.r[i];
    if (r.on == Certain::no) continue;
    if (hi(r.s) < ray.tmin || lo(r.s) > ray.tmax) continue;
    cand[nc++] = i;
  }
  if (nc == 0) return p;  // certainly no root in range: the run's hit was not an exact hit
  int k = cand[0];
  if (nc == 2) {
    const I d0 = detail::iabs(rs.r[cand[0]].s - I(t_hint)), d1 = detail::iabs(rs.r[cand[1]].s - I(t_hint));
    if (hi(d0) < lo(d1)) k = cand[0];
    else if (hi(d1) < lo(d0)) k = cand[1];
    else { p.status = ExactHit::Status::ambiguous; return p; }
  }
  const Root<I>& r = rs.r[k];
  if (whole(lo(r.s), hi(r.s))) { p.status = ExactHit::Status::ambiguous; return p; }
  if (prim.kind == Kind::box && r.axis < 0) { p.status = ExactHit::Status::ambiguous; return p; }
  p.status = ExactHit::Status::ok;
  p.root = k;
  p.t_lo = lo(r.s);
  p.t_hi = hi(r.s);
  p.axis = r.axis;
  p.hi_face = r.hi_face;
  return p;
}

// pick_root without the box-face requirement (exact level: the point needs no snapping).
template <class I> Pick pick_root_any_face(const Ray<double>& ray, const RefPrim& prim, double t_hint) {
  RefPrim p = prim;
  Pick out = pick_root<I>(ray, p, t_hint);
  if (out.status != ExactHit::Status::ambiguous) return out;
  // Re-run the choice with the face check off: the triangle branch never asks for it.
  const Roots<I> rs = roots_of(v3<I>(ray.o), ray.d, prim, false);
  int cand[2], nc = 0;
  for (int i = 0; i < rs.n; ++i)
    if (rs.r[i].on != Certain::no && !(hi(rs.r[i].s) < ray.tmin || lo(rs.r[i].s) > ray.tmax)) cand[nc++] = i;
  if (nc == 0) { out.status = ExactHit::Status::no_root; return out; }
  int k = cand[0];
  if (nc == 2) {
    const I d0 = detail::iabs(rs.r[cand[0]].s - I(t_hint)), d1 = detail::iabs(rs.r[cand[1]].s - I(t_hint));
    if (hi(d1) < lo(d0)) k = cand[1];
    else if (!(hi(d0) < lo(d1))) return out;
  }
  out.status = ExactHit::Status::ok;
  out.root = k;
  out.t_lo = lo(rs.r[k].s);
  out.t_hi = hi(rs.r[k].s);
  out.axis = -1;
  return out;
}

// The exact point at a level, from the isolating enclosure [t_lo, t_hi] of its root.
template <class I> V3<I> point_at(const ExactHit& h, double t_lo, double t_hi, int axis, bool hi_face, int level) {
  I t = make<I>(t_lo, t_hi);
  if (level > 0) {
    // Re-solve at this precision and take the root inside the isolating enclosure.
    const Roots<I> rs = roots_of(v3<I>(h.ray().o), h.ray().d, h.prim(), false);
    for (int i = 0; i < rs.n; ++i)
      if (lo(rs.r[i].s) >= t_lo && hi(rs.r[i].s) <= t_hi) { t = rs.r[i].s; break; }
  }
  V3<I> X = v3<I>(h.ray().o) + t * v3<I>(h.ray().d);
  if (h.prim().kind == Kind::box && axis >= 0 && level < 3) {
    // On the box face exactly: that coordinate is the face's (moved with the box).
    I f = I(hi_face ? h.prim().v[1][axis] : h.prim().v[0][axis]);
    if (h.prim().vel != glm::dvec3(0.0) && h.prim().time != 0) f = f + I(h.prim().time) * I(h.prim().vel[axis]);
    X[axis] = f;
  }
  return X;
}

template <class I> SegmentHit first_hit_at(const ExactHit& from, const glm::dvec3& d, double smax, const RefPrim& q,
                                           bool own, int level) {
  SegmentHit out;
  out.level = level;
  const V3<I> X = point_at<I>(from, from.t_lo(), from.t_hi(), from.face_axis(), from.face_hi(), level);
  const Roots<I> rs = roots_of(X, d, q, own);
  bool have = false, unsure = false;
  double best_lo = 0, best_hi = 0, unsure_lo = kInf;
  for (int i = 0; i < rs.n; ++i) {
    const Root<I>& r = rs.r[i];
    if (r.origin) continue;
    const Certain c = both(r.on, both(gt0(r.s), le(r.s, smax)));
    if (c == Certain::no) continue;
    if (c == Certain::yes) {
      if (!have || hi(r.s) < best_hi) { best_lo = lo(r.s); best_hi = hi(r.s); }
      else best_lo = std::min(best_lo, lo(r.s));
      have = true;
    } else {
      unsure = true;
      unsure_lo = std::min(unsure_lo, lo(r.s));
    }
  }
  if (have) {
    out.hit = Certain::yes;
    out.s_lo = unsure ? std::max(0.0, std::min(best_lo, unsure_lo)) : best_lo;
    out.s_hi = best_hi;
  } else {
    out.hit = unsure ? Certain::unknown : Certain::no;
  }
  return out;
}

}  // namespace

ExactHit::ExactHit(const Ray<double>& ray, const RefPrim& prim, double t_hint) : ray_(ray), prim_(prim) {
  Pick p;
  for (int level = 0; level < (planar(prim) ? 4 : 3); ++level) {
    if (level == 0) {
      p = pick_root<DI>(ray, prim, t_hint);
    } else if (level == 3) {
      p = pick_root<QN>(ray, prim, t_hint);
      // Exact: a box root on an edge or a corner lies on every face it ties with, and the point
      // itself is exact at this level (no face needs to be snapped).
      if (p.status == Status::ambiguous && prim.kind == Kind::box) p = pick_root_any_face<QN>(ray, prim, t_hint);
    } else {
      const detail::MiPrecision prec(kLevelBits[level]);
      p = pick_root<MI>(ray, prim, t_hint);
    }
    level_ = level;
    if (p.status != Status::ambiguous) break;
  }
  status_ = p.status;
  if (status_ != Status::ok) return;
  t_lo_ = p.t_lo;
  t_hi_ = p.t_hi;
  axis_ = p.axis;
  hi_face_ = p.hi_face;
  const V3<DI> X = point_at<DI>(*this, t_lo_, t_hi_, axis_, hi_face_, 0);
  for (int c = 0; c < 3; ++c) { lo_[c] = X[c].lo; hi_[c] = X[c].hi; }
}

SegmentHit first_hit(const ExactHit& from, const glm::dvec3& d, double smax, const RefPrim& q, bool own, int level) {
  ++tl_stats.tests;
  SegmentHit h;
  const int top = planar(from.prim()) && planar(q) ? 4 : 3;
  for (int L = std::max(0, level); L < top; ++L) {
    if (L == 0) {
      h = first_hit_at<DI>(from, d, smax, q, own, 0);
    } else if (L == 3) {
      ++tl_stats.level3;
      h = first_hit_at<QN>(from, d, smax, q, own, 3);
    } else {
      ++(L == 1 ? tl_stats.level1 : tl_stats.level2);
      const detail::MiPrecision prec(kLevelBits[L]);
      h = first_hit_at<MI>(from, d, smax, q, own, L);
    }
    if (h.hit != Certain::unknown) return h;
  }
  ++tl_stats.unknown;
  return h;
}

RootList proper_roots(const ExactHit& from, const glm::dvec3& d, const RefPrim& q, bool own) {
  RootList out;
  const V3<DI> X = point_at<DI>(from, from.t_lo(), from.t_hi(), from.face_axis(), from.face_hi(), 0);
  const Roots<DI> rs = roots_of(X, d, q, own);
  for (int i = 0; i < rs.n; ++i) {
    const Root<DI>& r = rs.r[i];
    if (r.origin) {
      out.origin = true;
      out.origin_lo = r.s.lo;
      out.origin_hi = r.s.hi;
      continue;
    }
    if (r.on == Certain::no || gt0(r.s) == Certain::no || whole(r.s.lo, r.s.hi)) continue;
    out.s_lo[out.n] = r.s.lo;
    out.s_hi[out.n] = r.s.hi;
    ++out.n;
  }
  if (own && q.kind == Kind::triangle) {  // planar: the origin's root is the plane at s = 0
    out.origin = true;
    out.origin_lo = out.origin_hi = 0;
  }
  return out;
}

SegmentStats segment_stats() { return tl_stats; }
void reset_segment_stats() { tl_stats = {}; }

}  // namespace isect::oracle
