// isect/offset.hpp — building a secondary ray from a hit point (the tracer's self-intersection
// avoidance). Strategies (the name is what `isect render --offset` takes):
//   none        origin p, tmin 0: the rounded p lies on either side of the surface, so the new
//               ray can re-hit the surface it leaves at t ~ 0 (shadow acne);
//   eps-ray     origin p, tmin = eps (in units of dir, like every t): skips hits closer than that
//               (scale-dependent; fails for grazing directions, where the surface stays near);
//   eps-normal  origin p + eps n', n' the unit normal turned to the side of the new direction;
//   scaled-eps  origin p + eps max(1, |p|_inf) n': eps relative to the hit point's magnitude (as
//               Mitsuba's spawn_ray does), so the offset grows with the coordinates' ULPs;
//   rtg6        Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection",
//               Ray Tracing Gems ch. 6: p moved along n' by an integer number of ULPs per
//               component (int_scale * n'_c, so relative to |p_c|), and by a fixed float_scale * n'_c
//               for components with |p_c| < origin, where ULPs are too fine; tmin 0;
//   error-bound pbrt-v4's approach: the hit point comes with a bound on its error
//               (isect/hit_point.hpp, per primitive), and the origin moves along n' just past that
//               bound (its projection on the normal, the normal's own error and the surface's
//               curvature included), each component rounded away from p; tmin 0;
//   skip-self   origin p, tmin 0, and the ray ignores the primitive it leaves, as production
//               tracers do by primitive id (isect/skip_self.hpp says what is skipped per primitive:
//               every hit on a planar one, only the root at the origin on a curved one);
//   skip-self+rtg6, skip-self+error-bound: both the offset origin and the skip.
// secondary_ray builds the ray (origin, tmin); the skip is the traversal's part (skips_self()).
//
// Contract
// - n need not be unit length (it is normalized here) and may face either way: it is turned to
//   the side of dir (dot(n, dir) >= 0 keeps it), as needed for reflection and transmission alike.
// - rtg6 constants: float: origin = 1/32, float_scale = 1/65536, int_scale = 256 (the paper's).
//   double: origin = 1/32, float_scale = 2^-45, int_scale = 256. The ULP count and the
//   absolute offset measured in units of the precision's epsilon (float_scale = 2^7 eps) stay the
//   same, because the error of a computed hit point scales with eps (docs/bounds/offset.md).
// - A component whose ULP step would leave the finite range keeps its value (nothing larger than
//   it is representable); |p| near FLT_MAX is not a meaningful scene anyway.
// - error-bound: with the SurfacePoint of isect/hit_point.hpp (X the exact surface point it
//   stands for, n_error < 1/4) the origin lies strictly inside the ball of radius 1 / (2k) that
//   touches X's tangent plane at X on n's side, which the surface does not enter (k the curvature
//   bound; a half-space for k = 0; docs/bounds/offset.md); with n_error >= 1/4
//   (the normal's direction is not known), or an error ball reaching past about a quarter of the
//   curvature radius (4.25 k rho >= 1), the offset is 4 (|p_error| + 3u |p|), uncertified.
//   With a SurfacePoint that has no error bound (p_error = 0) it is a one-ULP step off p.
// - NaN safety: a non-finite p or dir is passed through, so the returned ray fails valid_ray and
//   every routine misses it. A zero or non-finite n cannot give an offset: eps-normal, scaled-eps,
//   rtg6 and error-bound then return origin p unchanged (tmin 0). A non-finite or negative eps is
//   treated as 0 (the tracer's command line refuses it). eps > tmax leaves tmin > tmax: a ray that
//   every routine misses, as nothing is in range.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>

#include <glm/geometric.hpp>

#include "isect/fp.hpp"
#include "isect/hit_point.hpp"
#include "isect/types.hpp"

namespace isect {

enum class OffsetStrategy {
  none, eps_ray, eps_normal, scaled_eps, rtg6, error_bound, skip_self, skip_self_rtg6, skip_self_error_bound
};

inline constexpr OffsetStrategy kOffsetStrategies[] = {
    OffsetStrategy::none,      OffsetStrategy::eps_ray,     OffsetStrategy::eps_normal,
    OffsetStrategy::scaled_eps, OffsetStrategy::rtg6,       OffsetStrategy::error_bound,
    OffsetStrategy::skip_self, OffsetStrategy::skip_self_rtg6, OffsetStrategy::skip_self_error_bound};

inline const char* offset_strategy_name(OffsetStrategy s) {
  switch (s) {
    case OffsetStrategy::none: return "none";
    case OffsetStrategy::eps_ray: return "eps-ray";
    case OffsetStrategy::eps_normal: return "eps-normal";
    case OffsetStrategy::scaled_eps: return "scaled-eps";
    case OffsetStrategy::rtg6: return "rtg6";
    case OffsetStrategy::error_bound: return "error-bound";
    case OffsetStrategy::skip_self: return "skip-self";
    case OffsetStrategy::skip_self_rtg6: return "skip-self+rtg6";
    case OffsetStrategy::skip_self_error_bound: return "skip-self+error-bound";
  }
  return "?";
}

// The strategy with this exact name (offset_strategy_name), or nothing.
inline std::optional<OffsetStrategy> parse_offset_strategy(std::string_view name) {
  for (OffsetStrategy s : kOffsetStrategies)
    if (name == offset_strategy_name(s)) return s;
  return std::nullopt;
}

// Whether eps means anything to the strategy (eps-ray, eps-normal, scaled-eps).
inline bool offset_uses_epsilon(OffsetStrategy s) {
  return s == OffsetStrategy::eps_ray || s == OffsetStrategy::eps_normal || s == OffsetStrategy::scaled_eps;
}
// Whether the ray skips the primitive it leaves (isect/skip_self.hpp); the traversal's part.
inline bool skips_self(OffsetStrategy s) {
  return s == OffsetStrategy::skip_self || s == OffsetStrategy::skip_self_rtg6 ||
         s == OffsetStrategy::skip_self_error_bound;
}
// The origin rule alone: skip-self -> none, skip-self+rtg6 -> rtg6, skip-self+error-bound -> error-bound.
inline OffsetStrategy origin_rule(OffsetStrategy s) {
  switch (s) {
    case OffsetStrategy::skip_self: return OffsetStrategy::none;
    case OffsetStrategy::skip_self_rtg6: return OffsetStrategy::rtg6;
    case OffsetStrategy::skip_self_error_bound: return OffsetStrategy::error_bound;
    default: return s;
  }
}
// Whether the strategy wants the hit point interpolated on the surface (rtg6's premise: the
// point's error relative to its own coordinates) rather than o + t d.
inline bool offset_wants_surface_point(OffsetStrategy s) {
  const OffsetStrategy o = origin_rule(s);
  return o == OffsetStrategy::rtg6 || o == OffsetStrategy::error_bound;
}

template <class T> struct Rtg6Constants;
template <> struct Rtg6Constants<float> {
  static constexpr float origin = 1.0f / 32.0f;
  static constexpr float float_scale = 1.0f / 65536.0f;
  static constexpr float int_scale = 256.0f;
};
template <> struct Rtg6Constants<double> {
  static constexpr double origin = 1.0 / 32.0;
  static constexpr double float_scale = 0x1p-45;  // 2^-16 * 2^-29: same multiple (2^7) of eps
  static constexpr double int_scale = 256.0;
};

namespace detail {
inline float step_ulps(float x, std::int64_t k) {
  std::int32_t i;
  std::memcpy(&i, &x, 4);
  i = std::int32_t(std::int64_t(i) + (x < 0 ? -k : k));  // sign-magnitude: move the magnitude
  float r;
  std::memcpy(&r, &i, 4);
  return r;
}
inline double step_ulps(double x, std::int64_t k) {
  std::int64_t i;
  std::memcpy(&i, &x, 8);
  i += x < 0 ? -k : k;
  double r;
  std::memcpy(&r, &i, 8);
  return r;
}

// The unit normal on the side of dir, or false when n has no direction.
template <class T> bool side_normal(const vec3<T>& n, const vec3<T>& dir, vec3<T>& out) {
  if (!all_finite(n)) return false;
  const T len = glm::length(n);
  if (!(len > T(0)) || !std::isfinite(len)) return false;
  out = n / len;
  if (glm::dot(out, dir) < T(0)) out = -out;
  return true;
}
}  // namespace detail

// Wächter & Binder's offset of p along the unit normal n (n already on the wanted side).
template <class T> vec3<T> offset_point_rtg6(const vec3<T>& p, const vec3<T>& n) {
  using K = Rtg6Constants<T>;
  vec3<T> r;
  for (int c = 0; c < 3; ++c) {
    if (std::fabs(p[c]) < K::origin) {
      r[c] = p[c] + K::float_scale * n[c];
    } else {
      const std::int64_t k = std::int64_t(K::int_scale * n[c]);  // truncation, as in the paper
      const T moved = detail::step_ulps(p[c], k);
      r[c] = std::isfinite(moved) ? moved : p[c];
    }
  }
  return r;
}

// error-bound's step length along the unit normal n (already on the wanted side), and whether it
// is certified (docs/bounds/offset.md, "error-bound"); offset_point_error_bound takes the step.
template <class T> struct ErrorBoundStep {
  T d;
  bool certified;
};
template <class T> ErrorBoundStep<T> error_bound_step(const SurfacePoint<T>& sp, const vec3<T>& n) {
  using detail::vabs;
  constexpr T u = unit_roundoff<T>();
  const vec3<T>& p = sp.p;
  const vec3<T> e = sp.p_error;
  // The rounding away moves r_c off m_c = fl(p_c + fl(d n_c)) by at most 1.5 ulp(m_c) <= 3u |m_c| +
  // 1.5 denorm_min, in n_c's direction; m's magnitude is that of p plus the offset (whose part is
  // charged to the denominator below). ulp(p) would not do: m can lie binades above p.
  constexpr T kStep = T(3) * u * (T(1) + T(8) * u);
  const T le = glm::length(e), lu = kStep * glm::length(p) + T(3) * std::numeric_limits<T>::denorm_min();
  const T sigma = sp.n_error;
  T d = T(4) * (le + lu);  // uncertified: the normal's direction or the surface's bend is not known
  if (sigma < T(0.25)) {
    // |n - N| <= delta (docs/bounds/offset.md, "The tilt"): 2 sin(theta / 2) <= 1.0081 sigma for
    // sigma < 1/4, plus 3.6u for n = fl(n' / fl(|n'|)); 1.01 and 4u cover both and delta's own two
    // roundings. The origin's height over X's tangent plane is then at least A d - B, A = n.N minus
    // the roundings of d n_c and of the step away (1 - 6u - delta^2 / 2), B = sum |n_c| e_c +
    // delta (|e| + lu).
    const T delta = T(1.01) * sigma + T(4) * u;
    const T A = (T(1) - T(6) * u) - delta * delta * T(0.5);
    const T d0 = (glm::dot(vabs(n), e) + delta * (le + lu)) / A;
    // A curvature bound k keeps the surface out of the ball of radius 1 / (2k) tangent at X on N's
    // side; the origin is in it when its height exceeds k |r - X|^2, |r - X| <= rho + (1 + 8u)(d - d0).
    // The least such d is d0 + k rho^2 / A to first order (the factor 1 is exact for a sphere); the
    // quadratic's exact root is below k rho^2 / (A - 3 (1 + 8u) k rho) while 4.25 k rho < A
    // (docs/bounds/offset.md, "The bend"). Beyond that no offset is certified.
    const T rho = (le + lu) + d0 * (T(1) + T(8) * u);
    const T kr = sp.curvature * rho;
    if (T(4.25) * kr < A) {
      // 1 + gamma(28), 1 + gamma(10): the roundings of the formula (docs/bounds/offset.md,
      // "Rounding of the offset"); they move d by O(u) of itself, which no input resolves.
      const T bend = kr * rho / (A - kr * (T(3) * (T(1) + T(32) * u))) * (T(1) + gamma<T>(28));
      return {(d0 + bend) * (T(1) + gamma<T>(10)), true};
    }
  }
  return {d, false};
}

// error-bound's origin: p moved by error_bound_step along n, each moved component rounded away from p.
template <class T> vec3<T> offset_point_error_bound(const SurfacePoint<T>& sp, const vec3<T>& n) {
  const vec3<T>& p = sp.p;
  const T d = error_bound_step(sp, n).d;
  if (!std::isfinite(d)) return p;
  vec3<T> r;
  for (int c = 0; c < 3; ++c) {
    const T m = p[c] + d * n[c];
    // Away from p by one spacing: with m's own rounding, r_c - (p_c + fl(d n_c)) then has n_c's
    // sign and is at most 1.5 spacings of m, which lu bounds (docs/bounds/offset.md, "The step away").
    r[c] = n[c] > T(0) ? next_up(m) : n[c] < T(0) ? next_down(m) : m;
    if (!std::isfinite(r[c])) r[c] = p[c];
  }
  return r;
}

// The secondary ray leaving the surface point sp in direction dir (the skip of skip-self is the
// traversal's part: skips_self()).
template <class T>
Ray<T> secondary_ray(OffsetStrategy s, const SurfacePoint<T>& sp, const vec3<T>& dir, T eps,
                     T tmax = std::numeric_limits<T>::infinity()) {
  if (!(eps >= T(0)) || !std::isfinite(eps)) eps = T(0);
  const vec3<T>& p = sp.p;
  Ray<T> r{p, dir, T(0), tmax};
  if (!all_finite(p) || !all_finite(dir)) return r;  // fails valid_ray downstream
  vec3<T> ns;
  switch (origin_rule(s)) {
    case OffsetStrategy::none: break;
    case OffsetStrategy::eps_ray: r.tmin = eps; break;
    case OffsetStrategy::eps_normal:
      if (detail::side_normal(sp.n, dir, ns)) r.o = p + eps * ns;
      break;
    case OffsetStrategy::scaled_eps:
      if (detail::side_normal(sp.n, dir, ns)) {
        const T m = std::max({T(1), std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        r.o = p + (eps * m) * ns;
      }
      break;
    case OffsetStrategy::rtg6:
      if (detail::side_normal(sp.n, dir, ns)) r.o = offset_point_rtg6(p, ns);
      break;
    case OffsetStrategy::error_bound:
      if (detail::side_normal(sp.n, dir, ns)) r.o = offset_point_error_bound(sp, ns);
      break;
    default: break;  // origin_rule() returns no skip-self strategy
  }
  return r;
}

// The same with a hit point p and normal n that carry no error bound.
template <class T>
Ray<T> secondary_ray(OffsetStrategy s, const vec3<T>& p, const vec3<T>& n, const vec3<T>& dir, T eps,
                     T tmax = std::numeric_limits<T>::infinity()) {
  SurfacePoint<T> sp;
  sp.p = p;
  sp.n = n;
  return secondary_ray(s, sp, dir, eps, tmax);
}

}  // namespace isect
