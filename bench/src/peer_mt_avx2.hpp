// Independent, hand-written AVX2 Möller–Trumbore kernels: the kind a tracer writes by hand with
// intrinsics (one division, a combined mask of seven compares, no NaN/Inf screening beyond what
// the compares give), in two arithmetics:
// - fused: cross products as fmsub and dot products as fmadd chains, as most hand-written AVX2
//   kernels are; the same arithmetic as the registry's moller_trumbore_fma;
// - unfused: the same kernel with every fused operation split into a multiply and an add, the
//   arithmetic of moller_trumbore (the textbook method, which has no FMA).
// Both return the hit mask and write t, u and v (zeros in missed lanes), the output a tracer needs
// and the one the batched kernels produce. They are speed references only: not in the registry,
// and their hit tests are not the registry's (no finiteness test of t, for one).
//
// A header, included by run.cpp only, so that the peers are inlined into the timing loop exactly
// as the batched kernels are (a call per 8 pairs would be a handicap of its own).
#pragma once

#include <immintrin.h>

#include "isect/batch8.hpp"

namespace isect::bench {
namespace peer_detail {

// a*b - c and a*b + c, fused or not.
template <bool Fused> inline __m256 msub(__m256 a, __m256 b, __m256 c) {
  if constexpr (Fused) return _mm256_fmsub_ps(a, b, c);
  else return _mm256_sub_ps(_mm256_mul_ps(a, b), c);
}
template <bool Fused> inline __m256 madd(__m256 a, __m256 b, __m256 c) {
  if constexpr (Fused) return _mm256_fmadd_ps(a, b, c);
  else return _mm256_add_ps(_mm256_mul_ps(a, b), c);
}

// Vector operations per call (8 pairs): 9 sub (edges, s); two cross products of 3 mul + 3 msub;
// four dot products of 1 mul + 2 madd; 1 div; 3 mul by 1/det; 1 add (u + v); 7 compares; 6 ands
// for the mask, 3 for the outputs; 1 movemask. Fused: 53 + 2 = 55 (kMtAvx2Ops); unfused: each of
// the 14 msub/madd is two operations, 69 (kMtAvx2UnfusedOps).
template <bool Fused>
inline __attribute__((always_inline)) unsigned mt_avx2(const batch8::Rays8& r, const batch8::Triangles8& s, batch8::TriangleHits8& out) {
  const __m256 ax = _mm256_load_ps(s.ax), ay = _mm256_load_ps(s.ay), az = _mm256_load_ps(s.az);
  const __m256 e1x = _mm256_sub_ps(_mm256_load_ps(s.bx), ax);
  const __m256 e1y = _mm256_sub_ps(_mm256_load_ps(s.by), ay);
  const __m256 e1z = _mm256_sub_ps(_mm256_load_ps(s.bz), az);
  const __m256 e2x = _mm256_sub_ps(_mm256_load_ps(s.cx), ax);
  const __m256 e2y = _mm256_sub_ps(_mm256_load_ps(s.cy), ay);
  const __m256 e2z = _mm256_sub_ps(_mm256_load_ps(s.cz), az);
  const __m256 dx = _mm256_load_ps(r.dx), dy = _mm256_load_ps(r.dy), dz = _mm256_load_ps(r.dz);
  // p = d x e2
  const __m256 px = msub<Fused>(dy, e2z, _mm256_mul_ps(dz, e2y));
  const __m256 py = msub<Fused>(dz, e2x, _mm256_mul_ps(dx, e2z));
  const __m256 pz = msub<Fused>(dx, e2y, _mm256_mul_ps(dy, e2x));
  const __m256 det = madd<Fused>(e1x, px, madd<Fused>(e1y, py, _mm256_mul_ps(e1z, pz)));
  const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), det);
  const __m256 sx = _mm256_sub_ps(_mm256_load_ps(r.ox), ax);
  const __m256 sy = _mm256_sub_ps(_mm256_load_ps(r.oy), ay);
  const __m256 sz = _mm256_sub_ps(_mm256_load_ps(r.oz), az);
  const __m256 u = _mm256_mul_ps(madd<Fused>(sx, px, madd<Fused>(sy, py, _mm256_mul_ps(sz, pz))), inv);
  // q = s x e1
  const __m256 qx = msub<Fused>(sy, e1z, _mm256_mul_ps(sz, e1y));
  const __m256 qy = msub<Fused>(sz, e1x, _mm256_mul_ps(sx, e1z));
  const __m256 qz = msub<Fused>(sx, e1y, _mm256_mul_ps(sy, e1x));
  const __m256 v = _mm256_mul_ps(madd<Fused>(dx, qx, madd<Fused>(dy, qy, _mm256_mul_ps(dz, qz))), inv);
  const __m256 t = _mm256_mul_ps(madd<Fused>(e2x, qx, madd<Fused>(e2y, qy, _mm256_mul_ps(e2z, qz))), inv);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  __m256 m = _mm256_cmp_ps(det, zero, _CMP_NEQ_OQ);
  m = _mm256_and_ps(m, _mm256_cmp_ps(u, zero, _CMP_GE_OQ));
  m = _mm256_and_ps(m, _mm256_cmp_ps(u, one, _CMP_LE_OQ));
  m = _mm256_and_ps(m, _mm256_cmp_ps(v, zero, _CMP_GE_OQ));
  m = _mm256_and_ps(m, _mm256_cmp_ps(_mm256_add_ps(u, v), one, _CMP_LE_OQ));
  m = _mm256_and_ps(m, _mm256_cmp_ps(t, _mm256_load_ps(r.tmin), _CMP_GE_OQ));
  m = _mm256_and_ps(m, _mm256_cmp_ps(t, _mm256_load_ps(r.tmax), _CMP_LE_OQ));
  _mm256_store_ps(out.t, _mm256_and_ps(m, t));
  _mm256_store_ps(out.u, _mm256_and_ps(m, u));
  _mm256_store_ps(out.v, _mm256_and_ps(m, v));
  return out.mask = unsigned(_mm256_movemask_ps(m));
}

}  // namespace peer_detail

constexpr int kMtAvx2Ops = 55;         // fused, counted above
constexpr int kMtAvx2UnfusedOps = 69;  // unfused
// The same counts by port class (see simd8.hpp, counting): multiply-class (mul, fma, div) and
// add-class (add, sub, compare) operations per call.
constexpr int kMtAvx2MulOps = 6 + 6 + 4 * 3 + 1 + 3;               // 28
constexpr int kMtAvx2AddOps = 9 + 1 + 7;                           // 17
constexpr int kMtAvx2UnfusedMulOps = 6 + 6 + 4 * 3 + 1 + 3;        // 28
constexpr int kMtAvx2UnfusedAddOps = 9 + 1 + 7 + 14;               // 31

inline __attribute__((always_inline)) unsigned mt_avx2_handwritten_fma(const batch8::Rays8& r,
                                                                       const batch8::Triangles8& s,
                                                                       batch8::TriangleHits8& out) {
  return peer_detail::mt_avx2<true>(r, s, out);
}
inline __attribute__((always_inline)) unsigned mt_avx2_handwritten_unfused(const batch8::Rays8& r,
                                                                           const batch8::Triangles8& s,
                                                                           batch8::TriangleHits8& out) {
  return peer_detail::mt_avx2<false>(r, s, out);
}

}  // namespace isect::bench
