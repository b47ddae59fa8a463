// group_packs.hpp — one ray against a whole triangle group (an edge pair, a vertex fan), and eight
// single-shape cases side by side, through the library's batch kernels (isect/batch8.hpp, isect/batch8_accurate.hpp). Each kernel is
// bit-identical to its scalar twin, the registry's float method of the same name (hit flag and t,
// a miss's t included; tests/intersect/batch8*.cpp), so a campaign that takes a group's answers
// from a pack counts and writes exactly what the scalar calls give, in fewer instructions.
#pragma once

#include <cstring>
#include <string_view>

#include "isect/types.hpp"

namespace isect::fuzz {

constexpr int kLanes = 8;

// Eight (ray, shape) pairs in batch8's structure-of-arrays layout (a Rays8, then the shape's
// pack: Triangles8, Boxes8, Spheres8 or Patches8), built once and read by every twin: built per
// twin, the packs cost more than some kernels.
template <class Shape> constexpr int kShapeFloats = int(sizeof(Shape) / sizeof(float));
template <class Shape> struct alignas(32) Pairs8 {
  float ray[8 * kLanes];
  float shape[kShapeFloats<Shape> * kLanes];
  // The pairs' double-word plane t (batch8::PlaneT8), computed by the first twin that reads it
  // (the accurate double triangle rows share it).
  mutable double plane[kLanes];
  mutable bool has_plane = false;
};
static_assert(sizeof(Ray<float>) == 8 * sizeof(float), "o, d, tmin, tmax");
// Lane i of p is (rays[i], shapes[i]) for i < n; the unused lanes repeat the first pair (answers
// dropped).
template <class Shape> inline void set_pairs(Pairs8<Shape>& p, const Ray<float>* rays, const Shape* shapes, int n) {
  constexpr int K = kShapeFloats<Shape>;
  p.has_plane = false;
  for (int i = 0; i < kLanes; ++i) {
    const int j = i < n ? i : 0;
    float r[8], s[K];
    std::memcpy(r, &rays[j], sizeof r);
    std::memcpy(s, &shapes[j], sizeof s);
    for (int f = 0; f < 8; ++f) p.ray[f * kLanes + i] = r[f];
    for (int f = 0; f < K; ++f) p.shape[f * kLanes + i] = s[f];
  }
}

// A triangle group (an edge pair, a vertex fan: n <= 16 members) against its one ray: the members
// in packs of eight, each with the ray in every lane. Built once per group by set_group.
struct TriangleGroup8 {
  Ray<float> ray;
  int n = 0;
  Pairs8<Triangle<float>> pack[2];
};
inline void set_group(TriangleGroup8& g, const Ray<float>& ray, const Triangle<float>* tri, int n) {
  g.ray = ray;
  g.n = n;
  const Ray<float> rays[1] = {ray};
  for (int base = 0, k = 0; base < n; base += kLanes, ++k) {
    const int m = n - base < kLanes ? n - base : kLanes;
    set_pairs(g.pack[k], rays, tri + base, m);
    for (int i = 1; i < kLanes; ++i)
      for (int f = 0; f < 8; ++f) g.pack[k].ray[f * kLanes + i] = g.pack[k].ray[f * kLanes];
  }
}

// Answers of one float method for the group's ray against its members: hit[j] and t[j].
// TrianglePackFn64: the same for the registry's double method on the widened ray and triangles.
using TrianglePackFn = void (*)(const TriangleGroup8& g, bool* hit, float* t);
using TrianglePackFn64 = void (*)(const TriangleGroup8& g, bool* hit, double* t);

// The pack twin of the registry's float (double) triangle method `name`, or nullptr when it has none.
TrianglePackFn triangle_pack_f32(std::string_view name);
TrianglePackFn64 triangle_pack_f64(std::string_view name);

// Answers of one float method for n <= 8 different (ray, shape) pairs at once (eight cases of a
// campaign) through the library's eight-pair kernels (Rays8 layout), each bit-identical to its
// scalar twin, the registry's float method of the same name: hit[i] and t[i]. LanesFn64: the same
// for the registry's double method on the widened pairs (batch8_double.hpp).
template <class Shape> using LanesFn = void (*)(const Pairs8<Shape>& p, int n, bool* hit, float* t);
template <class Shape> using LanesFn64 = void (*)(const Pairs8<Shape>& p, int n, bool* hit, double* t);

// The lanes twin of the registry's float method `name` of each primitive, or nullptr.
LanesFn<Triangle<float>> triangle_lanes_f32(std::string_view name);
LanesFn<Box<float>> box_lanes_f32(std::string_view name);
LanesFn<Sphere<float>> sphere_lanes_f32(std::string_view name);
LanesFn<Patch<float>> patch_lanes_f32(std::string_view name);
// The double lanes twin of the registry's double triangle method `name`, or nullptr.
LanesFn64<Triangle<float>> triangle_lanes_f64(std::string_view name);

}  // namespace isect::fuzz
