// fuzz/targets/contracts.hpp — what the libFuzzer targets assert: only the documented contracts.
//   * no crash, no undefined behaviour (the sanitizers decide);
//   * a hit has a t that is not NaN, finite, and inside [tmin, tmax] (types.hpp);
//   * kNoNaN methods miss every input the oracle calls `invalid` (NaN/Inf input, zero direction);
//   * kConservative methods (box slab_robust) never miss what the oracle hits;
//   (the last two: oracle::breaks_contract, the verdict the campaigns and the report count by);
//   * kWatertight methods (triangle watertight) hit at least one of two triangles sharing an edge
//     when the exact hit is near that edge and well away from the other edges (their header's
//     guarantee; near a lone pair's vertices or on slivers it does not apply).
// Input bytes are float32 bit patterns, 4 bytes each, little-endian, in case-file column order;
// missing bytes read as 0. A violation prints the case as hex floats and aborts.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "isect/fp.hpp"
#include "isect/oracle.hpp"
#include "isect/registry.hpp"
#include "isect/verdict.hpp"

namespace isect::fuzz_target {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;
  float next() {
    std::uint32_t u = 0;
    for (int k = 0; k < 4; ++k, ++pos)
      if (pos < size) u |= std::uint32_t(data[pos]) << (8 * k);
    return bits_float(u);
  }
  std::uint8_t byte() { return pos < size ? data[pos++] : 0; }
};

inline Ray<float> read_ray(Bytes& b) {
  Ray<float> r;
  r.o = {b.next(), b.next(), b.next()};
  r.d = {b.next(), b.next(), b.next()};
  r.tmin = b.next();
  r.tmax = b.next();
  return r;
}

inline Ray<double> widen(const Ray<float>& r) {
  return {vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
}

[[noreturn]] inline void violation(const char* what, const char* method, const char* prec,
                                   const float* v, int n) {
  std::fprintf(stderr, "CONTRACT VIOLATION: %s: %s %s\ncase:", what, method, prec);
  for (int i = 0; i < n; ++i) std::fprintf(stderr, "%s%a", i ? "," : "", double(v[i]));
  std::fprintf(stderr, "\n");
  std::abort();
}

// The contracts every method of every primitive keeps, for one answer: a hit's t, then the
// verdict's contract rule (isect/verdict.hpp, as the campaigns and `isect report suites` count).
template <class Hit>
inline void check_common(const MethodInfo& info, const char* prec, const Hit& h, const Ray<float>& ray,
                         const oracle::Answer& exact, const float* v, int n) {
  if (h.hit) {
    const double t = double(h.t);
    if (std::isnan(t)) violation("NaN t on a hit", info.name, prec, v, n);
    if (!std::isfinite(t)) violation("non-finite t on a hit", info.name, prec, v, n);
    if (!(t >= double(ray.tmin) && t <= double(ray.tmax))) violation("t outside [tmin, tmax]", info.name, prec, v, n);
  }
  const oracle::Verdict verdict = oracle::verdict(h.hit, exact.cls, info.contract);
  if (!oracle::breaks_contract(verdict, exact.cls, info.contract)) return;
  if (verdict == oracle::Verdict::false_hit)
    violation("a hit on invalid (NaN/Inf/zero-direction) input", info.name, prec, v, n);
  violation("a conservative method misses an exact hit", info.name, prec, v, n);
}

}  // namespace isect::fuzz_target
