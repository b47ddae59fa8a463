// isect::oracle::box — the filtered exact box oracle, and box_exact.
//
// The filter encloses every slab distance (bound - o) / d in a double interval (the quotient of the
// rounded difference by the exact d, stepped two ulps outward: two roundings put the exact value
// within two ulps), and the overlap [enter, leave] of [tmin, tmax] with the slabs in intervals of
// its ends.
// It answers when the ends are certainly ordered (enter.hi < leave.lo: positive length, or
// enter.lo > leave.hi: empty) and, as asked, both enclosures round to one float32. A single-point
// overlap (a ray through an edge or a corner, t == tmin or tmax at a face) needs equality, and
// double results need an exact end: those go on to the small-grid stage (exact double arithmetic
// when the inputs share a narrow grid) and, failing that, to the exact path.
// Whether the ray lies in a face's plane (d_i == 0 and o_i on a bound) is a float comparison, exact.
#include <algorithm>
#include <cmath>
#include <utility>

#include "cgal_engine.hpp"
#include "expansion.hpp"
#include "filter.hpp"
#include "isect/oracle.hpp"
#include "stages.hpp"
#include "stats.hpp"

namespace isect::oracle {
namespace {

using detail::down;
using detail::Interval;
using detail::up;

Answer trim(Answer a, unsigned need) {
  a.u32 = a.v32 = 0;
  a.u64 = a.v64 = 0;
  if (!(need & kT32)) a.t32 = a.t_exit32 = 0;
  if (!(need & kF64)) a.t64 = a.t_exit64 = 0;
  return a;
}

enum class Verdict { certain_miss, certain_overlap, doubt };

struct Filtered {
  Verdict verdict = Verdict::doubt;
  bool in_face_plane = false;
  Interval enter{0, 0}, leave{0, 0};
};

Filtered filter(const Ray<float>& ray, const Box<float>& box) {
  Filtered f;
  f.enter = {ray.tmin, ray.tmin};
  f.leave = {ray.tmax, ray.tmax};  // +inf when unbounded; some d_i != 0 bounds it below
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
    // q = fl(fl(bound - o) / d): two roundings, so the exact distance is within 2 ulps of q
    // (docs/oracle-filter.md, "Box"); one division per slab end.
    const double dd = d;
    const double q_lo = (double(lo) - double(o)) / dd, q_hi = (double(hi) - double(o)) / dd;
    const Interval a{down(down(q_lo)), up(up(q_lo))}, b{down(down(q_hi)), up(up(q_hi))};
    const Interval t_lo = dd > 0 ? a : b, t_hi = dd > 0 ? b : a;  // for d < 0 the near bound is hi
    f.enter.lo = std::max(f.enter.lo, t_lo.lo);
    f.enter.hi = std::max(f.enter.hi, t_lo.hi);
    f.leave.lo = std::min(f.leave.lo, t_hi.lo);
    f.leave.hi = std::min(f.leave.hi, t_hi.hi);
  }
  if (f.enter.lo > f.leave.hi) f.verdict = Verdict::certain_miss;
  else if (f.enter.hi < f.leave.lo) f.verdict = Verdict::certain_overlap;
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
  if (f.verdict != Verdict::certain_overlap) return false;
  if ((need & kT32) && !(rounds_to_one_float(f.enter, ans.t32) && rounds_to_one_float(f.leave, ans.t_exit32)))
    return false;
  if (need & kF64) {
    // Only a point enclosure (the end is exactly tmin or tmax) gives the double for free.
    if (!(f.enter.lo == f.enter.hi && f.leave.lo == f.leave.hi)) return false;
    ans.t64 = f.enter.lo + 0.0;  // an exact zero end (tmin = -0) is +0, as on the exact path
    ans.t_exit64 = f.leave.lo + 0.0;
  }
  ans.cls = f.in_face_plane ? Class::boundary : Class::interior;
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
