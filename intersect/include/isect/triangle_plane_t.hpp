// isect/triangle_plane_t.hpp — the t at which a ray meets the plane of a triangle, in double-word
// arithmetic: the refinement the accurate triangle rungs (triangle_watertight_accurate.hpp,
// triangle_segura_feito_accurate.hpp) fall back to when their double t cannot be certified.
//
// Precision contract
// - Method: with e1 = b - a, e2 = c - a, f = a - o (each exact as a double word: two_sum of two
//   exact doubles), n = e1 x e2, N = f.n, D = d.n, t = N / D, all in double-word arithmetic
//   (double_word.hpp), rounded to T. The same t for every method: the exact plane t does not
//   depend on how the triangle was tested.
// - Bound (docs/bounds/accurate.md, "The double-word plane t"): with g = gamma'(5) (double-word
//   roundoff) and the magnitudes Ñ = Σ|f_i| (|e1|x|e2|)_i, D̃ = Σ|d_i| (|e1|x|e2|)_i,
//       |t_dw - t| <= (g Ñ + |t| g D̃) / (|D| - g D̃) + gamma'(1) |t_dw|,
//   evaluated from the computed hi parts times 1 + 2^-24 (float) or 1 + 2^-48 (double), which cover
//   the hi parts' magnitudes, |t_dw| for |t| and the evaluation's roundings. `certified` says that this
//   bound (plus, for float, the rounding of the double word to its high part) passes
//   accurate::within_one_ulp<T>: then `t` is within one ULP of the correctly rounded t.
// - Not certified when D is 0 or too small for its sign to be known (the ray parallel to the
//   plane within ~2^-100 relative), when N is 0 or within the bound of 0 (the origin on the plane
//   to ~2^-100 relative: t = 0 is then reported uncertified unless N's terms are all 0), and when
//   an input difference or direction component is outside 2^-300 .. 2^300 (double input only;
//   float input always lies inside). `t` is then the double-word value (or NaN when D = 0).
// - Cost: ~300 floating-point operations, scalar; std::fma (the error of each product, see
//   double_word.hpp). Meant for the rare lanes, not the usual path.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "isect/certified_t.hpp"
#include "isect/double_word.hpp"
#include "isect/types.hpp"

namespace isect::triangle {

template <class T> struct PlaneT {
  T t = 0;             // the double word rounded to T
  double x = 0;        // its high part (the value the range test reads: accurate::in_range)
  bool certified = false;
};

template <class T> PlaneT<T> plane_t_dw(const Ray<T>& ray, const Triangle<T>& tri) {
  using dw::DW;
  const double o[3] = {double(ray.o.x), double(ray.o.y), double(ray.o.z)};
  const double d[3] = {double(ray.d.x), double(ray.d.y), double(ray.d.z)};
  const double a[3] = {double(tri.a.x), double(tri.a.y), double(tri.a.z)};
  const double b[3] = {double(tri.b.x), double(tri.b.y), double(tri.b.z)};
  const double c[3] = {double(tri.c.x), double(tri.c.y), double(tri.c.z)};
  DW e1[3], e2[3], f[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = dw::exact_sum(b[i], -a[i]);
    e2[i] = dw::exact_sum(c[i], -a[i]);
    f[i] = dw::exact_sum(a[i], -o[i]);
  }
  DW n[3];
  double nm[3];  // (|e1| x |e2|)_i from the high parts
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    n[i] = dw::sub(dw::mul(e1[j], e2[k]), dw::mul(e1[k], e2[j]));
    nm[i] = std::fabs(e1[j].hi) * std::fabs(e2[k].hi) + std::fabs(e1[k].hi) * std::fabs(e2[j].hi);
  }
  const DW D = dw::add(dw::add(dw::mul(n[0], d[0]), dw::mul(n[1], d[1])), dw::mul(n[2], d[2]));
  const DW N = dw::add(dw::add(dw::mul(f[0], n[0]), dw::mul(f[1], n[1])), dw::mul(f[2], n[2]));
  const double Dm = (std::fabs(d[0]) * nm[0] + std::fabs(d[1]) * nm[1]) + std::fabs(d[2]) * nm[2];
  const double Nm = (std::fabs(f[0].hi) * nm[0] + std::fabs(f[1].hi) * nm[1]) + std::fabs(f[2].hi) * nm[2];
  PlaneT<T> out;
  if (D.hi == 0) {
    out.t = std::numeric_limits<T>::quiet_NaN();
    out.x = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const DW q = dw::div(N, D);
  out.t = dw::round_to<T>(q);
  out.x = q.hi;
  const double g5 = dw::gamma_dw(5), g1 = dw::gamma_dw(1);
  // The gate "D's sign is known": den > 0 gives |D.hi| (1 - u) > g5 Dm (1 + 2^-49) (1 - u)^3, above
  // gamma'(5) D~ >= |D^ - D| (D~ <= Dm (1 + 7.1u)); 1 + 2^-50 would not cover the 7.1u. It only
  // matters where N's terms all vanish (e = 0 whatever den is: rays in the plane from a vertex,
  // pinned in tests/intersect/triangle_all.cpp, are certified without it); elsewhere a certified
  // result has g5 Dm below 2^-26 |D.hi| anyway (2^-55 for double). Halved it still implies D != 0: the
  // operations on D's path err by at most 15u^2 D~, under half of gamma'(5) D~ = 80u^2 D~, so no
  // input can tell (docs/bounds/accurate.md, "The gate").
  const double den = std::fabs(D.hi) - g5 * Dm * (1 + 0x1p-49);
  if (!(den > 0)) return out;
  double e = (g5 * (Nm + std::fabs(q.hi) * Dm)) / den + g1 * std::fabs(q.hi);
  // Float rounds q.hi, not q: its distance |q.lo| to the double word is part of e. Double reports
  // q.hi = RN(q.hi + q.lo) (Fast2Sum), the correct rounding of the double word itself, so e bounds
  // the distance from the exact t to the value that is rounded, as Lemma U asks, with |q.hi| for
  // |x| (docs/bounds/accurate.md, "Why double adds no |lo|").
  if constexpr (std::is_same_v<T, float>) e += std::fabs(q.lo);
  // What the evaluation from high parts and |q| for |t| needs (docs/bounds/accurate.md, "Plane t"):
  // 1 + 1.03 * 2^-26 for float (the certified |t| / |q| <= 1 + 2^-26), 1 + 18u for double.
  constexpr double margin = std::is_same_v<T, float> ? 1 + 0x1p-24 : 1 + 0x1p-48;
  e *= margin;
  // Every non-zero high part within 2^-300 .. 2^300 (always, for float input): then no product of
  // up to three of them over- or underflows, and the low parts' products that underflow change
  // each result by less than 2^-400 relative, inside the margin above.
  auto in_range = [](double x) { return x == 0 || (std::fabs(x) >= 0x1p-300 && std::fabs(x) <= 0x1p300); };
  bool ranges = std::isfinite(q.hi) && std::isfinite(e);
  for (int i = 0; i < 3; ++i)
    ranges = ranges && in_range(e1[i].hi) && in_range(e2[i].hi) && in_range(f[i].hi) && in_range(d[i]);
  out.certified = ranges && accurate::within_one_ulp<T>(q.hi, e);
  return out;
}

}  // namespace isect::triangle
