// isect::oracle::triangle — the filtered exact triangle oracle, and triangle_exact.
//
// Stages, each answering only what it can prove (docs/oracle-filter.md), in order:
// 1. The bounded-error filter evaluates the exact path's quantities (cgal.cpp) in double, from the
//    leaves A = a - o, B = b - o, e1 = b - a, e2 = c - a, e3 = c - b (one rounding each), as
//      wa = (d x B).e3 = d.(B x C), wb = -(d x A).e2 = d.(C x A), wc = (d x A).e1 = d.(A x B),
//      den = d.(e1 x e2) = wa + wb + wc, T = A.(e1 x e2) = A.(B x C),
//    each with a proven bound |x^ - x| <= err_coeff(k) P^, P^ the same expression evaluated with
//    absolute values (a sign test: err_coeff(k - 1), its last rounding being free). Which bounds
//    have a test that fails when they are halved, and why the others have none: filter.hpp,
//    err_coeff, and docs/oracle-filter.md, "Why not less". It answers a certain miss, a certain interior hit whose asked-for quotients
//    round to one float32, and the exactly parallel cases whose magnitude sums are exactly zero.
// 2. The small-grid stage: exact double arithmetic when the inputs share a narrow grid (cheap; the
//    adversarial edge and vertex cases are built that way).
// 3. The exact stage: the same quantities as exact expansions of doubles (expansion.hpp): any
//    input, every zero, correct rounding of t, u, v by exact midpoint comparisons.
// The GMP path (cgal.cpp) runs only when the exact stage cannot (an expansion outgrew its capacity,
// or a result lies beyond the float range) and counts a fallback.
#include <cmath>

#include "cgal_engine.hpp"
#include "expansion.hpp"
#include "filter.hpp"
#include "isect/oracle.hpp"
#include "stages.hpp"
#include "stats.hpp"

namespace isect::oracle {
namespace {

using detail::err_coeff;
using detail::Interval;
using detail::quotient;
using detail::rounds_to_one_float;

// Keep only the asked-for fields, so that the answer does not depend on which path produced it.
Answer trim(Answer a, unsigned need) {
  if (!(need & kT32)) a.t32 = 0;
  if (!(need & kUV32)) a.u32 = a.v32 = 0;
  if (!(need & kF64)) a.t64 = a.u64 = a.v64 = 0;
  return a;
}

enum class Verdict { certain_miss, certain_interior, certain_degenerate, doubt };

struct Filtered {
  Verdict verdict = Verdict::doubt;
  double T = 0, eT = 0, den = 0, eden = 0, wb = 0, ewb = 0, wc = 0, ewc = 0;
};

// Sign tests and enclosures take different bounds (docs/oracle-filter.md, "The last rounding"): a
// sign test compares the computed value with a double bound, and rounding is monotone and fixes
// doubles, so the last operation's rounding can never carry a value across the bound: a sign test
// counts the roundings before it (k - 1). An enclosure of the value itself needs all k.

// The range tests, t > tmin <=> s (T - tmin den) > 0 and t < tmax likewise (9 roundings per
// monomial, the last one free: c_8; P = P(T) + |t| P(den)), then, when every weight is certainly
// inside (`inside`), the certain interior hit with the enclosures' inputs (signs folded in; the
// enclosures of T, den and the weights take all their roundings, 8, 7 and 7).
Filtered range_verdict(const Ray<float>& ray, bool inside, double s, double T, double pT, double den, double pden,
                       double sb, double pb, double sc, double pc) {
  Filtered f;
  const double er = err_coeff(8);
  const double tmin = ray.tmin;
  const double r0 = s * (T - tmin * den), e0 = er * (pT + std::fabs(tmin) * pden);
  if (r0 < -e0) {
    f.verdict = Verdict::certain_miss;
    return f;
  }
  if (!(r0 > e0)) return f;
  if (std::isfinite(ray.tmax)) {
    const double tmax = ray.tmax;
    const double r1 = s * (T - tmax * den), e1 = er * (pT + std::fabs(tmax) * pden);
    if (r1 > e1) {
      f.verdict = Verdict::certain_miss;
      return f;
    }
    if (!(r1 < -e1)) return f;
  }
  if (!inside) return f;
  f.verdict = Verdict::certain_interior;
  f.T = s * T;
  f.eT = err_coeff(8) * pT;
  f.den = s * den;
  f.eden = err_coeff(7) * pden;
  f.wb = sb;
  f.ewb = err_coeff(7) * pb;
  f.wc = sc;
  f.ewc = err_coeff(7) * pc;
  return f;
}

Filtered filter(const Ray<float>& ray, const Triangle<float>& tri) {
  Filtered f;
  const double ox = ray.o.x, oy = ray.o.y, oz = ray.o.z;
  const double dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
  // Leaves: differences of two floats, one rounding each (relative error <= u): the origin to a
  // and to b, and the edges. The edges keep the bounds relative to the triangle's size: a small
  // triangle far from the origin has B x C ~ |B||C| while the weights are ~ |B||c - b|.
  const double Ax = tri.a.x - ox, Ay = tri.a.y - oy, Az = tri.a.z - oz;
  const double Bx = tri.b.x - ox, By = tri.b.y - oy, Bz = tri.b.z - oz;
  const double e1x = double(tri.b.x) - tri.a.x, e1y = double(tri.b.y) - tri.a.y, e1z = double(tri.b.z) - tri.a.z;
  const double e2x = double(tri.c.x) - tri.a.x, e2y = double(tri.c.y) - tri.a.y, e2z = double(tri.c.z) - tri.a.z;
  const double e3x = double(tri.c.x) - tri.b.x, e3y = double(tri.c.y) - tri.b.y, e3z = double(tri.c.z) - tri.b.z;
  const double aAx = std::fabs(Ax), aAy = std::fabs(Ay), aAz = std::fabs(Az);
  const double aBx = std::fabs(Bx), aBy = std::fabs(By), aBz = std::fabs(Bz);
  const double a1x = std::fabs(e1x), a1y = std::fabs(e1y), a1z = std::fabs(e1z);
  const double a2x = std::fabs(e2x), a2y = std::fabs(e2y), a2z = std::fabs(e2z);
  const double a3x = std::fabs(e3x), a3y = std::fabs(e3y), a3z = std::fabs(e3z);
  const double adx = std::fabs(dx), ady = std::fabs(dy), adz = std::fabs(dz);

  // The normal n = e1 x e2 and den = d.n (7 roundings per monomial, its sign test c_6), T = A.n (8).
  const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const double pnx = a1y * a2z + a1z * a2y, pny = a1z * a2x + a1x * a2z, pnz = a1x * a2y + a1y * a2x;
  const double den = dx * nx + dy * ny + dz * nz, pden = adx * pnx + ady * pny + adz * pnz;
  // T and its magnitude sum are computed where they are needed (most rays miss on a weight first).
  auto T_of = [&] { return Ax * nx + Ay * ny + Az * nz; };
  auto pT_of = [&] { return aAx * pnx + aAy * pny + aAz * pnz; };
  if (pden == 0) {
    const double T = T_of(), pT = pT_of();
    // Every monomial of den is exactly zero (a zero magnitude sum has a zero leaf in each term, and
    // a leaf rounds to zero only when it is zero): den = 0, the ray is parallel to the plane or the
    // triangle has no area. T = det(a-o, b-o, c-o) = A.n exactly zero is degenerate either way (no
    // area, or the ray in the plane); T certainly non-zero needs n != 0, so the triangle has area
    // and the ray runs beside its plane: a miss. (A sign test: T's last rounding is free, c_7.)
    if (pT == 0) f.verdict = Verdict::certain_degenerate;
    else if (std::fabs(T) > err_coeff(7) * pT) f.verdict = Verdict::certain_miss;
    return f;
  }
  if (!(std::fabs(den) > err_coeff(6) * pden)) return f;  // parallel, degenerate or too close to tell
  const double s = den > 0 ? 1.0 : -1.0;

  // The weights from p = d x A and q = d x B (3 roundings on each monomial there, d exact), dotted
  // with the edges (7 in the weight, 6 before its last: the sign tests' c_6): with B = A + e1,
  // C = A + e2 and (d x X).X = 0,
  //   wa = d.(B x C) = q.e3,   wb = d.(C x A) = -p.e2,   wc = d.(A x B) = p.e1,
  // the same monomials (hence the same magnitude sums) as d.(B x e3), d.(e2 x A), d.(A x e1).
  const double ew = err_coeff(6);
  const double px = dy * Az - dz * Ay, py = dz * Ax - dx * Az, pz = dx * Ay - dy * Ax;
  const double ppx = ady * aAz + adz * aAy, ppy = adz * aAx + adx * aAz, ppz = adx * aAy + ady * aAx;
  const double qx = dy * Bz - dz * By, qy = dz * Bx - dx * Bz, qz = dx * By - dy * Bx;
  const double pqx = ady * aBz + adz * aBy, pqy = adz * aBx + adx * aBz, pqz = adx * aBy + ady * aBx;
  const double pb = ppx * a2x + ppy * a2y + ppz * a2z, pc = ppx * a1x + ppy * a1y + ppz * a1z;
  const double sa = s * (qx * e3x + qy * e3y + qz * e3z), ea = ew * (pqx * a3x + pqy * a3y + pqz * a3z);
  const double sb = -s * (px * e2x + py * e2y + pz * e2z), eb = ew * pb;
  const double sc = s * (px * e1x + py * e1y + pz * e1z), ec = ew * pc;
  // One branch for the three tests (& of unsigned: which weight fails is unpredictable).
  if ((unsigned(sa < -ea) | unsigned(sb < -eb) | unsigned(sc < -ec)) != 0) {
    f.verdict = Verdict::certain_miss;  // the line meets the plane outside the closed triangle
    return f;
  }
  const bool inside = sa > ea && sb > eb && sc > ec;
  // The range tests can prove a miss even when a weight is in doubt.
  return range_verdict(ray, inside, s, T_of(), pT_of(), den, pden, sb, pb, sc, pc);
}

// The small-grid stage: o, d, a, b, c integer multiples of 2^lo below 2^hi with hi - lo <= 15
// (tmin and tmax may be any floats). In units of 2^lo the leaves are below 2^16, cross-product
// components below 2^33, weights below 2^50 and den below 2^52: every product and sum above is
// exact in double, so every sign is exact. The range tests T - tmin den are the exact sign of an
// FMA (T and den exact, one rounding of an exact value keeps its sign; no underflow, see the doc).
// Answers everything, zeros included; false only when a t or barycentric beyond FLT_MAX is asked.
bool small_grid(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  const double grid[15] = {ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, tri.a.x, tri.a.y,
                           tri.a.z, tri.b.x, tri.b.y, tri.b.z, tri.c.x, tri.c.y, tri.c.z};
  if (!detail::on_grid(grid, 15, 15)) return false;
  const double ox = ray.o.x, oy = ray.o.y, oz = ray.o.z;
  const double dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
  const double Ax = tri.a.x - ox, Ay = tri.a.y - oy, Az = tri.a.z - oz;
  const double Bx = tri.b.x - ox, By = tri.b.y - oy, Bz = tri.b.z - oz;
  const double Cx = tri.c.x - ox, Cy = tri.c.y - oy, Cz = tri.c.z - oz;
  // Zero area: (b - a) x (c - a) == 0 (differences of grid values, exact).
  const double e1x = double(tri.b.x) - tri.a.x, e1y = double(tri.b.y) - tri.a.y, e1z = double(tri.b.z) - tri.a.z;
  const double e2x = double(tri.c.x) - tri.a.x, e2y = double(tri.c.y) - tri.a.y, e2z = double(tri.c.z) - tri.a.z;
  if (e1y * e2z - e1z * e2y == 0 && e1z * e2x - e1x * e2z == 0 && e1x * e2y - e1y * e2x == 0) {
    ans.cls = Class::degenerate;
    return true;
  }
  const double bcx = By * Cz - Bz * Cy, bcy = Bz * Cx - Bx * Cz, bcz = Bx * Cy - By * Cx;
  const double cax = Cy * Az - Cz * Ay, cay = Cz * Ax - Cx * Az, caz = Cx * Ay - Cy * Ax;
  const double abx = Ay * Bz - Az * By, aby = Az * Bx - Ax * Bz, abz = Ax * By - Ay * Bx;
  double wa = dx * bcx + dy * bcy + dz * bcz;
  double wb = dx * cax + dy * cay + dz * caz;
  double wc = dx * abx + dy * aby + dz * abz;
  double den = (wa + wb) + wc;
  double T = Ax * bcx + Ay * bcy + Az * bcz;
  if (den == 0) {
    ans.cls = T == 0 ? Class::degenerate : Class::miss;  // T = det(a-o, b-o, c-o): o in the plane
    return true;
  }
  if (den < 0) {  // fold the sign so that den > 0
    wa = -wa, wb = -wb, wc = -wc, den = -den, T = -T;
  }
  if (wa < 0 || wb < 0 || wc < 0) {
    ans.cls = Class::miss;
    return true;
  }
  const double r0 = std::fma(-double(ray.tmin), den, T);  // sign of T - tmin den, exactly
  if (r0 < 0) {
    ans.cls = Class::miss;
    return true;
  }
  double r1 = -1;
  if (std::isfinite(ray.tmax)) {
    r1 = std::fma(-double(ray.tmax), den, T);
    if (r1 > 0) {
      ans.cls = Class::miss;
      return true;
    }
  }
  Feature f = Feature::none;
  if (wa == 0 && wb == 0) f = Feature::vertex_c;
  else if (wb == 0 && wc == 0) f = Feature::vertex_a;
  else if (wa == 0 && wc == 0) f = Feature::vertex_b;
  else if (wa == 0) f = Feature::edge_bc;
  else if (wb == 0) f = Feature::edge_ca;
  else if (wc == 0) f = Feature::edge_ab;
  // IEEE division of exact operands is the correctly rounded double; float32 via the tie check.
  const double t = T / den, u = wb / den, v = wc / den;
  if ((need & kT32) && !detail::round_quotient_f32(T, den, t, ans.t32)) return false;
  if ((need & kUV32) &&
      !(detail::round_quotient_f32(wb, den, u, ans.u32) && detail::round_quotient_f32(wc, den, v, ans.v32)))
    return false;
  if (need & kF64) {
    ans.t64 = t + 0.0;
    ans.u64 = u + 0.0;
    ans.v64 = v + 0.0;
  }
  ans.feature = f;
  ans.cls = (f != Feature::none || r0 == 0 || r1 == 0) ? Class::boundary : Class::interior;
  return true;
}

// The exact stage: the same quantities as exact expansions of doubles (expansion.hpp), so every
// sign is exact, zeros included, and t, u, v are rounded correctly by exact comparisons with the
// midpoints of their neighbours. Any inputs (no grid needed); false only when an expansion outgrew
// its capacity (inputs very far apart in magnitude) or a result is beyond the float range.
template <class Ex> Ex leaf(float p, float q) { return Ex::sum(p, -double(q)); }  // p - q, exactly
template <class Ex> Ex cross_component(const Ex& p1, const Ex& q2, const Ex& p2, const Ex& q1) {  // p1 q2 - p2 q1
  Ex r = p1.times(q2);
  r.sub(p2.times(q1));
  return r;
}
template <class Ex> void cross(const Ex p[3], const Ex q[3], Ex r[3]) {
  r[0] = cross_component(p[1], q[2], p[2], q[1]);
  r[1] = cross_component(p[2], q[0], p[0], q[2]);
  r[2] = cross_component(p[0], q[1], p[1], q[0]);
}
template <class Ex> Ex dot_float(const vec3<float>& d, const Ex x[3]) {  // d.x with float d
  Ex r = x[0].scaled(d.x);
  r.add(x[1].scaled(d.y));
  r.add(x[2].scaled(d.z));
  return r;
}
template <class Ex> Ex dot(const Ex a[3], const Ex x[3]) {
  Ex r = x[0].times(a[0]);
  r.add(x[1].times(a[1]));
  r.add(x[2].times(a[2]));
  return r;
}

template <int N> bool exact_stage_n(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  using Ex = detail::Expansion<N>;
  // The quantities in the form n = e1 x e2, p = d x A, exactly (d is float: scalings only),
  // den = d.n, wb = -p.e2, wc = p.e1, wa = den - wb - wc, T = A.n (the identities of
  // docs/oracle-filter.md, "Triangle"): one product of two expansions per component of n instead
  // of the three cross products B x C, C x A, A x B.
  Ex A[3], e1[3], e2[3];
  for (int i = 0; i < 3; ++i) {
    A[i] = leaf<Ex>(tri.a[i], ray.o[i]);
    e1[i] = leaf<Ex>(tri.b[i], tri.a[i]);
    e2[i] = leaf<Ex>(tri.c[i], tri.a[i]);
  }
  Ex n[3];
  cross(e1, e2, n);
  const vec3<float>& d = ray.d;
  Ex p[3] = {A[2].scaled(d.y), A[0].scaled(d.z), A[1].scaled(d.x)};
  p[0].sub(A[1].scaled(d.z));
  p[1].sub(A[2].scaled(d.x));
  p[2].sub(A[0].scaled(d.y));
  Ex den = dot_float(d, n), T = dot(A, n);
  Ex wb = dot(e2, p).negated(), wc = dot(e1, p);
  Ex wa = den;
  wa.sub(wb);
  wa.sub(wc);
  if (den.full || T.full || wb.full || wc.full || wa.full) return false;
  if (den.zero()) {
    // Parallel or zero area: (b - a) x (c - a) == 0 is a zero-area triangle, else the ray is
    // parallel: in the plane (T = det(a-o, b-o, c-o) = A.n = 0) or beside it.
    const bool flat = n[0].zero() && n[1].zero() && n[2].zero();
    ans.cls = (flat || T.zero()) ? Class::degenerate : Class::miss;
    return true;
  }
  if (den.sign() < 0) {  // fold the sign so that den > 0
    wa = wa.negated(), wb = wb.negated(), wc = wc.negated(), den = den.negated(), T = T.negated();
  }
  if (wa.sign() < 0 || wb.sign() < 0 || wc.sign() < 0) {
    ans.cls = Class::miss;
    return true;
  }
  // t >= tmin  <=>  T - tmin den >= 0; t <= tmax  <=>  T - tmax den <= 0.
  Ex r0 = T;
  r0.sub(den.scaled(ray.tmin));
  if (r0.full) return false;
  if (r0.sign() < 0) {
    ans.cls = Class::miss;
    return true;
  }
  int r1 = -1;
  if (std::isfinite(ray.tmax)) {
    Ex e = T;
    e.sub(den.scaled(ray.tmax));
    if (e.full) return false;
    r1 = e.sign();
    if (r1 > 0) {
      ans.cls = Class::miss;
      return true;
    }
  }
  Feature f = Feature::none;
  if (wa.zero() && wb.zero()) f = Feature::vertex_c;
  else if (wb.zero() && wc.zero()) f = Feature::vertex_a;
  else if (wa.zero() && wc.zero()) f = Feature::vertex_b;
  else if (wa.zero()) f = Feature::edge_bc;
  else if (wb.zero()) f = Feature::edge_ca;
  else if (wc.zero()) f = Feature::edge_ab;
  if ((need & kT32) && !detail::round_quotient_f32(T, den, ans.t32)) return false;
  if ((need & kUV32) &&
      !(detail::round_quotient_f32(wb, den, ans.u32) && detail::round_quotient_f32(wc, den, ans.v32)))
    return false;
  if ((need & kF64) && !(detail::round_quotient_f64(T, den, ans.t64) && detail::round_quotient_f64(wb, den, ans.u64) &&
                         detail::round_quotient_f64(wc, den, ans.v64)))
    return false;
  ans.feature = f;
  ans.cls = (f != Feature::none || r0.zero() || r1 == 0) ? Class::boundary : Class::interior;
  return true;
}

// The exact rounding of t alone, for the hits that a filter form proved interior but whose t
// enclosure straddles a float32 rounding boundary (nearly parallel rays: den tiny next to its
// magnitude sum). T = A.(e1 x e2) and den = d.(e1 x e2) as exact expansions, t rounded by the
// midpoint comparisons of the exact stage; a quarter of the exact stage's work.
template <int N> bool exact_t32(const Ray<float>& ray, const Triangle<float>& tri, float& t32) {
  using Ex = detail::Expansion<N>;
  Ex A[3], e1[3], e2[3], n[3];
  for (int i = 0; i < 3; ++i) {
    A[i] = leaf<Ex>(tri.a[i], ray.o[i]);
    e1[i] = leaf<Ex>(tri.b[i], tri.a[i]);
    e2[i] = leaf<Ex>(tri.c[i], tri.a[i]);
  }
  cross(e1, e2, n);
  return detail::round_quotient_f32(dot(A, n), dot_float(ray.d, n), t32);
}

// Capacity 12 first: the stage copies its expansions by value, and most inputs need a few
// components; an expansion that outgrows 12 reruns the stage with 40 (same answers, same reach).
bool exact_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  Answer a = ans;
  if (exact_stage_n<12>(ray, tri, need, a)) {
    ans = a;
    return true;
  }
  return exact_stage_n<40>(ray, tri, need, ans);
}

// The answer of a filter verdict: a certain miss or degenerate as it is, a certain interior hit
// when the asked-for quotients' enclosures round to one float32 each.
bool answer_from(const Filtered& f, unsigned need, Answer& ans) {
  switch (f.verdict) {
    case Verdict::certain_miss: ans.cls = Class::miss; return true;
    case Verdict::certain_degenerate: ans.cls = Class::degenerate; return true;
    case Verdict::doubt: return false;
    case Verdict::certain_interior: break;
  }
  if ((need & kT32) && !rounds_to_one_float(quotient(f.T, f.eT, f.den, f.eden), ans.t32)) return false;
  if ((need & kUV32) && !(rounds_to_one_float(quotient(f.wb, f.ewb, f.den, f.eden), ans.u32) &&
                          rounds_to_one_float(quotient(f.wc, f.ewc, f.den, f.eden), ans.v32)))
    return false;
  ans.cls = Class::interior;
  return true;
}

}  // namespace

namespace detail {

bool triangle_filter_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  if (need & kF64) return false;  // its enclosures are several double ulps wide: never one double
  return answer_from(filter(ray, tri), need, ans);
}
bool triangle_exact_t_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  if (need & (kUV32 | kF64)) return false;
  if (filter(ray, tri).verdict != Verdict::certain_interior) return false;
  if ((need & kT32) && !(exact_t32<12>(ray, tri, ans.t32) || exact_t32<40>(ray, tri, ans.t32))) return false;
  ans.cls = Class::interior;
  return true;
}
bool triangle_grid_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  return small_grid(ray, tri, need, ans);
}
bool triangle_exact_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  return exact_stage(ray, tri, need, ans);
}

}  // namespace detail

Answer triangle(const Ray<float>& ray, const Triangle<float>& tri, unsigned need) {
  detail::count_call();
  Answer ans;
  ans.filtered = true;
  if (!(detail::valid_ray_input(ray) && detail::finite3(tri.a) && detail::finite3(tri.b) &&
        detail::finite3(tri.c))) {
    ans.cls = Class::invalid;
    return ans;
  }
  // The filter, then the small-grid stage, then the exact stages: each answers only what it
  // proves, so the order changes no answer. (The grid test first would cost a random triangle
  // about half again its time.)
  if (detail::triangle_filter_stage(ray, tri, need, ans)) return ans;
  ans = Answer{};
  ans.filtered = true;
  if (detail::triangle_grid_stage(ray, tri, need, ans)) return ans;
  ans = Answer{};
  ans.filtered = true;
  if (detail::triangle_exact_t_stage(ray, tri, need, ans) || detail::triangle_exact_stage(ray, tri, need, ans)) {
    detail::count_exact_stage();
    return ans;
  }
  detail::count_fallback();
  ans = trim(detail::triangle_exact_cgal(ray, tri, need), need);
  return ans;  // one named result on every path: constructed in place (NRVO), never copied
}

Answer triangle_exact(const Ray<float>& ray, const Triangle<float>& tri) {
  return detail::triangle_exact_cgal(ray, tri);
}

}  // namespace isect::oracle
