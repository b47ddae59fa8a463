// The renderer's BVH (render/src/geometry.hpp, bvh4.hpp): the 4-wide SIMD node test against its
// scalar definition and the exact oracle, the collapsed tree's structure, and closest / any hit
// against brute force over every primitive, in f32 (rcp nodes and registry nodes) and f64.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "../../render/src/geometry.hpp"
#include "intersect/test_rng.hpp"
#include "isect/oracle.hpp"
#include "isect/oracle_bench.hpp"
#include "isect/registry.hpp"

using namespace isect;
using namespace isect::render::detail;
using isect::test::SplitMix;

namespace {

// Node i of `boxes` into lane i of a Node4 (all four lanes valid).
Node4<float> node_of(const Box<float> (&boxes)[4]) {
  Node4<float> n{};
  for (int i = 0; i < 4; ++i) {
    for (int a = 0; a < 3; ++a) { n.lo[a][i] = boxes[i].lo[a]; n.hi[a][i] = boxes[i].hi[a]; }
    n.child[i] = 0;
    n.count[i] = 1;
  }
  return n;
}

template <class T> struct TestScene {
  Geometry<T> g;
  std::vector<typename Geometry<T>::BuildPrim> bp;
  void add(std::uint8_t kind, std::uint32_t index, const double* lo, const double* hi) {
    g.prims.push_back({kind, index, std::uint32_t(g.moving.size())});
    g.moving.push_back(false);
    g.velocity.push_back(vec3<T>(0));
    typename Geometry<T>::BuildPrim b;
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
  void methods(bool rcp) {
    auto pick = [&](auto list, const char* name) {
      const auto* m = list.find(name);
      REQUIRE(m);
      if constexpr (sizeof(T) == 4) return m->f32; else return m->f64;
    };
    g.m.sphere = pick(sphere_methods(), "stable");
    g.m.triangle = pick(triangle_methods(), "watertight");
    g.m.box = pick(box_methods(), "slab_robust");
    g.rcp_nodes = rcp;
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
template <class T> void compare_with_brute_force(const TestScene<T>& s, const Ray<T>& r, Brute& b) {
  Counters c;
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

template <class T> void brute_force_suite(bool rcp) {
  TestScene<T> s = random_scene<T>(7 + (rcp ? 1 : 0) + sizeof(T), 600, 300);
  s.methods(rcp);
  s.g.build(s.bp);
  if (sizeof(T) == 4 && rcp) CHECK(s.g.nodes4f.size() == s.g.nodes4.size());  // the float form in use
  SplitMix rng{99};
  Brute b;
  const int n = 20000;
  for (int i = 0; i < n; ++i) compare_with_brute_force(s, random_ray<T>(rng), b);
  CHECK(b.disagree == 0);
  CHECK(b.any_disagree == 0);
  // Not vacuous: most rays hit, some miss.
  CHECK(b.hits_both > n / 2);
  CHECK(b.misses_both > n / 50);
}

// Lane i of a 4-wide node test (hit bit in m, entry e4[i]) against the one-box test one(i, entry).
template <class One> void same_lanes(unsigned m, const double (&e4)[4], One one, int& hits, int& total) {
  for (int i = 0; i < 4; ++i) {
    double e1 = 0;
    const bool h = one(i, e1);
    ++total;
    hits += h;
    CHECK(bool(m >> i & 1) == h);
    if (h) CHECK(e4[i] == e1);  // the sign of a zero entry may differ (max over axes as a tree)
  }
}

}  // namespace

TEST_CASE("node4_rcp: every lane is node_rcp (the same hit and the same entry value), both forms") {
  SplitMix rng{5};
  int hits = 0, total = 0, folded = 0, widened = 0;
  for (const std::string fam : oracle::bench_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 4000, 11);
    for (std::size_t k = 0; k + 3 < cases.size(); k += 4) {
      const Box<float> boxes[4] = {cases[k].box, cases[k + 1].box, cases[k + 2].box, cases[k + 3].box};
      const Node4<float> n = node_of(boxes);
      for (int j = 0; j < 4; ++j) {
        Ray<float> r = cases[k + j].ray;
        if (!valid_ray(r)) continue;
        if (rng.below(4) == 0) r.d[rng.below(3)] = rng.coin() ? 0.f : -0.f;  // parallel axes too
        if (r.d == vec3<float>(0.f)) continue;
        if (rng.below(4) == 0) r.tmin = -float(rng.f(0, 4));  // a negative tmin: the widening form
        // Each ray in its own form (folded when tmin >= 0) and forced to the widening form.
        for (int force_widen = 0; force_widen < 2; ++force_widen) {
          RcpRay q = make_rcp(r);
          CHECK(q.fold == (r.tmin >= 0.f));
          if (force_widen) q.fold = false;
          (q.fold ? folded : widened) += 1;
          const double tmax = rng.coin() ? double(r.tmax) : double(rng.f(0, 4));
          double e4[4];
          const unsigned m = node4_rcp(q, n, tmax, e4);
          same_lanes(m, e4, [&](int i, double& e1) { return node_rcp(q, boxes[i], tmax, e1); }, hits, total);
        }
      }
    }
  }
  CHECK(hits > total / 10);
  CHECK(hits < total);
  CHECK(folded > 1000);
  CHECK(widened > folded);
}

TEST_CASE("node4_rcp: never misses a box the exact oracle says the ray segment meets, both forms") {
  // Every lane of a node holds the case's box in turn, the others random boxes of other cases.
  // Three variants per case: the case's ray in its own form (folded: tmin >= 0), the same ray
  // forced to the widening form, and the ray with a negative tmin (the widening form).
  int exact_hits = 0, cases_run = 0, misses = 0, folded = 0;
  double entry_excess = 0;  // how far the entry lies beyond the exact one (must be <= 0)
  SplitMix rng{41};
  for (const std::string fam : oracle::bench_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 3000, 23);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      for (int variant = 0; variant < 3; ++variant) {
        Ray<float> r = cases[k].ray;
        if (variant == 2) r.tmin = -float(rng.f(0, 8));
        if (!valid_ray(r)) continue;
        const oracle::Answer a = oracle::box(r, cases[k].box, oracle::kT32);
        ++cases_run;
        if (!a.hit()) continue;
        ++exact_hits;
        const int lane = int(k % 4);
        Box<float> boxes[4];
        for (int i = 0; i < 4; ++i) boxes[i] = cases[(k + std::size_t(i) + 1) % cases.size()].box;
        boxes[lane] = cases[k].box;
        RcpRay q = make_rcp(r);
        if (variant == 1) q.fold = false;
        folded += q.fold;
        double e[4];
        const unsigned m = node4_rcp(q, node_of(boxes), double(r.tmax), e);
        if (!(m >> lane & 1)) {
          ++misses;
          UNSCOPED_INFO(fam << " case " << k << " variant " << variant);
          continue;
        }
        // The entry is conservative: not beyond the exact entry (t32 is it, correctly rounded).
        if (a.t32 != 0.f)
          entry_excess = std::max(entry_excess, (e[lane] - double(a.t32)) / std::fabs(double(a.t32)));
      }
    }
  }
  CHECK(misses == 0);
  CHECK(exact_hits > cases_run / 10);
  CHECK(folded > exact_hits / 4);  // the folded form ran on many of the hits
  // t32 is the exact entry rounded to float: the widened entry may lie at most half a float ulp
  // above it (2^-24 relative), never more.
  CHECK(entry_excess <= 0x1p-24);
}

// A Node4F of four boxes (all four lanes valid).
Node4F node_f_of(const Box<float> (&boxes)[4]) { return to_float_node(node_of(boxes)); }

TEST_CASE("node4f_rcp: every lane is node_rcp_f (the same hit and the same entry value)") {
  SplitMix rng{6};
  int hits = 0, total = 0;
  for (const std::string fam : oracle::bench_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 4000, 13);
    for (std::size_t k = 0; k + 3 < cases.size(); k += 4) {
      const Box<float> boxes[4] = {cases[k].box, cases[k + 1].box, cases[k + 2].box, cases[k + 3].box};
      const Node4F n = node_f_of(boxes);
      if (!f_tame_node(n)) continue;
      for (int j = 0; j < 4; ++j) {
        Ray<float> r = cases[k + j].ray;
        if (!valid_ray(r)) continue;
        if (rng.below(4) == 0) r.d[rng.below(3)] = rng.coin() ? 0.f : -0.f;  // parallel axes too
        if (r.d == vec3<float>(0.f)) continue;
        const RcpRay q = make_rcp(r);
        if (!q.ftame) continue;
        const float tmax = rng.coin() ? r.tmax : float(rng.f(0, 4));
        double e4[4];
        const unsigned m = node4f_rcp(q, n, tmax, e4);
        same_lanes(m, e4, [&](int i, double& e1) { return node_rcp_f(q, boxes[i], tmax, e1); }, hits, total);
      }
    }
  }
  CHECK(total > 20000);  // most oracle cases lie in the float form's range
  CHECK(hits > total / 10);
  CHECK(hits < total);
}

TEST_CASE("node4f_rcp: never misses a box the exact oracle says the ray segment meets") {
  int exact_hits = 0, cases_run = 0, misses = 0, out_of_range = 0;
  double entry_excess = 0;
  for (const std::string fam : oracle::bench_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 3000, 29);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Ray<float>& r = cases[k].ray;
      if (!valid_ray(r)) continue;
      const int lane = int(k % 4);
      Box<float> boxes[4];
      for (int i = 0; i < 4; ++i) boxes[i] = cases[(k + std::size_t(i) + 1) % cases.size()].box;
      boxes[lane] = cases[k].box;
      const Node4F n = node_f_of(boxes);
      const RcpRay q = make_rcp(r);
      if (!q.ftame || !f_tame_node(n)) { ++out_of_range; continue; }
      ++cases_run;
      const oracle::Answer a = oracle::box(r, cases[k].box, oracle::kT32);
      if (!a.hit()) continue;
      ++exact_hits;
      double e[4];
      const unsigned m = node4f_rcp(q, n, r.tmax, e);
      if (!(m >> lane & 1)) {
        ++misses;
        UNSCOPED_INFO(fam << " case " << k);
        continue;
      }
      if (a.t32 != 0.f)
        entry_excess = std::max(entry_excess, (e[lane] - double(a.t32)) / std::fabs(double(a.t32)));
    }
  }
  CHECK(misses == 0);
  CHECK(cases_run > 4 * out_of_range);  // not vacuous: most cases are in range
  CHECK(exact_hits > cases_run / 10);
  CHECK(entry_excess <= 0x1p-24);
}

TEST_CASE("Geometry::build: float nodes only when every box lies in the float form's range") {
  TestScene<float> s = random_scene<float>(5, 60, 20);
  s.methods(true);
  s.g.build(s.bp);
  CHECK(s.g.nodes4f.size() == s.g.nodes4.size());
  TestScene<float> t = random_scene<float>(5, 60, 20);
  t.triangle({1e-30f, 0.5f, 0.5f}, {1, 0.5f, 0.5f}, {1, 1, 0.5f});  // a coordinate below 2^-60
  t.methods(true);
  t.g.build(t.bp);
  CHECK(t.g.nodes4f.empty());
  // Rays beyond the range (a tiny direction component) take the double forms: the brute-force
  // suites below give them (random_ray's 1e-30 components) and check their closest hits.
  Ray<float> r{{0, 0, 0}, {1, 1e-30f, 0.5f}, 0, 1};
  CHECK_FALSE(make_rcp(r).ftame);
  r.d.y = 0.25f;
  CHECK(make_rcp(r).ftame);
  r.tmin = -1;
  CHECK_FALSE(make_rcp(r).ftame);
}

TEST_CASE("collapse4: every primitive in exactly one leaf, child boxes contain their primitives") {
  auto check = [](auto tag) {
    using T = decltype(tag);
    TestScene<T> s = random_scene<T>(3, 500, 200);
    s.methods(false);
    const auto bp = s.bp;  // build order: prims are permuted, the BuildPrims are not
    s.g.build(s.bp);
    const auto& n4 = s.g.nodes4;
    REQUIRE(!n4.empty());
    std::vector<int> seen(s.g.prims.size(), 0);
    std::size_t inner_children = 0;
    // Leaf prims' bounds (after the permutation) lie in their slot's box.
    std::vector<std::uint32_t> order(s.g.prims.size());
    {
      // Map each permuted prim back to its BuildPrim by its (kind, index).
      for (std::uint32_t i = 0; i < s.g.prims.size(); ++i)
        order[i] = s.g.prims[i].kind == kSphere ? s.g.prims[i].index
                                                : std::uint32_t(s.g.spheres.size()) + s.g.prims[i].index;
    }
    auto contains = [&](const Node4<T>& n, int slot, const typename Geometry<T>::BuildPrim& p) {
      for (int a = 0; a < 3; ++a)
        if (!(double(n.lo[a][slot]) <= p.lo[a] && p.hi[a] <= double(n.hi[a][slot]))) return false;
      return true;
    };
    int bad = 0;
    auto walk = [&](auto& self, std::uint32_t ni, int depth) -> void {
      REQUIRE(depth < 64);
      const Node4<T>& n = n4[ni];
      int kids = 0;
      for (int i = 0; i < 4; ++i) {
        if (n.child[i] == Node4<T>::kEmpty) continue;
        ++kids;
        if (n.count[i]) {
          for (std::uint32_t p = n.child[i]; p < n.child[i] + n.count[i]; ++p) {
            ++seen[p];
            if (!contains(n, i, bp[order[p]])) ++bad;
          }
        } else {
          ++inner_children;
          const Node4<T>& c = n4[n.child[i]];
          for (int j = 0; j < 4; ++j) {  // the child's boxes lie in this slot's box
            if (c.child[j] == Node4<T>::kEmpty) continue;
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
    CHECK(inner_children + 1 == n4.size());  // every Node4 but the root is one slot's child
    for (int v : seen) REQUIRE(v == 1);
    // Wider: fewer than a third as many nodes as the binary tree (inner nodes and leaves).
    CHECK(n4.size() * 3 < s.g.nodes.size());
  };
  check(float{});
  check(double{});
}

TEST_CASE("Geometry::closest: the 4-wide BVH finds brute force's closest hit, f32 with rcp nodes") {
  brute_force_suite<float>(true);
}

TEST_CASE("Geometry::closest: the 4-wide BVH finds brute force's closest hit, f32 with slab_robust nodes") {
  brute_force_suite<float>(false);
}

TEST_CASE("Geometry::closest: the 4-wide BVH finds brute force's closest hit, f64 with slab_robust nodes") {
  brute_force_suite<double>(false);
}

TEST_CASE("Geometry::closest: SPD balls eye rays find brute force's closest hit (f32 rcp)") {
  const render::Scene sc = render::builtin_scene("balls", 3);
  TestScene<float> s;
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
  REQUIRE(s.g.spheres.size() == 820);
  s.methods(true);
  s.g.build(s.bp);
  CHECK(s.g.nodes4f.size() == s.g.nodes4.size());  // eye rays take the float form
  const render::CameraModel cam(sc.camera, 48, 48);
  Brute b;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      render::dvec3 o, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, o, d);
      const Ray<float> r{{float(o.x), float(o.y), float(o.z)}, {float(d.x), float(d.y), float(d.z)}, 0.f,
                         std::numeric_limits<float>::infinity()};
      compare_with_brute_force(s, r, b);
    }
  CHECK(b.disagree == 0);
  CHECK(b.any_disagree == 0);
  CHECK(b.hits_both > 48 * 48 * 9 / 10);  // balls: eye rays hit a ball or the ground
}

TEST_CASE("Geometry::closest: NaN and Inf rays are a miss, never a crash") {
  TestScene<float> s = random_scene<float>(1, 50, 20);
  s.methods(true);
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

TEST_CASE("render: node_test_rays counts the rays per form of the rcp node test") {
  const render::Scene sc = render::builtin_scene("balls", 1);
  render::RenderOptions o;
  o.width = 40;
  o.height = 30;
  o.threads = 2;
  o.primary_only = true;
  const render::RenderResult a = render::render(sc, o);
  // Eye rays (tmin 0, in range) all take the float form.
  CHECK(a.stats.node_test_rays == std::map<std::string, std::uint64_t>{{"float", 40 * 30}});
  o.box = "slab_robust";  // the registry's routine at the nodes: no rcp form
  CHECK(render::render(sc, o).stats.node_test_rays.empty());
  o.box = "";
  o.f64 = true;
  CHECK(render::render(sc, o).stats.node_test_rays.empty());
  o.f64 = false;
  o.primary_only = false;  // shadow and reflection rays too: any-hit rays take a double form
  const render::RenderResult b = render::render(sc, o);
  std::uint64_t sum = 0;
  for (const auto& [k, v] : b.stats.node_test_rays) sum += v;
  CHECK(b.stats.node_test_rays.count("float") == 1);
  CHECK(b.stats.node_test_rays.count("double-folded") + b.stats.node_test_rays.count("double-widening") >= 1);
  CHECK(sum == b.stats.total_rays());
}
