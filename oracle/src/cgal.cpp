// The oracle's one translation unit that includes CGAL: the exact paths for triangles and boxes
// and the test-only do_intersect comparison (see cgal_engine.hpp).
//
// Exactness: every input is a float32, so x * 2^S is an integer for every input x once S is large
// enough (S = 149 always is: the smallest float32 step is 2^-149; common_scale finds the smallest).
// The exact paths scale by 2^S into GMP integers (mpz_class), where every difference, cross and dot
// product is exact and no gcd is ever taken; rationals (mpq_class) appear only for the final
// quotients that are rounded. Predicates that have a CGAL equivalent on the
// original points (zero-area triangle, origin in the triangle's plane) use CGAL's exact predicates
// on Epick points: float -> double is exact, so those predicates see the true inputs.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <type_traits>
#include <utility>

#include "cgal_engine.hpp"
#include "rounding.hpp"

namespace isect::oracle::detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

// ---- exact integer arithmetic on scaled float32 values -------------------------------------------

// The smallest S such that x * 2^S is an integer for every given x: x = m 2^e with m in [1/2, 1)
// a 24-bit fraction, so x 2^(24 - e) is an integer. Scaling by the common 2^S (rather than a fixed
// 2^149) keeps the integers a few limbs long for ordinary inputs.
int common_scale(std::initializer_list<float> xs) {
  int s = std::numeric_limits<int>::min();
  for (float x : xs) {
    if (x == 0.0f || !std::isfinite(x)) continue;
    int e;
    std::frexp(x, &e);
    s = std::max(s, 24 - e);
  }
  return s == std::numeric_limits<int>::min() ? 0 : s;
}

// Exact: x 2^S is an integer of at most 24 significant bits below 2^302, so a double holds it.
mpz_class scaled(float x, int S) { return mpz_class(std::ldexp(static_cast<double>(x), S)); }

// v * 2^k, k >= 0.
mpz_class shl(const mpz_class& v, int k) {
  mpz_class r;
  mpz_mul_2exp(r.get_mpz_t(), v.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
  return r;
}

Epick::Point_3 epick(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
Epeck::Point_3 epeck_point(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
Epeck::Vector_3 epeck_vector(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }

bool valid_box_input(const Ray<float>& r, const Box<float>& b) {
  return valid_ray_input(r) && finite3(b.lo) && finite3(b.hi);
}
bool inverted(const Box<float>& b) { return b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z; }

}  // namespace

// ---- exact triangle ------------------------------------------------------------------------------
//
// With A = a - o, B = b - o, C = c - o the line o + t d meets the plane where
//   wa = d.(B x C), wb = d.(C x A), wc = d.(A x B)    (proportional to the barycentrics of a, b, c)
//   den = wa + wb + wc = d.((b - a) x (c - a)),       t = A.(B x C) / den.
// These are the same quantities the filter evaluates in double (triangle.cpp).
namespace {

// The exact triangle's integers live in one per-thread workspace of mpz_t: no allocation per call
// once the limbs have grown, which is most of the cost of a fresh mpz_class per temporary.
struct TriangleWork {
  mpz_t o[3], d[3], A[3], B[3], C[3], bc[3], ca[3], ab[3], wa, wb, wc, den, T, lhs, rhs;
  TriangleWork() {
    for (mpz_t* v : {o, d, A, B, C, bc, ca, ab})
      for (int i = 0; i < 3; ++i) mpz_init(v[i]);
    for (mpz_ptr v : {&wa[0], &wb[0], &wc[0], &den[0], &T[0], &lhs[0], &rhs[0]}) mpz_init(v);
  }
  ~TriangleWork() {
    for (mpz_t* v : {o, d, A, B, C, bc, ca, ab})
      for (int i = 0; i < 3; ++i) mpz_clear(v[i]);
    for (mpz_ptr v : {&wa[0], &wb[0], &wc[0], &den[0], &T[0], &lhs[0], &rhs[0]}) mpz_clear(v);
  }
  TriangleWork(const TriangleWork&) = delete;
  TriangleWork& operator=(const TriangleWork&) = delete;
};

void set_scaled(mpz_ptr r, float x, int S) { mpz_set_d(r, std::ldexp(static_cast<double>(x), S)); }
void set_scaled(mpz_t r[3], const vec3<float>& v, int S) {
  for (int i = 0; i < 3; ++i) set_scaled(r[i], v[i], S);
}
void sub3(mpz_t r[3], mpz_t p[3], mpz_t q[3]) {
  for (int i = 0; i < 3; ++i) mpz_sub(r[i], p[i], q[i]);
}
void cross3(mpz_t r[3], mpz_t p[3], mpz_t q[3]) {  // r must not alias p or q
  mpz_mul(r[0], p[1], q[2]);
  mpz_submul(r[0], p[2], q[1]);
  mpz_mul(r[1], p[2], q[0]);
  mpz_submul(r[1], p[0], q[2]);
  mpz_mul(r[2], p[0], q[1]);
  mpz_submul(r[2], p[1], q[0]);
}
void dot3(mpz_ptr r, mpz_t p[3], mpz_t q[3]) {
  mpz_mul(r, p[0], q[0]);
  mpz_addmul(r, p[1], q[1]);
  mpz_addmul(r, p[2], q[2]);
}

// Compare t = num / den (den > 0) with the float b, inputs scaled by 2^S: num 2^S <=> (b 2^S) den.
int cmp_t(TriangleWork& w, mpz_srcptr num, mpz_srcptr den, float b, int S) {
  set_scaled(w.rhs, b, S);
  mpz_mul(w.rhs, w.rhs, den);
  if (S >= 0) {
    mpz_mul_2exp(w.lhs, num, static_cast<mp_bitcnt_t>(S));
  } else {
    mpz_set(w.lhs, num);
    mpz_mul_2exp(w.rhs, w.rhs, static_cast<mp_bitcnt_t>(-S));
  }
  return mpz_cmp(w.lhs, w.rhs);
}

// Correct rounding of num / den (den > 0) to the asked-for formats. The quotient is not reduced
// (no gcd): MPFR divides numerator by denominator either way.
void round_ratio(mpz_srcptr num, mpz_srcptr den, unsigned need, bool want32, float& f, double& d) {
  if (!(want32 || (need & kF64))) return;
  mpq_class q;
  mpz_set(q.get_num_mpz_t(), num);
  mpz_set(q.get_den_mpz_t(), den);
  if (want32) f = round_to_f32(q);
  if (need & kF64) d = round_to_f64(q);
}

}  // namespace

Answer triangle_exact_cgal(const Ray<float>& ray, const Triangle<float>& tri, unsigned need) {
  Answer ans;
  ans.filtered = false;
  if (!valid_triangle_input(ray, tri)) {
    ans.cls = Class::invalid;
    return ans;
  }
  if (CGAL::collinear(epick(tri.a), epick(tri.b), epick(tri.c))) {
    ans.cls = Class::degenerate;  // zero area
    return ans;
  }
  static thread_local TriangleWork w;
  const int S = common_scale({ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, tri.a.x, tri.a.y, tri.a.z,
                              tri.b.x, tri.b.y, tri.b.z, tri.c.x, tri.c.y, tri.c.z, ray.tmin, ray.tmax});
  set_scaled(w.o, ray.o, S);
  set_scaled(w.d, ray.d, S);
  set_scaled(w.A, tri.a, S);
  set_scaled(w.B, tri.b, S);
  set_scaled(w.C, tri.c, S);
  sub3(w.A, w.A, w.o);
  sub3(w.B, w.B, w.o);
  sub3(w.C, w.C, w.o);
  cross3(w.bc, w.B, w.C);
  cross3(w.ca, w.C, w.A);
  cross3(w.ab, w.A, w.B);
  dot3(w.wa, w.d, w.bc);
  dot3(w.wb, w.d, w.ca);
  dot3(w.wc, w.d, w.ab);
  mpz_add(w.den, w.wa, w.wb);
  mpz_add(w.den, w.den, w.wc);
  const int s = mpz_sgn(w.den);
  if (s == 0) {
    // Parallel to the plane: in it (degenerate) or off it (miss).
    const bool in_plane = CGAL::coplanar(epick(tri.a), epick(tri.b), epick(tri.c), epick(ray.o));
    ans.cls = in_plane ? Class::degenerate : Class::miss;
    return ans;
  }
  const int sa = s * mpz_sgn(w.wa), sb = s * mpz_sgn(w.wb), sc = s * mpz_sgn(w.wc);
  if (sa < 0 || sb < 0 || sc < 0) return ans;  // outside the closed triangle: miss

  // t = T / den (homogeneous of degree 3 in the scaled inputs: the scale cancels) against the
  // range; signs folded so that den > 0.
  dot3(w.T, w.A, w.bc);
  if (s < 0) {
    mpz_neg(w.den, w.den);
    mpz_neg(w.T, w.T);
    mpz_neg(w.wb, w.wb);
    mpz_neg(w.wc, w.wc);
  }
  const int cmp_min = cmp_t(w, w.T, w.den, ray.tmin, S);
  if (cmp_min < 0) return ans;
  int cmp_max = -1;
  if (std::isfinite(ray.tmax)) {
    cmp_max = cmp_t(w, w.T, w.den, ray.tmax, S);
    if (cmp_max > 0) return ans;
  }

  Feature f = Feature::none;
  if (sa == 0 && sb == 0) f = Feature::vertex_c;
  else if (sb == 0 && sc == 0) f = Feature::vertex_a;
  else if (sa == 0 && sc == 0) f = Feature::vertex_b;
  else if (sa == 0) f = Feature::edge_bc;
  else if (sb == 0) f = Feature::edge_ca;
  else if (sc == 0) f = Feature::edge_ab;
  ans.feature = f;
  ans.cls = (f != Feature::none || cmp_min == 0 || cmp_max == 0) ? Class::boundary : Class::interior;
  round_ratio(w.T, w.den, need, (need & kT32) != 0, ans.t32, ans.t64);
  round_ratio(w.wb, w.den, need, (need & kUV32) != 0, ans.u32, ans.u64);
  round_ratio(w.wc, w.den, need, (need & kUV32) != 0, ans.v32, ans.v64);
  return ans;
}

// ---- exact box -----------------------------------------------------------------------------------
//
// Slab by slab, the entry and exit of each slab are (lo - o)/d and (hi - o)/d (exact rationals);
// the overlap [enter, leave] = [tmin, tmax] intersected with every slab interval.
Answer box_exact_cgal(const Ray<float>& ray, const Box<float>& box, unsigned need) {
  Answer ans;
  ans.filtered = false;
  if (!valid_box_input(ray, box)) {
    ans.cls = Class::invalid;
    return ans;
  }
  if (inverted(box)) return ans;  // an empty box: miss
  // Fractions n / d (d > 0) of integers scaled by 2^S; tmin and tmax are (x 2^S) / 2^S.
  struct Frac {
    mpz_class n, d;
  };
  auto less = [](const Frac& a, const Frac& b) { return a.n * b.d < b.n * a.d; };
  const int S = common_scale({ray.o.x, ray.o.y, ray.o.z, ray.d.x, ray.d.y, ray.d.z, box.lo.x, box.lo.y, box.lo.z,
                              box.hi.x, box.hi.y, box.hi.z, ray.tmin, ray.tmax});
  const mpz_class one_scaled = S >= 0 ? shl(mpz_class(1), S) : mpz_class(1);
  auto bound = [&](float t) {  // t as a fraction with the scale's denominator
    return S >= 0 ? Frac{scaled(t, S), one_scaled} : Frac{scaled(t, 0), mpz_class(1)};
  };
  Frac enter = bound(ray.tmin), leave{0, 1};
  bool bounded = std::isfinite(ray.tmax);
  if (bounded) leave = bound(ray.tmax);
  bool in_face_plane = false;
  for (int i = 0; i < 3; ++i) {
    const float o = ray.o[i], d = ray.d[i], lo = box.lo[i], hi = box.hi[i];
    if (d == 0.0f) {
      if (o < lo || o > hi) return ans;  // parallel to the slab and outside it
      if (o == lo || o == hi) in_face_plane = true;
      continue;
    }
    const mpz_class os = scaled(o, S), ds = scaled(d, S);
    Frac t_lo{scaled(lo, S) - os, ds}, t_hi{scaled(hi, S) - os, ds};
    if (d < 0.0f) {
      std::swap(t_lo, t_hi);
      t_lo.n = -t_lo.n, t_lo.d = -t_lo.d;
      t_hi.n = -t_hi.n, t_hi.d = -t_hi.d;
    }
    if (less(enter, t_lo)) enter = t_lo;
    if (!bounded || less(t_hi, leave)) {
      leave = t_hi;
      bounded = true;
    }
  }
  // d != 0 puts at least one finite slab above, so leave is bounded here.
  if (less(leave, enter)) return ans;
  const bool point = !less(enter, leave);
  ans.cls = (point || in_face_plane) ? Class::boundary : Class::interior;
  round_ratio(enter.n.get_mpz_t(), enter.d.get_mpz_t(), need, (need & kT32) != 0, ans.t32, ans.t64);
  round_ratio(leave.n.get_mpz_t(), leave.d.get_mpz_t(), need, (need & kT32) != 0, ans.t_exit32, ans.t_exit64);
  return ans;
}

// ---- test only: CGAL's do_intersect ---------------------------------------------------------------

namespace {
template <class Shape> bool do_intersect_range(const Ray<float>& ray, const Shape& shape) {
  const Epeck::Point_3 o = epeck_point(ray.o);
  const Epeck::Vector_3 d = epeck_vector(ray.d);
  const Epeck::Point_3 p0 = o + Epeck::FT(double(ray.tmin)) * d;
  if (!std::isfinite(ray.tmax)) return CGAL::do_intersect(Epeck::Ray_3(p0, d), shape);
  const Epeck::Point_3 p1 = o + Epeck::FT(double(ray.tmax)) * d;
  return CGAL::do_intersect(Epeck::Segment_3(p0, p1), shape);
}
}  // namespace

bool cgal_do_intersect_triangle(const Ray<float>& ray, const Triangle<float>& tri) {
  return do_intersect_range(ray, Epeck::Triangle_3(epeck_point(tri.a), epeck_point(tri.b), epeck_point(tri.c)));
}
bool cgal_do_intersect_box(const Ray<float>& ray, const Box<float>& box) {
  return do_intersect_range(ray, Epeck::Iso_cuboid_3(epeck_point(box.lo), epeck_point(box.hi)));
}

}  // namespace isect::oracle::detail
