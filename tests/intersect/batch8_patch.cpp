// Tests of isect/batch8_patch.hpp: every kernel is bit-identical to its scalar twin, a registry
// method (patch::M<float>, or patch::M<double> on the widened float input), on the height-field
// cells of batch8_cases.hpp's patch_case, on general patches (twisted, planar, folded, collapsed to
// a segment or a point; rays at corners, edges, the two_triangles diagonal, grazing), and with NaN
// or Inf planted in each of the 20 inputs of one lane. Compiled twice, like batch8.cpp: portable
// (test_intersect) and AVX2 (test_batch8_avx2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

// Before batch8_cases.hpp: its comparisons call batch8::get_lane by qualified name, which sees
// only the overloads declared before them (PatchHitsD8's is here).
#include "isect/batch8_patch.hpp"
#include "batch8_cases.hpp"
#include "isect/patch_bilinear.hpp"
#include "isect/patch_nearest.hpp"
#include "isect/patch_reshetov.hpp"
#include "isect/patch_two_triangles.hpp"

namespace batch8_test {
template <> bool same_any<isect::PatchHit<double>>(const isect::PatchHit<double>& a, const isect::PatchHit<double>& b) {
  return same_hit(a, b);
}
}  // namespace batch8_test

using namespace batch8_test;
using isect::Patch;
using isect::Ray;

namespace {

Ray<double> widen(const Ray<float>& r) {
  return {{r.o.x, r.o.y, r.o.z}, {r.d.x, r.d.y, r.d.z}, double(r.tmin), double(r.tmax)};
}
Patch<double> widen(const Patch<float>& p) {
  auto w = [](const isect::vec3<float>& v) { return isect::vec3<double>{v.x, v.y, v.z}; };
  return {w(p.p00), w(p.p10), w(p.p01), w(p.p11)};
}

// A general bilinear patch (any four corners) and a ray at one of its points: interior, an edge, a
// corner, the diagonal p00-p11 (where two_triangles' halves meet), around it, grazing; the patch
// twisted, planar (a parallelogram: c == 0), folded, or collapsed; specials and raw bits.
void general_patch_case(Gen& g, Ray<float>& r, Patch<float>& p) {
  const double s = g.scale();
  const vec3<float> c = g.vec(s * 4);
  p = {c + g.vec(s), c + g.vec(s), c + g.vec(s), c + g.vec(s)};
  const int kind = g.pick(12);
  if (kind == 11) {
    float* f = &r.o.x;
    for (int i = 0; i < 8; ++i) f[i] = g.bits_float();
    float* pf = &p.p00.x;
    for (int i = 0; i < 12; ++i) pf[i] = g.bits_float();
    return;
  }
  switch (g.pick(8)) {
    case 0: {  // a parallelogram: p11 = p10 + p01 - p00 (rounded)
      const vec3<double> q = dv(p.p10) + dv(p.p01) - dv(p.p00);
      p.p11 = {float(q.x), float(q.y), float(q.z)};
      break;
    }
    case 1: p.p11 = p.p10; break;                        // a triangle (a collapsed edge)
    case 2: p.p01 = p.p00; p.p11 = p.p10; break;         // a segment
    case 3: p.p10 = p.p01 = p.p11 = p.p00; break;        // a point
    case 4: std::swap(p.p10, p.p11); break;              // folded (a bow tie)
    default: break;
  }
  double u = g.unit(), v = g.unit();
  if (kind == 1) u = double(g.pick(2));
  if (kind == 2) v = double(g.pick(2));
  if (kind == 3) { u = double(g.pick(2)); v = double(g.pick(2)); }
  if (kind == 4) v = u;  // the diagonal p00-p11
  if (kind == 5) { u = 1.5 * g.sym(); v = 1.5 * g.sym(); }
  const vec3<double> P = dv(p.p00) * ((1 - u) * (1 - v)) + dv(p.p10) * (u * (1 - v)) + dv(p.p01) * ((1 - u) * v) +
                         dv(p.p11) * (u * v);
  const vec3<double> e1 = dv(p.p10) - dv(p.p00), e2 = dv(p.p01) - dv(p.p00);
  const vec3<double> n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
  r = g.ray_at(P, s, kind == 6 ? &n : nullptr);
  if (kind == 7) r.o = {float(P.x), float(P.y), float(P.z)};  // origin on (or near) the patch
  if (g.pick(6) == 0) (&r.d.x)[g.pick(3)] = 0.0f;
  if (kind == 8) {
    if (g.pick(2)) g.plant_specials(&r.o.x, 8);
    else g.plant_specials(&p.p00.x, 12);
  }
}

// One of the two generators: height-field cells (batch8_cases' patch_case) or general patches.
void any_patch_case(Gen& g, Ray<float>& r, Patch<float>& p) {
  if (g.pick(2)) patch_case(g, r, p);
  else general_patch_case(g, r, p);
}

// A NaN or Inf planted in each of the 20 inputs of one lane of a batch that hits everywhere else
// (a ray down through an interior point of a twisted height-field cell).
template <class Batch, class Twin> void nan_inf_planted_patch(Batch batch, Twin twin) {
  for (int k = 0; k < 20 * 8; ++k) {
    isect::batch8::Rays8 rays;
    isect::batch8::Patches8 pa;
    for (int i = 0; i < 8; ++i) {
      isect::batch8::set_lane(rays, i, {{0.375f, 0.25f, 2.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, INFINITY});
      isect::batch8::set_lane(pa, i, {{0, 0, 0}, {1, 0, 0.25f}, {0, 1, 0.5f}, {1, 1, 0.125f}});
    }
    const int field = k % 20, lane = (k / 20) % 8;
    const float bad = (k / 20) % 2 ? std::numeric_limits<float>::quiet_NaN() : ((k / 40) % 2 ? INFINITY : -INFINITY);
    if (field < 8) (&rays.ox[0])[field * 8 + lane] = bad;
    else (&pa.p00x[0])[(field - 8) * 8 + lane] = bad;
    const auto h = batch(rays, pa);
    const Ray<float> ray = isect::batch8::get_lane(rays, lane);
    const Patch<float> patch = isect::batch8::get_lane(pa, lane);
    const auto want = twin(ray, patch);
    const auto got = isect::batch8::get_lane(h, lane);
    INFO("field " << field << " value " << bad);
    CHECK(same_hit(want, got));
    if (!(field == 7 && bad == INFINITY)) CHECK_FALSE(got.hit);  // only +inf tmax keeps the hit
    CHECK(__builtin_popcount(h.mask | (1u << lane)) == 8);
  }
}

template <class Batched, class Twin> void check_twin(std::uint64_t seed, Batched batched, Twin twin, int min_hits) {
  INFO("simd8 backend: " << isect::simd8::backend_name());
  int hits = 0;
  CHECK(compare_all<Patch<float>, isect::batch8::Patches8>(seed, 20000, any_patch_case, batched, twin, hits) == 0);
  CHECK(hits > min_hits);
  nan_inf_planted_patch(batched, twin);
}

}  // namespace

TEST_CASE("batch8::patch::reshetov: bit-identical to patch::reshetov<float>") {
  check_twin(0x5eed0e01, [](auto& r, auto& p) { return isect::batch8::patch::reshetov(r, p); },
             [](auto& r, auto& p) { return isect::patch::reshetov<float>(r, p); }, 20000);
}

TEST_CASE("batch8::patch::two_triangles: bit-identical to patch::two_triangles<float>") {
  check_twin(0x5eed0e03, [](auto& r, auto& p) { return isect::batch8::patch::two_triangles(r, p); },
             [](auto& r, auto& p) { return isect::patch::two_triangles<float>(r, p); }, 20000);
}

TEST_CASE("batch8::patch::nearest: bit-identical to patch::nearest<float>") {
  check_twin(0x5eed0e05, [](auto& r, auto& p) { return isect::batch8::patch::nearest(r, p); },
             [](auto& r, auto& p) { return isect::patch::nearest<float>(r, p); }, 5000);
}

TEST_CASE("batch8::patch::bilinear_d: bit-identical to patch::bilinear<double>") {
  check_twin(0x5eed0e07, [](auto& r, auto& p) { return isect::batch8::patch::bilinear_d(r, p); },
             [](auto& r, auto& p) { return isect::patch::bilinear<double>(widen(r), widen(p)); }, 8000);
}

TEST_CASE("batch8::patch::reshetov_d: bit-identical to patch::reshetov<double>") {
  check_twin(0x5eed0e09, [](auto& r, auto& p) { return isect::batch8::patch::reshetov_d(r, p); },
             [](auto& r, auto& p) { return isect::patch::reshetov<double>(widen(r), widen(p)); }, 20000);
}

TEST_CASE("batch8::patch::two_triangles_d: bit-identical to patch::two_triangles<double>") {
  check_twin(0x5eed0e0b, [](auto& r, auto& p) { return isect::batch8::patch::two_triangles_d(r, p); },
             [](auto& r, auto& p) { return isect::patch::two_triangles<double>(widen(r), widen(p)); }, 20000);
}

TEST_CASE("batch8::patch::nearest_d: bit-identical to patch::nearest<double>") {
  check_twin(0x5eed0e0d, [](auto& r, auto& p) { return isect::batch8::patch::nearest_d(r, p); },
             [](auto& r, auto& p) { return isect::patch::nearest<double>(widen(r), widen(p)); }, 5000);
}

// The widened lanes the double kernels read are the double twins' input.
TEST_CASE("batch8::get_lane_double(Patches8): the lane's corners widened") {
  isect::batch8::Patches8 pa;
  for (int i = 0; i < 8; ++i)
    isect::batch8::set_lane(pa, i, {{float(i), 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 0x1.000002p0f + float(i)}});
  for (int i = 0; i < 8; ++i) {
    const Patch<double> p = isect::batch8::get_lane_double(pa, i);
    CHECK(p.p00.x == double(i));
    CHECK(p.p11.z == double(0x1.000002p0f + float(i)));
    CHECK(p.p01.y == 7.0);
  }
}
