// Tests of isect/batch8_double.hpp: every kernel is bit-identical to its scalar twin, a registry
// method (the double rows on the widened float input, and the float rows of badouel and
// segura_feito), on the adversarial pairs of batch8_cases.hpp, the pairs that are hard for the
// plane t (origins on the plane, tiny far triangles), NaN/Inf planted in every input, and the
// double-word plane t against triangle::plane_t_dw<double>. Compiled twice, like batch8.cpp:
// portable (test_intersect) and AVX2 (test_batch8_avx2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "batch8_cases.hpp"
#include "isect/batch8_accurate.hpp"
#include "isect/batch8_double.hpp"

using namespace batch8_test;
using isect::Ray;
using isect::Triangle;
using isect::batch8::get_lane_double;

namespace {

Ray<double> widen(const Ray<float>& r) {
  return {{r.o.x, r.o.y, r.o.z}, {r.d.x, r.d.y, r.d.z}, double(r.tmin), double(r.tmax)};
}
Triangle<double> widen(const Triangle<float>& t) {
  return {{t.a.x, t.a.y, t.a.z}, {t.b.x, t.b.y, t.b.z}, {t.c.x, t.c.y, t.c.z}};
}

// The kernel against its twin on both pair generators, and with NaN/Inf planted; at least
// `min_hits` hits among the plain pairs (so the comparison is not all misses).
template <class Batched, class Twin> void check_twin(std::uint64_t seed, Batched batched, Twin twin, int min_hits) {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  CHECK(compare_triangles(seed, 12000, batched, twin, hits) == 0);
  CHECK(hits > min_hits);
  int hard_hits = 0;
  CHECK(compare_triangles(seed + 1, 6000, batched, twin, hard_hits, &accurate_triangle_case) == 0);
  CHECK(hard_hits > min_hits / 2);
  nan_inf_planted(batched, [&](const Ray<float>& r, const Triangle<float>& t) { return twin(r, t); });
}

}  // namespace

TEST_CASE("batch8::triangle::moller_trumbore_d: bit-identical to triangle::moller_trumbore<double>") {
  check_twin(0x5eed0d01, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::moller_trumbore<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::moller_trumbore_fma_d: bit-identical to triangle::moller_trumbore_fma<double>") {
  check_twin(0x5eed0d03, [](auto& r, auto& t) { return isect::batch8::triangle::moller_trumbore_fma_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::moller_trumbore_fma<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::segura_feito_d: bit-identical to triangle::segura_feito<double>") {
  check_twin(0x5eed0d05, [](auto& r, auto& t) { return isect::batch8::triangle::segura_feito_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::segura_feito<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::segura_feito_accurate_d: bit-identical to triangle::segura_feito_accurate<double>") {
  check_twin(0x5eed0d07, [](auto& r, auto& t) { return isect::batch8::triangle::segura_feito_accurate_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::segura_feito_accurate<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::segura_feito_accurate_d(PlaneT8): with the plane t given, bit-identical to the twin") {
  check_twin(0x5eed0d15,
             [](auto& r, auto& t) {
               return isect::batch8::triangle::segura_feito_accurate_d(r, t, isect::batch8::triangle::plane_t_dw(r, t));
             },
             [](auto& r, auto& t) { return isect::triangle::segura_feito_accurate<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::badouel_d: bit-identical to triangle::badouel<double>") {
  check_twin(0x5eed0d09, [](auto& r, auto& t) { return isect::batch8::triangle::badouel_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::badouel<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::watertight_d: bit-identical to triangle::watertight<double>") {
  check_twin(0x5eed0d0b, [](auto& r, auto& t) { return isect::batch8::triangle::watertight_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::watertight<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::watertight_accurate_d: bit-identical to triangle::watertight_accurate<double>") {
  check_twin(0x5eed0d0d, [](auto& r, auto& t) { return isect::batch8::triangle::watertight_accurate_d(r, t); },
             [](auto& r, auto& t) { return isect::triangle::watertight_accurate<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::watertight_accurate_d(PlaneT8): with the plane t given, bit-identical to the twin") {
  check_twin(0x5eed0d17,
             [](auto& r, auto& t) {
               return isect::batch8::triangle::watertight_accurate_d(r, t, isect::batch8::triangle::plane_t_dw(r, t));
             },
             [](auto& r, auto& t) { return isect::triangle::watertight_accurate<double>(widen(r), widen(t)); }, 5000);
}

TEST_CASE("batch8::triangle::segura_feito_accurate(PlaneT8): with the plane t given, bit-identical to the float twin") {
  check_twin(0x5eed0d19,
             [](auto& r, auto& t) {
               return isect::batch8::triangle::segura_feito_accurate(r, t, isect::batch8::triangle::plane_t_dw(r, t));
             },
             [](auto& r, auto& t) { return isect::triangle::segura_feito_accurate<float>(r, t); }, 5000);
}

TEST_CASE("batch8::triangle::watertight_accurate(PlaneT8): with the plane t given, bit-identical to the float twin") {
  check_twin(0x5eed0d1b,
             [](auto& r, auto& t) {
               return isect::batch8::triangle::watertight_accurate(r, t, isect::batch8::triangle::plane_t_dw(r, t));
             },
             [](auto& r, auto& t) { return isect::triangle::watertight_accurate<float>(r, t); }, 5000);
}

TEST_CASE("batch8::triangle::segura_feito: bit-identical to triangle::segura_feito<float>") {
  check_twin(0x5eed0d0f, [](auto& r, auto& t) { return isect::batch8::triangle::segura_feito(r, t); },
             [](auto& r, auto& t) { return isect::triangle::segura_feito<float>(r, t); }, 5000);
}

TEST_CASE("batch8::triangle::badouel: bit-identical to triangle::badouel<float>") {
  check_twin(0x5eed0d11, [](auto& r, auto& t) { return isect::batch8::triangle::badouel(r, t); },
             [](auto& r, auto& t) { return isect::triangle::badouel<float>(r, t); }, 5000);
}

TEST_CASE("batch8::triangle::plane_t_dw: the double word of triangle::plane_t_dw<double>, lane by lane") {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  Gen g(0x5eed0d13);
  int bad = 0, nan = 0;
  for (int b = 0; b < 6000; ++b) {
    isect::batch8::Rays8 rays;
    isect::batch8::Triangles8 tris;
    for (int i = 0; i < 8; ++i) {
      Ray<float> r;
      Triangle<float> t;
      accurate_triangle_case(g, r, t);
      isect::batch8::set_lane(rays, i, r);
      isect::batch8::set_lane(tris, i, t);
    }
    double got[8];
    const isect::batch8::PlaneT8 p = isect::batch8::triangle::plane_t_dw(rays, tris);
    for (int i = 0; i < 8; ++i) got[i] = p.x[i];
    for (int i = 0; i < 8; ++i) {
      const auto want = isect::triangle::plane_t_dw<double>(get_lane_double(rays, i), get_lane_double(tris, i));
      nan += std::isnan(want.x);
      if (!same_bits(want.x, got[i]) && !(std::isnan(want.x) && std::isnan(got[i]))) {
        if (bad == 0) FAIL_CHECK("lane " << i << std::hexfloat << " scalar " << want.x << " batch8 " << got[i]);
        ++bad;
      }
    }
  }
  CHECK(bad == 0);
  CHECK(nan < 6000 * 8 / 4);  // mostly defined planes
}
