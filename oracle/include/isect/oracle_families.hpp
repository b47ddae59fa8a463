// isect/oracle_families.hpp — seeded case families for the oracle: random shapes and rays built
// exactly through edges, vertices and tangents. The oracle's tests and `isect bench oracle` use them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "isect/types.hpp"

namespace isect::oracle {

// The case families (float32 inputs from a seeded RNG; the same seed gives the same cases):
//   random    shapes in [-1,1]^3, origins in [-3,3]^3 aimed at points near the shape
//   edges     rays exactly through a point of an edge (triangle, patch) or a box edge, half of them
//             moved by one ulp
//   vertices  rays exactly through a vertex / box corner, half of them moved by one ulp
//   grazing   rays (nearly or exactly) parallel to the triangle's plane, in a box face's plane,
//             along a patch
//   tangent   (sphere) rays exactly tangent, half of them moved by one ulp
std::vector<std::string> case_families(const std::string& primitive);

struct TriangleCase { Ray<float> ray; Triangle<float> tri; };
struct BoxCase { Ray<float> ray; Box<float> box; };
struct SphereCase { Ray<float> ray; Sphere<float> sphere; };
struct PatchCase { Ray<float> ray; Patch<float> patch; };
// Throw std::invalid_argument for a family the primitive does not have.
std::vector<TriangleCase> make_triangle_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<BoxCase> make_box_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<SphereCase> make_sphere_cases(const std::string& family, std::size_t n, std::uint64_t seed);
std::vector<PatchCase> make_patch_cases(const std::string& family, std::size_t n, std::uint64_t seed);

}  // namespace isect::oracle
