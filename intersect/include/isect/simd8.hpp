// isect/simd8.hpp — eight float lanes: AVX2 intrinsics when the build targets AVX2, plain arrays
// otherwise. The batched kernels (batch8.hpp) are written once against this interface.
//
// Precision contract
// - Every operation is one IEEE-754 binary32 operation per lane, correctly rounded (+ - * / sqrt),
//   so a kernel gives the same bits on both backends and the same bits as scalar code doing the
//   same operations in the same order. No FMA unless `fma()` is called (std::fma on the portable
//   backend, vfmadd on AVX2 when __FMA__ is defined, std::fma per lane otherwise).
// - Comparisons follow C++: <, <=, >, >=, == are false when either side is NaN; != is true.
// - min(a, b) / max(a, b) are `a < b ? a : b` / `a > b ? a : b` (the semantics of vminps/vmaxps:
//   the second operand when either is NaN). std::min(a, b) is `b < a ? b : a` == min(b, a).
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

struct f8 { __m256 v; };
struct m8 { __m256 v; };  // each lane all ones (true) or all zeros (false)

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

// Eight double lanes (two 4-lane halves), for kernels whose twin computes in double.
struct d8 { __m256d lo, hi; };
struct md8 { __m256d lo, hi; };
inline d8 to_double(f8 a) {
  return {_mm256_cvtps_pd(_mm256_castps256_ps128(a.v)), _mm256_cvtps_pd(_mm256_extractf128_ps(a.v, 1))};
}
inline f8 to_float(d8 a) {  // round to nearest, as a C++ conversion
  return {_mm256_set_m128(_mm256_cvtpd_ps(a.hi), _mm256_cvtpd_ps(a.lo))};
}
inline d8 splatd(double x) { return {_mm256_set1_pd(x), _mm256_set1_pd(x)}; }
#define ISECT_D8_OP(op, fn) inline d8 operator op(d8 a, d8 b) { return {fn(a.lo, b.lo), fn(a.hi, b.hi)}; }
ISECT_D8_OP(+, _mm256_add_pd)
ISECT_D8_OP(-, _mm256_sub_pd)
ISECT_D8_OP(*, _mm256_mul_pd)
ISECT_D8_OP(/, _mm256_div_pd)
#undef ISECT_D8_OP
inline d8 abs(d8 a) {
  const __m256d s = _mm256_set1_pd(-0.0);
  return {_mm256_andnot_pd(s, a.lo), _mm256_andnot_pd(s, a.hi)};
}
inline d8 min(d8 a, d8 b) { return {_mm256_min_pd(a.lo, b.lo), _mm256_min_pd(a.hi, b.hi)}; }
inline d8 max(d8 a, d8 b) { return {_mm256_max_pd(a.lo, b.lo), _mm256_max_pd(a.hi, b.hi)}; }
#define ISECT_D8_CMP(op, imm) \
  inline md8 operator op(d8 a, d8 b) { return {_mm256_cmp_pd(a.lo, b.lo, imm), _mm256_cmp_pd(a.hi, b.hi, imm)}; }
ISECT_D8_CMP(<, _CMP_LT_OQ)
ISECT_D8_CMP(<=, _CMP_LE_OQ)
ISECT_D8_CMP(>, _CMP_GT_OQ)
ISECT_D8_CMP(>=, _CMP_GE_OQ)
#undef ISECT_D8_CMP
inline md8 operator&(md8 a, md8 b) { return {_mm256_and_pd(a.lo, b.lo), _mm256_and_pd(a.hi, b.hi)}; }
inline md8 operator|(md8 a, md8 b) { return {_mm256_or_pd(a.lo, b.lo), _mm256_or_pd(a.hi, b.hi)}; }
#if defined(__GNUC__) && !defined(__clang__)
inline __m256d blendv_pd(__m256d a, __m256d b, __m256d m) {  // see select(m8, ...)
  __m256d r;
  __asm__("vblendvpd %3, %2, %1, %0" : "=x"(r) : "x"(a), "x"(b), "x"(m));
  return r;
}
#else
inline __m256d blendv_pd(__m256d a, __m256d b, __m256d m) { return _mm256_blendv_pd(a, b, m); }
#endif
inline d8 select(md8 m, d8 a, d8 b) { return {blendv_pd(a.lo, b.lo, m.lo), blendv_pd(a.hi, b.hi, m.hi)}; }
inline unsigned bits(md8 m) {
  return unsigned(_mm256_movemask_pd(m.lo)) | (unsigned(_mm256_movemask_pd(m.hi)) << 4);
}
// A float-lane mask widened to double lanes.
inline md8 to_double(m8 m) {
  const __m256i w = _mm256_castps_si256(m.v);
  return {_mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(w))),
          _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(w, 1)))};
}
// copysign(mag, sgn) per lane, as std::copysign.
inline f8 copysign(f8 mag, f8 sgn) {
  const __m256 s = _mm256_set1_ps(-0.0f);
  return {_mm256_or_ps(_mm256_andnot_ps(s, mag.v), _mm256_and_ps(s, sgn.v))};
}
inline m8 from_bits(unsigned b) {
  const __m256i sel = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i x = _mm256_and_si256(_mm256_set1_epi32(int(b)), sel);
  return {_mm256_castsi256_ps(_mm256_cmpeq_epi32(x, sel))};
}

#else  // portable

struct f8 { float v[8]; };
struct m8 { std::uint32_t v[8]; };

inline f8 load(const float* p) { f8 r; std::memcpy(r.v, p, sizeof r.v); return r; }
inline void store(float* p, f8 a) { std::memcpy(p, a.v, sizeof a.v); }
inline f8 splat(float x) { f8 r; for (float& e : r.v) e = x; return r; }
inline f8 zero() { return splat(0.0f); }

#define ISECT_SIMD8_MAP2(op)                           \
  inline f8 operator op(f8 a, f8 b) {                  \
    f8 r;                                              \
    for (int i = 0; i < 8; ++i) r.v[i] = a.v[i] op b.v[i]; \
    return r;                                          \
  }
ISECT_SIMD8_MAP2(+)
ISECT_SIMD8_MAP2(-)
ISECT_SIMD8_MAP2(*)
ISECT_SIMD8_MAP2(/)
#undef ISECT_SIMD8_MAP2
inline f8 operator-(f8 a) { for (float& e : a.v) e = -e; return a; }
inline f8 sqrt(f8 a) { for (float& e : a.v) e = std::sqrt(e); return a; }
inline f8 abs(f8 a) { for (float& e : a.v) e = std::fabs(e); return a; }
inline f8 min(f8 a, f8 b) { for (int i = 0; i < 8; ++i) a.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i]; return a; }
inline f8 max(f8 a, f8 b) { for (int i = 0; i < 8; ++i) a.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i]; return a; }
inline f8 fma(f8 a, f8 b, f8 c) { for (int i = 0; i < 8; ++i) a.v[i] = std::fma(a.v[i], b.v[i], c.v[i]); return a; }
inline f8 fms(f8 a, f8 b, f8 c) { for (int i = 0; i < 8; ++i) a.v[i] = std::fma(a.v[i], b.v[i], -c.v[i]); return a; }

#define ISECT_SIMD8_CMP(op)                                              \
  inline m8 operator op(f8 a, f8 b) {                                    \
    m8 r;                                                                \
    for (int i = 0; i < 8; ++i) r.v[i] = (a.v[i] op b.v[i]) ? ~0u : 0u; \
    return r;                                                            \
  }
ISECT_SIMD8_CMP(<)
ISECT_SIMD8_CMP(<=)
ISECT_SIMD8_CMP(>)
ISECT_SIMD8_CMP(>=)
ISECT_SIMD8_CMP(==)
ISECT_SIMD8_CMP(!=)
#undef ISECT_SIMD8_CMP

inline m8 operator&(m8 a, m8 b) { for (int i = 0; i < 8; ++i) a.v[i] &= b.v[i]; return a; }
inline m8 operator|(m8 a, m8 b) { for (int i = 0; i < 8; ++i) a.v[i] |= b.v[i]; return a; }
inline m8 operator^(m8 a, m8 b) { for (int i = 0; i < 8; ++i) a.v[i] ^= b.v[i]; return a; }
inline m8 andnot(m8 a, m8 b) { for (int i = 0; i < 8; ++i) b.v[i] &= ~a.v[i]; return b; }
inline m8 mask_none() { m8 r; for (auto& e : r.v) e = 0u; return r; }
inline m8 mask_all() { m8 r; for (auto& e : r.v) e = ~0u; return r; }
inline f8 select(m8 m, f8 a, f8 b) { for (int i = 0; i < 8; ++i) if (m.v[i]) a.v[i] = b.v[i]; return a; }
inline f8 keep(m8 m, f8 a) { for (int i = 0; i < 8; ++i) if (!m.v[i]) a.v[i] = 0.0f; return a; }
inline unsigned bits(m8 m) { unsigned b = 0; for (int i = 0; i < 8; ++i) b |= (m.v[i] >> 31) << i; return b; }
inline bool any(m8 m) { return bits(m) != 0; }

struct d8 { double v[8]; };
struct md8 { std::uint64_t v[8]; };
inline d8 to_double(f8 a) { d8 r; for (int i = 0; i < 8; ++i) r.v[i] = double(a.v[i]); return r; }
inline f8 to_float(d8 a) { f8 r; for (int i = 0; i < 8; ++i) r.v[i] = float(a.v[i]); return r; }
inline d8 splatd(double x) { d8 r; for (double& e : r.v) e = x; return r; }
#define ISECT_D8_OP(op) \
  inline d8 operator op(d8 a, d8 b) { for (int i = 0; i < 8; ++i) a.v[i] = a.v[i] op b.v[i]; return a; }
ISECT_D8_OP(+)
ISECT_D8_OP(-)
ISECT_D8_OP(*)
ISECT_D8_OP(/)
#undef ISECT_D8_OP
inline d8 abs(d8 a) { for (double& e : a.v) e = std::fabs(e); return a; }
inline d8 min(d8 a, d8 b) { for (int i = 0; i < 8; ++i) a.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i]; return a; }
inline d8 max(d8 a, d8 b) { for (int i = 0; i < 8; ++i) a.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i]; return a; }
#define ISECT_D8_CMP(op)                                                              \
  inline md8 operator op(d8 a, d8 b) {                                                \
    md8 r;                                                                            \
    for (int i = 0; i < 8; ++i) r.v[i] = (a.v[i] op b.v[i]) ? ~std::uint64_t(0) : 0u; \
    return r;                                                                         \
  }
ISECT_D8_CMP(<)
ISECT_D8_CMP(<=)
ISECT_D8_CMP(>)
ISECT_D8_CMP(>=)
#undef ISECT_D8_CMP
inline md8 operator&(md8 a, md8 b) { for (int i = 0; i < 8; ++i) a.v[i] &= b.v[i]; return a; }
inline md8 operator|(md8 a, md8 b) { for (int i = 0; i < 8; ++i) a.v[i] |= b.v[i]; return a; }
inline d8 select(md8 m, d8 a, d8 b) { for (int i = 0; i < 8; ++i) if (m.v[i]) a.v[i] = b.v[i]; return a; }
inline unsigned bits(md8 m) { unsigned b = 0; for (int i = 0; i < 8; ++i) b |= unsigned(m.v[i] >> 63) << i; return b; }
inline md8 to_double(m8 m) { md8 r; for (int i = 0; i < 8; ++i) r.v[i] = m.v[i] ? ~std::uint64_t(0) : 0u; return r; }
inline f8 copysign(f8 mag, f8 sgn) { for (int i = 0; i < 8; ++i) mag.v[i] = std::copysign(mag.v[i], sgn.v[i]); return mag; }
inline m8 from_bits(unsigned b) { m8 r; for (int i = 0; i < 8; ++i) r.v[i] = ((b >> i) & 1u) ? ~0u : 0u; return r; }

#endif

// |x| < inf: false for +-inf and NaN.
inline m8 finite(f8 a) { return abs(a) < splat(INFINITY); }

// The native backend as a type, for kernels written as templates on the backend.
struct Native {
  using F = f8;
  using M = m8;
  static F load(const float* p) { return simd8::load(p); }
  static void store(float* p, F a) { simd8::store(p, a); }
  static F splat(float x) { return simd8::splat(x); }
  static M none() { return simd8::mask_none(); }
  using D = d8;
  using MD = md8;
  static D splatd(double x) { return simd8::splatd(x); }
  static M from_bits(unsigned b) { return simd8::from_bits(b); }
};

// A backend that counts the vector operations a kernel executes (arithmetic, compare, logic,
// blend, movemask; not loads, stores or constants), per thread. The benchmark runs each batched
// kernel once through it to state the kernel's vector-operation count per case, and its lower
// bound on time per port class, after AMD Zen's FP unit: multiplications, FMAs, divisions, square
// roots and blends issue on FP0/1, additions, subtractions, compares and min/max on FP2/3, logic
// ops anywhere. (`isect bench` measures this on the machine it runs on: its "pipe probe" header
// line times a compare, a min and a blend interleaved with FMAs and with additions.) ops() counts
// all; mul_ops() and add_ops() the two arithmetic classes.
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
struct F { f8 x; };
struct M { m8 x; };
inline F load(const float* p) { return {simd8::load(p)}; }
inline void store(float* p, F a) { simd8::store(p, a.x); }
inline F splat(float x) { return {simd8::splat(x)}; }
inline F zero() { return {simd8::zero()}; }
#define ISECT_COUNT_F2(op, cls) inline F operator op(F a, F b) { cls(); return {a.x op b.x}; }
ISECT_COUNT_F2(+, count_add)
ISECT_COUNT_F2(-, count_add)
ISECT_COUNT_F2(*, count_mul)
ISECT_COUNT_F2(/, count_mul)
#undef ISECT_COUNT_F2
#define ISECT_COUNT_M2(op) inline M operator op(F a, F b) { count_add(); return {a.x op b.x}; }
ISECT_COUNT_M2(<)
ISECT_COUNT_M2(<=)
ISECT_COUNT_M2(>)
ISECT_COUNT_M2(>=)
ISECT_COUNT_M2(==)
ISECT_COUNT_M2(!=)
#undef ISECT_COUNT_M2
inline F operator-(F a) { ++ops(); return {-a.x}; }
inline F sqrt(F a) { count_mul(); return {simd8::sqrt(a.x)}; }
inline F abs(F a) { ++ops(); return {simd8::abs(a.x)}; }
inline F min(F a, F b) { count_add(); return {simd8::min(a.x, b.x)}; }
inline F max(F a, F b) { count_add(); return {simd8::max(a.x, b.x)}; }
inline F fma(F a, F b, F c) { count_mul(); return {simd8::fma(a.x, b.x, c.x)}; }
inline F fms(F a, F b, F c) { count_mul(); return {simd8::fms(a.x, b.x, c.x)}; }
inline M operator&(M a, M b) { ++ops(); return {a.x & b.x}; }
inline M operator|(M a, M b) { ++ops(); return {a.x | b.x}; }
inline M operator^(M a, M b) { ++ops(); return {a.x ^ b.x}; }
inline M andnot(M a, M b) { ++ops(); return {simd8::andnot(a.x, b.x)}; }
inline M mask_none() { return {simd8::mask_none()}; }
inline M mask_all() { return {simd8::mask_all()}; }
inline F select(M m, F a, F b) { count_mul(); return {simd8::select(m.x, a.x, b.x)}; }
inline F keep(M m, F a) { ++ops(); return {simd8::keep(m.x, a.x)}; }
inline unsigned bits(M m) { ++ops(); return simd8::bits(m.x); }
inline bool any(M m) { ++ops(); return simd8::any(m.x); }
inline M finite(F a) { ++ops(); count_add(); return {simd8::finite(a.x)}; }  // abs + compare
inline F copysign(F a, F b) { ops() += 3; return {simd8::copysign(a.x, b.x)}; }
// Double lanes: each operation is two 4-lane instructions and counts 2.
struct D { d8 x; };
struct MD { md8 x; };
inline D to_double(F a) { ops() += 2; return {simd8::to_double(a.x)}; }
inline F to_float(D a) { ops() += 3; return {simd8::to_float(a.x)}; }
inline MD to_double(M m) { ops() += 4; return {simd8::to_double(m.x)}; }
#define ISECT_COUNT_D2(op, cls) inline D operator op(D a, D b) { cls(2); return {a.x op b.x}; }
ISECT_COUNT_D2(+, count_add)
ISECT_COUNT_D2(-, count_add)
ISECT_COUNT_D2(*, count_mul)
ISECT_COUNT_D2(/, count_mul)
#undef ISECT_COUNT_D2
#define ISECT_COUNT_DM(op) inline MD operator op(D a, D b) { count_add(2); return {a.x op b.x}; }
ISECT_COUNT_DM(<)
ISECT_COUNT_DM(<=)
ISECT_COUNT_DM(>)
ISECT_COUNT_DM(>=)
#undef ISECT_COUNT_DM
inline D abs(D a) { ops() += 2; return {simd8::abs(a.x)}; }
inline D min(D a, D b) { count_add(2); return {simd8::min(a.x, b.x)}; }
inline D max(D a, D b) { count_add(2); return {simd8::max(a.x, b.x)}; }
inline MD operator&(MD a, MD b) { ops() += 2; return {a.x & b.x}; }
inline MD operator|(MD a, MD b) { ops() += 2; return {a.x | b.x}; }
inline D select(MD m, D a, D b) { count_mul(2); return {simd8::select(m.x, a.x, b.x)}; }
inline unsigned bits(MD m) { ops() += 3; return simd8::bits(m.x); }
struct Backend {
  using F = counting::F;
  using M = counting::M;
  static F load(const float* p) { return counting::load(p); }
  static void store(float* p, F a) { counting::store(p, a); }
  static F splat(float x) { return counting::splat(x); }
  static M none() { return counting::mask_none(); }
  using D = counting::D;
  using MD = counting::MD;
  static D splatd(double x) { return {simd8::splatd(x)}; }
  static M from_bits(unsigned b) { return {simd8::from_bits(b)}; }
};
}  // namespace counting

}  // inline namespace avx2 / portable

}  // namespace isect::simd8
