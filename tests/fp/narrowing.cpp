// GCC 12.2's SLP vectorizer (on at -O2 and -O3) can drop the double->float rounding of a value
// that is stored in a float and later widened back to double: the "float" then holds the
// unrounded double. The project builds with -fno-tree-slp-vectorize; this test would catch a
// build that loses it. The shape below is the minimal repro found while writing the box/sphere tests.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>

namespace {
struct V {
  float x, y, z;
  float& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
};
struct D { double x, y, z; };
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double a, double b) { return a + (b - a) * double(next() >> 11) * 0x1p-53; }
  float f(double a, double b) { return float(uniform(a, b)); }
};
__attribute__((noinline)) bool is_float_valued(const D& d) {
  return double(float(d.x)) == d.x && double(float(d.y)) == d.y && double(float(d.z)) == d.z;
}
}  // namespace

TEST_CASE("build: a float stored from a double stays rounded when widened again", "[fp]") {
  Rng g{42};
  for (int n = 0; n < 100; ++n) {
    V o;
    for (int i = 0; i < 3; ++i) o[i] = g.f(-8, 8);
    D d{o.x, o.y, o.z};
    INFO("draw " << n);
    REQUIRE(is_float_valued(d));
  }
}
