// isect/registry.hpp — the one table of every routine: {primitive, name, description, contract,
// float function, double function}. The CLI lists it, eval and campaigns loop over it, benchmarks
// time it, tests assert its contract flags and the tracer picks from it.
// Adding a method is one header plus one line in intersect/src/registry_<primitive>.cpp.
#pragma once

#include <cstddef>
#include <string_view>

#include "isect/types.hpp"

namespace isect {

enum class Primitive { triangle, box, sphere, patch };

inline const char* primitive_name(Primitive p) {
  switch (p) {
    case Primitive::triangle: return "triangle";
    case Primitive::box: return "box";
    case Primitive::sphere: return "sphere";
    case Primitive::patch: return "patch";
  }
  return "?";
}

// Contract flags: properties a method promises and that tests and campaigns hold it to.
enum Contract : unsigned {
  kContractNone = 0,
  kWatertight = 1u << 0,     // a ray through a shared edge or vertex hits at least one triangle
  kConservative = 1u << 1,   // never a false miss (a box hit whenever the exact answer hits)
  kExactShape = 1u << 2,     // intersects the true shape (not an approximation such as `nearest`)
  kNoNaN = 1u << 3,          // NaN/Inf input is a miss and a hit's t is finite in [tmin, tmax]
  kCertifiedT = 1u << 4,     // a hit's t is within 1 ULP of the correctly rounded t (proved per call;
                             // the method's contract names the rare cases it cannot prove)
};

struct MethodInfo {
  Primitive primitive;
  const char* name;
  const char* description;
  unsigned contract;
};

template <class Fn32, class Fn64> struct MethodEntry {
  MethodInfo info;
  Fn32 f32;
  Fn64 f64;
};

using TriangleMethod = MethodEntry<TriangleFn<float>, TriangleFn<double>>;
using BoxMethod = MethodEntry<BoxFn<float>, BoxFn<double>>;
using SphereMethod = MethodEntry<SphereFn<float>, SphereFn<double>>;
using PatchMethod = MethodEntry<PatchFn<float>, PatchFn<double>>;

// A contiguous, immutable view of one primitive's methods (C++17: no std::span in public headers).
template <class M> struct MethodList {
  const M* first = nullptr;
  std::size_t count = 0;
  const M* begin() const { return first; }
  const M* end() const { return first + count; }
  std::size_t size() const { return count; }
  const M& operator[](std::size_t i) const { return first[i]; }
  const M* find(std::string_view name) const {
    for (const M& m : *this)
      if (name == m.info.name) return &m;
    return nullptr;
  }
};

MethodList<TriangleMethod> triangle_methods();
MethodList<BoxMethod> box_methods();
MethodList<SphereMethod> sphere_methods();
MethodList<PatchMethod> patch_methods();

// Every method of one primitive (or of all, in table order) as plain info records.
std::size_t method_count(Primitive p);
const MethodInfo& method_info(Primitive p, std::size_t i);

}  // namespace isect
