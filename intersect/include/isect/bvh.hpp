// isect/bvh.hpp — an N-wide bounding volume hierarchy (N = 4 or 8) over any primitives:
// binned-SAH build of a binary tree, collapse to N-wide nodes (isect/bvh_node.hpp), and
// closest-hit and any-hit traversal with a conservative node test. The primitives stay the caller's: the tree knows only
// their bounds, and a traversal hands each leaf (a range of primitives in the tree's order) to the
// caller's leaf test. Usable by any tracer; isect's own (render/) is one.
//
// Precision contract
// - Node boxes: computed in double from the primitives' double bounds and rounded outward to T, so
//   a node box of T never shrinks below the bounds the caller gave; a primitive whose exact shape
//   lies inside its bounds lies inside every box above it.
// - Node tests: a form of box::slab_robust_rcp (RcpNodes: never a false miss, entries that are lower
//   bounds of the exact entries, so a node entered beyond the best hit so far is skipped safely) or
//   any registry box method per child (BoxFnNodes: its own contract; no skipping by entry, since a
//   method's t need not be a lower bound).
// - So closest() visits every leaf whose box the segment [tmin, tmax] meets exactly, before
//   tmax has shrunk below it, and returns what the caller's leaf tests give; any() stops at the
//   first leaf test that reports a hit. The visiting order is deterministic: nearest entry first,
//   ties to the lower slot.
// - A relative tree (relative_tree(): the node planes minus an origin o, rounded, once) walked with
//   RelNodes by a ray from o makes the same visits, leaf calls and counts as the tree itself with
//   RcpNodes: the narrow form's per-node subtraction is the same rounded value, done per tree
//   instead of per ray. A ray from elsewhere, or one the narrow form does not take, walks the tree.
// - build() refuses non-finite bounds (std::invalid_argument).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "isect/box_slab_rcp.hpp"
#include "isect/bvh_node.hpp"
#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect::bvh {

// A primitive's bounds (double, any margin the caller wants) and its centroid for the binning.
struct PrimBounds {
  double lo[3], hi[3], c[3];
};

struct BuildOptions {
  int bins = 16;       // SAH bins per axis on the centroids
  int max_leaf = 8;    // leaves of at most this many primitives when SAH prefers a leaf
  int min_split = 2;   // always a leaf at this many primitives or fewer
  int max_depth = 60;  // a leaf at this depth, whatever its size
  // Primitives one leaf test covers: 1 for a test per primitive, 8 for batched leaves (one ray
  // against 8 primitives costs one test); the SAH counts a leaf's tests as ceil(n / leaf_block).
  int leaf_block = 1;
};

template <class T, int N> struct Bvh {
  using NodeType = Node<T, N>;
  static constexpr int kWidth = N;
  std::vector<NodeType> nodes;  // root: nodes[0]; empty when there are no primitives
  // Every node box lies in the narrow form's range (box::RcpRange<T>): rays in range may take it.
  bool tame = false;
  std::size_t binary_nodes = 0;  // nodes of the binary tree it was collapsed from
  bool empty() const { return nodes.empty(); }
};
template <class T> using Bvh4 = Bvh<T, 4>;
template <class T> using Bvh8 = Bvh<T, 8>;

namespace detail {

template <class T> T round_down(double x) {  // the largest T <= x
  T t = T(x);
  return double(t) > x ? next_down(t) : t;
}
template <class T> T round_up(double x) {
  T t = T(x);
  return double(t) < x ? next_up(t) : t;
}

template <class T> struct BinNode {
  Box<T> b;
  std::uint32_t first;  // inner: left child (right = first + 1); leaf: first primitive
  std::uint32_t count;  // 0 = inner
};

template <class T> struct Builder {
  const std::vector<PrimBounds>& bp;
  std::vector<std::uint32_t>& idx;
  const BuildOptions& opt;
  std::vector<BinNode<T>> nodes;

  double tests(int n) const {
    const int b = std::max(1, opt.leaf_block);
    return double((n + b - 1) / b);
  }
  static double area(const double* l, const double* h) {
    const double dx = h[0] - l[0], dy = h[1] - l[1], dz = h[2] - l[2];
    return dx < 0 ? 0.0 : 2 * (dx * dy + dy * dz + dz * dx);
  }

  void rec(std::uint32_t ni, std::uint32_t b, std::uint32_t e, int depth) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    double clo[3] = {1e300, 1e300, 1e300}, chi[3] = {-1e300, -1e300, -1e300};
    for (std::uint32_t i = b; i < e; ++i)
      for (int a = 0; a < 3; ++a) {
        const PrimBounds& p = bp[idx[i]];
        lo[a] = std::min(lo[a], p.lo[a]); hi[a] = std::max(hi[a], p.hi[a]);
        clo[a] = std::min(clo[a], p.c[a]); chi[a] = std::max(chi[a], p.c[a]);
      }
    // Rounded outward: a box of T never shrinks below the double bounds.
    nodes[ni].b = {{round_down<T>(lo[0]), round_down<T>(lo[1]), round_down<T>(lo[2])},
                   {round_up<T>(hi[0]), round_up<T>(hi[1]), round_up<T>(hi[2])}};
    const std::uint32_t n = e - b;
    auto make_leaf = [&] { nodes[ni].first = b; nodes[ni].count = n; };
    if (n <= std::uint32_t(opt.min_split) || depth >= opt.max_depth) return make_leaf();

    const int kBins = std::max(2, std::min(opt.bins, 64));
    struct Bin { double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}; int n = 0; };
    double best_cost = 1e300;
    int best_axis = -1, best_split = 0;
    for (int a = 0; a < 3; ++a) {
      const double ext = chi[a] - clo[a];
      if (!(ext > 0)) continue;
      Bin bins[64];
      for (std::uint32_t i = b; i < e; ++i) {
        const PrimBounds& p = bp[idx[i]];
        const int k = std::min(kBins - 1, int(kBins * (p.c[a] - clo[a]) / ext));
        Bin& bn = bins[k];
        ++bn.n;
        for (int q = 0; q < 3; ++q) { bn.lo[q] = std::min(bn.lo[q], p.lo[q]); bn.hi[q] = std::max(bn.hi[q], p.hi[q]); }
      }
      double rarea[64];
      int rcount[64];
      Bin acc;
      for (int k = kBins - 1; k > 0; --k) {
        acc.n += bins[k].n;
        for (int q = 0; q < 3; ++q) { acc.lo[q] = std::min(acc.lo[q], bins[k].lo[q]); acc.hi[q] = std::max(acc.hi[q], bins[k].hi[q]); }
        rarea[k] = area(acc.lo, acc.hi);
        rcount[k] = acc.n;
      }
      Bin lacc;
      for (int k = 0; k < kBins - 1; ++k) {
        lacc.n += bins[k].n;
        for (int q = 0; q < 3; ++q) { lacc.lo[q] = std::min(lacc.lo[q], bins[k].lo[q]); lacc.hi[q] = std::max(lacc.hi[q], bins[k].hi[q]); }
        if (lacc.n == 0 || rcount[k + 1] == 0) continue;
        const double cost = area(lacc.lo, lacc.hi) * tests(lacc.n) + rarea[k + 1] * tests(rcount[k + 1]);
        if (cost < best_cost) { best_cost = cost; best_axis = a; best_split = k; }
      }
    }
    // SAH with traversal cost 1 and intersection cost 1 per leaf test.
    const double leaf_cost = area(lo, hi) * tests(int(n));
    if (best_axis < 0 || (n <= std::uint32_t(opt.max_leaf) && best_cost + area(lo, hi) >= leaf_cost)) return make_leaf();
    const double ext = chi[best_axis] - clo[best_axis];
    auto mid = std::partition(idx.begin() + b, idx.begin() + e, [&](std::uint32_t i) {
      const int k = std::min(kBins - 1, int(kBins * (bp[i].c[best_axis] - clo[best_axis]) / ext));
      return k <= best_split;
    });
    std::uint32_t m = std::uint32_t(mid - idx.begin());
    if (m == b || m == e) m = b + n / 2;  // cannot happen with non-empty sides; kept as a guard
    const std::uint32_t left = std::uint32_t(nodes.size());
    nodes.push_back({});
    nodes.push_back({});
    nodes[ni].first = left;
    nodes[ni].count = 0;
    rec(left, b, m, depth + 1);
    rec(left + 1, m, e, depth + 1);
  }
};

}  // namespace detail

// Collapse a binary tree (nodes with `first` = left child, right = first + 1, `count` = 0 for an
// inner node) into N-wide nodes: an inner node adopts the grandchildren of its largest-area inner
// child until it has N children or only leaves. The root is index 0; a binary root that is a leaf
// becomes a node with that one leaf child. Child boxes are the binary nodes' boxes.
template <class T, int N, class BinNode> std::vector<Node<T, N>> collapse(const std::vector<BinNode>& bin) {
  std::vector<Node<T, N>> out;
  if (bin.empty()) return out;
  auto area = [&](std::uint32_t i) {
    const Box<T>& b = bin[i].b;
    const double dx = double(b.hi[0]) - b.lo[0], dy = double(b.hi[1]) - b.lo[1], dz = double(b.hi[2]) - b.lo[2];
    return dx * dy + dy * dz + dz * dx;
  };
  auto make = [&](auto& self, std::uint32_t bi) -> std::uint32_t {
    std::uint32_t kids[N];
    int k = 0;
    if (bin[bi].count) {
      kids[k++] = bi;
    } else {
      kids[k++] = bin[bi].first;
      kids[k++] = bin[bi].first + 1;
      while (k < N) {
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
    for (int i = 0; i < N; ++i) {
      Node<T, N>& n = out[me];
      if (i >= k) {  // an empty slot: the inverted box, which every node test misses
        n.empty_slot(i);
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

// Builds the tree over bounds.size() primitives. order receives the primitives in leaf order:
// leaf (first, count) holds order[first] .. order[first + count - 1] (indices into bounds).
template <class T, int N>
Bvh<T, N> build(const std::vector<PrimBounds>& bounds, std::vector<std::uint32_t>& order, const BuildOptions& opt = {}) {
  Bvh<T, N> out;
  order.resize(bounds.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  if (bounds.empty()) return out;
  if (bounds.size() >= std::size_t(Node<T, N>::kEmpty)) throw std::invalid_argument("bvh: too many primitives");
  for (const PrimBounds& p : bounds)
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(p.lo[a]) || !std::isfinite(p.hi[a]))
        throw std::invalid_argument("a primitive has non-finite bounds (NaN or Inf coordinates)");
  detail::Builder<T> b{bounds, order, opt, {}};
  b.nodes.reserve(2 * bounds.size());
  b.nodes.push_back({});
  b.rec(0, 0, std::uint32_t(order.size()), 0);
  out.binary_nodes = b.nodes.size();
  out.nodes = collapse<T, N>(b.nodes);
  out.tame = true;
  for (const Node<T, N>& n : out.nodes)
    for (int i = 0; i < N; ++i)
      if (n.child[i] != Node<T, N>::kEmpty && !box::rcp_tame_box(n.box(i))) out.tame = false;
  return out;
}

// ---------------------------------------------------------------------------------- node tests

#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif
// slab_robust_rcp in a form chosen per ray (rcp_form: narrow when the ray and the tree are in
// range, else folded or widening), or forced to a form (a row of the registry: the folded row
// still takes the widening form for tmin < 0, and the narrow row the folded one out of range).
template <class T, int N> struct RcpNodes {
  static constexpr bool kCull = true;  // entries are lower bounds: skipping by entry is safe
  NodeRay<T, N> q;  // built in place (a tame ray on a tame tree: the narrow fields only)
  box::RcpForm form;
  RcpNodes(const Ray<T>& r, const Bvh<T, N>& bvh, box::RcpForm want = box::RcpForm::narrow) {
    const bool narrow = bvh.tame && want == box::RcpForm::narrow;
    node_ray(r, narrow, q);
    form = want == box::RcpForm::widening ? want : box::rcp_form(q.r, narrow);
  }
  bool valid() const { return q.r.valid; }
  // The node's hit children (bit i) and their entries; `boxes` counts the slots tested (all N).
  ISECT_BVH_INLINE unsigned children(const Node<T, N>& n, T tmax, T e[N], std::uint64_t& boxes) const {
    boxes += N;
    return node_test(q, form, n, tmax, e);
  }
};

// A tree seen from one origin o (a pinhole camera's eye): a copy of the tree whose node planes
// are plane - o, rounded to T, the narrow form's first operation for every ray from o, done once.
// Only for a tame tree (the narrow form's precondition); the node references are the tree's.
template <class T, int N> struct RelativeTree {
  Bvh<T, N> tree;
  vec3<T> o{};
};
template <class T, int N> RelativeTree<T, N> relative_tree(const Bvh<T, N>& b, const vec3<T>& o) {
  RelativeTree<T, N> r;
  r.o = o;
  r.tree = b;
  for (Node<T, N>& n : r.tree.nodes)
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < N; ++i) {
        n.lo[a][i] = n.lo[a][i] - o[a];
        n.hi[a][i] = n.hi[a][i] - o[a];
      }
  return r;
}

// RcpNodes' narrow form on a relative tree, for a ray from its origin: the same children and
// entries as RcpNodes on the tree itself. usable(): the ray starts at the tree's origin (bit for
// bit) and takes the narrow form; otherwise the caller walks the tree itself with RcpNodes.
template <class T, int N> struct RelNodes {
  static constexpr bool kCull = true;
  NodeRay<T, N> q;
  bool ok = false;
  RelNodes(const Ray<T>& r, const RelativeTree<T, N>& rt) {
    ok = rt.tree.tame && same_bits(r.o, rt.o) && detail::rcp_ray_narrow(r, q.r);
    if (ok) set_plane_offsets(q);
  }
  bool usable() const { return ok; }
  bool valid() const { return ok; }
  ISECT_BVH_INLINE unsigned children(const Node<T, N>& n, T tmax, T e[N], std::uint64_t& boxes) const {
    boxes += N;
    return node_test_relative(q, n, tmax, e);
  }
  static bool same_bits(const vec3<T>& a, const vec3<T>& b) {
    return std::memcmp(&a, &b, sizeof(vec3<T>)) == 0;
  }
};

}  // inline namespace avx2 / portable

// A registry box method per child (BoxFn<T>), its t as the entry (ordering only).
template <class T, int N> struct BoxFnNodes {
  static constexpr bool kCull = false;
  BoxFn<T> fn;
  Ray<T> ray;
  BoxFnNodes(BoxFn<T> f, const Ray<T>& r) : fn(f), ray(r) {}
  bool valid() const { return valid_ray(ray); }
  unsigned children(const Node<T, N>& n, T tmax, T e[N], std::uint64_t& boxes) const {
    Ray<T> r = ray;
    r.tmax = tmax;
    unsigned hits = 0;
    for (int i = 0; i < N; ++i) {
      if (n.child[i] == Node<T, N>::kEmpty) continue;
      ++boxes;
      const BoxHit<T> h = fn(r, n.box(i));
      if (h.hit) { hits |= 1u << i; e[i] = h.t; }
    }
    return hits;
  }
};

// ---------------------------------------------------------------------------------- traversal

// Work counters of one traversal (kept in registers, added to these once per ray).
struct Counters {
  std::uint64_t nodes = 0;  // nodes visited (inner and leaf)
  std::uint64_t boxes = 0;  // child slots tested (the 4-wide tests: four per inner node)
};

namespace detail {
// The lowest set bit of a non-zero 8-bit mask (a table: standard C++, no compiler builtin).
struct LowBit {
  unsigned char v[256];
  constexpr LowBit() : v() {
    for (int m = 1; m < 256; ++m) {
      int i = 0;
      while (!(m >> i & 1)) ++i;
      v[m] = static_cast<unsigned char>(i);
    }
  }
};
inline constexpr LowBit kLowBit{};
inline int lowest(unsigned m) { return kLowBit.v[m]; }
// The number of set bits of an 8-bit mask (a table, as LowBit).
struct PopCount {
  unsigned char v[256];
  constexpr PopCount() : v() {
    for (int m = 1; m < 256; ++m) v[m] = static_cast<unsigned char>(v[m >> 1] + (m & 1));
  }
};
inline constexpr PopCount kPopCount{};
// A hit child's place among the hit children msk when they are ordered by entry, ties to the lower
// slot: the children entered before it, and those entered with it from a lower slot. `lt` and `eq`:
// the slots whose entry is below / equal to child i's (bit j).
inline int rank(unsigned lt, unsigned eq, int i, unsigned msk) {
  return kPopCount.v[(lt | (eq & ((1u << i) - 1))) & msk];
}
// Stack entries: a node (count 0) or a leaf (first primitive, count), with the entry its node test
// reported. Depth: an N-wide level takes at least one binary level (at most 61), and a visit
// pushes at most N - 1 more than it pops: at most 1 + 7 * 61 entries.
template <class T> struct Item { std::uint32_t ref, count; T entry; };
constexpr int kStack = 448;
}  // namespace detail

// The hit children msk in visiting order (by entry, ties to the lower slot): out[r] is the slot
// of rank r; returns their number. Any node test (its entries are set for the hit children only):
// the hit children's entries compared one by one.
template <class Nodes, class T, int N> inline int order(const Nodes&, const T (&e)[N], unsigned msk, int (&out)[N]) {
  int k = 0;
  for (unsigned m = msk; m; m &= m - 1, ++k) {
    const int i = detail::lowest(m);
    unsigned lt = 0, eq = 0;
    for (unsigned m2 = msk; m2; m2 &= m2 - 1) {
      const int j = detail::lowest(m2);
      lt |= unsigned(e[j] < e[i]) << j;
      eq |= unsigned(e[j] == e[i]) << j;
    }
    out[detail::rank(lt, eq, i, msk)] = i;
  }
  return k;
}

#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif
namespace detail {
// order() for the rcp node tests (which write every slot's entry), each child against all N
// entries at once in the SIMD layer's lanes.
template <class T, int N> ISECT_BVH_INLINE int order_lanes(const T (&e)[N], unsigned msk, int (&out)[N]) {
  using L = detail::Lanes<T, N>;
  const typename L::V all = L::load(e);
  int k = 0;
  for (unsigned m = msk; m; m &= m - 1, ++k) {
    const int i = detail::lowest(m);
    const typename L::V x = L::splat(e[i]);
    out[detail::rank(simd8::bits(all < x), simd8::bits(all == x), i, msk)] = i;
  }
  return k;
}
}  // namespace detail
template <class T, int N> ISECT_BVH_INLINE int order(const RcpNodes<T, N>&, const T (&e)[N], unsigned msk, int (&out)[N]) {
  return detail::order_lanes(e, msk, out);
}
template <class T, int N> ISECT_BVH_INLINE int order(const RelNodes<T, N>&, const T (&e)[N], unsigned msk, int (&out)[N]) {
  return detail::order_lanes(e, msk, out);
}
}  // inline namespace avx2 / portable

// Closest hit: front to back, the hit children pushed farthest first so the nearest is visited
// next, tmax shrinking as the leaf tests find hits. leaf(first, count, tmax) tests the leaf's
// primitives and lowers tmax to a closer hit's t. With a culling node test (RcpNodes) a popped
// entry beyond tmax is skipped. One walk, a visit per step(): closest() takes the steps of one
// ray, closest2() interleaves two rays' steps (each ray's visits are its own, in its own order).
template <class T, int N, class Nodes, class Leaf> struct ClosestWalk {
  using Item = detail::Item<T>;
  const Bvh<T, N>& bvh;
  const Nodes& nt;
  T& tmax;
  Leaf& leaf;
  Item stack[detail::kStack];
  int sp = 0;
  Item cur{0, 0, -std::numeric_limits<T>::infinity()};
  std::uint64_t visited = 0, boxes = 0;
  ClosestWalk(const Bvh<T, N>& b, const Nodes& n, T& t, Leaf& l) : bvh(b), nt(n), tmax(t), leaf(l) {}
  // Whether there is anything to walk (call step() only then).
  bool start() const { return !bvh.nodes.empty() && nt.valid(); }
  // Visits cur and moves to the next node or leaf; false when the walk is over.
  ISECT_BVH_INLINE bool step() {
    ++visited;
    if (cur.count) {
      leaf(cur.ref, cur.count, tmax);
    } else {
      const Node<T, N>& n = bvh.nodes[cur.ref];
      T e[N];
      unsigned msk = nt.children(n, tmax, e, boxes);
      if (msk) {
        const unsigned hits = msk;
        // The nearest hit child is visited next without a round trip through the stack; the
        // others are pushed farthest first. Ties go to the lower slot (deterministic).
        const int i0 = detail::lowest(msk);
        msk &= msk - 1;
        if (!msk) {
          cur = {n.child[i0], n.count[i0], e[i0]};
          return true;
        }
        const int i1 = detail::lowest(msk);
        msk &= msk - 1;
        if (!msk) {
          const bool swap = e[i1] < e[i0];
          const int nr = swap ? i1 : i0, fr = swap ? i0 : i1;
          stack[sp++] = {n.child[fr], n.count[fr], e[fr]};
          cur = {n.child[nr], n.count[nr], e[nr]};
          return true;
        }
        int ord[N];
        const int k = order(nt, e, hits, ord);
        for (int j = k - 1; j > 0; --j) stack[sp++] = {n.child[ord[j]], n.count[ord[j]], e[ord[j]]};
        cur = {n.child[ord[0]], n.count[ord[0]], e[ord[0]]};
        return true;
      }
    }
    do {
      if (!sp) return false;
      cur = stack[--sp];
    } while (Nodes::kCull && cur.entry > tmax);
    return true;
  }
  void finish(Counters& c) const {
    c.nodes += visited;
    c.boxes += boxes;
  }
};

template <class T, int N, class Nodes, class Leaf>
inline void closest(const Bvh<T, N>& bvh, const Nodes& nt, T& tmax, Leaf&& leaf, Counters& c) {
  ClosestWalk<T, N, Nodes, std::remove_reference_t<Leaf>> w(bvh, nt, tmax, leaf);
  if (!w.start()) return;
  while (w.step()) {
  }
  w.finish(c);
}

// closest() for two rays at once, their steps interleaved: the same visits, leaf calls and
// results per ray as two closest() calls, in a different order across the two rays. Two
// independent walks give the core two dependency chains to overlap.
template <class T, int N, class Nodes, class Leaf0, class Leaf1>
inline void closest2(const Bvh<T, N>& bvh, const Nodes& nt0, T& tmax0, Leaf0&& leaf0, Counters& c0, const Nodes& nt1,
                     T& tmax1, Leaf1&& leaf1, Counters& c1) {
  ClosestWalk<T, N, Nodes, std::remove_reference_t<Leaf0>> w0(bvh, nt0, tmax0, leaf0);
  ClosestWalk<T, N, Nodes, std::remove_reference_t<Leaf1>> w1(bvh, nt1, tmax1, leaf1);
  bool r0 = w0.start(), r1 = w1.start();
  const bool s0 = r0, s1 = r1;
  while (r0 && r1) {
    r0 = w0.step();
    r1 = w1.step();
  }
  while (r0) r0 = w0.step();
  while (r1) r1 = w1.step();
  if (s0) w0.finish(c0);
  if (s1) w1.finish(c1);
}

// Any hit in [tmin, tmax]: no ordering; leaf(first, count) returns true when it found a hit.
template <class T, int N, class Nodes, class Leaf>
inline bool any(const Bvh<T, N>& bvh, const Nodes& nt, T tmax, Leaf&& leaf, Counters& c) {
  using Item = detail::Item<T>;
  if (bvh.nodes.empty() || !nt.valid()) return false;
  Item stack[detail::kStack];
  int sp = 0;
  stack[sp++] = {0, 0, T(0)};
  std::uint64_t visited = 0, boxes = 0;
  bool hit = false;
  while (sp) {
    const Item it = stack[--sp];
    ++visited;
    if (it.count) {
      if (leaf(it.ref, it.count)) { hit = true; break; }
      continue;
    }
    const Node<T, N>& n = bvh.nodes[it.ref];
    T e[N];
    for (unsigned msk = nt.children(n, tmax, e, boxes); msk; msk &= msk - 1) {
      const int i = detail::lowest(msk);
      stack[sp++] = {n.child[i], n.count[i], e[i]};
    }
  }
  c.nodes += visited;
  c.boxes += boxes;
  return hit;
}

}  // namespace isect::bvh
