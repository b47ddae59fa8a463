// isect/batch8_patch.hpp — the patch methods that had no batched twin, batched on float input:
// reshetov, two_triangles and nearest in float and in double (T = double on float32-exact input,
// every input widened exactly, as campaigns and suites run them), and bilinear in double
// (batch8.hpp's kernel, the float row's too, in double lanes). Eight (ray, patch) pairs at a time
// in the Rays8 / Patches8 layout of batch8.hpp; double lanes are two 4 x f64 halves (simd8.hpp's
// d8), loaded as batch8_double.hpp's kernels load them (detail::LanesOf).
//
// Precision contract (every kernel here)
// - Bit-identical to its scalar twin, a registry method: lane i returns exactly what
//   patch::M<T>(ray_i, patch_i) returns (hit, t, u, v, a miss's zeros included), with ray_i and
//   patch_i widened for T = double. Widening is exact, so the kernels convert once and then do the
//   twin's IEEE operations in the twin's order, unfused (glm::cross(x, y) = (x.y*y.z - y.y*x.z,
//   x.z*y.x - y.z*x.x, x.x*y.y - y.x*x.y), glm::dot(x, y) = (x.x*y.x + x.y*y.y) + x.z*y.z, and
//   a scalar times a vector component by component); no twin here calls std::fma.
// - The twins' input tests (valid_ray, all_finite of the corners, is_heightfield_cell) are done in
//   float lanes: the widened values are finite, non-zero, equal and ordered exactly when the float
//   ones are. The twins' early returns and root loops become masks over values computed for every
//   lane; no lane needs a scalar fallback.
// tests/intersect/batch8_patch.cpp checks every kernel against its twin on random and adversarial
// pairs (corners, edges, grazing, planar and flat cells, general patches, specials, raw bits, NaN
// and Inf planted in every input) on both backends.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "isect/batch8.hpp"
#include "isect/batch8_double.hpp"
#include "isect/patch_bilinear.hpp"
#include "isect/patch_nearest.hpp"
#include "isect/patch_reshetov.hpp"
#include "isect/patch_two_triangles.hpp"
#include "isect/simd8.hpp"
#include "isect/types.hpp"

namespace isect::batch8 {
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

struct alignas(32) PatchHitsD8 {
  double t[8], u[8], v[8];
  unsigned mask = 0;  // bit i set: lane i hit
};
inline PatchHit<double> get_lane(const PatchHitsD8& h, int i) {
  return {((h.mask >> i) & 1u) != 0, h.t[i], h.u[i], h.v[i]};
}
inline Patch<double> get_lane_double(const Patches8& s, int i) {
  return {{double(s.p00x[i]), double(s.p00y[i]), double(s.p00z[i])},
          {double(s.p10x[i]), double(s.p10y[i]), double(s.p10z[i])},
          {double(s.p01x[i]), double(s.p01y[i]), double(s.p01z[i])},
          {double(s.p11x[i]), double(s.p11y[i]), double(s.p11z[i])}};
}

namespace detail {

template <class T> using PatchHitsOf = std::conditional_t<std::is_same_v<T, double>, PatchHitsD8, PatchHits8>;

// The corners of eight patches in T's lanes.
template <class B, class T> struct PatchLanes {
  using V = typename LanesOf<B, T>::V;
  V p00x, p00y, p00z, p10x, p10y, p10z, p01x, p01y, p01z, p11x, p11y, p11z;
  explicit PatchLanes(const Patches8& p) {
    using L = LanesOf<B, T>;
    p00x = L::load(p.p00x); p00y = L::load(p.p00y); p00z = L::load(p.p00z);
    p10x = L::load(p.p10x); p10y = L::load(p.p10y); p10z = L::load(p.p10z);
    p01x = L::load(p.p01x); p01y = L::load(p.p01y); p01z = L::load(p.p01z);
    p11x = L::load(p.p11x); p11y = L::load(p.p11y); p11z = L::load(p.p11z);
  }
};

// The twins' all_finite(p), per lane, in float lanes.
template <class B> inline typename B::M finite_patches(const Patches8& p) {
  return all_finite<B>(B::load(p.p00x), B::load(p.p00y), B::load(p.p00z), B::load(p.p10x), B::load(p.p10y),
                       B::load(p.p10z), B::load(p.p01x), B::load(p.p01y), B::load(p.p01z), B::load(p.p11x),
                       B::load(p.p11y), B::load(p.p11z));
}
// valid_ray(ray) && all_finite(p) && is_heightfield_cell(p), per lane, in float lanes.
template <class B> inline typename B::M valid_cells(const Rays8& r, const Patches8& p) {
  const typename B::F p00x = B::load(p.p00x), p00y = B::load(p.p00y), p10x = B::load(p.p10x);
  const typename B::F p01y = B::load(p.p01y);
  return valid_rays<B>(r) & finite_patches<B>(p) & (p00x == B::load(p.p01x)) & (p10x == B::load(p.p11x)) &
         (p00y == B::load(p.p10y)) & (p01y == B::load(p.p11y)) & (p00x != p10x) & (p00y != p01y);
}

// Twin: patch::nearest<T>: valid input on a height-field cell with dz != 0, the average height
// h = ((h00 + h10) + (h01 + h11)) * 0.25, t = (h - oz) / dz finite and in range, u and v in [0,1].
template <class B, class T>
ISECT_BATCH8_KERNEL unsigned nearest_t(const Rays8& r, const Patches8& p, PatchHitsOf<T>& out) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  const V zero = L::splat(0), one = L::splat(1);
  const V p00x = L::load(p.p00x), p00y = L::load(p.p00y);
  const V dz = L::load(r.dz);
  const V h = ((L::load(p.p00z) + L::load(p.p10z)) + (L::load(p.p01z) + L::load(p.p11z))) * L::splat(T(0.25));
  const V t = (h - L::load(r.oz)) / dz;
  const V wx = L::load(p.p10x) - p00x, wy = L::load(p.p01y) - p00y;
  const V u = ((L::load(r.ox) - p00x) + t * L::load(r.dx)) / wx;
  const V v = ((L::load(r.oy) - p00y) + t * L::load(r.dy)) / wy;
  const auto hit = L::mask(valid_cells<B>(r, p)) & (dz != zero) & finite(t) & (t >= L::load(r.tmin)) &
                   (t <= L::load(r.tmax)) & (u >= zero) & (u <= one) & (v >= zero) & (v <= one);
  return store_hits<B, T>(hit, t, u, v, out);
}

// The two triangles of patch::two_triangles, (p00, p10, p11) and (p00, p11, p01), as packs: the
// corners' arrays copied (Patches8 holds p00, p10, p01, p11 in order, each as x, y, z arrays).
inline void split_patches(const Patches8& p, Triangles8& t1, Triangles8& t2) {
  constexpr std::size_t kCorner = 3 * sizeof(float) * kWidth;
  static_assert(sizeof(Patches8) == 4 * kCorner && sizeof(Triangles8) == 3 * kCorner, "corner arrays");
  const unsigned char* c = reinterpret_cast<const unsigned char*>(&p);
  unsigned char* a = reinterpret_cast<unsigned char*>(&t1);
  unsigned char* b = reinterpret_cast<unsigned char*>(&t2);
  std::memcpy(a, c, 2 * kCorner);                       // p00, p10
  std::memcpy(a + 2 * kCorner, c + 3 * kCorner, kCorner);  // p11
  std::memcpy(b, c, kCorner);                            // p00
  std::memcpy(b + kCorner, c + 3 * kCorner, kCorner);    // p11
  std::memcpy(b + 2 * kCorner, c + 2 * kCorner, kCorner);  // p01
}

// Twin: patch::two_triangles<T>: both triangles through the batched twin of
// triangle::moller_trumbore<T> (batch8.hpp's float kernel, batch8_double.hpp's for double), on
// lanes with finite corners (the twin's test before its triangles); (u, v) mapped as the twin maps
// them, h1 = (u1 + v1, v1), h2 = (u2, u2 + v2); h2 wins where h1 misses or t2 < t1.
template <class B, class T>
ISECT_BATCH8_KERNEL unsigned two_triangles_t(const Rays8& r, const Patches8& p, PatchHitsOf<T>& out) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  Triangles8 s1, s2;
  split_patches(p, s1, s2);
  typename L::Hits h1, h2;
  if constexpr (L::kDouble) {
    moller_trumbore_t<B, double, false>(r, s1, h1);
    moller_trumbore_t<B, double, false>(r, s2, h2);
  } else {
    moller_trumbore<B>(r, s1, h1);
    moller_trumbore<B>(r, s2, h2);
  }
  auto ld = [](const T* x) {
    if constexpr (L::kDouble) return B::loadd(x);
    else return B::load(x);
  };
  const typename B::M fin = finite_patches<B>(p);
  const auto m1 = L::mask(fin & B::from_bits(h1.mask)), m2 = L::mask(fin & B::from_bits(h2.mask));
  const V t1 = ld(h1.t), u1 = ld(h1.u), v1 = ld(h1.v);
  const V t2 = ld(h2.t), u2 = ld(h2.u), v2 = ld(h2.v);
  const auto second = andnot(andnot(t2 < t1, m1), m2);  // h2.hit && (!h1.hit || h2.t < h1.t)
  const auto hit = m1 | second;
  return store_hits<B, T>(hit, select(second, t1, t2), select(second, u1 + v1, u2), select(second, v1, u2 + v2),
                                out);
}

// Twin: patch::reshetov<T>: a, f1, c and b = (f1 - a) - c; the linear root -a/b (c == 0, b != 0),
// the double root 0 (q == 0) or the pair q/c, a/q (in that order) computed in every lane; each root
// in [0,1] tried with the twin's tests (det = |d x pb|^2 > 0 and finite, 0 <= vn <= det, t finite
// and in range); the second root wins only with a smaller t.
template <class B, class T>
ISECT_BATCH8_KERNEL unsigned reshetov_t(const Rays8& r, const Patches8& p, PatchHitsOf<T>& out) {
  using L = LanesOf<B, T>;
  using V = typename L::V;
  using MV = typename L::MV;
  const V zero = L::splat(0), one = L::splat(1);
  const PatchLanes<B, T> P(p);
  const V ox = L::load(r.ox), oy = L::load(r.oy), oz = L::load(r.oz);
  const V dx = L::load(r.dx), dy = L::load(r.dy), dz = L::load(r.dz);
  const V tmin = L::load(r.tmin), tmax = L::load(r.tmax);
  struct V3 { V x, y, z; };
  auto cross = [](const V3& x, const V3& y) {
    return V3{x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y};
  };
  auto dot = [](const V3& x, const V3& y) { return (x.x * y.x + x.y * y.y) + x.z * y.z; };
  const V3 d{dx, dy, dz};
  const V3 q00{P.p00x - ox, P.p00y - oy, P.p00z - oz}, q10{P.p10x - ox, P.p10y - oy, P.p10z - oz};
  const V3 e10{P.p10x - P.p00x, P.p10y - P.p00y, P.p10z - P.p00z};
  const V3 e00{P.p01x - P.p00x, P.p01y - P.p00y, P.p01z - P.p00z};
  const V3 e11{P.p11x - P.p10x, P.p11y - P.p10y, P.p11z - P.p10z};
  const V a = dot(cross(q00, d), e00);
  const V f1 = dot(cross(q10, d), e11);
  const V c = dot(cross(e10, V3{e00.x - e11.x, e00.y - e11.y, e00.z - e11.z}), d);
  const V b = (f1 - a) - c;
  MV valid = L::mask(valid_rays<B>(r) & finite_patches<B>(p)) & finite(a) & finite(b) & finite(c);
  const MV lin = c == zero;
  const V disc = b * b - (L::splat(4) * a) * c;
  valid = valid & ((lin & (b != zero)) | andnot(lin, finite(disc) & (disc >= zero)));
  if (!any(valid)) {
    L::store(out.t, zero); L::store(out.u, zero); L::store(out.v, zero);
    return out.mask = 0;
  }
  const V q = -(b + copysign(sqrt(disc), b)) / L::splat(2);
  const MV qz = q == zero;
  const V u0 = select(lin, select(qz, q / c, zero), (-a) / b);
  const V u1 = a / q;
  const MV two = andnot(lin | qz, valid);
  auto try_root = [&](V u, V& t, V& v) {
    const V w = one - u;
    const V3 pa{w * q00.x + u * q10.x, w * q00.y + u * q10.y, w * q00.z + u * q10.z};
    const V3 pb{w * e00.x + u * e11.x, w * e00.y + u * e11.y, w * e00.z + u * e11.z};
    const V3 nn = cross(d, pb);
    const V det = dot(nn, nn);
    const V vn = dot(cross(pa, d), nn);
    t = dot(cross(pa, pb), nn) / det;
    v = vn / det;
    return (u >= zero) & (u <= one) & (det > zero) & finite(det) & (vn >= zero) & (vn <= det) & finite(t) &
           (t >= tmin) & (t <= tmax);
  };
  V t0, v0, t1, v1;
  const MV h0 = valid & try_root(u0, t0, v0);
  const MV ok1 = two & try_root(u1, t1, v1);
  const MV h1 = andnot(andnot(t1 < t0, h0), ok1);  // !best.hit || t < best.t
  const MV hit = h0 | h1;
  return store_hits<B, T>(hit, select(h1, t0, t1), select(h1, u0, u1), select(h1, v0, v1), out);
}

// Twin: patch::bilinear<double>: batch8.hpp's bilinear kernel in double lanes (its contract).
template <class B>
ISECT_BATCH8_KERNEL unsigned bilinear_d(const Rays8& r, const Patches8& p, PatchHitsD8& out) {
  return bilinear_kernel<B, true>(EightRays<B>{r}, valid_rays<B>(r), p, out);
}

}  // namespace detail

namespace patch {
// Lane i is patch::M<float>(ray i, patch i).
inline PatchHits8 reshetov(const Rays8& r, const Patches8& s) {
  PatchHits8 h;
  detail::reshetov_t<simd8::Native, float>(r, s, h);
  return h;
}
inline PatchHits8 two_triangles(const Rays8& r, const Patches8& s) {
  PatchHits8 h;
  detail::two_triangles_t<simd8::Native, float>(r, s, h);
  return h;
}
inline PatchHits8 nearest(const Rays8& r, const Patches8& s) {
  PatchHits8 h;
  detail::nearest_t<simd8::Native, float>(r, s, h);
  return h;
}
// Lane i is patch::M<double>(widen(ray i), widen(patch i)).
inline PatchHitsD8 bilinear_d(const Rays8& r, const Patches8& s) {
  PatchHitsD8 h;
  detail::bilinear_d<simd8::Native>(r, s, h);
  return h;
}
inline PatchHitsD8 reshetov_d(const Rays8& r, const Patches8& s) {
  PatchHitsD8 h;
  detail::reshetov_t<simd8::Native, double>(r, s, h);
  return h;
}
inline PatchHitsD8 two_triangles_d(const Rays8& r, const Patches8& s) {
  PatchHitsD8 h;
  detail::two_triangles_t<simd8::Native, double>(r, s, h);
  return h;
}
inline PatchHitsD8 nearest_d(const Rays8& r, const Patches8& s) {
  PatchHitsD8 h;
  detail::nearest_t<simd8::Native, double>(r, s, h);
  return h;
}
}  // namespace patch

}  // inline namespace avx2 / portable
}  // namespace isect::batch8
