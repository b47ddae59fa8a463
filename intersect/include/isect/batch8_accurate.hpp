// isect/batch8_accurate.hpp — the accurate rungs, batched: float input, double arithmetic (two
// 4 x f64 halves per pack, simd8.hpp), eight (ray, shape) pairs at a time, or (watertight) one ray
// against eight triangles. The layouts and structs are batch8.hpp's.
//
// Precision contract (every kernel here)
// - Bit-identical to its scalar twin, a registry method (triangle::watertight_accurate<float>,
//   triangle::segura_feito_accurate<float>, sphere::stable_accurate<float>,
//   box::slab_robust_accurate<float>): the twin's double operations in the twin's order, the same
//   conversions (float to double exact, double to float to nearest), the same certificate test of
//   the double t. A lane the twin finishes on a rare path (watertight's exact fallback at a zero
//   edge function, a t the certificate rejects: the double-word recomputation) is answered by the
//   twin itself. So each twin's contract (decision, certified t, NaN/Inf handling) holds lane by
//   lane. tests/intersect/batch8_accurate.cpp checks this on random and adversarial input on both
//   backends.
// - Where the twin tests its input first (valid_ray, finite shape), the kernels rely on NaN/Inf
//   propagating through the arithmetic into a non-finite or unordered value that fails the same
//   decision, and test explicitly only what could pass otherwise (named at each kernel).
//
// Each kernel is a template on the backend (simd8::Native or simd8::counting::Backend).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "isect/batch8.hpp"
#include "isect/box_slab_robust_accurate.hpp"
#include "isect/certified_t.hpp"
#include "isect/simd8.hpp"
#include "isect/sphere_stable_accurate.hpp"
#include "isect/triangle_segura_feito_accurate.hpp"
#include "isect/triangle_watertight_accurate.hpp"
#include "isect/types.hpp"

namespace isect::batch8 {
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

// The largest double whose rounding to float is finite (accurate::kFloatOverflow's predecessor):
// t <= min(this, tmax) is accurate::in_range's upper half.
constexpr double kBelowFloatOverflow = 0x1.fffffefffffffp127;
static_assert(kBelowFloatOverflow < accurate::kFloatOverflow, "the predecessor");

// One ray for watertight_accurate's one-ray kernel: the twin's per-ray shear in double (wt_ray on
// the ray converted to double), the component arrays of its axes as byte offsets (as in
// WatertightOneRay), and the certificate's per-ray factors |Sz| and |d_kz| 2^-23. Build it with
// watertight_accurate_one_ray(); a default one is invalid: every lane misses.
struct WatertightAccurateOneRay {
  Ray<float> ray;
  double sx = 0, sy = 0, sz = 0;  // the twin's shear constants, in double
  double ox = 0, oy = 0, oz = 0;  // the origin's kx, ky and kz components
  double asz = 0, cz = 0;         // |Sz| and |d_kz| 2^-23
  double thi = 0;                 // min(the largest double below the float overflow, tmax)
  std::ptrdiff_t bx = 0, by = 0, bz = 0;
  bool valid = false;
  WatertightAccurateOneRay() = default;
  explicit WatertightAccurateOneRay(const Ray<float>& r) : ray(r) {
    namespace td = isect::triangle::detail;
    const Ray<double> rd = td::wt_acc_widen(r);
    const td::WtRay<double> w = td::wt_ray(rd);
    constexpr std::ptrdiff_t a = sizeof(float) * kWidth;
    sx = w.sx; sy = w.sy; sz = w.sz;
    ox = w.ox; oy = w.oy; oz = w.oz;
    asz = std::fabs(w.sz);
    cz = std::fabs(td::wt_at(rd.d, w.k.z)) * td::kWtAccFar;
    bx = a * w.k.x; by = a * w.k.y; bz = a * w.k.z;
    thi = kBelowFloatOverflow < double(r.tmax) ? kBelowFloatOverflow : double(r.tmax);
    valid = valid_ray_bitwise(r);
  }
};
inline WatertightAccurateOneRay watertight_accurate_one_ray(const Ray<float>& r) { return WatertightAccurateOneRay(r); }

namespace detail {

#if defined(__GNUC__)
#define ISECT_BATCH8_LAMBDA __attribute__((always_inline))
#else
#define ISECT_BATCH8_LAMBDA
#endif

// Sheared vertices of half a pack in double (the twin's wt_shear on the converted input).
template <class D4> struct WtAccSheared {
  D4 x, y, z;
};

// The extent of triangles 4h..4h+3 as the twin's wt_acc_diam, in float lanes.
template <class B> ISECT_BATCH8_KERNEL typename B::F4 wt_acc_diam4(const Triangles8& s, int h) {
  using F4 = typename B::F4;
  auto ld = [&](const float* p) { return B::load4(p + 4 * h); };
  auto ext = [](F4 a, F4 b, F4 c) { return max(max(a, b), c) - min(min(a, b), c); };
  return max(max(ext(ld(s.ax), ld(s.bx), ld(s.cx)), ext(ld(s.ay), ld(s.by), ld(s.cy))), ext(ld(s.az), ld(s.bz), ld(s.cz)));
}

// Both watertight_accurate kernels from the sheared vertices on, for half a pack (lanes
// 4h..4h+3: the two halves one after the other keep the double values of one half in registers;
// computed side by side, as 8-lane doubles, they spilled): the twin's edge functions, sign test,
// det, T', reciprocal, t, u, v, its certificate and range test (on the double t, against tmin and
// thi = min(the largest double below accurate::kFloatOverflow, tmax)). The twin's usual path needs det
// and t finite; no separate test: the certificate's strict comparison fails for an infinite or NaN
// t (det is finite when t is: t = T' Sz / det, and g > 0 makes det non-zero). Lanes that are
// neither mixed-sign misses nor certified go to the twin (bits of `sl`); the certificate and the
// triangles' extent are computed only when some lane of the half is on the usual path. Returns the
// half's hit bits (in place: 4h..4h+3).
template <class B>
ISECT_BATCH8_KERNEL unsigned wt_acc_tail(const WtAccSheared<typename B::D4>& A, const WtAccSheared<typename B::D4>& Bv,
                                         const WtAccSheared<typename B::D4>& C, typename B::D4 sz, typename B::D4 asz,
                                         typename B::D4 cz, const Triangles8& s, int h, typename B::D4 tmin,
                                         typename B::D4 thi, TriangleHits8& out, unsigned& sl,
                                         const double* plane = nullptr) {
  using D4 = typename B::D4;
  using F4 = typename B::F4;
  const D4 zero = B::splatd4(0.0);
  const D4 U = C.x * Bv.y - C.y * Bv.x;
  const D4 V = A.x * C.y - A.y * C.x;
  const D4 W = Bv.x * A.y - Bv.y * A.x;
  const D4 g = max(min(min(U, V), W), -max(max(U, V), W));
  const auto mixed = g < zero;
  const auto fast = g > zero;
  if (!any(fast)) {  // every lane a mixed-sign miss or the twin's exact fallback
    const F4 fz = B::splat4(0.0f);
    B::store4(out.t + 4 * h, fz); B::store4(out.u + 4 * h, fz); B::store4(out.v + 4 * h, fz);
    sl |= (~bits(mixed) & 0xfu) << (4 * h);
    return 0;
  }
  const D4 det = (U + V) + W;
  const D4 tn = (U * A.z + V * Bv.z) + W * C.z;
  const D4 inv = B::splatd4(1.0) / det;
  const D4 t = tn * (sz * inv);
  // The certificate (triangle::detail::wt_acc_certified).
  const D4 at = abs(t);
  const D4 dm = to_double(wt_acc_diam4<B>(s, h));
  const D4 q = dm + at * cz;
  const D4 p = asz * dm + at;
  const auto cert = (p * (q * q)) < (at * abs(det)) * B::splatd4(isect::triangle::detail::kWtAccCert);
  const auto done = fast & cert;
  // accurate::in_range on t: tmin <= t <= tmax and RN_f(t) finite, as t <= thi.
  auto in = done & (t >= tmin) & (t <= thi);
  auto decided = mixed | done;
  D4 x = t;
  if (plane) {
    // The pack's plane t given (PlaneT8 of lanes 4h..4h+3): the lanes the certificate rejects
    // whose det and t are finite take the twin's refined t here (wt_acc_refined_t: plane_t_dw's
    // high part, or t where that is NaN) and its range test on it.
    const D4 big = B::splatd4(std::numeric_limits<double>::max());
    const auto refine = andnot(cert, fast & (abs(det) <= big) & (abs(t) <= big));
    const D4 p = B::loadd4(plane + 4 * h);
    x = select(refine, t, select(p != p, p, t));
    in = in | (refine & (x >= tmin) & (x <= thi));
    decided = decided | refine;
  }
  const auto hit = to_float(in);
  B::store4(out.t + 4 * h, keep(hit, to_float(x)));
  B::store4(out.u + 4 * h, keep(hit, to_float(V * inv)));
  B::store4(out.v + 4 * h, keep(hit, to_float(W * inv)));
  sl |= (~bits(decided) & 0xfu) << (4 * h);  // the twin for these
  return bits(hit) << (4 * h);
}

// Twin: triangle::watertight_accurate<float>. The per-lane axes are chosen on the float direction
// (the same comparisons as the twin's on the exact double conversion) and the components picked
// by blends in float before their conversion, as in batch8's watertight kernel; the rest is the
// twin's double arithmetic, half a pack at a time. Input checks as in batch8's watertight: a
// non-finite vertex or origin, or a zero direction, ends in a NaN or infinite edge function (mixed
// signs: a miss; else the twin, or a t the certificate rejects); an infinite direction gives
// Sz = 0 and t = 0, which the certificate rejects (0 < 0 is false); a tmin of -inf would pass
// t >= tmin and is replaced by NaN; a NaN tmax and tmin > tmax fail the range test.
// plane: the pack's plane t (PlaneT8), or null (the rejected lanes then go to the twin).
template <class B>
ISECT_BATCH8_KERNEL unsigned watertight_accurate(const Rays8& r, const Triangles8& s, TriangleHits8& out,
                                                 const PlaneT8* plane = nullptr) {
  using F = typename B::F;
  using M = typename B::M;
  using D = typename B::D;
  const F dx = B::load(r.dx), dy = B::load(r.dy), dz = B::load(r.dz);
  const F tmin = B::load(r.tmin), tmax = B::load(r.tmax);
  const F adx = abs(dx), ady = abs(dy), adz = abs(dz);
  const M xy = adx >= ady;
  const M k2 = max(ady, adx) < adz;
  const M k0 = andnot(k2, xy);
  auto cx = [&](F x, F y) { return select(k0, x, y); };
  auto cy = [&](F y, F z) { return select(k2, z, y); };
  auto cz = [&](F x, F y, F z) { return select(k2, select(xy, y, x), z); };
  const D dkz = to_double(cz(dx, dy, dz));
  const D sz = B::splatd(1.0) / dkz;
  const D sx = to_double(cx(dx, dy)) * sz, sy = to_double(cy(dy, dz)) * sz;
  const F fox = B::load(r.ox), foy = B::load(r.oy), foz = B::load(r.oz);
  const D ox = to_double(cx(fox, foy)), oy = to_double(cy(foy, foz)), oz = to_double(cz(fox, foy, foz));
  // A vertex's kx, ky and kz components, converted (both halves).
  const F ax = B::load(s.ax), ay = B::load(s.ay), az = B::load(s.az);
  const F bx = B::load(s.bx), by = B::load(s.by), bz = B::load(s.bz);
  const F cx_ = B::load(s.cx), cy_ = B::load(s.cy), cz_ = B::load(s.cz);
  const D pax = to_double(cx(ax, ay)), pay = to_double(cy(ay, az)), paz = to_double(cz(ax, ay, az));
  const D pbx = to_double(cx(bx, by)), pby = to_double(cy(by, bz)), pbz = to_double(cz(bx, by, bz));
  const D pcx = to_double(cx(cx_, cy_)), pcy = to_double(cy(cy_, cz_)), pcz = to_double(cz(cx_, cy_, cz_));
  const D acz = abs(dkz) * B::splatd(isect::triangle::detail::kWtAccFar);
  // tmin = -inf would pass t >= tmin: such lanes get tmin = NaN, which fails it (the twin misses).
  const D tmin_d = to_double(select(tmin > B::splat(-INFINITY), B::splat(NAN), tmin));
  const D thi = min(B::splatd(kBelowFloatOverflow), to_double(tmax));  // NaN tmax stays NaN
  unsigned sl = 0;
  // The halves by a compile-time index: with a run-time one, GCC moved the 256-bit halves through
  // general registers (`h ? a.hi : a.lo` on a loop variable): ~25 ns per pair instead of ~4.
  auto half = [&](auto hc) ISECT_BATCH8_LAMBDA {
    constexpr int h = decltype(hc)::value;
    const auto hsx = B::template half<h>(sx), hsy = B::template half<h>(sy);
    const auto hox = B::template half<h>(ox), hoy = B::template half<h>(oy), hoz = B::template half<h>(oz);
    const auto qa = B::template half<h>(paz) - hoz, qb = B::template half<h>(pbz) - hoz, qc = B::template half<h>(pcz) - hoz;
    const WtAccSheared<typename B::D4> A{(B::template half<h>(pax) - hox) - hsx * qa,
                                        (B::template half<h>(pay) - hoy) - hsy * qa, qa};
    const WtAccSheared<typename B::D4> Bv{(B::template half<h>(pbx) - hox) - hsx * qb,
                                         (B::template half<h>(pby) - hoy) - hsy * qb, qb};
    const WtAccSheared<typename B::D4> C{(B::template half<h>(pcx) - hox) - hsx * qc,
                                        (B::template half<h>(pcy) - hoy) - hsy * qc, qc};
    const auto hsz = B::template half<h>(sz);
    return wt_acc_tail<B>(A, Bv, C, hsz, abs(hsz), B::template half<h>(acz), s, h, B::template half<h>(tmin_d),
                          B::template half<h>(thi), out, sl, plane ? plane->x : nullptr);
  };
  unsigned mask = half(std::integral_constant<int, 0>{});
  mask |= half(std::integral_constant<int, 1>{});
  if (plane) {
    // Invalid input can reach the refined t (an infinite direction: Sz = 0, t = 0, rejected by
    // the certificate); the twin's first test makes such a lane a miss with zeros.
    const M valid = valid_rays<B>(r) & all_finite<B>(ax, ay, az, bx, by, bz, cx_, cy_, cz_);
    B::store(out.t, keep(valid, B::load(out.t)));
    B::store(out.u, keep(valid, B::load(out.u)));
    B::store(out.v, keep(valid, B::load(out.v)));
    mask &= bits(valid);
  }
  if (sl) mask = triangle_twin_lanes<B, &isect::triangle::watertight_accurate<float>>(nullptr, &r, s, sl, mask, out);
  return out.mask = mask;
}

// The twin's wt_shear of half h of a vertex's components for the one-ray kernel (its kx, ky, kz
// arrays picked by address). A function, not a lambda: GCC left such lambdas out of line.
template <class B>
ISECT_BATCH8_KERNEL WtAccSheared<typename B::D4> wt_acc_shear1(const WatertightAccurateOneRay& r, const float* px, int h,
                                                              typename B::D4 sx, typename B::D4 sy, typename B::D4 ox,
                                                              typename B::D4 oy, typename B::D4 oz) {
  using D4 = typename B::D4;
  const D4 qz = to_double(B::load4(component_array(px, r.bz) + 4 * h)) - oz;
  return {(to_double(B::load4(component_array(px, r.bx) + 4 * h)) - ox) - sx * qz,
          (to_double(B::load4(component_array(px, r.by) + 4 * h)) - oy) - sy * qz, qz};
}

// One ray against eight triangles: the axes and shear constants are the ray's (computed once by
// the twin's own wt_ray), the components picked by address, as in batch8's watertight_1ray. A
// valid ray has finite d[kz] and tmin.
template <class B>
ISECT_BATCH8_KERNEL unsigned watertight_accurate_1ray(const WatertightAccurateOneRay& r, const Triangles8& s,
                                                      TriangleHits8& out) {
  using D4 = typename B::D4;
  if (!r.valid) {
    const typename B::F zero = B::splat(0.0f);
    B::store(out.t, zero); B::store(out.u, zero); B::store(out.v, zero);
    return out.mask = 0;
  }
  const D4 sx = B::splatd4(r.sx), sy = B::splatd4(r.sy);
  const D4 ox = B::splatd4(r.ox), oy = B::splatd4(r.oy), oz = B::splatd4(r.oz);
  unsigned sl = 0, mask = 0;
  for (int h = 0; h < 2; ++h) {
    mask |= wt_acc_tail<B>(wt_acc_shear1<B>(r, s.ax, h, sx, sy, ox, oy, oz), wt_acc_shear1<B>(r, s.bx, h, sx, sy, ox, oy, oz),
                           wt_acc_shear1<B>(r, s.cx, h, sx, sy, ox, oy, oz), B::splatd4(r.sz), B::splatd4(r.asz),
                           B::splatd4(r.cz), s, h, B::splatd4(double(r.ray.tmin)), B::splatd4(r.thi), out, sl);
  }
  if (sl) mask = triangle_twin_lanes<B, &isect::triangle::watertight_accurate<float>>(&r.ray, nullptr, s, sl, mask, out);
  return out.mask = mask;
}

// Twin: triangle::segura_feito_accurate<float>: the twin's volumes, sign test, S, V and t in
// double, glm's cross and dot products operation for operation, and its certificate. Input checks:
// a non-finite input makes a volume non-finite (a miss, as the twin's), a zero direction makes
// S = 0 (a miss); only tmin = -inf needs a test (it would pass t >= tmin); NaN tmax and
// tmin > tmax fail the range test (on the double t, as the twin's). Lanes with a t the certificate rejects go to the twin.
// plane: the pack's plane t (PlaneT8), or null (the rejected lanes then go to the twin).
template <class B>
ISECT_BATCH8_KERNEL unsigned segura_feito_accurate(const Rays8& r, const Triangles8& s, TriangleHits8& out,
                                                   const PlaneT8* plane = nullptr) {
  using F = typename B::F;
  using D = typename B::D;
  const D zero = B::splatd(0.0);
  const D ox = to_double(B::load(r.ox)), oy = to_double(B::load(r.oy)), oz = to_double(B::load(r.oz));
  const D dx = to_double(B::load(r.dx)), dy = to_double(B::load(r.dy)), dz = to_double(B::load(r.dz));
  const F tmin = B::load(r.tmin), tmax = B::load(r.tmax);
  const D Ax = to_double(B::load(s.ax)) - ox, Ay = to_double(B::load(s.ay)) - oy, Az = to_double(B::load(s.az)) - oz;
  const D Bx = to_double(B::load(s.bx)) - ox, By = to_double(B::load(s.by)) - oy, Bz = to_double(B::load(s.bz)) - oz;
  const D Cx = to_double(B::load(s.cx)) - ox, Cy = to_double(B::load(s.cy)) - oy, Cz = to_double(B::load(s.cz)) - oz;
  // glm::cross(x, y) = (x.y*y.z - y.y*x.z, x.z*y.x - y.z*x.x, x.x*y.y - y.x*x.y);
  // glm::dot(x, y) = (x.x*y.x + x.y*y.y) + x.z*y.z.
  const D BCx = By * Cz - Cy * Bz, BCy = Bz * Cx - Cz * Bx, BCz = Bx * Cy - Cx * By;
  const D CAx = Cy * Az - Ay * Cz, CAy = Cz * Ax - Az * Cx, CAz = Cx * Ay - Ax * Cy;
  const D ABx = Ay * Bz - By * Az, ABy = Az * Bx - Bz * Ax, ABz = Ax * By - Bx * Ay;
  const D wa = (dx * BCx + dy * BCy) + dz * BCz;
  const D wb = (dx * CAx + dy * CAy) + dz * CAz;
  const D wc = (dx * ABx + dy * ABy) + dz * ABz;
  // Mixed strict signs: a miss (the twin's early out on wa, wb is part of the same test).
  const auto neg = (wa < zero) | (wb < zero) | (wc < zero);
  const auto pos = (wa > zero) | (wb > zero) | (wc > zero);
  const D S = (wa + wb) + wc;
  const D V = (Ax * BCx + Ay * BCy) + Az * BCz;
  const D t = V / S;
  // Finite volumes (their sum with S and t: any non-finite one makes it non-finite or NaN), S != 0.
  const auto ok = andnot(neg & pos, finite(((wa + wb) + (wc + S)) + t) & (S != zero));
  const D at = abs(t);
  const D m = max(max(max(max(abs(Ax), abs(Ay)), abs(Az)), max(max(abs(Bx), abs(By)), abs(Bz))),
                  max(max(abs(Cx), abs(Cy)), abs(Cz)));
  const D d1 = (abs(dx) + abs(dy)) + abs(dz);
  const auto cert = ((m * m) * (m + at * d1)) < (at * abs(S)) * B::splatd(isect::triangle::detail::kSfAccCert);
  const auto done = ok & cert;
  // accurate::in_range on t (tmin = -inf, an invalid ray, becomes NaN: it fails).
  const D tmin_d = to_double(select(tmin > B::splat(-INFINITY), B::splat(NAN), tmin));
  const D thi = min(B::splatd(kBelowFloatOverflow), to_double(tmax));
  if (plane) {
    // The pack's plane t given: the rejected lanes take the twin's refined t here (plane_t_dw's
    // high part, or t where that is NaN) and its range test on it; no lane goes to the twin.
    const D p = B::loadd(plane->x);
    const D x = select(cert, select(p != p, p, t), t);
    const auto hit = to_float(ok & (x >= tmin_d) & (x <= thi));
    B::store(out.t, keep(hit, to_float(x)));
    B::store(out.u, keep(hit, to_float(wb / S)));
    B::store(out.v, keep(hit, to_float(wc / S)));
    return out.mask = bits(hit);
  }
  const auto hit = to_float(done & (t >= tmin_d) & (t <= thi));
  B::store(out.t, keep(hit, to_float(t)));
  B::store(out.u, keep(hit, to_float(wb / S)));
  B::store(out.v, keep(hit, to_float(wc / S)));
  unsigned mask = bits(hit);
  const unsigned sl = bits(andnot(cert, ok));  // a t the certificate rejects: the twin's double words
  if (sl) mask = triangle_twin_lanes<B, &isect::triangle::segura_feito_accurate<float>>(nullptr, &r, s, sl, mask, out);
  return out.mask = mask;
}

// Twin: sphere::stable_accurate<float>: the twin's double operations, its root test and the
// choice of the first root in range. Lanes whose reported root the certificate does not cover
// (and q == 0) go to the twin. Input checks explicit (valid_rays, finite centre and r > 0), as in
// batch8's stable.
template <class B>
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
unsigned sphere_twin_lanes(const Rays8& r, const Spheres8& s, unsigned sl, unsigned mask, SphereHits8& out) {
  for (; sl; sl &= sl - 1) {
    const int i = __builtin_ctz(sl);
    const SphereHit<float> h = isect::sphere::stable_accurate<float>(get_lane(r, i), get_lane(s, i));
    out.t[i] = h.t;
    mask = (mask & ~(1u << i)) | (unsigned(h.hit) << i);
  }
  return mask;
}
template <class B>
ISECT_BATCH8_KERNEL unsigned stable_accurate(const Rays8& r, const Spheres8& s, SphereHits8& out) {
  using F = typename B::F;
  using M = typename B::M;
  using D = typename B::D;
  const F zero = B::splat(0.0f);
  const D dz0 = B::splatd(0.0);
  const F fcx = B::load(s.cx), fcy = B::load(s.cy), fcz = B::load(s.cz), frad = B::load(s.r);
  const F tmin = B::load(r.tmin), tmax = B::load(r.tmax);
  M valid = valid_rays<B>(r) & all_finite<B>(fcx, fcy, fcz, frad) & (frad > zero);
  const D dx = to_double(B::load(r.dx)), dy = to_double(B::load(r.dy)), dz = to_double(B::load(r.dz));
  const D fx = to_double(B::load(r.ox)) - to_double(fcx), fy = to_double(B::load(r.oy)) - to_double(fcy),
          fz = to_double(B::load(r.oz)) - to_double(fcz);
  const D rad = to_double(frad);
  const D a = (dx * dx + dy * dy) + dz * dz;
  const D b = (fx * dx + fy * dy) + fz * dz;
  const D ba = b / a;
  const D lx = fx - ba * dx, ly = fy - ba * dy, lz = fz - ba * dz;
  const D ll = (lx * lx + ly * ly) + lz * lz;
  const D rr = rad * rad;
  const D disc = a * (rr - ll);
  const D ff = (fx * fx + fy * fy) + fz * fz;
  const D c = ff - rr;
  // a > 0 and finite, disc >= 0 and finite, c finite (the twin's misses).
  const auto ok = to_double(valid) & (a > dz0) & finite(a) & (disc >= dz0) & finite(disc) & finite(c);
  if (!any(ok)) {
    B::store(out.t, zero);
    return out.mask = 0;
  }
  const D sq = sqrt(disc);
  const D q = -(b + copysign(sq, b));
  const auto qnz = q != dz0;
  D t0 = c / q, t1 = q / a;
  // The twin's root test (sphere::detail::st_acc_bounds and st_acc_certified, with its constants),
  // operation for operation.
  using KC = isect::sphere::detail::StAccConst;
  const D aq = abs(q), ac = abs(c);
  const D fd = sqrt(ff * a);
  const D lf = sqrt(ll * ff);
  const D e_disc = ((a * ((B::splatd(KC::disc_lf) * lf + B::splatd(KC::disc_ll) * ll) + B::splatd(KC::disc_ff) * ff)) +
                    B::splatd(KC::disc_disc) * disc) *
                   B::splatd(KC::u);
  const D qs = aq * sq;
  const D e_q = ((fd * B::splatd(KC::q_fd)) * sq + e_disc) + qs * B::splatd(KC::q_qs);
  const D e_c = ff * B::splatd(KC::c_ff) + ac * B::splatd(KC::c_c);
  const D k = B::splatd(KC::k);
  auto c_near = (e_c * qs + e_q * ac) < (k * ac) * qs;
  auto c_far = e_q < k * qs;
  const auto sw = t0 > t1;
  const D n0 = select(sw, t0, t1), n1 = select(sw, t1, t0);
  const auto c0 = (sw & c_far) | andnot(sw, c_near);
  const auto c1 = (sw & c_near) | andnot(sw, c_far);
  // accurate::in_range on the double roots (a valid ray has a finite tmin).
  const D tmin_d = to_double(tmin);
  const D thi = min(B::splatd(kBelowFloatOverflow), to_double(tmax));
  const auto in0 = (n0 >= tmin_d) & (n0 <= thi);
  const auto in1 = (n1 >= tmin_d) & (n1 <= thi);
  const auto k0 = ok & qnz & c0, k1 = ok & qnz & c1;
  const auto done = k0 & (in0 | k1);  // decided here: a certified t0 in range, or both certified
  const M hit = to_float(done & (in0 | in1));
  B::store(out.t, keep(hit, to_float(select(in0, n1, n0)) + zero));  // + 0: the twin reports a zero t as +0
  unsigned mask = bits(hit);
  const unsigned sl = bits(andnot(done, ok));
  if (sl) mask = sphere_twin_lanes<B>(r, s, sl, mask, out);
  return out.mask = mask;
}

// Twin: box::slab_robust_accurate<float>: batch8's slab_robust with the twin's widening 1.5 u of
// double and its outward rounding of the exit.
template <class B>
ISECT_BATCH8_KERNEL unsigned slab_robust_accurate(const Rays8& r, const Boxes8& s, BoxHits8& out) {
  using F = typename B::F;
  using M = typename B::M;
  using D = typename B::D;
  const F lo[3] = {B::load(s.lox), B::load(s.loy), B::load(s.loz)};
  const F hi[3] = {B::load(s.hix), B::load(s.hiy), B::load(s.hiz)};
  const F o[3] = {B::load(r.ox), B::load(r.oy), B::load(r.oz)};
  const F d[3] = {B::load(r.dx), B::load(r.dy), B::load(r.dz)};
  const F zero = B::splat(0.0f);
  M valid = valid_rays<B>(r) & all_finite<B>(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  D tn = B::splatd(-INFINITY), tf = B::splatd(INFINITY);
  for (int i = 0; i < 3; ++i) {
    valid = valid & (lo[i] <= hi[i]);
    const M par = d[i] == zero;
    valid = andnot(par & ((o[i] < lo[i]) | (o[i] > hi[i])), valid);
    const D od = to_double(o[i]), dd = to_double(d[i]);
    D t0 = (to_double(lo[i]) - od) / dd;
    D t1 = (to_double(hi[i]) - od) / dd;
    const auto negd = to_double(d[i] < zero);
    const D a = select(negd, t0, t1), b = select(negd, t1, t0);
    const auto upd = to_double(andnot(par, valid));
    tn = select(upd, tn, max(a, tn));
    tf = select(upd, tf, min(b, tf));
  }
  const D c = B::splatd(1.5 * unit_roundoff<double>());
  const D tn_lo = tn - abs(tn) * c;
  const D tf_hi = tf + abs(tf) * c;
  const F ftmax = B::load(r.tmax);
  const D tmin = to_double(B::load(r.tmin)), tmax = to_double(ftmax);
  const D enter = max(tn_lo, tmin);
  const D exit = min(tf_hi, tmax);
  const auto hit = to_double(valid) & (enter <= exit);
  D best = max(tn, tmin);
  best = select(best > exit, best, exit);
  F t = to_float(best);
  const F fmax = B::splat(std::numeric_limits<float>::max());
  t = select(t <= fmax, fmax, t);
  const D up = exit + (abs(exit) * B::splatd(isect::box::detail::exit_step<float, double>()) +
                       B::splatd(double(std::numeric_limits<float>::denorm_min())));
  F te = to_float(up);
  te = select(te > ftmax, te, ftmax);  // if (t_exit > tmax) t_exit = tmax
  const unsigned m = bits(hit);
  const M hm = B::from_bits(m);
  B::store(out.t, keep(hm, t + zero));  // + 0: the twin reports a zero t as +0, never -0
  B::store(out.t_exit, keep(hm, te + zero));
  return out.mask = m;
}

}  // namespace detail

namespace triangle {
// Eight rays against eight triangles; lane i is triangle::watertight_accurate<float>.
inline TriangleHits8 watertight_accurate(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::watertight_accurate<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight triangles; lane i is triangle::watertight_accurate<float>(r.ray, triangle i).
inline TriangleHits8 watertight_accurate(const WatertightAccurateOneRay& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::watertight_accurate_1ray<simd8::Native>(r, s, h);
  return h;
}
// Lane i is triangle::segura_feito_accurate<float>.
inline TriangleHits8 segura_feito_accurate(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::segura_feito_accurate<simd8::Native>(r, s, h);
  return h;
}
// The same two with the pack's plane t given (batch8_double.hpp's triangle::plane_t_dw): the lanes
// whose double t the certificate rejects take it instead of calling the twin.
inline TriangleHits8 segura_feito_accurate(const Rays8& r, const Triangles8& s, const PlaneT8& plane) {
  TriangleHits8 h;
  detail::segura_feito_accurate<simd8::Native>(r, s, h, &plane);
  return h;
}
inline TriangleHits8 watertight_accurate(const Rays8& r, const Triangles8& s, const PlaneT8& plane) {
  TriangleHits8 h;
  detail::watertight_accurate<simd8::Native>(r, s, h, &plane);
  return h;
}
}  // namespace triangle

namespace sphere {
// Lane i is sphere::stable_accurate<float>.
inline SphereHits8 stable_accurate(const Rays8& r, const Spheres8& s) {
  SphereHits8 h;
  detail::stable_accurate<simd8::Native>(r, s, h);
  return h;
}
}  // namespace sphere

namespace box {
// Lane i is box::slab_robust_accurate<float>.
inline BoxHits8 slab_robust_accurate(const Rays8& r, const Boxes8& s) {
  BoxHits8 h;
  detail::slab_robust_accurate<simd8::Native>(r, s, h);
  return h;
}
}  // namespace box

}  // inline namespace avx2 / portable
}  // namespace isect::batch8
