// isect/bvh_node.hpp — the N-wide BVH node (N = 4 or 8 children) and its node tests: the
// children of a node tested at once by a form of slab_robust_rcp (isect/box_slab_rcp.hpp), in the
// SIMD layer (isect/simd8.hpp: 4 or 8 float lanes, 4 or 8 double lanes).
//
// Precision contract
// - Lane i of node_test(q, form, n, tmax, entry) is rcp_test(q.r, form, n.box(i), tmax, ...): the
//   same hit bit, and entry[i] the same conservative entry (exactly, in T: see below; a zero entry
//   may differ in sign, since the maximum over the three axes and tmin is taken as a tree here and
//   in sequence there: max and min are exact, so nothing else can differ). Each lane does
//   rcp_test's operations in its order; SIMD max(a, b) is a > b ? a : b and min(a, b)
//   a < b ? a : b, its selections. So the node test keeps the registry rows' guarantee: never a
//   false miss, and an entry at most the exact one rounded up to W (narrow: T).
//   tests/intersect/bvh_node.cpp checks the lanes against rcp_test on both backends,
//   tests/oracle/box_rcp.cpp against the oracle.
// - The form's precondition is the caller's (rcp_form: folded needs tmin >= 0; narrow a tame ray
//   and a tree of tame boxes, Bvh::tame). An empty slot (child == kEmpty) holds the inverted box
//   lo = +max, hi = -max of T (empty_slot()), which every form misses: its near t is positive and
//   its far t negative (finite, or +-inf after an overflow of the narrow form's product; never NaN,
//   the inputs being finite), so enter > exit; a parallel axis fails lo <= o. No mask is needed.
// - Entries are written in T: the W forms' entries rounded to nearest, which keeps "entry > tmax"
//   exactly when the W entry exceeds tmax (tmax a T value, rounding monotone), so a traversal that
//   skips by entry skips no node the W entry would keep.
// - Double trees: the narrow form in double lanes; the wide forms in long double, lane by lane
//   (rcp_test itself: no SIMD type has long double lanes).
// - node_test_relative (a ray from o on a node whose planes are plane - o, rounded to T: a
//   relative tree, isect/bvh.hpp) is the narrow form with its first subtraction done beforehand:
//   the same hit bits and entries as node_test's narrow form on the node itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "isect/box_slab_rcp.hpp"
#include "isect/simd8.hpp"
#include "isect/types.hpp"

// The node kernels are inlined into the traversal loop always: a call per node visit costs more
// than the test itself (GCC left the node test out of line in the tracer's walk).
#if defined(__GNUC__)
#define ISECT_BVH_INLINE inline __attribute__((always_inline))
#define ISECT_BVH_LAMBDA_INLINE __attribute__((always_inline))
#else
#define ISECT_BVH_INLINE inline
#define ISECT_BVH_LAMBDA_INLINE
#endif

namespace isect::bvh {

// N children's boxes as structure of arrays (lo[axis][child]), in the tree's precision T, and
// their references: an inner child's node index, or a leaf's first primitive and count.
// Node<float, 4>: 128 bytes (two cache lines); Node<float, 8>: 256 bytes (four).
template <class T, int N> struct alignas(64) Node {
  static_assert(N == 4 || N == 8, "4- or 8-wide nodes");
  static constexpr int kWidth = N;
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  T lo[3][N], hi[3][N];
  std::uint32_t child[N];  // inner child: node index; leaf: first primitive; kEmpty: no child
  std::uint32_t count[N];  // 0: inner child; else a leaf of count primitives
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
static_assert(sizeof(Node<float, 4>) == 128, "Node<float, 4>: two cache lines");
static_assert(sizeof(Node<float, 8>) == 256, "Node<float, 8>: four cache lines");

// A ray prepared for the node kernels: box::rcp_ray() and, per axis, the byte offsets in a
// Node<T, N> of the near and far plane arrays (lo or hi, by the sign of the direction).
template <class T, int N> struct NodeRay {
  box::RcpRay<T> r;
  std::uint32_t near_off[3], far_off[3];
};
// The kernels per SIMD backend (as simd8.hpp and batch8.hpp): a program that links an AVX2
// translation unit with a portable one keeps both without ODR clashes.
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

namespace detail {

// N lanes of T in the SIMD layer: load, splat, store.
template <class T, int N> struct Lanes;
template <> struct Lanes<float, 4> {
  using V = simd8::f4;
  static V load(const float* p) { return simd8::load4(p); }
  static V splat(float x) { return simd8::splat4(x); }
  static void store(float* p, V v) { simd8::store(p, v); }
};
template <> struct Lanes<float, 8> {
  using V = simd8::f8;
  static V load(const float* p) { return simd8::load(p); }
  static V splat(float x) { return simd8::splat(x); }
  static void store(float* p, V v) { simd8::store(p, v); }
};
template <> struct Lanes<double, 4> {
  using V = simd8::d4;
  static V load(const double* p) { return simd8::load4(p); }
  static V splat(double x) { return simd8::splatd4(x); }
  static void store(double* p, V v) { simd8::store(p, v); }
};
template <> struct Lanes<double, 8> {
  using V = simd8::d8;
  static V load(const double* p) { return {simd8::load4(p), simd8::load4(p + 4)}; }
  static V splat(double x) { return simd8::splatd(x); }
  static void store(double* p, V v) { simd8::store(p, v.lo); simd8::store(p + 4, v.hi); }
};

template <class T, int N> inline const T* plane(const Node<T, N>& n, std::uint32_t off) {
  return reinterpret_cast<const T*>(reinterpret_cast<const char*>(&n) + off);
}

// The narrow form on the N children: rcp_test's narrow branch per lane, in T's lanes. Rel: the
// node's planes are already plane - o, rounded (a relative tree, relative_tree()), so the first
// operation is done: the same values follow. (plane - o <= 0 exactly when plane <= o: a difference
// of floats is zero only when they are equal, and rounding keeps the sign.)
template <bool Par, bool Rel = false, class T, int N>
ISECT_BVH_INLINE unsigned node_narrow(const NodeRay<T, N>& q, const Node<T, N>& n, T tmax, T entry[N]) {
  using L = Lanes<T, N>;
  using V = typename L::V;
  unsigned inside = (1u << N) - 1;
  auto axis = [&](int a, V& nr, V& fr) ISECT_BVH_LAMBDA_INLINE {
    const V o = L::splat(Rel ? T(0) : q.r.no[a]);
    if (Par && q.r.par[a]) {  // exact: lo <= o <= hi
      inside &= simd8::bits((L::load(n.lo[a]) <= o) & (o <= L::load(n.hi[a])));
      nr = L::splat(-std::numeric_limits<T>::infinity());
      fr = L::splat(std::numeric_limits<T>::infinity());
      return;
    }
    if constexpr (Rel) {
      nr = L::load(plane(n, q.near_off[a])) * L::splat(q.r.nin[a]);
      fr = L::load(plane(n, q.far_off[a])) * L::splat(q.r.nif[a]);
    } else {
      nr = (L::load(plane(n, q.near_off[a])) - o) * L::splat(q.r.nin[a]);
      fr = (L::load(plane(n, q.far_off[a])) - o) * L::splat(q.r.nif[a]);
    }
  };
  V xn, xf, yn, yf, zn, zf;
  axis(0, xn, xf);
  axis(1, yn, yf);
  axis(2, zn, zf);
  const V e = simd8::max(simd8::max(xn, yn), simd8::max(zn, L::splat(q.r.tmin)));
  const V x = simd8::min(simd8::min(xf, yf), simd8::min(zf, L::splat(tmax)));
  L::store(entry, e);
  const unsigned m = simd8::bits(e <= x);
  return Par ? m & inside : m;
}

// The folded (Fold) or widening form on the N children of a float node, in double lanes.
template <bool Par, bool Fold, int N>
ISECT_BVH_INLINE unsigned node_wide(const NodeRay<float, N>& q, const Node<float, N>& n, float tmax, float entry[N]) {
  using LF = Lanes<float, N>;
  using LD = Lanes<double, N>;
  using D = typename LD::V;
  unsigned inside = (1u << N) - 1;
  auto axis = [&](int a, D& nr, D& fr) ISECT_BVH_LAMBDA_INLINE {
    if (Par && q.r.par[a]) {
      const auto o = LF::splat(q.r.no[a]);
      inside &= simd8::bits((LF::load(n.lo[a]) <= o) & (o <= LF::load(n.hi[a])));
      nr = LD::splat(-std::numeric_limits<double>::infinity());
      fr = LD::splat(std::numeric_limits<double>::infinity());
      return;
    }
    const D o = LD::splat(q.r.o[a]);
    const D in = LD::splat(Fold ? q.r.inv_n[a] : q.r.inv[a]);
    const D inf = LD::splat(Fold ? q.r.inv_f[a] : q.r.inv[a]);
    nr = (simd8::to_double(LF::load(plane(n, q.near_off[a]))) - o) * in;
    fr = (simd8::to_double(LF::load(plane(n, q.far_off[a]))) - o) * inf;
  };
  D xn, xf, yn, yf, zn, zf;
  axis(0, xn, xf);
  axis(1, yn, yf);
  axis(2, zn, zf);
  const D tmn = LD::splat(double(q.r.tmin)), tmx = LD::splat(double(tmax));
  D e, x;
  if constexpr (Fold) {
    e = simd8::max(simd8::max(xn, yn), simd8::max(zn, tmn));
    x = simd8::min(simd8::min(xf, yf), simd8::min(zf, tmx));
  } else {
    const D tn = simd8::max(simd8::max(xn, yn), zn), tf = simd8::min(simd8::min(xf, yf), zf);
    const D c = LD::splat(box::RcpWidening<float>::wide);
    e = simd8::max(tn - simd8::abs(tn) * c, tmn);
    x = simd8::min(tf + simd8::abs(tf) * c, tmx);
  }
  LF::store(entry, simd8::to_float(e));  // rounded to nearest (see the contract)
  const unsigned m = simd8::bits(e <= x);
  return Par ? m & inside : m;
}

// The wide forms of a double tree: rcp_test per lane (long double).
template <int N>
inline unsigned node_wide_lanes(const NodeRay<double, N>& q, box::RcpForm form, const Node<double, N>& n, double tmax,
                                double entry[N]) {
  unsigned m = 0;
  for (int i = 0; i < N; ++i) {
    box::RcpWide<double> e = 0, x = 0;
    m |= unsigned(box::rcp_test(q.r, form, n.box(i), tmax, e, x)) << i;
    entry[i] = double(e);  // round to nearest: e > tmax exactly when double(e) > tmax (tmax a double)
  }
  return m;
}

// box::rcp_ray_narrow in the SIMD layer for float rays: the three axes in the lanes of an f4 (lane
// 3 is ignored), the reciprocals in a d4: the same operations per axis (IEEE division, product and
// rounding to float are the same in a lane as in a scalar), so the same fields (tested against
// box::rcp_ray). The scalar twin's per-axis compares and branches cost more than its divisions.
inline bool rcp_ray_narrow(const Ray<float>& r, box::RcpRay<float>& q) {
  using namespace simd8;
  using R = box::RcpRange<float>;
  using C = box::RcpWidening<float>;
  static_assert(sizeof(Ray<float>) == 8 * sizeof(float), "o, d, tmin, tmax: lane 3 of o and d is in the ray");
  const f4 o = load4(&r.o.x), d = load4(&r.d.x), zero = splat4(0.0f);
  const f4 ao = abs(o), ad = abs(d);
  const unsigned tame_o = bits((ao == zero) | ((ao >= splat4(R::min_coord)) & (ao <= splat4(R::max_coord))));
  const unsigned tame_d = bits((ad == zero) | ((ad >= splat4(R::min_dir)) & (ad <= splat4(R::max_dir))));
  const m4 nonzero = d != zero;
  const unsigned par = ~bits(nonzero) & 7u;
  const bool ok = ((tame_o & tame_d & 7u) == 7u) & (par != 7u) & (r.tmin >= 0.0f) &
                  (r.tmin <= std::numeric_limits<float>::max()) & (r.tmin <= r.tmax);
  if (!ok) return false;
  const unsigned neg = bits(d < zero);
  const d4 inv = splatd4(1.0) / to_double(d);  // rcp_ray's inv where d != 0 (masked to +0 below)
  alignas(16) float nin[4], nif[4];
  store(nin, keep(nonzero, to_float(inv * splatd4(C::near_narrow))));
  store(nif, keep(nonzero, to_float(inv * splatd4(C::far_narrow))));
  // Written out per axis: as a loop GCC 12 kept the counter and a branch per axis.
  q.par[0] = (par & 1u) != 0; q.par[1] = (par & 2u) != 0; q.par[2] = (par & 4u) != 0;
  q.neg[0] = (neg & 1u) != 0; q.neg[1] = (neg & 2u) != 0; q.neg[2] = (neg & 4u) != 0;
  q.no[0] = r.o.x; q.no[1] = r.o.y; q.no[2] = r.o.z;
  q.nin[0] = nin[0]; q.nin[1] = nin[1]; q.nin[2] = nin[2];
  q.nif[0] = nif[0]; q.nif[1] = nif[1]; q.nif[2] = nif[2];
  q.any_par = par != 0;
  q.valid = q.fold = q.tame = true;
  q.tmin = r.tmin;
  return true;
}
inline bool rcp_ray_narrow(const Ray<double>& r, box::RcpRay<double>& q) { return box::rcp_ray_narrow(r, q); }

}  // namespace detail

// The plane offsets of q (from q.r.neg).
template <class T, int N> inline void set_plane_offsets(NodeRay<T, N>& q) {
  using NodeType = Node<T, N>;
  for (int a = 0; a < 3; ++a) {
    const auto lo = std::uint32_t(offsetof(NodeType, lo) + std::size_t(a) * N * sizeof(T));
    const auto hi = std::uint32_t(offsetof(NodeType, hi) + std::size_t(a) * N * sizeof(T));
    q.near_off[a] = q.r.neg[a] ? hi : lo;
    q.far_off[a] = q.r.neg[a] ? lo : hi;
  }
}
// The ray prepared for every form. With narrow_tree (every box of the tree is tame, and the
// caller takes the narrow form where the ray allows it) a tame ray gets only the narrow form's
// fields (box::rcp_ray_narrow; the W fields are then unset).
template <class T, int N> inline void node_ray(const Ray<T>& ray, bool narrow_tree, NodeRay<T, N>& q) {
  if (!(narrow_tree && detail::rcp_ray_narrow(ray, q.r))) q.r = box::rcp_ray(ray);
  set_plane_offsets(q);
}
template <class T, int N> inline NodeRay<T, N> node_ray(const Ray<T>& ray) {
  NodeRay<T, N> q{};
  node_ray(ray, false, q);
  return q;
}


// The children of n the prepared ray enters within [tmin, tmax] in the given form (bit i), and
// their conservative entries, in T.
template <class T, int N>
ISECT_BVH_INLINE unsigned node_test(const NodeRay<T, N>& q, box::RcpForm form, const Node<T, N>& n, T tmax, T entry[N]) {
  if (form == box::RcpForm::narrow)
    return q.r.any_par ? detail::node_narrow<true>(q, n, tmax, entry) : detail::node_narrow<false>(q, n, tmax, entry);
  if constexpr (std::is_same_v<T, float>) {
    if (form == box::RcpForm::folded)
      return q.r.any_par ? detail::node_wide<true, true>(q, n, tmax, entry) : detail::node_wide<false, true>(q, n, tmax, entry);
    return q.r.any_par ? detail::node_wide<true, false>(q, n, tmax, entry) : detail::node_wide<false, false>(q, n, tmax, entry);
  } else {
    return detail::node_wide_lanes(q, form, n, tmax, entry);
  }
}

// node_test's narrow form for a ray from o on a node of o's relative tree (relative_tree()): the
// same hit bits and entries as node_test(q, narrow, n0, ...) on the original node n0.
template <class T, int N>
ISECT_BVH_INLINE unsigned node_test_relative(const NodeRay<T, N>& q, const Node<T, N>& n, T tmax, T entry[N]) {
  return q.r.any_par ? detail::node_narrow<true, true>(q, n, tmax, entry)
                     : detail::node_narrow<false, true>(q, n, tmax, entry);
}

}  // inline namespace avx2 / portable

}  // namespace isect::bvh
