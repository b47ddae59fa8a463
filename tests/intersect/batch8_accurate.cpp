// Tests of isect/batch8_accurate.hpp: every accurate batched kernel is bit-identical to its scalar
// twin (a registry method), on the adversarial pairs of batch8_cases.hpp plus pairs that send lanes
// down the twins' rare paths (origins on the plane, far tiny triangles, grazing rays: the
// certificate rejects the double t and the twin recomputes it in double words). Compiled twice,
// like batch8.cpp: portable (test_intersect) and AVX2 (test_batch8_avx2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "batch8_cases.hpp"
#include "isect/batch8_accurate.hpp"
#include "triangle_common.hpp"

using namespace batch8_test;
using isect::Ray;
using isect::Triangle;
using isect::vec3;

namespace {

template <class Batched>
int compare_wt8(std::uint64_t seed, int batches, Batched batched, int& hits, TriangleMake make = &triangle_case) {
  return compare_triangles(seed, batches, batched,
                           [](auto& r, auto& t) { return isect::triangle::watertight_accurate<float>(r, t); }, hits,
                           make);
}

}  // namespace

TEST_CASE("batch8::triangle::watertight_accurate: bit-identical to triangle::watertight_accurate<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  CHECK(compare_wt8(0x5eed0a01, 12000, [](auto& r, auto& t) { return isect::batch8::triangle::watertight_accurate(r, t); },
                    hits) == 0);
  CHECK(hits > 5000);
  // The same with the pairs that take the twin's rare paths.
  int rare_hits = 0;
  CHECK(compare_wt8(0x5eed0a02, 6000, [](auto& r, auto& t) { return isect::batch8::triangle::watertight_accurate(r, t); },
                    rare_hits, &accurate_triangle_case) == 0);
  CHECK(rare_hits > 3000);
}

TEST_CASE("batch8::triangle::watertight_accurate: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::watertight_accurate(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::watertight_accurate<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight_accurate(WatertightAccurateOneRay): bit-identical to the twin") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_one_ray(
      0x5eed0a03, 12000,
      [](auto& r, auto& t) {
        return isect::batch8::triangle::watertight_accurate(isect::batch8::watertight_accurate_one_ray(r), t);
      },
      [](auto& r, auto& t) { return isect::triangle::watertight_accurate<float>(r, t); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 4000);
}

TEST_CASE("batch8::triangle::watertight_accurate(WatertightAccurateOneRay): NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted_one_ray(
      [](auto& r, auto& t) {
        return isect::batch8::triangle::watertight_accurate(isect::batch8::watertight_accurate_one_ray(r), t);
      },
      [](const auto& r, const auto& t) { return isect::triangle::watertight_accurate<float>(r, t); });
}

TEST_CASE("batch8::triangle::watertight_accurate: a ray through a shared edge or vertex hits at least one triangle") {
  const std::vector<tri_test::Group> groups = tri_test::seeded_groups(0x57A7E6u, 6000, 3000);
  int holes8 = 0, holes1 = 0;
  for (const tri_test::Group& grp : groups) {
    REQUIRE(grp.tris.size() <= 8);
    isect::batch8::Triangles8 tris;
    isect::batch8::Rays8 rays;
    for (int i = 0; i < 8; ++i) {
      isect::batch8::set_lane(tris, i, std::size_t(i) < grp.tris.size() ? grp.tris[std::size_t(i)]
                                                                         : Triangle<float>{{1e30f, 0, 0}, {1e30f, 1, 0}, {1e30f, 0, 1}});
      isect::batch8::set_lane(rays, i, grp.ray);
    }
    const unsigned used = (1u << grp.tris.size()) - 1u;
    const auto h1 = isect::batch8::triangle::watertight_accurate(isect::batch8::watertight_accurate_one_ray(grp.ray), tris);
    const auto h8 = isect::batch8::triangle::watertight_accurate(rays, tris);
    holes1 += (h1.mask & used) == 0;
    holes8 += (h8.mask & used) == 0;
  }
  CHECK(holes1 == 0);
  CHECK(holes8 == 0);
}

TEST_CASE("batch8::triangle::segura_feito_accurate: bit-identical to triangle::segura_feito_accurate<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  CHECK(compare_triangles(0x5eed0a04, 12000,
                          [](auto& r, auto& t) { return isect::batch8::triangle::segura_feito_accurate(r, t); },
                          [](auto& r, auto& t) { return isect::triangle::segura_feito_accurate<float>(r, t); }, hits) == 0);
  CHECK(hits > 5000);
  CHECK(compare_triangles(0x5eed0a05, 6000,
                          [](auto& r, auto& t) { return isect::batch8::triangle::segura_feito_accurate(r, t); },
                          [](auto& r, auto& t) { return isect::triangle::segura_feito_accurate<float>(r, t); }, hits,
                          &accurate_triangle_case) == 0);
}

TEST_CASE("batch8::triangle::segura_feito_accurate: NaN/Inf in any input is a miss with zeros") {
  nan_inf_planted([](auto& r, auto& t) { return isect::batch8::triangle::segura_feito_accurate(r, t); },
                  [](const auto& r, const auto& t) { return isect::triangle::segura_feito_accurate<float>(r, t); });
}

TEST_CASE("batch8::sphere::stable_accurate: bit-identical to sphere::stable_accurate<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  // batch8_cases' spheres, and one in four a huge ground sphere seen from just above its top.
  auto make = [](Gen& g, Ray<float>& r, isect::Sphere<float>& s) {
    sphere_case(g, r, s);
    if (g.pick(4) == 0) {
      const double R = std::pow(10.0, 3 + 4 * g.unit()), h = std::pow(10.0, -3 + 4 * g.unit());
      s = {{0.0f, float(-R), 0.0f}, float(R)};
      r = {{float(g.sym() * 10), float(h), float(g.sym() * 10)},
           {float(g.sym()), float(-std::pow(10.0, -4 + 4 * g.unit())), float(g.sym())}, 0.0f, INFINITY};
    }
  };
  const int bad = compare_all<isect::Sphere<float>, isect::batch8::Spheres8>(
      0x5eed0a06, 15000, make, [](auto& r, auto& s) { return isect::batch8::sphere::stable_accurate(r, s); },
      [](auto& r, auto& s) { return isect::sphere::stable_accurate<float>(r, s); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 20000);
}

TEST_CASE("batch8::box::slab_robust_accurate: bit-identical to box::slab_robust_accurate<float>") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  const int bad = compare_all<isect::Box<float>, isect::batch8::Boxes8>(
      0x5eed0a07, 15000, box_case, [](auto& r, auto& b) { return isect::batch8::box::slab_robust_accurate(r, b); },
      [](auto& r, auto& b) { return isect::box::slab_robust_accurate<float>(r, b); }, hits);
  CHECK(bad == 0);
  CHECK(hits > 7000);
}

TEST_CASE("batch8_accurate: the counting backend gives the native backend's answers") {
  Gen g(12);
  namespace c = isect::simd8::counting;
  for (int b = 0; b < 1000; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    Ray<float> r0;
    for (int i = 0; i < 8; ++i) {
      Ray<float> r;
      Triangle<float> t;
      accurate_triangle_case(g, r, t);
      if (i == 0) r0 = r;
      isect::batch8::set_lane(rays, i, r);
      isect::batch8::set_lane(tris, i, t);
    }
    isect::batch8::TriangleHits8 a, k;
    c::reset();
    isect::batch8::detail::watertight_accurate<c::Backend>(rays, tris, k);
    CHECK(c::ops() > 0);
    isect::batch8::detail::watertight_accurate<isect::simd8::Native>(rays, tris, a);
    REQUIRE(a.mask == k.mask);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(isect::batch8::get_lane(a, i), isect::batch8::get_lane(k, i)));
    const auto one = isect::batch8::watertight_accurate_one_ray(r0);
    isect::batch8::detail::watertight_accurate_1ray<c::Backend>(one, tris, k);
    isect::batch8::detail::watertight_accurate_1ray<isect::simd8::Native>(one, tris, a);
    REQUIRE(a.mask == k.mask);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(isect::batch8::get_lane(a, i), isect::batch8::get_lane(k, i)));
    isect::batch8::detail::segura_feito_accurate<c::Backend>(rays, tris, k);
    isect::batch8::detail::segura_feito_accurate<isect::simd8::Native>(rays, tris, a);
    REQUIRE(a.mask == k.mask);
    for (int i = 0; i < 8; ++i) CHECK(same_hit(isect::batch8::get_lane(a, i), isect::batch8::get_lane(k, i)));
  }
}

// The cases where the widening matters (box_widening_cases.hpp): every lane hits, as its twin does
// (scripts/mutants.list: "batch8 slab_robust_accurate widening halved").
TEST_CASE("batch8::box::slab_robust_accurate: hits every far-origin edge, as its twin") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int missed = 0, differ = 0;
  far_origin_edges_batched([](auto& r, auto& b) { return isect::batch8::box::slab_robust_accurate(r, b); },
                           [](const auto& r, const auto& b) { return isect::box::slab_robust_accurate<float>(r, b); },
                           missed, differ);
  CHECK(missed == 0);
  CHECK(differ == 0);
}

// The exits just above a float (box_widening_cases.hpp): every lane's t_exit encloses the exact exit,
// as its twin's (scripts/mutants.list: "batch8 slab_robust_accurate exit step halved", "... without its
// subnormal term").
TEST_CASE("batch8::box::slab_robust_accurate: t_exit encloses exits just above a float, as its twin") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int below = 0, differ = 0;
  boxes_batched(
      isect::test::exits_above_a_value<float>(2000),
      [](auto& r, auto& b) { return isect::batch8::box::slab_robust_accurate(r, b); },
      [&](const auto& c, const auto& got) {
        // exact in double: t_exit |d_x| - hi has the sign of t_exit - exit
        below += !(got.hit && double(got.t_exit) * std::fabs(double(c.ray.d.x)) - double(c.exit_hi) >= 0);
        differ += !same_any(got, isect::box::slab_robust_accurate<float>(c.ray, c.box));
      });
  CHECK(below == 0);
  CHECK(differ == 0);
}
