// isect/bvh4_node.hpp — the 4-wide BVH node and its node tests: the four children of a node
// tested at once by a form of slab_robust_rcp (isect/box_slab_rcp.hpp), in the SIMD layer
// (isect/simd8.hpp: four float or four double lanes).
//
// Precision contract
// - Lane i of node4_test(q, form, n, tmax, entry) is rcp_test(q.r, form, n.box(i), tmax, ...): the
//   same hit bit, and entry[i] the same conservative entry (exactly; a zero entry may differ in
//   sign, since the maximum over the three axes and tmin is taken as a tree here and in sequence
//   there: max and min are exact, so nothing else can differ). Each lane does rcp_test's
//   operations in its order; SIMD max(a, b) is a > b ? a : b and min(a, b) a < b ? a : b, its
//   selections. So the node test keeps the registry rows' guarantee: never a false miss, and an
//   entry that is a lower bound of the exact one. tests/intersect/bvh4_node.cpp checks the lanes
//   against rcp_test and the exact oracle on both backends.
// - The form's precondition is the caller's (rcp_form: folded needs tmin >= 0; narrow a tame ray
//   and a tree of tame boxes, Bvh4::tame). An empty slot (child == kEmpty) holds the inverted box
//   lo = +max, hi = -max of T (empty_slot()), which every form misses: its near t is positive and
//   its far t negative (finite, or +-inf after an overflow of the narrow form's product; never NaN,
//   the inputs being finite), so enter > exit; a parallel axis fails lo <= o. No mask is needed.
// - Entries are written in T: the W forms' entries rounded to nearest, which keeps "entry > tmax"
//   exactly when the W entry exceeds tmax (tmax a T value, rounding monotone), so a traversal that
//   skips by entry skips no node the W entry would keep.
// - Double trees: the narrow form in four double lanes; the wide forms in long double, lane by
//   lane (rcp_test itself: no SIMD type has long double lanes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "isect/box_slab_rcp.hpp"
#include "isect/simd8.hpp"
#include "isect/types.hpp"

// The node kernels are inlined into the traversal loop always: a call per node visit costs more
// than the test itself (GCC left node4_test out of line in the tracer's walk).
#if defined(__GNUC__)
#define ISECT_BVH4_INLINE inline __attribute__((always_inline))
#define ISECT_BVH4_LAMBDA_INLINE __attribute__((always_inline))
#else
#define ISECT_BVH4_INLINE inline
#define ISECT_BVH4_LAMBDA_INLINE
#endif

namespace isect::bvh4 {

// Four children's boxes as structure of arrays (lo[axis][child]), in the tree's precision T, and
// their references: an inner child's Node4 index, or a leaf's first primitive and count.
// float: 128 bytes (two cache lines); double: 224 bytes, aligned to 256.
template <class T> struct alignas(64) Node4 {
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  T lo[3][4], hi[3][4];
  std::uint32_t child[4];  // inner child: Node4 index; leaf: first primitive; kEmpty: no child
  std::uint32_t count[4];  // 0: inner child; else a leaf of count primitives
  Box<T> box(int i) const { return {{lo[0][i], lo[1][i], lo[2][i]}, {hi[0][i], hi[1][i], hi[2][i]}}; }
  // Slot i as an empty slot: no child, the inverted box every node test misses.
  void empty_slot(int i) {
    for (int a = 0; a < 3; ++a) {
      lo[a][i] = std::numeric_limits<T>::max();
      hi[a][i] = -std::numeric_limits<T>::max();
    }
    child[i] = kEmpty;
    count[i] = 0;
  }
};
static_assert(sizeof(Node4<float>) == 128, "Node4<float>: two cache lines");

// A ray prepared for the node kernels: box::rcp_ray() and, per axis, the byte offsets in a Node4<T>
// of the near and far plane arrays (lo or hi, by the sign of the direction).
template <class T> struct Node4Ray {
  box::RcpRay<T> r;
  std::uint32_t near_off[3], far_off[3];
};
template <class T> inline Node4Ray<T> node4_ray(const Ray<T>& ray) {
  Node4Ray<T> q;
  q.r = box::rcp_ray(ray);
  for (int a = 0; a < 3; ++a) {
    const auto lo = std::uint32_t(offsetof(Node4<T>, lo) + std::size_t(a) * 4 * sizeof(T));
    const auto hi = std::uint32_t(offsetof(Node4<T>, hi) + std::size_t(a) * 4 * sizeof(T));
    q.near_off[a] = q.r.neg[a] ? hi : lo;
    q.far_off[a] = q.r.neg[a] ? lo : hi;
  }
  return q;
}

// The kernels per SIMD backend (as simd8.hpp and batch8.hpp): a program that links an AVX2
// translation unit with a portable one keeps both without ODR clashes.
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

namespace detail {

inline simd8::f4 vload(const float* p) { return simd8::load4(p); }
inline simd8::d4 vload(const double* p) { return simd8::load4(p); }
inline simd8::f4 vsplat(float x) { return simd8::splat4(x); }
inline simd8::d4 vsplat(double x) { return simd8::splatd4(x); }
template <class T> inline const T* plane(const Node4<T>& n, std::uint32_t off) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(&n) + off);
}

// The narrow form on the four children: rcp_test's narrow branch per lane, in T's lanes.
template <bool Par, class T>
ISECT_BVH4_INLINE unsigned node4_narrow(const Node4Ray<T>& q, const Node4<T>& n, T tmax, T entry[4]) {
  using V = decltype(vsplat(T(0)));
  unsigned inside = 0xfu;
  auto axis = [&](int a, V& nr, V& fr) ISECT_BVH4_LAMBDA_INLINE {
    const V o = vsplat(q.r.no[a]);
    if (Par && q.r.par[a]) {  // exact: lo <= o <= hi
      inside &= simd8::bits((vload(n.lo[a]) <= o) & (o <= vload(n.hi[a])));
      nr = vsplat(-std::numeric_limits<T>::infinity());
      fr = vsplat(std::numeric_limits<T>::infinity());
      return;
    }
    nr = (vload(plane(n, q.near_off[a])) - o) * vsplat(q.r.nin[a]);
    fr = (vload(plane(n, q.far_off[a])) - o) * vsplat(q.r.nif[a]);
  };
  V xn, xf, yn, yf, zn, zf;
  axis(0, xn, xf);
  axis(1, yn, yf);
  axis(2, zn, zf);
  const V e = simd8::max(simd8::max(xn, yn), simd8::max(zn, vsplat(q.r.tmin)));
  const V x = simd8::min(simd8::min(xf, yf), simd8::min(zf, vsplat(tmax)));
  simd8::store(entry, e);
  const unsigned m = simd8::bits(e <= x);
  return Par ? m & inside : m;
}

// The folded (Fold) or widening form on the four children of a float node, in double lanes.
template <bool Par, bool Fold>
ISECT_BVH4_INLINE unsigned node4_wide(const Node4Ray<float>& q, const Node4<float>& n, float tmax, float entry[4]) {
  using simd8::d4;
  unsigned inside = 0xfu;
  auto axis = [&](int a, d4& nr, d4& fr) ISECT_BVH4_LAMBDA_INLINE {
    if (Par && q.r.par[a]) {
      const simd8::f4 o = simd8::splat4(q.r.no[a]);
      inside &= simd8::bits((simd8::load4(n.lo[a]) <= o) & (o <= simd8::load4(n.hi[a])));
      nr = simd8::splatd4(-std::numeric_limits<double>::infinity());
      fr = simd8::splatd4(std::numeric_limits<double>::infinity());
      return;
    }
    const d4 o = simd8::splatd4(q.r.o[a]);
    const d4 in = simd8::splatd4(Fold ? q.r.inv_n[a] : q.r.inv[a]);
    const d4 inf = simd8::splatd4(Fold ? q.r.inv_f[a] : q.r.inv[a]);
    nr = (simd8::to_double(simd8::load4(plane(n, q.near_off[a]))) - o) * in;
    fr = (simd8::to_double(simd8::load4(plane(n, q.far_off[a]))) - o) * inf;
  };
  d4 xn, xf, yn, yf, zn, zf;
  axis(0, xn, xf);
  axis(1, yn, yf);
  axis(2, zn, zf);
  const d4 tmn = simd8::splatd4(double(q.r.tmin)), tmx = simd8::splatd4(double(tmax));
  d4 e, x;
  if constexpr (Fold) {
    e = simd8::max(simd8::max(xn, yn), simd8::max(zn, tmn));
    x = simd8::min(simd8::min(xf, yf), simd8::min(zf, tmx));
  } else {
    const d4 tn = simd8::max(simd8::max(xn, yn), zn), tf = simd8::min(simd8::min(xf, yf), zf);
    const d4 c = simd8::splatd4(box::RcpWidening<float>::wide);
    e = simd8::max(tn - simd8::abs(tn) * c, tmn);
    x = simd8::min(tf + simd8::abs(tf) * c, tmx);
  }
  simd8::store(entry, simd8::to_float(e));  // rounded to nearest (see the contract)
  const unsigned m = simd8::bits(e <= x);
  return Par ? m & inside : m;
}

// The wide forms of a double tree: rcp_test per lane (long double).
inline unsigned node4_wide_lanes(const Node4Ray<double>& q, box::RcpForm form, const Node4<double>& n, double tmax,
                                 double entry[4]) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) {
    box::RcpWide<double> e = 0, x = 0;
    m |= unsigned(box::rcp_test(q.r, form, n.box(i), tmax, e, x)) << i;
    entry[i] = double(e);  // round to nearest: e > tmax exactly when double(e) > tmax (tmax a double)
  }
  return m;
}

}  // namespace detail

// The children of n the prepared ray enters within [tmin, tmax] in the given form (bit i), and
// their conservative entries, in T.
template <class T>
ISECT_BVH4_INLINE unsigned node4_test(const Node4Ray<T>& q, box::RcpForm form, const Node4<T>& n, T tmax, T entry[4]) {
  if (form == box::RcpForm::narrow)
    return q.r.any_par ? detail::node4_narrow<true>(q, n, tmax, entry) : detail::node4_narrow<false>(q, n, tmax, entry);
  if constexpr (std::is_same_v<T, float>) {
    if (form == box::RcpForm::folded)
      return q.r.any_par ? detail::node4_wide<true, true>(q, n, tmax, entry) : detail::node4_wide<false, true>(q, n, tmax, entry);
    return q.r.any_par ? detail::node4_wide<true, false>(q, n, tmax, entry) : detail::node4_wide<false, false>(q, n, tmax, entry);
  } else {
    return detail::node4_wide_lanes(q, form, n, tmax, entry);
  }
}

}  // inline namespace avx2 / portable

}  // namespace isect::bvh4
