// The tracer's traversal (render/src/geometry.hpp over the library's BVH, isect/bvh.hpp): the
// collapsed tree's structure, closest / any hit against brute force over every primitive in f32
// (each form of the rcp node test, a registry routine at the nodes, batched and scalar leaves) and
// f64, the batched leaves' answers against the scalar ones, and the node-test statistics. The node
// kernels themselves: tests/intersect/bvh_node.cpp and tests/oracle/box_rcp.cpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "../../render/src/geometry.hpp"
#include "../../render/src/surface.hpp"
#include "intersect/test_rng.hpp"
#include "isect/registry.hpp"

using namespace isect;
using namespace isect::render::detail;
using isect::test::SplitMix;

namespace {

template <class T> struct TestScene {
  Geometry<T> g;
  std::vector<bvh::PrimBounds> bp;
  void add(std::uint8_t kind, std::uint32_t index, const double* lo, const double* hi) {
    g.prims.push_back({kind, index, std::uint32_t(g.moving.size())});
    g.moving.push_back(false);
    g.velocity.push_back(vec3<T>(0));
    bvh::PrimBounds b;
    for (int a = 0; a < 3; ++a) { b.lo[a] = lo[a]; b.hi[a] = hi[a]; b.c[a] = 0.5 * (lo[a] + hi[a]); }
    bp.push_back(b);
  }
  // The bounds the tracer gives (trace.cpp): a sphere's box with a 1e-6 relative margin.
  void sphere(vec3<T> c, T r) {
    g.spheres.push_back({c, r});
    const double m = double(r) * (1 + 1e-6);
    const double lo[3] = {c.x - m, c.y - m, c.z - m}, hi[3] = {c.x + m, c.y + m, c.z + m};
    add(kSphere, std::uint32_t(g.spheres.size() - 1), lo, hi);
  }
  void triangle(vec3<T> a, vec3<T> b, vec3<T> c) {
    g.triangles.push_back({a, b, c});
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min({double(a[k]), double(b[k]), double(c[k])});
      hi[k] = std::max({double(a[k]), double(b[k]), double(c[k])});
    }
    add(kTriangle, std::uint32_t(g.triangles.size() - 1), lo, hi);
  }
  // The registry's methods (watertight, stable; slab_robust for box primitives), the node test and
  // the leaf path; batched leaves take the batched twins of watertight and stable (float only).
  void methods(NodeTest nodes, bool batched = false) {
    auto pick = [&](auto list, const char* name) {
      const auto* m = list.find(name);
      REQUIRE(m);
      if constexpr (sizeof(T) == 4) return m->f32; else return m->f64;
    };
    g.m.sphere = pick(sphere_methods(), "stable");
    g.m.triangle = pick(triangle_methods(), "watertight");
    g.m.box = pick(box_methods(), "slab_robust");
    g.node_test = nodes;
    g.batched = batched && sizeof(T) == 4;
    g.tri_kernel = g.batched ? TriangleKernel::watertight : TriangleKernel::none;
    g.sph_kernel = g.batched;
  }
};

// Random spheres of very different sizes (some nested and overlapping), random triangles, a large
// ground quad and axis-aligned triangles (flat boxes) in about [-10, 10]^3.
template <class T> TestScene<T> random_scene(std::uint64_t seed, int nsph, int ntri) {
  TestScene<T> s;
  SplitMix rng{seed};
  for (int i = 0; i < nsph; ++i) {
    const double size = std::pow(10.0, rng.uniform(-3, 0.3));
    s.sphere(vec3<T>(T(rng.f(-10, 10)), T(rng.f(-10, 10)), T(rng.f(-10, 10))), T(float(size)));
  }
  for (int i = 0; i < ntri; ++i) {
    const vec3<T> p(T(rng.f(-10, 10)), T(rng.f(-10, 10)), T(rng.f(-10, 10)));
    auto q = [&] { return p + vec3<T>(T(rng.f(-1, 1)), T(rng.f(-1, 1)), T(rng.f(-1, 1))); };
    if (i % 4 == 0) {  // in the plane z = p.z: a flat box
      const vec3<T> a = q(), b = q();
      s.triangle(p, vec3<T>(a.x, a.y, p.z), vec3<T>(b.x, b.y, p.z));
    } else {
      s.triangle(p, q(), q());
    }
  }
  const T g = T(-10.5), e = T(12);
  s.triangle({-e, -e, g}, {e, -e, g}, {e, e, g});
  s.triangle({-e, -e, g}, {e, e, g}, {-e, e, g});
  return s;
}

template <class T> Ray<T> random_ray(SplitMix& rng) {
  Ray<T> r;
  const bool inside = rng.coin();
  const double ext = inside ? 10 : 40;
  r.o = vec3<T>(T(rng.f(-ext, ext)), T(rng.f(-ext, ext)), T(rng.f(-ext, ext)));
  // Aim at a point of the scene, so most rays meet something.
  const vec3<T> at(T(rng.f(-10, 10)), T(rng.f(-10, 10)), T(rng.f(-10, 10)));
  r.d = at - r.o;
  switch (rng.below(8)) {
    case 0: r.d[rng.below(3)] = T(0); break;  // one parallel axis (either zero: -0 as well)
    case 1: r.d[rng.below(3)] = -T(0); break;
    case 2: {  // axis-aligned
      const int a = rng.below(3);
      r.d = vec3<T>(T(0));
      r.d[a] = rng.coin() ? T(1) : T(-1);
      break;
    }
    case 3: r.d[rng.below(3)] = T(1e-30f); break;  // a tiny component: huge reciprocal
    default: break;
  }
  if (r.d == vec3<T>(T(0))) r.d.x = T(1);
  // tmin 0, positive, or (an eighth) negative: the rcp node test's folded and widening forms.
  const int tm = int(rng.below(8));
  r.tmin = tm < 4 ? T(0) : tm < 7 ? T(rng.f(0, 0.5)) : T(-rng.f(0, 20));
  r.tmax = rng.below(3) ? std::numeric_limits<T>::infinity() : T(rng.f(0.2, 1.5));
  return r;
}

struct Brute {
  int misses_both = 0, hits_both = 0, ties = 0, disagree = 0, any_disagree = 0;
};

// The BVH's closest hit is the brute-force closest hit (same t bit for bit; the same primitive
// unless another one reports the same t), and its any-hit answer is brute force's.
template <class T> void compare_with_brute_force(const TestScene<T>& s, const Ray<T>& r, Brute& b, Counters& c) {
  const PrimHit<T> h = s.g.closest(r, T(0), c);
  PrimHit<T> best;
  bool tie = false;
  for (std::uint32_t i = 0; i < s.g.prims.size(); ++i) {
    const PrimHit<T> p = s.g.test(i, r, T(0), c);
    if (!p.hit) continue;
    if (!best.hit || p.t < best.t) { best = p; tie = false; }
    else if (p.t == best.t) tie = true;
  }
  const bool any = s.g.occluded(r, T(0), c);
  if (any != best.hit) ++b.any_disagree;
  if (h.hit != best.hit || (h.hit && h.t != best.t)) {
    ++b.disagree;
    UNSCOPED_INFO("ray o=(" << r.o.x << "," << r.o.y << "," << r.o.z << ") d=(" << r.d.x << "," << r.d.y << ","
                            << r.d.z << ") tmin=" << r.tmin << " tmax=" << r.tmax << ": bvh " << h.hit << " t=" << h.t
                            << " brute " << best.hit << " t=" << best.t);
    return;
  }
  if (!h.hit) { ++b.misses_both; return; }
  ++b.hits_both;
  if (tie) ++b.ties;
  else if (h.prim != best.prim) ++b.disagree;
}

template <class T> void brute_force_suite(NodeTest nodes, bool batched) {
  TestScene<T> s = random_scene<T>(7 + int(nodes) + sizeof(T), 600, 300);
  s.methods(nodes, batched);
  s.g.build(s.bp);
  CHECK(s.g.bvh.tame);
  if (batched) CHECK(!s.g.leaves.empty());
  SplitMix rng{99};
  Brute b;
  const int n = 20000;
  Counters c;
  for (int i = 0; i < n; ++i) compare_with_brute_force(s, random_ray<T>(rng), b, c);
  CHECK(b.disagree == 0);
  CHECK(b.any_disagree == 0);
  // Not vacuous: most rays hit, some miss.
  CHECK(b.hits_both > n / 2);
  CHECK(b.misses_both > n / 50);
  if (nodes == NodeTest::rcp) {  // the rays took every form (tmin < 0: widening; tiny components:
    // folded, in float; double's narrow range holds them)
    for (int f = 0; f < 3; ++f) CHECK((c.rcp_form[f] > 100 || (f == 1 && sizeof(T) == 8)));
  } else if (nodes == NodeTest::rcp_folded) {
    CHECK(c.rcp_form[0] == 0);
    CHECK(c.rcp_form[1] > 0);
  } else if (nodes == NodeTest::rcp_widening) {
    CHECK(c.rcp_form[0] + c.rcp_form[1] == 0);
  }
}

}  // namespace

TEST_CASE("collapse: every primitive in exactly one leaf, child boxes contain their primitives") {
  auto check = [](auto tag) {
    using T = decltype(tag);
    TestScene<T> s = random_scene<T>(3, 500, 200);
    s.methods(NodeTest::rcp);
    const auto bp = s.bp;  // build order: prims are permuted, the BuildPrims are not
    s.g.build(s.bp);
    const auto& n4 = s.g.bvh.nodes;
    REQUIRE(!n4.empty());
    std::vector<int> seen(s.g.prims.size(), 0);
    std::size_t inner_children = 0;
    // Map each permuted prim back to its BuildPrim by its (kind, index).
    std::vector<std::uint32_t> order(s.g.prims.size());
    for (std::uint32_t i = 0; i < s.g.prims.size(); ++i)
      order[i] = s.g.prims[i].kind == kSphere ? s.g.prims[i].index
                                              : std::uint32_t(s.g.spheres.size()) + s.g.prims[i].index;
    using Node = typename Geometry<T>::Node;
    constexpr int W = Geometry<T>::kWidth;
    auto contains = [&](const Node& n, int slot, const bvh::PrimBounds& p) {
      for (int a = 0; a < 3; ++a)
        if (!(double(n.lo[a][slot]) <= p.lo[a] && p.hi[a] <= double(n.hi[a][slot]))) return false;
      return true;
    };
    int bad = 0, unsorted = 0;
    auto walk = [&](auto& self, std::uint32_t ni, int depth) -> void {
      REQUIRE(depth < 64);
      const Node& n = n4[ni];
      int kids = 0;
      for (int i = 0; i < W; ++i) {
        if (n.child[i] == Node::kEmpty) continue;
        ++kids;
        if (n.count[i]) {
          for (std::uint32_t p = n.child[i]; p < n.child[i] + n.count[i]; ++p) {
            ++seen[p];
            if (!contains(n, i, bp[order[p]])) ++bad;
            // Triangles before spheres in a leaf (the batched packs' order, shared by both paths).
            if (p > n.child[i] && s.g.prims[p].kind == kTriangle && s.g.prims[p - 1].kind == kSphere) ++unsorted;
          }
        } else {
          ++inner_children;
          const Node& c = n4[n.child[i]];
          for (int j = 0; j < W; ++j) {  // the child's boxes lie in this slot's box
            if (c.child[j] == Node::kEmpty) continue;
            for (int a = 0; a < 3; ++a)
              if (!(n.lo[a][i] <= c.lo[a][j] && c.hi[a][j] <= n.hi[a][i])) ++bad;
          }
          self(self, n.child[i], depth + 1);
        }
      }
      CHECK(kids >= 2);
    };
    walk(walk, 0, 0);
    CHECK(bad == 0);
    CHECK(unsorted == 0);
    CHECK(inner_children + 1 == n4.size());  // every node but the root is one slot's child
    for (int v : seen) REQUIRE(v == 1);
    // Wider: fewer than a third as many nodes as the binary tree (inner nodes and leaves).
    CHECK(n4.size() * 3 < s.g.bvh.binary_nodes);
  };
  check(float{});
  check(double{});
}

TEST_CASE("Geometry::closest: brute force's closest hit, f32, rcp nodes (form per ray), batched leaves") {
  brute_force_suite<float>(NodeTest::rcp, true);
}

TEST_CASE("Geometry::closest: brute force's closest hit, f32, rcp nodes (form per ray), scalar leaves") {
  brute_force_suite<float>(NodeTest::rcp, false);
}

TEST_CASE("Geometry::closest: brute force's closest hit, f32, rcp folded and widening forms at the nodes") {
  brute_force_suite<float>(NodeTest::rcp_folded, true);
  brute_force_suite<float>(NodeTest::rcp_widening, true);
}

TEST_CASE("Geometry::closest: brute force's closest hit, f32, registry slab_robust at the nodes") {
  brute_force_suite<float>(NodeTest::registry, true);
}

TEST_CASE("Geometry::closest: brute force's closest hit, f64, rcp nodes and registry nodes") {
  brute_force_suite<double>(NodeTest::rcp, false);
  brute_force_suite<double>(NodeTest::registry, false);
}

TEST_CASE("Geometry: batched leaves give the scalar leaves' closest hit bit for bit (t, u, v, primitive)") {
  // One scene, two leaf paths; rays of every kind, including ones that skip their own primitive
  // (a secondary ray's skip-self rule) and ones whose tmax ends inside a leaf.
  TestScene<float> a = random_scene<float>(21, 400, 400), b = random_scene<float>(21, 400, 400);
  a.methods(NodeTest::rcp, true);
  b.methods(NodeTest::rcp, false);
  a.g.build(a.bp);
  b.g.build(b.bp);
  REQUIRE(a.g.prims.size() == b.g.prims.size());
  SplitMix rng{5};
  int hits = 0, differ = 0, skips = 0;
  Counters ca, cb, oa, ob;  // closest (the same primitives tested) and any hit (a pack tests all 8 lanes)
  for (int i = 0; i < 20000; ++i) {
    const Ray<float> r = random_ray<float>(rng);
    Skip<float> skip;
    if (rng.below(4) == 0) {  // skip a primitive (all of it, or below a tmin)
      skip.prim = std::uint32_t(rng.below(int(a.g.prims.size())));
      skip.rule = rng.coin() ? SelfSkip<float>{true, 0.f} : SelfSkip<float>{false, float(rng.f(0, 2))};
      ++skips;
    }
    const PrimHit<float> ha = a.g.closest(r, 0.f, ca, skip), hb = b.g.closest(r, 0.f, cb, skip);
    if (ha.hit != hb.hit || float_bits(ha.t) != float_bits(hb.t) || float_bits(ha.u) != float_bits(hb.u) ||
        float_bits(ha.v) != float_bits(hb.v) || ha.prim != hb.prim)
      ++differ;
    if (a.g.occluded(r, 0.f, oa, skip) != b.g.occluded(r, 0.f, ob, skip)) ++differ;
    hits += ha.hit;
  }
  CHECK(differ == 0);
  CHECK(hits > 8000);
  CHECK(skips > 4000);
  CHECK(ca.tests[kTriangle] == cb.tests[kTriangle]);  // the same primitives tested
  CHECK(ca.tests[kSphere] == cb.tests[kSphere]);
  CHECK(ca.nodes == cb.nodes);
}

// A scene's spheres and triangles (the other kinds left out) as a TestScene.
void add_objects(TestScene<float>& s, const render::Scene& sc) {
  for (const render::Object& o : sc.objects) {
    if (o.kind == render::ShapeKind::sphere) {
      s.sphere(vec3<float>(float(o.center.x), float(o.center.y), float(o.center.z)), float(o.radius));
    } else if (o.kind == render::ShapeKind::mesh) {
      for (std::size_t i = 0; i + 2 < o.triangles.size(); i += 3) {
        auto v = [&](std::size_t j) {
          return vec3<float>(float(o.triangles[j].x), float(o.triangles[j].y), float(o.triangles[j].z));
        };
        s.triangle(v(i), v(i + 1), v(i + 2));
      }
    }
  }
}

TEST_CASE("Geometry::closest: SPD balls eye rays find brute force's closest hit (narrow form, batched leaves)") {
  const render::Scene sc = render::builtin_scene("balls", 3);
  TestScene<float> s;
  add_objects(s, sc);
  REQUIRE(s.g.spheres.size() == 820);
  s.methods(NodeTest::rcp, true);
  s.g.build(s.bp);
  CHECK(s.g.bvh.tame);
  const render::CameraModel cam(sc.camera, 48, 48);
  Brute b;
  Counters c;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      render::dvec3 o, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, o, d);
      const Ray<float> r{{float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)}, 0.f,
                         std::numeric_limits<float>::infinity()};
      compare_with_brute_force(s, r, b, c);
    }
  CHECK(b.disagree == 0);
  CHECK(b.any_disagree == 0);
  CHECK(b.hits_both > 48 * 48 * 9 / 10);  // balls: eye rays hit a ball or the ground
  CHECK(c.rcp_form[0] == 2 * 48 * 48);   // eye rays (closest and any) take the narrow form
}

TEST_CASE("bvh::order: the hit children by entry, ties to the lower slot (SIMD and scalar forms)") {
  TestScene<float> s = random_scene<float>(2, 20, 10);
  s.methods(NodeTest::rcp);
  s.g.build(s.bp);
  const bvh::RcpNodes<float, 8> rcp(Ray<float>{{0, 0, 0}, {1, 1, 1}, 0, 1}, s.g.bvh);
  const bvh::BoxFnNodes<float, 8> fn(s.g.m.box, Ray<float>{{0, 0, 0}, {1, 1, 1}, 0, 1});
  SplitMix rng{11};
  const float pool[] = {-0.0f, 0.0f, 1.0f, 1.0f, 2.5f, -3.0f, std::numeric_limits<float>::infinity(), 7.0f};
  for (int rep = 0; rep < 20000; ++rep) {
    float e[8];
    for (float& x : e) x = rng.coin() ? pool[rng.below(8)] : float(rng.f(-2, 2));
    const unsigned msk = unsigned(rng.below(256));
    std::vector<int> want;
    for (int i = 0; i < 8; ++i)
      if (msk >> i & 1u) want.push_back(i);
    std::stable_sort(want.begin(), want.end(), [&](int a, int b) { return e[a] < e[b]; });
    int a[8], b[8];
    REQUIRE(bvh::order(rcp, e, msk, a) == int(want.size()));
    REQUIRE(bvh::order(fn, e, msk, b) == int(want.size()));
    for (std::size_t r = 0; r < want.size(); ++r) {
      CHECK(a[r] == want[r]);
      CHECK(b[r] == want[r]);
    }
  }
}

TEST_CASE("normal_colours8: normal_colour's bits, lane by lane (spheres, triangles, misses, short groups)") {
  TestScene<float> s = random_scene<float>(3, 400, 200);
  s.methods(NodeTest::rcp, true);
  s.g.build(s.bp);
  SplitMix rng{5};
  Counters c;
  int compared = 0, spheres = 0;
  for (int group = 0; group < 3000; ++group) {
    const int n = 1 + int(rng.below(8));
    Ray<float> rays[8];
    PrimHit<float> hits[8];
    for (int k = 0; k < n; ++k) {
      rays[k] = random_ray<float>(rng);
      hits[k] = s.g.closest(rays[k], 0.f, c);
    }
    render::dvec3 out[8];
    normal_colours8(s.g, rays, hits, n, 0.f, out);
    for (int k = 0; k < n; ++k) {
      if (!hits[k].hit) continue;
      const render::dvec3 want = normal_colour(s.g, rays[k], hits[k], glm::normalize(D(rays[k].d)), 0.f);
      CHECK(std::memcmp(&want, &out[k], sizeof want) == 0);
      ++compared;
      spheres += s.g.prims[hits[k].prim].kind == kSphere;
    }
  }
  CHECK(compared > 5000);  // not vacuous: both kinds, many lanes
  CHECK(spheres > 1000);
  CHECK(compared - spheres > 1000);
}

TEST_CASE("render: primary-only rows (camera_row, normal_colours8) give the per-pixel path's image, bit for bit") {
  // --aa none traces rows of pixel centres in passes; --aa regular with one sample takes the same
  // pixel centres one pixel at a time (CameraModel::ray, normal_colour).
  int rows = 0;
  for (const std::string& name : render::builtin_names()) {
    const render::Scene sc = render::builtin_scene(name, name == "balls" ? 2 : name == "mount" ? 5 : -1);
    render::RenderOptions o;
    o.width = 71;  // not a multiple of 8 or of 4, not square; odd: a tile row ends on an unpaired ray
    o.height = 33;
    o.threads = 2;
    o.primary_only = true;
    o.aa = render::PixelSampling::none;
    const render::RenderResult a = render::render(sc, o);
    o.aa = render::PixelSampling::regular;
    o.spp = 1;
    const render::RenderResult b = render::render(sc, o);
    INFO(name);
    CHECK(a.rgb == b.rgb);
    CHECK(a.stats.primary_hits == b.stats.primary_hits);
    rows += a.stats.primary_hits > 0;
  }
  CHECK(rows >= 8);
}

TEST_CASE("Geometry::closest: NaN and Inf rays are a miss, never a crash") {
  for (int batched = 0; batched < 2; ++batched) {
    TestScene<float> s = random_scene<float>(1, 50, 20);
    s.methods(NodeTest::rcp, batched != 0);
    s.g.build(s.bp);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const Ray<float> bad[] = {{{nan, 0, 0}, {1, 0, 0}, 0, inf}, {{0, 0, 0}, {nan, 1, 0}, 0, inf},
                              {{inf, 0, 0}, {-1, 0, 0}, 0, inf}, {{0, 0, 0}, {0, 0, inf}, 0, inf},
                              {{0, 0, 0}, {0, 0, 0}, 0, inf},    {{0, 0, 0}, {1, 1, 1}, nan, inf},
                              {{0, 0, 0}, {1, 1, 1}, 0, nan},    {{0, 0, 0}, {1, 1, 1}, 2, 1}};
    for (const Ray<float>& r : bad) {
      Counters c;
      CHECK_FALSE(s.g.closest(r, 0.f, c).hit);
      CHECK_FALSE(s.g.occluded(r, 0.f, c));
    }
  }
}

TEST_CASE("render: node_test_rays counts the rays per form of the rcp node test") {
  const render::Scene sc = render::builtin_scene("balls", 1);
  render::RenderOptions o;
  o.width = 40;
  o.height = 30;
  o.threads = 2;
  o.primary_only = true;
  const render::RenderResult a = render::render(sc, o);
  // Eye rays (tmin 0, in range) all take the narrow form.
  CHECK(a.stats.node_test_rays == std::map<std::string, std::uint64_t>{{"slab_robust_rcp_narrow", 40 * 30}});
  CHECK(a.methods.find("leaves=batched(triangle,sphere)") != std::string::npos);
  o.box = "slab_robust";  // the registry's routine at the nodes: no rcp form
  CHECK(render::render(sc, o).stats.node_test_rays.empty());
  o.box = "slab_robust_rcp_folded";
  CHECK(render::render(sc, o).stats.node_test_rays == std::map<std::string, std::uint64_t>{{"slab_robust_rcp_folded", 40 * 30}});
  o.box = "";
  o.f64 = true;  // double: the narrow form in double lanes
  CHECK(render::render(sc, o).stats.node_test_rays == std::map<std::string, std::uint64_t>{{"slab_robust_rcp_narrow", 40 * 30}});
  o.f64 = false;
  o.primary_only = false;  // shadow and reflection rays too
  const render::RenderResult b = render::render(sc, o);
  std::uint64_t sum = 0;
  for (const auto& [k, v] : b.stats.node_test_rays) sum += v;
  CHECK(b.stats.node_test_rays.count("slab_robust_rcp_narrow") == 1);
  CHECK(sum == b.stats.total_rays());
  o.scalar_leaves = true;
  CHECK(render::render(sc, o).methods.find("leaves=scalar") != std::string::npos);
}

TEST_CASE("render: every built-in scene gives the same image, bit for bit, with batched and scalar leaves") {
  // Each scene at 40x40 with its own effects (lights, reflection, refraction, depth of field,
  // motion, area lights), 2 threads; the batched leaves must run (f32) and change nothing.
  int batched_runs = 0;
  for (const std::string& name : render::builtin_names()) {
    const render::Scene sc = render::builtin_scene(name, name == "balls" ? 2 : name == "mount" ? 5 : -1);
    render::RenderOptions o;
    o.width = o.height = 40;
    o.threads = 2;
    const render::RenderResult a = render::render(sc, o);
    o.scalar_leaves = true;
    const render::RenderResult b = render::render(sc, o);
    INFO(name << ": " << a.methods);
    CHECK(b.methods.find("leaves=scalar") != std::string::npos);
    batched_runs += a.methods.find("leaves=batched") != std::string::npos;
    CHECK(a.rgb == b.rgb);
    CHECK(a.stats.total_rays() == b.stats.total_rays());
    CHECK(a.stats.primary_hits == b.stats.primary_hits);
  }
  CHECK(batched_runs >= 8);  // every scene with triangles, spheres or patches
  // The terrain as its 2n^2 triangles (`--heightfield triangles`, the bench's mount rows).
  render::Scene tri = render::builtin_scene("mount", 5);
  render::tessellate_heightfields(tri);
  render::RenderOptions o;
  o.width = o.height = 40;
  o.threads = 2;
  o.triangle = "watertight";
  const render::RenderResult a = render::render(tri, o);
  o.scalar_leaves = true;
  const render::RenderResult b = render::render(tri, o);
  CHECK(a.methods.find("leaves=batched(triangle") != std::string::npos);
  CHECK(a.stats.tests.at("triangle/watertight") > 0);
  CHECK(a.rgb == b.rgb);
}

TEST_CASE("Geometry: rays from the eye walk its relative tree and packs with the tree's hits and counters") {
  // SPD balls (spheres and the ground's triangles), the eye set as the tracer sets it: every eye
  // ray, alone and in pairs, and rays from points near the eye (not from it: the tree itself),
  // with the eye on and off; hits (t, primitive) and every counter the same.
  const render::Scene sc = render::builtin_scene("balls", 2);
  TestScene<float> s;
  add_objects(s, sc);
  s.methods(NodeTest::rcp, true);
  s.g.build(s.bp);
  const render::CameraModel cam(sc.camera, 40, 30);
  const vec3<float> eye(float(cam.cam.from.x), float(cam.cam.from.y), float(cam.cam.from.z));
  s.g.set_eye(eye);
  REQUIRE(s.g.eye.on);
  REQUIRE(s.g.eye.sph8.size() == s.g.sph8.size());
  std::vector<Ray<float>> rays;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      render::dvec3 o, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, o, d);
      Ray<float> r{eye, {float(d.x), float(d.y), float(d.z)}, 0.f, std::numeric_limits<float>::infinity()};
      REQUIRE(bvh::RelNodes<float, 8>::same_bits(r.o, vec3<float>(float(o.x), float(o.y), float(o.z))));
      if (x % 7 == 3) r.o.z = next_up(r.o.z);  // near the eye, not from it
      if (x % 11 == 5) r.tmax = 3.f;
      rays.push_back(r);
    }
  Counters on, off, on2, off2;
  int hits = 0, from_eye = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    from_eye += bvh::RelNodes<float, 8>(rays[i], s.g.eye.rel).usable();
    s.g.eye.on = true;
    const PrimHit<float> a = s.g.closest(rays[i], 0.f, on);
    PrimHit<float> a0, a1;
    if (i % 2) s.g.closest2(rays[i - 1], rays[i], 0.f, on2, a0, a1);
    s.g.eye.on = false;
    const PrimHit<float> b = s.g.closest(rays[i], 0.f, off);
    PrimHit<float> b0, b1;
    if (i % 2) s.g.closest2(rays[i - 1], rays[i], 0.f, off2, b0, b1);
    INFO("ray " << i);
    CHECK(a.hit == b.hit);
    CHECK(float_bits(a.t) == float_bits(b.t));
    CHECK(a.prim == b.prim);
    if (i % 2) {
      CHECK((a0.hit == b0.hit && float_bits(a0.t) == float_bits(b0.t) && a0.prim == b0.prim));
      CHECK((a1.hit == b1.hit && float_bits(a1.t) == float_bits(b1.t) && a1.prim == b1.prim));
    }
    hits += a.hit;
  }
  for (const auto& [x, y] : {std::pair{&on, &off}, std::pair{&on2, &off2}}) {
    CHECK(x->nodes == y->nodes);
    CHECK(x->box_tests == y->box_tests);
    CHECK(x->tests[kSphere] == y->tests[kSphere]);
    CHECK(x->tests[kTriangle] == y->tests[kTriangle]);
    CHECK(x->rcp_form[0] == y->rcp_form[0]);
  }
  CHECK(hits > 1000);
  CHECK(from_eye > 900);
  CHECK(from_eye < 1100);
  // Only where the batched leaves and the rcp node test run.
  TestScene<float> scalar;
  add_objects(scalar, sc);
  scalar.methods(NodeTest::rcp, false);
  scalar.g.build(scalar.bp);
  scalar.g.set_eye(eye);
  CHECK_FALSE(scalar.g.eye.on);
}
