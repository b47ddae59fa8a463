// The bilinear-patch oracle: exact class, correctly rounded t and (u, v) of the first hit
// (docs/oracle-exact.md).
//
// P(u,v) = E0(u) + v (E1(u) - E0(u)), E0 = lerp(p00, p10, u), E1 = lerp(p01, p11, u). The ray meets
// the v-line of parameter u only if the line and the ray are coplanar:
//   f(u) = ((E0(u) - o) x (E1(u) - E0(u))) . d = c2 u^2 + c1 u + c0 = 0     (as in Reshetov 2019).
// With A = E0(u) - o and B = E1(u) - E0(u), A + v B = t d, so with n = B x d != 0
//   v = -((A x d) . n) / (n . n),   t = ((A + v B) . d) / (d . d).
// Every quantity lies in Q(sqrt D), D the discriminant of f, and is compared exactly.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

#include "expansion.hpp"
#include "filter.hpp"
#include "isect/oracle.hpp"
#include "quadratic.hpp"
#include "stages.hpp"
#include "stats.hpp"

namespace isect::oracle {
namespace {

using detail::Field;
using detail::Iv;
using detail::QExt;
using detail::q_of;

// ---- exact vectors ----------------------------------------------------------------------------
struct Vq {
  mpq_class x, y, z;
};
Vq operator-(const Vq& a, const Vq& b) { return Vq{a.x - b.x, a.y - b.y, a.z - b.z}; }
Vq operator+(const Vq& a, const Vq& b) { return Vq{a.x + b.x, a.y + b.y, a.z + b.z}; }
Vq cross(const Vq& a, const Vq& b) {
  return Vq{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
mpq_class dot(const Vq& a, const Vq& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const Vq& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

// The k with 2^k * x an integer for every coordinate x of v (0 for integers).
int dyadic_exponent(const vec3<float>& v) {
  int k = 0;
  for (float x : {v.x, v.y, v.z}) {
    const mpq_class q = q_of(x);
    k = std::max(k, int(mpz_sizeinbase(q.get_den_mpz_t(), 2)) - 1);  // den is a power of two
  }
  return k;
}
mpq_class pow2(int k) {
  mpq_class r = 1;
  if (k >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), k);
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), -k);
  return r;
}
Vq scaled(const vec3<float>& v, int k) {
  const mpq_class s = pow2(k);
  return Vq{q_of(v.x) * s, q_of(v.y) * s, q_of(v.z) * s};
}

// Vectors over Q(sqrt D).
struct Ve {
  QExt x, y, z;
};
Ve lin(const Field& F, const Vq& a, const Vq& b, const QExt& u) {  // a + u b
  return Ve{F.add(F.rational(a.x), F.mul(u, b.x)), F.add(F.rational(a.y), F.mul(u, b.y)),
            F.add(F.rational(a.z), F.mul(u, b.z))};
}
Ve cross(const Field& F, const Ve& a, const Vq& d) {
  return Ve{F.sub(F.mul(a.y, d.z), F.mul(a.z, d.y)), F.sub(F.mul(a.z, d.x), F.mul(a.x, d.z)),
            F.sub(F.mul(a.x, d.y), F.mul(a.y, d.x))};
}
QExt dot(const Field& F, const Ve& a, const Ve& b) {
  return F.add(F.add(F.mul(a.x, b.x), F.mul(a.y, b.y)), F.mul(a.z, b.z));
}
QExt dot(const Field& F, const Ve& a, const Vq& b) {
  return F.add(F.add(F.mul(a.x, b.x), F.mul(a.y, b.y)), F.mul(a.z, b.z));
}
bool is_zero(const Field& F, const Ve& a) { return F.is_zero(a.x) && F.is_zero(a.y) && F.is_zero(a.z); }

Answer make(Class c) {
  Answer a;
  a.cls = c;
  return a;
}

bool patch_invalid(const Ray<float>& ray, const Patch<float>& p) {
  if (detail::ray_invalid(ray)) return true;
  for (const vec3<float>* q : {&p.p00, &p.p10, &p.p01, &p.p11})
    if (!std::isfinite(q->x) || !std::isfinite(q->y) || !std::isfinite(q->z)) return true;
  return false;
}

struct Range {
  mpq_class tmin, tmax;
  bool unbounded;
  int cmp_min(const Field& F, const QExt& t) const { return F.cmp(t, tmin); }
  int cmp_max(const Field& F, const QExt& t) const { return unbounded ? -1 : F.cmp(t, tmax); }
};

enum class Outcome { none, hit, degenerate, identically_zero };

struct Solved {
  Outcome kind = Outcome::none;
  Answer ans;
};

// One parametrisation (v-lines of the patch p00 p10 p01 p11). identically_zero when f == 0.
// R is the t range in the units of the (scaled) inputs; the rounded t is best_t * tscale.
Solved solve(const Vq& o, const Vq& d, const Vq& p00, const Vq& p10, const Vq& p01, const Vq& p11,
             const Range& R, const mpq_class& tscale) {
  const Vq a0 = p00 - o, a1 = p10 - p00, b0 = p01 - p00, b1 = (p11 - p10) - (p01 - p00);
  const mpq_class c2 = dot(cross(a1, b1), d);
  const mpq_class c1 = dot(cross(a0, b1) + cross(a1, b0), d);
  const mpq_class c0 = dot(cross(a0, b0), d);
  Solved out;
  if (sgn(c2) == 0 && sgn(c1) == 0 && sgn(c0) == 0) {
    out.kind = Outcome::identically_zero;
    return out;
  }
  mpq_class D = 0;
  bool tangent = false;
  if (sgn(c2) != 0) {
    D = c1 * c1 - 4 * c2 * c0;
    if (sgn(D) < 0) return out;
    tangent = sgn(D) == 0;
  } else if (sgn(c1) == 0) {
    return out;  // a non-zero constant: no v-line is coplanar with the ray
  }
  const Field F(D);
  std::array<QExt, 2> roots;
  int nroots = 0;
  if (sgn(c2) != 0) {
    const mpq_class den = 2 * c2;
    roots[nroots++] = F.make(-c1 / den, -1 / den);
    if (!tangent) roots[nroots++] = F.make(-c1 / den, 1 / den);
  } else {
    roots[nroots++] = F.rational(-c0 / c1);
  }
  const mpq_class dd = dot(d, d);
  bool have = false, degenerate = false;
  QExt best_t, best_u, best_v;
  for (int k = 0; k < nroots; ++k) {
    const QExt& u = roots[k];
    if (F.cmp(u, 0) < 0 || F.cmp(u, 1) > 0) continue;
    const Ve A = lin(F, a0, a1, u), B = lin(F, b0, b1, u);
    const Ve n = cross(F, B, d);
    const Ve m = cross(F, A, d);
    if (is_zero(F, n)) {
      // The ray is parallel to this v-line: no meeting unless it lies on the line; then the ray
      // meets the patch along a segment (t from v = 0 to v = 1): degenerate if that reaches the
      // t range.
      if (!is_zero(F, m)) continue;
      const QExt t0 = F.div(dot(F, A, d), F.rational(dd));
      const QExt t1 = F.div(F.add(dot(F, A, d), dot(F, B, d)), F.rational(dd));
      const QExt& lo = F.cmp(t0, t1) <= 0 ? t0 : t1;
      const QExt& hi = F.cmp(t0, t1) <= 0 ? t1 : t0;
      if (R.cmp_min(F, hi) >= 0 && R.cmp_max(F, lo) <= 0) degenerate = true;
      continue;
    }
    const QExt v = F.neg(F.div(dot(F, m, n), dot(F, n, n)));
    if (F.sign(v) < 0 || F.cmp(v, 1) > 0) continue;
    const Ve P{F.add(A.x, F.mul(v, B.x)), F.add(A.y, F.mul(v, B.y)), F.add(A.z, F.mul(v, B.z))};
    const QExt t = F.div(dot(F, P, d), F.rational(dd));
    if (R.cmp_min(F, t) < 0 || R.cmp_max(F, t) > 0) continue;
    if (!have || F.cmp(t, best_t) < 0) {
      have = true;
      best_t = t;
      best_u = u;
      best_v = v;
    }
  }
  if (degenerate) {
    out.kind = Outcome::degenerate;
    out.ans = make(Class::degenerate);
    return out;
  }
  if (!have) return out;
  const bool on_edge = F.sign(best_u) == 0 || F.cmp(best_u, 1) == 0 || F.sign(best_v) == 0 ||
                       F.cmp(best_v, 1) == 0;
  const bool at_end = R.cmp_min(F, best_t) == 0 || R.cmp_max(F, best_t) == 0;
  out.kind = Outcome::hit;
  out.ans.cls = (tangent || on_edge || at_end) ? Class::boundary : Class::interior;
  const QExt t = F.mul(best_t, tscale);
  out.ans.t32 = F.round32(t);
  out.ans.t64 = F.round64(t);
  out.ans.u32 = F.round32(best_u);
  out.ans.u64 = F.round64(best_u);
  out.ans.v32 = F.round32(best_v);
  out.ans.v64 = F.round64(best_v);
  return out;
}

// ---- the filter ------------------------------------------------------------------------------
struct Vi {
  Iv x, y, z;
};
// Inlined into patch_filter like the Iv operations (calls were a large part of its time).
ISECT_IV_INLINE Vi vi(const vec3<float>& v) { return Vi{Iv::point(v.x), Iv::point(v.y), Iv::point(v.z)}; }
ISECT_IV_INLINE Vi operator-(const Vi& a, const Vi& b) { return Vi{a.x - b.x, a.y - b.y, a.z - b.z}; }
ISECT_IV_INLINE Vi operator+(const Vi& a, const Vi& b) { return Vi{a.x + b.x, a.y + b.y, a.z + b.z}; }
ISECT_IV_INLINE Vi operator*(const Iv& s, const Vi& a) { return Vi{s * a.x, s * a.y, s * a.z}; }
ISECT_IV_INLINE Vi cross(const Vi& a, const Vi& b) {
  return Vi{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
ISECT_IV_INLINE Iv dot(const Vi& a, const Vi& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Iv intersect(Iv a, Iv b) { return Iv{a.lo > b.lo ? a.lo : b.lo, a.hi < b.hi ? a.hi : b.hi}; }

enum class FilterResult { miss, hit, unsure };

// A bilinear patch lies in the convex hull of its corners, so inside their bounding box: a ray
// segment [tmin, tmax] that certainly misses the closed box misses the patch (and cannot meet it
// in a segment either). The box oracle's filter decides that (box.cpp); cheap next to patch_filter.
bool certainly_misses_bounds(const Ray<float>& ray, const Patch<float>& p) {
  Box<float> b;
  for (int i = 0; i < 3; ++i) {
    b.lo[i] = std::min(std::min(p.p00[i], p.p10[i]), std::min(p.p01[i], p.p11[i]));
    b.hi[i] = std::max(std::max(p.p00[i], p.p10[i]), std::max(p.p01[i], p.p11[i]));
  }
  Answer a;
  return detail::box_filter_stage(ray, b, kClassOnly, a) && a.cls == Class::miss;
}

// The real roots of a x^2 + b x + c in enclosures, for the interval filters: miss when there are
// certainly none (b^2 - 4ac certainly negative, or a, b exactly zero and c certainly not), unsure
// when in doubt (a or the linear b of uncertain sign, a possible double root), else hit with one
// root (a == [0, 0], exact: the linear case) or two distinct ones, each the intersection of the
// direct formula and the cancellation-free one (both enclose the same root: r1 r2 = c / a).
FilterResult interval_roots(const Iv& a, const Iv& b, const Iv& c, Iv roots[2], int& nroots) {
  nroots = 0;
  if (!a.finite() || !b.finite() || !c.finite()) return FilterResult::unsure;
  if (a.is_zero()) {  // exactly zero (a point interval is exact): the linear case
    if (b.is_zero() || !(b.certainly_pos() || b.certainly_neg())) {
      if (b.is_zero() && (c.certainly_pos() || c.certainly_neg())) return FilterResult::miss;
      return FilterResult::unsure;
    }
    roots[nroots++] = -c / b;
    return FilterResult::hit;
  }
  if (!(a.certainly_pos() || a.certainly_neg())) return FilterResult::unsure;
  const Iv D = sqr(b) - Iv::point(4) * a * c;
  if (D.certainly_neg()) return FilterResult::miss;
  if (!D.certainly_pos()) return FilterResult::unsure;
  const Iv sq = detail::sqrt_iv(D);
  const Iv two_a = Iv::point(2) * a;
  Iv r1 = (-b - sq) / two_a, r2 = (-b + sq) / two_a;
  if (b.certainly_pos()) {
    const Iv q = -(b + sq);  // 2 a r1 = q, r2 = 2 c / q
    r2 = intersect(r2, Iv::point(2) * c / q);
  } else if (b.certainly_neg()) {
    const Iv q = sq - b;  // 2 a r2 = q, r1 = 2 c / q
    r1 = intersect(r1, Iv::point(2) * c / q);
  }
  roots[nroots++] = r1;
  roots[nroots++] = r2;
  return FilterResult::hit;
}

// Whether an enclosure of a root's t is certainly in (tmin, tmax) (1), certainly outside
// [tmin, tmax] (0), or in doubt (-1: a possible range end, or no usable enclosure).
int in_range(const Iv& t, const Ray<float>& ray) {
  const double tmin = ray.tmin, tmax = ray.tmax;
  const bool unbounded = std::isinf(ray.tmax);
  if (!t.finite() || t.lo > t.hi) return -1;
  if (t.hi < tmin || (!unbounded && t.lo > tmax)) return 0;
  return t.lo > tmin && (unbounded || t.hi < tmax) ? 1 : -1;
}

// The interval filters' answer from their certain hits: the first one, certainly before the
// other, with its t rounding to one float32 when kT32 is asked; no hit is a miss.
FilterResult first_hit(const Iv* hits, int nhits, unsigned need, float* t32) {
  if (nhits == 0) return FilterResult::miss;
  Iv t = hits[0];
  if (nhits == 2) {
    if (detail::lt(hits[1], hits[0])) {
      t = hits[1];
    } else if (!detail::lt(hits[0], hits[1])) {
      return FilterResult::unsure;
    }
  }
  if (need & kT32) {
    if (!detail::one_f32(t)) return FilterResult::unsure;
    *t32 = static_cast<float>(t.lo);
  }
  return FilterResult::hit;
}

// Mirrors solve() for the non-degenerate case: answers only a miss or an interior hit whose every
// decision is certain (u, v strictly inside or certainly outside [0,1], t strictly inside or
// certainly outside the range, distinct roots) and whose t rounds to one float32.
FilterResult patch_filter(const Ray<float>& ray, const Patch<float>& p, unsigned need, float* t32) {
  const Vi o = vi(ray.o), d = vi(ray.d);
  const Vi p00 = vi(p.p00), p10 = vi(p.p10), p01 = vi(p.p01), p11 = vi(p.p11);
  const Vi a0 = p00 - o, a1 = p10 - p00, b0 = p01 - p00, b1 = (p11 - p10) - (p01 - p00);
  // (a x b).d = a.(b x d): with b0 x d and b1 x d once, the coefficients take two cross
  // products instead of four, and n = B x d below is b0 x d + u (b1 x d) (exact identities, so
  // these enclose the same reals as solve()'s expressions; exact zeros stay exact zeros).
  const Vi bd0 = cross(b0, d), bd1 = cross(b1, d);
  const Iv c2 = dot(a1, bd1);
  const Iv c1 = dot(a0, bd1) + dot(a1, bd0);
  const Iv c0 = dot(a0, bd0);
  Iv roots[2];
  int nroots = 0;
  const FilterResult r = interval_roots(c2, c1, c0, roots, nroots);
  if (r != FilterResult::hit) return r;
  const Iv dd = dot(d, d);
  Iv hits[2];
  int nhits = 0;
  for (int k = 0; k < nroots; ++k) {
    const Iv u = roots[k];
    if (!u.finite() || u.lo > u.hi) return FilterResult::unsure;
    if (u.hi < 0 || u.lo > 1) continue;
    if (!(u.lo > 0 && u.hi < 1)) return FilterResult::unsure;
    const Vi A = a0 + u * a1, B = b0 + u * b1;
    const Vi n = bd0 + u * bd1, m = cross(A, d);
    const Iv nn = dot(n, n);
    if (!nn.certainly_pos()) return FilterResult::unsure;
    const Iv v = -(dot(m, n) / nn);
    if (!v.finite()) return FilterResult::unsure;
    if (v.hi < 0 || v.lo > 1) continue;
    if (!(v.lo > 0 && v.hi < 1)) return FilterResult::unsure;
    const Iv t = dot(A + v * B, d) / dd;
    const int range = in_range(t, ray);
    if (range < 0) return FilterResult::unsure;
    if (range > 0) hits[nhits++] = t;
  }
  return first_hit(hits, nhits, need, t32);
}

// An axis-aligned height-field cell: p00 = (x0, y0, .), p10 = (x1, y0, .), p01 = (x0, y1, .),
// p11 = (x1, y1, .) with x0 != x1, y0 != y1 (either orientation).
bool is_cell(const Patch<float>& p) {
  const float x0 = p.p00.x, x1 = p.p10.x, y0 = p.p00.y, y1 = p.p01.y;
  return p.p01.x == x0 && p.p11.x == x1 && p.p10.y == y0 && p.p11.y == y1 && x0 != x1 && y0 != y1;
}

// A vertical ray (d = (0, 0, dz)) and an axis-aligned height-field cell (p00 = (x0, y0, h00),
// p10 = (x1, y0, h10), p01 = (x0, y1, h01), p11 = (x1, y1, h11), x0 != x1, y0 != y1): the ray's
// line meets the patch only at u = (ox - x0)/(x1 - x0), v = (oy - y0)/(y1 - y0), at
// t = (z(u, v) - oz)/dz (solve() finds the same single root: c2 = 0, c1 = sx sy dz != 0; see
// docs/oracle-filter.md). So u, v in [0, 1] and on an edge are exact float comparisons, and only t
// needs an enclosure. This decides the rays straight down through cell edges and corners, which
// are `boundary` and so beyond patch_filter. Returns unsure when the ray or the cell is not of
// this kind, when t is too close to tmin or tmax, or when t does not round to one float32.
FilterResult vertical_cell(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  if (ray.d.x != 0 || ray.d.y != 0) return FilterResult::unsure;
  if (!is_cell(p)) return FilterResult::unsure;
  const float x0 = p.p00.x, x1 = p.p10.x, y0 = p.p00.y, y1 = p.p01.y;
  const float ox = ray.o.x, oy = ray.o.y;
  if (ox < std::min(x0, x1) || ox > std::max(x0, x1) || oy < std::min(y0, y1) || oy > std::max(y0, y1))
    return FilterResult::miss;
  const bool on_edge = ox == x0 || ox == x1 || oy == y0 || oy == y1;
  // u and v: exact at 0 and 1, enclosed elsewhere.
  auto param = [](float o, float a, float b) {
    if (o == a) return Iv::point(0);
    if (o == b) return Iv::point(1);
    return (Iv::point(o) - Iv::point(a)) / (Iv::point(b) - Iv::point(a));
  };
  const Iv u = param(ox, x0, x1), v = param(oy, y0, y1);
  const Iv h00 = Iv::point(p.p00.z), h10 = Iv::point(p.p10.z), h01 = Iv::point(p.p01.z), h11 = Iv::point(p.p11.z);
  // z = h00 + u (h10 - h00) + v (h01 - h00) + u v (h11 - h10 - h01 + h00); a zero u or v drops its
  // terms exactly (a product with an exact 0 is an exact 0).
  const Iv z = ((h00 + u * (h10 - h00)) + v * (h01 - h00)) + (u * v) * ((h11 - h10) - (h01 - h00));
  const Iv t = (z - Iv::point(ray.o.z)) / Iv::point(ray.d.z);
  if (!t.finite()) return FilterResult::unsure;
  const double tmin = ray.tmin, tmax = ray.tmax;
  const bool unbounded = std::isinf(ray.tmax);
  if (t.hi < tmin || (!unbounded && t.lo > tmax)) return FilterResult::miss;
  if (!(t.lo > tmin && (unbounded || t.hi < tmax))) return FilterResult::unsure;
  if (need & kT32) {
    if (!detail::one_f32(t)) return FilterResult::unsure;
    ans.t32 = static_cast<float>(t.lo);
  }
  ans.cls = on_edge ? Class::boundary : Class::interior;
  return FilterResult::hit;
}

// The interval filter of a height-field cell, on the exact stage's quadratic in t (below):
// f(t) = A t^2 + B t + C, u = (U0 + t dx) / sx, v = (V0 + t dy) / sy. The same certainties as
// patch_filter (docs/oracle-exact.md, "The filters") on a third of its interval operations: the
// coefficients from the cell's leaves, and u and v linear in the root instead of the v-line's
// cross products. Answers only a miss or an interior hit whose every decision is certain and whose
// t rounds to one float32; unsure for anything else (then patch_filter tries its own form).
FilterResult cell_filter(const Ray<float>& ray, const Patch<float>& p, unsigned need, float* t32) {
  using P = Iv;
  const Iv ox = P::point(ray.o.x), oy = P::point(ray.o.y), dx = P::point(ray.d.x), dy = P::point(ray.d.y),
           dz = P::point(ray.d.z);
  const Iv x0 = P::point(p.p00.x), x1 = P::point(p.p10.x), y0 = P::point(p.p00.y), y1 = P::point(p.p01.y);
  const Iv h00 = P::point(p.p00.z);
  const Iv sx = x1 - x0, sy = y1 - y0, U0 = ox - x0, V0 = oy - y0, U1 = ox - x1, V1 = oy - y1;
  const Iv W0 = P::point(ray.o.z) - h00, g1 = P::point(p.p10.z) - h00, g2 = P::point(p.p01.z) - h00;
  const Iv k = (P::point(p.p11.z) - P::point(p.p10.z)) - g2;
  const Iv sxsy = sx * sy, g1sy = g1 * sy, g2sx = g2 * sx;
  const Iv A = -((k * dx) * dy);
  const Iv B = ((sxsy * dz - g1sy * dx) - g2sx * dy) - k * (U0 * dy + V0 * dx);
  const Iv C = ((sxsy * W0 - g1sy * U0) - g2sx * V0) - k * (U0 * V0);
  Iv roots[2];
  int nroots = 0;
  const FilterResult r = interval_roots(A, B, C, roots, nroots);
  if (r != FilterResult::hit) return r;
  // u in (0, 1) is sx (U0 + t dx) > 0 and sx (U1 + t dx) < 0, U1 = ox - x1; the signs of sx and sy
  // are exact float comparisons.
  const bool flip_u = p.p10.x < p.p00.x, flip_v = p.p01.y < p.p00.y;
  Iv hits[2];
  int nhits = 0;
  for (int i = 0; i < nroots; ++i) {
    const Iv t = roots[i];
    const int range = in_range(t, ray);
    if (range < 0) return FilterResult::unsure;
    if (range == 0) continue;
    Iv ua = U0 + t * dx, ub = U1 + t * dx, va = V0 + t * dy, vb = V1 + t * dy;
    if (flip_u) ua = -ua, ub = -ub;
    if (flip_v) va = -va, vb = -vb;
    if (ua.certainly_neg() || ub.certainly_pos() || va.certainly_neg() || vb.certainly_pos()) continue;
    if (!(ua.certainly_pos() && ub.certainly_neg() && va.certainly_pos() && vb.certainly_neg()))
      return FilterResult::unsure;
    hits[nhits++] = t;
  }
  return first_hit(hits, nhits, need, t32);
}

// ---- the bracketing stage of a height-field cell ----------------------------------------------
//
// The cell's quadratic f(t) = A t^2 + B t + C (the exact stage's, below) in plain double, each
// quantity beside its magnitude sum, and every decision a sign test with the error lemma's bound
// (docs/oracle-filter.md, "The bracketing stage (patch cells)"): the estimated roots are rounded to
// float32, and f certainly changes sign between the two midpoints around that float, so the root
// lies strictly between them and rounds to it; u and v are linear in t, so they lie strictly inside
// (0, 1) on the whole bracket when they do at its two ends; the bracket inside [tmin, tmax] puts the
// root strictly inside the range. A miss or an interior hit, as cell_filter answers, on a third of
// its operations and no interval arithmetic; unsure otherwise (cell_filter then tries).

// A computed value and its magnitude sum as one pair of double lanes (lane 0 the value, lane 1 the
// magnitude sum; GCC/Clang vector_size, plain IEEE operations lane by lane), as the triangle
// filter computes its quantities: one instruction per operation for both.
typedef double CellLanes __attribute__((vector_size(16)));
typedef std::int64_t CellLaneBits __attribute__((vector_size(16)));
struct CM {
  CellLanes x;
  double v() const { return x[0]; }
  double m() const { return x[1]; }
};
inline CM cm_leaf(double x) {  // {x, |x|}
  const CellLanes p = {x, x};
  return {CellLanes(CellLaneBits(p) & CellLaneBits{-1, INT64_MAX})};
}
inline CM cm_neg(CM a) { return {CellLanes(CellLaneBits(a.x) ^ CellLaneBits{INT64_MIN, 0})}; }  // exact
inline CM operator*(CM a, CM b) { return {a.x * b.x}; }
inline CM operator+(CM a, CM b) { return {a.x + b.x}; }
inline CM operator-(CM a, CM b) { return a + cm_neg(b); }  // x + -y is x - y, exactly
// The sign of the exact value when the computed one is beyond its bound fl(c P^), else 0.
inline int cm_sign(CM a, double c) {
  const double e = c * a.m();
  return int(a.v() > e) - int(a.v() < -e);
}

enum class RootVerdict { hit, nonhit, unsure };

// Its helpers are always inlined into cell_bracket: the calls were a few percent of its time.
struct CellQuadratic {
  CM A, B, C;              // f = A t^2 + B t + C (A with its sign: -k dx dy)
  CM U0, U1, V0, V1;       // u's and v's numerators at t = 0, signs of sx, sy folded in
  CM dx, dy;               // likewise folded
  // f at the double m by Horner, (A m + B) m + C: 10 roundings on B's monomials, the sign test's
  // bound c_9.
  [[gnu::always_inline]] int f_sign(double m) const {
    const CM mm = cm_leaf(m);
    return cm_sign((A * mm + B) * mm + C, detail::err_coeff(9));
  }
  // A root certainly strictly between the doubles lo < hi (f certainly of opposite signs at both
  // ends): whether it is a hit (strictly inside the range and the cell), certainly not one, or in
  // doubt. U0 + m dx: 2 roundings per monomial, the sign test's bound c_1.
  [[gnu::always_inline]] RootVerdict classify(double lo, double hi, const Ray<float>& ray) const {
    if (hi <= ray.tmin || lo >= ray.tmax) return RootVerdict::nonhit;
    const bool in_range = lo >= ray.tmin && hi <= ray.tmax;
    const double c = detail::err_coeff(1);
    const CM ml = cm_leaf(lo), mh = cm_leaf(hi);
    const CM xl = ml * dx, xh = mh * dx, yl = ml * dy, yh = mh * dy;
    const int ua0 = cm_sign(U0 + xl, c), ua1 = cm_sign(U0 + xh, c), ub0 = cm_sign(U1 + xl, c),
              ub1 = cm_sign(U1 + xh, c);
    const int va0 = cm_sign(V0 + yl, c), va1 = cm_sign(V0 + yh, c), vb0 = cm_sign(V1 + yl, c),
              vb1 = cm_sign(V1 + yh, c);
    // u < 0 (or > 1) on the whole bracket, likewise v: the root is off the cell.
    if ((ua0 < 0 && ua1 < 0) || (ub0 > 0 && ub1 > 0) || (va0 < 0 && va1 < 0) || (vb0 > 0 && vb1 > 0))
      return RootVerdict::nonhit;
    const bool inside = ua0 > 0 && ua1 > 0 && ub0 < 0 && ub1 < 0 && va0 > 0 && va1 > 0 && vb0 < 0 && vb1 < 0;
    return in_range && inside ? RootVerdict::hit : RootVerdict::unsure;
  }
};

// The bracket [lo, hi] around the float32 nearest to the estimate r: the midpoints with its
// neighbours (exact doubles); false when r rounds to no finite float with finite neighbours.
struct Bracket {
  double r;  // the estimate
  float f;
  double lo, hi;
  int slo, shi;  // f's certain signs at the ends (0: in doubt)
  bool ok() const { return slo != 0 && shi == -slo; }
};
[[gnu::always_inline]] inline bool bracket_of(double r, const CellQuadratic& q, Bracket& b) {
  b.r = r;
  b.f = static_cast<float>(r);
  if (!(std::fabs(b.f) < std::numeric_limits<float>::max())) return false;
  b.lo = (double(b.f) + double(detail::float_down(b.f))) / 2;
  b.hi = (double(b.f) + double(detail::float_up(b.f))) / 2;
  b.slo = q.f_sign(b.lo);
  b.shi = q.f_sign(b.hi);
  return b.ok();
}

FilterResult cell_bracket(const Ray<float>& ray, const Patch<float>& p, unsigned need, float* t32) {
  const double ox = ray.o.x, oy = ray.o.y, oz = ray.o.z;
  const double x0 = p.p00.x, x1 = p.p10.x, y0 = p.p00.y, y1 = p.p01.y, h00 = p.p00.z;
  CellQuadratic q;
  // Leaves: differences of two floats, one rounding each; the direction exact.
  const CM dx = cm_leaf(ray.d.x), dy = cm_leaf(ray.d.y), dz = cm_leaf(ray.d.z);
  const CM sx = cm_leaf(x1 - x0), sy = cm_leaf(y1 - y0), U0 = cm_leaf(ox - x0), V0 = cm_leaf(oy - y0);
  const CM W0 = cm_leaf(oz - h00), g1 = cm_leaf(double(p.p10.z) - h00), g2 = cm_leaf(double(p.p01.z) - h00);
  const CM e = cm_leaf(double(p.p11.z) - p.p10.z);
  const CM k = e - g2;  // h11 - h10 - h01 + h00
  const CM sxsy = sx * sy, g1sy = g1 * sy, g2sx = g2 * sx;
  // A = -k dx dy (4 roundings per monomial), B (7), C (8): the forms of the exact stage.
  q.A = cm_neg((k * dx) * dy);
  q.B = ((sxsy * dz - g1sy * dx) - g2sx * dy) - k * (U0 * dy + V0 * dx);
  q.C = ((sxsy * W0 - g1sy * U0) - g2sx * V0) - k * (U0 * V0);
  // u in (0, 1) is sx U > 0 and sx (U - sx) < 0 with U = U0 + t dx, U - sx = U1 + t dx
  // (U1 = ox - x1); the signs of sx and sy are exact float comparisons, folded in exactly.
  const bool flip_u = x1 < x0, flip_v = y1 < y0;
  const CM U1 = cm_leaf(ox - x1), V1 = cm_leaf(oy - y1);
  q.U0 = flip_u ? cm_neg(U0) : U0, q.U1 = flip_u ? cm_neg(U1) : U1, q.dx = flip_u ? cm_neg(dx) : dx;
  q.V0 = flip_v ? cm_neg(V0) : V0, q.V1 = flip_v ? cm_neg(V1) : V1, q.dy = flip_v ? cm_neg(dy) : dy;
  const double a = q.A.v(), b = q.B.v(), c = q.C.v();
  // A exactly zero: its magnitude sum zero (a zero factor in every monomial), or k computed as 0
  // from two exact differences (a planar cell). Then f is linear and has at most one root.
  double s;
  const bool linear =
      q.A.m() == 0 || (k.v() == 0 && detail::exact_sum(p.p11.z, -double(p.p10.z), &s) &&
                       detail::exact_sum(p.p01.z, -h00, &s));
  Bracket br[2];
  int nb = 0;
  if (linear) {
    if (!bracket_of(-c / b, q, br[0])) return FilterResult::unsure;  // b = 0 included
    nb = 1;
  } else {
    const double D = b * b - 4 * a * c;
    if (!(D >= 0)) return FilterResult::unsure;  // no real root, or a tangent: cell_filter's
    const double sq = std::sqrt(D);
    const double qq = -(b + std::copysign(sq, b)) / 2;
    double r1 = qq / a, r2 = qq != 0 ? c / qq : r1;
    if (r2 < r1) std::swap(r1, r2);
    // Two sign changes of a polynomial of degree at most 2: both roots, one in each bracket.
    if (!bracket_of(r1, q, br[0]) || !bracket_of(r2, q, br[1]) || !(br[0].hi <= br[1].lo))
      return FilterResult::unsure;
    nb = 2;
  }
  for (int i = 0; i < nb; ++i) {
    RootVerdict v = q.classify(br[i].lo, br[i].hi, ray);
    if (v == RootVerdict::unsure) {
      // A root near an edge (or a range end) within the float's bracket: a bracket 2^-36 of the
      // estimate wide, inside the first one and certain the same way, holds the same root (the
      // only one between lo and hi) and settles most of them.
      const Bracket& w = br[i];
      const double half = std::fabs(w.r) * 0x1p-36;
      const double lo = std::max(w.lo, w.r - half), hi = std::min(w.hi, w.r + half);
      if (lo < hi && q.f_sign(lo) == w.slo && q.f_sign(hi) == w.shi) v = q.classify(lo, hi, ray);
    }
    if (v == RootVerdict::unsure) return FilterResult::unsure;
    if (v == RootVerdict::nonhit) continue;
    // A hit, the first one: every root is bracketed, and the earlier ones are not hits.
    if (br[i].f == 0) return FilterResult::unsure;  // -0 or +0: the sign of a tiny root
    if (need & kT32) *t32 = br[i].f;
    return FilterResult::hit;
  }
  return FilterResult::miss;  // every root bracketed, none a hit
}

// The ray's line certainly misses the convex hull of the four corners (which holds the patch): some
// plane through the line has every corner strictly on one side. Seen along d, the corners are
// points q_i around the line's point, and such a plane exists exactly when the line misses the
// hull; turned about the line until it meets a corner q_i, the plane has the other three strictly
// on one side (in general position), which is the sign of det(d, q_i, q_j) for each j, certain.
// A corner on the line makes its determinants zero, so it never passes. det = d . (q_i x q_j),
// q = p - o one rounding per coordinate: 7 roundings per monomial, the sign test's bound c_6
// (docs/oracle-filter.md, "The hull test (patches)"). Decides most misses of patches with a far
// corner (the campaign's bits family), whose bounding box holds the ray and whose interval filter
// is in doubt.
bool certainly_misses_hull(const Ray<float>& ray, const Patch<float>& p) {
  const vec3<float>* c[4] = {&p.p00, &p.p10, &p.p01, &p.p11};
  CM q[4][3];
  for (int i = 0; i < 4; ++i)
    for (int a = 0; a < 3; ++a) q[i][a] = cm_leaf(double((*c[i])[a]) - ray.o[a]);
  const CM dx = cm_leaf(ray.d.x), dy = cm_leaf(ray.d.y), dz = cm_leaf(ray.d.z);
  int s[4][4] = {};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const CM* a = q[i];
      const CM* b = q[j];
      const CM det = (dx * (a[1] * b[2] - a[2] * b[1]) + dy * (a[2] * b[0] - a[0] * b[2])) +
                     dz * (a[0] * b[1] - a[1] * b[0]);
      s[i][j] = cm_sign(det, detail::err_coeff(6));
      s[j][i] = -s[i][j];
    }
  for (int i = 0; i < 4; ++i) {
    int sum = 0;
    for (int j = 0; j < 4; ++j) sum += s[i][j];
    if (sum == 3 || sum == -3) return true;
  }
  return false;
}

// A filter's verdict into ans: a miss, or a hit (t32 and the class already set); false when unsure.
bool decided(FilterResult r, Answer& ans) {
  if (r == FilterResult::unsure) return false;
  if (r == FilterResult::miss) {
    ans.cls = Class::miss;
    ans.t32 = 0;
  }
  return true;
}

// ---- the exact stage for height-field cells ---------------------------------------------------
//
// A cell p00 = (x0, y0, h00), p10 = (x1, y0, h10), p01 = (x0, y1, h01), p11 = (x1, y1, h11) with
// x0 != x1, y0 != y1 maps (u, v) to (x0 + u sx, y0 + v sy) one to one, so the ray's points on the
// patch are those with (x, y) in the rectangle and z = h(u, v), u = (o.x + t d.x - x0) / sx,
// v = (o.y + t d.y - y0) / sy. Multiplied by sx sy that is one quadratic in t,
//   f(t) = sx sy (oz - h00 + t dz) - g1 sy U(t) - g2 sx V(t) - k U(t) V(t) = A t^2 + B t + C,
// U(t) = U0 + t dx, V(t) = V0 + t dy, g1 = h10 - h00, g2 = h01 - h00, k = h11 - h10 - h01 + h00,
// whose coefficients are exact expansions (the inputs are floats). Its roots are the hits solve()
// finds (u and t are related linearly when dx != 0; otherwise u is constant along the ray and the
// quadratic in t is linear), a double root is solve()'s tangent. Every decision (roots against
// tmin, tmax, u and v against 0 and 1, the midpoints for the rounding) is the exact sign of
// alpha + beta t for expansions alpha, beta, reduced to signs of expansions. f identically zero
// (the ray along a line of the surface) is left to solve().
using Ex = detail::Expansion<64>;

// t = (P + s sqrt(D)) / Q with Q > 0 (s = 0 for a rational root).
struct QuadRoot {
  Ex P, Q, D;
  int s = 0;
  // sign(alpha + beta t) = sign(alpha Q + beta P + s beta sqrt(D)); `full` when an expansion overflowed.
  int sign_of(const Ex& alpha, const Ex& beta, bool& full) const {
    Ex L = alpha.times(Q);
    L.add(beta.times(P));
    full = full || L.full;
    const int sl = L.sign(), sm = s * beta.sign();
    if (s == 0 || sm == 0 || D.zero()) return sl;
    if (sl >= 0 && sm > 0) return 1;
    if (sl <= 0 && sm < 0) return -1;
    Ex L2 = L.times(L), M2D = beta.times(beta).times(D);
    L2.sub(M2D);
    full = full || L2.full || M2D.full;
    return sl * L2.sign();  // |L| against |beta| sqrt(D)
  }
};

// The float (or double) nearest to alpha0 + beta0 t, divided by the positive expansion `scale`
// (1 for t itself, |sx| for u...), by comparisons with the midpoints of the neighbours of `est`.
// sign(x - m) for x = (alpha0 + beta0 t) / scale is sign(alpha0 - m scale + beta0 t).
template <class F>
bool round_linear(const QuadRoot& r, const Ex& alpha0, const Ex& beta0, const Ex& scale, double est, F& out) {
  constexpr bool is_float = std::is_same<F, float>::value;
  if (!(std::fabs(est) < (is_float ? 0x1p127 : 0x1p400)) || (!is_float && est != 0 && std::fabs(est) < 0x1p-400))
    return false;
  bool full = false;
  auto cmp = [&](double m, double h) {
    Ex a = alpha0;
    a.sub(scale.scaled(m));
    if (h != 0) a.sub(scale.scaled(h));
    full = full || a.full;
    return r.sign_of(a, beta0, full);
  };
  F f = static_cast<F>(est);
  for (int step = 0; step < 6; ++step) {
    F up, dn;
    double mu, hu, md, hd;
    if constexpr (is_float) {
      up = detail::float_up(f), dn = detail::float_down(f);
      mu = (double(f) + double(up)) / 2, md = (double(f) + double(dn)) / 2, hu = hd = 0;
    } else {
      up = detail::up(f), dn = detail::down(f);
      mu = md = f, hu = (up - f) / 2, hd = (dn - f) / 2;
    }
    const int cu = cmp(mu, hu);
    if (cu > 0) {
      f = up;
      continue;
    }
    const int cd = cmp(md, hd);
    if (cd < 0) {
      f = dn;
      continue;
    }
    if (full) return false;
    const bool even = is_float ? (detail::float_bits_of(float(f)) & 1u) == 0 : (detail::double_bits_of(double(f)) & 1u) == 0;
    if (cu == 0 && !even) f = up;
    if (cd == 0 && !even) f = dn;
    if (f == F(0)) {
      const int c0 = cmp(0, 0);
      if (full) return false;
      f = c0 < 0 ? -F(0) : F(0);
    }
    out = f;
    return std::isfinite(f);
  }
  return false;
}

bool cell_exact_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  if (!is_cell(p)) return false;
  const float x0 = p.p00.x, x1 = p.p10.x, y0 = p.p00.y, y1 = p.p01.y;
  const Ex sx = Ex::sum(x1, -double(x0)), sy = Ex::sum(y1, -double(y0));
  const Ex U0 = Ex::sum(ray.o.x, -double(x0)), V0 = Ex::sum(ray.o.y, -double(y0));
  const Ex W0 = Ex::sum(ray.o.z, -double(p.p00.z));
  const Ex g1 = Ex::sum(p.p10.z, -double(p.p00.z)), g2 = Ex::sum(p.p01.z, -double(p.p00.z));
  Ex k = Ex::sum(p.p11.z, -double(p.p10.z));
  k.add(Ex::sum(p.p00.z, -double(p.p01.z)));
  const Ex dx(ray.d.x), dy(ray.d.y), dz(ray.d.z);
  const Ex sxsy = sx.times(sy), g1sy = g1.times(sy), g2sx = g2.times(sx);
  // A = -k dx dy;  B = sx sy dz - g1 sy dx - g2 sx dy - k (U0 dy + V0 dx);
  // C = sx sy W0 - g1 sy U0 - g2 sx V0 - k U0 V0.
  Ex A = k.scaled(ray.d.x).scaled(ray.d.y).negated();
  Ex B = sxsy.scaled(ray.d.z);
  B.sub(g1sy.scaled(ray.d.x));
  B.sub(g2sx.scaled(ray.d.y));
  Ex cross = U0.scaled(ray.d.y);
  cross.add(V0.scaled(ray.d.x));
  B.sub(k.times(cross));
  Ex C = sxsy.times(W0);
  C.sub(g1sy.times(U0));
  C.sub(g2sx.times(V0));
  C.sub(k.times(U0.times(V0)));
  if (A.full || B.full || C.full) return false;
  if (A.zero() && B.zero() && C.zero()) {
    // f == 0: the ray lies on the extended surface. A planar cell (k = 0): in its plane, which
    // solve() and flat_case() call degenerate whatever the range; a ray along a straight line of
    // a curved cell is left to solve().
    if (!k.zero()) return false;
    ans.cls = Class::degenerate;
    return true;
  }
  QuadRoot roots[2];
  int nroots = 0;
  bool tangent = false;
  if (A.zero()) {
    if (B.zero()) {  // a non-zero constant: no root
      ans.cls = Class::miss;
      return true;
    }
    QuadRoot r;  // t = -C / B
    r.P = B.sign() > 0 ? C.negated() : C;
    r.Q = B.sign() > 0 ? B : B.negated();
    roots[nroots++] = r;
  } else {
    if (A.sign() < 0) A = A.negated(), B = B.negated(), C = C.negated();
    Ex D = B.times(B);
    D.sub(A.times(C).scaled(4));
    if (D.full) return false;
    if (D.sign() < 0) {
      ans.cls = Class::miss;
      return true;
    }
    tangent = D.zero();
    for (int s : {-1, 1}) {  // t = (-B -+ sqrt(D)) / (2A), the smaller first
      QuadRoot r;
      r.P = B.negated();
      r.Q = A.scaled(2);
      r.D = D;
      r.s = tangent ? 0 : s;
      roots[nroots++] = r;
      if (tangent) break;
    }
  }
  const double a = A.estimate(), b = B.estimate(), c = C.estimate();
  const bool unbounded = std::isinf(ray.tmax);
  const Ex one(1.0), neg_tmin(-double(ray.tmin)), neg_tmax(unbounded ? 0.0 : -double(ray.tmax));
  const int ssx = sx.sign(), ssy = sy.sign();
  Ex U0m = U0, V0m = V0;  // U - sx, V - sy: u - 1, v - 1 times sx, sy
  U0m.sub(sx);
  V0m.sub(sy);
  const Ex absx = ssx > 0 ? sx : sx.negated(), absy = ssy > 0 ? sy : sy.negated();
  for (int i = 0; i < nroots; ++i) {
    const QuadRoot& r = roots[i];
    bool full = false;
    const int lo = r.sign_of(neg_tmin, one, full);
    const int hi = unbounded ? -1 : r.sign_of(neg_tmax, one, full);
    const int u0 = ssx * r.sign_of(U0, dx, full), u1 = ssx * r.sign_of(U0m, dx, full);
    const int v0 = ssy * r.sign_of(V0, dy, full), v1 = ssy * r.sign_of(V0m, dy, full);
    if (full) return false;
    if (lo < 0 || hi > 0 || u0 < 0 || u1 > 0 || v0 < 0 || v1 > 0) continue;
    const bool on_edge = u0 == 0 || u1 == 0 || v0 == 0 || v1 == 0;
    ans.cls = (tangent || on_edge || lo == 0 || hi == 0) ? Class::boundary : Class::interior;
    // Estimates for the rounding: the root (cancellation-free form), then u and v from it.
    double t_est;
    if (A.zero()) {
      t_est = -c / b;
    } else {
      const double sq = std::sqrt(std::max(0.0, b * b - 4 * a * c));
      const double q = -(b + std::copysign(sq, b)) / 2;
      const double r1 = q / a, r2 = q != 0 ? c / q : r1;
      t_est = (i == 0 || tangent) ? std::min(r1, r2) : std::max(r1, r2);
    }
    const double u_est = (U0.estimate() + t_est * ray.d.x) / sx.estimate();
    const double v_est = (V0.estimate() + t_est * ray.d.y) / sy.estimate();
    // u = (U0 + t dx) / sx: with |sx| as the positive scale, the signs of sx folded into alpha, beta.
    const Ex U0s = ssx > 0 ? U0 : U0.negated(), dxs = ssx > 0 ? dx : dx.negated();
    const Ex V0s = ssy > 0 ? V0 : V0.negated(), dys = ssy > 0 ? dy : dy.negated();
    const Ex zero{};
    if ((need & kT32) && !round_linear(r, zero, one, one, t_est, ans.t32)) return false;
    if ((need & kUV32) &&
        !(round_linear(r, U0s, dxs, absx, u_est, ans.u32) && round_linear(r, V0s, dys, absy, v_est, ans.v32)))
      return false;
    if ((need & kF64) && !(round_linear(r, zero, one, one, t_est, ans.t64) &&
                           round_linear(r, U0s, dxs, absx, u_est, ans.u64) &&
                           round_linear(r, V0s, dys, absy, v_est, ans.v64)))
      return false;
    return true;
  }
  ans.cls = Class::miss;
  return true;
}

// ---- the small-grid stage for height-field cells ----------------------------------------------
//
// The exact stage's decisions in plain doubles, when they are exact there: every geometric input
// (o, d and the cell's x0, x1, y0, y1 and heights; not tmin, tmax) an integer multiple of 2^lo
// below 2^(lo + kCellGridBits) in magnitude. In units of 2^lo (docs/oracle-filter.md, "The
// small-grid stage (patch cells)") the leaves are below 2^12, k below 2^13, A, B, C below 2^39, so
// they are exact; D = B^2 - 4AC (below 2^77) is an exact expansion. A rational root t = N / Q
// (Q > 0) has N below 2^40 and Q below 2^36, and each decision is the sign of an exact double: of
// fma(-tmin, Q, N) for the range, of U0 Q + dx N (below 2^52) for u against 0, and likewise for
// u against 1 and v. D > 0 not a perfect square: the roots are irrational, passed on (the exact
// stage decides them); they cannot lie on an edge unless dx or dy is 0, nor at tmin or tmax.
// Decides the rays exactly through cell edges and corners and the rays in a flat cell's plane
// (the benchmark's edges, vertices and grazing families), all kT32 or class only.
constexpr int kCellGridBits = 11;

bool cell_grid_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  if ((need & (kUV32 | kF64)) || !is_cell(p)) return false;
  const float in[14] = {ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, p.p00.x,
                        p.p10.x, p.p00.y, p.p01.y, p.p00.z, p.p10.z, p.p01.z, p.p11.z};
  float m = 0;
  for (float x : in) m = std::max(m, std::fabs(x));  // > 0: d != 0
  const double c = detail::grid_rounder(m, kCellGridBits);
  bool on = true;
  for (float x : in) on &= (double(x) + c) - c == double(x);
  if (!on) return false;
  const int lo = std::ilogb(c) - 52;  // c = 1.5 2^(52 + lo)
  const double ox = ray.o.x, oy = ray.o.y, dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
  const double x0 = p.p00.x, x1 = p.p10.x, y0 = p.p00.y, y1 = p.p01.y, h00 = p.p00.z;
  const double sx = x1 - x0, sy = y1 - y0, U0 = ox - x0, V0 = oy - y0, U1 = ox - x1, V1 = oy - y1;
  const double W0 = double(ray.o.z) - h00, g1 = double(p.p10.z) - h00, g2 = double(p.p01.z) - h00;
  const double k = (double(p.p11.z) - p.p10.z) - (double(p.p01.z) - h00);
  const double sxsy = sx * sy, g1sy = g1 * sy, g2sx = g2 * sx;
  double A = -(k * dx) * dy;
  double B = ((sxsy * dz - g1sy * dx) - g2sx * dy) - k * (U0 * dy + V0 * dx);
  double C = ((sxsy * W0 - g1sy * U0) - g2sx * V0) - k * (U0 * V0);
  if (A == 0 && B == 0) {
    if (C != 0) {
      ans.cls = Class::miss;  // a non-zero constant: no root
      return true;
    }
    if (k != 0) return false;  // a ray along a straight line of a curved cell: left to solve()
    ans.cls = Class::degenerate;  // in a planar cell's plane (as solve() and flat_case())
    return true;
  }
  struct Root {
    double N, Q;  // t = N / Q, Q > 0
  };
  Root roots[2];
  int nroots = 0;
  bool tangent = false;
  if (A == 0) {
    roots[nroots++] = {B > 0 ? -C : C, std::fabs(B)};
  } else {
    if (A < 0) A = -A, B = -B, C = -C;
    using Ex = detail::Expansion<8>;
    Ex D = Ex::product(B, B);
    D.sub(Ex::product(A, C).scaled(4));
    if (D.sign() < 0) {
      ans.cls = Class::miss;
      return true;
    }
    tangent = D.zero();
    if (tangent) {
      roots[nroots++] = {-B, 2 * A};
    } else {
      // The only candidate for an exact square root: D is a multiple of 2^(6 lo), so a rational
      // root of it is a multiple of 2^(3 lo), and the estimate is far within half of that.
      const double s = std::ldexp(std::nearbyint(std::ldexp(std::sqrt(D.estimate()), -3 * lo)), 3 * lo);
      D.sub(Ex::product(s, s));
      if (!D.zero() || D.full) return false;  // irrational roots
      roots[nroots++] = {-B - s, 2 * A};
      roots[nroots++] = {-B + s, 2 * A};
    }
  }
  auto sign = [](double x) { return int(x > 0) - int(x < 0); };
  const bool unbounded = std::isinf(ray.tmax);
  const int ssx = sign(sx), ssy = sign(sy);
  for (int i = 0; i < nroots; ++i) {
    const double N = roots[i].N, Q = roots[i].Q;
    const int lo_end = sign(std::fma(-double(ray.tmin), Q, N));  // FMA variant: the exact sign of N - tmin Q
    const int hi_end = unbounded ? -1 : sign(std::fma(-double(ray.tmax), Q, N));
    const int u0 = ssx * sign(U0 * Q + dx * N), u1 = ssx * sign(U1 * Q + dx * N);
    const int v0 = ssy * sign(V0 * Q + dy * N), v1 = ssy * sign(V1 * Q + dy * N);
    if (lo_end < 0 || hi_end > 0 || u0 < 0 || u1 > 0 || v0 < 0 || v1 > 0) continue;
    const bool edge = u0 == 0 || u1 == 0 || v0 == 0 || v1 == 0;
    ans.cls = (tangent || edge || lo_end == 0 || hi_end == 0) ? Class::boundary : Class::interior;
    return !(need & kT32) || detail::round_quotient_f32(N, Q, N / Q, ans.t32);
  }
  ans.cls = Class::miss;
  return true;
}

// Both parametrisations vanish identically: the ray is parallel to the plane of a flat patch, or
// the patch has no area. Decide which (docs/oracle-exact.md).
Answer flat_case(const Vq& o, const Vq& d, const Vq& p00, const Vq& p10, const Vq& p01, const Vq& p11) {
  const Vq e[3] = {p10 - p00, p01 - p00, p11 - p00};
  std::optional<Vq> normal;
  for (int i = 0; i < 3 && !normal; ++i)
    for (int j = i + 1; j < 3 && !normal; ++j) {
      Vq c = cross(e[i], e[j]);
      if (!is_zero(c)) normal = c;
    }
  if (!normal) return make(Class::degenerate);  // every point on one line: no area
  if (sgn(dot(cross(e[0], e[1]), e[2])) != 0 || sgn(dot(*normal, d)) != 0) {
    // Not expected (f = g = 0 implies a flat patch parallel to the ray); stay on the safe side.
    return make(Class::degenerate);
  }
  if (sgn(dot(*normal, o - p00)) != 0) return make(Class::miss);  // parallel, off the plane
  return make(Class::degenerate);                                  // the ray lies in the plane
}

}  // namespace

Answer patch_exact(const Ray<float>& ray, const Patch<float>& p) {
  if (patch_invalid(ray, p)) return make(Class::invalid);
  if (ray.tmin > ray.tmax) return make(Class::miss);
  // Scale the positions by 2^kp and the direction by 2^kd so that every coordinate is an integer
  // (floats are dyadic): u and v do not change, t becomes t * 2^(kp - kd), and the exact
  // arithmetic below works on integers instead of growing dyadic denominators.
  const vec3<float>* pos[5] = {&ray.o, &p.p00, &p.p10, &p.p01, &p.p11};
  int kp = 0;
  for (const vec3<float>* v : pos) kp = std::max(kp, dyadic_exponent(*v));
  const int kd = dyadic_exponent(ray.d);
  const Vq o = scaled(ray.o, kp), d = scaled(ray.d, kd);
  const Vq p00 = scaled(p.p00, kp), p10 = scaled(p.p10, kp), p01 = scaled(p.p01, kp), p11 = scaled(p.p11, kp);
  Range R{pow2(kp - kd) * q_of(ray.tmin), 0, std::isinf(ray.tmax)};
  if (!R.unbounded) R.tmax = pow2(kp - kd) * q_of(ray.tmax);
  const mpq_class tscale = pow2(kd - kp);
  Solved s = solve(o, d, p00, p10, p01, p11, R, tscale);
  if (s.kind == Outcome::identically_zero) {
    // Every v-line is coplanar with the ray: use the u-lines instead, P'(u', v') = P(v', u').
    s = solve(o, d, p00, p01, p10, p11, R, tscale);
    if (s.kind == Outcome::identically_zero) return flat_case(o, d, p00, p10, p01, p11);
    std::swap(s.ans.u32, s.ans.v32);
    std::swap(s.ans.u64, s.ans.v64);
  }
  if (s.kind == Outcome::none) return make(Class::miss);
  return s.ans;
}

Answer patch(const Ray<float>& ray, const Patch<float>& p, unsigned need) {
  detail::count_call();
  if (patch_invalid(ray, p)) {
    Answer a = make(Class::invalid);
    a.filtered = true;
    return a;
  }
  if (ray.tmin > ray.tmax) {
    Answer a = make(Class::miss);
    a.filtered = true;
    return a;
  }
  if (!(need & (kF64 | kUV32))) {
    const bool cell = is_cell(p);
    if (cell) {
      // The cheapest stage first: it decides nearly every cell, misses included, but no vertical
      // ray exactly through an edge (u or v exactly 0 or 1), which vertical_cell decides.
      Answer a;
      a.filtered = true;
      a.cls = Class::interior;
      const bool vertical = ray.d.x == 0 && ray.d.y == 0;
      if (vertical && decided(vertical_cell(ray, p, need, a), a)) return a;
      if (decided(cell_bracket(ray, p, need, &a.t32), a)) return a;
    }
    // The hull test for other patches only: a cell's misses are the bracketing stage's, and what
    // it leaves (edges, tangents, rays in the plane) the hull test does not decide either.
    if (certainly_misses_bounds(ray, p) || (!cell && certainly_misses_hull(ray, p))) {
      Answer a = make(Class::miss);
      a.filtered = true;
      return a;
    }
    // The stages in doubles, cheapest first; each answers only what it proves, so the order
    // changes no answer. For a cell its own interval filter, the vertical rays through its edges
    // and the small grid (rays exactly through edges and corners), which no interval filter can
    // decide; then the general interval filter.
    Answer a;
    a.filtered = true;
    a.cls = Class::interior;  // an interval filter's hit (vertical_cell sets its own class)
    if (cell) {
      if (decided(cell_filter(ray, p, need, &a.t32), a) || decided(vertical_cell(ray, p, need, a), a)) return a;
      a = Answer{};
      a.filtered = true;
      if (cell_grid_stage(ray, p, need, a)) return a;
      a = Answer{};
      a.filtered = true;
      a.cls = Class::interior;
    }
    if (decided(patch_filter(ray, p, need, &a.t32), a)) return a;
    // The same surface with its corners relabelled by a symmetry of the square (u to 1 - u, v to
    // 1 - v, or both): the same class and t, and a root at u = 1 - 2^-100 (a far corner's edge)
    // becomes 2^-100, which an interval tells from 0 where it could not tell the first from 1.
    const Patch<float> flips[3] = {{p.p10, p.p00, p.p11, p.p01}, {p.p01, p.p11, p.p00, p.p10},
                                   {p.p11, p.p01, p.p10, p.p00}};
    for (const Patch<float>& q : flips)
      if (decided(patch_filter(ray, q, need, &a.t32), a)) return a;
  }
  {
    Answer a;
    a.filtered = true;
    if (detail::patch_cell_stage(ray, p, need, a)) {
      detail::count_exact_stage();
      if (!(need & kT32)) a.t32 = 0;
      if (!(need & kUV32)) a.u32 = a.v32 = 0;
      if (!(need & kF64)) a.t64 = a.u64 = a.v64 = 0;
      return a;
    }
  }
  detail::count_fallback();
  Answer a = patch_exact(ray, p);
  if (!(need & kT32)) a.t32 = 0;
  if (!(need & kUV32)) a.u32 = a.v32 = 0;
  if (!(need & kF64)) a.t64 = a.u64 = a.v64 = 0;
  return a;
}

namespace detail {
bool patch_cell_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  return cell_exact_stage(ray, p, need, ans);
}
bool patch_grid_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  return cell_grid_stage(ray, p, need, ans);
}
// A cell filter's verdict as a stage's answer (interior hits and misses only).
static bool filter_stage(FilterResult r, float t32, unsigned need, Answer& ans) {
  switch (r) {
    case FilterResult::miss: ans.cls = Class::miss; return true;
    case FilterResult::hit:
      ans.cls = Class::interior;
      ans.t32 = (need & kT32) ? t32 : 0;
      return true;
    case FilterResult::unsure: break;
  }
  return false;
}
bool patch_cell_filter_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  if ((need & (kUV32 | kF64)) || !is_cell(p)) return false;
  float t32 = 0;
  const FilterResult r = cell_filter(ray, p, need, &t32);
  return filter_stage(r, t32, need, ans);
}
bool patch_hull_stage(const Ray<float>& ray, const Patch<float>& p, Answer& ans) {
  if (!certainly_misses_hull(ray, p)) return false;
  ans.cls = Class::miss;
  return true;
}
bool patch_bracket_stage(const Ray<float>& ray, const Patch<float>& p, unsigned need, Answer& ans) {
  if ((need & (kUV32 | kF64)) || !is_cell(p)) return false;
  float t32 = 0;
  const FilterResult r = cell_bracket(ray, p, need, &t32);
  return filter_stage(r, t32, need, ans);
}
}  // namespace detail

}  // namespace isect::oracle
