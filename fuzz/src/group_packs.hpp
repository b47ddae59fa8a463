// group_packs.hpp — one ray against a whole triangle group (an edge pair, a vertex fan), and eight
// single-shape cases side by side, through the library's batch kernels (isect/batch8.hpp, isect/batch8_accurate.hpp). Each kernel is
// bit-identical to its scalar twin, the registry's float method of the same name (hit flag and t,
// a miss's t included; tests/intersect/batch8*.cpp), so a campaign that takes a group's answers
// from a pack counts and writes exactly what the scalar calls give, in fewer instructions.
#pragma once

#include <string_view>

#include "isect/types.hpp"

namespace isect::fuzz {

// Answers of one float method for `ray` against tri[0..n-1] (n <= 16): hit[j] and t[j].
using TrianglePackFn = void (*)(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, float* t);

// The pack twin of the registry's float triangle method `name`, or nullptr when it has none.
TrianglePackFn triangle_pack_f32(std::string_view name);
// The same for the registry's double method `name` on the widened ray and triangles.
using TrianglePackFn64 = void (*)(const Ray<float>& ray, const Triangle<float>* tri, int n, bool* hit, double* t);
TrianglePackFn64 triangle_pack_f64(std::string_view name);

// Answers of one float method for n <= 8 different (ray, shape) pairs at once (eight cases of a
// campaign) through the library's eight-pair kernels (Rays8 layout), each bit-identical to its
// scalar twin, the registry's float method of the same name: hit[i] and t[i]. LanesFn64: the same
// for the registry's double method on the widened pairs (batch8_double.hpp).
template <class Shape> using LanesFn = void (*)(const Ray<float>* rays, const Shape* shapes, int n, bool* hit, float* t);
template <class Shape> using LanesFn64 = void (*)(const Ray<float>* rays, const Shape* shapes, int n, bool* hit, double* t);
constexpr int kLanes = 8;

// The lanes twin of the registry's float method `name` of each primitive, or nullptr.
LanesFn<Triangle<float>> triangle_lanes_f32(std::string_view name);
LanesFn<Box<float>> box_lanes_f32(std::string_view name);
LanesFn<Sphere<float>> sphere_lanes_f32(std::string_view name);
LanesFn<Patch<float>> patch_lanes_f32(std::string_view name);
// The double lanes twin of the registry's double triangle method `name`, or nullptr.
LanesFn64<Triangle<float>> triangle_lanes_f64(std::string_view name);

}  // namespace isect::fuzz
