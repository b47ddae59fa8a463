// isect/fuzz/rng.hpp — a counter-based random stream: every draw is a pure function of
// (seed, case index, stream, draw number), so shards, threads and reruns see the same cases.
//
// The key is SplitMix64 of the triple; draw n is SplitMix64's output at position n of the stream
// that starts at the key (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014). No state is shared between cases, so case k can be generated on its own.
#pragma once

#include <cstdint>

#include "isect/fuzz/detmath.hpp"

namespace isect::fuzz {

constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  constexpr Rng(std::uint64_t seed, std::uint64_t index, std::uint64_t stream)
      : key_(splitmix64(seed ^ splitmix64(index ^ splitmix64(stream * 0xd1b54a32d192ed03ull)))) {}

  constexpr std::uint64_t next() { return splitmix64(key_ + (ctr_++) * 0x9e3779b97f4a7c15ull); }
  // Draw i ahead without taking it (peek(0) is what next() returns next); skip(n) takes n draws.
  // For branch-free consumers whose number of draws depends on the draws.
  constexpr std::uint64_t peek(std::uint64_t i) const { return splitmix64(key_ + (ctr_ + i) * 0x9e3779b97f4a7c15ull); }
  constexpr void skip(std::uint64_t n) { ctr_ += n; }
  constexpr std::uint32_t bits32() { return std::uint32_t(next() >> 32); }
  // Uniform in [0, 1) with 53 random bits (through int64: one instruction, the same value).
  static double unit_of(std::uint64_t draw) { return double(std::int64_t(draw >> 11)) * 0x1p-53; }
  double unit() { return unit_of(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // Uniform integer in [lo, hi] (inclusive). The modulo bias is below 2^-32 for small ranges.
  static int range_of(std::uint64_t draw, int lo, int hi) { return lo + int(draw % std::uint64_t(hi - lo + 1)); }
  int range(int lo, int hi) { return range_of(next(), lo, hi); }
  bool coin(double p = 0.5) { return unit() < p; }
  double sign() { return (next() >> 63) ? -1.0 : 1.0; }
  // 10^uniform(a, b) for -10 <= a < b <= 10: log-uniform magnitudes in [10^a, 10^b], both
  // inclusive (detmath::ten_to's values, the doubles nearest for integer a and b: ten_to is exact
  // at integers and does not cross them). log10_of(u, a, b) is the value for unit draw u.
  static double log10_of(double u, double a, double b) { return detmath::ten_to(a + (b - a) * u); }
  double log10_uniform(double a, double b) { return log10_of(unit(), a, b); }
  std::uint64_t draws() const { return ctr_; }

 private:
  std::uint64_t key_;
  std::uint64_t ctr_ = 0;
};

}  // namespace isect::fuzz
