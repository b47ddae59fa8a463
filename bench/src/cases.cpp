// The benchmark's case sets: the fuzz generators' families (random first), flattened to pairs.
#include <stdexcept>

#include "internal.hpp"
#include "isect/fuzz/generators.hpp"

namespace isect::bench {

std::vector<std::string> families_of(Primitive p) {
  std::vector<std::string> f = fuzz::family_names(p);
  if (p == Primitive::triangle) f.insert(f.begin() + 1, {kOneRayFamily, kOneRayFamily8});  // after random, their source
  return f;
}

std::size_t one_ray_group(const std::string& family) {
  if (family == kOneRayFamily) return kOneRayGroup;
  if (family == kOneRayFamily8) return 8;
  return 0;
}

namespace {
int family_or_throw(Primitive p, const std::string& family) {
  const int f = fuzz::family_index(p, family);
  if (f < 0) throw std::invalid_argument(std::string("unknown ") + primitive_name(p) + " family `" + family + "`");
  return f;
}
std::size_t round8(std::size_t n) { return std::max<std::size_t>(8, n / 8 * 8); }
}  // namespace

TriangleSet triangle_set(const std::string& family, std::size_t n, std::uint64_t seed) {
  const int f = family_or_throw(Primitive::triangle, family);
  n = round8(n);
  TriangleSet s;
  s.family = family;
  for (std::uint64_t i = 0; s.rays.size() < n; ++i) {
    fuzz::TriangleCase c;
    fuzz::generate(f, seed, i, c);
    for (int k = 0; k < c.count && s.rays.size() < n; ++k) {  // a group: one pair per member
      s.rays.push_back(c.ray);
      s.shapes.push_back(c.tri[k]);
    }
  }
  s.pack();
  return s;
}

TriangleSet triangle_one_ray_set(std::size_t group, std::size_t n, std::uint64_t seed) {
  n = std::max<std::size_t>(group, n / group * group);
  TriangleSet s = triangle_set("random", n, seed);
  s.family = "random_1x" + std::to_string(group);
  for (std::size_t i = 0; i < s.size(); ++i) s.rays[i] = s.rays[i / group * group];
  s.pack();
  return s;
}

template <class Set, class Case, class Get>
Set simple_set(Primitive p, const std::string& family, std::size_t n, std::uint64_t seed, Get get) {
  const int f = family_or_throw(p, family);
  n = round8(n);
  Set s;
  s.family = family;
  for (std::uint64_t i = 0; s.rays.size() < n; ++i) {
    Case c;
    fuzz::generate(f, seed, i, c);
    s.rays.push_back(c.ray);
    s.shapes.push_back(get(c));
  }
  s.pack();
  return s;
}

BoxSet box_set(const std::string& family, std::size_t n, std::uint64_t seed) {
  return simple_set<BoxSet, fuzz::BoxCase>(Primitive::box, family, n, seed, [](auto& c) { return c.box; });
}
SphereSet sphere_set(const std::string& family, std::size_t n, std::uint64_t seed) {
  return simple_set<SphereSet, fuzz::SphereCase>(Primitive::sphere, family, n, seed, [](auto& c) { return c.sphere; });
}
PatchSet patch_set(const std::string& family, std::size_t n, std::uint64_t seed) {
  return simple_set<PatchSet, fuzz::PatchCase>(Primitive::patch, family, n, seed, [](auto& c) { return c.patch; });
}

}  // namespace isect::bench
