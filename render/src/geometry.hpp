// The scene in the precision of the run, its BVH (binned SAH) and its traversal through the
// registry's routines (function pointers chosen by name once per run).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>

#include "isect/fp.hpp"
#include "isect/heightfield.hpp"
#include "isect/skip_self.hpp"
#include "isect/render.hpp"
#include "isect/types.hpp"
#include "cone.hpp"

#include "bvh4.hpp"

namespace isect::render::detail {

enum PrimKind : std::uint8_t { kSphere = 0, kTriangle = 1, kBoxPrim = 2, kPatch = 3, kHeightField = 4, kCone = 5 };
constexpr int kKinds = 6;

// Per-thread counters (summed after the run: integer sums do not depend on the order).
struct Counters {
  std::uint64_t tests[kKinds] = {};  // primitive tests (height field: one per visited cell)
  std::uint64_t box_tests = 0;       // BVH node box tests
  std::uint64_t nodes = 0;           // BVH nodes visited (popped)
  // Rays (closest and any hit) per form of the rcp node test: float, double folded, double
  // widening (bvh4.hpp); none with a registry routine at the nodes.
  std::uint64_t rcp_form[3] = {};
};

template <class T> struct HField {  // a height field in the run's precision
  HeightField<T> hf;
  T zmin = 0, zmax = 0;
  Patch<T> cell(int i, int j) const { return cell_patch(hf, Cell{i, j}); }
};

struct PrimRef {
  std::uint8_t kind;
  std::uint32_t index;   // into the per-kind array
  std::uint32_t object;  // scene object (material, motion)
};

template <class T> struct Node {
  Box<T> b;
  std::uint32_t first;  // inner: left child (right = first + 1); leaf: first primitive
  std::uint32_t count;  // 0 = inner
};

template <class T> struct Methods {
  SphereFn<T> sphere = nullptr;
  TriangleFn<T> triangle = nullptr;
  PatchFn<T> patch = nullptr;
  BoxFn<T> box = nullptr;  // BVH nodes and box primitives
};

template <class T> struct PrimHit {
  bool hit = false;
  T t = 0, u = 0, v = 0;
  std::uint32_t prim = 0;
  int ci = 0, cj = 0;  // height-field cell
};

// What a secondary ray skips of the primitive it leaves (skip-self strategies, isect/skip_self.hpp):
// nothing when prim == kNone; for a height field only its cell (ci, cj).
template <class T> struct Skip {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t prim = kNone;
  SelfSkip<T> rule;
  int ci = -1, cj = -1;
};

template <class T> struct Geometry {
  std::vector<Sphere<T>> spheres;
  std::vector<Triangle<T>> triangles;
  std::vector<Box<T>> boxes;
  std::vector<Patch<T>> patches;
  std::vector<HField<T>> hfields;
  std::vector<Cone<T>> cones;        // NFF cones/cylinders (render-internal routine, cone.hpp)
  std::vector<PrimRef> prims;        // BVH order after build
  std::vector<vec3<T>> velocity;     // per object
  std::vector<bool> moving;          // per object
  std::vector<Node<T>> nodes;        // the binary tree (build order; the traversal uses nodes4)
  std::vector<Node4<T>> nodes4;      // the same tree collapsed to 4-wide nodes
  // float runs: nodes4 with float bounds (the same values) for the rcp test's float form; empty
  // unless every box lies in its range (bvh4.hpp, f_tame_node)
  std::vector<Node4F> nodes4f;
  Methods<T> m;
  bool rcp_nodes = false;  // "slab_robust_rcp" node test (float only)
  bool any_moving = true;  // some object moves (set by build())

  // ------------------------------------------------------------------ per-primitive test
  PrimHit<T> test(std::uint32_t pi, Ray<T> r, T time, Counters& c, const Skip<T>& skip = {}) const {
    const PrimRef& p = prims[pi];
    if (moving[p.object]) r.o = r.o - velocity[p.object] * time;  // move the ray, not the shape
    PrimHit<T> h;
    h.prim = pi;
    const bool own = pi == skip.prim;
    if (own && p.kind != kHeightField) {
      if (skip.rule.all) return h;
      r.tmin = std::max(r.tmin, skip.rule.tmin);
      if (!(r.tmin <= r.tmax)) return h;
    }
    ++c.tests[p.kind];
    switch (p.kind) {
      case kSphere: {
        auto s = m.sphere(r, spheres[p.index]);
        h.hit = s.hit; h.t = s.t;
        break;
      }
      case kTriangle: {
        auto s = m.triangle(r, triangles[p.index]);
        h.hit = s.hit; h.t = s.t; h.u = s.u; h.v = s.v;
        break;
      }
      case kBoxPrim: {
        auto s = m.box(r, boxes[p.index]);
        // Origin inside (t == tmin) is the exit face for a closed box seen from inside.
        h.hit = s.hit; h.t = s.t == r.tmin ? s.t_exit : s.t;
        break;
      }
      case kPatch: {
        auto s = m.patch(r, patches[p.index]);
        h.hit = s.hit; h.t = s.t; h.u = s.u; h.v = s.v;
        break;
      }
      case kHeightField: {
        --c.tests[p.kind];
        h = heightfield(hfields[p.index], r, c, own ? &skip : nullptr);
        break;
      }
      case kCone: {
        const ConeHit s = intersect_cone(r, cones[p.index]);
        h.hit = s.hit; h.t = T(s.t);
        break;
      }
    }
    h.prim = pi;
    if (h.hit && !(h.t >= r.tmin && h.t <= r.tmax)) h.hit = false;  // the contract, enforced
    return h;
  }

  // test() for a scene where nothing moves, with spheres and triangles inline (the common leaf
  // content: no call, no jump table): the same registry routine, the same result.
  [[gnu::always_inline]] PrimHit<T> test_static(std::uint32_t pi, const Ray<T>& r, T time, Counters& c,
                                                const Skip<T>& skip) const {
    const PrimRef& p = prims[pi];
    if (any_moving || p.kind > kTriangle || pi == skip.prim) return test(pi, r, time, c, skip);
    PrimHit<T> h;
    ++c.tests[p.kind];
    if (p.kind == kSphere) {
      const auto s = m.sphere(r, spheres[p.index]);
      h.hit = s.hit; h.t = s.t;
    } else {
      const auto s = m.triangle(r, triangles[p.index]);
      h.hit = s.hit; h.t = s.t; h.u = s.u; h.v = s.v;
    }
    h.prim = pi;
    if (h.hit && !(h.t >= r.tmin && h.t <= r.tmax)) h.hit = false;  // the contract, enforced
    return h;
  }

  // The library's 2D DDA (isect/heightfield.hpp) with the run's height-field cell method; every
  // cell it tests is counted (under kHeightField and kPatch).
  PatchFn<T> hf_method = nullptr;
  // skip: the cell a secondary ray leaves (skip-self), tested by its rule.
  PrimHit<T> heightfield(const HField<T>& f, const Ray<T>& r, Counters& c, const Skip<T>* skip = nullptr) const {
    std::uint64_t n = 0;
    const PatchFn<T> method = hf_method;
    const HeightFieldHit<T> hh = intersect_heightfield_cells(r, f.hf, [&](const Ray<T>& q, const Patch<T>& p, Cell cell) {
      ++n;
      if (skip && cell.i == skip->ci && cell.j == skip->cj) {
        if (skip->rule.all) return PatchHit<T>{};
        Ray<T> q2 = q;
        q2.tmin = std::max(q2.tmin, skip->rule.tmin);
        if (!(q2.tmin <= q2.tmax)) return PatchHit<T>{};
        return method(q2, p);
      }
      return method(q, p);
    });
    c.tests[kHeightField] += n;
    c.tests[kPatch] += n;
    PrimHit<T> h;
    h.hit = hh.hit; h.t = hh.t; h.u = hh.u; h.v = hh.v; h.ci = hh.cell.i; h.cj = hh.cell.j;
    return h;
  }

  // ------------------------------------------------------------------ traversal (4-wide BVH)
  // Stack entries: a Node4 (count 0) or a leaf (first primitive, count), with the entry t its
  // node test reported. Depth: a Node4 level takes at least one binary level (at most 61), and a
  // visit pushes at most four after popping one: at most 1 + 3 * 61 entries.
  struct Item { std::uint32_t ref, count; double entry; };
  static constexpr int kStack = 256;

  static unsigned valid_children(const Node4<T>& n) { return valid_children(n.child); }
  static unsigned valid_children(const std::uint32_t* child) {
#if defined(__SSE2__)
    const __m128i c = _mm_load_si128(reinterpret_cast<const __m128i*>(child));
    return ~unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(c, _mm_set1_epi32(-1))))) & 0xfu;
#else
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) v |= unsigned(child[i] != Node4<T>::kEmpty) << i;
    return v;
#endif
  }
  static constexpr unsigned char kPop4[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  // The children of n the ray enters within [tmin, tmax] (bit i), their entries in e: the
  // render-internal SIMD twin (rcp, float) or the registry's box method per child.
  // `boxes` counts the box tests (a local of the walk, kept in a register, added to the Counters
  // once per ray).
  [[gnu::always_inline]] unsigned children(const RcpRay& q, const Ray<T>& r, const Node4<T>& n, double e[4],
                                           std::uint64_t& boxes) const {
    const unsigned v = valid_children(n);
    boxes += kPop4[v];
    if constexpr (std::is_same_v<T, float>)
      if (rcp_nodes) return node4_rcp(q, n, double(r.tmax), e) & v;
    unsigned hits = 0;
    for (int i = 0; i < 4; ++i) {
      if (!(v >> i & 1)) continue;
      const BoxHit<T> h = m.box(r, n.box(i));
      if (h.hit) { hits |= 1u << i; e[i] = double(h.t); }
    }
    return hits;
  }

  // Closest hit: front to back, the hit children pushed farthest first so the nearest is popped
  // next, tmax shrinking to the best hit. With the rcp test a popped entry beyond the best hit is
  // skipped (its entry is the widened one, so no box the ray enters before tmax is skipped); the
  // registry's methods report an unwidened entry, so that path only orders by it.
  PrimHit<T> closest(Ray<T> r, T time, Counters& c, const Skip<T>& skip = {}) const {
    PrimHit<T> best;
    if (nodes4.empty() || !valid_ray(r)) return best;
    RcpRay q{};
    if constexpr (std::is_same_v<T, float>) q = make_rcp(r);
    const bool cull = rcp_nodes;
    // The float form of the rcp test when the ray and the tree lie in its range (bvh4.hpp).
    const bool use_f = rcp_nodes && !nodes4f.empty() && q.ftame;
    if (rcp_nodes) ++c.rcp_form[use_f ? 0 : q.fold ? 1 : 2];
    Item stack[kStack];
    int sp = 0;
    Item cur{0, 0, -std::numeric_limits<double>::infinity()};
    std::uint64_t visited = 0, boxes = 0;
    for (;;) {
      ++visited;
      if (cur.count) {
        for (std::uint32_t i = cur.ref; i < cur.ref + cur.count; ++i) {
          const PrimHit<T> h = test_static(i, r, time, c, skip);
          if (h.hit && (!best.hit || h.t < best.t)) {
            best = h;
            r.tmax = h.t;
          }
        }
      } else {
        double e[4];
        unsigned msk;
        const std::uint32_t *child, *count;
        if (use_f) {  // float runs only (use_f is false otherwise)
          const Node4F& n = nodes4f[cur.ref];
          const unsigned v = valid_children(n.child);
          boxes += kPop4[v];
          if constexpr (std::is_same_v<T, float>) msk = node4f_rcp(q, n, r.tmax, e) & v;
          else msk = 0;
          child = n.child;
          count = n.count;
        } else {
          const Node4<T>& n = nodes4[cur.ref];
          msk = children(q, r, n, e, boxes);
          child = n.child;
          count = n.count;
        }
        if (msk) {
          // The nearest hit child is visited next without a round trip through the stack; the
          // others are pushed farthest first. Ties go to the lower slot (deterministic).
          const int i0 = __builtin_ctz(msk);
          msk &= msk - 1;
          if (!msk) {
            cur = {child[i0], count[i0], e[i0]};
            continue;
          }
          const int i1 = __builtin_ctz(msk);
          msk &= msk - 1;
          if (!msk) {
            const bool swap = e[i1] < e[i0];
            const int nr = swap ? i1 : i0, fr = swap ? i0 : i1;
            stack[sp++] = {child[fr], count[fr], e[fr]};
            cur = {child[nr], count[nr], e[nr]};
            continue;
          }
          Item h[4];
          h[0] = {child[i0], count[i0], e[i0]};
          int k = 1;
          for (msk |= 1u << i1; msk; msk &= msk - 1) {
            const int i = __builtin_ctz(msk);
            int j = k++;
            for (; j > 0 && h[j - 1].entry > e[i]; --j) h[j] = h[j - 1];  // ascending by entry
            h[j] = {child[i], count[i], e[i]};
          }
          for (int j = k - 1; j > 0; --j) stack[sp++] = h[j];
          cur = h[0];
          continue;
        }
      }
      do {
        if (!sp) {
          c.nodes += visited;
          c.box_tests += boxes;
          return best;
        }
        cur = stack[--sp];
      } while (cull && cur.entry > double(r.tmax));
    }
  }

  // Any hit in [tmin, tmax] (shadow rays): no ordering.
  bool occluded(const Ray<T>& r, T time, Counters& c, const Skip<T>& skip = {}) const {
    if (nodes4.empty() || !valid_ray(r)) return false;
    RcpRay q{};
    if constexpr (std::is_same_v<T, float>) q = make_rcp(r);
    if (rcp_nodes) ++c.rcp_form[q.fold ? 1 : 2];  // any hit: the double forms
    Item stack[kStack];
    int sp = 0;
    stack[sp++] = {0, 0, 0.0};
    std::uint64_t visited = 0, boxes = 0;
    bool hit = false;
    while (sp && !hit) {
      const Item it = stack[--sp];
      ++visited;
      if (it.count) {
        for (std::uint32_t i = 0; i < it.count && !hit; ++i) hit = test_static(it.ref + i, r, time, c, skip).hit;
        continue;
      }
      const Node4<T>& n = nodes4[it.ref];
      double e[4];
      for (unsigned msk = children(q, r, n, e, boxes); msk; msk &= msk - 1) {
        const int i = __builtin_ctz(msk);
        stack[sp++] = {n.child[i], n.count[i], e[i]};
      }
    }
    c.nodes += visited;
    c.box_tests += boxes;
    return hit;
  }

  // ------------------------------------------------------------------ build
  struct BuildPrim { double lo[3], hi[3], c[3]; };

  void build(const std::vector<BuildPrim>& bp) {
    nodes.clear();
    nodes4.clear();
    nodes4f.clear();
    if (prims.empty()) return;
    for (const BuildPrim& p : bp)
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p.lo[a]) || !std::isfinite(p.hi[a]))
          throw std::invalid_argument("a primitive has non-finite bounds (NaN or Inf coordinates)");
    std::vector<std::uint32_t> idx(prims.size());
    for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
    nodes.reserve(2 * prims.size());
    nodes.push_back({});
    build_rec(0, bp, idx, 0, std::uint32_t(idx.size()), 0);
    std::vector<PrimRef> ordered(prims.size());
    for (std::size_t i = 0; i < idx.size(); ++i) ordered[i] = prims[idx[i]];
    prims.swap(ordered);
    nodes4 = collapse4<T>(nodes);
    nodes4f.clear();
    if constexpr (std::is_same_v<T, float>) {
      nodes4f.reserve(nodes4.size());
      for (const Node4<T>& n : nodes4) nodes4f.push_back(to_float_node(n));
      for (const Node4F& n : nodes4f)
        if (!f_tame_node(n)) { nodes4f.clear(); break; }
    }
    any_moving = std::find(moving.begin(), moving.end(), true) != moving.end();
  }

 private:
  static T down(double x) {  // the largest T <= x
    T t = T(x);
    return double(t) > x ? next_down(t) : t;
  }
  static T up(double x) {
    T t = T(x);
    return double(t) < x ? next_up(t) : t;
  }

  void build_rec(std::uint32_t ni, const std::vector<BuildPrim>& bp, std::vector<std::uint32_t>& idx,
                 std::uint32_t b, std::uint32_t e, int depth) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    double clo[3] = {1e300, 1e300, 1e300}, chi[3] = {-1e300, -1e300, -1e300};
    for (std::uint32_t i = b; i < e; ++i)
      for (int a = 0; a < 3; ++a) {
        const BuildPrim& p = bp[idx[i]];
        lo[a] = std::min(lo[a], p.lo[a]); hi[a] = std::max(hi[a], p.hi[a]);
        clo[a] = std::min(clo[a], p.c[a]); chi[a] = std::max(chi[a], p.c[a]);
      }
    // Rounded outward: a box of T never shrinks below the double bounds.
    nodes[ni].b = {{down(lo[0]), down(lo[1]), down(lo[2])}, {up(hi[0]), up(hi[1]), up(hi[2])}};
    const std::uint32_t n = e - b;
    auto make_leaf = [&] { nodes[ni].first = b; nodes[ni].count = n; };
    if (n <= 2 || depth >= 60) return make_leaf();

    constexpr int kBins = 16;
    auto area = [](const double* l, const double* h) {
      const double dx = h[0] - l[0], dy = h[1] - l[1], dz = h[2] - l[2];
      return dx < 0 ? 0.0 : 2 * (dx * dy + dy * dz + dz * dx);
    };
    double best_cost = 1e300;
    int best_axis = -1, best_split = 0;
    for (int a = 0; a < 3; ++a) {
      const double ext = chi[a] - clo[a];
      if (!(ext > 0)) continue;
      struct Bin { double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}; int n = 0; };
      Bin bins[kBins];
      for (std::uint32_t i = b; i < e; ++i) {
        const BuildPrim& p = bp[idx[i]];
        int k = std::min(kBins - 1, int(kBins * (p.c[a] - clo[a]) / ext));
        Bin& bn = bins[k];
        ++bn.n;
        for (int q = 0; q < 3; ++q) { bn.lo[q] = std::min(bn.lo[q], p.lo[q]); bn.hi[q] = std::max(bn.hi[q], p.hi[q]); }
      }
      double rarea[kBins];
      int rcount[kBins];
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
        const double cost = area(lacc.lo, lacc.hi) * lacc.n + rarea[k + 1] * rcount[k + 1];
        if (cost < best_cost) { best_cost = cost; best_axis = a; best_split = k; }
      }
    }
    // SAH with traversal cost 1 and intersection cost 1 per primitive.
    const double leaf_cost = area(lo, hi) * n;
    if (best_axis < 0 || (n <= 8 && best_cost + area(lo, hi) >= leaf_cost)) return make_leaf();
    const double ext = chi[best_axis] - clo[best_axis];
    auto mid = std::partition(idx.begin() + b, idx.begin() + e, [&](std::uint32_t i) {
      int k = std::min(kBins - 1, int(kBins * (bp[i].c[best_axis] - clo[best_axis]) / ext));
      return k <= best_split;
    });
    std::uint32_t m_ = std::uint32_t(mid - idx.begin());
    if (m_ == b || m_ == e) m_ = b + n / 2;  // cannot happen with non-empty sides; kept as a guard
    const std::uint32_t left = std::uint32_t(nodes.size());
    nodes.push_back({});
    nodes.push_back({});
    nodes[ni].first = left;
    nodes[ni].count = 0;
    build_rec(left, bp, idx, b, m_, depth + 1);
    build_rec(left + 1, bp, idx, m_, e, depth + 1);
  }
};

}  // namespace isect::render::detail
