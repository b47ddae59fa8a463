// Tests of isect/batch8.hpp: every batched kernel is bit-identical to its scalar twin.
// This file is compiled twice: into test_intersect (no -mavx2: the portable backend) and into
// test_batch8_avx2 (bench/extra.cmake, -mavx2 -mfma: the AVX2 backend). The test names carry no
// backend; the ctest prefix does (intersect/ vs intersect/avx2/).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "isect/batch8.hpp"
#include "isect/fp.hpp"
#include "batch8_cases.hpp"
#include "box_widening_cases.hpp"
#include "triangle_common.hpp"

using namespace batch8_test;
using isect::Ray;
using isect::Triangle;
using isect::vec3;

TEST_CASE("batch8::triangle::moller_trumbore: bit-identical to triangle::moller_trumbore<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed0001, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(r, t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);  // the mix must exercise the hit path, not only misses
}

TEST_CASE("batch8::triangle::moller_trumbore: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore<float>(r, t); });
}

TEST_CASE("batch8::triangle::moller_trumbore_fma: bit-identical to triangle::moller_trumbore_fma<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed00f1, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(r, t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::triangle::moller_trumbore_fma: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight: bit-identical to triangle::watertight<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_triangles(
      0x5eed0002, 40000, [](auto& r, auto& t) { return isect::batch8::triangle::watertight(r, t); },
      [](auto& r, auto& t) { return isect::triangle::watertight<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::one_ray: valid exactly when fp.hpp's valid_ray says so") {
  // valid_ray_bitwise is valid_ray without branches; the one-ray kernels trust its answer.
  Gen g(0x5eed0015);
  int valid = 0;
  for (int k = 0; k < 400000; ++k) {
    Ray<float> r{g.vec(1.0), g.vec(1.0), 0.0f, INFINITY};
    float* f = &r.o.x;
    switch (g.pick(4)) {
      case 0: for (int i = 0; i < 8; ++i) f[i] = g.bits_float(); break;
      case 1: g.plant_specials(f, 8); break;
      case 2: r.d = {g.pick(2) ? 0.0f : -0.0f, g.pick(2) ? 0.0f : -0.0f, g.pick(2) ? 0.0f : g.special()}; break;
      default: r.tmin = g.special(); r.tmax = g.special(); break;
    }
    INFO(hexs(f, 8));
    REQUIRE(isect::batch8::valid_ray_bitwise(r) == isect::valid_ray(r));
    CHECK(isect::batch8::one_ray(r).valid == isect::valid_ray(r));
    CHECK(isect::batch8::watertight_one_ray(r).valid == isect::valid_ray(r));
    valid += isect::valid_ray(r);
  }
  CHECK(valid > 50000);     // both answers are exercised
  CHECK(valid < 350000);
}

TEST_CASE("batch8::triangle::moller_trumbore(OneRay): bit-identical to triangle::moller_trumbore<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0011, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(isect::batch8::one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::moller_trumbore_fma(OneRay): bit-identical to triangle::moller_trumbore_fma<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0012, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(isect::batch8::one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): bit-identical to triangle::watertight<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0013, 40000,
      [](auto& r, auto& t) { return isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(r), t); },
      [](auto& r, auto& t) { return isect::triangle::watertight<float>(r, t); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // 17000-21000 of 320000 lanes: the pair's own triangle and its neighbours
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): a ray through a shared edge or vertex hits at least one triangle") {
  // The twin's watertightness test (tests/intersect/triangle_watertight.cpp) with each group in one
  // pack: 20000 edge pairs and 8000 closed vertex fans (3 to 8 triangles), rays aimed exactly at
  // the shared feature, the exact union hit by construction. Unused lanes hold a triangle far away.
  const std::vector<tri_test::Group> groups = tri_test::seeded_groups(0x57A7E5u, 20000, 8000);
  int holes = 0, packs = 0;
  for (const tri_test::Group& grp : groups) {
    REQUIRE(grp.tris.size() <= 8);
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i)
      isect::batch8::set_lane(tris, i, std::size_t(i) < grp.tris.size() ? grp.tris[std::size_t(i)]
                                                                           : Triangle<float>{{1e30f, 0, 0}, {1e30f, 1, 0}, {1e30f, 0, 1}});
    const auto h = isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(grp.ray), tris);
    const unsigned used = (1u << grp.tris.size()) - 1u;
    ++packs;
    if ((h.mask & used) == 0) ++holes;
    CHECK((h.mask & ~used) == 0u);
  }
  CHECK(packs == 28000);
  CHECK(holes == 0);
}

TEST_CASE("batch8::triangle::moller_trumbore(OneRay): NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore(isect::batch8::one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore<float>(r, t); });
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma(isect::batch8::one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::moller_trumbore_fma<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight(WatertightOneRay): NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) { return isect::batch8::triangle::watertight(isect::batch8::watertight_one_ray(r), t); },
      [](const auto& r, const auto& t) { return isect::triangle::watertight<float>(r, t); });
}

// The cases where the widening matters (box_widening_cases.hpp): every lane hits, as its twin does.
TEST_CASE("batch8::box::slab_robust: hits every far-origin edge, as its twin") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int missed = 0, differ = 0;
  far_origin_edges_batched([](auto& r, auto& b) { return isect::batch8::box::slab_robust(r, b); },
                           [](const auto& r, const auto& b) { return isect::box::slab_robust<float>(r, b); }, missed,
                           differ);
  CHECK(missed == 0);
  CHECK(differ == 0);
}

TEST_CASE("batch8::box::slab_robust: bit-identical to box::slab_robust<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Box<float>, isect::batch8::Boxes8>(
      0x5eed0003, 40000, box_case, [](auto& r, auto& b) { return isect::batch8::box::slab_robust(r, b); },
      [](auto& r, auto& b) { return isect::box::slab_robust<float>(r, b); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::sphere::stable: bit-identical to sphere::stable<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Sphere<float>, isect::batch8::Spheres8>(
      0x5eed0004, 40000, sphere_case, [](auto& r, auto& s) { return isect::batch8::sphere::stable(r, s); },
      [](auto& r, auto& s) { return isect::sphere::stable<float>(r, s); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::patch::bilinear: bit-identical to patch::bilinear<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Patch<float>, isect::batch8::Patches8>(
      0x5eed0005, 40000, patch_case, [](auto& r, auto& p) { return isect::batch8::patch::bilinear(r, p); },
      [](auto& r, auto& p) { return isect::patch::bilinear<float>(r, p); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

// One ray against eight shapes: the ray and shape of one adversarial pair and seven shapes of
// other pairs, the lanes rotated at random; every lane against the scalar twin.
template <class Shape, class Pack, class Make, class Batched, class Scalar>
int compare_one_ray_all(std::uint64_t seed, int batches, Make make, Batched batched, Scalar scalar, int& hits) {
  Gen g(seed);
  int bad = 0;
  hits = 0;
  for (int b = 0; b < batches; ++b) {
    Ray<float> r, unused;
    Shape s[8];
    const int rot = g.pick(8);
    make(g, r, s[rot]);
    for (int i = 1; i < 8; ++i) make(g, unused, s[(i + rot) % 8]);
    Pack pack;
    for (int i = 0; i < 8; ++i) isect::batch8::set_lane(pack, i, s[i]);
    const auto h = batched(isect::batch8::one_ray(r), pack);
    unsigned mask = 0;
    for (int i = 0; i < 8; ++i) {
      const auto want = scalar(r, s[i]);
      const auto got = isect::batch8::get_lane(h, i);
      hits += want.hit;
      mask |= unsigned(want.hit) << i;
      if (!same_any(want, got)) {
        if (bad == 0)
          FAIL_CHECK("lane " << i << " differs: ray " << hexs(&r.o.x, 8) << " shape "
                             << hexs(reinterpret_cast<const float*>(&s[i]), int(sizeof(Shape) / 4)) << std::hexfloat
                             << " scalar {" << want.hit << "," << want.t << "} batch8 {" << got.hit << "," << got.t << "}");
        ++bad;
      }
    }
    if (h.mask != mask) FAIL_CHECK("mask differs from the lanes' hits");
  }
  return bad;
}

TEST_CASE("batch8::sphere::stable(OneRay): bit-identical to sphere::stable<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray_all<isect::Sphere<float>, isect::batch8::Spheres8>(
      0x5eed0014, 40000, sphere_case, [](auto r, auto& s) { return isect::batch8::sphere::stable(r, s); },
      [](auto& r, auto& s) { return isect::sphere::stable<float>(r, s); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // ~15000 of 320000 lanes: mostly the pair's own sphere
}

TEST_CASE("batch8::patch::bilinear(OneRay): bit-identical to patch::bilinear<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray_all<isect::Patch<float>, isect::batch8::Patches8>(
      0x5eed0015, 40000, patch_case, [](auto r, auto& p) { return isect::batch8::patch::bilinear(r, p); },
      [](auto& r, auto& p) { return isect::patch::bilinear<float>(r, p); }, hits);
  CHECK(bad == 0);
  INFO("hits: " << hits);
  CHECK(hits > 12000);  // ~18000 of 320000 lanes: mostly the pair's own patch
}

TEST_CASE("batch8::sphere::stable(OneRay, SpheresRel8): a pack seen from the ray's origin gives stable's bits") {
  // The pack made relative to the ray's own origin (sphere::relative), the adversarial pairs of
  // the test above (specials and raw bits included): every lane is the scalar twin's answer.
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray_all<isect::Sphere<float>, isect::batch8::Spheres8>(
      0x5eed0015, 40000, sphere_case,
      [](auto r, auto& s) { return isect::batch8::sphere::stable(r, isect::batch8::sphere::relative(s, r.ray.o)); },
      [](auto& r, auto& s) { return isect::sphere::stable<float>(r, s); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 12000);
}

TEST_CASE("batch8::sphere::stable and patch::bilinear(OneRay): an invalid ray is a miss with zeros in every lane") {
  isect::batch8::Spheres8 sp;
  isect::batch8::Patches8 pa;
  for (int i = 0; i < 8; ++i) {
    isect::batch8::set_lane(sp, i, {{0, 0, 0}, 1});
    isect::batch8::set_lane(pa, i, {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}});
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Ray<float> bad[] = {{{0, 0, 5}, {0, 0, 0}, 0, INFINITY}, {{nan, 0, 5}, {0, 0, -1}, 0, INFINITY},
                            {{0, 0, 5}, {0, 0, -1}, 2, 1}, {{0, 0, 5}, {0, 0, -1}, -INFINITY, INFINITY}};
  for (const Ray<float>& r : bad) {
    const auto hs = isect::batch8::sphere::stable(isect::batch8::one_ray(r), sp);
    const auto hp = isect::batch8::patch::bilinear(isect::batch8::one_ray(r), pa);
    CHECK(hs.mask == 0u);
    CHECK(hp.mask == 0u);
    for (int i = 0; i < 8; ++i) {
      CHECK(isect::float_bits(hs.t[i]) == 0u);
      CHECK(isect::float_bits(hp.t[i]) == 0u);
      CHECK(isect::float_bits(hp.u[i]) == 0u);
    }
  }
  // The same ray, valid: every lane hits.
  const Ray<float> ok{{0, 0, 5}, {0, 0, -1}, 0, INFINITY};
  CHECK(isect::batch8::sphere::stable(isect::batch8::one_ray(ok), sp).mask == 0xffu);
  CHECK(isect::batch8::patch::bilinear(isect::batch8::one_ray(ok), pa).mask == 0xffu);
}

TEST_CASE("batch8: the counting backend gives the native backend's answers") {
  Gen g(11);
  for (int b = 0; b < 2000; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i) {
      Ray<float> r;
      Triangle<float> t;
      triangle_case(g, r, t);
      isect::batch8::set_lane(rays, i, r);
      isect::batch8::set_lane(tris, i, t);
    }
    isect::batch8::TriangleHits8 a, c;
    isect::simd8::counting::ops() = 0;
    isect::batch8::detail::watertight<isect::simd8::counting::Backend>(rays, tris, c);
    CHECK(isect::simd8::counting::ops() > 0);
    isect::batch8::detail::watertight<isect::simd8::Native>(rays, tris, a);
    REQUIRE(a.mask == c.mask);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(isect::batch8::get_lane(a, i), isect::batch8::get_lane(c, i)));
  }
}

TEST_CASE("batch8: the counting backend sorts moller_trumbore's operations into the port classes docs/cost.md quotes") {
  // One batch of clear hits: the kernel is branch-free, so the counts are those of any batch.
  isect::batch8::Rays8 rays;
  isect::batch8::Triangles8 tris;
  for (int i = 0; i < 8; ++i) {
    isect::batch8::set_lane(rays, i, {{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY});
    isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  }
  namespace c = isect::simd8::counting;
  isect::batch8::TriangleHits8 h;
  c::reset();
  isect::batch8::detail::moller_trumbore<c::Backend>(rays, tris, h);
  // 27 mul, 1 div | 9 + 6 + 8 sub/add, u + v, t - tmax, 6 compares, 1 min | 5 ands, 3 keeps,
  // 1 movemask
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 32);
  CHECK(c::ops() == 69);
  c::reset();
  isect::batch8::detail::moller_trumbore_fma<c::Backend>(rays, tris, h);
  // the 14 fused operations leave the add class: 6 cross-product fms and 8 dot-product fma
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 18);
  CHECK(c::ops() == 55);
  CHECK(h.mask == 0xffu);
}

TEST_CASE("batch8: the counting backend's counts of the one-ray kernels, which docs/cost.md quotes") {
  const Ray<float> ray{{0.25f, 0.25f, 1.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY};
  isect::batch8::Triangles8 tris;
  for (int i = 0; i < 8; ++i) isect::batch8::set_lane(tris, i, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  namespace c = isect::simd8::counting;
  isect::batch8::TriangleHits8 h;
  c::reset();
  isect::batch8::detail::moller_trumbore_1ray<c::Backend>(isect::batch8::one_ray(ray), tris, h);
  // the 8-ray kernel less its tmin compare and one and (tmin is finite in a valid ray)
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 31);
  CHECK(c::ops() == 67);
  CHECK(h.mask == 0xffu);
  c::reset();
  isect::batch8::detail::moller_trumbore_fma_1ray<c::Backend>(isect::batch8::one_ray(ray), tris, h);
  CHECK(c::mul_ops() == 28);
  CHECK(c::add_ops() == 17);
  CHECK(c::ops() == 53);
  CHECK(h.mask == 0xffu);
  c::reset();
  isect::batch8::detail::watertight_1ray<c::Backend>(isect::batch8::watertight_one_ray(ray), tris, h);
  // no blends and no per-lane ray setup: 17 mul, 2 mul for u and v, 1 div | 15 + 3 + 2 + 2 + 1
  // sub/add, 5 min/max, 5 compares | 1 negation, 3 ands, 3 keeps, 1 or, 1 abs, 2 movemasks
  CHECK(c::mul_ops() == 20);
  CHECK(c::add_ops() == 33);
  CHECK(c::ops() == 64);
  CHECK(h.mask == 0xffu);
}
