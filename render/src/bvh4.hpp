// The renderer's 4-wide BVH: the binary binned-SAH tree (geometry.hpp) collapsed into nodes of up
// to four children with SoA bounds, and the "slab_robust_rcp" node test run on the four children
// at once (SSE2 doubles, two lanes per instruction; or SSE floats, four, on float copies of the
// nodes). Details and the argument: docs/render-bvh.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::render::detail {

// Four children's boxes as structure of arrays (lo[axis][child]). The boxes are the binary tree's
// boxes of the run's precision T (rounded outward from the double bounds of the primitives), held
// in double, which holds every T value exactly: the node test reads them without a conversion
// (about 7% faster than float bounds converted per test), and box(i) gives the T box back exactly.
// 224 bytes, aligned to 256 (four cache lines).
template <class T> struct alignas(64) Node4 {
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  double lo[3][4], hi[3][4];
  std::uint32_t child[4];  // inner child: Node4 index; leaf: first primitive; kEmpty: no child
  std::uint32_t count[4];  // 0: inner child; else a leaf of count primitives
  Box<T> box(int i) const {
    return {{T(lo[0][i]), T(lo[1][i]), T(lo[2][i])}, {T(hi[0][i]), T(hi[1][i]), T(hi[2][i])}};
  }
};

// The same node with float bounds (exact copies of a Node4<float>'s, which are float values), for
// the float form of the node test (node4f_rcp): 128 bytes, two cache lines, four children per
// SSE instruction.
struct alignas(64) Node4F {
  float lo[3][4], hi[3][4];
  std::uint32_t child[4], count[4];
  Box<float> box(int i) const { return {{lo[0][i], lo[1][i], lo[2][i]}, {hi[0][i], hi[1][i], hi[2][i]}}; }
};
static_assert(sizeof(Node4F) == 128, "Node4F: two cache lines");
inline Node4F to_float_node(const Node4<float>& n) {
  Node4F f;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 4; ++i) { f.lo[a][i] = float(n.lo[a][i]); f.hi[a][i] = float(n.hi[a][i]); }
  for (int i = 0; i < 4; ++i) { f.child[i] = n.child[i]; f.count[i] = n.count[i]; }
  return f;
}
// The float form's range: every box coordinate and origin component 0 or of magnitude in
// [2^-60, 2^40], every non-zero direction component of magnitude in [2^-40, 2^40].
inline bool f_tame_coord(float x) { const float a = std::fabs(x); return a == 0.f || (a >= 0x1p-60f && a <= 0x1p40f); }
inline bool f_tame_dir(float x) { const float a = std::fabs(x); return a == 0.f || (a >= 0x1p-40f && a <= 0x1p40f); }
inline bool f_tame_node(const Node4F& n) {
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 4; ++i)
      if (n.child[i] != Node4<float>::kEmpty && !(f_tame_coord(n.lo[a][i]) && f_tame_coord(n.hi[a][i]))) return false;
  return true;
}

// BVH node test "slab_robust_rcp" (render-internal, float runs only): slab_robust's algorithm with
// the per-ray reciprocals precomputed in double and products instead of quotients. For a finite
// float box and a valid float ray, (double(lo) - o) is one double rounding, the double reciprocal
// of a non-zero float is finite and normal, and their product lies within [2^-277, 2^278] in
// magnitude or is 0: a normal double, so each slab t carries a relative error <= gamma_d(3)
// (~3.3e-16), far inside the widening by 2*gamma_f(3) (~3.6e-7) that slab_robust applies and this
// test keeps, so the widened interval still contains the exact one: as conservative as slab_robust,
// but not bit-identical to it (so it has its own name). A d_i of either zero is slab_robust's exact
// parallel case.
//
// Folded form (rays with tmin >= 0: every ray the renderer traces): the widening is folded into
// the reciprocals, inv_n = inv * (1 - w) for the near planes and inv_f = inv * (1 + w) for the far
// planes (w = 2 gamma_f(3)), so a slab t is one subtraction and one product, with no widening
// after the max/min. Each near t is then t* (1 - w)(1 + th), |th| <= gamma_d(4) (the extra
// rounding of inv_n; every value normal as above), the same sign as the exact t* (or 0 exactly
// when t* = 0): for t* >= 0 it is <= t*, and for t* < 0 it is < 0 <= tmin, so max(tmin, near t)
// never exceeds max(tmin, t*) and the entry is a lower bound of the exact entry. Each far t is
// t* (1 + w)(1 + th): >= t* for t* >= 0; for t* < 0 the exact segment misses the box anyway (its
// exit lies before tmin >= 0). So the clipped interval contains the exact one and no box the
// segment meets is rejected. For tmin < 0 the near argument fails (a negative t* moves up), so
// such rays take the widening form.
//
// Float form (node4f_rcp, on Node4F): the folded form computed in float, fl(fl(lo - o) * fin)
// with fin = float(inv_n) (fif = float(inv_f)), for folded rays whose origin and direction lie in
// the f_tame range, on a tree whose boxes do (f_tame_node; else the double forms run). In that
// range nothing overflows or underflows: lo - o is 0 or of magnitude >= 2^-83 (both 0 or >= 2^-60:
// a non-zero difference is a multiple of the smaller ulp, >= 2^-83) and <= 2^41, fin and fif are
// normal (|1/d| in [2^-40, 2^40], times 1 -+ w), so a non-zero t has magnitude in [2^-124, 2^82]:
// every rounding is relative. t = t* (1 -+ w)(1 + th) with |th| <= (1+u)^3 (1+u_d)^2 - 1 <=
// gamma_f(3) (the subtraction, the float rounding of fin, the product; two double roundings in
// inv_n), and (1 - 2 gamma)(1 + gamma) < 1 < (1 + 2 gamma)(1 - gamma): the folded form's
// argument holds as it stands. tmin and tmax are floats (exact), max, min and compare exact, the
// parallel case the same exact compare; entries are widened to double exactly.
inline constexpr double kRcpWiden = double(2.f * gamma<float>(3));
inline constexpr double kFoldNear = 1.0 - kRcpWiden, kFoldFar = 1.0 + kRcpWiden;
struct RcpRay {
  double o[3], inv[3];
  double inv_n[3], inv_f[3];  // the folded form's near and far reciprocals
  bool par[3], any_par;
  bool fold;                  // tmin >= 0: the folded form
  double tmin;
  // Node4: byte offsets of the near and far plane arrays of each axis (by the sign of inv).
  std::uint32_t near_off[3], far_off[3];
  // The float form: origin, near and far reciprocals, plane offsets in a Node4F, and whether this
  // ray may take it (folded, origin and direction in the f_tame range).
  float fo[3], fin[3], fif[3];
  std::uint32_t fnear_off[3], ffar_off[3];
  bool ftame;
};
[[gnu::always_inline]] inline RcpRay make_rcp(const Ray<float>& r) {
  RcpRay q;
  for (int a = 0; a < 3; ++a) {
    q.o[a] = r.o[a];
    q.par[a] = r.d[a] == 0.f;
    q.inv[a] = q.par[a] ? 0.0 : 1.0 / double(r.d[a]);
    q.inv_n[a] = q.inv[a] * kFoldNear;
    q.inv_f[a] = q.inv[a] * kFoldFar;
    const std::uint32_t lo = std::uint32_t(a * 4 * sizeof(double)), hi = lo + std::uint32_t(12 * sizeof(double));
    q.near_off[a] = q.inv[a] < 0 ? hi : lo;
    q.far_off[a] = q.inv[a] < 0 ? lo : hi;
    q.fo[a] = r.o[a];
    q.fin[a] = float(q.inv_n[a]);
    q.fif[a] = float(q.inv_f[a]);
    const std::uint32_t flo = std::uint32_t(a * 4 * sizeof(float)), fhi = flo + std::uint32_t(12 * sizeof(float));
    q.fnear_off[a] = q.inv[a] < 0 ? fhi : flo;
    q.ffar_off[a] = q.inv[a] < 0 ? flo : fhi;
  }
  q.any_par = q.par[0] || q.par[1] || q.par[2];
  q.fold = r.tmin >= 0.f;
  q.tmin = r.tmin;
  q.ftame = q.fold;
  for (int a = 0; a < 3; ++a) q.ftame = q.ftame && f_tame_coord(r.o[a]) && f_tame_dir(r.d[a]);
  return q;
}
// One box. entry = the widened (conservative) entry: safe to cull against a later, shorter tmax.
[[gnu::always_inline]] inline bool node_rcp(const RcpRay& r, const Box<float>& b, double tmax, double& entry) {
  double tn = -std::numeric_limits<double>::infinity(), tf = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (r.par[a]) {
      if (r.o[a] < b.lo[a] || r.o[a] > b.hi[a]) return false;
      continue;
    }
    const double nearp = r.inv[a] < 0 ? b.hi[a] : b.lo[a], farp = r.inv[a] < 0 ? b.lo[a] : b.hi[a];
    const double t0 = (nearp - r.o[a]) * (r.fold ? r.inv_n[a] : r.inv[a]);
    const double t1 = (farp - r.o[a]) * (r.fold ? r.inv_f[a] : r.inv[a]);
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
  const double lo = r.fold ? tn : tn - std::fabs(tn) * kRcpWiden, hi = r.fold ? tf : tf + std::fabs(tf) * kRcpWiden;
  const double enter = lo > r.tmin ? lo : r.tmin, exit = hi < tmax ? hi : tmax;
  entry = enter;
  return enter <= exit;
}

// The same test on the four children of a node: bit i of the result is node_rcp on child i, and
// entry[i] its entry (the same value; a zero may differ in sign). Each lane does node_rcp's
// operations (the near plane chosen by the sign of inv as in node_rcp; SSE2's maxpd(a, b) is
// a > b ? a : b and minpd(a, b) a < b ? a : b, node_rcp's selections), but the maximum and
// minimum over the three axes (and tmin / tmax in the folded form) are taken as a tree instead of
// in sequence (the traversal waits on this test's latency; max and min are exact, so only the
// sign of a zero can change). No NaN can arise for a finite box, a non-zero direction and
// tmax > -inf. Empty child slots are not masked here.
template <bool Par, bool Fold>
[[gnu::always_inline]] inline unsigned node4_rcp_t(const RcpRay& r, const Node4<float>& n, double tmax,
                                                   double entry[4]) {
#if defined(__SSE2__)
  const char* base = reinterpret_cast<const char*>(&n);
  unsigned inside = 0xf;
  // One axis: the near and far slab t of the four children, in two pairs of doubles each. Written
  // out per axis (no arrays), so that everything stays in registers.
  auto axis = [&](int a, __m128d& n0, __m128d& n1, __m128d& f0, __m128d& f1) __attribute__((always_inline)) {
    if (Par && r.par[a]) {  // exact: lo <= o <= hi (float values, exact in double)
      const __m128d o = _mm_set1_pd(r.o[a]);
      inside &= unsigned(_mm_movemask_pd(_mm_and_pd(_mm_cmple_pd(_mm_load_pd(n.lo[a]), o),
                                                    _mm_cmple_pd(o, _mm_load_pd(n.hi[a]))))) |
                unsigned(_mm_movemask_pd(_mm_and_pd(_mm_cmple_pd(_mm_load_pd(n.lo[a] + 2), o),
                                                    _mm_cmple_pd(o, _mm_load_pd(n.hi[a] + 2)))))
                    << 2;
      n0 = n1 = _mm_set1_pd(-std::numeric_limits<double>::infinity());
      f0 = f1 = _mm_set1_pd(std::numeric_limits<double>::infinity());
      return;
    }
    const double* np = reinterpret_cast<const double*>(base + r.near_off[a]);
    const double* fp = reinterpret_cast<const double*>(base + r.far_off[a]);
    const __m128d o = _mm_set1_pd(r.o[a]);
    const __m128d in = _mm_set1_pd(Fold ? r.inv_n[a] : r.inv[a]), inf = _mm_set1_pd(Fold ? r.inv_f[a] : r.inv[a]);
    n0 = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(np), o), in);
    n1 = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(np + 2), o), in);
    f0 = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(fp), o), inf);
    f1 = _mm_mul_pd(_mm_sub_pd(_mm_load_pd(fp + 2), o), inf);
  };
  __m128d xn0, xn1, xf0, xf1, yn0, yn1, yf0, yf1, zn0, zn1, zf0, zf1;
  axis(0, xn0, xn1, xf0, xf1);
  axis(1, yn0, yn1, yf0, yf1);
  axis(2, zn0, zn1, zf0, zf1);
  const __m128d tmn = _mm_set1_pd(r.tmin), tmx = _mm_set1_pd(tmax);
  __m128d e0, e1, x0, x1;
  if constexpr (Fold) {  // enter = max(tmin, near t), exit = min(tmax, far t): two levels each
    e0 = _mm_max_pd(_mm_max_pd(xn0, yn0), _mm_max_pd(zn0, tmn));
    e1 = _mm_max_pd(_mm_max_pd(xn1, yn1), _mm_max_pd(zn1, tmn));
    x0 = _mm_min_pd(_mm_min_pd(xf0, yf0), _mm_min_pd(zf0, tmx));
    x1 = _mm_min_pd(_mm_min_pd(xf1, yf1), _mm_min_pd(zf1, tmx));
  } else {
    const __m128d tn0 = _mm_max_pd(_mm_max_pd(xn0, yn0), zn0), tn1 = _mm_max_pd(_mm_max_pd(xn1, yn1), zn1);
    const __m128d tf0 = _mm_min_pd(_mm_min_pd(xf0, yf0), zf0), tf1 = _mm_min_pd(_mm_min_pd(xf1, yf1), zf1);
    const __m128d w = _mm_set1_pd(kRcpWiden), sign = _mm_set1_pd(-0.0);
    const __m128d lo0 = _mm_sub_pd(tn0, _mm_mul_pd(_mm_andnot_pd(sign, tn0), w));
    const __m128d lo1 = _mm_sub_pd(tn1, _mm_mul_pd(_mm_andnot_pd(sign, tn1), w));
    const __m128d hi0 = _mm_add_pd(tf0, _mm_mul_pd(_mm_andnot_pd(sign, tf0), w));
    const __m128d hi1 = _mm_add_pd(tf1, _mm_mul_pd(_mm_andnot_pd(sign, tf1), w));
    e0 = _mm_max_pd(lo0, tmn);
    e1 = _mm_max_pd(lo1, tmn);
    x0 = _mm_min_pd(hi0, tmx);
    x1 = _mm_min_pd(hi1, tmx);
  }
  _mm_storeu_pd(entry, e0);
  _mm_storeu_pd(entry + 2, e1);
  const unsigned m = unsigned(_mm_movemask_pd(_mm_cmple_pd(e0, x0))) |
                     unsigned(_mm_movemask_pd(_mm_cmple_pd(e1, x1))) << 2;
  return Par ? m & inside : m;
#else
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) m |= unsigned(node_rcp(r, n.box(i), tmax, entry[i])) << i;
  return m;
#endif
}
// For any ray (the form and the parallel handling are per ray: the branches predict).
[[gnu::always_inline]] inline unsigned node4_rcp(const RcpRay& r, const Node4<float>& n, double tmax,
                                                 double entry[4]) {
  if (r.fold) return r.any_par ? node4_rcp_t<true, true>(r, n, tmax, entry) : node4_rcp_t<false, true>(r, n, tmax, entry);
  return r.any_par ? node4_rcp_t<true, false>(r, n, tmax, entry) : node4_rcp_t<false, false>(r, n, tmax, entry);
}

// The float form on one box (ray: ftame; box: in the f_tame range). entry: the conservative entry.
inline bool node_rcp_f(const RcpRay& r, const Box<float>& b, float tmax, double& entry) {
  float tn = r.tmin, tf = tmax;
  for (int a = 0; a < 3; ++a) {
    if (r.par[a]) {
      if (r.fo[a] < b.lo[a] || r.fo[a] > b.hi[a]) return false;
      continue;
    }
    const float nearp = r.inv[a] < 0 ? b.hi[a] : b.lo[a], farp = r.inv[a] < 0 ? b.lo[a] : b.hi[a];
    const float t0 = (nearp - r.fo[a]) * r.fin[a], t1 = (farp - r.fo[a]) * r.fif[a];
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
  entry = double(tn);
  return tn <= tf;
}

// node_rcp_f on the four children of a Node4F (bit i: child i; entry[i] its entry, widened to
// double; a zero may differ in sign: the max/min as a tree). Empty slots are not masked here.
template <bool Par>
[[gnu::always_inline]] inline unsigned node4f_rcp_t(const RcpRay& r, const Node4F& n, float tmax, double entry[4]) {
#if defined(__SSE2__)
  const char* base = reinterpret_cast<const char*>(&n);
  unsigned inside = 0xf;
  auto axis = [&](int a, __m128& nr, __m128& fr) __attribute__((always_inline)) {
    if (Par && r.par[a]) {  // exact: lo <= o <= hi
      const __m128 o = _mm_set1_ps(r.fo[a]);
      inside &= unsigned(_mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(_mm_load_ps(n.lo[a]), o),
                                                    _mm_cmple_ps(o, _mm_load_ps(n.hi[a])))));
      nr = _mm_set1_ps(-std::numeric_limits<float>::infinity());
      fr = _mm_set1_ps(std::numeric_limits<float>::infinity());
      return;
    }
    const __m128 o = _mm_set1_ps(r.fo[a]);
    nr = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(reinterpret_cast<const float*>(base + r.fnear_off[a])), o),
                    _mm_set1_ps(r.fin[a]));
    fr = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(reinterpret_cast<const float*>(base + r.ffar_off[a])), o),
                    _mm_set1_ps(r.fif[a]));
  };
  __m128 xn, xf, yn, yf, zn, zf;
  axis(0, xn, xf);
  axis(1, yn, yf);
  axis(2, zn, zf);
  const __m128 e = _mm_max_ps(_mm_max_ps(xn, yn), _mm_max_ps(zn, _mm_set1_ps(float(r.tmin))));
  const __m128 x = _mm_min_ps(_mm_min_ps(xf, yf), _mm_min_ps(zf, _mm_set1_ps(tmax)));
  _mm_storeu_pd(entry, _mm_cvtps_pd(e));
  _mm_storeu_pd(entry + 2, _mm_cvtps_pd(_mm_movehl_ps(e, e)));
  const unsigned m = unsigned(_mm_movemask_ps(_mm_cmple_ps(e, x)));
  return Par ? m & inside : m;
#else
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) m |= unsigned(node_rcp_f(r, n.box(i), tmax, entry[i])) << i;
  return m;
#endif
}
[[gnu::always_inline]] inline unsigned node4f_rcp(const RcpRay& r, const Node4F& n, float tmax, double entry[4]) {
  return r.any_par ? node4f_rcp_t<true>(r, n, tmax, entry) : node4f_rcp_t<false>(r, n, tmax, entry);
}

// Collapse a binary tree (nodes with `first` = left child, right = first + 1, `count` = 0 for an
// inner node) into Node4s: an inner node adopts the grandchildren of its largest-area inner child
// until it has four children or only leaves. The root Node4 is index 0; a binary root that is a
// leaf becomes a Node4 with that one leaf child.
template <class T, class BinNode> std::vector<Node4<T>> collapse4(const std::vector<BinNode>& bin) {
  std::vector<Node4<T>> out;
  if (bin.empty()) return out;
  auto area = [&](std::uint32_t i) {
    const Box<T>& b = bin[i].b;
    const double dx = double(b.hi[0]) - b.lo[0], dy = double(b.hi[1]) - b.lo[1], dz = double(b.hi[2]) - b.lo[2];
    return dx * dy + dy * dz + dz * dx;
  };
  auto make = [&](auto& self, std::uint32_t bi) -> std::uint32_t {
    std::uint32_t kids[4];
    int k = 0;
    if (bin[bi].count) {
      kids[k++] = bi;
    } else {
      kids[k++] = bin[bi].first;
      kids[k++] = bin[bi].first + 1;
      while (k < 4) {
        int best = -1;
        for (int i = 0; i < k; ++i)
          if (!bin[kids[i]].count && (best < 0 || area(kids[i]) > area(kids[best]))) best = i;
        if (best < 0) break;
        const std::uint32_t f = bin[kids[best]].first;
        kids[best] = f;
        kids[k++] = f + 1;
      }
    }
    const std::uint32_t me = std::uint32_t(out.size());
    out.emplace_back();
    for (int i = 0; i < 4; ++i) {
      Node4<T>& n = out[me];
      if (i >= k) {  // an empty slot: never entered (masked out by child == kEmpty)
        for (int a = 0; a < 3; ++a) { n.lo[a][i] = 0; n.hi[a][i] = 0; }
        n.child[i] = Node4<T>::kEmpty;
        n.count[i] = 0;
        continue;
      }
      const BinNode& c = bin[kids[i]];
      for (int a = 0; a < 3; ++a) { n.lo[a][i] = c.b.lo[a]; n.hi[a][i] = c.b.hi[a]; }
      if (c.count) {
        n.child[i] = c.first;
        n.count[i] = c.count;
      } else {
        const std::uint32_t sub = self(self, kids[i]);  // may reallocate `out`: index again
        out[me].child[i] = sub;
        out[me].count[i] = 0;
      }
    }
    return me;
  };
  out.reserve(bin.size() / 2 + 1);
  make(make, 0);
  return out;
}

}  // namespace isect::render::detail
