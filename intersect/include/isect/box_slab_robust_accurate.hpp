// isect/box_slab_robust_accurate.hpp — the accurate rung of the conservative slab test: the slab
// t's in a wider type, as slab_robust, but widened by a bound derived for that wider arithmetic
// instead of T's, and the exit rounded outwards.
//
// Precision contract (flags kConservative, kCertifiedT; proof in docs/bounds/accurate.md,
// "slab_robust_accurate")
// - Guarantee: never a false miss, for every finite input (any d_i = +-0, subnormal or huge
//   components, origin on a slab plane, flat boxes). W = double for float; for double, long double
//   where it has at least 64 significand bits and a 15-bit exponent (x86-64 Linux), else double
//   (then the guarantee holds while no slab t over- or underflows, as slab_robust's).
// - Method: slab_robust's (Williams' parallel test, the slab t's t0 = (lo_i - o_i) / d_i and t1 in
//   W, ordered by the sign of d_i, Ize's NaN-dropping updates) and its widening c = 1.5 u_W
//   (2^-53.4 for float input) of each end, tn - |tn| c and tf + |tf| c: each end moves by at least
//   one W ULP, and two roundings keep a computed near t within two ULPs above a far t it equals
//   exactly (docs/bounds/box.md, Lemmas 1-3), so an exact hit stays a hit. Halving c leaves ends at
//   the bottom of a binade unmoved: the far-origin edges (tests/intersect/box_widening_cases.hpp)
//   then have false misses. The enclosure of the exit that t_exit promises comes from its outward
//   rounding to T (u_T |exit| >> the W errors), not from c.
// - Cost of conservativeness: a hit may be reported where the exact distance between the ray and
//   the box is up to ~9 u_W |t| (about 2^-50 |t| for float input: far below a float ULP).
// - Output: t = the unwidened entry max(tn, tmin) clamped to the exit, rounded to T: within one
//   ULP of the correctly rounded entry (its W error is gamma_W(2) relative); the largest finite T
//   if it overflows (tmax = +inf only). t_exit = the widened exit min(tf_hi, tmax) rounded
//   upwards to T (x + |x| s + the smallest subnormal, s = u_T (1 + 2 u_T) + 8 u_W, then to
//   nearest), then clamped to tmax:
//   never below the exact exit, at most two ULPs above it, never above tmax; +inf only when tmax
//   is +inf. tmin <= t <= t_exit. Never NaN. A zero t or t_exit is +0.
// - Invalid input: NaN/Inf anywhere, zero direction, tmin > tmax: miss. lo_i > hi_i: miss.
// - Batched twin: batch8::box::slab_robust_accurate (batch8_accurate.hpp), bit-identical.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::box {

namespace detail {
template <class T> struct AccurateWide {
  static constexpr bool kLongDouble = std::numeric_limits<long double>::digits >= 64 &&
                                      std::numeric_limits<long double>::max_exponent >= 16384;
  using type = std::conditional_t<std::is_same_v<T, float>, double, std::conditional_t<kLongDouble, long double, double>>;
};
// t_exit's outward step s, in W (docs/bounds/accurate.md, "slab_robust_accurate", t_exit): the W
// exit is at least the exact exit (1 - 2.01 u_W), y = exit + |exit| s loses at most 3 u_W to its
// own roundings and RN_T(y) >= y (1 - u_T), so s = u_T (1 + 2 u_T) + 8 u_W keeps RN_T(y) at or
// above the exact exit (exact in W). At u_T / 2 an exit just above a T value rounds down to it
// (tests/intersect/box_widening_cases.hpp, exits_above_a_value).
template <class T, class W> constexpr W exit_step() {
  return W(unit_roundoff<T>()) * (W(1) + W(2) * W(unit_roundoff<T>())) + W(8) * unit_roundoff<W>();
}
}  // namespace detail

template <class T> BoxHit<T> slab_robust_accurate(const Ray<T>& ray, const Box<T>& box) {
  using W = typename detail::AccurateWide<T>::type;
  constexpr W inf = std::numeric_limits<W>::infinity();
  BoxHit<T> miss;
  if (!valid_ray(ray) || !all_finite(box.lo) || !all_finite(box.hi)) return miss;
  W tn = -inf, tf = inf;
  for (int i = 0; i < 3; ++i) {
    const T lo = box.lo[i], hi = box.hi[i], o = ray.o[i], d = ray.d[i];
    if (!(lo <= hi)) return miss;
    if (d == T(0)) {  // parallel: exact test, no division
      if (o < lo || o > hi) return miss;
      continue;
    }
    W t0 = (W(lo) - W(o)) / W(d);
    W t1 = (W(hi) - W(o)) / W(d);
    if (d < T(0)) std::swap(t0, t1);
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
  // slab_robust's widening (docs/bounds/box.md, Lemma 3): what the hit decision needs, and all it
  // needs; the exit's enclosure comes from the outward rounding to T below (u_T >> u_W).
  constexpr W c = W(1.5) * unit_roundoff<W>();
  const W tn_lo = tn - std::fabs(tn) * c;
  const W tf_hi = tf + std::fabs(tf) * c;
  const W tmin = W(ray.tmin), tmax = W(ray.tmax);
  const W enter = tn_lo > tmin ? tn_lo : tmin;
  const W exit = tf_hi < tmax ? tf_hi : tmax;
  if (!(enter <= exit)) return miss;
  W best = tn > tmin ? tn : tmin;
  if (best > exit) best = exit;
  T t = T(best);
  if (!(t <= std::numeric_limits<T>::max())) t = std::numeric_limits<T>::max();
  // The smallest subnormal: below 2^-126 (float) the step |exit| s is less than half a spacing.
  const W up = exit + (std::fabs(exit) * detail::exit_step<T, W>() + W(std::numeric_limits<T>::denorm_min()));
  T t_exit = T(up);
  if (t_exit > ray.tmax) t_exit = ray.tmax;
  return {true, t + T(0), t_exit + T(0)};  // + 0: a zero t is +0, never -0
}

}  // namespace isect::box
