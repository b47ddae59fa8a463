// isect/batch8.hpp — batched float kernels, structure of arrays: eight (ray, shape) pairs at a time,
// or one ray against eight shapes.
//
// Precision contract (every kernel here)
// - Bit-identical to its scalar twin in float: the same IEEE operations in the same order (no FMA
//   where the twin has none), so each lane returns exactly what the twin returns for that pair —
//   hit flag, t, and u/v or t_exit, including a miss's zeros. tests/intersect/batch8.cpp checks
//   this on random and adversarial input (edges, vertices, grazing, overflow, NaN/Inf, raw bits)
//   on both backends (AVX2 and portable, isect/simd8.hpp).
// - Where the twin returns early, the kernel computes every lane and masks; where a lane needs a
//   rare slow path of the twin (a double-precision retry, say), that lane is answered by calling
//   the twin itself, so the answer cannot differ.
// - The twin's contract (error bounds, degenerate, NaN/Inf handling) therefore holds unchanged.
// - Two layouts. Rays8 kernels: 8 different rays against 8 different shapes, lane by lane.
//   OneRay kernels (triangles, spheres, patches): one ray against 8 shapes, the layout of Woop et
//   al. 2013 and of Embree's Triangle8 intersectors, where the per-ray work (validity;
//   watertight's axes and shear constants) is done once per ray by one_ray()/watertight_one_ray()
//   and reused for every pack the ray meets (a BVH leaf: the tracer's leaves call these). Same
//   twins, same bit-identity.
//
// Each kernel is a template on the backend (simd8::Native, or simd8::counting::Backend, which
// counts the vector operations executed; the benchmark prints ops per case with it).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "isect/box_slab_robust.hpp"
#include "isect/heightfield.hpp"
#include "isect/patch_bilinear.hpp"
#include "isect/simd8.hpp"
#include "isect/sphere_stable.hpp"
#include "isect/triangle_moller_trumbore.hpp"
#include "isect/triangle_moller_trumbore_fma.hpp"
#include "isect/triangle_watertight.hpp"
#include "isect/types.hpp"

namespace isect::batch8 {
#if ISECT_SIMD8_AVX2
inline namespace avx2 {
#else
inline namespace portable {
#endif

constexpr int kWidth = 8;

struct alignas(32) Rays8 {
  float ox[8], oy[8], oz[8], dx[8], dy[8], dz[8], tmin[8], tmax[8];
};
struct alignas(32) Triangles8 {
  float ax[8], ay[8], az[8], bx[8], by[8], bz[8], cx[8], cy[8], cz[8];
};
struct alignas(32) TriangleHits8 {
  float t[8], u[8], v[8];
  unsigned mask = 0;  // bit i set: lane i hit
};

struct alignas(32) Boxes8 {
  float lox[8], loy[8], loz[8], hix[8], hiy[8], hiz[8];
};
struct alignas(32) BoxHits8 {
  float t[8], t_exit[8];
  unsigned mask = 0;
};
struct alignas(32) Spheres8 {
  float cx[8], cy[8], cz[8], r[8];
};
struct alignas(32) SphereHits8 {
  float t[8];
  unsigned mask = 0;
};
// Eight spheres seen from one origin o (rays from o: a pinhole camera's eye rays): the terms of
// stable's kernel that depend on the spheres and o alone, computed once by the kernel's own
// operations (f = o - c, r r, f.f - r r) and the lanes it keeps before it looks at a direction.
// Made by sphere::relative(); stable_rel_1ray reads them.
struct alignas(32) SpheresRel8 {
  float fx[8], fy[8], fz[8], rr[8], c[8];
  unsigned ok = 0;
};
struct alignas(32) Patches8 {
  float p00x[8], p00y[8], p00z[8], p10x[8], p10y[8], p10z[8];
  float p01x[8], p01y[8], p01z[8], p11x[8], p11y[8], p11z[8];
};
struct alignas(32) PatchHits8 {
  float t[8], u[8], v[8];
  unsigned mask = 0;
};

// triangle::plane_t_dw's unrounded t (its double word's high part, the same for float and double
// input of the same values) of each lane, NaN where the routine has none: what the accurate rows
// read when they recompute t (batch8_double.hpp computes it: triangle::plane_t_dw), computed once
// per pack for all of them.
struct alignas(32) PlaneT8 {
  double x[8];
};

inline void set_lane(Rays8& r, int i, const Ray<float>& x) {
  r.ox[i] = x.o.x; r.oy[i] = x.o.y; r.oz[i] = x.o.z;
  r.dx[i] = x.d.x; r.dy[i] = x.d.y; r.dz[i] = x.d.z;
  r.tmin[i] = x.tmin; r.tmax[i] = x.tmax;
}
inline Ray<float> get_lane(const Rays8& r, int i) {
  return {{r.ox[i], r.oy[i], r.oz[i]}, {r.dx[i], r.dy[i], r.dz[i]}, r.tmin[i], r.tmax[i]};
}
inline void set_lane(Triangles8& s, int i, const Triangle<float>& x) {
  s.ax[i] = x.a.x; s.ay[i] = x.a.y; s.az[i] = x.a.z;
  s.bx[i] = x.b.x; s.by[i] = x.b.y; s.bz[i] = x.b.z;
  s.cx[i] = x.c.x; s.cy[i] = x.c.y; s.cz[i] = x.c.z;
}
inline Triangle<float> get_lane(const Triangles8& s, int i) {
  return {{s.ax[i], s.ay[i], s.az[i]}, {s.bx[i], s.by[i], s.bz[i]}, {s.cx[i], s.cy[i], s.cz[i]}};
}
inline TriangleHit<float> get_lane(const TriangleHits8& h, int i) {
  return {((h.mask >> i) & 1u) != 0, h.t[i], h.u[i], h.v[i]};
}

// One ray for all eight lanes, checked once (fp.hpp's valid_ray: the twins' first test). Build it
// with one_ray(): the kernels trust `valid` (a valid ray's finite tmin is not tested again).
struct OneRay {
  Ray<float> ray;
  bool valid = false;
};
// fp.hpp's valid_ray, its tests combined by bitwise and instead of 13 branches: with a ray per
// pack, moller_trumbore_1ray took ~13% less time with it (a scratch A/B, not in the repo).
inline bool valid_ray_bitwise(const Ray<float>& r) {
  auto fin = [](float x) { return unsigned((float_bits(x) & 0x7f800000u) != 0x7f800000u); };
  const unsigned f = fin(r.o.x) & fin(r.o.y) & fin(r.o.z) & fin(r.d.x) & fin(r.d.y) & fin(r.d.z) & fin(r.tmin);
  const unsigned nonzero = unsigned(((float_bits(r.d.x) | float_bits(r.d.y) | float_bits(r.d.z)) & 0x7fffffffu) != 0);
  return (f & nonzero & unsigned(r.tmin <= r.tmax)) != 0;  // tmin <= tmax is false for a NaN tmax
}
inline OneRay one_ray(const Ray<float>& r) { return {r, valid_ray_bitwise(r)}; }
// The same with watertight's per-ray precomputation (Woop et al. 2013, section 3: the axes kx, ky,
// kz and the shear constants Sx, Sy, Sz), computed by the twin's own code (wt_ray), so that every
// lane sees exactly the twin's values; computed for an invalid ray too (then unused). The axes
// are kept as byte offsets from a vertex's x array to its kx, ky, kz arrays. Built field by
// field in place: returned as an aggregate holding the twin's WtRay, GCC 12 assembled it on the
// stack with narrow stores and copied it with 16-byte loads, which cannot be forwarded from
// them: ~15 ns per ray (a scratch A/B with a ray per pack: 3.9 -> 2.0 ns per pair). Build it
// with watertight_one_ray() (or the constructor); a default one is invalid: every lane misses.
struct WatertightOneRay {
  Ray<float> ray;
  float sx = 0, sy = 0, sz = 0;  // the twin's shear constants
  float ox = 0, oy = 0, oz = 0;  // the origin's kx, ky and kz components
  std::ptrdiff_t bx = 0, by = 0, bz = 0;
  bool valid = false;
  WatertightOneRay() = default;
  explicit WatertightOneRay(const Ray<float>& r) : ray(r) {
    const isect::triangle::detail::WtRay<float> w = isect::triangle::detail::wt_ray(r);
    constexpr std::ptrdiff_t a = sizeof(float) * kWidth;  // one component array
    sx = w.sx; sy = w.sy; sz = w.sz;
    ox = w.ox; oy = w.oy; oz = w.oz;
    bx = a * w.k.x; by = a * w.k.y; bz = a * w.k.z;
    valid = valid_ray_bitwise(r);
  }
};
inline WatertightOneRay watertight_one_ray(const Ray<float>& r) { return WatertightOneRay(r); }
// Component array `bytes` past a vertex's x array: a vertex's arrays are consecutive members
// (ax, ay, az), so this picks the ray's kx, ky or kz array by an address offset (an array of three
// pointers indexed by the axis went through the stack on every pack).
static_assert(offsetof(Triangles8, ay) == offsetof(Triangles8, ax) + sizeof(float) * kWidth &&
                  offsetof(Triangles8, az) == offsetof(Triangles8, ax) + 2 * sizeof(float) * kWidth &&
                  offsetof(Triangles8, by) == offsetof(Triangles8, bx) + sizeof(float) * kWidth &&
                  offsetof(Triangles8, bz) == offsetof(Triangles8, bx) + 2 * sizeof(float) * kWidth &&
                  offsetof(Triangles8, cy) == offsetof(Triangles8, cx) + sizeof(float) * kWidth &&
                  offsetof(Triangles8, cz) == offsetof(Triangles8, cx) + 2 * sizeof(float) * kWidth,
              "a vertex's component arrays are consecutive");
inline const float* component_array(const float* x, std::ptrdiff_t bytes) {
  return reinterpret_cast<const float*>(reinterpret_cast<const char*>(x) + bytes);
}

inline void set_lane(Boxes8& s, int i, const Box<float>& x) {
  s.lox[i] = x.lo.x; s.loy[i] = x.lo.y; s.loz[i] = x.lo.z;
  s.hix[i] = x.hi.x; s.hiy[i] = x.hi.y; s.hiz[i] = x.hi.z;
}
inline Box<float> get_lane(const Boxes8& s, int i) {
  return {{s.lox[i], s.loy[i], s.loz[i]}, {s.hix[i], s.hiy[i], s.hiz[i]}};
}
inline BoxHit<float> get_lane(const BoxHits8& h, int i) { return {((h.mask >> i) & 1u) != 0, h.t[i], h.t_exit[i]}; }
inline void set_lane(Spheres8& s, int i, const Sphere<float>& x) {
  s.cx[i] = x.c.x; s.cy[i] = x.c.y; s.cz[i] = x.c.z; s.r[i] = x.r;
}
inline Sphere<float> get_lane(const Spheres8& s, int i) { return {{s.cx[i], s.cy[i], s.cz[i]}, s.r[i]}; }
inline SphereHit<float> get_lane(const SphereHits8& h, int i) { return {((h.mask >> i) & 1u) != 0, h.t[i]}; }
inline void set_lane(Patches8& s, int i, const Patch<float>& x) {
  s.p00x[i] = x.p00.x; s.p00y[i] = x.p00.y; s.p00z[i] = x.p00.z;
  s.p10x[i] = x.p10.x; s.p10y[i] = x.p10.y; s.p10z[i] = x.p10.z;
  s.p01x[i] = x.p01.x; s.p01y[i] = x.p01.y; s.p01z[i] = x.p01.z;
  s.p11x[i] = x.p11.x; s.p11y[i] = x.p11.y; s.p11z[i] = x.p11.z;
}
inline Patch<float> get_lane(const Patches8& s, int i) {
  return {{s.p00x[i], s.p00y[i], s.p00z[i]}, {s.p10x[i], s.p10y[i], s.p10z[i]},
          {s.p01x[i], s.p01y[i], s.p01z[i]}, {s.p11x[i], s.p11y[i], s.p11z[i]}};
}
inline PatchHit<float> get_lane(const PatchHits8& h, int i) {
  return {((h.mask >> i) & 1u) != 0, h.t[i], h.u[i], h.v[i]};
}

namespace detail {

// The kernels are inlined into the caller's loop always: one kernel call per 8 pairs is cheap
// enough to be worth inlining, and a kernel left out of line pays a prologue (callee-saved
// registers, stack realignment for spills) that costs the larger kernels ~15% (measured on
// watertight; the compiler's heuristic inlined moller_trumbore but not watertight).
#if defined(__GNUC__)
#define ISECT_BATCH8_KERNEL inline __attribute__((always_inline))
#else
#define ISECT_BATCH8_KERNEL inline
#endif

// All lanes finite in every argument: x - x is +0 for a finite x and NaN otherwise, so the sum is 0
// exactly when every value is finite (cheaper than |x| < inf per value).
template <class F> inline F nonfinite_probe(F x) { return x - x; }
template <class B, class F, class... Rest> inline typename B::M all_finite(F x, Rest... rest) {
  F acc = nonfinite_probe(x);
  ((acc = acc + nonfinite_probe(rest)), ...);
  return acc == B::splat(0.0f);
}

// The validity test of fp.hpp's valid_ray, per lane.
template <class B> inline typename B::M valid_rays(const Rays8& r) {
  using F = typename B::F;
  const F dx = B::load(r.dx), dy = B::load(r.dy), dz = B::load(r.dz);
  const F tmin = B::load(r.tmin), tmax = B::load(r.tmax), zero = B::splat(0.0f);
  const auto fin = all_finite<B>(B::load(r.ox), B::load(r.oy), B::load(r.oz), dx, dy, dz, tmin);
  const auto nonzero = (dx != zero) | (dy != zero) | (dz != zero);
  return fin & nonzero & (tmin <= tmax);  // tmin <= tmax is false for a NaN tmax
}

// Twin: triangle::moller_trumbore<float> (triangle_moller_trumbore.hpp), operation for operation:
// glm::cross(x, y) = (x.y*y.z - y.y*x.z, x.z*y.x - y.z*x.x, x.x*y.y - y.x*x.y) and
// glm::dot(x, y) = (x.x*y.x + x.y*y.y) + x.z*y.z. The twin's 52 unfused operations are all
// needed (u, v and t are outputs); what is trimmed is everything else, so the kernel is
// branch-free and does 6 compares, 1 min, 2 additions and 5 ands for the whole hit test:
// - The twin's explicit finiteness checks of the 17 inputs are replaced by the NaN/Inf
//   propagation they imply: a non-finite vertex makes e1 or e2 non-finite, and then det is
//   non-finite (an infinite e2 component makes two components of d x e2 non-finite; every product
//   with them is inf or NaN, also 0 * inf); a non-finite direction makes two components of p
//   non-finite, so again det; a non-finite origin makes s non-finite and u (or v) inf or NaN; a NaN
//   tmax fails t <= tmax; a zero direction gives det == 0; tmin > tmax leaves no t. Only a
//   non-finite tmin needs its own test (-inf would pass t >= tmin).
// - det == 0 and det NaN need no test: then inv = 1/det is +-inf or NaN and u, v are +-inf or NaN,
//   which fail min(u, v) >= 0 && u + v <= 1 (NaN fails a compare; +inf + x is not <= 1; -inf is
//   not >= 0). The twin misses there too (its tests on u and v fail the same way once det is
//   finite and only tiny, 1/det = inf). det = +-inf (an overflow) gives inv = +-0 and would pass
//   with t = u = v = 0, so it is tested: inv != 0.
// - min(u, v) >= 0 is u >= 0 && v >= 0 (vminps returns v when either is NaN; a NaN u makes u + v
//   NaN, which fails), and u <= 1 is implied by v >= 0 && RN(u + v) <= 1 (rounding is monotone).
// - t <= tmax && t != +inf is RN(t - tmax) <= 0: a float difference has the sign of the exact
//   one and is 0 only for t == tmax (an overflow keeps the sign: +-inf), inf - inf and a NaN tmax
//   give NaN, which fails; t >= tmin with a finite tmin excludes -inf (and -inf - tmax passes
//   here, -inf <= 0, but not t >= tmin).
// The test suite checks these arguments with NaN/Inf planted in every input and on raw bits.
// Fused = true: the twin is triangle::moller_trumbore_fma<float> (triangle_moller_trumbore_fma.hpp),
// with its fused operations: fms(a, b, c) = fma(a, b, -c) for the cross products and fma chains
// for the dot products (vfmsub/vfmadd where the build targets FMA, std::fma per lane otherwise:
// the same correctly rounded results). The hit test is the same; its arguments hold for fused
// operations too (an inf or NaN operand makes the fused result inf or NaN just as it does the
// product; an overflow of the product alone may now stay finite, and then it is a finite value in
// both kernel and twin), and the tests check it the same way.
// Where a kernel's ray comes from: eight rays (one per lane, loaded) or one ray (broadcast, valid:
// the caller has tested it).
template <class B> struct EightRays {
  const Rays8& r;
  static constexpr bool kOne = false;
  typename B::F ox() const { return B::load(r.ox); }
  typename B::F oy() const { return B::load(r.oy); }
  typename B::F oz() const { return B::load(r.oz); }
  typename B::F dx() const { return B::load(r.dx); }
  typename B::F dy() const { return B::load(r.dy); }
  typename B::F dz() const { return B::load(r.dz); }
  typename B::F tmin() const { return B::load(r.tmin); }
  typename B::F tmax() const { return B::load(r.tmax); }
};
template <class B> struct OneValidRay {
  const Ray<float>& r;
  static constexpr bool kOne = true;
  typename B::F ox() const { return B::splat(r.o.x); }
  typename B::F oy() const { return B::splat(r.o.y); }
  typename B::F oz() const { return B::splat(r.o.z); }
  typename B::F dx() const { return B::splat(r.d.x); }
  typename B::F dy() const { return B::splat(r.d.y); }
  typename B::F dz() const { return B::splat(r.d.z); }
  typename B::F tmin() const { return B::splat(r.tmin); }
  typename B::F tmax() const { return B::splat(r.tmax); }
};

template <class B, bool Fused, class Src>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_kernel(const Src& r, const Triangles8& s, TriangleHits8& out) {
  using F = typename B::F;
  using M = typename B::M;
  // a*b - c*d and the dot product x1*y1 + x2*y2 + x3*y3, as the twin evaluates them.
  auto dop = [](F a, F b, F c, F d) {
    if constexpr (Fused) return fms(a, b, c * d);
    else return a * b - c * d;
  };
  auto dot = [](F x1, F y1, F x2, F y2, F x3, F y3) {
    if constexpr (Fused) return fma(x1, y1, fma(x2, y2, x3 * y3));
    else return (x1 * y1 + x2 * y2) + x3 * y3;
  };
  const F ax = B::load(s.ax), ay = B::load(s.ay), az = B::load(s.az);
  // det and its division first: the division is the longest latency, and the work that does not
  // need it (s, u's dot product, q) then overlaps it (measured ~2% faster than s first).
  const F e1x = B::load(s.bx) - ax, e1y = B::load(s.by) - ay, e1z = B::load(s.bz) - az;
  const F e2x = B::load(s.cx) - ax, e2y = B::load(s.cy) - ay, e2z = B::load(s.cz) - az;
  const F dx = r.dx(), dy = r.dy(), dz = r.dz();
  const F px = dop(dy, e2z, e2y, dz);
  const F py = dop(dz, e2x, e2z, dx);
  const F pz = dop(dx, e2y, e2x, dy);
  const F det = dot(e1x, px, e1y, py, e1z, pz);
  const F zero = B::splat(0.0f);
  const F inv = B::splat(1.0f) / det;
  const F sx = r.ox() - ax, sy = r.oy() - ay, sz = r.oz() - az;
  const F u = dot(sx, px, sy, py, sz, pz) * inv;
  const F qx = dop(sy, e1z, e1y, sz);
  const F qy = dop(sz, e1x, e1z, sx);
  const F qz = dop(sx, e1y, e1x, sy);
  const F v = dot(dx, qx, dy, qy, dz, qz) * inv;
  const F t = dot(e2x, qx, e2y, qy, e2z, qz) * inv;
  const F tmin = r.tmin();
  // det = +-inf is inv == 0 (1/det is never 0 for a finite det: 1/FLT_MAX is a subnormal), and
  // the only non-finite tmin that could pass t >= tmin is -inf (a NaN fails it): two compares,
  // where NaN probes added to t took four additions. One valid ray has a finite tmin.
  M alive = (min(u, v) >= zero) & ((u + v) <= B::splat(1.0f)) & (inv != zero);
  if constexpr (!Src::kOne) alive = alive & (tmin > B::splat(-INFINITY));
  alive = alive & (t >= tmin) & ((t - r.tmax()) <= zero);
  B::store(out.t, keep(alive, t));
  B::store(out.u, keep(alive, u));
  B::store(out.v, keep(alive, v));
  return out.mask = bits(alive);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned moller_trumbore(const Rays8& r, const Triangles8& s, TriangleHits8& out) {
  return moller_trumbore_kernel<B, false>(EightRays<B>{r}, s, out);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_fma(const Rays8& r, const Triangles8& s, TriangleHits8& out) {
  return moller_trumbore_kernel<B, true>(EightRays<B>{r}, s, out);
}

// The lanes `sl` of a triangle pack answered by the twin itself (the accurate rungs' double-word
// t), out of line: inlined, this code shared registers with the
// one-ray kernel's loop, which took ~2.0 ns per pair with it inline and ~1.5 without (a scratch
// A/B); the 8-ray kernel timed the same.
// Lanes with invalid input (NaN/Inf, a zero direction, an empty range: the twin's first test) are
// a miss already; they are dropped here in vector form first, so that such lanes (most of the
// `bits` family) do not each cost a scalar call. rays: the one ray of a OneRay pack, or null for
// the rays of r8.
using TriangleTwin = TriangleHit<float> (*)(const Ray<float>&, const Triangle<float>&);
template <class B, TriangleTwin Twin>
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
unsigned triangle_twin_lanes(const Ray<float>* rays, const Rays8* r8, const Triangles8& s, unsigned sl,
                             unsigned mask, TriangleHits8& out) {
  const auto tri_ok = all_finite<B>(B::load(s.ax), B::load(s.ay), B::load(s.az), B::load(s.bx), B::load(s.by),
                                    B::load(s.bz), B::load(s.cx), B::load(s.cy), B::load(s.cz));
  sl &= bits(r8 ? valid_rays<B>(*r8) & tri_ok : tri_ok);  // a OneRay is valid here
  for (; sl; sl &= sl - 1) {
    const int i = __builtin_ctz(sl);
    const TriangleHit<float> h = Twin(rays ? *rays : get_lane(*r8, i), get_lane(s, i));
    out.t[i] = h.t; out.u[i] = h.u; out.v[i] = h.v;
    mask = (mask & ~(1u << i)) | (unsigned(h.hit) << i);
  }
  return mask;
}

// Sheared vertex coordinates of a pack (the twin's wt_shear: x, y sheared, z = p[kz] - o[kz]).
template <class F> struct WtSheared8 { F x, y, z; };

// Both watertight kernels from the sheared vertices on: the twin's edge functions, sign test,
// det, T', reciprocal, t, u, v and range test. `probe(det, t)` is the value whose finiteness
// decides, with g > 0, that the float path's answer is the twin's; the other lanes that are not
// mixed go to the exact lanes (their `sl` bits: watertight_exact). Returns the hit mask.
template <class B, class Probe>
ISECT_BATCH8_KERNEL unsigned watertight_tail(const WtSheared8<typename B::F>& A, const WtSheared8<typename B::F>& Bv,
                                             const WtSheared8<typename B::F>& C, typename B::F sz,
                                             typename B::F tmin, typename B::F tmax, Probe probe,
                                             TriangleHits8& out, unsigned& sl) {
  using F = typename B::F;
  using M = typename B::M;
  const F zero = B::splat(0.0f);
  const F U = C.x * Bv.y - C.y * Bv.x;
  const F V = A.x * C.y - A.y * C.x;
  const F W = Bv.x * A.y - Bv.y * A.x;
  const F g = max(min(min(U, V), W), -max(max(U, V), W));  // the twin's sign test value
  const M mixed = g < zero;
  const F det = (U + V) + W;
  const F tn = (U * A.z + V * Bv.z) + W * C.z;
  const F inv = B::splat(1.0f) / det;
  const F t = tn * (sz * inv);
  const M fast = (g > zero) & finite(probe(det, t));
  const M hit = fast & (t >= tmin) & (t <= tmax);
  B::store(out.t, keep(hit, t));
  B::store(out.u, keep(hit, V * inv));
  B::store(out.v, keep(hit, W * inv));
  sl = ~bits(mixed | fast) & 0xffu;  // watertight_exact for these: the twin's exact fallback
  return bits(hit);
}

// The twin's axes, shear constants and sheared vertices of eight (ray, triangle) pairs, per lane
// (kz from two compares; kx, ky and kz select with 1, 1 and 2 blends); dkz = d[kz].
template <class F> struct WtPack8 { WtSheared8<F> a, b, c; F sz, dkz; };
template <class B> ISECT_BATCH8_KERNEL WtPack8<typename B::F> wt_shear8(const Rays8& r, const Triangles8& s) {
  using F = typename B::F;
  using M = typename B::M;
  const F dx = B::load(r.dx), dy = B::load(r.dy), dz = B::load(r.dz);
  const F adx = abs(dx), ady = abs(dy), adz = abs(dz);
  // The twin's kz (largest |d_k|, first on ties), from two compares: kz = 2 where
  // max(|dy|, |dx|) < |dz| (vmaxps(|dy|, |dx|) is |dx| on a tie), else 0 where |dx| >= |dy|, else
  // 1. (A NaN direction may pick another kz than the twin; its lanes end as NaN, see watertight.)
  const M xy = adx >= ady;
  const M k2 = max(ady, adx) < adz;  // kz = 2: kx = 0, ky = 1
  const M k0 = andnot(k2, xy);       // kz = 0: kx = 1, ky = 2; else kz = 1: kx = 0, ky = 2
  // Components kx, ky and kz of a vector (select(m, a, b) is b where m).
  auto cx = [&](F x, F y) { return select(k0, x, y); };
  auto cy = [&](F y, F z) { return select(k2, z, y); };
  auto cz = [&](F x, F y, F z) { return select(k2, select(xy, y, x), z); };
  const F dkz = cz(dx, dy, dz);
  const F sz = B::splat(1.0f) / dkz;
  const F sx = cx(dx, dy) * sz, sy = cy(dy, dz) * sz;
  const F ox = B::load(r.ox), oy = B::load(r.oy), oz = B::load(r.oz);
  auto shear = [&](const float* px, const float* py, const float* pz) {
    const F X = B::load(px) - ox, Y = B::load(py) - oy, Z = B::load(pz) - oz;
    const F qz = cz(X, Y, Z);
    return WtSheared8<F>{cx(X, Y) - sx * qz, cy(Y, Z) - sy * qz, qz};
  };
  return {shear(s.ax, s.ay, s.az), shear(s.bx, s.by, s.bz), shear(s.cx, s.cy, s.cz), sz, dkz};
}

// The lanes `sl` of a watertight pack that the float path did not decide (an edge function
// exactly 0 or NaN, det or t not finite, or a probe sum that overflowed), answered in vector form
// with the twin's operations: where the twin's float path stands (g > 0, det and t finite), its
// t, u, v and range test; elsewhere the twin's exact fallback (wt_fallback, float input): a miss
// unless all nine sheared coordinates are finite, then U, V, W in double from the float sheared
// coordinates (exact products, one rounding each), the sign test, det, T', 1/det, t, u and v in
// double (wt_finish) and t, u, v rounded to float, a miss where det is 0 or not finite, or t or
// its float not finite or out of [tmin, tmax]. Every operation is the twin's, in its order, so
// the lanes are bit-identical to it (a miss has zeros, as the twin's {}). The pack p is the
// caller's shear recomputed (the same operations: the same values), so that the usual path does
// not keep it live across this call.
template <class B>
ISECT_BATCH8_KERNEL unsigned watertight_exact(const WtPack8<typename B::F>& p, typename B::F tmin, typename B::F tmax,
                                              unsigned sl, unsigned mask, TriangleHits8& out) {
  using F = typename B::F;
  using M = typename B::M;
  using D = typename B::D;
  using MD = typename B::MD;
  const WtSheared8<F>& A = p.a;
  const WtSheared8<F>& Bv = p.b;
  const WtSheared8<F>& C = p.c;
  const F zero = B::splat(0.0f);
  // The twin's float path (watertight_tail's operations).
  const F U = C.x * Bv.y - C.y * Bv.x;
  const F V = A.x * C.y - A.y * C.x;
  const F W = Bv.x * A.y - Bv.y * A.x;
  const F g = max(min(min(U, V), W), -max(max(U, V), W));
  const F det = (U + V) + W;
  const F tn = (U * A.z + V * Bv.z) + W * C.z;
  const F inv = B::splat(1.0f) / det;
  const F t = tn * (p.sz * inv);
  const M float_path = (g > zero) & finite(det) & finite(t);
  const M float_hit = float_path & (t >= tmin) & (t <= tmax);
  // The exact fallback.
  const M sheared_ok = finite(A.x) & finite(A.y) & finite(A.z) & finite(Bv.x) & finite(Bv.y) & finite(Bv.z) &
                       finite(C.x) & finite(C.y) & finite(C.z);
  const D ax = to_double(A.x), ay = to_double(A.y), bx = to_double(Bv.x), by = to_double(Bv.y);
  const D cx = to_double(C.x), cy = to_double(C.y);
  const D Ud = cx * by - cy * bx;
  const D Vd = ax * cy - ay * cx;
  const D Wd = bx * ay - by * ax;
  const D zd = B::splatd(0.0);
  const MD mixed = ((Ud < zd) | (Vd < zd) | (Wd < zd)) & ((Ud > zd) | (Vd > zd) | (Wd > zd));
  const D detd = (Ud + Vd) + Wd;
  const D tnd = (Ud * to_double(A.z) + Vd * to_double(Bv.z)) + Wd * to_double(C.z);
  const D invd = B::splatd(1.0) / detd;
  const D td = tnd * (to_double(p.sz) * invd);
  const MD exact_d = andnot(mixed, (detd != zd) & finite(detd) & finite(td));
  const F tt = to_float(td);
  const M exact_hit = andnot(float_path, sheared_ok & to_float(exact_d) & finite(tt) & (tt >= tmin) & (tt <= tmax));
  const F ue = to_float(Vd * invd), ve = to_float(Wd * invd);
  const M hit = float_hit | exact_hit;
  const M lanes = B::from_bits(sl);
  // select(m, a, b) is b where m: the float path's or the fallback's values where they hit, zeros
  // where they miss, in the lanes sl only.
  B::store(out.t, select(lanes, B::load(out.t), keep(hit, select(float_path, tt, t))));
  B::store(out.u, select(lanes, B::load(out.u), keep(hit, select(float_path, ue, V * inv))));
  B::store(out.v, select(lanes, B::load(out.v), keep(hit, select(float_path, ve, W * inv))));
  return (mask & ~sl) | (bits(hit) & sl);
}

// Out of line (see triangle_twin_lanes): the lanes with invalid input (the twin's first test) are
// a miss already and dropped; the shear is recomputed for the rest.
template <class B>
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
unsigned watertight_exact_lanes(const Rays8& r, const Triangles8& s, unsigned sl, unsigned mask, TriangleHits8& out) {
  const auto tri_ok = all_finite<B>(B::load(s.ax), B::load(s.ay), B::load(s.az), B::load(s.bx), B::load(s.by),
                                    B::load(s.bz), B::load(s.cx), B::load(s.cy), B::load(s.cz));
  sl &= bits(valid_rays<B>(r) & tri_ok);
  if (!sl) return mask;
  return watertight_exact<B>(wt_shear8<B>(r, s), B::load(r.tmin), B::load(r.tmax), sl, mask, out);
}

// Twin: triangle::watertight<float> (triangle_watertight.hpp), operation for operation on the
// twin's float path: the axis choice is per lane (wt_shear8), the shear, the edge functions, the
// min/max sign test, det, T', the reciprocal and t, u, v are the twin's. A lane the twin would
// send to its exact fallback (an edge function exactly 0, or det or t not finite) is answered by
// the twin's exact path in vector form (watertight_exact); the kernel's test for those lanes
// (below) is stricter than the twin's, never looser.
// Input checks: the twin tests its 17 inputs first. Here a non-finite vertex or origin makes that
// vertex's sheared x or y non-finite, hence two edge functions +-inf or NaN: mixed signs (a miss,
// as in the twin) or a non-finite det (the twin's answer: a miss). A zero, NaN or subnormal
// direction makes Sx or Sy NaN or inf, with the same outcome. Only an infinite direction (Sz = 0,
// then t = 0) and a non-finite tmin (-inf passes t >= tmin) need a test: such lanes go to the
// exact lanes' validity test (a miss); a NaN tmax and tmin > tmax fail the range test.
template <class B>
ISECT_BATCH8_KERNEL unsigned watertight(const Rays8& r, const Triangles8& s, TriangleHits8& out) {
  using F = typename B::F;
  const F tmin = B::load(r.tmin), tmax = B::load(r.tmax);
  const WtPack8<F> p = wt_shear8<B>(r, s);
  // g > 0 (not mixed, no 0), det, t and also d[kz] and tmin finite (an infinite direction has
  // d[kz] = +-inf, then Sz = 0 and t = 0; tmin = -inf would pass t >= tmin). A finite sum is the
  // four finite values; an overflowing sum of finite ones only sends the lane to the exact lanes.
  // The ray's two are summed apart, off the critical path (one addition after t instead of three).
  const F ray_terms = p.dkz + tmin;
  unsigned sl = 0;
  unsigned mask = watertight_tail<B>(p.a, p.b, p.c, p.sz, tmin, tmax,
                                     [ray_terms](F det, F t) { return (det + t) + ray_terms; }, out, sl);
  // Invalid input is a miss already (never fast); the exact lanes for the rest.
  if (sl) mask = watertight_exact_lanes<B>(r, s, sl, mask, out);
  return out.mask = mask;
}

// One ray against eight triangles (OneRay): moller_trumbore's and moller_trumbore_fma's kernel
// with the ray broadcast. An invalid ray is a miss with zeros in every lane (the twins' first
// test); a valid one has a finite tmin, so the hit test drops the 8-ray kernel's tmin compare.
// The 8-ray kernel's arguments on non-finite vertices hold unchanged.
template <class B, bool Fused>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_1ray_kernel(const OneRay& r, const Triangles8& s, TriangleHits8& out) {
  if (!r.valid) {
    const typename B::F zero = B::splat(0.0f);
    B::store(out.t, zero); B::store(out.u, zero); B::store(out.v, zero);
    return out.mask = 0;
  }
  return moller_trumbore_kernel<B, Fused>(OneValidRay<B>{r.ray}, s, out);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_1ray(const OneRay& r, const Triangles8& s, TriangleHits8& out) {
  return moller_trumbore_1ray_kernel<B, false>(r, s, out);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned moller_trumbore_fma_1ray(const OneRay& r, const Triangles8& s, TriangleHits8& out) {
  return moller_trumbore_1ray_kernel<B, true>(r, s, out);
}

// The sheared vertices of one ray's eight pairs (WatertightOneRay: the twin's wt_shear, its axes
// a choice of component arrays, its constants broadcast).
template <class B>
ISECT_BATCH8_KERNEL WtPack8<typename B::F> wt_shear1(const WatertightOneRay& r, const Triangles8& s) {
  using F = typename B::F;
  const F sx = B::splat(r.sx), sy = B::splat(r.sy);
  const F ox = B::splat(r.ox), oy = B::splat(r.oy), oz = B::splat(r.oz);
  auto shear = [&](const float* px) {  // the twin's wt_shear
    const F qz = B::load(component_array(px, r.bz)) - oz;
    return WtSheared8<F>{(B::load(component_array(px, r.bx)) - ox) - sx * qz,
                         (B::load(component_array(px, r.by)) - oy) - sy * qz, qz};
  };
  return {shear(s.ax), shear(s.bx), shear(s.cx), B::splat(r.sz), B::splat(0.0f)};
}
// watertight_exact_lanes for a valid OneRay (its triangles' validity tested here).
template <class B>
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
unsigned watertight_exact_lanes1(const WatertightOneRay& r, const Triangles8& s, unsigned sl, unsigned mask,
                                 TriangleHits8& out) {
  sl &= bits(all_finite<B>(B::load(s.ax), B::load(s.ay), B::load(s.az), B::load(s.bx), B::load(s.by),
                           B::load(s.bz), B::load(s.cx), B::load(s.cy), B::load(s.cz)));
  if (!sl) return mask;
  return watertight_exact<B>(wt_shear1<B>(r, s), B::splat(r.ray.tmin), B::splat(r.ray.tmax), sl, mask, out);
}

// One ray against eight triangles (WatertightOneRay): the 8-ray watertight kernel without its
// per-lane axis choice. The axes are the ray's, so the permutation is a choice of component
// arrays (no blends), and Sx, Sy, Sz and the permuted origin are the twin's values, broadcast.
// A valid ray has finite d[kz] and tmin, so only det and t are tested for the exact fallback.
template <class B>
ISECT_BATCH8_KERNEL unsigned watertight_1ray(const WatertightOneRay& r, const Triangles8& s, TriangleHits8& out) {
  using F = typename B::F;
  const F zero = B::splat(0.0f);
  if (!r.valid) {
    B::store(out.t, zero); B::store(out.u, zero); B::store(out.v, zero);
    return out.mask = 0;
  }
  const WtPack8<F> p = wt_shear1<B>(r, s);
  unsigned sl = 0;
  unsigned mask = watertight_tail<B>(p.a, p.b, p.c, p.sz, B::splat(r.ray.tmin), B::splat(r.ray.tmax),
                                     [](F det, F t) { return det + t; }, out, sl);
  if (sl) mask = watertight_exact_lanes1<B>(r, s, sl, mask, out);
  return out.mask = mask;
}

// Twin: box::slab_robust<float> (box_slab_robust.hpp), which works in double: the slab ts, the
// widening and the clipping are done here in double lanes with the twin's operations, and the
// twin's NaN-dropping updates t > tn ? t : tn are vmaxpd(t, tn) (and vminpd for tf).
template <class B>
ISECT_BATCH8_KERNEL unsigned slab_robust(const Rays8& r, const Boxes8& s, BoxHits8& out) {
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
    // Parallel: inside the slab or a miss; no update of the interval.
    valid = andnot(par & ((o[i] < lo[i]) | (o[i] > hi[i])), valid);
    const D od = to_double(o[i]), dd = to_double(d[i]);
    D t0 = (to_double(lo[i]) - od) / dd;
    D t1 = (to_double(hi[i]) - od) / dd;
    const auto negd = to_double(d[i] < zero);
    const D a = select(negd, t0, t1), b = select(negd, t1, t0);  // swapped where d < 0
    const auto upd = to_double(andnot(par, valid));  // not parallel (invalid lanes do not matter)
    tn = select(upd, tn, max(a, tn));
    tf = select(upd, tf, min(b, tf));
  }
  const D widen = B::splatd(1.5 * unit_roundoff<double>());  // the twin's W(1.5) * unit_roundoff<W>()
  const D tn_lo = tn - abs(tn) * widen;
  const D tf_hi = tf + abs(tf) * widen;
  const D tmin = to_double(B::load(r.tmin)), tmax = to_double(B::load(r.tmax));
  const D enter = max(tn_lo, tmin);  // tn_lo > tmin ? tn_lo : tmin
  const D exit = min(tf_hi, tmax);   // tf_hi < tmax ? tf_hi : tmax
  const auto hit = to_double(valid) & (enter <= exit);
  D best = max(tn, tmin);
  best = select(best > exit, best, exit);  // if (best > exit) best = exit
  F t = to_float(best);
  const F fmax = B::splat(std::numeric_limits<float>::max());
  t = select(t <= fmax, fmax, t);  // if (!(t <= max)) t = max: keep t where t <= max
  const unsigned m = bits(hit);
  const M hm = B::from_bits(m);
  B::store(out.t, keep(hm, t + zero));  // + 0: the twin reports a zero t as +0, never -0
  B::store(out.t_exit, keep(hm, to_float(exit) + zero));
  return out.mask = m;
}

// Twin: sphere::stable<float> (sphere_stable.hpp), every check explicit (the twin's order of
// tests does not matter to the answer: each failing test is a miss with zeros). Two parts: the
// terms of a sphere and an origin alone (sphere_terms), and the rest (stable_from_terms), so
// that rays from one origin can take the first part from a pack made once (SpheresRel8).
template <class B> struct SphereTerms {
  typename B::F fx, fy, fz, rr, c;
  typename B::M ok;  // finite centre and radius, radius > 0, finite c
};
template <class B>
ISECT_BATCH8_KERNEL SphereTerms<B> sphere_terms(typename B::F ox, typename B::F oy, typename B::F oz, const Spheres8& s) {
  using F = typename B::F;
  const F zero = B::splat(0.0f);
  const F cx = B::load(s.cx), cy = B::load(s.cy), cz = B::load(s.cz), rad = B::load(s.r);
  SphereTerms<B> t;
  t.fx = ox - cx; t.fy = oy - cy; t.fz = oz - cz;
  t.rr = rad * rad;
  t.c = ((t.fx * t.fx + t.fy * t.fy) + t.fz * t.fz) - t.rr;
  t.ok = all_finite<B>(cx, cy, cz, rad) & (rad > zero) & finite(t.c);
  return t;
}
// valid: the lanes whose ray is valid and whose terms are ok.
template <class B>
ISECT_BATCH8_KERNEL unsigned stable_from_terms(typename B::F dx, typename B::F dy, typename B::F dz, typename B::F tmin,
                                               typename B::F tmax, typename B::M valid, const SphereTerms<B>& s,
                                               SphereHits8& out) {
  using F = typename B::F;
  using M = typename B::M;
  const F zero = B::splat(0.0f);
  const F a = (dx * dx + dy * dy) + dz * dz;
  valid = valid & (a > zero) & finite(a);
  const F b = (s.fx * dx + s.fy * dy) + s.fz * dz;
  const F ba = b / a;
  const F lx = s.fx - ba * dx, ly = s.fy - ba * dy, lz = s.fz - ba * dz;
  const F disc = a * (s.rr - ((lx * lx + ly * ly) + lz * lz));
  valid = valid & (disc >= zero) & finite(disc);
  if (!any(valid)) {
    B::store(out.t, zero);
    return out.mask = 0;
  }
  const F c = s.c;
  const F q = -(b + copysign(sqrt(disc), b));
  const M qz = q == zero;
  F t0 = select(qz, c / q, zero), t1 = select(qz, q / a, zero);
  const M sw = t0 > t1;
  const F n0 = select(sw, t0, t1), n1 = select(sw, t1, t0);
  const M h0 = (n0 >= tmin) & (n0 <= tmax) & finite(n0);
  const M h1 = (n1 >= tmin) & (n1 <= tmax) & finite(n1);
  const M hit = valid & (h0 | h1);
  B::store(out.t, keep(hit, select(h0, n1, n0) + zero));  // + 0: the twin reports a zero t as +0
  return out.mask = bits(hit);
}
// The rays come from src (eight rays, or one valid ray broadcast); ray_ok: the lanes whose ray is
// valid.
template <class B, class Src>
ISECT_BATCH8_KERNEL unsigned stable_kernel(const Src& r, typename B::M ray_ok, const Spheres8& s, SphereHits8& out) {
  const SphereTerms<B> t = sphere_terms<B>(r.ox(), r.oy(), r.oz(), s);
  return stable_from_terms<B>(r.dx(), r.dy(), r.dz(), r.tmin(), r.tmax(), ray_ok & t.ok, t, out);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned stable(const Rays8& r, const Spheres8& s, SphereHits8& out) {
  return stable_kernel<B>(EightRays<B>{r}, valid_rays<B>(r), s, out);
}
// One ray against eight spheres (OneRay): stable's kernel with the ray broadcast; an invalid ray
// is a miss with zeros in every lane (the twin's first test).
template <class B>
ISECT_BATCH8_KERNEL unsigned stable_1ray(const OneRay& r, const Spheres8& s, SphereHits8& out) {
  if (!r.valid) {
    B::store(out.t, B::splat(0.0f));
    return out.mask = 0;
  }
  return stable_kernel<B>(OneValidRay<B>{r.ray}, B::from_bits(0xffu), s, out);
}
// One ray from the pack's origin (bit for bit: the caller's precondition) against eight spheres
// of a relative pack: stable_1ray on the pack it was made from, with the sphere terms read.
template <class B>
ISECT_BATCH8_KERNEL unsigned stable_rel_1ray(const OneRay& r, const SpheresRel8& s, SphereHits8& out) {
  if (!r.valid) {
    B::store(out.t, B::splat(0.0f));
    return out.mask = 0;
  }
  SphereTerms<B> t;
  t.fx = B::load(s.fx); t.fy = B::load(s.fy); t.fz = B::load(s.fz);
  t.rr = B::load(s.rr); t.c = B::load(s.c);
  t.ok = B::from_bits(s.ok);
  const OneValidRay<B> q{r.ray};
  return stable_from_terms<B>(q.dx(), q.dy(), q.dz(), q.tmin(), q.tmax(), t.ok, t, out);
}

// Twin: patch::bilinear<float> (patch_bilinear.hpp): both root branches computed in every lane
// and selected per lane, each root polished by the twin's guarded Newton step, the roots tried in
// the twin's order.
// (src and ray_ok as in stable_kernel.) Double = true: the twin is patch::bilinear<double> on the
// widened input (batch8_patch.hpp's bilinear_d): the float lanes converted exactly once (the tests
// on the input, done in float, are the same on the widened values), the same operations in double
// lanes, out a pack of double t, u, v.
template <class B, bool Double = false, class Src, class Out>
ISECT_BATCH8_KERNEL unsigned bilinear_kernel(const Src& r, typename B::M ray_ok, const Patches8& p, Out& out) {
  using F = typename B::F;
  using M = typename B::M;
  using V = std::conditional_t<Double, typename B::D, F>;
  using MV = std::conditional_t<Double, typename B::MD, M>;
  using T = std::conditional_t<Double, double, float>;
  auto cv = [](F x) {  // a float lane in V (exact)
    if constexpr (Double) return to_double(x);
    else return x;
  };
  auto splat = [](T x) {
    if constexpr (Double) return B::splatd(x);
    else return B::splat(x);
  };
  auto store = [](T* q, V x) {
    if constexpr (Double) B::stored(q, x);
    else B::store(q, x);
  };
  const V zero = splat(0), one = splat(1);
  const F fp00x = B::load(p.p00x), fp00y = B::load(p.p00y), fp00z = B::load(p.p00z);
  const F fp10x = B::load(p.p10x), fp10y = B::load(p.p10y), fp10z = B::load(p.p10z);
  const F fp01x = B::load(p.p01x), fp01y = B::load(p.p01y), fp01z = B::load(p.p01z);
  const F fp11x = B::load(p.p11x), fp11y = B::load(p.p11y), fp11z = B::load(p.p11z);
  M fvalid = ray_ok & all_finite<B>(fp00x, fp00y, fp00z, fp10x, fp10y, fp10z, fp01x, fp01y, fp01z, fp11x, fp11y, fp11z);
  fvalid = fvalid & (fp00x == fp01x) & (fp10x == fp11x) & (fp00y == fp10y) & (fp01y == fp11y) & (fp00x != fp10x) &
           (fp00y != fp01y);
  const V p00x = cv(fp00x), p00y = cv(fp00y), p00z = cv(fp00z), p10x = cv(fp10x), p10z = cv(fp10z);
  const V p01y = cv(fp01y), p01z = cv(fp01z), p11z = cv(fp11z);
  const V dx = cv(r.dx()), dy = cv(r.dy()), dz = cv(r.dz());
  const V tmin = cv(r.tmin()), tmax = cv(r.tmax());
  const V wx = p10x - p00x, wy = p01y - p00y;
  const V b = p10z - p00z, c = p01z - p00z;
  const V e = (p11z - p10z) - (p01z - p00z);
  const V X = cv(r.ox()) - p00x, Y = cv(r.oy()) - p00y, Z = cv(r.oz()) - p00z;
  const V s0 = X / wx, r0 = Y / wy, ds = dx / wx, dr = dy / wy;
  const V A = (e * ds) * dr;
  const V Bq = ((b * ds + c * dr) + e * (s0 * dr + r0 * ds)) - dz;
  const V C = ((b * s0 + c * r0) + (e * s0) * r0) - Z;
  MV valid;
  if constexpr (Double) valid = to_double(fvalid) & finite(A) & finite(Bq) & finite(C) & finite(wx) & finite(wy);
  else valid = fvalid & all_finite<B>(A, Bq, C, wx, wy);
  const MV lin = A == zero;
  const MV lin_ok = lin & (Bq != zero);
  const V disc = Bq * Bq - (splat(4) * A) * C;
  const MV quad_ok = andnot(lin, finite(disc) & (disc >= zero));
  valid = valid & (lin_ok | quad_ok);
  if (!any(valid)) {
    store(out.t, zero); store(out.u, zero); store(out.v, zero);
    return out.mask = 0;
  }
  const V q = -(Bq + copysign(sqrt(disc), Bq)) / splat(2);
  const MV qz = q == zero;
  const V t1 = q / A, t2 = C / q;
  const MV lt = t1 < t2;
  const V rlo = select(lt, t2, t1), rhi = select(lt, t1, t2);
  // Root 0: -C/B (linear), 0 (q == 0) or the smaller quadratic root; root 1 only for two roots.
  const V root0 = select(lin, select(qz, rlo, zero), (-C) / Bq);
  const MV two = andnot(lin | qz, valid);
  // The twin's guarded Newton step on g(t) = b s + c r + e s r - (Z + t dz), taken when the step
  // is finite and below a quarter of the root separation (infinite for a single root).
  const V sep = select(two, splat(INFINITY), rhi - root0);
  auto try_root = [&](V& t, MV& hitm, V& u, V& v) {
    const MV fin = finite(t);
    const V s1 = (X + t * dx) / wx, r1 = (Y + t * dy) / wy;
    const V g = ((b * s1 + c * r1) + (e * s1) * r1) - (Z + t * dz);
    const V dg = (splat(2) * A) * t + Bq;
    const V step = g / dg;
    const MV polish = finite(step) & (abs(step) < sep / splat(4));
    t = select(polish, t, t - step);
    const MV ok = fin & (t >= tmin) & (t <= tmax);
    u = (X + t * dx) / wx;
    v = (Y + t * dy) / wy;
    hitm = ok & (u >= zero) & (u <= one) & (v >= zero) & (v <= one);
  };
  MV h0, h1;
  V u0, v0, u1, v1;
  V t0 = root0, t1r = rhi;
  try_root(t0, h0, u0, v0);
  try_root(t1r, h1, u1, v1);
  h0 = h0 & valid;
  h1 = andnot(h0, h1 & two);
  const MV hit = h0 | h1;
  store(out.t, keep(hit, select(h0, t1r, t0)));
  store(out.u, keep(hit, select(h0, u1, u0)));
  store(out.v, keep(hit, select(h0, v1, v0)));
  return out.mask = bits(hit);
}
template <class B>
ISECT_BATCH8_KERNEL unsigned bilinear(const Rays8& r, const Patches8& p, PatchHits8& out) {
  return bilinear_kernel<B>(EightRays<B>{r}, valid_rays<B>(r), p, out);
}
// One ray against eight patches (OneRay): bilinear's kernel with the ray broadcast.
template <class B>
ISECT_BATCH8_KERNEL unsigned bilinear_1ray(const OneRay& r, const Patches8& p, PatchHits8& out) {
  if (!r.valid) {
    const typename B::F zero = B::splat(0.0f);
    B::store(out.t, zero); B::store(out.u, zero); B::store(out.v, zero);
    return out.mask = 0;
  }
  return bilinear_kernel<B>(OneValidRay<B>{r.ray}, B::from_bits(0xffu), p, out);
}

}  // namespace detail

namespace triangle {
// Eight rays against eight triangles; lane i of the result is triangle::moller_trumbore<float>.
inline TriangleHits8 moller_trumbore(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::moller_trumbore<simd8::Native>(r, s, h);
  return h;
}
// Eight rays against eight triangles; lane i is triangle::moller_trumbore_fma<float>.
inline TriangleHits8 moller_trumbore_fma(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::moller_trumbore_fma<simd8::Native>(r, s, h);
  return h;
}
// Eight rays against eight triangles; lane i is triangle::watertight<float>.
inline TriangleHits8 watertight(const Rays8& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::watertight<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight triangles; lane i is triangle::moller_trumbore<float>(r.ray, triangle i).
inline TriangleHits8 moller_trumbore(const OneRay& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::moller_trumbore_1ray<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight triangles; lane i is triangle::moller_trumbore_fma<float>.
inline TriangleHits8 moller_trumbore_fma(const OneRay& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::moller_trumbore_fma_1ray<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight triangles; lane i is triangle::watertight<float>(r.ray, triangle i).
inline TriangleHits8 watertight(const WatertightOneRay& r, const Triangles8& s) {
  TriangleHits8 h;
  detail::watertight_1ray<simd8::Native>(r, s, h);
  return h;
}
}  // namespace triangle

namespace box {
// Lane i is box::slab_robust<float>.
inline BoxHits8 slab_robust(const Rays8& r, const Boxes8& s) {
  BoxHits8 h;
  detail::slab_robust<simd8::Native>(r, s, h);
  return h;
}
}  // namespace box

namespace sphere {
// Lane i is sphere::stable<float>.
inline SphereHits8 stable(const Rays8& r, const Spheres8& s) {
  SphereHits8 h;
  detail::stable<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight spheres; lane i is sphere::stable<float>(r.ray, sphere i).
inline SphereHits8 stable(const OneRay& r, const Spheres8& s) {
  SphereHits8 h;
  detail::stable_1ray<simd8::Native>(r, s, h);
  return h;
}
// The pack s seen from o (SpheresRel8); sphere::stable(r, relative(s, o)) is sphere::stable(r, s)
// for every ray r from o, bit for bit.
inline SpheresRel8 relative(const Spheres8& s, const vec3<float>& o) {
  using B = simd8::Native;
  const detail::SphereTerms<B> t = detail::sphere_terms<B>(B::splat(o.x), B::splat(o.y), B::splat(o.z), s);
  SpheresRel8 p;
  B::store(p.fx, t.fx); B::store(p.fy, t.fy); B::store(p.fz, t.fz);
  B::store(p.rr, t.rr); B::store(p.c, t.c);
  p.ok = bits(t.ok);
  return p;
}
// One ray from the origin rs was made from against its eight spheres.
inline SphereHits8 stable(const OneRay& r, const SpheresRel8& rs) {
  SphereHits8 h;
  detail::stable_rel_1ray<simd8::Native>(r, rs, h);
  return h;
}
}  // namespace sphere

namespace patch {
// Lane i is patch::bilinear<float>.
inline PatchHits8 bilinear(const Rays8& r, const Patches8& s) {
  PatchHits8 h;
  detail::bilinear<simd8::Native>(r, s, h);
  return h;
}
// One ray against eight patches; lane i is patch::bilinear<float>(r.ray, patch i).
inline PatchHits8 bilinear(const OneRay& r, const Patches8& s) {
  PatchHits8 h;
  detail::bilinear_1ray<simd8::Native>(r, s, h);
  return h;
}
}  // namespace patch

}  // inline namespace avx2 / portable
}  // namespace isect::batch8
