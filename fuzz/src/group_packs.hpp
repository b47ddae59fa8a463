// group_packs.hpp — one ray against a whole triangle group (an edge pair, a vertex fan) through the
// library's one-ray batch kernels (isect/batch8.hpp, isect/batch8_accurate.hpp). Each kernel is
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

}  // namespace isect::fuzz
