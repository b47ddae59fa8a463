// isect::oracle::box — the filtered exact box oracle, and box_exact.
//
// The filter computes every slab distance (bound - o) / d as one quotient of an exact difference
// (checked by two_sum) and relies on the monotonicity of rounding: the computed ends of the overlap
// [enter, leave] are the roundings of the exact ones, so a strict order between them is exact, and
// their float32 conversions are the correctly rounded floats (docs/oracle-filter.md, "Box"). A
// single-point overlap (a ray through an edge or a corner, t == tmin or tmax at a face), an inexact
// difference (inputs of far apart magnitudes) and a t beyond the float range go on to the exact
// stage. Whether the ray lies in a face's plane (d_i == 0 and o_i on a bound) is a float comparison.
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
// sign of x - y: of s_x d_y - s_y d_x, two products of a double and a float (exact as two doubles each).
struct Frac {
  double s, d;
};
int cmp_frac(const Frac& x, const Frac& y) {
  detail::Expansion<4> r = detail::Expansion<4>::product(x.s, y.d);
  r.sub(detail::Expansion<4>::product(y.s, x.d));
  return r.sign();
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
  Filtered f;
  f.enter = ray.tmin;
  f.leave = ray.tmax;  // +inf when unbounded; some d_i != 0 bounds it below
  unsigned inexact = 0;
  Frac nf[3], ff[3];
  double qn[3], qf[3];
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    const float o = ray.o[i], d = ray.d[i], lo = box.lo[i], hi = box.hi[i];
    if (lo > hi) {
      f.verdict = Verdict::certain_miss;  // an empty box
      return f;
    }
    if (d == 0.0f) {
      if (o < lo || o > hi) {
        f.verdict = Verdict::certain_miss;
        return f;
      }
      if (o == lo || o == hi) f.in_face_plane = true;
      continue;
    }
    double nlo, elo, nhi, ehi;
    detail::two_sum(lo, -double(o), nlo, elo);
    detail::two_sum(hi, -double(o), nhi, ehi);
    inexact |= unsigned(elo != 0) | unsigned(ehi != 0);
    const double q_lo = nlo / double(d), q_hi = nhi / double(d);
    // For d < 0 the near bound is hi: (hi - o) / d = (o - hi) / |d|.
    const double ad = std::fabs(double(d));
    nf[k] = d > 0 ? Frac{nlo, ad} : Frac{-nhi, ad};
    ff[k] = d > 0 ? Frac{nhi, ad} : Frac{-nlo, ad};
    qn[k] = d > 0 ? q_lo : q_hi;
    qf[k] = d > 0 ? q_hi : q_lo;
    f.enter = std::max(f.enter, qn[k]);
    f.leave = std::min(f.leave, qf[k]);
    ++k;
  }
  if (inexact) return f;
  if (f.enter > f.leave) {
    f.verdict = Verdict::certain_miss;
    return f;
  }
  if (f.enter < f.leave) {
    f.verdict = Verdict::certain_overlap;
    return f;
  }
  // enter == leave as doubles: the exact ends, from the tied candidates.
  bool have_e = double(ray.tmin) == f.enter, have_l = double(ray.tmax) == f.leave;
  Frac e{ray.tmin, 1}, l{have_l ? double(ray.tmax) : 0.0, 1};
  for (int j = 0; j < k; ++j) {
    if (qn[j] == f.enter && (!have_e || cmp_frac(nf[j], e) > 0)) e = nf[j], have_e = true;
    if (qf[j] == f.leave && (!have_l || cmp_frac(ff[j], l) < 0)) l = ff[j], have_l = true;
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
  const double enter = f.enter == 0 ? 0.0 : f.enter, leave = f.leave == 0 ? 0.0 : f.leave;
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
  return trim(detail::box_exact_cgal(ray, b, need), need);
}

Answer box_exact(const Ray<float>& ray, const Box<float>& b) { return detail::box_exact_cgal(ray, b); }

}  // namespace isect::oracle
