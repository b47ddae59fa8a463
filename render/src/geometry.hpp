// The scene in the precision of the run and how a ray meets it: the primitives per kind, the
// library's BVH over them (isect/bvh.hpp: 8-wide for float runs, 4-wide for double; node tests
// isect/box_slab_rcp.hpp), and the
// leaf tests. A leaf tests its primitives with the batched one-ray kernels (isect/batch8.hpp:
// one ray against packs of eight triangles, spheres or patches) where the run's method has a
// batched twin (float runs), else with the registry's routines one primitive at a time (the
// scalar path, always available as an option). Both give the same hits, bit for bit: each
// kernel's lanes are its scalar twin's answers, and a leaf keeps the scalar order's tie rule.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>

#include "isect/batch8.hpp"
#include "isect/bvh.hpp"
#include "isect/fp.hpp"
#include "isect/heightfield.hpp"
#include "isect/render.hpp"
#include "isect/skip_self.hpp"
#include "isect/types.hpp"
#include "cone.hpp"

namespace isect::render::detail {

enum PrimKind : std::uint8_t { kSphere = 0, kTriangle = 1, kBoxPrim = 2, kPatch = 3, kHeightField = 4, kCone = 5 };
constexpr int kKinds = 6;

// How the BVH nodes are tested: slab_robust_rcp, its form chosen per ray (narrow when in range)
// or forced to the folded or widening form; or a registry box method per child.
enum class NodeTest : std::uint8_t { rcp, rcp_folded, rcp_widening, registry };

// Per-thread counters (summed after the run: integer sums do not depend on the order).
struct Counters {
  std::uint64_t tests[kKinds] = {};  // primitive tests (height field: one per visited cell)
  std::uint64_t box_tests = 0;       // BVH node box tests
  std::uint64_t nodes = 0;           // BVH nodes visited (inner and leaf)
  // Rays (closest and any hit) per form of slab_robust_rcp at the nodes (box::RcpForm order:
  // narrow, folded, widening); none with a registry routine at the nodes.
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

template <class T> struct Methods {
  SphereFn<T> sphere = nullptr;
  TriangleFn<T> triangle = nullptr;
  PatchFn<T> patch = nullptr;
  BoxFn<T> box = nullptr;  // box primitives (and the BVH nodes with NodeTest::registry)
};

// The batched one-ray kernel of a triangle method, if it has one (batch8.hpp's twins).
enum class TriangleKernel : std::uint8_t { none, moller_trumbore, moller_trumbore_fma, watertight };
inline TriangleKernel triangle_kernel_of(const std::string& method) {
  if (method == "moller_trumbore") return TriangleKernel::moller_trumbore;
  if (method == "moller_trumbore_fma") return TriangleKernel::moller_trumbore_fma;
  if (method == "watertight") return TriangleKernel::watertight;
  return TriangleKernel::none;
}
inline bool sphere_kernel_of(const std::string& method) { return method == "stable"; }
inline bool patch_kernel_of(const std::string& method) { return method == "bilinear"; }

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

// A leaf's batched packs (float runs): its first ntri primitives are static triangles in
// ceil(ntri / 8) packs from tri8[tri], then nsph static spheres (sph8[sph]...), then npat static
// patches (pat8[pat]...); the rest are tested one at a time.
struct LeafPacks {
  std::uint32_t tri = 0, sph = 0, pat = 0;
  std::uint32_t ntri = 0, nsph = 0, npat = 0;
};

// The rays of a run and their answers, per thread (RenderOptions::ray_log).
using RayRecorder = tbb::enumerable_thread_specific<std::vector<RayRecord>>;

// The BVH's width per precision: eight float lanes per node test on AVX2; double nodes 4 wide.
template <class T> constexpr int kBvhWidth = std::is_same_v<T, float> ? 8 : 4;

template <class T> struct Geometry {
  static constexpr int kWidth = kBvhWidth<T>;
  using Tree = bvh::Bvh<T, kWidth>;
  using Node = bvh::Node<T, kWidth>;
  std::vector<Sphere<T>> spheres;
  std::vector<Triangle<T>> triangles;
  std::vector<Box<T>> boxes;
  std::vector<Patch<T>> patches;
  std::vector<HField<T>> hfields;
  std::vector<Cone<T>> cones;        // NFF cones/cylinders (render-internal routine, cone.hpp)
  std::vector<PrimRef> prims;        // BVH (leaf) order after build
  std::vector<vec3<T>> velocity;     // per object
  std::vector<bool> moving;          // per object
  Tree bvh;                          // nodes over prims (built by build())
  bvh::BuildOptions build_options;
  Methods<T> m;
  // The height-field cell method (the library's 2D DDA, isect/heightfield.hpp, tests every cell
  // it visits with it; counted under kHeightField and kPatch).
  PatchFn<T> hf_method = nullptr;
  NodeTest node_test = NodeTest::rcp;
  // Leaf kernels: requested (batched) and, per kind, whether the run's method has a batched twin
  // (set before build(); float only).
  bool batched = false;
  TriangleKernel tri_kernel = TriangleKernel::none;
  bool sph_kernel = false, pat_kernel = false;
  bool any_moving = true;  // some object moves (set by build())
  RayRecorder* recorder = nullptr;  // records every closest() and occluded() ray (f32 runs)

  // Batched leaves (built by build() when batched): per primitive position, the index in `leaves`
  // of the leaf starting there.
  std::vector<std::uint32_t> leaf_at;
  std::vector<LeafPacks> leaves;
  std::vector<batch8::Triangles8> tri8;
  std::vector<batch8::Spheres8> sph8;
  std::vector<batch8::Patches8> pat8;

  // The tree and the sphere packs seen from the camera's eye (set_eye(), float runs with batched
  // leaves and the rcp node test): rays from the eye walk them, with the same hits, counters and
  // order as on the tree itself (bvh::RelNodes, batch8::SpheresRel8), and a node's or a sphere's
  // difference from the eye is computed once per render instead of once per ray.
  struct Eye {
    bool on = false;
    bvh::RelativeTree<T, kWidth> rel;
    std::vector<batch8::SpheresRel8> sph8;
  };
  Eye eye;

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

  // ------------------------------------------------------------------ leaves
  // Storage for a per-ray preparation of the batched kernels, made at the first leaf that needs
  // it: nothing is written before (value-initialising both per ray cost two `rep stos`, a
  // sizeable part of a short traversal).
  template <class X> struct Lazy {
    union { X x; };
    bool ready = false;
    Lazy() {}
    template <class Make> X& get(Make&& make) {
      if (!ready) { new (&x) X(make()); ready = true; }
      return x;
    }
  };

  // One ray's leaf tests for closest(): `best` the closest hit so far; tmax shrinks with it.
  struct ClosestLeaf {
    const Geometry& g;
    Ray<T> r;  // r.tmax follows tmax
    T time;
    Counters& c;
    const Skip<T>& skip;
    PrimHit<T> best;
    Lazy<batch8::OneRay> one;
    Lazy<batch8::WatertightOneRay> wt;
    bool from_eye = false;  // r starts at the eye: the spheres' relative packs (Eye) apply
    ClosestLeaf(const Geometry& g_, const Ray<T>& r_, T time_, Counters& c_, const Skip<T>& skip_)
        : g(g_), r(r_), time(time_), c(c_), skip(skip_) {}
    batch8::OneRay& one_ray() { return one.get([&] { return batch8::one_ray(r); }); }
    batch8::WatertightOneRay& wt_ray() { return wt.get([&] { return batch8::watertight_one_ray(r); }); }

    // The scalar order's rule: a hit replaces the best only when strictly closer.
    void take(const PrimHit<T>& h, T& tmax) {
      if (h.hit && (!best.hit || h.t < best.t)) {
        best = h;
        tmax = h.t;
      }
    }
    void scalar(std::uint32_t first, std::uint32_t count, T& tmax) {
      for (std::uint32_t i = first; i < first + count; ++i) {
        r.tmax = tmax;
        take(g.test_static(i, r, time, c, skip), tmax);
      }
    }
    // The lanes of a pack in lane order (the scalar order), each as its scalar twin answered.
    template <class Hits> void lanes(unsigned mask, const Hits& h, std::uint32_t pos, T& tmax, bool uv) {
      for (; mask; mask &= mask - 1) {
        const int i = __builtin_ctz(mask);
        PrimHit<T> p;
        p.hit = h.t[i] >= r.tmin && h.t[i] <= tmax;  // the contract, enforced (as test())
        p.t = h.t[i];
        if constexpr (std::is_same_v<Hits, batch8::SphereHits8>) (void)uv;
        else { p.u = h.u[i]; p.v = h.v[i]; }
        p.prim = pos + std::uint32_t(i);
        take(p, tmax);
      }
    }
    void operator()(std::uint32_t first, std::uint32_t count, T& tmax) {
      if constexpr (std::is_same_v<T, float>) {
        if (g.batched && skip.prim - first >= count) {
          const LeafPacks& L = g.leaves[g.leaf_at[first]];
          for (std::uint32_t k = 0; k * 8 < L.ntri; ++k) {
            batch8::TriangleHits8 h;
            unsigned mask;
            const batch8::Triangles8& s = g.tri8[L.tri + k];
            if (g.tri_kernel == TriangleKernel::watertight) {
              batch8::WatertightOneRay& w = wt_ray();
              w.ray.tmax = tmax;
              mask = batch8::detail::watertight_1ray<simd8::Native>(w, s, h);
            } else {
              batch8::OneRay& o = one_ray();
              o.ray.tmax = tmax;
              mask = g.tri_kernel == TriangleKernel::moller_trumbore
                         ? batch8::detail::moller_trumbore_1ray<simd8::Native>(o, s, h)
                         : batch8::detail::moller_trumbore_fma_1ray<simd8::Native>(o, s, h);
            }
            const std::uint32_t n = std::min<std::uint32_t>(8, L.ntri - k * 8);
            c.tests[kTriangle] += n;
            lanes(mask & ((1u << n) - 1), h, first + 8 * k, tmax, true);
          }
          for (std::uint32_t k = 0; k * 8 < L.nsph; ++k) {
            batch8::SphereHits8 h;
            batch8::OneRay& o = one_ray();
            o.ray.tmax = tmax;
            const unsigned mask = from_eye ? batch8::detail::stable_rel_1ray<simd8::Native>(o, g.eye.sph8[L.sph + k], h)
                                           : batch8::detail::stable_1ray<simd8::Native>(o, g.sph8[L.sph + k], h);
            const std::uint32_t n = std::min<std::uint32_t>(8, L.nsph - k * 8);
            c.tests[kSphere] += n;
            lanes(mask & ((1u << n) - 1), h, first + L.ntri + 8 * k, tmax, false);
          }
          for (std::uint32_t k = 0; k * 8 < L.npat; ++k) {
            batch8::PatchHits8 h;
            batch8::OneRay& o = one_ray();
            o.ray.tmax = tmax;
            const unsigned mask = batch8::detail::bilinear_1ray<simd8::Native>(o, g.pat8[L.pat + k], h);
            const std::uint32_t n = std::min<std::uint32_t>(8, L.npat - k * 8);
            c.tests[kPatch] += n;
            lanes(mask & ((1u << n) - 1), h, first + L.ntri + L.nsph + 8 * k, tmax, true);
          }
          const std::uint32_t rest = first + L.ntri + L.nsph + L.npat;
          if (rest < first + count) scalar(rest, first + count - rest, tmax);
          return;
        }
      }
      scalar(first, count, tmax);  // also the leaf holding the primitive a secondary ray skips
    }
  };

  // One ray's leaf tests for occluded(): any hit.
  struct AnyLeaf {
    const Geometry& g;
    const Ray<T>& r;
    T time;
    Counters& c;
    const Skip<T>& skip;
    Lazy<batch8::OneRay> one;
    Lazy<batch8::WatertightOneRay> wt;
    AnyLeaf(const Geometry& g_, const Ray<T>& r_, T time_, Counters& c_, const Skip<T>& skip_)
        : g(g_), r(r_), time(time_), c(c_), skip(skip_) {}
    const batch8::OneRay& one_ray() { return one.get([&] { return batch8::one_ray(r); }); }
    const batch8::WatertightOneRay& wt_ray() { return wt.get([&] { return batch8::watertight_one_ray(r); }); }
    bool scalar(std::uint32_t first, std::uint32_t count) {
      for (std::uint32_t i = first; i < first + count; ++i)
        if (g.test_static(i, r, time, c, skip).hit) return true;
      return false;
    }
    // Any lane inside [tmin, tmax] (the contract, enforced as test() does).
    template <class Hits> bool any_lane(unsigned mask, const Hits& h) const {
      for (; mask; mask &= mask - 1) {
        const int i = __builtin_ctz(mask);
        if (h.t[i] >= r.tmin && h.t[i] <= r.tmax) return true;
      }
      return false;
    }
    bool operator()(std::uint32_t first, std::uint32_t count) {
      if constexpr (std::is_same_v<T, float>) {
        if (g.batched && skip.prim - first >= count) {
          const LeafPacks& L = g.leaves[g.leaf_at[first]];
          for (std::uint32_t k = 0; k * 8 < L.ntri; ++k) {
            batch8::TriangleHits8 h;
            const batch8::Triangles8& s = g.tri8[L.tri + k];
            const unsigned mask = g.tri_kernel == TriangleKernel::watertight
                                      ? batch8::detail::watertight_1ray<simd8::Native>(wt_ray(), s, h)
                                  : g.tri_kernel == TriangleKernel::moller_trumbore
                                      ? batch8::detail::moller_trumbore_1ray<simd8::Native>(one_ray(), s, h)
                                      : batch8::detail::moller_trumbore_fma_1ray<simd8::Native>(one_ray(), s, h);
            const std::uint32_t n = std::min<std::uint32_t>(8, L.ntri - k * 8);
            c.tests[kTriangle] += n;
            if (any_lane(mask & ((1u << n) - 1), h)) return true;
          }
          for (std::uint32_t k = 0; k * 8 < L.nsph; ++k) {
            batch8::SphereHits8 h;
            const unsigned mask = batch8::detail::stable_1ray<simd8::Native>(one_ray(), g.sph8[L.sph + k], h);
            const std::uint32_t n = std::min<std::uint32_t>(8, L.nsph - k * 8);
            c.tests[kSphere] += n;
            if (any_lane(mask & ((1u << n) - 1), h)) return true;
          }
          for (std::uint32_t k = 0; k * 8 < L.npat; ++k) {
            batch8::PatchHits8 h;
            const unsigned mask = batch8::detail::bilinear_1ray<simd8::Native>(one_ray(), g.pat8[L.pat + k], h);
            const std::uint32_t n = std::min<std::uint32_t>(8, L.npat - k * 8);
            c.tests[kPatch] += n;
            if (any_lane(mask & ((1u << n) - 1), h)) return true;
          }
          const std::uint32_t rest = first + L.ntri + L.nsph + L.npat;
          return rest < first + count && scalar(rest, first + count - rest);
        }
      }
      return scalar(first, count);
    }
  };

  // ------------------------------------------------------------------ traversal
  // The closest hit in [tmin, tmax] (the BVH's front-to-back walk, isect/bvh.hpp).
  PrimHit<T> closest(const Ray<T>& r, T time, Counters& c, const Skip<T>& skip = {}) const {
    if (bvh.empty()) return {};
    ClosestLeaf leaf(*this, r, time, c, skip);
    T tmax = r.tmax;
    bvh::Counters bc;
    if (eye.on) {
      const bvh::RelNodes<T, kWidth> rn(r, eye.rel);
      if (rn.usable()) {
        ++c.rcp_form[int(box::RcpForm::narrow)];
        leaf.from_eye = true;
        bvh::closest(eye.rel.tree, rn, tmax, leaf, bc);
        c.nodes += bc.nodes;
        c.box_tests += bc.boxes;
        if (recorder) record(r, false, leaf.best.hit);
        return leaf.best;
      }
    }
    if (node_test == NodeTest::registry) {
      if (!valid_ray(r)) return {};
      bvh::closest(bvh, bvh::BoxFnNodes<T, kWidth>(m.box, r), tmax, leaf, bc);
    } else {
      const bvh::RcpNodes<T, kWidth> nodes(r, bvh, want_form());
      if (!nodes.valid()) return {};  // valid_ray(r), decided by the ray's preparation
      ++c.rcp_form[int(nodes.form)];
      bvh::closest(bvh, nodes, tmax, leaf, bc);
    }
    c.nodes += bc.nodes;
    c.box_tests += bc.boxes;
    if (recorder) record(r, false, leaf.best.hit);
    return leaf.best;
  }

  // closest() of two rays, their traversals interleaved (bvh::closest2): the same hits, counters
  // and records as closest(r0) then closest(r1).
  void closest2(const Ray<T>& r0, const Ray<T>& r1, T time, Counters& c, PrimHit<T>& h0, PrimHit<T>& h1) const {
    if (bvh.empty() || node_test == NodeTest::registry) {
      h0 = closest(r0, time, c);
      h1 = closest(r1, time, c);
      return;
    }
    const Skip<T> none{};
    ClosestLeaf l0(*this, r0, time, c, none), l1(*this, r1, time, c, none);
    T t0 = r0.tmax, t1 = r1.tmax;
    bvh::Counters bc;
    if (eye.on) {
      const bvh::RelNodes<T, kWidth> e0(r0, eye.rel), e1(r1, eye.rel);
      if (!e0.usable() || !e1.usable()) {
        h0 = closest(r0, time, c);
        h1 = closest(r1, time, c);
        return;
      }
      c.rcp_form[int(box::RcpForm::narrow)] += 2;
      l0.from_eye = l1.from_eye = true;
      bvh::closest2(eye.rel.tree, e0, t0, l0, bc, e1, t1, l1, bc);
    } else {
      const bvh::RcpNodes<T, kWidth> n0(r0, bvh, want_form()), n1(r1, bvh, want_form());
      if (n0.valid()) ++c.rcp_form[int(n0.form)];
      if (n1.valid()) ++c.rcp_form[int(n1.form)];
      bvh::closest2(bvh, n0, t0, l0, bc, n1, t1, l1, bc);
    }
    c.nodes += bc.nodes;
    c.box_tests += bc.boxes;
    h0 = l0.best;  // an invalid ray's walk does not start: no hit
    h1 = l1.best;
    if (recorder) {
      record(r0, false, h0.hit);
      record(r1, false, h1.hit);
    }
  }

  // Any hit in [tmin, tmax] (shadow rays): no ordering.
  bool occluded(const Ray<T>& r, T time, Counters& c, const Skip<T>& skip = {}) const {
    if (bvh.empty()) return false;
    AnyLeaf leaf(*this, r, time, c, skip);
    bvh::Counters bc;
    bool hit;
    if (node_test == NodeTest::registry) {
      if (!valid_ray(r)) return false;
      hit = bvh::any(bvh, bvh::BoxFnNodes<T, kWidth>(m.box, r), r.tmax, leaf, bc);
    } else {
      const bvh::RcpNodes<T, kWidth> nodes(r, bvh, want_form());
      if (!nodes.valid()) return false;
      ++c.rcp_form[int(nodes.form)];
      hit = bvh::any(bvh, nodes, r.tmax, leaf, bc);
    }
    c.nodes += bc.nodes;
    c.box_tests += bc.boxes;
    if (recorder) record(r, true, hit);
    return hit;
  }

  // The eye's relative tree and sphere packs (Eye), after build(): float runs with batched leaves
  // and the rcp node test on a tame tree; otherwise nothing (every ray walks the tree itself).
  void set_eye(const vec3<T>& o) {
    eye = {};
    if constexpr (std::is_same_v<T, float>) {
      if (!batched || node_test != NodeTest::rcp || !bvh.tame || bvh.empty()) return;
      eye.rel = bvh::relative_tree(bvh, o);
      eye.sph8.reserve(sph8.size());
      for (const batch8::Spheres8& s : sph8) eye.sph8.push_back(batch8::sphere::relative(s, o));
      eye.on = true;
    } else {
      (void)o;
    }
  }

  // The bytes of the primitives, the BVH and the leaf packs (RenderStats::geometry_bytes).
  std::uint64_t bytes() const {
    std::uint64_t n = 0;
    auto add = [&](const auto& v) { n += std::uint64_t(v.size()) * sizeof(v[0]); };
    add(spheres); add(triangles); add(boxes); add(patches); add(cones); add(prims); add(velocity);
    for (const HField<T>& f : hfields) n += sizeof(f) + std::uint64_t(f.hf.h.size()) * sizeof(T);
    add(bvh.nodes); add(leaf_at); add(leaves); add(tri8); add(sph8); add(pat8);
    add(eye.rel.tree.nodes); add(eye.sph8);
    return n;
  }

  // ------------------------------------------------------------------ build
  using BuildPrim = bvh::PrimBounds;

  // Builds the BVH over prims (bounds bp, in prims' order), puts prims in leaf order and, within
  // each leaf, static triangles first, then static spheres, static patches and the rest (an
  // order both leaf paths share), then packs the batched leaves.
  void build(const std::vector<BuildPrim>& bp) {
    bvh = {};
    leaf_at.clear(); leaves.clear(); tri8.clear(); sph8.clear(); pat8.clear();
    any_moving = std::find(moving.begin(), moving.end(), true) != moving.end();
    if (prims.empty()) return;
    std::vector<std::uint32_t> order;
    // Float trees are shaped for the batched leaves (a pack of 8 per leaf test) whichever leaf
    // path runs, so both walk the same tree.
    bvh::BuildOptions bo = build_options;
    if (std::is_same_v<T, float>) bo.leaf_block = 8;
    bvh = bvh::build<T, kWidth>(bp, order, bo);
    std::vector<PrimRef> ordered(prims.size());
    for (std::size_t i = 0; i < order.size(); ++i) ordered[i] = prims[order[i]];
    prims.swap(ordered);
    auto rank = [&](const PrimRef& p) {
      if (moving[p.object]) return 3;
      return p.kind == kTriangle ? 0 : p.kind == kSphere ? 1 : p.kind == kPatch ? 2 : 3;
    };
    for_each_leaf([&](std::uint32_t first, std::uint32_t count) {
      std::stable_sort(prims.begin() + first, prims.begin() + first + count,
                       [&](const PrimRef& a, const PrimRef& b) { return rank(a) < rank(b); });
    });
    if constexpr (std::is_same_v<T, float>) {
      if (!batched) return;
      leaf_at.assign(prims.size(), 0);
      for_each_leaf([&](std::uint32_t first, std::uint32_t count) {
        LeafPacks L;
        std::uint32_t i = first;
        const std::uint32_t end = first + count;
        auto take = [&](int want, bool on, std::uint32_t& n) {
          if (!on) return;
          while (i < end && rank(prims[i]) == want) { ++n; ++i; }
        };
        take(0, tri_kernel != TriangleKernel::none, L.ntri);
        take(1, sph_kernel, L.nsph);
        take(2, pat_kernel, L.npat);
        L.tri = std::uint32_t(tri8.size());
        for (std::uint32_t k = 0; k < L.ntri; ++k) {
          if (k % 8 == 0) tri8.push_back(pad(batch8::Triangles8{}, triangles[prims[first].index]));
          batch8::set_lane(tri8.back(), int(k % 8), triangles[prims[first + k].index]);
        }
        L.sph = std::uint32_t(sph8.size());
        for (std::uint32_t k = 0; k < L.nsph; ++k) {
          if (k % 8 == 0) sph8.push_back(pad(batch8::Spheres8{}, spheres[prims[first + L.ntri].index]));
          batch8::set_lane(sph8.back(), int(k % 8), spheres[prims[first + L.ntri + k].index]);
        }
        L.pat = std::uint32_t(pat8.size());
        for (std::uint32_t k = 0; k < L.npat; ++k) {
          if (k % 8 == 0) pat8.push_back(pad(batch8::Patches8{}, patches[prims[first + L.ntri + L.nsph].index]));
          batch8::set_lane(pat8.back(), int(k % 8), patches[prims[first + L.ntri + L.nsph + k].index]);
        }
        leaf_at[first] = std::uint32_t(leaves.size());
        leaves.push_back(L);
      });
    }
  }

 private:
  // Unused lanes hold a copy of a real shape (finite, so no lane can trap or slow down); their
  // answers are masked off.
  template <class Pack, class Shape> static Pack pad(Pack p, const Shape& s) {
    for (int i = 0; i < 8; ++i) batch8::set_lane(p, i, s);
    return p;
  }

  template <class F> void for_each_leaf(F&& f) const {
    for (const Node& n : bvh.nodes)
      for (int i = 0; i < kWidth; ++i)
        if (n.child[i] != Node::kEmpty && n.count[i]) f(n.child[i], n.count[i]);
  }

  void record(const Ray<T>& r, bool any, bool hit) const {
    recorder->local().push_back({{float(r.o.x), float(r.o.y), float(r.o.z)},
                                 {float(r.d.x), float(r.d.y), float(r.d.z)},
                                 float(r.tmin), float(r.tmax), any, hit});
  }

  box::RcpForm want_form() const {
    return node_test == NodeTest::rcp_folded     ? box::RcpForm::folded
           : node_test == NodeTest::rcp_widening ? box::RcpForm::widening
                                                 : box::RcpForm::narrow;
  }
};

}  // namespace isect::render::detail
