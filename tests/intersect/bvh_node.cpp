// Tests of isect/bvh_node.hpp and isect/bvh.hpp: every lane of the 4- and 8-wide node kernels is
// the scalar node test rcp_test (the registry rows' definition), in every form and both
// precisions, and the BVH built and walked on its own (no tracer) finds brute force's closest and
// any hit.
// Compiled twice, as batch8.cpp: into test_intersect (portable backend) and test_batch8_avx2 (AVX2).
// The rows against the exact oracle: tests/oracle/box_rcp.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "batch8_cases.hpp"
#include "isect/box_slab_rcp.hpp"
#include "isect/bvh.hpp"
#include "isect/registry.hpp"
#include "isect/sphere_stable.hpp"

using namespace isect;
using batch8_test::Gen;

namespace {

template <class T> bool finite_box(const Box<T>& b) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a]) || !(b.lo[a] <= b.hi[a])) return false;
  return true;
}

template <class T, int N> bvh::Node<T, N> node_of(const Box<T> (&b)[N]) {
  bvh::Node<T, N> n{};
  for (int i = 0; i < N; ++i) {
    for (int a = 0; a < 3; ++a) { n.lo[a][i] = b[i].lo[a]; n.hi[a][i] = b[i].hi[a]; }
    n.child[i] = 0;
    n.count[i] = 1;
  }
  return n;
}

// Boxes and rays from batch8's adversarial box cases (faces, edges, corners, parallel, inside,
// flat, tiny and huge scales), the node tests' preconditions kept: finite boxes with lo <= hi,
// valid rays; a quarter of the rays with a zero component, some with a negative tmin.
template <class T> struct NodeCases {
  Gen g;
  explicit NodeCases(std::uint64_t seed) : g(seed) {}
  Box<T> box() {
    for (;;) {
      Ray<float> r;
      Box<float> b;
      batch8_test::box_case(g, r, b);
      const Box<T> c{vec3<T>(b.lo), vec3<T>(b.hi)};
      if (finite_box(c)) return c;
    }
  }
  // A ray aimed at a point of `aim` (inside, on a face, an edge or a corner, or just outside).
  Ray<T> ray(const Box<T>& aim) {
    for (;;) {
      vec3<double> p;
      double ext = 0;
      for (int a = 0; a < 3; ++a) {
        const double lo = double(aim.lo[a]), hi = double(aim.hi[a]);
        p[a] = lo + (hi - lo) * g.unit();
        if (g.pick(3) == 0) p[a] = g.pick(2) ? lo : hi;
        ext = std::max(ext, hi - lo);
      }
      if (g.pick(6) == 0) p = p * 1.01;
      const Ray<float> r = g.ray_at(p, ext > 0 ? ext : 1.0, nullptr);
      Ray<T> q{vec3<T>(r.o), vec3<T>(r.d), T(r.tmin), T(r.tmax)};
      if (g.pick(4) == 0) q.d[g.pick(3)] = g.pick(2) ? T(0) : -T(0);
      if (g.pick(5) == 0) q.tmin = -T(4 * g.unit());
      if (valid_ray(q)) return q;
    }
  }
};

template <class T, int N> void lanes_are_rcp_test(std::uint64_t seed) {
  NodeCases<T> nc(seed);
  int hits = 0, total = 0, per_form[3] = {0, 0, 0};
  for (int k = 0; k < 30000; ++k) {
    Box<T> b[N];
    for (Box<T>& x : b) x = nc.box();
    const bvh::Node<T, N> n = node_of<T, N>(b);
    const Ray<T> r = nc.ray(b[nc.g.pick(N)]);
    const bvh::NodeRay<T, N> q = bvh::node_ray<T, N>(r);
    bool tame = true;
    for (const Box<T>& x : b) tame = tame && box::rcp_tame_box(x);
    for (int f = 0; f < 3; ++f) {
      const auto form = box::RcpForm(f);
      if (form == box::RcpForm::narrow && !(q.r.tame && tame)) continue;
      if (form == box::RcpForm::folded && !q.r.fold) continue;
      ++per_form[f];
      const T tmax = nc.g.pick(2) ? r.tmax : T(4 * nc.g.unit());
      T e[N];
      const unsigned m = bvh::node_test(q, form, n, tmax, e);
      for (int i = 0; i < N; ++i) {
        box::RcpWide<T> e1 = 0, x1 = 0;
        const bool h = box::rcp_test(q.r, form, b[i], tmax, e1, x1);
        ++total;
        hits += h;
        INFO("form " << box::rcp_form_name(form) << " lane " << i);
        REQUIRE(bool(m >> i & 1) == h);
        if (h) REQUIRE(e[i] == T(e1));  // the same value (a zero's sign may differ: the max as a tree)
      }
    }
  }
  CHECK(hits > total / (5 * N / 2));
  CHECK(hits < total);
  CHECK(per_form[0] > 2000);  // the narrow form ran on many
  CHECK(per_form[1] > 10000);
  CHECK(per_form[2] == 30000);
}

}  // namespace

TEST_CASE("bvh::node_test: every lane is box::rcp_test (hit and entry), every form, float, 4 and 8 wide") {
  INFO("simd8 backend: " << simd8::backend_name());
  lanes_are_rcp_test<float, 4>(0xb0c5);
  lanes_are_rcp_test<float, 8>(0xb0c4);
}

TEST_CASE("bvh::node_test: every lane is box::rcp_test (hit and entry), every form, double, 4 and 8 wide") {
  INFO("simd8 backend: " << simd8::backend_name());
  lanes_are_rcp_test<double, 4>(0xb0c6);
  lanes_are_rcp_test<double, 8>(0xb0c3);
}

template <int N> int empty_slots_miss(std::uint64_t seed) {
  NodeCases<float> nc(seed);
  NodeCases<double> nd(seed + 1);
  int runs = 0;
  for (int k = 0; k < 10000; ++k) {
    bvh::Node<float, N> n{};
    bvh::Node<double, N> m{};
    for (int i = 0; i < N; ++i) { n.empty_slot(i); m.empty_slot(i); }
    const Ray<float> r = nc.ray(nc.box());
    const Ray<double> rd = nd.ray(nd.box());
    const auto q = bvh::node_ray<float, N>(r);
    const auto qd = bvh::node_ray<double, N>(rd);
    for (int f = 0; f < 3; ++f) {  // the narrow form too: its arithmetic is defined on any box
      float e[N];
      double ed[N];
      if (!(f == 1 && !q.r.fold)) CHECK(bvh::node_test(q, box::RcpForm(f), n, std::numeric_limits<float>::infinity(), e) == 0u);
      if (!(f == 1 && !qd.r.fold)) CHECK(bvh::node_test(qd, box::RcpForm(f), m, rd.tmax, ed) == 0u);
      ++runs;
    }
  }
  return runs;
}

TEST_CASE("bvh::Node: an empty slot (the inverted box) is missed by every form, whatever the ray") {
  CHECK(empty_slots_miss<4>(0xb0c9) == 30000);
  CHECK(empty_slots_miss<8>(0xb0cb) == 30000);
}

TEST_CASE("box::rcp_ray: the narrow form only for folded rays in range, the folded form only for tmin >= 0") {
  Ray<float> r{{0, 0, 0}, {1, 1e-30f, 0.5f}, 0, 1};
  CHECK_FALSE(box::rcp_ray(r).tame);  // a direction component below 2^-40
  r.d.y = 0.25f;
  CHECK(box::rcp_ray(r).tame);
  CHECK(box::rcp_form(box::rcp_ray(r), true) == box::RcpForm::narrow);
  CHECK(box::rcp_form(box::rcp_ray(r), false) == box::RcpForm::folded);  // boxes out of range
  r.o.x = 0x1p41f;
  CHECK_FALSE(box::rcp_ray(r).tame);  // an origin beyond 2^40
  r.o.x = 0;
  r.tmin = -1;
  CHECK_FALSE(box::rcp_ray(r).tame);
  CHECK(box::rcp_form(box::rcp_ray(r), true) == box::RcpForm::widening);
  CHECK(box::rcp_tame_box(Box<float>{{0, -1, 0x1p-60f}, {1, 0x1p40f, 2}}));
  CHECK_FALSE(box::rcp_tame_box(Box<float>{{0, -1, 0x1p-61f}, {1, 2, 2}}));
}

// rcp_ray_narrow and node_ray on a tame tree (the traversal's per-ray preparation; for float rays
// its SIMD twin) against rcp_ray: the same decision (a tame ray) and, when tame, the same narrow
// fields, on rays of raw bits, specials and ordinary values.
template <class T> int narrow_prep_matches(std::uint64_t seed) {
  Gen g(seed);
  int tame = 0;
  for (int i = 0; i < 20000; ++i) {
    Ray<T> r;
    T* f = &r.o.x;
    for (int k = 0; k < 8; ++k) {
      const int kind = g.pick(12);  // mostly ordinary values: most rays tame
      f[k] = kind == 0 ? T(g.bits_float()) : kind == 1 ? T(g.special()) : T(g.sym() * 8);
    }
    if (g.pick(4) == 0) r.tmin = 0;
    if (g.pick(4) == 0) r.tmax = std::numeric_limits<T>::infinity();
    if (g.pick(8) == 0) r.d[g.pick(3)] = T(0);
    const box::RcpRay<T> full = box::rcp_ray(r);
    box::RcpRay<T> q{};
    const bool ok = box::rcp_ray_narrow(r, q);
    REQUIRE(ok == full.tame);
    // The traversal's preparation on a tame tree (the SIMD twin for float rays).
    bvh::NodeRay<T, 8> nq{};
    bvh::node_ray(r, true, nq);
    REQUIRE(nq.r.tame == full.tame);
    if (!ok) {
      CHECK(nq.r.valid == full.valid);  // the full preparation
      CHECK(nq.r.fold == full.fold);
      continue;
    }
    ++tame;
    for (const box::RcpRay<T>* p : {&q, &nq.r}) {
      CHECK(p->valid == full.valid);
      CHECK(p->fold == full.fold);
      CHECK(p->any_par == full.any_par);
      CHECK(std::memcmp(&p->tmin, &full.tmin, sizeof(T)) == 0);
      for (int a = 0; a < 3; ++a) {
        CHECK(p->par[a] == full.par[a]);
        CHECK(p->neg[a] == full.neg[a]);
        CHECK(std::memcmp(&p->no[a], &full.no[a], sizeof(T)) == 0);
        CHECK(std::memcmp(&p->nin[a], &full.nin[a], sizeof(T)) == 0);
        CHECK(std::memcmp(&p->nif[a], &full.nif[a], sizeof(T)) == 0);
      }
    }
  }
  return tame;
}

TEST_CASE("box::rcp_ray_narrow and bvh::node_ray: tame exactly when rcp_ray says so, with its narrow fields") {
  CHECK(narrow_prep_matches<float>(0x7a3e) > 1000);
  CHECK(narrow_prep_matches<double>(0x7a3f) > 1000);
}

TEST_CASE("box::slab_robust_rcp rows: registered as conservative box methods, the three forms") {
  const auto list = box_methods();
  const struct { const char* name; BoxFn<float> f32; BoxFn<double> f64; } rows[] = {
      {"slab_robust_rcp", &box::slab_robust_rcp<float>, &box::slab_robust_rcp<double>},
      {"slab_robust_rcp_folded", &box::slab_robust_rcp_folded<float>, &box::slab_robust_rcp_folded<double>},
      {"slab_robust_rcp_narrow", &box::slab_robust_rcp_narrow<float>, &box::slab_robust_rcp_narrow<double>}};
  for (const auto& row : rows) {
    const BoxMethod* m = list.find(row.name);
    REQUIRE(m);
    CHECK(m->f32 == row.f32);
    CHECK(m->f64 == row.f64);
    CHECK((m->info.contract & kConservative) != 0);
    CHECK((m->info.contract & kNoNaN) != 0);
  }
  for (int f = 0; f < 3; ++f) CHECK(list.find(box::rcp_form_name(box::RcpForm(f))));
}

TEST_CASE("box::slab_robust_rcp rows: the node test's answer, t the conservative entry, t <= t_exit <= tmax") {
  NodeCases<float> nc(0xb0c7);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Box<float> b = nc.box();
    const Ray<float> r = nc.ray(b);
    const box::RcpRay<float> q = box::rcp_ray(r);
    const BoxHit<float> rows[3] = {box::slab_robust_rcp_narrow(r, b), box::slab_robust_rcp_folded(r, b),
                                   box::slab_robust_rcp(r, b)};
    // The form each row runs on this input (the narrow row falls back out of range, the folded
    // one for tmin < 0).
    const box::RcpForm forms[3] = {box::rcp_form(q, box::rcp_tame_box(b)), q.fold ? box::RcpForm::folded : box::RcpForm::widening,
                                   box::RcpForm::widening};
    for (int f = 0; f < 3; ++f) {
      double e = 0, x = 0;
      const bool h = box::rcp_test(q, forms[f], b, r.tmax, e, x);
      REQUIRE(rows[f].hit == h);
      if (!h) continue;
      ++hits;
      CHECK(rows[f].t >= r.tmin);
      CHECK(rows[f].t <= rows[f].t_exit);
      CHECK(rows[f].t_exit <= r.tmax);
      CHECK(std::isfinite(rows[f].t));
      CHECK(float(e) == rows[f].t);
    }
  }
  CHECK(hits > 10000);
}

// n spheres of radii 10^(e0 + span * unit) around centres in [-10, 10]^3, and their bounds (a
// relative margin of 1e-6) for bvh::build.
static void random_spheres(Gen& g, int n, double e0, double span, std::vector<Sphere<float>>& sph,
                    std::vector<bvh::PrimBounds>& bounds) {
  for (int i = 0; i < n; ++i) {
    const Sphere<float> s{g.vec(10), float(std::pow(10.0, e0 + span * g.unit()))};
    sph.push_back(s);
    bvh::PrimBounds b;
    const double m = double(s.r) * (1 + 1e-6);
    for (int a = 0; a < 3; ++a) { b.lo[a] = s.c[a] - m; b.hi[a] = s.c[a] + m; b.c[a] = s.c[a]; }
    bounds.push_back(b);
  }
}

// random_spheres and the tree over them.
template <int N> struct SphereTree {
  std::vector<Sphere<float>> sph;
  std::vector<bvh::PrimBounds> bounds;
  std::vector<std::uint32_t> order;
  bvh::Bvh<float, N> tree;
  SphereTree(Gen& g, int n, double e0, double span) {
    random_spheres(g, n, e0, span, sph, bounds);
    tree = bvh::build<float, N>(bounds, order);
  }
};
// A leaf call of a closest-hit walk: its primitives and the tmax it saw.
struct LeafCall {
  std::uint32_t first, count;
  float tmax;
};
// A closest-hit leaf over st's spheres (sphere::stable) that records its calls in `calls` and
// its closest t in `got`.
template <int N> auto recording_leaf(const SphereTree<N>& st, const Ray<float>& r, std::vector<LeafCall>& calls, float& got) {
  return [&st, r, &calls, &got](std::uint32_t first, std::uint32_t count, float& tm) {
    calls.push_back({first, count, tm});
    for (std::uint32_t i = first; i < first + count; ++i) {
      Ray<float> q = r;
      q.tmax = tm;
      const SphereHit<float> h = sphere::stable(q, st.sph[st.order[i]]);
      if (h.hit && h.t < got) { got = h.t; tm = h.t; }
    }
  };
}
bool same_calls(const std::vector<LeafCall>& x, const std::vector<LeafCall>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].first != y[i].first || x[i].count != y[i].count || float_bits(x[i].tmax) != float_bits(y[i].tmax)) return false;
  return true;
}

template <int N> void standalone_bvh(std::uint64_t seed) {
  // Spheres of very different sizes (nested and overlapping); a leaf test through the registry's
  // sphere::stable; rays from inside and outside, some with a zero component or a finite tmax.
  Gen g(seed);
  const SphereTree<N> st(g, 700, -3, 3.3);
  const std::vector<Sphere<float>>& sph = st.sph;
  const std::vector<std::uint32_t>& order = st.order;
  const bvh::Bvh<float, N>& t = st.tree;
  REQUIRE(order.size() == sph.size());
  CHECK(t.tame);
  CHECK(t.nodes.size() * 3 < t.binary_nodes);
  int disagree = 0, hits = 0, forms[3] = {0, 0, 0};
  for (int k = 0; k < 20000; ++k) {
    Ray<float> r{g.vec(k % 2 ? 10 : 40), {}, 0, INFINITY};
    r.d = g.vec(10) - r.o;
    if (g.pick(6) == 0) r.d[g.pick(3)] = 0;
    if (g.pick(4) == 0) r.tmax = float(g.unit());
    if (g.pick(8) == 0) r.tmin = -float(g.unit());
    if (!valid_ray(r)) continue;
    float best = INFINITY;
    std::uint32_t best_i = 0;
    for (std::uint32_t i = 0; i < sph.size(); ++i) {
      const SphereHit<float> h = sphere::stable(r, sph[i]);
      if (h.hit && h.t < best) { best = h.t; best_i = i; }
    }
    for (int nodes = 0; nodes < 2; ++nodes) {
      float tmax = r.tmax, got = INFINITY;
      std::uint32_t got_i = 0;
      auto leaf = [&](std::uint32_t first, std::uint32_t count, float& tm) {
        for (std::uint32_t i = first; i < first + count; ++i) {
          Ray<float> q = r;
          q.tmax = tm;
          const SphereHit<float> h = sphere::stable(q, sph[order[i]]);
          if (h.hit && h.t < got) { got = h.t; got_i = order[i]; tm = h.t; }
        }
      };
      auto any_leaf = [&](std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t i = first; i < first + count; ++i)
          if (sphere::stable(r, sph[order[i]]).hit) return true;
        return false;
      };
      bvh::Counters c;
      bool any;
      if (nodes == 0) {
        const bvh::RcpNodes<float, N> nt(r, t);
        ++forms[int(nt.form)];
        bvh::closest(t, nt, tmax, leaf, c);
        any = bvh::any(t, nt, r.tmax, any_leaf, c);
      } else {  // a registry routine at the nodes
        const bvh::BoxFnNodes<float, N> nt(&box::slab_robust<float>, r);
        bvh::closest(t, nt, tmax, leaf, c);
        any = bvh::any(t, nt, r.tmax, any_leaf, c);
      }
      if (got != best || (best < INFINITY && got_i != best_i && sphere::stable(r, sph[got_i]).t != best)) ++disagree;
      if (any != (best < INFINITY)) ++disagree;
      CHECK(c.nodes > 0);
    }
    hits += best < INFINITY;
  }
  CHECK(disagree == 0);
  CHECK(hits > 5000);
  CHECK(forms[0] > 5000);  // narrow
  CHECK(forms[2] > 1000);  // widening (tmin < 0)
}

TEST_CASE("bvh: built and walked on its own (4 and 8 wide), closest and any hit are brute force's") {
  standalone_bvh<4>(0xb0c8);
  standalone_bvh<8>(0xb0cc);
}

TEST_CASE("bvh::build: non-finite bounds are refused, no primitives give an empty tree") {
  std::vector<std::uint32_t> order;
  CHECK(bvh::build<float, 8>({}, order).empty());
  bvh::PrimBounds b{{0, 0, 0}, {1, std::numeric_limits<double>::infinity(), 1}, {0, 0, 0}};
  CHECK_THROWS_AS((bvh::build<float, 4>({b, b, b}, order)), std::invalid_argument);
}

template <int N> void closest2_as_closest(std::uint64_t seed) {
  // Two rays' interleaved walks against each ray's own walk: the same leaf calls in the same
  // order per ray (first, count and the tmax each saw), the same hits, the same counters. Pairs
  // include invalid rays (NaN direction: no walk) and rays of different node-test forms.
  Gen g(seed);
  const SphereTree<N> st(g, 500, -2, 2.5);
  const bvh::Bvh<float, N>& t = st.tree;
  auto ray = [&] {
    Ray<float> r{g.vec(g.pick(2) ? 10 : 40), {}, 0, INFINITY};
    r.d = g.vec(10) - r.o;
    if (g.pick(8) == 0) r.tmin = -float(g.unit());   // the widening form
    if (g.pick(10) == 0) r.d.y = std::nanf("");       // invalid: no walk
    return r;
  };
  int pairs = 0, both_hit = 0, invalid = 0;
  for (int k = 0; k < 3000; ++k) {
    const Ray<float> r0 = ray(), r1 = ray();
    std::vector<LeafCall> a0, a1, b0, b1;
    float g0 = INFINITY, g1 = INFINITY, h0 = INFINITY, h1 = INFINITY;
    float t0 = r0.tmax, t1 = r1.tmax, u0 = r0.tmax, u1 = r1.tmax;
    const bvh::RcpNodes<float, N> n0(r0, t), n1(r1, t);
    bvh::Counters c0, c1, c2;
    bvh::closest(t, n0, t0, recording_leaf(st, r0, a0, g0), c0);
    bvh::closest(t, n1, t1, recording_leaf(st, r1, a1, g1), c0);
    bvh::closest2(t, n0, u0, recording_leaf(st, r0, b0, h0), c1, n1, u1, recording_leaf(st, r1, b1, h1), c2);
    CHECK(same_calls(a0, b0));
    CHECK(same_calls(a1, b1));
    CHECK(float_bits(g0) == float_bits(h0));
    CHECK(float_bits(g1) == float_bits(h1));
    CHECK(float_bits(t0) == float_bits(u0));
    CHECK(float_bits(t1) == float_bits(u1));
    CHECK(c0.nodes == c1.nodes + c2.nodes);
    CHECK(c0.boxes == c1.boxes + c2.boxes);
    ++pairs;
    both_hit += g0 < INFINITY && g1 < INFINITY;
    invalid += !n0.valid() || !n1.valid();
  }
  CHECK(pairs == 3000);
  CHECK(both_hit > 100);
  CHECK(invalid > 100);
}

TEST_CASE("bvh::closest2: two interleaved walks are each ray's own closest() walk (4 and 8 wide)") {
  closest2_as_closest<4>(11);
  closest2_as_closest<8>(12);
}

TEST_CASE("bvh::build: node boxes are rounded outward from the double bounds, never inward") {
  // Bounds whose nearest floats lie inside them: 1 + 0.75 * 2^-23 rounds to nearest up to
  // 1 + 2^-23, 1 - 0.75 * 2^-24 down to 1 - 2^-24. The boxes must hold the bounds (a ray through
  // the sliver between would otherwise miss a primitive that lies there).
  const double lo = 1 + 0.75 * 0x1p-23, hi = 1 - 0.75 * 0x1p-24;
  std::vector<bvh::PrimBounds> bounds;
  for (int i = 0; i < 40; ++i) {
    bvh::PrimBounds b;
    const double s = i;  // a row of boxes along z, each [lo, 2] x [0, hi] x [s, s + hi]
    b.lo[0] = lo; b.hi[0] = 2;
    b.lo[1] = -hi; b.hi[1] = hi;
    b.lo[2] = s + lo - 1; b.hi[2] = s + 1 + hi;
    for (int a = 0; a < 3; ++a) b.c[a] = 0.5 * (b.lo[a] + b.hi[a]);
    bounds.push_back(b);
  }
  std::vector<std::uint32_t> order;
  const bvh::Bvh<float, 4> t = bvh::build<float, 4>(bounds, order);
  int leaves = 0;
  for (const auto& n : t.nodes)
    for (int i = 0; i < 4; ++i) {
      if (n.child[i] == bvh::Node<float, 4>::kEmpty || !n.count[i]) continue;
      for (std::uint32_t k = n.child[i]; k < n.child[i] + n.count[i]; ++k) {
        const bvh::PrimBounds& b = bounds[order[k]];
        for (int a = 0; a < 3; ++a) {
          CHECK(double(n.lo[a][i]) <= b.lo[a]);
          CHECK(double(n.hi[a][i]) >= b.hi[a]);
        }
      }
      ++leaves;
    }
  CHECK(leaves > 1);
  CHECK(float(lo) > lo);  // the cases are the ones nearest rounding gets wrong
  CHECK(float(hi) < hi);
}

template <int N> void relative_lanes(std::uint64_t seed) {
  // node_test_relative on a node minus the ray's origin against node_test's narrow form on the
  // node: the same bits and entries, lane by lane (empty slots, parallel axes, origins on a plane).
  NodeCases<float> nc(seed);
  int runs = 0, par = 0, on_plane = 0, hits = 0;
  for (int k = 0; k < 20000; ++k) {
    Box<float> b[N];
    for (Box<float>& x : b) x = nc.box();
    bvh::Node<float, N> n = node_of<float, N>(b);
    if (nc.g.pick(4) == 0) n.empty_slot(nc.g.pick(N));
    Ray<float> r = nc.ray(b[nc.g.pick(N)]);
    r.tmin = std::max(r.tmin, 0.0f);
    if (nc.g.pick(6) == 0) {  // the origin on a slot's plane: plane - o is an exact zero
      const int a = nc.g.pick(3), i = nc.g.pick(N);
      if (n.child[i] != bvh::Node<float, N>::kEmpty) r.o[a] = nc.g.pick(2) ? n.lo[a][i] : n.hi[a][i];
    }
    bool tame = true;
    for (int i = 0; i < N; ++i) tame = tame && box::rcp_tame_box(n.box(i));
    bvh::NodeRay<float, N> q{};
    if (!tame || !bvh::detail::rcp_ray_narrow(r, q.r)) continue;
    bvh::set_plane_offsets(q);
    bvh::Bvh<float, N> t;
    t.nodes = {n};
    t.tame = true;
    const bvh::RelativeTree<float, N> rt = bvh::relative_tree(t, r.o);
    const bvh::RelNodes<float, N> rn(r, rt);
    REQUIRE(rn.usable());
    const float tmax = nc.g.pick(2) ? r.tmax : float(4 * nc.g.unit());
    float e0[N], e1[N];
    const unsigned m0 = bvh::node_test(q, box::RcpForm::narrow, n, tmax, e0);
    std::uint64_t boxes = 0;
    const unsigned m1 = rn.children(rt.tree.nodes[0], tmax, e1, boxes);
    REQUIRE(m0 == m1);
    for (int i = 0; i < N; ++i) REQUIRE(float_bits(e0[i]) == float_bits(e1[i]));
    ++runs;
    par += q.r.any_par;
    hits += m0 != 0;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < N; ++i) on_plane += rt.tree.nodes[0].lo[a][i] == 0.0f || rt.tree.nodes[0].hi[a][i] == 0.0f;
  }
  CHECK(runs > 2000);
  CHECK(par > 200);
  CHECK(on_plane > 100);
  CHECK(hits > runs / 4);
}

template <int N> void relative_walks(std::uint64_t seed) {
  // Rays from one origin walk the relative tree with RelNodes exactly as the tree with RcpNodes:
  // the same leaf calls (first, count, the tmax each saw), hits and counters. A ray from another
  // point, or one that cannot take the narrow form, is not usable on it.
  Gen g(seed);
  const SphereTree<N> st(g, 600, -2, 2.5);
  const bvh::Bvh<float, N>& t = st.tree;
  REQUIRE(t.tame);
  auto walk = [&](const auto& tree, const auto& nodes, const Ray<float>& r, std::vector<LeafCall>& calls, bvh::Counters& c) {
    float tmax = r.tmax, got = INFINITY;
    bvh::closest(tree, nodes, tmax, recording_leaf(st, r, calls, got), c);
    return got;
  };
  int rays = 0, hits = 0;
  for (int o = 0; o < 6; ++o) {
    // Origins outside, inside the tree, and on a node plane of the root.
    vec3<float> eye = g.vec(o < 3 ? 40 : 8);
    if (o == 5) eye.x = t.nodes[0].lo[0][0];
    const bvh::RelativeTree<float, N> rt = bvh::relative_tree(t, eye);
    for (int k = 0; k < 1500; ++k) {
      Ray<float> r{eye, g.vec(10) - eye, 0, INFINITY};
      if (g.pick(6) == 0) r.d[g.pick(3)] = 0;
      if (g.pick(5) == 0) r.tmax = float(g.unit() * 20);
      const bvh::RelNodes<float, N> rn(r, rt);
      const bvh::RcpNodes<float, N> nt(r, t);
      REQUIRE(rn.usable() == (nt.valid() && nt.form == box::RcpForm::narrow));
      if (!rn.usable()) continue;
      std::vector<LeafCall> a, b;
      bvh::Counters ca, cb;
      const float ga = walk(t, nt, r, a, ca), gb = walk(rt.tree, rn, r, b, cb);
      CHECK(same_calls(a, b));
      CHECK(float_bits(ga) == float_bits(gb));
      CHECK(ca.nodes == cb.nodes);
      CHECK(ca.boxes == cb.boxes);
      ++rays;
      hits += ga < INFINITY;
      // One ULP away from the eye, or a negative tmin (the widening form): not for the relative tree.
      Ray<float> off = r;
      off.o.y = next_up(off.o.y);
      CHECK_FALSE(bvh::RelNodes<float, N>(off, rt).usable());
      off = r;
      off.tmin = -1;
      CHECK_FALSE(bvh::RelNodes<float, N>(off, rt).usable());
    }
  }
  CHECK(rays > 8000);
  CHECK(hits > 2000);
}

TEST_CASE("bvh::relative_tree: node tests and walks of rays from its origin are the tree's own (4 and 8 wide)") {
  INFO("simd8 backend: " << simd8::backend_name());
  relative_lanes<4>(0xe7e1);
  relative_lanes<8>(0xe7e2);
  relative_walks<4>(0xe7e3);
  relative_walks<8>(0xe7e4);
}
