// The sphere oracle: exact class and correctly rounded t of the first hit (docs/oracle-exact.md).
//
// With f = o - c, |f + t d|^2 = r^2 is a t^2 + 2 b t + cc = 0, a = d.d, b = f.d, cc = f.f - r^2,
// roots (-b -+ sqrt(D)) / a with D = b^2 - a cc = a r^2 - |f x d|^2 (Lagrange's identity).
// The exact path decides in Q(sqrt D); the filter evaluates the same decisions with intervals.
#include <cmath>

#include "expansion.hpp"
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

// r == 0 is a valid point sphere (documented): the ray touches it at a double root or misses.
bool sphere_invalid(const Ray<float>& ray, const Sphere<float>& s) {
  if (detail::ray_invalid(ray)) return true;
  if (!std::isfinite(s.c.x) || !std::isfinite(s.c.y) || !std::isfinite(s.c.z)) return true;
  return !std::isfinite(s.r) || s.r < 0;
}

Answer make(Class c) {
  Answer a;
  a.cls = c;
  return a;
}

// Only the fields the caller asked for survive (the rest are 0, as oracle.hpp promises).
Answer mask(Answer a, unsigned need) {
  if (!(need & kT32)) a.t32 = 0;
  if (!(need & kF64)) a.t64 = 0;
  a.u32 = a.v32 = 0;
  a.u64 = a.v64 = 0;
  return a;
}

// Certainly below / above tmax (tmax = +inf: always below, never above).
bool lt_tmax(Iv t, double tmax) { return std::isinf(tmax) || t.hi < tmax; }
bool gt_tmax(Iv t, double tmax) { return !std::isinf(tmax) && t.lo > tmax; }

Iv intersect(Iv a, Iv b) { return Iv{a.lo > b.lo ? a.lo : b.lo, a.hi < b.hi ? a.hi : b.hi}; }

enum class FilterResult { miss, hit, tangent, unsure };

// The bounded-error stage (docs/oracle-filter.md, "Sphere filter: the bounded-error stage"): the
// same quantities in plain double arithmetic, each with a bound on its error written in u = 2^-53
// (the constants exceed the proven ones, which covers the rounding of the bounds' own
// evaluation), for inputs of moderate magnitude and tmin >= 0. Certain only for: a miss moving away
// from outside (b > 0, cc > 0), a miss by D < 0, and an interior hit from outside (b < 0, cc > 0,
// D > 0: the near root cc / (sqrt D - b)) or from inside (cc < 0: the far root) strictly inside
// (tmin, tmax) whose enclosure rounds to one float32. Everything else goes to the interval filter.
bool moderate(float x) { return x == 0 || (std::fabs(x) >= 0x1p-40f && std::fabs(x) <= 0x1p40f); }

FilterResult sphere_bounded(const Ray<float>& ray, const Sphere<float>& s, unsigned need, float* t32) {
  constexpr double u = 0x1p-53;
  // The bounds' constants: above the proven 4u, 5u, 2u, 3u, 3u and 3u (plus O(u^2); docs/oracle-filter.md).
  constexpr double kB = 5 * u, kQ = 7 * u, kA = 3 * u, kC = 5 * u, kS = 5 * u, kT = 6 * u;
  bool ok = ray.tmin >= 0 && s.r >= 0x1p-40f && s.r <= 0x1p40f;
  for (int i = 0; i < 3; ++i) ok = ok && moderate(ray.o[i]) && moderate(ray.d[i]) && moderate(s.c[i]);
  if (!ok) return FilterResult::unsure;
  const double fx = double(ray.o.x) - double(s.c.x), fy = double(ray.o.y) - double(s.c.y),
               fz = double(ray.o.z) - double(s.c.z);
  const double dx = ray.d.x, dy = ray.d.y, dz = ray.d.z, r2 = double(s.r) * double(s.r);
  const double bx = fx * dx, by = fy * dy, bz = fz * dz;
  const double b = bx + by + bz;
  const double eb = kB * (std::fabs(bx) + std::fabs(by) + std::fabs(bz));
  const double Q = fx * fx + fy * fy + fz * fz;
  const double cc = Q - r2;
  const double ecc = kQ * Q + u * std::fabs(cc);
  const bool outside = cc - ecc > 0, inside = cc + ecc < 0;
  const bool toward = b + eb < 0, away = b - eb > 0;
  if (outside && away) return FilterResult::miss;  // both roots negative (or none): below tmin >= 0
  if (!(outside && toward) && !(inside && (toward || away))) return FilterResult::unsure;
  const double a = dx * dx + dy * dy + dz * dz;  // squares of floats: exact
  const double ea = kA * a;
  const double p1 = fy * dz, p2 = fz * dy, p3 = fz * dx, p4 = fx * dz, p5 = fx * dy, p6 = fy * dx;
  const double cx = p1 - p2, cy = p3 - p4, cz = p5 - p6;
  const double ex = kC * (std::fabs(p1) + std::fabs(p2)), ey = kC * (std::fabs(p3) + std::fabs(p4)),
               ez = kC * (std::fabs(p5) + std::fabs(p6));
  const double S = cx * cx + cy * cy + cz * cz;
  const double T = a * r2;
  const double D = T - S;
  const double eS = kS * S + 1.01 * (ex * (2 * std::fabs(cx) + ex) + ey * (2 * std::fabs(cy) + ey) +
                                        ez * (2 * std::fabs(cz) + ez));
  const double eD = u * std::fabs(D) + kT * T + eS;
  if (D + eD < 0) return FilterResult::miss;
  if (!(D - eD > 0)) return FilterResult::unsure;
  const double sq = std::sqrt(D);
  const double es = 1.01 * eD / sq + 2 * u * sq;
  // t = num / den with |num~ - num| <= en, |den~ - den| <= ed, den~ - ed > 0:
  // |num~ / den~ - num / den| <= (en + |num~ / den~| ed) / (den~ - ed).
  double num, en, den, ed;
  if (outside || away) {  // outside and toward: cc / (sqrt D - b); inside, away: -cc / (b + sqrt D)
    num = outside ? cc : -cc;
    en = ecc;
    den = outside ? sq - b : b + sq;
    ed = es + eb + 2 * u * den;
  } else {  // inside, toward: (sqrt D - b) / a
    num = sq - b;
    en = es + eb + 2 * u * num;
    den = a;
    ed = ea;
  }
  const double gap = den - ed;
  if (!(gap > 0)) return FilterResult::unsure;
  const double t = num / den;
  const double et = 1.01 * (en + std::fabs(t) * ed) / gap + 2 * u * std::fabs(t);
  const double lo = detail::down(t - et), hi = detail::up(t + et);
  if (!(lo > ray.tmin)) return FilterResult::unsure;
  if (!std::isinf(ray.tmax)) {
    // Beyond tmax: outside, the near root (so both); inside, the far one (the near one is < 0).
    if (lo > ray.tmax) return FilterResult::miss;
    if (!(hi < ray.tmax)) return FilterResult::unsure;
  }
  if (need & kT32) {
    if (!detail::one_f32(Iv{lo, hi})) return FilterResult::unsure;
    *t32 = static_cast<float>(lo);
  }
  return FilterResult::hit;
}

// D = a r^2 - |f x d|^2 again, for a ray whose direction has float32-subnormal components (the
// tangent rays nudged off by one ulp of a zero component): with d = h + l, l those components and
// h the rest (disjoint supports, so |d|^2 = |h|^2 + |l|^2), f x d = X + Y with X = f x h, Y = f x l,
//   D = D(h) + |l|^2 r^2 - 2 X.Y - |Y|^2,
// and when D(h) encloses to the point [0, 0] (an exact tangent of h, docs/oracle-filter.md,
// "Sphere filter: subnormal directions"), D lies in the enclosure of the rest, whose terms are of
// the size of l rather than of d. Otherwise D's enclosure comes back unchanged.
Iv subnormal_split(Iv fx, Iv fy, Iv fz, const vec3<float>& d, Iv r2, Iv D) {
  double h[3], l[3];
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    const bool sub = d[i] != 0 && std::fabs(d[i]) < 0x1p-126f;
    h[i] = sub ? 0.0 : double(d[i]);
    l[i] = sub ? double(d[i]) : 0.0;
    any = any || sub;
  }
  if (!any) return D;
  const Iv hx = Iv::point(h[0]), hy = Iv::point(h[1]), hz = Iv::point(h[2]);
  const Iv xx = fy * hz - fz * hy, xy = fz * hx - fx * hz, xz = fx * hy - fy * hx;
  const Iv Dh = (hx * hx + hy * hy + hz * hz) * r2 - (sqr(xx) + sqr(xy) + sqr(xz));
  if (!Dh.is_zero()) return D;
  const Iv lx = Iv::point(l[0]), ly = Iv::point(l[1]), lz = Iv::point(l[2]);
  const Iv yx = fy * lz - fz * ly, yy = fz * lx - fx * lz, yz = fx * ly - fy * lx;
  const Iv xdoty = xx * yx + xy * yy + xz * yz;
  return (lx * lx + ly * ly + lz * lz) * r2 - (Iv::point(2) * xdoty + (sqr(yx) + sqr(yy) + sqr(yz)));
}

// cc = |o - c|^2 - r^2 to within a few units of 2^-104 |o - c|^2, where the filter's direct sum
// loses everything to cancellation (an origin on or near the surface: self-hits, a camera just
// above a huge ground sphere; docs/oracle-filter.md, "Sphere filter: the near root"): o - c =
// g + e exactly (TwoSum), g_i^2 = p_i + q_i exactly (Dekker), p_1 + p_2 + p_3 - r^2 = s + e_1 + e_2 +
// e_3 exactly (TwoSum; r^2 is exact, a float squared), and the small rest in intervals.
Iv tight_cc(const Ray<float>& ray, const Sphere<float>& s) {
  double g[3], e[3], p[3], q[3];
  for (int i = 0; i < 3; ++i) {
    detail::two_sum(double(ray.o[i]), -double(s.c[i]), g[i], e[i]);
    detail::two_prod(g[i], g[i], p[i], q[i]);
  }
  double s1, e1, s2, e2, s3, e3;
  detail::two_sum(p[0], p[1], s1, e1);
  detail::two_sum(s1, p[2], s2, e2);
  detail::two_sum(s2, -(double(s.r) * double(s.r)), s3, e3);
  Iv rest = Iv::point(e1) + Iv::point(e2) + Iv::point(e3);
  for (int i = 0; i < 3; ++i) {
    const Iv ei = Iv::point(e[i]);
    rest = rest + Iv::point(q[i]) + (Iv::point(2 * g[i]) * ei + sqr(ei));
  }
  if (!std::isfinite(s3)) return Iv{s3, s3};  // an overflow: not finite, the filter gives up
  return Iv::point(s3) + rest;
}

// The double-interval filter: certain only for `miss`, an `interior` hit whose t rounds to one
// float32, and an exact tangent (`tangent`: a boundary hit) strictly inside the range whose t does;
// every other equality (t == tmin/tmax, a tangent not known exactly) is left to the exact path.
FilterResult sphere_filter(const Ray<float>& ray, const Sphere<float>& s, unsigned need, float* t32) {
  const Iv ox = Iv::point(ray.o.x), oy = Iv::point(ray.o.y), oz = Iv::point(ray.o.z);
  const Iv dx = Iv::point(ray.d.x), dy = Iv::point(ray.d.y), dz = Iv::point(ray.d.z);
  const Iv fx = ox - Iv::point(s.c.x), fy = oy - Iv::point(s.c.y), fz = oz - Iv::point(s.c.z);
  const Iv r = Iv::point(s.r);
  const Iv a = dx * dx + dy * dy + dz * dz;
  const Iv b = fx * dx + fy * dy + fz * dz;
  const Iv cx = fy * dz - fz * dy, cy = fz * dx - fx * dz, cz = fx * dy - fy * dx;
  const Iv r2 = sqr(r);
  Iv D = a * r2 - (sqr(cx) + sqr(cy) + sqr(cz));
  if (!D.finite() || !a.certainly_pos()) return FilterResult::unsure;
  if (D.certainly_neg()) return FilterResult::miss;
  if (!D.is_zero() && !D.certainly_pos()) {
    D = subnormal_split(fx, fy, fz, ray.d, r2, D);
    if (!D.finite()) return FilterResult::unsure;
    if (D.certainly_neg()) return FilterResult::miss;
  }
  if (D.is_zero()) {
    // [0, 0] only comes from exact operations (a stepped end is never 0), so D = 0 exactly: a
    // tangent, the one root -b / a, a boundary hit when in [tmin, tmax] (as on the exact path).
    const Iv t = -b / a;
    if (!t.finite()) return FilterResult::unsure;
    if (t.hi < ray.tmin || gt_tmax(t, ray.tmax)) return FilterResult::miss;
    if (!(t.lo > ray.tmin && lt_tmax(t, ray.tmax))) return FilterResult::unsure;
    if (need & kT32) {
      if (!detail::one_f32(t)) return FilterResult::unsure;
      *t32 = static_cast<float>(t.lo);
    }
    return FilterResult::tangent;
  }
  if (!D.certainly_pos()) return FilterResult::unsure;
  const Iv sq = detail::sqrt_iv(D);
  const double tmin = ray.tmin, tmax = ray.tmax;
  // The first root in range from an enclosure of cc. Both the direct formula and the
  // cancellation-free one enclose each root: keep the overlap. The larger root only when the
  // smaller is certainly below tmin.
  auto decide = [&](Iv cc) {
    Iv r1 = (-b - sq) / a;
    if (b.certainly_neg()) r1 = intersect(r1, cc / (sq - b));
    if (!r1.finite() || r1.lo > r1.hi) return FilterResult::unsure;
    Iv t;
    if (r1.hi < tmin) {
      Iv r2 = (-b + sq) / a;
      if (b.certainly_pos()) r2 = intersect(r2, cc / -(b + sq));
      if (!r2.finite() || r2.lo > r2.hi) return FilterResult::unsure;
      if (r2.hi < tmin) return FilterResult::miss;
      if (!(r2.lo > tmin)) return FilterResult::unsure;
      if (gt_tmax(r2, tmax)) return FilterResult::miss;
      if (!lt_tmax(r2, tmax)) return FilterResult::unsure;
      t = r2;
    } else if (r1.lo > tmin) {
      if (gt_tmax(r1, tmax)) return FilterResult::miss;
      if (!lt_tmax(r1, tmax)) return FilterResult::unsure;
      t = r1;
    } else {
      return FilterResult::unsure;
    }
    if (need & kT32) {
      if (!detail::one_f32(t)) return FilterResult::unsure;
      *t32 = static_cast<float>(t.lo);
    }
    return FilterResult::hit;
  };
  const FilterResult first = decide(sqr(fx) + sqr(fy) + sqr(fz) - r2);
  // Only the cancellation-free root uses cc: a second try with the tight cc when b has a sign.
  if (first != FilterResult::unsure || !(b.certainly_pos() || b.certainly_neg())) return first;
  return decide(tight_cc(ray, s));
}

// The exact stage: a, b, cc and D = b^2 - a cc as exact expansions of doubles (expansion.hpp; the
// inputs are floats, f = o - c is two doubles), and every comparison of a root
// t = (-b -+ sqrt(D)) / a (a > 0) with a double m reduced to exact signs: with L = -b - m a,
// t1 - m = (L - sqrt D) / a has the sign of L if L < 0, else of L^2 - D; t2 - m = (L + sqrt D) / a
// that of L if L >= 0 (and D > 0), else of D - L^2. Tangents (D = 0) have the rational root -b / a.
// Decides everything, rounding included (midpoint comparisons); false only when an expansion
// outgrew its capacity or a result lies beyond the float range.
using Ex = detail::Expansion<64>;

struct SphereExact {
  Ex a, b, D;
  bool full() const { return a.full || b.full || D.full; }
  // The sign of root_k - (m + h) (k = 0: the smaller root, 1: the larger; D > 0), or of -b / a -
  // (m + h) for a tangent (D = 0); `full` set when an expansion overflowed.
  int cmp(int k, double m, double h, bool& full_flag) const {
    Ex L = b.negated();
    L.sub(a.scaled(m));
    if (h != 0) L.sub(a.scaled(h));
    int r;
    if (D.zero()) {
      r = L.sign();
    } else {
      const int sl = L.sign();
      if (k == 0 && sl < 0) {
        r = -1;
      } else if (k == 1 && sl >= 0) {
        r = 1;
      } else {
        Ex q = L.times(L);
        q.sub(D);  // L^2 - D
        r = k == 0 ? q.sign() : -q.sign();
        full_flag = full_flag || q.full;
      }
    }
    full_flag = full_flag || L.full;
    return r;
  }
};

// The float nearest to a root, by comparisons with the midpoints of the float neighbours of its
// double estimate (as round_quotient_f32 does for quotients).
bool round_root_f32(const SphereExact& e, int k, double estimate, float& out) {
  if (!(std::fabs(estimate) < 0x1p127)) return false;
  float f = static_cast<float>(estimate);
  bool full = false;
  for (int step = 0; step < 6; ++step) {
    const float up = detail::float_up(f), dn = detail::float_down(f);
    const int cu = e.cmp(k, (double(f) + double(up)) / 2, 0, full);
    if (cu > 0) {
      f = up;
      continue;
    }
    const int cd = e.cmp(k, (double(f) + double(dn)) / 2, 0, full);
    if (cd < 0) {
      f = dn;
      continue;
    }
    if (full) return false;
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    const bool even = (bits & 1u) == 0;
    if (cu == 0 && !even) f = up;
    if (cd == 0 && !even) f = dn;
    if (f == 0.0f) {
      // An exact zero root is +0; a tiny negative one -0 (the GMP path's convention).
      const int c0 = e.cmp(k, 0, 0, full);
      if (full) return false;
      f = c0 < 0 ? -0.0f : 0.0f;
    }
    out = f;
    return std::isfinite(f);
  }
  return false;
}
bool round_root_f64(const SphereExact& e, int k, double q, double& out) {
  if (!(std::fabs(q) < 0x1p400) || (q != 0 && std::fabs(q) < 0x1p-400)) return false;
  bool full = false;
  for (int step = 0; step < 6; ++step) {
    const double up = detail::up(q), dn = detail::down(q);
    const int cu = e.cmp(k, q, (up - q) / 2, full);
    if (cu > 0) {
      q = up;
      continue;
    }
    const int cd = e.cmp(k, q, (dn - q) / 2, full);
    if (cd < 0) {
      q = dn;
      continue;
    }
    if (full) return false;
    std::uint64_t bits;
    std::memcpy(&bits, &q, 8);
    const bool even = (bits & 1u) == 0;
    if (cu == 0 && !even) q = up;
    if (cd == 0 && !even) q = dn;
    if (q == 0) {
      const int c0 = e.cmp(k, 0, 0, full);
      if (full) return false;
      q = c0 < 0 ? -0.0 : 0.0;
    }
    out = q;
    return true;
  }
  return false;
}

bool exact_stage(const Ray<float>& ray, const Sphere<float>& s, unsigned need, Answer& ans) {
  SphereExact e;
  Ex f[3];
  for (int i = 0; i < 3; ++i) f[i] = Ex::sum(ray.o[i], -double(s.c[i]));
  Ex cc = Ex::product(s.r, s.r).negated();  // exact: a product of two floats
  for (int i = 0; i < 3; ++i) {
    e.a.add(Ex(double(ray.d[i]) * double(ray.d[i])));  // exact: a product of two floats
    e.b.add(f[i].scaled(ray.d[i]));
    cc.add(f[i].times(f[i]));
  }
  e.D = e.b.times(e.b);
  e.D.sub(e.a.times(cc));
  bool full = e.full() || cc.full;
  if (full) return false;
  const int sD = e.D.sign();
  if (sD < 0) {
    ans.cls = Class::miss;
    return true;
  }
  const double tmin = ray.tmin;
  const bool unbounded = std::isinf(ray.tmax);
  const double tmax = unbounded ? 0.0 : double(ray.tmax);
  const int nroots = sD == 0 ? 1 : 2;
  const double a_est = e.a.estimate(), b_est = e.b.estimate(), sq = std::sqrt(std::max(0.0, e.D.estimate()));
  for (int k = 0; k < nroots; ++k) {
    const int lo = e.cmp(k, tmin, 0, full);
    const int hi = unbounded ? -1 : e.cmp(k, tmax, 0, full);
    if (full) return false;
    if (lo < 0 || hi > 0) continue;
    // The root's estimate, from the cancellation-free form where the direct one cancels.
    double est = k == 0 ? (-b_est - sq) / a_est : (-b_est + sq) / a_est;
    if (sD != 0) {
      const double qq = -(b_est + std::copysign(sq, b_est));
      if ((k == 0) == (b_est < 0) && qq != 0) est = (cc.estimate()) / qq;
    }
    ans.cls = (sD == 0 || lo == 0 || hi == 0) ? Class::boundary : Class::interior;
    if ((need & kT32) && !round_root_f32(e, k, est, ans.t32)) return false;
    if ((need & kF64) && !round_root_f64(e, k, est, ans.t64)) return false;
    return true;
  }
  ans.cls = Class::miss;
  return true;
}

}  // namespace

Answer sphere_exact(const Ray<float>& ray, const Sphere<float>& s) {
  if (sphere_invalid(ray, s)) return make(Class::invalid);
  if (ray.tmin > ray.tmax) return make(Class::miss);
  const mpq_class fx = q_of(ray.o.x) - q_of(s.c.x), fy = q_of(ray.o.y) - q_of(s.c.y),
                  fz = q_of(ray.o.z) - q_of(s.c.z);
  const mpq_class dx = q_of(ray.d.x), dy = q_of(ray.d.y), dz = q_of(ray.d.z);
  const mpq_class r = q_of(s.r);
  const mpq_class a = dx * dx + dy * dy + dz * dz;
  const mpq_class b = fx * dx + fy * dy + fz * dz;
  const mpq_class cc = fx * fx + fy * fy + fz * fz - r * r;
  const mpq_class D = b * b - a * cc;
  if (sgn(D) < 0) return make(Class::miss);
  const Field F(D);
  const bool tangent = sgn(D) == 0;
  const mpq_class mid = -b / a, half = 1 / a;
  const QExt roots[2] = {F.make(mid, -half), F.make(mid, half)};  // r1 <= r2
  const mpq_class tmin = q_of(ray.tmin);
  const bool unbounded = std::isinf(ray.tmax);
  const mpq_class tmax = unbounded ? mpq_class(0) : q_of(ray.tmax);
  for (const QExt& t : roots) {
    const int lo = F.cmp(t, tmin);
    const int hi = unbounded ? -1 : F.cmp(t, tmax);
    if (lo < 0 || hi > 0) continue;
    Answer ans;
    ans.cls = (tangent || lo == 0 || hi == 0) ? Class::boundary : Class::interior;
    ans.t32 = F.round32(t);
    ans.t64 = F.round64(t);
    return ans;
  }
  return make(Class::miss);
}

Answer sphere(const Ray<float>& ray, const Sphere<float>& s, unsigned need) {
  detail::count_call();
  if (sphere_invalid(ray, s)) {
    Answer a = make(Class::invalid);
    a.filtered = true;
    return a;
  }
  if (ray.tmin > ray.tmax) {
    Answer a = make(Class::miss);
    a.filtered = true;
    return a;
  }
  if (!(need & kF64)) {
    float t32 = 0;
    FilterResult r = sphere_bounded(ray, s, need, &t32);
    if (r == FilterResult::unsure) r = sphere_filter(ray, s, need, &t32);
    switch (r) {
      case FilterResult::miss: {
        Answer a = make(Class::miss);
        a.filtered = true;
        return a;
      }
      case FilterResult::hit:
      case FilterResult::tangent: {
        Answer a = make(r == FilterResult::hit ? Class::interior : Class::boundary);
        a.filtered = true;
        a.t32 = t32;
        return a;
      }
      case FilterResult::unsure: break;
    }
  }
  {
    Answer a;
    a.filtered = true;
    if (detail::sphere_exact_stage(ray, s, need, a)) {
      detail::count_exact_stage();
      return mask(a, need);
    }
  }
  detail::count_fallback();
  return mask(sphere_exact(ray, s), need);
}

namespace detail {
bool sphere_exact_stage(const Ray<float>& ray, const Sphere<float>& s, unsigned need, Answer& ans) {
  return exact_stage(ray, s, need, ans);
}
}  // namespace detail

}  // namespace isect::oracle
