// isect/box_slab_robust.hpp — the conservative slab test, after Ize 2013, "Robust BVH Ray
// Traversal" (JCGT 2(2)) and Williams, Barrus, Morley, Shirley 2005, "An Efficient and Robust
// Ray-Box Intersection Algorithm" (JGT 10(1)).
//
// Precision contract (flag kConservative; proof in docs/bounds/box.md, "slab_robust")
// - Guarantee: never a false miss. For every finite input (any d_i = ±0, subnormal or huge
//   components, origin exactly on a slab plane, flat boxes, coordinates up to the largest finite T)
//   if the closed box meets the ray segment {o + t d : tmin <= t <= tmax} in exact arithmetic, the
//   result is a hit. Float: unconditional. Double: unconditional where long double is wider than
//   double in precision and range (x86-64 and AArch64 Linux); elsewhere the double version falls
//   back to double arithmetic and the guarantee holds only while no slab t over- or underflows.
// - Method: per axis, d_i == 0 (either sign) is the parallel case, decided exactly by
//   lo_i <= o_i <= hi_i (Williams: no 0·inf ever formed). Otherwise t0 = (lo_i - o_i) / d_i and
//   t1 = (hi_i - o_i) / d_i are computed in a wider type W (double for float, long double for
//   double), where the inputs are exact, nothing can overflow or underflow, and each slab t is two
//   roundings of W from the exact one. The pair is ordered by the sign of d_i (Williams), the
//   running interval updated in the NaN-dropping order t > tnear ? t : tnear (Ize). Then, as Ize
//   does, the far t is widened, tfar + |tfar|·c, and the near t lowered, tnear - |tnear|·c, here
//   with c = 1.5 u_W (u_W the unit roundoff of W, 2^-53 for float), not Ize's 2gamma(3) of T: the
//   slab ts are computed in W, and the proof (docs/bounds/box.md, "slab_robust") needs only that
//   each widened end moves by at least one ULP of W. Two roundings keep a computed near t and far t
//   whose exact values are in order within two W ULPs of each other; c > u_W moves each end by one
//   ULP or more, and c = 1.5 u_W is the exact W constant that does so with room for the rounding
//   of |t|·c. Half of it (0.75 u_W) leaves t near the bottom of a binade unmoved, and the test
//   family "far-origin edges" (tests/intersect/box_widening_cases.hpp) then has false misses.
//   Against tmin and tmax no widening is needed in float (tmax·d_i is exact in double, so a
//   monotone rounding never carries a slab t across tmax); in double (W = long double) it is, and
//   the same one-ULP move covers it.
// - Hit iff max(tmin, tnear_lowered) <= min(tmax, tfar_widened), decided in W.
// - Cost of conservativeness: a false hit needs the exact clipped interval to be empty by at most
//   9 u_W·max(|tnear|, |tfar|) (about 1e-15·|t| for float, far below one float ULP).
// - Output: t_exit = min(tmax, tfar_widened) rounded to T (<= tmax, the widened exit, as Ize);
//   t = the unwidened entry (the best estimate, one rounding from W to T: within 1 ULP plus
//   gamma_W(2) of the exact entry), clamped into [tmin, t_exit]. t is finite (an entry beyond the
//   largest finite T, possible only with tmax = +inf and a tiny d_i, is reported as the largest
//   finite T); t_exit is +inf only when tmax is +inf. Never NaN. A zero t or t_exit is +0.
// - Invalid input: NaN/Inf anywhere, zero direction, tmin > tmax: miss. lo_i > hi_i on any axis:
//   miss (the exact answer is empty too). lo_i == hi_i (flat) is a valid closed box.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::box {

namespace detail {
// W is good enough for T when it has at least 8 more bits of precision and an exponent range that
// holds every quotient (finite T difference) / (non-zero T) as a normal number.
template <class T, class W> constexpr bool robust_wide_enough() {
  using LT = std::numeric_limits<T>;
  using LW = std::numeric_limits<W>;
  return LW::digits >= LT::digits + 8 &&
         LW::max_exponent > LT::max_exponent + 1 - (LT::min_exponent - LT::digits) + 1 &&
         LW::min_exponent - 1 < (LT::min_exponent - LT::digits) - LT::max_exponent - 1;
}
template <class T> struct RobustWide {
  using type = std::conditional_t<robust_wide_enough<T, double>(), double,
                                  std::conditional_t<robust_wide_enough<T, long double>(), long double, T>>;
};
}  // namespace detail

// True when slab_robust<T> runs in a wider type and its guarantee is unconditional.
template <class T> constexpr bool slab_robust_unconditional() {
  return !std::is_same_v<typename detail::RobustWide<T>::type, T>;
}

template <class T> BoxHit<T> slab_robust(const Ray<T>& ray, const Box<T>& box) {
  using W = typename detail::RobustWide<T>::type;
  constexpr W inf = std::numeric_limits<W>::infinity();
  BoxHit<T> miss;
  if (!valid_ray(ray) || !all_finite(box.lo) || !all_finite(box.hi)) return miss;
  W tn = -inf, tf = inf;  // the slabs' interval, before [tmin, tmax]
  for (int i = 0; i < 3; ++i) {
    const T lo = box.lo[i], hi = box.hi[i], o = ray.o[i], d = ray.d[i];
    if (!(lo <= hi)) return miss;
    if (d == T(0)) {  // parallel: exact test, no division
      if (o < lo || o > hi) return miss;
      continue;
    }
    // Exact inputs in W; a difference of two T values and its quotient by a non-zero T are
    // representable as normal W numbers, so each is a single rounding.
    W t0 = (W(lo) - W(o)) / W(d);
    W t1 = (W(hi) - W(o)) / W(d);
    if (d < T(0)) std::swap(t0, t1);
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
  // 1.5 u_W, exact; the proof (docs/bounds/box.md) needs c > u_W so that each end moves.
  const W widen = W(1.5) * unit_roundoff<W>();
  const W tn_lo = tn - std::fabs(tn) * widen;  // -inf stays -inf
  const W tf_hi = tf + std::fabs(tf) * widen;  // +inf stays +inf
  const W tmin = W(ray.tmin), tmax = W(ray.tmax);
  const W enter = tn_lo > tmin ? tn_lo : tmin;
  const W exit = tf_hi < tmax ? tf_hi : tmax;
  if (!(enter <= exit)) return miss;
  // Report the best entry estimate, kept inside [tmin, exit] so that t <= t_exit after rounding
  // (rounding to nearest is monotone and tmin, tmax are T values).
  W best = tn > tmin ? tn : tmin;
  if (best > exit) best = exit;
  T t = T(best);
  if (!(t <= std::numeric_limits<T>::max())) t = std::numeric_limits<T>::max();
  return {true, t + T(0), T(exit) + T(0)};  // + 0: a zero t is +0, never -0
}

}  // namespace isect::box
