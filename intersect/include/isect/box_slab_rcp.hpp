// isect/box_slab_rcp.hpp — the BVH node tests: slab_robust's conservative slab test with the
// per-ray reciprocals computed once (products instead of quotients), in three forms.
//
// Precision contract (flag kConservative; proofs in docs/bounds/box.md, "slab_robust_rcp")
// - Guarantee: never a false miss. For every valid ray and finite box with lo <= hi, if the closed
//   box meets the segment {o + t d : tmin <= t <= tmax} in exact arithmetic, the result is a hit;
//   and the reported entry is at most the exact entry max(tmin, tnear*) rounded up to W (the
//   narrow form: to T), so a BVH may skip a node whose entry lies beyond its best hit. Float: unconditional. Double: unconditional
//   where long double is wider than double (x86-64 and AArch64 Linux), as slab_robust.
// - Method (Williams et al. 2005, Ize 2013, as slab_robust): per axis, d_i == 0 (either sign) is
//   the parallel case, decided exactly by lo_i <= o_i <= hi_i; otherwise the per-ray reciprocal
//   inv_i = 1 / d_i (in the wide type W: double for float, long double for double) multiplies
//   (lo_i - o_i) and (hi_i - o_i), near and far plane chosen by the sign of d_i; the interval is
//   clipped to [tmin, tmax]. Hit iff enter <= exit. The forms differ in where the widening goes:
//   * widening (`slab_robust_rcp`, any valid ray): in W, each slab t is three roundings from the
//     exact one; the interval is widened after the max/min, tnear - |tnear| c_W and
//     tfar + |tfar| c_W with c_W = RcpWidening<T>::wide = 4 u_W (a power of two: |t| c_W is exact).
//   * folded (`slab_robust_rcp_folded`, rays with tmin >= 0): in W, the widening folded into the
//     reciprocals, inv_n = inv (1 - c_W) for near planes and inv_f = inv (1 + c_W) for far planes:
//     four roundings, nothing after the max/min. For tmin < 0 (a negative exact tnear would move
//     up) the row runs the widening form.
//   * narrow (`slab_robust_rcp_narrow`, the BVH's common case): the folded form computed in T
//     itself, t = fl(fl(lo - o) * fin) with fin = T(inv (1 - c_T)), fif = T(inv (1 + c_T)),
//     c_T = RcpWidening<T>::narrow (about 2 u_T), on rays with tmin >= 0 whose origin and direction lie
//     in T's tame range (RcpRange<T>) against boxes in that range, where no T operation
//     overflows or underflows; outside it the row runs the folded (or widening) form.
//   All widenings live in RcpWidening<T>; the ranges in RcpRange<T>.
// - Output (the registry rows): t = the conservative entry rounded to T (a few ULPs below the
//   exact entry at most, never NaN, finite: clamped to the largest T), t_exit = the widened exit
//   clipped to tmax, rounded to T (<= tmax; +inf only for tmax = +inf); t <= t_exit. A zero t is +0.
//   Not bit-identical to slab_robust (which divides), hence its own names.
// - Invalid input: NaN/Inf anywhere, zero direction, tmin > tmax: miss. lo_i > hi_i: miss.
// The N-wide node kernels (isect/bvh_node.hpp) are lane-for-lane twins of rcp_test() below.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "isect/box_slab_robust.hpp"
#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::box {

// The wide type of the forms computed in W (slab_robust's: double for float, long double for
// double where it is wider, else T).
template <class T> using RcpWide = typename detail::RobustWide<T>::type;

// The widenings, in one place: each is the least constant the proof admits for the arithmetic of
// its form (docs/bounds/box.md, "slab_robust_rcp"); tests/intersect/box_rcp_widening.cpp pins exact
// touching rays that each form misses with its constant halved.
// - wide = 4 u_W: a W form's slab t carries three roundings of W before its widening (the widening
//   form rounds once more after it, the folded form once more inside it), so a near end over a far
//   end is at most (1 + 2u_W)^3 (1 - c) / (1 + c) of their exact ratio, below 1 for c > 3 u_W; 4 u_W
//   is the least power of two above (|t| c and 1 -+ c stay exact). Halved (2 u_W) the widening form
//   misses touching rays.
// - narrow = 2 u_T (float): the narrow form's t = RN_T(RN_T(p - o) fin) has two T and two W roundings
//   before the product's: the ratio is at most (1 - c) / (1 + c) (1 + 2u)^2 (1 + 2u_W)^2, below 1
//   for c = 2u_T because float's (2u)^2 = 2^-46 exceeds the W terms (4 u_W = 2^-51); the product's
//   rounding to nearest cannot then reverse the order. For double (W = long double, 4 u_W = 2^-62
//   over u^2 = 2^-106) c = 2u_T + 2u_W is the least, 2u_T + 4u_W keeps a first-order margin; with W
//   = T itself the ratio has (1 + 2u)^3, hence 4 u_T. Halved, the float and the double constant
//   each miss touching rays (W = T does not occur on x86-64 or AArch64 Linux).
// - The entry: the W forms' near end is below its exact value where that is >= 0; in the widening
//   form a negative one (tmin < 0) can be above it by O(u_W^2) of it, less than the spacing of W
//   numbers there; the narrow form's is its value before the product's rounding (below the exact
//   one) rounded to nearest T. So the entry is at most the exact entry rounded up to W (narrow: to
//   T): no T value (a best hit, tmin, tmax) lies between them, and every comparison the BVH makes
//   is the exact one's.
template <class T> struct RcpWidening {
  using W = RcpWide<T>;
  static constexpr W wide = W(4) * unit_roundoff<W>();
  static constexpr T narrow = std::is_same_v<W, T>       ? T(4) * unit_roundoff<T>()
                              : std::is_same_v<T, float> ? T(2) * unit_roundoff<T>()
                                                         : T(2) * unit_roundoff<T>() + T(4) * unit_roundoff<W>();
  static constexpr W near_wide = W(1) - wide, far_wide = W(1) + wide;  // exact
  static constexpr W near_narrow = W(1) - W(narrow), far_narrow = W(1) + W(narrow);  // exact
};

// The narrow form's range: every box coordinate and origin component 0 or of magnitude in
// [2^coord_lo, 2^coord_hi], every non-zero direction component of magnitude in [2^-dir, 2^dir];
// then (lo - o) * fin stays normal in T (float: |t| in [2^-124, 2^82]; double: [2^-853, 2^802]).
template <class T> struct RcpRange;
template <> struct RcpRange<float> {
  static constexpr int coord_lo = -60, coord_hi = 40, dir = 40;
  static constexpr float min_coord = 0x1p-60f, max_coord = 0x1p40f, min_dir = 0x1p-40f, max_dir = 0x1p40f;
};
template <> struct RcpRange<double> {
  static constexpr int coord_lo = -400, coord_hi = 400, dir = 400;
  static constexpr double min_coord = 0x1p-400, max_coord = 0x1p400, min_dir = 0x1p-400, max_dir = 0x1p400;
};
// (Bitwise | and &: no branches; false for NaN and +-inf.)
template <class T> inline bool rcp_tame_coord(T x) {
  const T a = std::fabs(x);
  return (a == T(0)) | ((a >= RcpRange<T>::min_coord) & (a <= RcpRange<T>::max_coord));
}
template <class T> inline bool rcp_tame_dir(T x) {
  const T a = std::fabs(x);
  return (a == T(0)) | ((a >= RcpRange<T>::min_dir) & (a <= RcpRange<T>::max_dir));
}
template <class T> inline bool rcp_tame_box(const Box<T>& b) {
  for (int a = 0; a < 3; ++a)
    if (!rcp_tame_coord(b.lo[a]) || !rcp_tame_coord(b.hi[a])) return false;
  return true;
}

enum class RcpForm : std::uint8_t { narrow = 0, folded = 1, widening = 2 };
inline const char* rcp_form_name(RcpForm f) {
  switch (f) {
    case RcpForm::narrow: return "slab_robust_rcp_narrow";
    case RcpForm::folded: return "slab_robust_rcp_folded";
    case RcpForm::widening: return "slab_robust_rcp";
  }
  return "?";
}

// A ray prepared once for every box it is tested against. Build it with rcp_ray(); a ray that is
// not valid_ray() has valid == false and every test misses.
template <class T> struct RcpRay {
  using W = RcpWide<T>;
  W o[3], inv[3];             // the origin in W, 1/d (0 on a parallel axis)
  W inv_n[3], inv_f[3];       // the folded form's near and far reciprocals
  T no[3], nin[3], nif[3];    // the narrow form: origin, near and far reciprocals in T
  bool par[3];                // d_i == 0
  bool neg[3];                // d_i < 0: the near plane is hi
  bool any_par;
  bool valid;
  bool fold;                  // tmin >= 0: the folded forms apply
  bool tame;                  // fold, and origin and direction in RcpRange<T>: the narrow form applies
  T tmin;
};

template <class T> inline RcpRay<T> rcp_ray(const Ray<T>& r) {
  using W = RcpWide<T>;
  using C = RcpWidening<T>;
  RcpRay<T> q{};
  q.valid = valid_ray(r);
  q.tmin = r.tmin;
  q.tame = true;
  for (int a = 0; a < 3; ++a) {
    q.par[a] = r.d[a] == T(0);
    q.neg[a] = r.d[a] < T(0);
    q.o[a] = W(r.o[a]);
    q.inv[a] = q.par[a] ? W(0) : W(1) / W(r.d[a]);
    q.inv_n[a] = q.inv[a] * C::near_wide;
    q.inv_f[a] = q.inv[a] * C::far_wide;
    q.no[a] = r.o[a];
    q.nin[a] = T(q.inv[a] * C::near_narrow);
    q.nif[a] = T(q.inv[a] * C::far_narrow);
    q.tame = q.tame && rcp_tame_coord(r.o[a]) && rcp_tame_dir(r.d[a]);
  }
  q.any_par = q.par[0] || q.par[1] || q.par[2];
  q.fold = r.tmin >= T(0);
  q.tame = q.tame && q.fold && q.valid;
  return q;
}

// rcp_ray() for a caller that takes the narrow form whenever the ray allows it (a BVH whose boxes
// are all tame): when the ray is tame (valid_ray, tmin >= 0, origin and direction in RcpRange<T>),
// sets the fields the narrow form reads (par, neg, any_par, no, nin, nif, tmin; valid, fold and
// tame true) to rcp_ray's values and returns true; the W fields are left as they were. Otherwise
// returns false and leaves q alone (take rcp_ray() then). The tests are bitwise and-ed, not
// short-circuited: this runs once per ray, and rcp_ray's branches cost more than its divisions.
template <class T> inline bool rcp_ray_narrow(const Ray<T>& r, RcpRay<T>& q) {
  using W = RcpWide<T>;
  using C = RcpWidening<T>;
  // valid_ray and tame together: tame components are finite; a zero direction and a tmin that is
  // negative, not finite or above tmax (or a NaN tmax) are the rest of valid_ray's tests.
  const bool ok = (r.tmin >= T(0)) & (r.tmin <= std::numeric_limits<T>::max()) & (r.tmin <= r.tmax) &
                  ((r.d.x != T(0)) | (r.d.y != T(0)) | (r.d.z != T(0))) & rcp_tame_coord(r.o.x) &
                  rcp_tame_coord(r.o.y) & rcp_tame_coord(r.o.z) & rcp_tame_dir(r.d.x) & rcp_tame_dir(r.d.y) &
                  rcp_tame_dir(r.d.z);
  if (!ok) return false;
  auto axis = [&](int a) {  // called per axis (a loop here was not unrolled)
    q.par[a] = r.d[a] == T(0);
    q.neg[a] = r.d[a] < T(0);
    const W inv = q.par[a] ? W(0) : W(1) / W(r.d[a]);  // rcp_ray's q.inv[a]
    q.no[a] = r.o[a];
    q.nin[a] = T(inv * C::near_narrow);
    q.nif[a] = T(inv * C::far_narrow);
  };
  axis(0);
  axis(1);
  axis(2);
  q.any_par = q.par[0] | q.par[1] | q.par[2];
  q.valid = q.fold = q.tame = true;
  q.tmin = r.tmin;
  return true;
}

// The form a ray takes: narrow when it and the boxes (box_tame) lie in the narrow range, else
// folded when tmin >= 0, else widening.
template <class T> inline RcpForm rcp_form(const RcpRay<T>& q, bool box_tame) {
  return q.tame && box_tame ? RcpForm::narrow : q.fold ? RcpForm::folded : RcpForm::widening;
}

// One box in one form: whether the prepared ray (valid) enters it within [tmin, tmax], and its
// conservative entry (W; the narrow form's T entry widened exactly). The form's precondition
// (folded: tmin >= 0; narrow: tame ray and box) is the caller's; the box must be finite with
// lo <= hi (a BVH's node boxes are). The N-wide kernels of bvh_node.hpp compute the same per lane.
template <class T>
inline bool rcp_test(const RcpRay<T>& r, RcpForm form, const Box<T>& b, T tmax, RcpWide<T>& entry, RcpWide<T>& exit) {
  using W = RcpWide<T>;
  if (form == RcpForm::narrow) {
    T tn = r.tmin, tf = tmax;
    for (int a = 0; a < 3; ++a) {
      if (r.par[a]) {
        if (r.no[a] < b.lo[a] || r.no[a] > b.hi[a]) return false;
        continue;
      }
      const T nearp = r.neg[a] ? b.hi[a] : b.lo[a], farp = r.neg[a] ? b.lo[a] : b.hi[a];
      const T t0 = (nearp - r.no[a]) * r.nin[a], t1 = (farp - r.no[a]) * r.nif[a];
      tn = t0 > tn ? t0 : tn;
      tf = t1 < tf ? t1 : tf;
    }
    entry = W(tn);
    exit = W(tf);
    return tn <= tf;
  }
  const bool fold = form == RcpForm::folded;
  W tn = -std::numeric_limits<W>::infinity(), tf = std::numeric_limits<W>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (r.par[a]) {
      if (r.no[a] < b.lo[a] || r.no[a] > b.hi[a]) return false;
      continue;
    }
    const W nearp = W(r.neg[a] ? b.hi[a] : b.lo[a]), farp = W(r.neg[a] ? b.lo[a] : b.hi[a]);
    const W t0 = (nearp - r.o[a]) * (fold ? r.inv_n[a] : r.inv[a]);
    const W t1 = (farp - r.o[a]) * (fold ? r.inv_f[a] : r.inv[a]);
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
  constexpr W c = RcpWidening<T>::wide;
  const W lo = fold ? tn : tn - std::fabs(tn) * c, hi = fold ? tf : tf + std::fabs(tf) * c;
  const W tmn = W(r.tmin), tmx = W(tmax);
  entry = lo > tmn ? lo : tmn;
  exit = hi < tmx ? hi : tmx;
  return entry <= exit;
}

namespace detail {
// The rows' input test: a valid ray and a finite box with lo <= hi.
template <class T> inline bool rcp_row_input(const Ray<T>& ray, const Box<T>& box) {
  if (!valid_ray(ray) || !all_finite(box.lo) || !all_finite(box.hi)) return false;
  for (int a = 0; a < 3; ++a)
    if (!(box.lo[a] <= box.hi[a])) return false;
  return true;
}
// A row on input that passed rcp_row_input, with q = rcp_ray(ray).
template <class T> inline BoxHit<T> rcp_row_prepared(const Ray<T>& ray, const RcpRay<T>& q, const Box<T>& box, RcpForm want) {
  using W = RcpWide<T>;
  BoxHit<T> miss;
  RcpForm form = want;
  if (form == RcpForm::narrow && !(q.tame && rcp_tame_box(box))) form = RcpForm::folded;
  if (form == RcpForm::folded && !q.fold) form = RcpForm::widening;
  W enter, exit;
  if (!rcp_test(q, form, box, ray.tmax, enter, exit)) return miss;
  // enter and exit lie in [tmin, tmax]; rounding to nearest is monotone, tmin and tmax are T values.
  T t = T(enter);
  if (!(t <= std::numeric_limits<T>::max())) t = std::numeric_limits<T>::max();
  T te = T(exit);
  if (t > te) te = t;  // only when the entry was clamped to the largest T (tmax = +inf)
  return {true, t + T(0), te + T(0)};
}
template <class T> inline BoxHit<T> rcp_row(const Ray<T>& ray, const Box<T>& box, RcpForm want) {
  if (!rcp_row_input(ray, box)) return {};
  return rcp_row_prepared(ray, rcp_ray(ray), box, want);
}
}  // namespace detail

// The row of form `want` (slab_robust_rcp, _folded, _narrow: rcp_form_name(want)) on a ray
// prepared once, q = rcp_ray(ray): bit-identical to the row on (ray, box), for a caller that
// tests one ray with several rows (a campaign) and computes the reciprocals once for all.
template <class T> BoxHit<T> slab_robust_rcp_form(const Ray<T>& ray, const RcpRay<T>& q, const Box<T>& box, RcpForm want) {
  if (!detail::rcp_row_input(ray, box)) return {};
  return detail::rcp_row_prepared(ray, q, box, want);
}

template <class T> BoxHit<T> slab_robust_rcp(const Ray<T>& ray, const Box<T>& box) {
  return detail::rcp_row(ray, box, RcpForm::widening);
}
template <class T> BoxHit<T> slab_robust_rcp_folded(const Ray<T>& ray, const Box<T>& box) {
  return detail::rcp_row(ray, box, RcpForm::folded);
}
template <class T> BoxHit<T> slab_robust_rcp_narrow(const Ray<T>& ray, const Box<T>& box) {
  return detail::rcp_row(ray, box, RcpForm::narrow);
}

}  // namespace isect::box
