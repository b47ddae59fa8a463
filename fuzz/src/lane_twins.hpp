// lane_twins.hpp — a campaign's (ray, shape) pairs eight at a time (single-shape cases and the
// members of triangle groups alike) through the library's eight-pair batch kernels (isect/batch8.hpp,
// batch8_accurate.hpp, batch8_double.hpp, batch8_patch.hpp). Each kernel is bit-identical to its
// scalar twin, the registry method of the same name and precision (hit flag and t, a miss's t included;
// tests/intersect/batch8*.cpp), so a campaign that takes its answers from the lanes counts and
// writes exactly what the scalar calls give, in fewer instructions.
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
  // The pairs as batch8's objects (a Rays8 and the shape pack, of ray's and shape's bytes), made
  // once by the first twin (lane_twins.cpp): the twins read them in place.
  alignas(32) mutable unsigned char packed[sizeof ray + sizeof shape];
  mutable bool has_packed = false;
};
static_assert(sizeof(Ray<float>) == 8 * sizeof(float), "o, d, tmin, tmax");
// Lane i of p is (ray, shape). Pairs set lane by lane are finished with end_pairs.
template <class Shape> inline void set_pair(Pairs8<Shape>& p, int i, const Ray<float>& ray, const Shape& shape) {
  constexpr int K = kShapeFloats<Shape>;
  float r[8], s[K];
  std::memcpy(r, &ray, sizeof r);
  std::memcpy(s, &shape, sizeof s);
  for (int f = 0; f < 8; ++f) p.ray[f * kLanes + i] = r[f];
  for (int f = 0; f < K; ++f) p.shape[f * kLanes + i] = s[f];
}
// Lanes 0..n-1 set (n >= 1): the unused lanes repeat the first pair (answers dropped), and the
// values the twins derive from the pairs are to be made anew.
template <class Shape> inline void end_pairs(Pairs8<Shape>& p, int n) {
  constexpr int K = kShapeFloats<Shape>;
  p.has_plane = false;
  p.has_packed = false;
  for (int i = n; i < kLanes; ++i) {
    for (int f = 0; f < 8; ++f) p.ray[f * kLanes + i] = p.ray[f * kLanes];
    for (int f = 0; f < K; ++f) p.shape[f * kLanes + i] = p.shape[f * kLanes];
  }
}
// Lane i of p is (rays[i], shapes[i]) for i < n; the unused lanes repeat the first pair.
template <class Shape> inline void set_pairs(Pairs8<Shape>& p, const Ray<float>* rays, const Shape* shapes, int n) {
  for (int i = 0; i < n; ++i) set_pair(p, i, rays[i], shapes[i]);
  end_pairs(p, n);
}

// Answers of one float method for n <= 8 different (ray, shape) pairs at once (the (case, member)
// pairs of a campaign's batch) through the library's eight-pair kernels (Rays8 layout), each bit-identical to its
// scalar twin, the registry's float method of the same name: bit i of hits (the kernel's mask; the
// bits from n on are 0) and t[i]. LanesFn64: the same for the registry's double method on the
// widened pairs (batch8_double.hpp, batch8_patch.hpp).
template <class Shape> using LanesFn = void (*)(const Pairs8<Shape>& p, int n, unsigned& hits, float* t);
template <class Shape> using LanesFn64 = void (*)(const Pairs8<Shape>& p, int n, unsigned& hits, double* t);

// The lanes twin of the registry's float method `name` of each primitive, or nullptr.
LanesFn<Triangle<float>> triangle_lanes_f32(std::string_view name);
LanesFn<Box<float>> box_lanes_f32(std::string_view name);
LanesFn<Sphere<float>> sphere_lanes_f32(std::string_view name);
LanesFn<Patch<float>> patch_lanes_f32(std::string_view name);
// The double lanes twin of the registry's double triangle or patch method `name`, or nullptr.
LanesFn64<Triangle<float>> triangle_lanes_f64(std::string_view name);
LanesFn64<Patch<float>> patch_lanes_f64(std::string_view name);

}  // namespace isect::fuzz
