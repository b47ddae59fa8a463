// The BVH node tests' widenings (isect/box_slab_rcp.hpp, RcpWidening; docs/bounds/box.md,
// "slab_robust_rcp"): exact touching rays, each missed by its form with the constant halved.
// Each case is an edge touch: the ray enters through x = lo_x at the moment it leaves through
// y = hi_y, t* = K = M + S exactly (d = (a, b, 0), o = (-a M, -b M, 0), lo_x = a S, hi_y = b S, with
// a, b odd: (lo_x - o_x) / a = (hi_y - o_y) / b = K). a and b were chosen for reciprocals that
// round the widening's way back (a near end rounded up, a far end down), M and S so that a K and
// b K round against each other: scripts/rcp-widening-search.py (exact rational arithmetic, the
// kernel's operations with the constant halved) found them among the first few thousand such
// constructions (seed 11: narrow 24 53 1 24, narrow 53 64 2050 64, widening 24 53 2 53,
// widening 53 64 2 64; a few from earlier seeds).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "isect/box_slab_rcp.hpp"

using namespace isect;

namespace {

struct Touch {
  std::int64_t a, b, M, s;  // S = s 2^-r
  int r;
};

template <class T> struct TouchCase {
  Ray<T> ray;
  Box<T> box;
  T M, S;
};

// Every coordinate is a product of two T values computed in W; each must be exact in T.
template <class T> TouchCase<T> build(const Touch& c) {
  using W = box::RcpWide<T>;
  const W a = W(c.a), b = W(c.b), M = W(c.M), S = std::ldexp(W(c.s), -c.r);
  auto exact = [](W x) {
    const T t = T(x);
    REQUIRE(W(t) == x);
    return t;
  };
  TouchCase<T> k;
  k.ray = {{exact(-a * M), exact(-b * M), T(0)}, {T(a), T(b), T(0)}, T(0), std::numeric_limits<T>::infinity()};
  k.box = {{exact(a * S), exact(-b * M / 2), T(-1)}, {exact(a * M), exact(b * S), T(1)}};
  k.M = T(M);
  k.S = exact(S);
  return k;
}

// Each case built in T: the node test (in the form named) hits, with an entry at most K rounded up
// to T (the narrow form) or W (entry - M is exact: the entry is within a factor 2 of M), and so
// does the registry row of that form.
template <class T, std::size_t N> void check_touches(const Touch (&cases)[N], box::RcpForm form) {
  using W = box::RcpWide<T>;
  for (const Touch& c : cases) {
    const TouchCase<T> k = build<T>(c);
    const box::RcpRay<T> q = box::rcp_ray(k.ray);
    if (form == box::RcpForm::narrow) REQUIRE(box::rcp_form(q, box::rcp_tame_box(k.box)) == form);  // not its fallback
    W entry, exit;
    REQUIRE(box::rcp_test(q, form, k.box, k.ray.tmax, entry, exit));
    // entry <= K, or the value below the entry (in T for the narrow form, else in W) is below K.
    const W below = form == box::RcpForm::narrow ? W(next_down(T(entry))) : std::nextafter(entry, W(0));
    CHECK((entry - W(k.M) <= W(k.S) || below - W(k.M) < W(k.S)));
    const BoxHit<T> row = form == box::RcpForm::narrow ? box::slab_robust_rcp_narrow(k.ray, k.box)
                                                       : box::slab_robust_rcp(k.ray, k.box);
    CHECK(row.hit);
  }
}

}  // namespace

TEST_CASE("box::slab_robust_rcp_narrow: touching rays that half the narrow widening misses (f32 and f64)",
          "[box][rcp][margin]") {
  // Found with narrow = u_f (float) and u_d + 2 u_ld (double).
  const Touch f32[] = {{459, 7, 19957, 18545, 24}, {459, 3, 26994, 19543, 24}, {459, 417, 20581, -32508, 19},
                       {245, 509, 19728, -16857, 24}, {123, 3, 27788, -25324, 14}};
  const Touch f64[] = {{393, 505, 11508911382228, 12815789094191, 39},
                       {255, 61, 11130291711728, 10899206943051, 40},
                       {15, 463, 13008490291286, -11448950430584, 45},
                       {117, 505, 10732498508328, 13890475530882, 49}};
  check_touches<float>(f32, box::RcpForm::narrow);
  check_touches<double>(f64, box::RcpForm::narrow);
}

TEST_CASE("box::slab_robust_rcp: touching rays that half the wide widening misses (f32 and f64)",
          "[box][rcp][margin]") {
  // Found with wide = 2 u_d (float input) and 2 u_ld (double input), in the widening form.
  const Touch f32[] = {{459, 499, 23817, -25799, 52}, {105, 443, 23782, -19071, 53}, {243, 443, 24457, -23324, 41},
                       {105, 491, 20415, -19381, 53}, {415, 479, 22811, -18739, 39}, {227, 491, 20028, -17652, 53}};
  const Touch f64[] = {{439, 217, 12873595313633, -12380691926463, 36},
                       {195, 461, 12928281320328, -10584592051047, 64},
                       {189, 217, 12054460752166, 9418727298096, 53},
                       {439, 425, 12444961274045, -12429188562160, 54},
                       {255, 217, 12717835994912, 9731576977247, 64},
                       {241, 253, 11912817897361, -11168256707258, 62}};
  check_touches<float>(f32, box::RcpForm::widening);
  check_touches<double>(f64, box::RcpForm::widening);
}
