// The cases where box::slab_robust's widening matters (docs/bounds/box.md, "How tight"): each is an
// exact hit that touches the box, built so that the rounding of the slab ts in the wide type W
// (double for float input, long double for double input) is in play.
//
// far_origin_edges: the ray touches a box edge exactly, entering through x = lo_x at the moment it
// leaves through y = hi_y (near_x* = far_y*, a single point), with the box near the world origin
// and the ray's origin 2^20..2^80 (float) or 2^60..2^120 (double) away, so lo - o needs more bits
// than W has and is rounded. With d_x = a 2^i, d_y = b 2^j (a, b odd), hi_y = b S, o_y = -b M,
// lo_x = a S 2^(i-j), o_x = -a M 2^(i-j): (lo_x - o_x)/d_x = (hi_y - o_y)/d_y = (S + M)/2^j exactly,
// every coordinate a T value. The other two slab ends are far from that point (near_y ~ half,
// far_x ~ twice it), the third axis is parallel and inside. Axes are permuted and mirrored and
// half of the rays run backwards (negative t), so every sign path of the widening is used.
//
// range_end_wide (double input only): tmax is the exact entry, with lo - o = tmax d split over two
// doubles (hi part and the FMA's remainder) so that it takes 106 bits and its long double rounding
// can put the computed entry above tmax.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include "isect/types.hpp"

namespace isect::test {

template <class T> struct WideningCase {
  Ray<T> ray;
  Box<T> box;
};

namespace widening_detail {
template <class T> struct Budget;
template <> struct Budget<float> {  // significand bits left for S and M next to a, b (6 bits each)
  static constexpr int s_bits = 18, m_bits = 12, gap_lo = 20, gap_hi = 80;
};
template <> struct Budget<double> {
  static constexpr int s_bits = 47, m_bits = 30, gap_lo = 60, gap_hi = 120;
};
}  // namespace widening_detail

template <class T> std::vector<WideningCase<T>> far_origin_edges(std::uint64_t seed, int n) {
  using B = widening_detail::Budget<T>;
  std::mt19937_64 g(seed);
  auto below = [&](std::uint64_t k) { return g() % k; };
  std::vector<WideningCase<T>> out;
  out.reserve(std::size_t(n));
  while (int(out.size()) < n) {
    const T a = T(2 * below(32) + 1), b = T(2 * below(32) + 1);  // odd, below 64
    const int i = int(below(5)) - 2, j = int(below(5)) - 2;
    const int gap = B::gap_lo + int(below(B::gap_hi - B::gap_lo + 1));
    const int em = gap - 20 + int(below(40));  // M ~ 2^em, S ~ 2^(em - gap)
    const T M = std::ldexp(T(1 + below(std::uint64_t(1) << B::m_bits)), em - B::m_bits);
    T S = std::ldexp(T((std::uint64_t(1) << (B::s_bits - 1)) + below(std::uint64_t(1) << (B::s_bits - 1))),
                     em - gap - B::s_bits);
    if (below(2)) S = -S;
    const T sx = std::ldexp(T(1), i - j);
    const T dx = std::ldexp(a, i), dy = std::ldexp(b, j);
    // x: entered at lo_x, left far later; y: entered long before, left at hi_y; z: parallel inside.
    T o[3] = {-a * M * sx, -b * M, T(0)}, d[3] = {dx, dy, T(0)};
    T lo[3] = {a * S * sx, -b * M / 2, T(-1)}, hi[3] = {a * M * sx, b * S, T(1)};
    // Backwards: t -> -t (the same points, negative t; the range [-max, 0]).
    const bool back = below(2) != 0;
    if (back)
      for (T& c : d) c = -c;
    // Mirror some axes (x -> -x maps the box [lo, hi] to [-hi, -lo]) and permute them.
    for (int k = 0; k < 3; ++k)
      if (below(2)) {
        o[k] = -o[k];
        d[k] = -d[k];
        std::swap(lo[k], hi[k]);
        lo[k] = -lo[k];
        hi[k] = -hi[k];
      }
    const int p = int(below(3)), q = int(below(2));
    const int perm[3] = {p, (p + 1 + q) % 3, (p + 2 - q) % 3};  // a permutation of 0, 1, 2
    WideningCase<T> c;
    for (int k = 0; k < 3; ++k) {
      c.ray.o[perm[k]] = o[k];
      c.ray.d[perm[k]] = d[k] + T(0);  // +0 for the parallel axis
      c.box.lo[perm[k]] = lo[k];
      c.box.hi[perm[k]] = hi[k];
    }
    const T big = std::numeric_limits<T>::max();
    c.ray.tmin = back ? -big : T(0);
    c.ray.tmax = back ? T(0) : big;
    out.push_back(c);
  }
  return out;
}

inline std::vector<WideningCase<double>> range_end_wide(std::uint64_t seed, int n) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> one_two(1, 2);
  std::vector<WideningCase<double>> out;
  out.reserve(std::size_t(n));
  while (int(out.size()) < n) {
    const double tmax = one_two(g) * std::ldexp(1.0, int(g() % 20) - 10);
    double dx = one_two(g) * std::ldexp(1.0, int(g() % 20) - 10);
    if (g() % 2) dx = -dx;
    const double P = tmax * dx, Pl = std::fma(tmax, dx, -P);  // tmax dx = P + Pl exactly
    if (Pl == 0) continue;
    WideningCase<double> c;
    c.ray = {{-Pl, 0, 0}, {dx, 0, 0}, 0, tmax};
    c.box = {{-1, -1, -1}, {1, 1, 1}};
    if (dx > 0) {  // entered at lo_x: lo_x - o_x = P + Pl
      c.box.lo.x = P;
      c.box.hi.x = P + std::fabs(P);
    } else {  // entered at hi_x
      c.box.hi.x = P;
      c.box.lo.x = P - std::fabs(P);
    }
    out.push_back(c);
  }
  return out;
}

// exits_above_a_value: slab_robust_accurate's t_exit step (box_slab_robust_accurate.hpp,
// detail::exit_step). A ray from 0 along +x or -x leaves the box [-1, 1]^3, stretched to hi along
// its direction, at the exit hi / |d_x|, with |d_x| = 1 + j ulp(1) and hi = 3 + k ulp(3): quotients
// just below 3 that often lie just above a T value, so that the exit rounded to nearest is below
// the exact one and t_exit needs nearly the whole step of half a spacing. In float, also subnormal
// exits, hi = (1 + j) 2^-140 over d_x = 1 - 2^-24, where only the added smallest subnormal lifts
// the rounded exit above the exact one. The exit's position along x: exit_hi (a T value).
template <class T> struct ExitCase {
  Ray<T> ray;
  Box<T> box;
  T exit_hi;  // the exact exit is exit_hi / |d_x|
};
template <class T> std::vector<ExitCase<T>> exits_above_a_value(int n) {
  constexpr T eps = std::numeric_limits<T>::epsilon();
  std::vector<ExitCase<T>> out;
  auto add = [&](T hi, T d, bool backwards) {
    ExitCase<T> c;
    c.ray = {{0, 0, 0}, {backwards ? -d : d, 0, 0}, 0, std::numeric_limits<T>::infinity()};
    c.box = {{-1, -1, -1}, {1, 1, 1}};
    if (backwards) c.box.lo.x = -hi;
    else c.box.hi.x = hi;
    c.exit_hi = hi;
    out.push_back(c);
  };
  for (int j = 1; int(out.size()) < n; ++j)
    for (int k = 0; k < 4; ++k) add(T(3) + T(k) * T(2) * eps, T(1) + T(j) * eps, (j + k) % 2 == 1);
  if constexpr (std::is_same_v<T, float>)
    for (int j = 0; j < 64; ++j) add(float(1 + j) * 0x1p-140f, 1.0f - 0x1p-24f, j % 2 == 1);
  return out;
}

// The near and far slab ts computed as slab_robust computes them (in W, before the widening), for
// the tests to show that the cases need it: near > far on an exact hit is a false miss without it.
template <class T, class W> void raw_slab_interval(const Ray<T>& r, const Box<T>& b, W& tn, W& tf) {
  tn = -std::numeric_limits<W>::infinity();
  tf = std::numeric_limits<W>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (r.d[k] == T(0)) continue;
    W t0 = (W(b.lo[k]) - W(r.o[k])) / W(r.d[k]), t1 = (W(b.hi[k]) - W(r.o[k])) / W(r.d[k]);
    if (r.d[k] < T(0)) std::swap(t0, t1);
    tn = t0 > tn ? t0 : tn;
    tf = t1 < tf ? t1 : tf;
  }
}

}  // namespace isect::test
