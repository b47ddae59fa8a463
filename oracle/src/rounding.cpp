#include "rounding.hpp"

#include <cmath>

namespace isect::oracle::detail {
namespace {

// MPFR's exponent range is global state (thread-local in Debian's build); set it for one
// rounding and restore it, so subnormalize sees the target format's range.
struct ExpRange {
  mpfr_exp_t emin, emax;
  ExpRange(mpfr_exp_t lo, mpfr_exp_t hi) : emin(mpfr_get_emin()), emax(mpfr_get_emax()) {
    mpfr_set_emin(lo);
    mpfr_set_emax(hi);
  }
  ~ExpRange() {
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
  }
};

// float: 24-bit significand, values m*2^e with m in [1/2,1): e in [-148, 128].
// double: 53-bit significand, e in [-1073, 1024].
template <class SetFn>
double round_fmt(mpfr_prec_t prec, mpfr_exp_t emin, mpfr_exp_t emax, SetFn set) {
  mpfr_t r;
  mpfr_init2(r, prec);
  double out;
  {
    ExpRange range(emin, emax);
    int inex = set(r);
    inex = mpfr_check_range(r, inex, MPFR_RNDN);
    mpfr_subnormalize(r, inex, MPFR_RNDN);
    out = mpfr_get_d(r, MPFR_RNDN);  // exact: r fits a double
  }
  mpfr_clear(r);
  return out;
}

}  // namespace

float round_to_f32(const mpq_class& q) {
  return static_cast<float>(
      round_fmt(24, -148, 128, [&](mpfr_ptr r) { return mpfr_set_q(r, q.get_mpq_t(), MPFR_RNDN); }));
}
double round_to_f64(const mpq_class& q) {
  return round_fmt(53, -1073, 1024, [&](mpfr_ptr r) { return mpfr_set_q(r, q.get_mpq_t(), MPFR_RNDN); });
}
float round_to_f32(mpfr_srcptr x) {
  return static_cast<float>(round_fmt(24, -148, 128, [&](mpfr_ptr r) { return mpfr_set(r, x, MPFR_RNDN); }));
}
double round_to_f64(mpfr_srcptr x) {
  return round_fmt(53, -1073, 1024, [&](mpfr_ptr r) { return mpfr_set(r, x, MPFR_RNDN); });
}
// The same bits: -0 and +0 compare equal, but an enclosure with ends of both signs does not yet
// know the value's sign.
bool same_f32(mpfr_srcptr lo, mpfr_srcptr hi) {
  const float a = round_to_f32(lo), b = round_to_f32(hi);
  return a == b && std::signbit(a) == std::signbit(b);
}
bool same_f64(mpfr_srcptr lo, mpfr_srcptr hi) {
  const double a = round_to_f64(lo), b = round_to_f64(hi);
  return a == b && std::signbit(a) == std::signbit(b);
}

}  // namespace isect::oracle::detail
