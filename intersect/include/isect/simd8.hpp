// isect/simd8.hpp — the one SIMD layer: 8 and 4 float lanes, 4 and 8 double lanes. AVX2
// intrinsics when the build targets AVX2, plain arrays otherwise. The batched kernels (batch8.hpp,
// batch8_accurate.hpp) are written once against this interface; no intrinsics outside it.
//
// Types (each with a mask type whose lanes are all ones (true) or all zeros (false)):
//   f8 / m8    8 x float    (one 256-bit register)
//   f4 / m4    4 x float    (one 128-bit register; BVH4 node tests)
//   d4 / md4   4 x double   (one 256-bit register)
//   d8 / md8   8 x double   (two d4 halves, lo = lanes 0-3, hi = lanes 4-7; written once for both
//                            backends on top of d4, so an 8-lane kernel can convert a float pack)
//
// Precision contract
// - Every operation is one IEEE-754 operation per lane in the lane's format (binary32 or binary64),
//   correctly rounded (+ - * / sqrt), so a kernel gives the same bits on both backends and the same
//   bits as scalar code doing the same operations in the same order. No FMA unless `fma()` / `fms()`
//   is called (std::fma on the portable backend, vfmadd/vfmsub on AVX2 when __FMA__ is defined,
//   std::fma per lane otherwise).
// - Conversions: to_double(float) is exact; to_float(double) rounds to nearest (ties to even), as a
//   C++ conversion, overflowing to +-inf.
// - Comparisons follow C++: <, <=, >, >=, == are false when either side is NaN; != is true.
// - min(a, b) / max(a, b) are `a < b ? a : b` / `a > b ? a : b` (the semantics of vminps/vmaxps:
//   the second operand when either is NaN). std::min(a, b) is `b < a ? b : a` == min(b, a).
// - select(m, a, b) is b where m, else a. keep(m, a) is a where m, else +0.
// - Loads and stores are unaligned-safe; pass 32-byte aligned arrays for speed.
// Portable backend: C++17, no intrinsics, so the library's headers compile for every consumer.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#define ISECT_SIMD8_AVX2 1
#else
#define ISECT_SIMD8_AVX2 0
#endif

namespace isect::simd8 {
// The two backends are different types: an inline namespace per backend keeps a program that links
// an AVX2 translation unit with a portable one free of ODR clashes.
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

constexpr int kLanes = 8;
// The backend a kernel compiled in this translation unit uses ("avx2" or "portable").
constexpr const char* backend_name() { return ISECT_SIMD8_AVX2 ? "avx2" : "portable"; }

#if ISECT_SIMD8_AVX2

// ---- 8 x float --------------------------------------------------------------------------------
struct f8 { __m256 v; };
struct m8 { __m256 v; };

inline f8 load(const float* p) { return {_mm256_loadu_ps(p)}; }
inline void store(float* p, f8 a) { _mm256_storeu_ps(p, a.v); }
inline f8 splat(float x) { return {_mm256_set1_ps(x)}; }
inline f8 zero() { return {_mm256_setzero_ps()}; }

inline f8 operator+(f8 a, f8 b) { return {_mm256_add_ps(a.v, b.v)}; }
inline f8 operator-(f8 a, f8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
inline f8 operator*(f8 a, f8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
inline f8 operator/(f8 a, f8 b) { return {_mm256_div_ps(a.v, b.v)}; }
inline f8 operator-(f8 a) { return {_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))}; }
inline f8 sqrt(f8 a) { return {_mm256_sqrt_ps(a.v)}; }
inline f8 abs(f8 a) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)}; }
inline f8 min(f8 a, f8 b) { return {_mm256_min_ps(a.v, b.v)}; }
inline f8 max(f8 a, f8 b) { return {_mm256_max_ps(a.v, b.v)}; }
// a*b + c with one rounding.
inline f8 fma(f8 a, f8 b, f8 c) {
#if defined(__FMA__)
  return {_mm256_fmadd_ps(a.v, b.v, c.v)};
#else
  alignas(32) float x[8], y[8], z[8];
  _mm256_store_ps(x, a.v); _mm256_store_ps(y, b.v); _mm256_store_ps(z, c.v);
  for (int i = 0; i < 8; ++i) x[i] = std::fma(x[i], y[i], z[i]);
  return {_mm256_load_ps(x)};
#endif
}

// a*b - c with one rounding (fma(a, b, -c): the negation is exact).
inline f8 fms(f8 a, f8 b, f8 c) {
#if defined(__FMA__)
  return {_mm256_fmsub_ps(a.v, b.v, c.v)};
#else
  return fma(a, b, -c);
#endif
}

inline m8 operator<(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
inline m8 operator<=(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
inline m8 operator>(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
inline m8 operator>=(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)}; }
inline m8 operator==(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)}; }
inline m8 operator!=(f8 a, f8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)}; }

inline m8 operator&(m8 a, m8 b) { return {_mm256_and_ps(a.v, b.v)}; }
inline m8 operator|(m8 a, m8 b) { return {_mm256_or_ps(a.v, b.v)}; }
inline m8 operator^(m8 a, m8 b) { return {_mm256_xor_ps(a.v, b.v)}; }
inline m8 andnot(m8 a, m8 b) { return {_mm256_andnot_ps(a.v, b.v)}; }  // ~a & b
inline m8 mask_none() { return {_mm256_setzero_ps()}; }
inline m8 mask_all() { return {_mm256_castsi256_ps(_mm256_set1_epi32(-1))}; }
// Lane i of the result is b where m is true, else a. GCC 12 folds _mm256_blendv_ps into a
// conditional on m < 0 and then re-derives that condition with a vpcmpgtd per mask, not knowing
// that a compare's mask already is all-ones or all-zeros: three wasted instructions at the head of
// batched watertight's critical path. The asm keeps the one vblendvps (the same operation).
#if defined(__GNUC__) && !defined(__clang__)
inline f8 select(m8 m, f8 a, f8 b) {
  __m256 r;
  __asm__("vblendvps %3, %2, %1, %0" : "=x"(r) : "x"(a.v), "x"(b.v), "x"(m.v));
  return {r};
}
#else
inline f8 select(m8 m, f8 a, f8 b) { return {_mm256_blendv_ps(a.v, b.v, m.v)}; }
#endif
inline f8 keep(m8 m, f8 a) { return {_mm256_and_ps(m.v, a.v)}; }  // a where m, +0 elsewhere
inline unsigned bits(m8 m) { return unsigned(_mm256_movemask_ps(m.v)); }
inline bool any(m8 m) { return _mm256_movemask_ps(m.v) != 0; }
// copysign(mag, sgn) per lane, as std::copysign.
inline f8 copysign(f8 mag, f8 sgn) {
  const __m256 s = _mm256_set1_ps(-0.0f);
  return {_mm256_or_ps(_mm256_andnot_ps(s, mag.v), _mm256_and_ps(s, sgn.v))};
}
// The bits of a float vector as a mask and back (no instruction), and a barrier that hides a
// value from the optimiser (machine probes: a loop-invariant operand must stay an operand).
inline m8 as_mask(f8 a) { return {a.v}; }
inline f8 as_float(m8 m) { return {m.v}; }
inline void opaque(f8& a) { __asm__ volatile("" : "+x"(a.v)); }
inline m8 from_bits(unsigned b) {
  const __m256i sel = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i x = _mm256_and_si256(_mm256_set1_epi32(int(b)), sel);
  return {_mm256_castsi256_ps(_mm256_cmpeq_epi32(x, sel))};
}

// ---- 4 x float --------------------------------------------------------------------------------
struct f4 { __m128 v; };
struct m4 { __m128 v; };

inline f4 load4(const float* p) { return {_mm_loadu_ps(p)}; }
inline void store(float* p, f4 a) { _mm_storeu_ps(p, a.v); }
inline f4 splat4(float x) { return {_mm_set1_ps(x)}; }
inline f4 operator+(f4 a, f4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline f4 operator-(f4 a, f4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline f4 operator*(f4 a, f4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline f4 operator/(f4 a, f4 b) { return {_mm_div_ps(a.v, b.v)}; }
inline f4 operator-(f4 a) { return {_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))}; }
inline f4 sqrt(f4 a) { return {_mm_sqrt_ps(a.v)}; }
inline f4 abs(f4 a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)}; }
inline f4 min(f4 a, f4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline f4 max(f4 a, f4 b) { return {_mm_max_ps(a.v, b.v)}; }
inline m4 operator<(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
inline m4 operator<=(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
inline m4 operator>(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
inline m4 operator>=(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_GE_OQ)}; }
inline m4 operator==(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_EQ_OQ)}; }
inline m4 operator!=(f4 a, f4 b) { return {_mm_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)}; }
inline m4 operator&(m4 a, m4 b) { return {_mm_and_ps(a.v, b.v)}; }
inline m4 operator|(m4 a, m4 b) { return {_mm_or_ps(a.v, b.v)}; }
inline m4 operator^(m4 a, m4 b) { return {_mm_xor_ps(a.v, b.v)}; }
inline m4 andnot(m4 a, m4 b) { return {_mm_andnot_ps(a.v, b.v)}; }
inline f4 select(m4 m, f4 a, f4 b) { return {_mm_blendv_ps(a.v, b.v, m.v)}; }
inline f4 keep(m4 m, f4 a) { return {_mm_and_ps(m.v, a.v)}; }
inline unsigned bits(m4 m) { return unsigned(_mm_movemask_ps(m.v)); }
inline bool any(m4 m) { return _mm_movemask_ps(m.v) != 0; }
// The halves of an 8-lane float vector (lanes 0-3, 4-7) and the vector of two halves.
inline f4 low(f8 a) { return {_mm256_castps256_ps128(a.v)}; }
inline f4 high(f8 a) { return {_mm256_extractf128_ps(a.v, 1)}; }
inline f8 combine(f4 lo, f4 hi) { return {_mm256_set_m128(hi.v, lo.v)}; }
inline m4 low(m8 a) { return {_mm256_castps256_ps128(a.v)}; }
inline m4 high(m8 a) { return {_mm256_extractf128_ps(a.v, 1)}; }
inline m8 combine(m4 lo, m4 hi) { return {_mm256_set_m128(hi.v, lo.v)}; }

// ---- 4 x double -------------------------------------------------------------------------------
struct d4 { __m256d v; };
struct md4 { __m256d v; };

inline d4 load4(const double* p) { return {_mm256_loadu_pd(p)}; }
inline void store(double* p, d4 a) { _mm256_storeu_pd(p, a.v); }
inline d4 to_double(f4 a) { return {_mm256_cvtps_pd(a.v)}; }
inline f4 to_float(d4 a) { return {_mm256_cvtpd_ps(a.v)}; }  // round to nearest
inline d4 splatd4(double x) { return {_mm256_set1_pd(x)}; }
inline d4 operator+(d4 a, d4 b) { return {_mm256_add_pd(a.v, b.v)}; }
inline d4 operator-(d4 a, d4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline d4 operator*(d4 a, d4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline d4 operator/(d4 a, d4 b) { return {_mm256_div_pd(a.v, b.v)}; }
inline d4 operator-(d4 a) { return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
inline d4 sqrt(d4 a) { return {_mm256_sqrt_pd(a.v)}; }
inline d4 abs(d4 a) { return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)}; }
inline d4 min(d4 a, d4 b) { return {_mm256_min_pd(a.v, b.v)}; }
inline d4 max(d4 a, d4 b) { return {_mm256_max_pd(a.v, b.v)}; }
inline d4 fma(d4 a, d4 b, d4 c) {
#if defined(__FMA__)
  return {_mm256_fmadd_pd(a.v, b.v, c.v)};
#else
  alignas(32) double x[4], y[4], z[4];
  _mm256_store_pd(x, a.v); _mm256_store_pd(y, b.v); _mm256_store_pd(z, c.v);
  for (int i = 0; i < 4; ++i) x[i] = std::fma(x[i], y[i], z[i]);
  return {_mm256_load_pd(x)};
#endif
}
inline d4 fms(d4 a, d4 b, d4 c) {
#if defined(__FMA__)
  return {_mm256_fmsub_pd(a.v, b.v, c.v)};
#else
  return fma(a, b, -c);
#endif
}
inline md4 operator<(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline md4 operator<=(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
inline md4 operator>(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline md4 operator>=(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
inline md4 operator==(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
inline md4 operator!=(d4 a, d4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)}; }
inline md4 operator&(md4 a, md4 b) { return {_mm256_and_pd(a.v, b.v)}; }
inline md4 operator|(md4 a, md4 b) { return {_mm256_or_pd(a.v, b.v)}; }
inline md4 operator^(md4 a, md4 b) { return {_mm256_xor_pd(a.v, b.v)}; }
inline md4 andnot(md4 a, md4 b) { return {_mm256_andnot_pd(a.v, b.v)}; }
#if defined(__GNUC__) && !defined(__clang__)
inline d4 select(md4 m, d4 a, d4 b) {  // see select(m8, ...)
  __m256d r;
  __asm__("vblendvpd %3, %2, %1, %0" : "=x"(r) : "x"(a.v), "x"(b.v), "x"(m.v));
  return {r};
}
#else
inline d4 select(md4 m, d4 a, d4 b) { return {_mm256_blendv_pd(a.v, b.v, m.v)}; }
#endif
inline d4 keep(md4 m, d4 a) { return {_mm256_and_pd(m.v, a.v)}; }
inline d4 copysign(d4 mag, d4 sgn) {
  const __m256d s = _mm256_set1_pd(-0.0);
  return {_mm256_or_pd(_mm256_andnot_pd(s, mag.v), _mm256_and_pd(s, sgn.v))};
}
inline unsigned bits(md4 m) { return unsigned(_mm256_movemask_pd(m.v)); }
// A float-lane mask widened to double lanes, and a double-lane mask narrowed to float lanes.
inline md4 to_double(m4 m) { return {_mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(m.v)))}; }
inline m4 to_float(md4 m) {
  const __m256 x = _mm256_castpd_ps(m.v);  // each lane's low 32 bits, in order
  return {_mm_shuffle_ps(_mm256_castps256_ps128(x), _mm256_extractf128_ps(x, 1), _MM_SHUFFLE(2, 0, 2, 0))};
}

#else  // portable

// One array type per lane type and width; the operations are written once as templates.
template <class T> struct mask_word;
template <> struct mask_word<float> { using type = std::uint32_t; };
template <> struct mask_word<double> { using type = std::uint64_t; };
template <class T, int N> struct vec { T v[N]; };
template <class T, int N> struct mask { typename mask_word<T>::type v[N]; };

using f8 = vec<float, 8>;
using m8 = mask<float, 8>;
using f4 = vec<float, 4>;
using m4 = mask<float, 4>;
using d4 = vec<double, 4>;
using md4 = mask<double, 4>;

template <class T, int N> inline vec<T, N> splat_n(T x) { vec<T, N> r; for (T& e : r.v) e = x; return r; }
inline f8 load(const float* p) { f8 r; std::memcpy(r.v, p, sizeof r.v); return r; }
inline f4 load4(const float* p) { f4 r; std::memcpy(r.v, p, sizeof r.v); return r; }
inline d4 load4(const double* p) { d4 r; std::memcpy(r.v, p, sizeof r.v); return r; }
template <class T, int N> inline void store(T* p, vec<T, N> a) { std::memcpy(p, a.v, sizeof a.v); }
inline f8 splat(float x) { return splat_n<float, 8>(x); }
inline f8 zero() { return splat(0.0f); }
inline f4 splat4(float x) { return splat_n<float, 4>(x); }
inline d4 splatd4(double x) { return splat_n<double, 4>(x); }

#define ISECT_SIMD8_MAP2(op)                                                   \
  template <class T, int N> inline vec<T, N> operator op(vec<T, N> a, vec<T, N> b) { \
    for (int i = 0; i < N; ++i) a.v[i] = a.v[i] op b.v[i];                     \
    return a;                                                                  \
  }
ISECT_SIMD8_MAP2(+)
ISECT_SIMD8_MAP2(-)
ISECT_SIMD8_MAP2(*)
ISECT_SIMD8_MAP2(/)
#undef ISECT_SIMD8_MAP2
template <class T, int N> inline vec<T, N> operator-(vec<T, N> a) { for (T& e : a.v) e = -e; return a; }
template <class T, int N> inline vec<T, N> sqrt(vec<T, N> a) { for (T& e : a.v) e = std::sqrt(e); return a; }
template <class T, int N> inline vec<T, N> abs(vec<T, N> a) { for (T& e : a.v) e = std::fabs(e); return a; }
template <class T, int N> inline vec<T, N> min(vec<T, N> a, vec<T, N> b) {
  for (int i = 0; i < N; ++i) a.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
  return a;
}
template <class T, int N> inline vec<T, N> max(vec<T, N> a, vec<T, N> b) {
  for (int i = 0; i < N; ++i) a.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
  return a;
}
template <class T, int N> inline vec<T, N> fma(vec<T, N> a, vec<T, N> b, vec<T, N> c) {
  for (int i = 0; i < N; ++i) a.v[i] = std::fma(a.v[i], b.v[i], c.v[i]);
  return a;
}
template <class T, int N> inline vec<T, N> fms(vec<T, N> a, vec<T, N> b, vec<T, N> c) {
  for (int i = 0; i < N; ++i) a.v[i] = std::fma(a.v[i], b.v[i], -c.v[i]);
  return a;
}
template <class T, int N> inline vec<T, N> copysign(vec<T, N> mag, vec<T, N> sgn) {
  for (int i = 0; i < N; ++i) mag.v[i] = std::copysign(mag.v[i], sgn.v[i]);
  return mag;
}

#define ISECT_SIMD8_CMP(op)                                                      \
  template <class T, int N> inline mask<T, N> operator op(vec<T, N> a, vec<T, N> b) { \
    mask<T, N> r;                                                                \
    for (int i = 0; i < N; ++i) r.v[i] = (a.v[i] op b.v[i]) ? ~typename mask_word<T>::type(0) : 0u; \
    return r;                                                                    \
  }
ISECT_SIMD8_CMP(<)
ISECT_SIMD8_CMP(<=)
ISECT_SIMD8_CMP(>)
ISECT_SIMD8_CMP(>=)
ISECT_SIMD8_CMP(==)
ISECT_SIMD8_CMP(!=)
#undef ISECT_SIMD8_CMP

template <class T, int N> inline mask<T, N> operator&(mask<T, N> a, mask<T, N> b) { for (int i = 0; i < N; ++i) a.v[i] &= b.v[i]; return a; }
template <class T, int N> inline mask<T, N> operator|(mask<T, N> a, mask<T, N> b) { for (int i = 0; i < N; ++i) a.v[i] |= b.v[i]; return a; }
template <class T, int N> inline mask<T, N> operator^(mask<T, N> a, mask<T, N> b) { for (int i = 0; i < N; ++i) a.v[i] ^= b.v[i]; return a; }
template <class T, int N> inline mask<T, N> andnot(mask<T, N> a, mask<T, N> b) { for (int i = 0; i < N; ++i) b.v[i] &= ~a.v[i]; return b; }
inline m8 mask_none() { m8 r; for (auto& e : r.v) e = 0u; return r; }
inline m8 mask_all() { m8 r; for (auto& e : r.v) e = ~0u; return r; }
template <class T, int N> inline vec<T, N> select(mask<T, N> m, vec<T, N> a, vec<T, N> b) {
  for (int i = 0; i < N; ++i) if (m.v[i]) a.v[i] = b.v[i];
  return a;
}
template <class T, int N> inline vec<T, N> keep(mask<T, N> m, vec<T, N> a) {
  for (int i = 0; i < N; ++i) if (!m.v[i]) a.v[i] = T(0);
  return a;
}
template <class T, int N> inline unsigned bits(mask<T, N> m) {
  unsigned b = 0;
  for (int i = 0; i < N; ++i) b |= unsigned(m.v[i] >> (8 * sizeof(m.v[0]) - 1)) << i;
  return b;
}
template <class T, int N> inline bool any(mask<T, N> m) { return bits(m) != 0; }
inline m8 from_bits(unsigned b) { m8 r; for (int i = 0; i < 8; ++i) r.v[i] = ((b >> i) & 1u) ? ~0u : 0u; return r; }
inline m8 as_mask(f8 a) { m8 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
inline f8 as_float(m8 m) { f8 r; std::memcpy(r.v, m.v, sizeof r.v); return r; }
inline void opaque(f8& a) {
#if defined(__GNUC__)
  __asm__ volatile("" : : "r"(&a) : "memory");
#else
  (void)a;
#endif
}

inline f4 low(f8 a) { f4 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
inline f4 high(f8 a) { f4 r; std::memcpy(r.v, a.v + 4, sizeof r.v); return r; }
inline f8 combine(f4 lo, f4 hi) { f8 r; std::memcpy(r.v, lo.v, sizeof lo.v); std::memcpy(r.v + 4, hi.v, sizeof hi.v); return r; }
inline m4 low(m8 a) { m4 r; std::memcpy(r.v, a.v, sizeof r.v); return r; }
inline m4 high(m8 a) { m4 r; std::memcpy(r.v, a.v + 4, sizeof r.v); return r; }
inline m8 combine(m4 lo, m4 hi) { m8 r; std::memcpy(r.v, lo.v, sizeof lo.v); std::memcpy(r.v + 4, hi.v, sizeof hi.v); return r; }

inline d4 to_double(f4 a) { d4 r; for (int i = 0; i < 4; ++i) r.v[i] = double(a.v[i]); return r; }
inline f4 to_float(d4 a) { f4 r; for (int i = 0; i < 4; ++i) r.v[i] = float(a.v[i]); return r; }
inline md4 to_double(m4 m) { md4 r; for (int i = 0; i < 4; ++i) r.v[i] = m.v[i] ? ~std::uint64_t(0) : 0u; return r; }
inline m4 to_float(md4 m) { m4 r; for (int i = 0; i < 4; ++i) r.v[i] = m.v[i] ? ~0u : 0u; return r; }

#endif

// ---- 8 x double: two d4 halves, the same on both backends ------------------------------------
struct d8 { d4 lo, hi; };
struct md8 { md4 lo, hi; };
inline d8 to_double(f8 a) { return {to_double(low(a)), to_double(high(a))}; }
inline f8 to_float(d8 a) { return combine(to_float(a.lo), to_float(a.hi)); }  // round to nearest
inline md8 to_double(m8 m) { return {to_double(low(m)), to_double(high(m))}; }
inline m8 to_float(md8 m) { return combine(to_float(m.lo), to_float(m.hi)); }
inline d8 splatd(double x) { return {splatd4(x), splatd4(x)}; }
#define ISECT_D8_OP2(op) inline d8 operator op(d8 a, d8 b) { return {a.lo op b.lo, a.hi op b.hi}; }
ISECT_D8_OP2(+)
ISECT_D8_OP2(-)
ISECT_D8_OP2(*)
ISECT_D8_OP2(/)
#undef ISECT_D8_OP2
#define ISECT_D8_CMP(op) inline md8 operator op(d8 a, d8 b) { return {a.lo op b.lo, a.hi op b.hi}; }
ISECT_D8_CMP(<)
ISECT_D8_CMP(<=)
ISECT_D8_CMP(>)
ISECT_D8_CMP(>=)
ISECT_D8_CMP(==)
ISECT_D8_CMP(!=)
#undef ISECT_D8_CMP
inline d8 operator-(d8 a) { return {-a.lo, -a.hi}; }
inline d8 sqrt(d8 a) { return {sqrt(a.lo), sqrt(a.hi)}; }
inline d8 abs(d8 a) { return {abs(a.lo), abs(a.hi)}; }
inline d8 min(d8 a, d8 b) { return {min(a.lo, b.lo), min(a.hi, b.hi)}; }
inline d8 max(d8 a, d8 b) { return {max(a.lo, b.lo), max(a.hi, b.hi)}; }
inline d8 fma(d8 a, d8 b, d8 c) { return {fma(a.lo, b.lo, c.lo), fma(a.hi, b.hi, c.hi)}; }
inline d8 fms(d8 a, d8 b, d8 c) { return {fms(a.lo, b.lo, c.lo), fms(a.hi, b.hi, c.hi)}; }
inline d8 copysign(d8 a, d8 b) { return {copysign(a.lo, b.lo), copysign(a.hi, b.hi)}; }
inline md8 operator&(md8 a, md8 b) { return {a.lo & b.lo, a.hi & b.hi}; }
inline md8 operator|(md8 a, md8 b) { return {a.lo | b.lo, a.hi | b.hi}; }
inline md8 operator^(md8 a, md8 b) { return {a.lo ^ b.lo, a.hi ^ b.hi}; }
inline md8 andnot(md8 a, md8 b) { return {andnot(a.lo, b.lo), andnot(a.hi, b.hi)}; }
inline d8 select(md8 m, d8 a, d8 b) { return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)}; }
inline d8 keep(md8 m, d8 a) { return {keep(m.lo, a.lo), keep(m.hi, a.hi)}; }
inline unsigned bits(md8 m) { return bits(m.lo) | (bits(m.hi) << 4); }
inline bool any(md8 m) { return bits(m) != 0; }

// |x| < inf: false for +-inf and NaN.
inline m8 finite(f8 a) { return abs(a) < splat(INFINITY); }
inline md8 finite(d8 a) { return abs(a) < splatd(INFINITY); }

#if ISECT_SIMD8_AVX2
inline bool any(md4 m) { return _mm256_movemask_pd(m.v) != 0; }
#endif

// The native backend as a type, for kernels written as templates on the backend: the 8-lane
// types (F, M, D, MD) and the 4-lane ones (F4, M4, D4, MD4: a half pack, or a BVH4 node).
struct Native {
  using F = f8;
  using M = m8;
  using D = d8;
  using MD = md8;
  using F4 = f4;
  using M4 = m4;
  using D4 = d4;
  using MD4 = md4;
  static F load(const float* p) { return simd8::load(p); }
  static void store(float* p, F a) { simd8::store(p, a); }
  static F splat(float x) { return simd8::splat(x); }
  static M none() { return simd8::mask_none(); }
  static D splatd(double x) { return simd8::splatd(x); }
  static void stored(double* p, D a) { simd8::store(p, a.lo); simd8::store(p + 4, a.hi); }
  static D loadd(const double* p) { return {simd8::load4(p), simd8::load4(p + 4)}; }
  static D4 loadd4(const double* p) { return simd8::load4(p); }
  static M from_bits(unsigned b) { return simd8::from_bits(b); }
  static F4 load4(const float* p) { return simd8::load4(p); }
  static void store4(float* p, F4 a) { simd8::store(p, a); }
  static F4 splat4(float x) { return simd8::splat4(x); }
  static D4 splatd4(double x) { return simd8::splatd4(x); }
  // Half H (lanes 4H..4H+3) of an 8-lane vector (H a constant: see batch8_accurate.hpp).
  template <int H> static D4 half(D a) { return H ? a.hi : a.lo; }
  template <int H> static F4 half(F a) { return H ? simd8::high(a) : simd8::low(a); }
};

// A backend that counts the vector operations a kernel executes (arithmetic, compare, logic,
// blend, movemask; not loads, stores or constants), per thread. The benchmark runs each batched
// kernel once through it to state the kernel's vector-operation count per case, and its lower
// bound on time per port class, after AMD Zen's FP unit: multiplications, FMAs, divisions, square
// roots and blends issue on FP0/1, additions, subtractions, compares and min/max on FP2/3, logic
// ops anywhere. (`isect bench` measures this on the machine it runs on: its "pipe probe" header
// line times a compare, a min and a blend interleaved with FMAs and with additions.) ops() counts
// all; mul_ops() and add_ops() the two arithmetic classes. Each type's operation costs its
// instructions: f8, f4 and d4 one, d8 two (two 4-lane halves). Conversions: 8 floats to doubles 2
// (vcvtps2pd of each half, the upper one reading its half from memory or a vextractf128, counted
// with it), 8 doubles to floats 3 (two vcvtpd2ps and an insert), 4 either way 1; a float mask
// widened to doubles 4 (8 lanes) / 1 (4 lanes), a double mask narrowed 5 / 2.
namespace counting {
inline std::uint64_t& ops() {
  static thread_local std::uint64_t n = 0;
  return n;
}
inline std::uint64_t& mul_ops() {
  static thread_local std::uint64_t n = 0;
  return n;
}
inline std::uint64_t& add_ops() {
  static thread_local std::uint64_t n = 0;
  return n;
}
inline void reset() { ops() = mul_ops() = add_ops() = 0; }
inline void count_mul(unsigned k = 1) { ops() += k; mul_ops() += k; }
inline void count_add(unsigned k = 1) { ops() += k; add_ops() += k; }

// Instructions per operation of a native type.
template <class V> struct Cost { static constexpr unsigned k = 1; };
template <> struct Cost<d8> { static constexpr unsigned k = 2; };
template <> struct Cost<md8> { static constexpr unsigned k = 2; };

template <class V> struct Num { V x; };  // a counted vector of numbers
template <class V> struct Msk { V x; };  // a counted mask
using F = Num<f8>;
using M = Msk<m8>;
using D = Num<d8>;
using MD = Msk<md8>;
using F4 = Num<f4>;
using M4 = Msk<m4>;
using D4 = Num<d4>;
using MD4 = Msk<md4>;

inline F load(const float* p) { return {simd8::load(p)}; }
inline void store(float* p, F a) { simd8::store(p, a.x); }
inline F splat(float x) { return {simd8::splat(x)}; }
inline F zero() { return {simd8::zero()}; }
inline M mask_none() { return {simd8::mask_none()}; }
inline M mask_all() { return {simd8::mask_all()}; }

#define ISECT_COUNT_ARITH(op, cls)                                              \
  template <class V> inline Num<V> operator op(Num<V> a, Num<V> b) {          \
    cls(Cost<V>::k);                                                           \
    return {a.x op b.x};                                                       \
  }
ISECT_COUNT_ARITH(+, count_add)
ISECT_COUNT_ARITH(-, count_add)
ISECT_COUNT_ARITH(*, count_mul)
ISECT_COUNT_ARITH(/, count_mul)
#undef ISECT_COUNT_ARITH
#define ISECT_COUNT_CMP(op)                                                     \
  template <class V> inline auto operator op(Num<V> a, Num<V> b) {            \
    count_add(Cost<V>::k);                                                     \
    return Msk<decltype(a.x op b.x)>{a.x op b.x};                              \
  }
ISECT_COUNT_CMP(<)
ISECT_COUNT_CMP(<=)
ISECT_COUNT_CMP(>)
ISECT_COUNT_CMP(>=)
ISECT_COUNT_CMP(==)
ISECT_COUNT_CMP(!=)
#undef ISECT_COUNT_CMP
template <class V> inline Num<V> operator-(Num<V> a) { ops() += Cost<V>::k; return {-a.x}; }
template <class V> inline Num<V> sqrt(Num<V> a) { count_mul(Cost<V>::k); return {simd8::sqrt(a.x)}; }
template <class V> inline Num<V> abs(Num<V> a) { ops() += Cost<V>::k; return {simd8::abs(a.x)}; }
template <class V> inline Num<V> min(Num<V> a, Num<V> b) { count_add(Cost<V>::k); return {simd8::min(a.x, b.x)}; }
template <class V> inline Num<V> max(Num<V> a, Num<V> b) { count_add(Cost<V>::k); return {simd8::max(a.x, b.x)}; }
template <class V> inline Num<V> fma(Num<V> a, Num<V> b, Num<V> c) { count_mul(Cost<V>::k); return {simd8::fma(a.x, b.x, c.x)}; }
template <class V> inline Num<V> fms(Num<V> a, Num<V> b, Num<V> c) { count_mul(Cost<V>::k); return {simd8::fms(a.x, b.x, c.x)}; }
template <class V> inline Num<V> copysign(Num<V> a, Num<V> b) { ops() += 3 * Cost<V>::k; return {simd8::copysign(a.x, b.x)}; }
template <class V> inline auto finite(Num<V> a) {  // abs + compare
  ops() += Cost<V>::k;
  count_add(Cost<V>::k);
  return Msk<decltype(simd8::finite(a.x))>{simd8::finite(a.x)};
}
template <class V> inline Msk<V> operator&(Msk<V> a, Msk<V> b) { ops() += Cost<V>::k; return {a.x & b.x}; }
template <class V> inline Msk<V> operator|(Msk<V> a, Msk<V> b) { ops() += Cost<V>::k; return {a.x | b.x}; }
template <class V> inline Msk<V> operator^(Msk<V> a, Msk<V> b) { ops() += Cost<V>::k; return {a.x ^ b.x}; }
template <class V> inline Msk<V> andnot(Msk<V> a, Msk<V> b) { ops() += Cost<V>::k; return {simd8::andnot(a.x, b.x)}; }
template <class MV, class V> inline Num<V> select(Msk<MV> m, Num<V> a, Num<V> b) {
  count_mul(Cost<V>::k);
  return {simd8::select(m.x, a.x, b.x)};
}
template <class MV, class V> inline Num<V> keep(Msk<MV> m, Num<V> a) { ops() += Cost<V>::k; return {simd8::keep(m.x, a.x)}; }
// movemask: one instruction per 4 or 8 lanes; an 8-lane double mask also a shift and an or.
template <class V> inline unsigned bits(Msk<V> m) { ops() += Cost<V>::k == 2 ? 3 : 1; return simd8::bits(m.x); }
template <class V> inline bool any(Msk<V> m) { ops() += Cost<V>::k == 2 ? 3 : 1; return simd8::any(m.x); }
inline D to_double(F a) { ops() += 2; return {simd8::to_double(a.x)}; }
inline F to_float(D a) { ops() += 3; return {simd8::to_float(a.x)}; }
inline MD to_double(M m) { ops() += 4; return {simd8::to_double(m.x)}; }
inline M to_float(MD m) { ops() += 5; return {simd8::to_float(m.x)}; }
inline D4 to_double(F4 a) { ops() += 1; return {simd8::to_double(a.x)}; }
inline F4 to_float(D4 a) { ops() += 1; return {simd8::to_float(a.x)}; }
inline MD4 to_double(M4 m) { ops() += 1; return {simd8::to_double(m.x)}; }
inline M4 to_float(MD4 m) { ops() += 2; return {simd8::to_float(m.x)}; }

struct Backend {
  using F = counting::F;
  using M = counting::M;
  using D = counting::D;
  using MD = counting::MD;
  using F4 = counting::F4;
  using M4 = counting::M4;
  using D4 = counting::D4;
  using MD4 = counting::MD4;
  static F load(const float* p) { return counting::load(p); }
  static void store(float* p, F a) { counting::store(p, a); }
  static F splat(float x) { return counting::splat(x); }
  static M none() { return counting::mask_none(); }
  static D splatd(double x) { return {simd8::splatd(x)}; }
  static void stored(double* p, D a) { simd8::store(p, a.x.lo); simd8::store(p + 4, a.x.hi); }
  static D loadd(const double* p) { return {{simd8::load4(p), simd8::load4(p + 4)}}; }
  static D4 loadd4(const double* p) { return {simd8::load4(p)}; }
  static M from_bits(unsigned b) { return {simd8::from_bits(b)}; }
  static F4 load4(const float* p) { return {simd8::load4(p)}; }
  static void store4(float* p, F4 a) { simd8::store(p, a.x); }
  static F4 splat4(float x) { return {simd8::splat4(x)}; }
  static D4 splatd4(double x) { return {simd8::splatd4(x)}; }
  template <int H> static D4 half(D a) { return {H ? a.x.hi : a.x.lo}; }  // a register of the pair: free
  template <int H> static F4 half(F a) {
    if (H) ++ops();  // vextractf128
    return {H ? simd8::high(a.x) : simd8::low(a.x)};
  }
};
}  // namespace counting

}  // inline namespace avx2 / portable

}  // namespace isect::simd8
