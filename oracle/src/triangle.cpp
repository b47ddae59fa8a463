// isect::oracle::triangle — the filtered exact triangle oracle, and triangle_exact.
//
// Stages, each answering only what it can prove (docs/oracle-filter.md), in order:
// 1. The bounded-error filter evaluates the exact path's quantities (cgal.cpp) in double, from the
//    leaves A = a - o, e1 = b - a, e2 = c - a (one rounding each), as
//      den = d.(e1 x e2), T = A.(e1 x e2) = A.(B x C), wb = -(d x A).e2 = d.(C x A),
//      wc = (d x A).e1 = d.(A x B), wa = den - wb - wc = d.(B x C),
//    each with a proven bound |x^ - x| <= err_coeff(k) P^, P^ the same expression evaluated with
//    absolute values (a sign test: err_coeff(k - 1), its last rounding being free). Which bounds
//    have a test that fails when they are halved, and why the others have none: filter.hpp,
//    err_coeff, and docs/oracle-filter.md, "Why not less". It answers a certain miss, a certain interior hit whose asked-for quotients
//    round to one float32, and the exactly parallel cases whose magnitude sums are exactly zero.
// 2. The small-grid stage: when the inputs share a narrow grid the filter's own values are exact,
//    and it decides from them (cheap; the adversarial edge and vertex cases are built that way).
// 3. The compensated t stage: for a proven interior hit whose t the filter could not round, t's
//    midpoint tests T - m den as exact sums of 48 doubles, summed by Sum2 with a u^2 bound.
// 4. The exact stage: the same quantities as exact expansions of doubles (expansion.hpp): any
//    input, every zero, correct rounding of t, u, v by exact midpoint comparisons.
// The GMP path (cgal.cpp) runs only when the exact stage cannot (an expansion outgrew its capacity,
// or a result lies beyond the float range) and counts a fallback.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "cgal_engine.hpp"
#include "expansion.hpp"
#include "filter.hpp"
#include "isect/oracle.hpp"
#include "stages.hpp"
#include "stats.hpp"

namespace isect::oracle {
namespace {

using detail::err_coeff;
using detail::two_prod;
using detail::two_sum;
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

// The filter's quantities (docs/oracle-filter.md, "Triangle"), each as computed in double with its
// magnitude sum. When the inputs lie on a small grid every one of them is exact, so the small-grid
// stage decides from the same values.
struct Quantities {
  double den, pden, T, pT, wa, pa, wb, pb, wc, pc;
};

// A computed value and its magnitude sum side by side: each operation does the same to both (the
// magnitude sum adds where the value subtracts), as one pair of double lanes (lane 0 the value,
// lane 1 the magnitude sum) in a generic vector of the compiler (GCC/Clang vector_size, no
// intrinsics: plain IEEE operations lane by lane, one SSE2/AVX instruction on x86-64, scalar code
// elsewhere; the build keeps the compiler's own SLP vectoriser off). Each lane's operations and
// their order are those of "Triangle", so the values are the scalar evaluation's, bit for bit.
typedef double Lanes __attribute__((vector_size(16)));
typedef std::int64_t LaneBits __attribute__((vector_size(16)));
struct VM {
  Lanes x;
  double v() const { return x[0]; }
  double m() const { return x[1]; }
};
inline VM leaf(double x) {  // {x, |x|}: lane 1's sign bit cleared
  const Lanes p = {x, x};
  return {Lanes(LaneBits(p) & LaneBits{-1, INT64_MAX})};
}
inline VM operator*(VM a, VM b) { return {a.x * b.x}; }
inline VM operator+(VM a, VM b) { return {a.x + b.x}; }
inline VM operator-(VM a, VM b) {  // {a.v - b.v, a.m + b.m}: one addsubpd (GCC matches the blend)
  const Lanes sum = a.x + b.x, diff = a.x - b.x;
#if defined(__clang__)
  return {__builtin_shufflevector(diff, sum, 0, 3)};
#else
  return {__builtin_shuffle(diff, sum, LaneBits{0, 3})};
#endif
}
inline VM dot3(VM ax, VM ay, VM az, VM bx, VM by, VM bz) { return (ax * bx + ay * by) + az * bz; }

// Everything is computed unconditionally: which test decides a case is data (hit or miss), and
// a branch on it costs more than the products it would skip.
[[gnu::always_inline]] inline Quantities quantities(const Ray<float>& ray, const Triangle<float>& tri) {
  const double ox = ray.o.x, oy = ray.o.y, oz = ray.o.z;
  const VM dx = leaf(ray.d.x), dy = leaf(ray.d.y), dz = leaf(ray.d.z);
  // Leaves: differences of two floats, one rounding each (relative error <= u): the origin to a,
  // and the edges. The edges keep the bounds relative to the triangle's size: a small triangle
  // far from the origin has B x C ~ |B||C| while the weights are ~ |A||e|.
  const VM Ax = leaf(tri.a.x - ox), Ay = leaf(tri.a.y - oy), Az = leaf(tri.a.z - oz);
  const VM e1x = leaf(double(tri.b.x) - tri.a.x), e1y = leaf(double(tri.b.y) - tri.a.y),
           e1z = leaf(double(tri.b.z) - tri.a.z);
  const VM e2x = leaf(double(tri.c.x) - tri.a.x), e2y = leaf(double(tri.c.y) - tri.a.y),
           e2z = leaf(double(tri.c.z) - tri.a.z);
  // The normal n = e1 x e2 and den = d.n (7 roundings per monomial), T = A.n (8).
  const VM nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const VM den = dot3(dx, dy, dz, nx, ny, nz), T = dot3(Ax, Ay, Az, nx, ny, nz);
  // The weights from p = d x A (3 roundings on each monomial there, d exact), dotted with the
  // edges (7 in the weight): with B = A + e1, C = A + e2 and (d x X).X = 0,
  //   wb = d.(C x A) = -p.e2,   wc = d.(A x B) = p.e1,   wa = d.(B x C) = den - wb - wc,
  // wa as (den + p.e2) - p.e1: 9 roundings on den's and p.e2's monomials, 8 on p.e1's, its
  // magnitude sum that of the three (docs/oracle-filter.md, "Triangle"); no second cross product.
  const VM px = dy * Az - dz * Ay, py = dz * Ax - dx * Az, pz = dx * Ay - dy * Ax;
  const VM wb = dot3(px, py, pz, e2x, e2y, e2z), wc = dot3(px, py, pz, e1x, e1y, e1z);
  const VM wa = (den + wb) - wc;
  Quantities q;
  q.den = den.v(), q.pden = den.m(), q.T = T.v(), q.pT = T.m();
  q.wa = wa.v(), q.pa = wa.m(), q.wb = -wb.v(), q.pb = wb.m(), q.wc = wc.v(), q.pc = wc.m();
  return q;
}

// Sign tests and enclosures take different bounds (docs/oracle-filter.md, "The last rounding"): a
// sign test compares the computed value with a double bound, and rounding is monotone and fixes
// doubles, so the last operation's rounding can never carry a value across the bound: a sign test
// counts the roundings before it (k - 1). An enclosure of the value itself needs all k.
//
// The decisions, each proven on its own (docs/oracle-filter.md, "Triangle", steps 0-4), combined
// with & and | of bools, not branches (which one decides is unpredictable):
// - den's magnitude sum zero: den = 0 exactly; T certainly non-zero is a miss (beside the plane),
//   T's magnitude sum zero degenerate;
// - den's sign certain (c_6): a weight certainly negative (c_6; wa c_8), t certainly below tmin or above
//   tmax (T - t den, 9 roundings per monomial, the last one free: c_8; P = P(T) + |t| P(den)) is
//   a miss; every weight and both range tests certainly strict is an interior hit.
// (A branch per test, as the stage had, costs more on random triangles: T and the range tests
// are a few products next to the weights.)
struct Verdicts {
  bool miss, degenerate, interior;
  double s;  // sign(den) when certain
};
// The sign test of T - m den for a finite double m, den's sign s folded in: r certainly positive
// when r > e, certainly negative when r < -e (9 roundings per monomial, the last one free: c_8;
// P = P(T) + |m| P(den)). The range tests (m = tmin, tmax) and the rounding of t (m = the
// midpoints around a float, t_by_midpoints) are this one test.
struct SignTest {
  double r, e;
};
[[gnu::always_inline]] inline SignTest t_versus(const Quantities& q, double s, double m) {
  const double er = err_coeff(8);
  return {s * (q.T - m * q.den), er * (q.pT + std::fabs(m) * q.pden)};
}
[[gnu::always_inline]] inline Verdicts verdicts(const Quantities& q, const Ray<float>& ray) {
  Verdicts v;
  const double den = q.den, pden = q.pden, T = q.T, pT = q.pT;
  const bool parallel = pden == 0;  // every monomial of den has a zero leaf
  const bool sure = std::fabs(den) > err_coeff(6) * pden;
  const double s = std::copysign(1.0, den);  // not a branch (the sign is data); used only when sure
  const double ew = err_coeff(6);
  const double ewa = err_coeff(8);  // wa = (den + p.e2) - p.e1: 9 roundings, the last one free
  const double sa = s * q.wa, sb = s * q.wb, sc = s * q.wc;
  const double ea = ewa * q.pa, eb = ew * q.pb, ec = ew * q.pc;
  const bool out = (sa < -ea) | (sb < -eb) | (sc < -ec);  // outside the closed triangle
  const bool in = (sa > ea) & (sb > eb) & (sc > ec);
  const bool bounded = std::isfinite(ray.tmax);
  const double tmax = bounded ? double(ray.tmax) : 0.0;  // 0: no product with inf
  const SignTest lo = t_versus(q, s, ray.tmin), hi = t_versus(q, s, tmax);
  const double r0 = lo.r, e0 = lo.e, r1 = hi.r, e1 = hi.e;
  const bool after_tmin = r0 > e0, before_tmax = !bounded | (r1 < -e1);
  const bool outside_range = (r0 < -e0) | (bounded & (r1 > e1));
  // den = 0 (parallel or no area): T = det(a-o, b-o, c-o) = A.n certainly non-zero needs n != 0,
  // so the triangle has area and the ray runs beside its plane (a sign test: c_7); T exactly zero
  // is degenerate either way (no area, or the ray in the plane).
  const bool beside = parallel & (std::fabs(T) > err_coeff(7) * pT);
  v.miss = beside | (sure & (out | outside_range));
  v.degenerate = parallel & (pT == 0);
  v.interior = sure & in & after_tmin & before_tmax;
  v.s = s;
  return v;
}

Verdict verdict_of(const Verdicts& v) {
  return v.miss ? Verdict::certain_miss
                : v.degenerate ? Verdict::certain_degenerate
                               : v.interior ? Verdict::certain_interior : Verdict::doubt;
}

// t of a certain interior hit by the midpoints around f = float(fl(T / den)): t strictly between
// the midpoints of f and its two float neighbours rounds to f, and t < m is the certain sign of
// T - m den < 0 (den > 0 folded): two sign tests of t_versus, one division, no enclosure
// (docs/oracle-filter.md, "Triangle", step 5). Not for f = 0 (the sign of a tiny t) or at FLT_MAX.
[[gnu::always_inline]] inline bool t_by_midpoints(const Quantities& q, double s, float& t32) {
  const float f = static_cast<float>(q.T / q.den);
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  const std::uint32_t away = b + 1, toward = b - 1;  // |f| one ulp up, one down (f != 0, finite)
  float fa, ft;
  std::memcpy(&fa, &away, 4);
  std::memcpy(&ft, &toward, 4);
  // Each midpoint is exact in double (25 significant bits); ma is away from zero, mt towards it.
  const double ma = (double(f) + double(fa)) * 0.5, mt = (double(f) + double(ft)) * 0.5;
  const SignTest ra = t_versus(q, s, ma), rt = t_versus(q, s, mt);
  const bool positive = f > 0;
  // f > 0: mt < t < ma, i.e. T - ma den < 0 < T - mt den; f < 0 the other way round.
  const bool inside = positive ? (ra.r < -ra.e) & (rt.r > rt.e) : (ra.r > ra.e) & (rt.r < -rt.e);
  t32 = f;
  return inside & (f != 0) & (std::fabs(f) < std::numeric_limits<float>::max());
}

// The answer of the filter: a certain miss or degenerate as it is, a certain interior hit when the
// asked-for quotients round to one float32 each: t by its midpoints, else (and u, v) by the
// quotients' enclosures (signs folded in; T's takes all 8 roundings, den's and the weights' 7).
[[gnu::always_inline]] inline bool filter_answer(const Quantities& q, const Verdicts& v, unsigned need, Answer& ans) {
  if (need & kF64) return false;  // its enclosures are several double ulps wide: never one double
  if (v.miss | v.degenerate) {
    ans.cls = v.miss ? Class::miss : Class::degenerate;
    return true;
  }
  if (!v.interior) return false;
  const double s = v.s, den = s * q.den, eden = err_coeff(7) * q.pden;
  if ((need & kT32) && !t_by_midpoints(q, s, ans.t32) &&
      !rounds_to_one_float(quotient(s * q.T, err_coeff(8) * q.pT, den, eden), ans.t32))
    return false;
  if ((need & kUV32) && !(rounds_to_one_float(quotient(s * q.wb, err_coeff(7) * q.pb, den, eden), ans.u32) &&
                          rounds_to_one_float(quotient(s * q.wc, err_coeff(7) * q.pc, den, eden), ans.v32)))
    return false;
  ans.cls = Class::interior;
  return true;
}

// The feature of a hit from which of its weights (of a, b, c) are exactly zero (not all three:
// they sum to den != 0). One table for the small-grid and the exact stage.
Feature feature_of(bool za, bool zb, bool zc) {
  static constexpr Feature kFeature[8] = {Feature::none,     Feature::edge_bc,  Feature::edge_ca,  Feature::vertex_c,
                                          Feature::edge_ab,  Feature::vertex_b, Feature::vertex_a, Feature::vertex_c};
  return kFeature[unsigned(za) | unsigned(zb) << 1 | unsigned(zc) << 2];
}

// The small-grid stage: o, d, a, b, c integer multiples of 2^lo below 2^hi with hi - lo <= 15
// (tmin and tmax may be any floats). In units of 2^lo the leaves are below 2^16, the components
// of n = e1 x e2 and p = d x A below 2^33, den, T, wb and wc below 2^51 and wa = den - wb - wc
// below 2^52: every product and sum of `quantities` is exact in double, so every sign is exact, and the stage decides
// from the filter's own values. The range tests T - tmin den are the exact sign of an FMA (T and
// den exact, one rounding of an exact value keeps its sign; no underflow, see the doc).
// Answers everything, zeros included; false only when a t or barycentric beyond FLT_MAX is asked.
// The grid test of filter.hpp for the 15 inputs: the largest magnitude as a tree of float maxima
// (exact; by value, as maxss: std::max of references made a branch through memory) and the 15
// tests side by side (a loop made both chains, most of the stage's own time).
float max_of(float a, float b) { return a < b ? b : a; }
float max_abs(const vec3<float>& v) { return max_of(max_of(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z)); }
bool on_grid_test(const vec3<float>& v, double c) {
  const double x = v.x, y = v.y, z = v.z;
  return ((x + c) - c == x) & ((y + c) - c == y) & ((z + c) - c == z);
}
bool on_small_grid(const Ray<float>& ray, const Triangle<float>& tri) {
  const float m = max_of(max_of(max_of(max_abs(ray.o), max_abs(ray.d)), max_of(max_abs(tri.a), max_abs(tri.b))),
                         max_abs(tri.c));
  if (m == 0) return true;
  const double c = detail::grid_rounder(m, 15);
  return (on_grid_test(ray.o, c) & on_grid_test(ray.d, c)) &
         (on_grid_test(tri.a, c) & on_grid_test(tri.b, c) & on_grid_test(tri.c, c));
}
// The filter's values without their magnitude sums: what the small-grid and compensated t stages
// take from it (passed on out of line; see after_filter).
struct Values {
  double den, T, wa, wb, wc;
};
Values values_of(const Quantities& q) { return {q.den, q.T, q.wa, q.wb, q.wc}; }
bool small_grid(const Values& q, const Ray<float>& ray, unsigned need, Answer& ans) {
  double wa = q.wa, wb = q.wb, wc = q.wc, den = q.den, T = q.T;
  if (den == 0) {
    // Parallel or zero area. T = det(a-o, b-o, c-o) = A.n: zero for a zero-area triangle (n = 0)
    // and for a ray in the plane (degenerate), non-zero for a ray beside it (a miss).
    ans.cls = T == 0 ? Class::degenerate : Class::miss;
    return true;
  }
  if (den < 0) {  // fold the sign so that den > 0
    wa = -wa, wb = -wb, wc = -wc, den = -den, T = -T;
  }
  const double r0 = std::fma(-double(ray.tmin), den, T);  // sign of T - tmin den, exactly
  const double r1 = std::isfinite(ray.tmax) ? std::fma(-double(ray.tmax), den, T) : -1.0;
  // Outside the closed triangle or the range: one branch for the five exact sign tests.
  if ((unsigned(wa < 0) | unsigned(wb < 0) | unsigned(wc < 0) | unsigned(r0 < 0) | unsigned(r1 > 0)) != 0) {
    ans.cls = Class::miss;
    return true;
  }
  const Feature f = feature_of(wa == 0, wb == 0, wc == 0);
  // IEEE division of exact operands is the correctly rounded double; float32 via the tie check.
  if (need & (kT32 | kF64)) {
    const double t = T / den;
    if ((need & kT32) && !detail::round_quotient_f32(T, den, t, ans.t32)) return false;
    if (need & kF64) ans.t64 = t + 0.0;
  }
  if (need & (kUV32 | kF64)) {
    const double u = wb / den, v = wc / den;
    if ((need & kUV32) &&
        !(detail::round_quotient_f32(wb, den, u, ans.u32) && detail::round_quotient_f32(wc, den, v, ans.v32)))
      return false;
    if (need & kF64) {
      ans.u64 = u + 0.0;
      ans.v64 = v + 0.0;
    }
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
  const Feature f = feature_of(wa.zero(), wb.zero(), wc.zero());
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

// The compensated t stage, for certain interior hits whose t the filter could not round (nearly
// parallel rays: den tiny next to its magnitude sum). With exact leaves A, e1, e2, the quantity
// r(m) = T - m den = sum_i (A_i - m d_i) n_i is exactly a sum of 48 doubles: each n_i is four
// (two_prod of the leaves), m d_i is exact (25 + 24 significant bits), and each product of those
// with a part of n_i is two (two_prod). Summed by Sum2 (Ogita, Rump, Oishi 2005), the result
// has |res - r| <= u |r| + gamma(47)^2 S, S the sum of the 48 magnitudes, so res beyond
// 2^-94 fl(S) proves r's sign (docs/oracle-filter.md, "Triangle, t compensated"); t is then
// placed between the midpoints around a float as in t_by_midpoints. 0: not proven.
constexpr double kCompensatedBound = 0x1p-94;  // 4096 u^2 >= gamma(47)^2 / (1 - gamma(47)), below 2210 u^2
int compensated_sign(const double A[3], const float d[3], const double n[3][4], double m) {
  double pi = 0, sigma = 0, mag = 0;
  auto add = [&](double y) {
    double e;
    two_sum(pi, y, pi, e);
    sigma += e;
    mag += std::fabs(y);
  };
  for (int i = 0; i < 3; ++i) {
    const double md = -(m * double(d[i]));  // exact
    for (int k = 0; k < 4; ++k) {
      double p, e;
      two_prod(A[i], n[i][k], p, e);
      add(p);
      add(e);
      two_prod(md, n[i][k], p, e);
      add(p);
      add(e);
    }
  }
  const double res = pi + sigma, bound = kCompensatedBound * mag;
  return res > bound ? 1 : res < -bound ? -1 : 0;
}
bool compensated_t(const Ray<float>& ray, const Triangle<float>& tri, double s, float f, float& t32) {
  // The leaves, each checked exact (the error of two_sum zero).
  double A[3], e1[3], e2[3];
  bool exact = true;
  for (int i = 0; i < 3; ++i) {
    double e;
    two_sum(tri.a[i], -double(ray.o[i]), A[i], e);
    exact &= e == 0;
    two_sum(tri.b[i], -double(tri.a[i]), e1[i], e);
    exact &= e == 0;
    two_sum(tri.c[i], -double(tri.a[i]), e2[i], e);
    exact &= e == 0;
  }
  if (!exact) return false;
  double n[3][4];  // n_i = n[i][0] + n[i][1] + n[i][2] + n[i][3], exactly
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    two_prod(e1[j], e2[k], n[i][0], n[i][1]);
    two_prod(-e1[k], e2[j], n[i][2], n[i][3]);
  }
  const float d[3] = {ray.d.x, ray.d.y, ray.d.z};
  // Sign of t - m: s sign(T - m den), den's sign s proven by the filter. A wrong first guess
  // moves by one float (the filter's t is within a few floats); anything else is left over.
  for (int step = 0; step < 4; ++step) {
    if (f == 0 || !(std::fabs(f) < std::numeric_limits<float>::max())) return false;
    const float below = detail::float_down(f), above = detail::float_up(f);
    const int lo = int(s) * compensated_sign(A, d, n, (double(f) + double(below)) * 0.5);
    if (lo == 0) return false;
    if (lo < 0) {  // t below the lower midpoint
      f = below;
      continue;
    }
    const int hi = int(s) * compensated_sign(A, d, n, (double(f) + double(above)) * 0.5);
    if (hi == 0) return false;
    if (hi > 0) {  // t above the upper midpoint
      f = above;
      continue;
    }
    t32 = f;
    return true;
  }
  return false;
}
// t alone by the compensated stage when the filter proved an interior hit and only kT32 is asked.
bool compensated_t_answer(const Ray<float>& ray, const Triangle<float>& tri, const Values& q, double s,
                          unsigned need, Answer& ans) {
  if (need & (kUV32 | kF64)) return false;
  if ((need & kT32) && !compensated_t(ray, tri, s, static_cast<float>(q.T / q.den), ans.t32)) return false;
  ans.cls = Class::interior;
  return true;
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

// t alone, by the exact stage's rounding, when the filter proved an interior hit and only kT32 is
// asked (counted as an exact-stage answer).
bool exact_t_answer(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  if (need & (kUV32 | kF64)) return false;
  if ((need & kT32) && !(exact_t32<12>(ray, tri, ans.t32) || exact_t32<40>(ray, tri, ans.t32))) return false;
  ans.cls = Class::interior;
  return true;
}

}  // namespace

namespace detail {

bool triangle_filter_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  const Quantities q = quantities(ray, tri);
  return filter_answer(q, verdicts(q, ray), need, ans);
}
bool triangle_exact_t_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  const Quantities q = quantities(ray, tri);
  if (verdict_of(verdicts(q, ray)) != Verdict::certain_interior) return false;
  return exact_t_answer(ray, tri, need, ans);
}
bool triangle_compensated_t_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  const Quantities q = quantities(ray, tri);
  const Verdicts v = verdicts(q, ray);
  if (verdict_of(v) != Verdict::certain_interior) return false;
  return compensated_t_answer(ray, tri, values_of(q), v.s, need, ans);
}
bool triangle_grid_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  return on_small_grid(ray, tri) && small_grid(values_of(quantities(ray, tri)), ray, need, ans);
}
bool triangle_exact_stage(const Ray<float>& ray, const Triangle<float>& tri, unsigned need, Answer& ans) {
  return exact_stage(ray, tri, need, ans);
}

}  // namespace detail

namespace {

// The stages after the filter (docs/oracle-filter.md): the small-grid stage on the filter's values,
// then the exact stages. Out of line and given only the inputs: the filter's values or verdict
// kept live across its branch slowed the filter's own path (spills, and a worse layout), so this
// recomputes them (the same operations: the same bits), the verdicts only after the grid stage.
[[gnu::noinline]] Answer after_filter(const Ray<float>& ray, const Triangle<float>& tri, unsigned need) {
  const Quantities qs = quantities(ray, tri);
  const Values q = values_of(qs);
  Answer ans;
  ans.filtered = true;
  if (on_small_grid(ray, tri) && small_grid(q, ray, need, ans)) return ans;
  const Verdicts v = verdicts(qs, ray);
  const bool interior = verdict_of(v) == Verdict::certain_interior;
  ans = Answer{};
  ans.filtered = true;
  if (interior && compensated_t_answer(ray, tri, q, v.s, need, ans)) return ans;
  ans = Answer{};
  ans.filtered = true;
  if ((interior && exact_t_answer(ray, tri, need, ans)) ||
      detail::triangle_exact_stage(ray, tri, need, ans)) {
    detail::count_exact_stage();
    return ans;
  }
  detail::count_fallback();
  ans = trim(detail::triangle_exact_cgal(ray, tri, need), need);
  return ans;
}

}  // namespace

// Aligned to a cache line: with the same code, its placement in the binary moved a random
// triangle's time by a tenth (bench oracle).
[[gnu::aligned(64)]] Answer triangle(const Ray<float>& ray, const Triangle<float>& tri, unsigned need) {
  detail::count_call();
  Answer ans;
  ans.filtered = true;
  if (!detail::valid_triangle_input(ray, tri)) {
    ans.cls = Class::invalid;
    return ans;
  }
  // The filter, then the small-grid stage on the filter's values, then the exact stages: each
  // answers only what it proves, so the order changes no answer. (The grid test first would cost
  // a random triangle about half again its time.) The stage functions of detail:: run the same
  // code one stage at a time.
  const Quantities q = quantities(ray, tri);
  if (!filter_answer(q, verdicts(q, ray), need, ans)) ans = after_filter(ray, tri, need);
  return ans;  // one named result on every path: constructed in place (NRVO), never copied
}

Answer triangle_exact(const Ray<float>& ray, const Triangle<float>& tri) {
  return detail::triangle_exact_cgal(ray, tri);
}

}  // namespace isect::oracle
