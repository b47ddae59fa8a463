// oracle/src/cgal_engine.hpp — the CGAL side of the triangle/box oracle, behind plain types.
// Private to oracle/src (tests reach it by a relative include); no CGAL or GMP type appears here so
// that only cgal.cpp pays CGAL's compile time.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "isect/oracle.hpp"

namespace isect::oracle::detail {

// The validity rule shared by every triangle/box path (filter, exact, engines): every input finite
// except tmax, which may be +inf (an unbounded ray) but not NaN or -inf; and a non-zero direction.
// tmin > tmax is valid input with an empty range (a miss).
// Without a branch per value (they cost the triangle filter a fifth of its time): x - x is +0 for
// a finite x and NaN for an infinity or a NaN, and a sum with a NaN is NaN.
inline float nonfinite_probe(const vec3<float>& v) { return ((v.x - v.x) + (v.y - v.y)) + (v.z - v.z); }
inline bool finite3(const vec3<float>& v) { return nonfinite_probe(v) == 0; }
// The rule's part beyond finiteness: tmax not NaN or -inf, d not zero.
// tmax > -inf is false for NaN and -inf alone. d is non-zero when some component's bits other
// than the sign are set (a NaN component is refused by the finiteness probe beside this).
inline bool tmax_and_direction_valid(const Ray<float>& r) {
  std::uint32_t x, y, z;
  std::memcpy(&x, &r.d.x, 4);
  std::memcpy(&y, &r.d.y, 4);
  std::memcpy(&z, &r.d.z, 4);
  const bool nonzero_d = ((x | y | z) << 1) != 0;
  return (r.tmax > -INFINITY) & nonzero_d;
}
inline bool valid_ray_input(const Ray<float>& r) {
  const float probe = (nonfinite_probe(r.o) + nonfinite_probe(r.d)) + (r.tmin - r.tmin);
  return (probe == 0) & tmax_and_direction_valid(r);
}
// valid_ray_input(r) and finite3 of the three vertices, the probes eight floats at a time: the
// ray is o, d, tmin, tmax and the triangle a, b, c, packed floats (asserted), so lanes 0-6 of the
// ray and 0-7 of the triangle are probed together and tmax (lane 7, +inf allowed) is left out.
// Each probe lane is +0 or NaN: lanes 0-5 are tested as bits (their or zero, without a chain of
// float additions), lane 6 with c.y and c.z as a sum.
inline bool valid_triangle_input(const Ray<float>& r, const Triangle<float>& t) {
  static_assert(sizeof(Ray<float>) == 32 && sizeof(Triangle<float>) == 36, "packed floats");
  typedef float Floats8 __attribute__((vector_size(32)));
  typedef std::uint64_t Bits4 __attribute__((vector_size(32)));
  typedef std::uint64_t Bits2 __attribute__((vector_size(16)));
  Floats8 rv, tv;
  std::memcpy(&rv, &r, 32);
  std::memcpy(&tv, &t, 32);
  const Floats8 p = (rv - rv) + (tv - tv);
  const Bits4 b = Bits4(p) & Bits4{~0ull, ~0ull, ~0ull, 0};  // lanes 0-5
  const Bits2 h = Bits2{b[0], b[1]} | Bits2{b[2], b[3]};
  const float tail = p[6] + ((tv[7] - tv[7]) + (t.c.z - t.c.z));
  std::uint32_t tail_bits;
  std::memcpy(&tail_bits, &tail, 4);
  return ((h[0] | h[1] | tail_bits) == 0) & tmax_and_direction_valid(r);
}

// The exact paths (CGAL exact predicates on the float inputs, GMP integers and rationals for t and
// the barycentrics). They round only what `need` asks for (the other fields stay 0) and set
// filtered = false; triangle_exact / box_exact call them with kAll.
Answer triangle_exact_cgal(const Ray<float>& ray, const Triangle<float>& tri, unsigned need = kAll);
Answer box_exact_cgal(const Ray<float>& ray, const Box<float>& box, unsigned need = kAll);

// Test only: CGAL's own do_intersect (EPECK) of the closed segment o + [tmin, tmax] d (a Ray_3 when
// tmax = +inf) with the closed triangle / box. Valid, non-degenerate input only (a zero-area
// triangle is a CGAL precondition violation); tmin < tmax.
bool cgal_do_intersect_triangle(const Ray<float>& ray, const Triangle<float>& tri);
bool cgal_do_intersect_box(const Ray<float>& ray, const Box<float>& box);

}  // namespace isect::oracle::detail
