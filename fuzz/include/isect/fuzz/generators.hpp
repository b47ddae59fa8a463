// isect/fuzz/generators.hpp — seeded, deterministic generators of float32 cases, in families per
// primitive, each aimed at a known source of error. The oracle decides the truth; a generator only
// aims (a ray "at an edge" lands within rounding of the edge, on either side).
//
// Every value is a float32 (drawn or computed in double, then rounded once), so a case written as
// hex floats and read back is bit-identical. Case (seed, index) of a family is a pure function of
// its arguments: no global state, any thread, any shard.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "isect/registry.hpp"
#include "isect/types.hpp"

namespace isect::fuzz {

// The families of a primitive, in their fixed order (the order of the default campaign).
// triangle: random edge vertex far grazing sliver selfhit scale bits
// box:      random parallel edge flat far bits
// sphere:   random far grazing selfhit inside ground bits
// patch:    random grazing edge planar far saddle bits
const std::vector<std::string>& family_names(Primitive p);
int family_index(Primitive p, std::string_view name);  // -1 when unknown
// Triangle `edge` and `vertex`: one ray against a small mesh (a group) whose union is checked.
bool is_group_family(Primitive p, int family);
// `bits`: raw 32-bit patterns; cases with a non-finite input are checked for contracts only.
bool is_bits_family(Primitive p, int family);

// The generators' revision: every generated case changes from one to the next (fuzz/README.md,
// "Families"); tests/fuzz/generators.cpp pins the cases of this one.
constexpr int kGeneratorRevision = 2;

constexpr int kMaxGroup = 12;  // a vertex fan has 4..12 triangles, an edge pair 2

struct TriangleCase {
  Ray<float> ray;
  int count = 1;  // > 1 only for groups
  Triangle<float> tri[kMaxGroup];
};
struct BoxCase { Ray<float> ray; Box<float> box; };
struct SphereCase { Ray<float> ray; Sphere<float> sphere; };
// Patches are height-field cells (p00=(x0,y0,h00), p10=(x1,y0,h10), p01=(x0,y1,h01),
// p11=(x1,y1,h11)), as in the sample suite, with x1 > x0 and y1 > y0 (the domain of every patch
// method, `bilinear` included); `bits` scrambles them.
struct PatchCase { Ray<float> ray; Patch<float> patch; };

// The stream of each case is keyed by (seed, index, family): the same index in two families is
// two unrelated cases.
void generate(int family, std::uint64_t seed, std::uint64_t index, TriangleCase& out);
void generate(int family, std::uint64_t seed, std::uint64_t index, BoxCase& out);
void generate(int family, std::uint64_t seed, std::uint64_t index, SphereCase& out);
void generate(int family, std::uint64_t seed, std::uint64_t index, PatchCase& out);

// A case's id in findings: family name + index, and for a group member a letter a, b, c, ...
std::string case_id(Primitive p, int family, std::uint64_t index, int member = -1);

}  // namespace isect::fuzz
