// isect/triangle_segura_feito_accurate.hpp — the accurate rung of Segura & Feito's test: float
// (or double) input, the signed volumes computed in double, t certified within one ULP.
//
// Precision contract
// - Decision: exactly triangle::segura_feito<double> on the input converted to double (exact),
//   the range test aside: the same volumes, early out, sign test and degenerate / overflow misses.
//   Edge consistency as in triangle_segura_feito.hpp (a shared edge's volume is bitwise the
//   negation in both triangles), with double roundoff; no vertex guarantee (no kWatertight).
// - t: within one ULP (of T) of the correctly rounded t of the exact ray-plane intersection
//   (flag kCertifiedT). For T = float the double t = V / S is kept when the test of
//   docs/bounds/accurate.md ("segura_feito_accurate") proves it within one float ULP:
//       M^2 (M + |t| |d|_1) < 2^21 |t| |S|,   M = the largest |component| of A, B, C,
//   which fails where V / S is ill-conditioned: far from the origin against the triangle's size
//   (V's terms grow like M^3), grazing rays, origins near the plane. Then, and always for
//   T = double, t is recomputed by triangle::plane_t_dw (see triangle_plane_t.hpp for its rare
//   uncertified cases).
// - u, v: the double w_b / S, w_c / S rounded to T.
// - Range: decided on the unrounded value (accurate::in_range), within 2^-26 relative of the exact
//   t; the reported t lies in [tmin, tmax]. NaN/Inf input, zero direction, tmin > tmax: miss. Never a
//   NaN t; a hit has finite t, u, v.
// - Batched twins: batch8::triangle::segura_feito_accurate (batch8_accurate.hpp) for float,
//   batch8::triangle::segura_feito_accurate_d (batch8_double.hpp) for double on float input; bit-identical.
#pragma once

#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>

#include "isect/certified_t.hpp"
#include "isect/fp.hpp"
#include "isect/triangle_plane_t.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

namespace detail {
// a > b ? a : b (vmaxpd); the batched kernel takes the same maxima in the same order.
inline double sf_acc_max(double a, double b) { return a > b ? a : b; }
inline double sf_acc_norm_inf(const vec3<double>& v) {
  return sf_acc_max(sf_acc_max(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
}
// The one-float-ULP test of V / S (docs/bounds/accurate.md, "segura_feito_accurate"). Strict:
// false for an infinite or NaN t. 2^21 is the largest power of two the proof supports (error below
// 2^-26.24 |t| < K ~ 2^-26; 2^22 would allow 2^-25.24); no input is known that the constant doubled
// certifies wrongly (the bound adds every rounding's worst case at once), and none could: doubled,
// the proven error stays below 2^-25, and a t rounded more than one ULP off is 2^-24 away. Read
// by the batched twin too.
constexpr double kSfAccCert = 0x1p21;
inline bool sf_acc_certified(double t, double S, double M, double d1) {
  const double at = std::fabs(t);
  return (M * M) * (M + at * d1) < (at * std::fabs(S)) * kSfAccCert;
}
}  // namespace detail

template <class T> TriangleHit<T> segura_feito_accurate(const Ray<T>& ray, const Triangle<T>& tri) {
  if (!valid_ray(ray) || !all_finite(tri.a) || !all_finite(tri.b) || !all_finite(tri.c)) return {};
  const vec3<double> o(ray.o), d(ray.d);
  const vec3<double> A = vec3<double>(tri.a) - o;
  const vec3<double> B = vec3<double>(tri.b) - o;
  const vec3<double> C = vec3<double>(tri.c) - o;
  const vec3<double> BC = glm::cross(B, C);
  const double wa = glm::dot(d, BC);
  const double wb = glm::dot(d, glm::cross(C, A));
  if ((wa < 0 && wb > 0) || (wa > 0 && wb < 0)) return {};
  const double wc = glm::dot(d, glm::cross(A, B));
  if (!std::isfinite(wa) || !std::isfinite(wb) || !std::isfinite(wc)) return {};
  if ((wa < 0 || wb < 0 || wc < 0) && (wa > 0 || wb > 0 || wc > 0)) return {};
  const double S = wa + wb + wc;
  if (S == 0 || !std::isfinite(S)) return {};
  const double V = glm::dot(A, BC);
  const double t = V / S;
  if (!std::isfinite(t)) return {};
  T tt;
  double x = t;  // the unrounded t the range test reads
  bool done = false;
  if constexpr (std::is_same_v<T, float>) {
    const double M = detail::sf_acc_max(detail::sf_acc_max(detail::sf_acc_norm_inf(A), detail::sf_acc_norm_inf(B)),
                                        detail::sf_acc_norm_inf(C));
    const double d1 = (std::fabs(d.x) + std::fabs(d.y)) + std::fabs(d.z);
    if (detail::sf_acc_certified(t, S, M, d1)) {
      tt = T(t);
      done = true;
    }
  }
  if (!done) {
    const PlaneT<T> p = plane_t_dw(ray, tri);
    tt = std::isnan(p.x) ? T(t) : p.t;
    x = std::isnan(p.x) ? t : p.x;
  }
  if (!accurate::in_range(x, ray.tmin, ray.tmax)) return {};
  return {true, tt, T(wb / S), T(wc / S)};
}

}  // namespace isect::triangle
