// oracle/src/expansion.hpp — exact arithmetic on sums of doubles (Shewchuk 1997, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", DCG 18), for the
// oracle's exact double stages (docs/oracle-filter.md, "The exact stage"). Private to oracle/src.
//
// An Expansion is a sum of non-overlapping, non-zero doubles in increasing magnitude; its value is
// exact and its sign is the sign of its largest component. The error-free transformations below
// are exact in round-to-nearest double arithmetic as long as nothing overflows and no product's
// error term falls below 2^-969 (Dekker's product needs that; -ffp-contract=off keeps every
// operation as written). The oracle's inputs are float32, so every value formed from them lies far
// inside those limits: the stages' products are between 2^-900 and 2^800 in magnitude or exactly
// zero (docs/oracle-filter.md, "The exact stage").
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "filter.hpp"

namespace isect::oracle::detail {

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}
// |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}
// Veltkamp's split: a = hi + lo, each with at most 26 significant bits (|a| < 2^996).
inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  hi = c - (c - a);
  lo = a - hi;
}
// Dekker's product: p + e == a b exactly.
inline void two_prod(double a, double b, double& p, double& e) {
  p = a * b;
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

// Capacity N: an operation whose result would need more components sets `full` and keeps a wrong
// value, which the caller must then not use (the oracle falls back to its GMP path). Inputs far
// apart in magnitude (2^100 next to 2^-100) make long expansions; ordinary ones need a few.
template <int N> struct Expansion {
  static_assert(N >= 2, "room for at least two components");
  double c[N];
  int n = 0;
  bool full = false;

  Expansion() = default;
  explicit Expansion(double x) {
    if (x != 0) c[n++] = x;
  }
  static Expansion sum(double a, double b) {  // a + b
    Expansion r;
    double s, e;
    two_sum(a, b, s, e);
    if (e != 0) r.c[r.n++] = e;
    if (s != 0) r.c[r.n++] = s;
    return r;
  }
  static Expansion product(double a, double b) {  // a b
    Expansion r;
    double p, e;
    two_prod(a, b, p, e);
    if (e != 0) r.c[r.n++] = e;
    if (p != 0) r.c[r.n++] = p;
    return r;
  }

  int sign() const { return n == 0 ? 0 : (c[n - 1] > 0 ? 1 : -1); }
  bool zero() const { return n == 0; }
  // The value to within one ulp of its largest component (the components do not overlap).
  double estimate() const {
    double s = 0;
    for (int i = 0; i < n; ++i) s += c[i];
    return s;
  }
  Expansion negated() const {
    Expansion r = *this;
    for (int i = 0; i < n; ++i) r.c[i] = -r.c[i];
    return r;
  }

  // Shewchuk's Grow-Expansion with zero elimination: this + b.
  void grow(double b) {
    double q = b;
    int k = 0;
    for (int i = 0; i < n; ++i) {
      double s, e;
      two_sum(q, c[i], s, e);
      q = s;
      if (e != 0) c[k++] = e;
    }
    if (q != 0) {
      if (k >= N) {
        full = true;
        return;
      }
      c[k++] = q;
    }
    n = k;
  }
  // Grow-Expansion keeps the components non-overlapping and in increasing order, so the sign and
  // the estimate need no compression; it only saves room, so it runs when half the room is used.
  template <int M> void add(const Expansion<M>& f) {
    full = full || f.full;
    for (int i = 0; i < f.n; ++i) grow(f.c[i]);
    if (n > N / 2) compress();
  }
  template <int M> void sub(const Expansion<M>& f) {
    full = full || f.full;
    for (int i = 0; i < f.n; ++i) grow(-f.c[i]);
    if (n > N / 2) compress();
  }

  // Shewchuk's Scale-Expansion with zero elimination: this * b.
  template <int M = N> Expansion<M> scaled(double b) const {
    Expansion<M> h;
    h.full = full;
    if (n == 0 || b == 0) return h;
    double q, hh;
    two_prod(c[0], b, q, hh);
    if (hh != 0) h.push(hh);
    for (int i = 1; i < n; ++i) {
      double p1, p0, s;
      two_prod(c[i], b, p1, p0);
      two_sum(q, p0, s, hh);
      if (hh != 0) h.push(hh);
      fast_two_sum(p1, s, q, hh);
      if (hh != 0) h.push(hh);
    }
    if (q != 0) h.push(q);
    if (h.n > M / 2) h.compress();
    return h;
  }
  // this * f, exactly (the sum of this scaled by each component of f).
  template <int M> Expansion times(const Expansion<M>& f) const {
    Expansion r;
    r.full = full || f.full;
    for (int i = 0; i < f.n; ++i) r.add(scaled<N>(f.c[i]));
    return r;
  }

  // Shewchuk's Compress: the same value in the fewest components.
  void compress() {
    if (n < 2) return;
    double g[N];
    int bottom = n - 1;
    double q = c[n - 1];
    for (int i = n - 2; i >= 0; --i) {
      double qn, e;
      fast_two_sum(q, c[i], qn, e);
      if (e != 0) {
        g[bottom--] = qn;
        q = e;
      } else {
        q = qn;
      }
    }
    g[bottom] = q;
    int top = 0;
    for (int i = bottom + 1; i < n; ++i) {
      double qn, e;
      fast_two_sum(g[i], q, qn, e);
      q = qn;
      if (e != 0) c[top++] = e;
    }
    c[top++] = q;
    n = (top == 1 && c[0] == 0) ? 0 : top;
  }

  void push(double x) {
    if (n >= N) {
      full = true;
      return;
    }
    c[n++] = x;
  }
};

}  // namespace isect::oracle::detail

namespace isect::oracle::detail {

// The sign of num / den - (m + h) for exact doubles m, h (den != 0): of num - m den - h den, times
// sign(den); `full` is set when an expansion overflowed (the sign is then meaningless).
template <int N>
int cmp_quotient(const Expansion<N>& num, const Expansion<N>& den, double m, double h, bool& full) {
  Expansion<N> r = num;
  r.sub(den.scaled(m));
  if (h != 0) r.sub(den.scaled(h));
  full = full || r.full;
  return r.sign() * den.sign();
}

inline std::uint32_t float_bits_of(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, 4);
  return b;
}
inline std::uint64_t double_bits_of(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, 8);
  return b;
}

// The float neighbours of a finite float (bit steps: std::nextafter is an out-of-line libm call).
inline float float_up(float x) {
  if (x == 0.0f) return std::numeric_limits<float>::denorm_min();
  std::uint32_t b;
  std::memcpy(&b, &x, 4);
  b = x > 0 ? b + 1 : b - 1;
  std::memcpy(&x, &b, 4);
  return x;
}
inline float float_down(float x) { return -float_up(-x); }

// num / den (den != 0) correctly rounded to float32 (ties to even; an exact zero is +0, a tiny
// negative quotient -0), from the double estimate and exact comparisons with the midpoints of its
// float neighbours. False when the result would not be a finite float, or an expansion overflowed.
template <int N> bool round_quotient_f32(const Expansion<N>& num, const Expansion<N>& den, float& out) {
  if (num.full || den.full || den.zero()) return false;
  if (num.zero()) {
    out = 0.0f;
    return true;
  }
  const double q = num.estimate() / den.estimate();
  if (!(std::fabs(q) < 0x1p127)) return false;  // near or beyond FLT_MAX: leave it to GMP
  float f = static_cast<float>(q);
  bool full = false;
  for (int step = 0; step < 4; ++step) {
    const float up = float_up(f), dn = float_down(f);
    const double mid_up = (double(f) + double(up)) / 2, mid_dn = (double(f) + double(dn)) / 2;  // exact
    const int cu = cmp_quotient(num, den, mid_up, 0.0, full);
    if (cu > 0) {
      f = up;
      continue;
    }
    const int cd = cmp_quotient(num, den, mid_dn, 0.0, full);
    if (cd < 0) {
      f = dn;
      continue;
    }
    auto even = [](float x) {
      std::uint32_t b;
      std::memcpy(&b, &x, 4);
      return (b & 1u) == 0;
    };
    if (full) return false;
    if (cu == 0 && !even(f)) f = up;
    if (cd == 0 && !even(f)) f = dn;
    if (f == 0.0f) f = (num.sign() * den.sign() < 0) ? -0.0f : 0.0f;
    out = f;
    return std::isfinite(f);
  }
  return false;  // the estimate was off by more than it can be: not expected
}

// num / den (den != 0) correctly rounded to double, likewise; the midpoints of doubles need two
// components (the neighbour's half distance is a power of two).
template <int N> bool round_quotient_f64(const Expansion<N>& num, const Expansion<N>& den, double& out) {
  if (num.full || den.full || den.zero()) return false;
  if (num.zero()) {
    out = 0.0;
    return true;
  }
  double q = num.estimate() / den.estimate();
  // Within 2^+-400 the products q D of the midpoint tests stay far from underflow and overflow.
  if (!(std::fabs(q) < 0x1p400) || std::fabs(q) < 0x1p-400) return false;
  bool full = false;
  for (int step = 0; step < 4; ++step) {
    const double up = detail::up(q), dn = detail::down(q);
    const int cu = cmp_quotient(num, den, q, (up - q) / 2, full);
    if (cu > 0) {
      q = up;
      continue;
    }
    const int cd = cmp_quotient(num, den, q, (dn - q) / 2, full);
    if (cd < 0) {
      q = dn;
      continue;
    }
    auto even = [](double x) {
      std::uint64_t b;
      std::memcpy(&b, &x, 8);
      return (b & 1u) == 0;
    };
    if (full) return false;
    if (cu == 0 && !even(q)) q = up;
    if (cd == 0 && !even(q)) q = dn;
    out = q;
    return true;
  }
  return false;
}

}  // namespace isect::oracle::detail
