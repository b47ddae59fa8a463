// oracle/src/interval.hpp — the two interval number types of the certified segment tests
// (segment_reference.cpp): DI, double intervals with outward rounding (every IEEE operation is
// correctly rounded, so one step outward from the rounded result encloses the exact one), and MI,
// MPFI intervals at a chosen precision (the fallback). Both have the same interface, so one
// template of each geometric test serves both. Private to oracle/src.
#pragma once

#include <gmpxx.h>
#include <mpfi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "filter.hpp"

namespace isect::oracle::detail {

// ------------------------------------------------------------------ DI: double intervals
// Every operation steps both ends one ulp outward (the least step that encloses). No test fails
// with a step removed (scripts/mutants.list has none for DI): round to nearest is monotone, so a
// rounded end never crosses a double, and the tests compare with doubles (0, a float coordinate,
// a range end); an end that lost its step breaks an enclosure only when it is carried into a
// later product or quotient at a value within half an ulp of the exact one and the result then
// compared at a boundary within that error. No input of the segment tests is known to do so (none
// was searched for); the steps stay because the enclosure proof of each operation needs them.
struct DI {
  double lo = 0, hi = 0;
  DI() = default;
  DI(double x) : lo(x), hi(x) {}  // exact
  DI(double l, double h) : lo(l), hi(h) {}
  static DI whole() { return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}; }
  bool bad() const { return std::isnan(lo) || std::isnan(hi); }
};
inline DI fix(DI r) { return r.bad() ? DI::whole() : r; }
inline DI operator+(DI a, DI b) { return fix({down(a.lo + b.lo), up(a.hi + b.hi)}); }
inline DI operator-(DI a, DI b) { return fix({down(a.lo - b.hi), up(a.hi - b.lo)}); }
inline DI operator-(DI a) { return {-a.hi, -a.lo}; }
inline DI operator*(DI a, DI b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return DI::whole();  // 0 * inf
  return {down(std::min({p1, p2, p3, p4})), up(std::max({p1, p2, p3, p4}))};
}
inline DI operator/(DI a, DI b) {
  if (!(b.lo > 0 || b.hi < 0)) return DI::whole();
  const double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return DI::whole();
  return {down(std::min({p1, p2, p3, p4})), up(std::max({p1, p2, p3, p4}))};
}
inline DI sqr(DI a) {
  const double l = a.lo * a.lo, h = a.hi * a.hi;
  if (a.lo <= 0 && a.hi >= 0) return {0, up(std::max(l, h))};
  return {down(std::min(l, h)), up(std::max(l, h))};
}
// The square root of the interval's non-negative part (the caller decides what a negative part means).
inline DI sqrt(DI a) {
  const double l = std::max(0.0, a.lo);
  if (!(a.hi >= 0)) return DI::whole();
  return {std::max(0.0, down(std::sqrt(l))), up(std::sqrt(a.hi))};
}
inline int sign(const DI& a) { return a.lo > 0 ? 1 : a.hi < 0 ? -1 : 0; }  // 0: zero or not known
inline bool is_zero(const DI& a) { return a.lo == 0 && a.hi == 0; }
inline double lo(const DI& a) { return a.lo; }
inline double hi(const DI& a) { return a.hi; }
inline DI hull(const DI& a, const DI& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline DI imax(const DI& a, const DI& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline DI imin(const DI& a, const DI& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline DI iabs(const DI& a) {
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return -a;
  return {0, std::max(-a.lo, a.hi)};
}

// ------------------------------------------------------------------ MI: MPFI intervals
// The precision of every MI made on this thread (mi_precision_scope sets it).
inline thread_local mpfr_prec_t mi_prec = 128;
struct MiPrecision {
  mpfr_prec_t saved;
  explicit MiPrecision(mpfr_prec_t p) : saved(mi_prec) { mi_prec = p; }
  ~MiPrecision() { mi_prec = saved; }
};

class MI {
 public:
  MI() { mpfi_init2(v_, mi_prec); mpfi_set_si(v_, 0); }
  MI(double x) { mpfi_init2(v_, mi_prec); mpfi_set_d(v_, x); }  // exact (precision >= 53)
  MI(const MI& o) { mpfi_init2(v_, mpfi_get_prec(o.v_)); mpfi_set(v_, o.v_); }
  MI& operator=(const MI& o) {
    if (this != &o) { mpfi_set_prec(v_, mpfi_get_prec(o.v_)); mpfi_set(v_, o.v_); }
    return *this;
  }
  ~MI() { mpfi_clear(v_); }
  mpfi_ptr get() { return v_; }
  mpfi_srcptr get() const { return v_; }

 private:
  mpfi_t v_;
};
inline MI operator+(const MI& a, const MI& b) { MI r; mpfi_add(r.get(), a.get(), b.get()); return r; }
inline MI operator-(const MI& a, const MI& b) { MI r; mpfi_sub(r.get(), a.get(), b.get()); return r; }
inline MI operator-(const MI& a) { MI r; mpfi_neg(r.get(), a.get()); return r; }
inline MI operator*(const MI& a, const MI& b) { MI r; mpfi_mul(r.get(), a.get(), b.get()); return r; }
inline MI mi_whole() {
  MI r;
  mpfi_interv_d(r.get(), -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  return r;
}
inline MI operator/(const MI& a, const MI& b) {
  if (mpfi_has_zero(b.get())) return mi_whole();
  MI r;
  mpfi_div(r.get(), a.get(), b.get());
  return r;
}
inline MI sqr(const MI& a) { MI r; mpfi_sqr(r.get(), a.get()); return r; }
inline MI sqrt(const MI& a) {
  MI r, z;
  if (mpfr_sgn(&a.get()->right) < 0) return mi_whole();
  mpfi_set(r.get(), a.get());
  if (mpfr_sgn(&r.get()->left) < 0) mpfr_set_zero(&r.get()->left, 1);
  mpfi_sqrt(z.get(), r.get());
  return z;
}
inline int sign(const MI& a) {
  if (mpfi_is_strictly_pos(a.get())) return 1;
  if (mpfi_is_strictly_neg(a.get())) return -1;
  return 0;
}
inline bool is_zero(const MI& a) { return mpfi_is_zero(a.get()) != 0; }
inline double lo(const MI& a) { return mpfr_get_d(&a.get()->left, MPFR_RNDD); }
inline double hi(const MI& a) { return mpfr_get_d(&a.get()->right, MPFR_RNDU); }
inline MI hull(const MI& a, const MI& b) { MI r; mpfi_union(r.get(), a.get(), b.get()); return r; }
inline MI imax(const MI& a, const MI& b) {
  MI r(a);
  mpfr_max(&r.get()->left, &a.get()->left, &b.get()->left, MPFR_RNDD);
  mpfr_max(&r.get()->right, &a.get()->right, &b.get()->right, MPFR_RNDU);
  return r;
}
inline MI imin(const MI& a, const MI& b) {
  MI r(a);
  mpfr_min(&r.get()->left, &a.get()->left, &b.get()->left, MPFR_RNDD);
  mpfr_min(&r.get()->right, &a.get()->right, &b.get()->right, MPFR_RNDU);
  return r;
}
inline MI iabs(const MI& a) { MI r; mpfi_abs(r.get(), a.get()); return r; }
// The enclosure [l, h] of doubles as an MI.
inline MI mi_interval(double l, double h) { MI r; mpfi_interv_d(r.get(), l, h); return r; }

// ------------------------------------------------------------------ QN: exact rationals
// The last level for planar primitives, where every quantity is rational: signs are exact, so a
// point exactly on an edge or a plane is decided (closed primitives: on it is on it). Infinite
// values (a box's open slab) are kept as a sign; a division by exactly 0 or a square root gives
// `whole`, which every test reads as "not known".
struct QN {
  mpq_class v;
  int inf = 0;         // -1 / +1: -inf / +inf
  bool whole = false;  // no value known
  QN() = default;
  QN(double x) {
    if (std::isinf(x)) inf = x > 0 ? 1 : -1;
    else v = x;  // exact
  }
  static QN all() { QN q; q.whole = true; return q; }
};
inline QN operator+(const QN& a, const QN& b) {
  if (a.whole || b.whole || (a.inf && b.inf && a.inf != b.inf)) return QN::all();
  if (a.inf || b.inf) { QN r; r.inf = a.inf ? a.inf : b.inf; return r; }
  QN r; r.v = a.v + b.v; return r;
}
inline QN operator-(const QN& a) { QN r = a; r.v = -a.v; r.inf = -a.inf; return r; }
inline QN operator-(const QN& a, const QN& b) { return a + (-b); }
inline int qsign(const QN& a) { return a.inf ? a.inf : sgn(a.v); }
inline QN operator*(const QN& a, const QN& b) {
  if (a.whole || b.whole) return QN::all();
  if (a.inf || b.inf) {
    const int s = qsign(a) * qsign(b);
    if (s == 0) return QN::all();
    QN r; r.inf = s; return r;
  }
  QN r; r.v = a.v * b.v; return r;
}
inline QN operator/(const QN& a, const QN& b) {
  if (a.whole || b.whole || b.inf || qsign(b) == 0) return QN::all();
  if (a.inf) { QN r; r.inf = a.inf * qsign(b); return r; }
  QN r; r.v = a.v / b.v; return r;
}
inline QN sqr(const QN& a) { return a * a; }
inline QN sqrt(const QN&) { return QN::all(); }
inline int sign(const QN& a) { return a.whole ? 0 : qsign(a); }
inline bool is_zero(const QN& a) { return !a.whole && !a.inf && sgn(a.v) == 0; }
inline double q_round(const mpq_class& v, mpfr_rnd_t rnd) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, v.get_mpq_t(), rnd);
  const double d = mpfr_get_d(f, rnd);
  mpfr_clear(f);
  return d;
}
inline double lo(const QN& a) {
  if (a.whole) return -std::numeric_limits<double>::infinity();
  if (a.inf) return a.inf * std::numeric_limits<double>::infinity();
  return q_round(a.v, MPFR_RNDD);
}
inline double hi(const QN& a) {
  if (a.whole) return std::numeric_limits<double>::infinity();
  if (a.inf) return a.inf * std::numeric_limits<double>::infinity();
  return q_round(a.v, MPFR_RNDU);
}
inline bool qless(const QN& a, const QN& b) { return qsign(b - a) > 0; }
inline QN imax(const QN& a, const QN& b) {
  if (a.whole || b.whole) return QN::all();
  return qless(a, b) ? b : a;
}
inline QN imin(const QN& a, const QN& b) {
  if (a.whole || b.whole) return QN::all();
  return qless(a, b) ? a : b;
}
inline QN iabs(const QN& a) { return qsign(a) < 0 ? -a : a; }
inline QN hull(const QN& a, const QN& b) { return (a.whole || b.whole || sign(a - b) != 0) ? QN::all() : a; }

}  // namespace isect::oracle::detail
