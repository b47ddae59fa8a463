// The correct rounding of an irrational root (oracle/src/quadratic.hpp, Field::round32/round64,
// Ziv's loop) when the value lies so close to 0 that a first enclosure has ends of both signs, both
// rounding to a zero: -0 and +0 compare equal, so such an enclosure must still be refined until the
// sign is known. The value here is 2^-100 (sqrt 3 - q) with q = floor(sqrt 3 * 2^700) / 2^700,
// positive and below 2^-800: float32 +0, a normal double; its negation float32 -0.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cmath>

#include "../../oracle/src/quadratic.hpp"
#include "../../oracle/src/rounding.hpp"

namespace detail = isect::oracle::detail;

TEST_CASE("Ziv rounding: a root within 2^-800 of 0 rounds with its own sign", "[oracle]") {
  const detail::Field F(mpq_class(3));
  mpz_class q;
  const mpz_class three_2_1400 = mpz_class(3) << 1400;
  mpz_sqrt(q.get_mpz_t(), three_2_1400.get_mpz_t());  // floor(sqrt(3) 2^700)
  mpq_class s(1), p(q);
  s.get_den() <<= 100;  // 2^-100
  p.get_den() <<= 800;  // q / 2^700 * 2^-100
  s.canonicalize();
  p.canonicalize();
  const detail::QExt t = F.make(-p, s);  // 2^-100 (sqrt 3 - q / 2^700) > 0
  REQUIRE(F.sign(t) > 0);
  const float t32 = F.round32(t);
  CHECK(t32 == 0.0f);
  CHECK_FALSE(std::signbit(t32));
  const double t64 = F.round64(t);
  CHECK(t64 > 0x1p-900);
  CHECK(t64 < 0x1p-800);
  const detail::QExt n = F.neg(t);
  REQUIRE(F.sign(n) < 0);
  const float n32 = F.round32(n);
  CHECK(n32 == 0.0f);
  CHECK(std::signbit(n32));
  CHECK(F.round64(n) == -t64);
}

TEST_CASE("same_f32, same_f64: ends that round to zeros of both signs are not the same", "[oracle]") {
  mpfr_t lo, hi;
  mpfr_init2(lo, 64);
  mpfr_init2(hi, 64);
  mpfr_set_d(lo, -0x1p-300, MPFR_RNDN);
  mpfr_set_d(hi, 0x1p-300, MPFR_RNDN);
  CHECK_FALSE(detail::same_f32(lo, hi));
  mpfr_set_d(lo, 0x1p-300, MPFR_RNDN);
  CHECK(detail::same_f32(lo, hi));  // both +0
  mpfr_set_d(lo, -0x1p-300, MPFR_RNDN);
  mpfr_div_2ui(lo, lo, 800, MPFR_RNDN);  // -2^-1100
  mpfr_div_2ui(hi, hi, 800, MPFR_RNDN);  // 2^-1100
  CHECK_FALSE(detail::same_f64(lo, hi));
  mpfr_clear(lo);
  mpfr_clear(hi);
}
