// isect::oracle::box — the filtered exact box oracle, and box_exact.
//
// The filter computes every slab distance (bound - o) / d as one quotient of an exact difference
// (checked by two_sum) and relies on the monotonicity of rounding: the computed ends of the overlap
// [enter, leave] are the roundings of the exact ones, so a strict order between them is exact, and
// their float32 conversions are the correctly rounded floats (docs/oracle-filter.md, "Box"). Equal
// computed ends (a possible single-point overlap) are settled exactly, at once when the tied
// quotients are exact, else by comparing fractions. An inexact difference (inputs of far apart
// magnitudes) and a t beyond the float range go on to the exact stage. Whether the ray lies in a face's plane (d_i == 0 and o_i on a bound) is a float comparison.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cgal_engine.hpp"
#include "expansion.hpp"
#include "filter.hpp"
#include "isect/oracle.hpp"
#include "stages.hpp"
#include "stats.hpp"

namespace isect::oracle {
namespace {


Answer trim(Answer a, unsigned need) {
  a.u32 = a.v32 = 0;
  a.u64 = a.v64 = 0;
  if (!(need & kT32)) a.t32 = a.t_exit32 = 0;
  if (!(need & kF64)) a.t64 = a.t_exit64 = 0;
  return a;
}

enum class Verdict { certain_miss, certain_overlap, certain_point, doubt };

struct Filtered {
  Verdict verdict = Verdict::doubt;
  bool in_face_plane = false;
  double enter = 0, leave = 0;  // the correctly rounded doubles of the exact ends (certain verdicts)
};

// A slab distance s / d exactly (d > 0: a float's magnitude, or 1 for tmin and tmax), and the exact
// sign of x - y: of s_x d_y - s_y d_x, two products of a double and a float, each exact as p + e by
// two_prod. Rounding is monotone, so p_x > p_y already means s_x d_y > s_y d_x (equal exact values
// round alike); for p_x == p_y the difference is e_x - e_y exactly, whose rounding keeps its sign.
struct Frac {
  double s, d;
};
int cmp_frac(const Frac& x, const Frac& y) {
  double px, ex, py, ey;
  detail::two_prod(x.s, y.d, px, ex);
  detail::two_prod(y.s, x.d, py, ey);
  const double diff = px != py ? px - py : ex - ey;
  return (diff > 0) - (diff < 0);
}

// With every difference bound - o exact in double (two_sum's error is zero), each slab distance is
// one correctly rounded quotient q = RN((bound - o) / d) of exact values. Rounding is monotone and
// max, min commute with it, so enter and leave computed from the q's and the exact tmin, tmax are
// the roundings of the exact ends: a strict order of the computed ends is the exact order. Equal
// computed ends (a single-point overlap is possible) are settled exactly: the exact end is the
// exact max (min) of the candidates whose q is the computed end (the others are smaller (larger)
// exactly), one comparison of two fractions each. And RN_f of such a q is RN_f of the exact
// quotient (docs/oracle-filter.md, "Box": a quotient of a double by a float never rounds onto a
// float midpoint unless it is that midpoint). No outward steps needed; an inexact difference
// (inputs of far apart magnitudes) is left to the exact stage.
Filtered filter(const Ray<float>& ray, const Box<float>& box) {
  // Every axis is computed without a branch (which axis decides is data, and a mispredicted branch
  // per axis cost as much as the arithmetic); the decisions come after the loop.
  constexpr double inf = std::numeric_limits<double>::infinity();
  Filtered f;
  double enter = ray.tmin, leave = ray.tmax;  // leave: +inf when unbounded; some d_i != 0 bounds it
  unsigned miss = 0, inexact = 0, face = 0;
  double num_lo[3], num_hi[3], q_lo[3], q_hi[3];  // kept for the tie-break below
  for (int i = 0; i < 3; ++i) {
    const double o = ray.o[i], d = ray.d[i], lo = box.lo[i], hi = box.hi[i];
    const unsigned flat = unsigned(d == 0);
    // An empty box, or a slab parallel to the ray with the origin outside it: a miss. The origin
    // on a bound of such a slab: the ray lies in a face's plane. Exact float comparisons.
    miss |= unsigned(lo > hi) | (flat & (unsigned(o < lo) | unsigned(o > hi)));
    face |= flat & (unsigned(o == lo) | unsigned(o == hi));
    double nlo, elo, nhi, ehi;
    detail::two_sum(lo, -o, nlo, elo);
    detail::two_sum(hi, -o, nhi, ehi);
    inexact |= (flat ^ 1u) & (unsigned(elo != 0) | unsigned(ehi != 0));
    // The near distance is the smaller quotient (d > 0: lo's, d < 0: hi's), the far one the
    // larger; a slab with d == 0 (an infinity or NaN here) does not bound the overlap.
    const double a = nlo / d, b = nhi / d;
    num_lo[i] = nlo, num_hi[i] = nhi, q_lo[i] = a, q_hi[i] = b;
    enter = std::max(enter, flat ? -inf : std::min(a, b));
    leave = std::min(leave, flat ? inf : std::max(a, b));
  }
  if (miss) {
    f.verdict = Verdict::certain_miss;
    return f;
  }
  if (inexact) return f;
  f.in_face_plane = face != 0;
  f.enter = enter;
  f.leave = leave;
  if (enter > leave) {
    f.verdict = Verdict::certain_miss;
    return f;
  }
  if (enter < leave) {
    f.verdict = Verdict::certain_overlap;
    return f;
  }
  // enter == leave as doubles. Usually every tied slab distance is exactly that double (a ray
  // through an edge or a corner of a grid box at t = 1): fl(q d) == s proves q = s / d when q has
  // at most 30 significant bits (the low 23 bits of its significand zero; d is a float: 24 bits).
  // q d has at most 54 bits; with 53 it is exact, with 54 it is half an ulp of s from s, which
  // puts s / d more than half an ulp of q from q, so q = RN(s / d) rules it out (the proof in
  // docs/oracle-filter.md, "Ties at an exact quotient"; a 31-bit q can pass the test with
  // q != s / d, tests/oracle/box_tie_bits.cpp). Then the exact ends are equal: a single point.
  // (A subnormal q passes the bit test, but its product with a float is below 2^-894, never a
  // non-zero s, and q = 0 is exact for s = 0.)
  {
    unsigned inexact_tie = 0;
    for (int j = 0; j < 3; ++j) {
      const double d = ray.d[j];
      auto exact = [d](double q, double s) {
        return unsigned((detail::double_bits_of(q) & 0x7fffffu) == 0) & unsigned(q * d == s);
      };
      const unsigned live = unsigned(d != 0);
      inexact_tie |= live & unsigned(q_lo[j] == enter) & (exact(q_lo[j], num_lo[j]) ^ 1u);
      inexact_tie |= live & unsigned(q_hi[j] == enter) & (exact(q_hi[j], num_hi[j]) ^ 1u);
    }
    if (!inexact_tie) {
      f.verdict = Verdict::certain_point;
      return f;
    }
  }
  // Otherwise the exact ends from the tied candidates (slabs with d_i != 0; a slab distance
  // s / |d| with the sign of d folded into s).
  bool have_e = double(ray.tmin) == enter, have_l = double(ray.tmax) == leave;
  Frac e{ray.tmin, 1}, l{have_l ? double(ray.tmax) : 0.0, 1};
  for (int j = 0; j < 3; ++j) {
    const double d = ray.d[j], nlo = num_lo[j], nhi = num_hi[j];
    if (d == 0) continue;
    const double qn = std::min(q_lo[j], q_hi[j]), qf = std::max(q_lo[j], q_hi[j]);
    const Frac nf = d > 0 ? Frac{nlo, d} : Frac{-nhi, -d}, ff = d > 0 ? Frac{nhi, d} : Frac{-nlo, -d};
    if (qn == enter && (!have_e || cmp_frac(nf, e) > 0)) e = nf, have_e = true;
    if (qf == leave && (!have_l || cmp_frac(ff, l) < 0)) l = ff, have_l = true;
  }
  const int c = cmp_frac(e, l);
  f.verdict = c > 0 ? Verdict::certain_miss : c == 0 ? Verdict::certain_point : Verdict::certain_overlap;
  return f;
}

// The exact stage: every slab distance is a fraction n / d with n = bound - o exact as two doubles
// (expansion.hpp) and d > 0 a float (signs folded); two fractions compare by the exact sign of
// n1 d2 - n2 d1, and tmin, tmax are the fractions t / 1. t and t_exit are rounded correctly by exact
// comparisons with the midpoints of their neighbours. Answers everything, single-point overlaps
// included; false only for a t or t_exit beyond the float range.
bool exact_stage(const Ray<float>& ray, const Box<float>& b, unsigned need, Answer& ans) {
  using Ex = detail::Expansion<8>;
  struct Frac {
    Ex n;
    double d;
  };
  auto cmp = [](const Frac& x, const Frac& y) {
    Ex r = x.n.scaled(y.d);
    r.sub(y.n.scaled(x.d));
    return r.sign();  // x.d, y.d > 0
  };
  Frac enter{Ex(ray.tmin), 1}, leave{Ex(ray.tmax), 1};
  bool bounded = std::isfinite(ray.tmax), in_face_plane = false;
  for (int i = 0; i < 3; ++i) {
    const float o = ray.o[i], d = ray.d[i], lo = b.lo[i], hi = b.hi[i];
    if (lo > hi) {
      ans.cls = Class::miss;
      return true;
    }
    if (d == 0.0f) {
      if (o < lo || o > hi) {
        ans.cls = Class::miss;
        return true;
      }
      if (o == lo || o == hi) in_face_plane = true;
      continue;
    }
    // (lo - o) / d and (hi - o) / d; for d < 0 the near one is hi, folded to (o - hi) / -d.
    Frac near{Ex::sum(lo, -double(o)), d}, far{Ex::sum(hi, -double(o)), d};
    if (d < 0.0f) {
      near = {Ex::sum(o, -double(hi)), -double(d)};
      far = {Ex::sum(o, -double(lo)), -double(d)};
    }
    if (cmp(near, enter) > 0) enter = near;
    if (!bounded || cmp(far, leave) < 0) {
      leave = far;
      bounded = true;
    }
  }
  const int c = cmp(enter, leave);
  if (c > 0) {
    ans.cls = Class::miss;
    return true;
  }
  const Ex enter_d(enter.d), leave_d(leave.d);
  if ((need & kT32) && !(detail::round_quotient_f32(enter.n, enter_d, ans.t32) &&
                         detail::round_quotient_f32(leave.n, leave_d, ans.t_exit32)))
    return false;
  if ((need & kF64) && !(detail::round_quotient_f64(enter.n, enter_d, ans.t64) &&
                         detail::round_quotient_f64(leave.n, leave_d, ans.t_exit64)))
    return false;
  ans.cls = (c == 0 || in_face_plane) ? Class::boundary : Class::interior;
  return true;
}

}  // namespace

namespace detail {

bool box_filter_stage(const Ray<float>& ray, const Box<float>& b, unsigned need, Answer& ans) {
  const Filtered f = filter(ray, b);
  if (f.verdict == Verdict::certain_miss) {
    ans.cls = Class::miss;
    return true;
  }
  if (f.verdict == Verdict::doubt) return false;
  // An exact zero end (tmin = -0, or o on a bound) is +0, as on the exact path; a tiny negative
  // quotient keeps its sign (it is not zero in double, and rounds to -0 in float).
  const double enter = f.enter + 0.0, leave = f.leave + 0.0;  // -0 + 0 = +0; any other x + 0 = x
  if (need & kT32) {
    if (!(std::fabs(enter) <= double(std::numeric_limits<float>::max()) &&
          std::fabs(leave) <= double(std::numeric_limits<float>::max())))
      return false;  // beyond the float range (t32 = +inf): the GMP path
    ans.t32 = static_cast<float>(enter);
    ans.t_exit32 = static_cast<float>(leave);
  }
  if (need & kF64) {
    ans.t64 = enter;
    ans.t_exit64 = leave;
  }
  ans.cls = (f.in_face_plane || f.verdict == Verdict::certain_point) ? Class::boundary : Class::interior;
  return true;
}
bool box_exact_stage(const Ray<float>& ray, const Box<float>& b, unsigned need, Answer& ans) {
  return exact_stage(ray, b, need, ans);
}

}  // namespace detail

Answer box(const Ray<float>& ray, const Box<float>& b, unsigned need) {
  detail::count_call();
  Answer ans;
  ans.filtered = true;
  if (!(detail::valid_ray_input(ray) && detail::finite3(b.lo) && detail::finite3(b.hi))) {
    ans.cls = Class::invalid;
    return ans;
  }
  if (detail::box_filter_stage(ray, b, need, ans)) return ans;
  ans = Answer{};
  ans.filtered = true;
  if (detail::box_exact_stage(ray, b, need, ans)) {
    detail::count_exact_stage();
    return ans;
  }
  detail::count_fallback();
  ans = trim(detail::box_exact_cgal(ray, b, need), need);
  return ans;  // one named result on every path: constructed in place (NRVO), never copied
}

Answer box_exact(const Ray<float>& ray, const Box<float>& b) { return detail::box_exact_cgal(ray, b); }

}  // namespace isect::oracle
