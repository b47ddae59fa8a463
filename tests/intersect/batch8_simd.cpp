// Tests of isect/simd8.hpp's 4-lane types (f4, m4, d4, md4) and the 8-lane doubles built on them:
// every operation lane by lane against the scalar operation, NaN, infinities, signed zeros and
// subnormals included. Compiled twice, like batch8.cpp: portable (test_intersect) and AVX2
// (test_batch8_avx2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "isect/fp.hpp"
#include "isect/simd8.hpp"

namespace {

namespace s8 = isect::simd8;

// The same bits, or both NaN: which NaN an operation with two NaN operands returns is not fixed
// (compilers may swap the operands of + and *), and the kernels never report a NaN.
template <class T> bool same(T a, T b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

template <class T> T pick(std::mt19937_64& g) {
  static const T special[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                              -std::numeric_limits<T>::infinity(), T(0), -T(0), std::numeric_limits<T>::denorm_min(),
                              std::numeric_limits<T>::max(), T(1), T(-1)};
  if (g() % 4 == 0) return special[g() % (sizeof special / sizeof special[0])];
  return T(std::ldexp(std::uniform_real_distribution<double>(-1, 1)(g), int(g() % 40) - 20));
}

}  // namespace

TEST_CASE("simd8 f4 and d4: every operation lane by lane as the scalar one") {
  INFO("simd8 backend: " << s8::backend_name());
  std::mt19937_64 g(0x5104);
  for (int it = 0; it < 4000; ++it) {
    float a[4], b[4], c[4];
    for (int i = 0; i < 4; ++i) { a[i] = pick<float>(g); b[i] = pick<float>(g); c[i] = pick<float>(g); }
    const s8::f4 va = s8::load4(a), vb = s8::load4(b), vc = s8::load4(c);
    float r[4];
    auto check_f = [&](s8::f4 v, auto op) {
      s8::store(r, v);
      for (int i = 0; i < 4; ++i) CHECK(same(r[i], op(a[i], b[i], c[i])));
    };
    check_f(va + vb, [](float x, float y, float) { return x + y; });
    check_f(va - vb, [](float x, float y, float) { return x - y; });
    check_f(va * vb, [](float x, float y, float) { return x * y; });
    check_f(va / vb, [](float x, float y, float) { return x / y; });
    check_f(-va, [](float x, float, float) { return -x; });
    check_f(s8::sqrt(va), [](float x, float, float) { return std::sqrt(x); });
    check_f(s8::abs(va), [](float x, float, float) { return std::fabs(x); });
    check_f(s8::min(va, vb), [](float x, float y, float) { return x < y ? x : y; });
    check_f(s8::max(va, vb), [](float x, float y, float) { return x > y ? x : y; });
    const s8::m4 lt = va < vb, le = va <= vb, eq = va == vb, ne = va != vb;
    unsigned want_lt = 0, want_le = 0, want_eq = 0, want_ne = 0, want_and = 0;
    for (int i = 0; i < 4; ++i) {
      want_lt |= unsigned(a[i] < b[i]) << i;
      want_le |= unsigned(a[i] <= b[i]) << i;
      want_eq |= unsigned(a[i] == b[i]) << i;
      want_ne |= unsigned(a[i] != b[i]) << i;
      want_and |= unsigned(a[i] < b[i] && !(a[i] == b[i])) << i;
    }
    CHECK(s8::bits(lt) == want_lt);
    CHECK(s8::bits(le) == want_le);
    CHECK(s8::bits(eq) == want_eq);
    CHECK(s8::bits(ne) == want_ne);
    CHECK(s8::bits(s8::andnot(eq, lt)) == want_and);
    CHECK(s8::bits(lt | eq) == (want_lt | want_eq));
    CHECK(s8::any(lt) == (want_lt != 0));
    s8::store(r, s8::select(lt, va, vb));
    for (int i = 0; i < 4; ++i) CHECK(same(r[i], a[i] < b[i] ? b[i] : a[i]));
    s8::store(r, s8::keep(lt, va));
    for (int i = 0; i < 4; ++i) CHECK(same(r[i], a[i] < b[i] ? a[i] : 0.0f));
    // 4 doubles: converted exactly, rounded back to nearest; the double operations and masks.
    const s8::d4 da = s8::to_double(va), db = s8::to_double(vb), dc = s8::to_double(vc);
    s8::store(r, s8::to_float(da * db + dc));
    for (int i = 0; i < 4; ++i) CHECK(same(r[i], float(double(a[i]) * double(b[i]) + double(c[i]))));
    s8::store(r, s8::to_float(s8::fma(da, db, dc)));
    for (int i = 0; i < 4; ++i) CHECK(same(r[i], float(std::fma(double(a[i]), double(b[i]), double(c[i])))));
    s8::store(r, s8::to_float(s8::copysign(s8::sqrt(s8::abs(da)), db)));
    for (int i = 0; i < 4; ++i) CHECK(same(r[i], float(std::copysign(std::sqrt(std::fabs(double(a[i]))), double(b[i])))));
    CHECK(s8::bits(da < db) == want_lt);
    CHECK(s8::bits(s8::to_float(da < db)) == want_lt);
    CHECK(s8::bits(s8::to_double(lt)) == want_lt);
    CHECK(s8::any(da < db) == (want_lt != 0));
  }
}

TEST_CASE("simd8 d8: halves, conversions and masks agree with the 4-lane types") {
  std::mt19937_64 g(0x5108);
  for (int it = 0; it < 2000; ++it) {
    float a[8], b[8], r[8];
    for (int i = 0; i < 8; ++i) { a[i] = pick<float>(g); b[i] = pick<float>(g); }
    const s8::f8 va = s8::load(a), vb = s8::load(b);
    float lo[4], hi[4];
    s8::store(lo, s8::low(va));
    s8::store(hi, s8::high(va));
    for (int i = 0; i < 4; ++i) {
      CHECK(same(lo[i], a[i]));
      CHECK(same(hi[i], a[i + 4]));
    }
    s8::store(r, s8::combine(s8::low(vb), s8::high(va)));
    for (int i = 0; i < 4; ++i) {
      CHECK(same(r[i], b[i]));
      CHECK(same(r[i + 4], a[i + 4]));
    }
    const s8::d8 d = s8::to_double(va) / s8::to_double(vb);
    s8::store(r, s8::to_float(d));
    unsigned want = 0;
    for (int i = 0; i < 8; ++i) {
      CHECK(same(r[i], float(double(a[i]) / double(b[i]))));
      want |= unsigned(a[i] < b[i]) << i;
    }
    CHECK(s8::bits(s8::to_double(va) < s8::to_double(vb)) == want);
    CHECK(s8::bits(s8::to_float(s8::to_double(va) < s8::to_double(vb))) == want);
    CHECK(s8::bits(s8::to_double(va < vb)) == want);
    CHECK(s8::bits(s8::Native::half<1>(s8::to_double(va)) < s8::Native::half<1>(s8::to_double(vb))) == (want >> 4));
  }
}
