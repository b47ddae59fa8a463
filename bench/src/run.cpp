// `isect bench`: every registry method (scalar, f32 and f64), every batched kernel, and the peers,
// on the same case sets in one run.
#include <sched.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"
#include "isect/numbers.hpp"
#include "peer_mt_avx2.hpp"
#include "isect/batch8_accurate.hpp"
#include "isect/oracle.hpp"
#include "isect/registry.hpp"

namespace isect::bench {

namespace {

// The batched kernels are timed inlined into the sweep loop, as a caller's loop would get them
// (the compiler otherwise left the watertight lambda out of line: a call per 8 pairs that the
// other kernels did not pay).
#if defined(__GNUC__)
#define ISECT_BENCH_INLINE __attribute__((always_inline))
#else
#define ISECT_BENCH_INLINE
#endif

template <class T> vec3<T> cv(const vec3<float>& v) { return {T(v.x), T(v.y), T(v.z)}; }
Ray<double> to64(const Ray<float>& r) { return {cv<double>(r.o), cv<double>(r.d), double(r.tmin), double(r.tmax)}; }
Triangle<double> to64(const Triangle<float>& t) { return {cv<double>(t.a), cv<double>(t.b), cv<double>(t.c)}; }
Box<double> to64(const Box<float>& b) { return {cv<double>(b.lo), cv<double>(b.hi)}; }
Sphere<double> to64(const Sphere<float>& s) { return {cv<double>(s.c), double(s.r)}; }
Patch<double> to64(const Patch<float>& p) { return {cv<double>(p.p00), cv<double>(p.p10), cv<double>(p.p01), cv<double>(p.p11)}; }

bool same(float a, float b) { return float_bits(a) == float_bits(b); }
bool same_hit(const TriangleHit<float>& a, const TriangleHit<float>& b) {
  return a.hit == b.hit && same(a.t, b.t) && same(a.u, b.u) && same(a.v, b.v);
}
bool same_hit(const PatchHit<float>& a, const PatchHit<float>& b) {
  return a.hit == b.hit && same(a.t, b.t) && same(a.u, b.u) && same(a.v, b.v);
}
bool same_hit(const BoxHit<float>& a, const BoxHit<float>& b) {
  return a.hit == b.hit && same(a.t, b.t) && same(a.t_exit, b.t_exit);
}
bool same_hit(const SphereHit<float>& a, const SphereHit<float>& b) { return a.hit == b.hit && same(a.t, b.t); }

struct Ctx {
  const BenchOptions& o;
  BenchResult& res;
  PeakRates peak;
  void row(Primitive p, const std::string& method, const std::string& prec, const std::string& mode,
           const std::string& family, std::size_t cases, Timing t) {
    res.rows.push_back({primitive_name(p), method, prec, mode, family, cases, t.ns_per_case, t.ns_spread});
  }
};

// Scalar rows: every registry method in f32 and f64, through the registry's function pointers
// (as eval, campaigns and the tracer call them). All of a case set's scalar sweeps are timed
// interleaved, repetition by repetition, so that their ratios (scalar watertight / scalar
// moller_trumbore is a target) see one machine state: timed one after the other, a neighbour
// that starts in between moved that ratio from 1.1 to 2.5 once.
template <class Set, class Methods> void scalar_rows(Ctx& c, Primitive p, const Set& s, const Methods& methods) {
  using Shape = typename std::decay_t<decltype(s.shapes)>::value_type;
  using Shape64 = decltype(to64(std::declval<Shape>()));
  std::vector<Ray<double>> r64;
  std::vector<Shape64> s64;
  for (std::size_t i = 0; i < s.size(); ++i) {
    r64.push_back(to64(s.rays[i]));
    s64.push_back(to64(s.shapes[i]));
  }
  const std::size_t n = s.size();
  std::vector<std::function<std::uint64_t()>> sweeps;
  std::vector<std::pair<const char*, const char*>> names;  // method, precision
  for (const auto& m : methods) {
    if (auto f32 = m.f32) {
      sweeps.push_back([&s, n, f32] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < n; ++i) h += f32(s.rays[i], s.shapes[i]).hit;
        return h;
      });
      names.push_back({m.info.name, "f32"});
    }
    if (auto f64 = m.f64) {
      sweeps.push_back([&r64, &s64, n, f64] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < n; ++i) h += f64(r64[i], s64[i]).hit;
        return h;
      });
      names.push_back({m.info.name, "f64"});
    }
  }
  const std::vector<Timing> t = time_interleaved(sweeps, n, c.o.repetitions, c.o.min_rep_ms);
  for (std::size_t i = 0; i < t.size(); ++i) c.row(p, names[i].first, names[i].second, "scalar", s.family, n, t[i]);
}

// A batched kernel's row and note from its timing: the op count through simd8's counting backend,
// and the lane-by-lane comparison of `out` (the timed sweeps' answers) with the scalar twin.
template <class Set, class Hits, class Counted, class Twin>
void batch_note(Ctx& c, Primitive p, const char* method, const Set& s, const Timing& t, Counted counted, Twin twin,
                const std::vector<Hits>& out) {
  const std::size_t groups = s.packs.size(), n = groups * 8;
  c.row(p, method, "f32", "batch8", s.family, n, t);
  KernelNote k;
  k.primitive = primitive_name(p);
  k.method = method;
  k.family = s.family;
  simd8::counting::reset();
  Hits tmp;
  for (std::size_t g = 0; g < groups; ++g) counted(s.rays8[g], s.packs[g], tmp);
  // Per pair: the peaks are 8-wide operations per ns, and each operation serves 8 pairs.
  k.ops_per_case = double(simd8::counting::ops()) / double(n);
  k.mul_ops_per_case = double(simd8::counting::mul_ops()) / double(n);
  k.add_ops_per_case = double(simd8::counting::add_ops()) / double(n);
  kernel_limit(k, c.peak);
  k.achieved = t.ns_per_case > 0 ? k.limit_ns / t.ns_per_case : 0;
  for (std::size_t g = 0; g < groups; ++g)
    for (int i = 0; i < 8; ++i) {
      const std::size_t j = g * 8 + std::size_t(i);
      ++k.checked;
      if (!same_hit(twin(s.rays[j], s.shapes[j]), batch8::get_lane(out[g], i))) ++k.mismatches;
    }
  c.res.kernels.push_back(k);
}

// One sweep of a batched kernel (or peer) over a case set, writing its answers to out.
template <class Set, class Hits, class Native>
std::function<std::uint64_t()> batch_sweep(const Set& s, Native native, std::vector<Hits>& out) {
  out.resize(s.packs.size());
  return [&s, native, &out] {
    std::uint64_t h = 0;
    for (std::size_t g = 0; g < s.packs.size(); ++g) h += native(s.rays8[g], s.packs[g], out[g]);
    return h;
  };
}

// A batched kernel timed alone: the primitives with one kernel.
template <class Set, class Hits, class Native, class Counted, class Twin>
void batch_row(Ctx& c, Primitive p, const char* method, const Set& s, Native native, Counted counted, Twin twin) {
  std::vector<Hits> out;
  const Timing t = time_sweeps(batch_sweep(s, native, out), s.packs.size() * 8, c.o.repetitions, c.o.min_rep_ms);
  batch_note(c, p, method, s, t, counted, twin, out);
}

void peer_rows(Ctx& c, Primitive p, const std::string& family, const std::vector<PeerTiming>& v) {
  for (const PeerTiming& x : v) c.row(p, x.method, x.precision, "peer", family, x.cases, x.timing);
}

// The exact oracle as a peer: filtered (what campaigns call, need = t32) on every case, and the
// exact path alone on a prefix (it takes microseconds).
template <class Set, class Filtered, class Exact>
void oracle_rows(Ctx& c, Primitive p, const Set& s, Filtered filtered, Exact exact) {
  const std::size_t n = s.size();
  Timing t = time_sweeps(
      [&] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < n; ++i) h += filtered(s.rays[i], s.shapes[i]).hit();
        return h;
      },
      n, c.o.repetitions, c.o.min_rep_ms);
  c.row(p, "exact_filtered", "exact", "peer", s.family, n, t);
  if (!c.o.slow_peers) return;
  const std::size_t m = std::min<std::size_t>(n, 256);
  Timing te = time_sweeps(
      [&] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < m; ++i) h += exact(s.rays[i], s.shapes[i]).hit();
        return h;
      },
      m, std::min(c.o.repetitions, 5), c.o.min_rep_ms);
  c.row(p, "exact_unfiltered", "exact", "peer", s.family, m, te);
}

void progress(const Ctx& c, Primitive p, const std::string& f) {
  if (c.o.progress) std::fprintf(stderr, "isect bench: %s/%s\n", primitive_name(p), f.c_str());
}

std::vector<std::string> chosen_families(const BenchOptions& o, Primitive p) {
  const std::vector<std::string> all = families_of(p);
  if (o.families.empty()) return all;
  std::vector<std::string> f;
  for (const std::string& x : o.families)
    if (std::find(all.begin(), all.end(), x) != all.end()) f.push_back(x);
  return f;
}

// The one-ray layout (random_1x64, random_1x8): the OneRay kernels, each ray prepared once per
// group (8 packs, or 1) inside the timed sweep, against the 8-ray kernels and the scalar twins on
// the same pairs, all interleaved.
template <class Prepare, class Kernel>
std::function<std::uint64_t()> one_ray_sweep(const TriangleSet& s, std::size_t group, Prepare prepare, Kernel kernel,
                                             std::vector<batch8::TriangleHits8>& out) {
  out.resize(s.packs.size());
  return [&s, group, prepare, kernel, &out] {
    const std::size_t per = group / 8;
    std::uint64_t h = 0;
    for (std::size_t q = 0; q < s.packs.size(); q += per) {
      const auto r = prepare(s.rays[q * 8]);
      for (std::size_t g = q; g < q + per; ++g) h += kernel(r, s.packs[g], out[g]);
    }
    return h;
  };
}

void bench_triangle_one_ray(Ctx& c, std::size_t group) {
  const Primitive p = Primitive::triangle;
  const TriangleSet s = triangle_one_ray_set(group, c.o.cases, c.o.seed);
  std::vector<TriangleMethod> twins;
  for (const auto& m : triangle_methods())
    if (std::string(m.info.name) == "moller_trumbore" || std::string(m.info.name) == "moller_trumbore_fma" ||
        std::string(m.info.name) == "watertight" || std::string(m.info.name) == "watertight_accurate")
      twins.push_back(m);
  scalar_rows(c, p, s, twins);
  using H8 = batch8::TriangleHits8;
  std::vector<H8> o_mt, o_mtf, o_wt, o_mt1, o_mtf1, o_wt1, o_wa, o_wa1;
  auto one = [](const Ray<float>& r) { return batch8::one_ray(r); };
  auto wone = [](const Ray<float>& r) { return batch8::watertight_one_ray(r); };
  auto waone = [](const Ray<float>& r) { return batch8::watertight_accurate_one_ray(r); };
  const std::vector<std::function<std::uint64_t()>> sweeps = {
      batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore<simd8::Native>(r, t, h); }, o_mt),
      batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore_fma<simd8::Native>(r, t, h); }, o_mtf),
      batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight<simd8::Native>(r, t, h); }, o_wt),
      one_ray_sweep(s, group, one, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore_1ray<simd8::Native>(r, t, h); }, o_mt1),
      one_ray_sweep(s, group, one, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore_fma_1ray<simd8::Native>(r, t, h); }, o_mtf1),
      one_ray_sweep(s, group, wone, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight_1ray<simd8::Native>(r, t, h); }, o_wt1),
      batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight_accurate<simd8::Native>(r, t, h); }, o_wa),
      one_ray_sweep(s, group, waone, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight_accurate_1ray<simd8::Native>(r, t, h); }, o_wa1)};
  const std::vector<Timing> tk = time_interleaved(sweeps, s.packs.size() * 8, c.o.repetitions, c.o.min_rep_ms);
  auto mt = [](auto& r, auto& t) { return triangle::moller_trumbore<float>(r, t); };
  auto mtf = [](auto& r, auto& t) { return triangle::moller_trumbore_fma<float>(r, t); };
  auto wt = [](auto& r, auto& t) { return triangle::watertight<float>(r, t); };
  using CB = simd8::counting::Backend;
  batch_note(c, p, "moller_trumbore", s, tk[0], [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore<CB>(r, t, h); }, mt, o_mt);
  batch_note(c, p, "moller_trumbore_fma", s, tk[1], [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore_fma<CB>(r, t, h); }, mtf, o_mtf);
  batch_note(c, p, "watertight", s, tk[2], [](auto& r, auto& t, auto& h) { return batch8::detail::watertight<CB>(r, t, h); }, wt, o_wt);
  // Counted per pack with its ray's lane 0 (every lane of a pack holds the pack's ray); the
  // per-ray preparation is scalar and not counted.
  batch_note(c, p, "moller_trumbore_1ray", s, tk[3], [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore_1ray<CB>(batch8::one_ray(batch8::get_lane(r, 0)), t, h); }, mt, o_mt1);
  batch_note(c, p, "moller_trumbore_fma_1ray", s, tk[4], [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore_fma_1ray<CB>(batch8::one_ray(batch8::get_lane(r, 0)), t, h); }, mtf, o_mtf1);
  batch_note(c, p, "watertight_1ray", s, tk[5], [](auto& r, auto& t, auto& h) { return batch8::detail::watertight_1ray<CB>(batch8::watertight_one_ray(batch8::get_lane(r, 0)), t, h); }, wt, o_wt1);
  auto wa = [](auto& r, auto& t) { return triangle::watertight_accurate<float>(r, t); };
  batch_note(c, p, "watertight_accurate", s, tk[6], [](auto& r, auto& t, auto& h) { return batch8::detail::watertight_accurate<CB>(r, t, h); }, wa, o_wa);
  batch_note(c, p, "watertight_accurate_1ray", s, tk[7], [](auto& r, auto& t, auto& h) { return batch8::detail::watertight_accurate_1ray<CB>(batch8::watertight_accurate_one_ray(batch8::get_lane(r, 0)), t, h); }, wa, o_wa1);
}

void bench_triangle(Ctx& c) {
  const Primitive p = Primitive::triangle;
  for (const std::string& fam : chosen_families(c.o, p)) {
    progress(c, p, fam);
    if (const std::size_t group = one_ray_group(fam)) {
      bench_triangle_one_ray(c, group);
      continue;
    }
    const TriangleSet s = triangle_set(fam, c.o.cases, c.o.seed);
    scalar_rows(c, p, s, triangle_methods());
    // The batched kernels and the hand-written peers, timed interleaved (repetition by repetition,
    // in turn), so that the ratios the targets compare see the same machine state: on a shared VM
    // rows timed a few seconds apart drift by 5-10%.
    using H8 = batch8::TriangleHits8;
    std::vector<H8> o_mt, o_mtf, o_wt, o_wa, o_sa, o_pu, o_pf;
    std::vector<std::function<std::uint64_t()>> sweeps = {
        batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore<simd8::Native>(r, t, h); }, o_mt),
        batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::moller_trumbore_fma<simd8::Native>(r, t, h); }, o_mtf),
        batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight<simd8::Native>(r, t, h); }, o_wt),
        batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::watertight_accurate<simd8::Native>(r, t, h); }, o_wa),
        batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return batch8::detail::segura_feito_accurate<simd8::Native>(r, t, h); }, o_sa)};
    if (c.o.peers) {
      sweeps.push_back(batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return mt_avx2_handwritten_unfused(r, t, h); }, o_pu));
      sweeps.push_back(batch_sweep(s, [](auto& r, auto& t, auto& h) ISECT_BENCH_INLINE { return mt_avx2_handwritten_fma(r, t, h); }, o_pf));
    }
    const std::vector<Timing> tk = time_interleaved(sweeps, s.packs.size() * 8, c.o.repetitions, c.o.min_rep_ms);
    batch_note(c, p, "moller_trumbore", s, tk[0],
               [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore<simd8::counting::Backend>(r, t, h); },
               [](auto& r, auto& t) { return triangle::moller_trumbore<float>(r, t); }, o_mt);
    batch_note(c, p, "moller_trumbore_fma", s, tk[1],
               [](auto& r, auto& t, auto& h) { return batch8::detail::moller_trumbore_fma<simd8::counting::Backend>(r, t, h); },
               [](auto& r, auto& t) { return triangle::moller_trumbore_fma<float>(r, t); }, o_mtf);
    batch_note(c, p, "watertight", s, tk[2],
               [](auto& r, auto& t, auto& h) { return batch8::detail::watertight<simd8::counting::Backend>(r, t, h); },
               [](auto& r, auto& t) { return triangle::watertight<float>(r, t); }, o_wt);
    batch_note(c, p, "watertight_accurate", s, tk[3],
               [](auto& r, auto& t, auto& h) { return batch8::detail::watertight_accurate<simd8::counting::Backend>(r, t, h); },
               [](auto& r, auto& t) { return triangle::watertight_accurate<float>(r, t); }, o_wa);
    batch_note(c, p, "segura_feito_accurate", s, tk[4],
               [](auto& r, auto& t, auto& h) { return batch8::detail::segura_feito_accurate<simd8::counting::Backend>(r, t, h); },
               [](auto& r, auto& t) { return triangle::segura_feito_accurate<float>(r, t); }, o_sa);
    if (!c.o.peers) continue;
    auto peer = [&](const char* name, const Timing& t, int ops, int mul, int add) {
      c.row(p, name, "f32", "peer", fam, s.packs.size() * 8, t);
      KernelNote k;
      k.primitive = "triangle";
      k.method = std::string(name) + " (peer)";
      k.family = fam;
      k.ops_per_case = ops / 8.0;
      k.mul_ops_per_case = mul / 8.0;
      k.add_ops_per_case = add / 8.0;
      kernel_limit(k, c.peak);
      k.achieved = t.ns_per_case > 0 ? k.limit_ns / t.ns_per_case : 0;
      c.res.kernels.push_back(k);
    };
    peer("moller_trumbore_avx2_handwritten", tk[5], kMtAvx2UnfusedOps, kMtAvx2UnfusedMulOps, kMtAvx2UnfusedAddOps);
    peer("moller_trumbore_fma_avx2_handwritten", tk[6], kMtAvx2Ops, kMtAvx2MulOps, kMtAvx2AddOps);
    oracle_rows(
        c, p, s, [](auto& r, auto& t) { return oracle::triangle(r, t, oracle::kT32); },
        [](auto& r, auto& t) { return oracle::triangle_exact(r, t); });
    peer_rows(c, p, fam, cgal_triangle_peers(s, c.o.repetitions, c.o.min_rep_ms, c.o.slow_peers));
    peer_rows(c, p, fam, embree_triangle_peers(s, c.o.repetitions, c.o.min_rep_ms));
  }
}

void bench_box(Ctx& c) {
  const Primitive p = Primitive::box;
  for (const std::string& fam : chosen_families(c.o, p)) {
    progress(c, p, fam);
    const BoxSet s = box_set(fam, c.o.cases, c.o.seed);
    scalar_rows(c, p, s, box_methods());
    // The float kernel and its accurate rung, interleaved (their ratio is read off one machine state).
    std::vector<batch8::BoxHits8> o_sr, o_sra;
    const std::vector<Timing> tk = time_interleaved(
        {batch_sweep(s, [](auto& r, auto& b, auto& h) ISECT_BENCH_INLINE { return batch8::detail::slab_robust<simd8::Native>(r, b, h); }, o_sr),
         batch_sweep(s, [](auto& r, auto& b, auto& h) ISECT_BENCH_INLINE { return batch8::detail::slab_robust_accurate<simd8::Native>(r, b, h); }, o_sra)},
        s.packs.size() * 8, c.o.repetitions, c.o.min_rep_ms);
    batch_note(c, p, "slab_robust", s, tk[0],
               [](auto& r, auto& b, auto& h) { return batch8::detail::slab_robust<simd8::counting::Backend>(r, b, h); },
               [](auto& r, auto& b) { return box::slab_robust<float>(r, b); }, o_sr);
    batch_note(c, p, "slab_robust_accurate", s, tk[1],
               [](auto& r, auto& b, auto& h) { return batch8::detail::slab_robust_accurate<simd8::counting::Backend>(r, b, h); },
               [](auto& r, auto& b) { return box::slab_robust_accurate<float>(r, b); }, o_sra);
    if (!c.o.peers) continue;
    oracle_rows(
        c, p, s, [](auto& r, auto& b) { return oracle::box(r, b, oracle::kT32); },
        [](auto& r, auto& b) { return oracle::box_exact(r, b); });
    peer_rows(c, p, fam, cgal_box_peers(s, c.o.repetitions, c.o.min_rep_ms, c.o.slow_peers));
  }
}

void bench_sphere(Ctx& c) {
  const Primitive p = Primitive::sphere;
  for (const std::string& fam : chosen_families(c.o, p)) {
    progress(c, p, fam);
    const SphereSet s = sphere_set(fam, c.o.cases, c.o.seed);
    scalar_rows(c, p, s, sphere_methods());
    std::vector<batch8::SphereHits8> o_st, o_sta;
    const std::vector<Timing> tk = time_interleaved(
        {batch_sweep(s, [](auto& r, auto& b, auto& h) ISECT_BENCH_INLINE { return batch8::detail::stable<simd8::Native>(r, b, h); }, o_st),
         batch_sweep(s, [](auto& r, auto& b, auto& h) ISECT_BENCH_INLINE { return batch8::detail::stable_accurate<simd8::Native>(r, b, h); }, o_sta)},
        s.packs.size() * 8, c.o.repetitions, c.o.min_rep_ms);
    batch_note(c, p, "stable", s, tk[0],
               [](auto& r, auto& b, auto& h) { return batch8::detail::stable<simd8::counting::Backend>(r, b, h); },
               [](auto& r, auto& b) { return sphere::stable<float>(r, b); }, o_st);
    batch_note(c, p, "stable_accurate", s, tk[1],
               [](auto& r, auto& b, auto& h) { return batch8::detail::stable_accurate<simd8::counting::Backend>(r, b, h); },
               [](auto& r, auto& b) { return sphere::stable_accurate<float>(r, b); }, o_sta);
    if (!c.o.peers) continue;
    oracle_rows(
        c, p, s, [](auto& r, auto& b) { return oracle::sphere(r, b, oracle::kT32); },
        [](auto& r, auto& b) { return oracle::sphere_exact(r, b); });
    peer_rows(c, p, fam, cgal_sphere_peers(s, c.o.repetitions, c.o.min_rep_ms, c.o.slow_peers));
    peer_rows(c, p, fam, embree_sphere_peers(s, c.o.repetitions, c.o.min_rep_ms));
  }
}

void bench_patch(Ctx& c) {
  const Primitive p = Primitive::patch;
  for (const std::string& fam : chosen_families(c.o, p)) {
    progress(c, p, fam);
    const PatchSet s = patch_set(fam, c.o.cases, c.o.seed);
    scalar_rows(c, p, s, patch_methods());
    batch_row<PatchSet, batch8::PatchHits8>(
        c, p, "bilinear", s,
        [](auto& r, auto& b, auto& h) ISECT_BENCH_INLINE { return batch8::detail::bilinear<simd8::Native>(r, b, h); },
        [](auto& r, auto& b, auto& h) { return batch8::detail::bilinear<simd8::counting::Backend>(r, b, h); },
        [](auto& r, auto& b) { return patch::bilinear<float>(r, b); });
    if (!c.o.peers) continue;
    oracle_rows(
        c, p, s, [](auto& r, auto& b) { return oracle::patch(r, b, oracle::kT32); },
        [](auto& r, auto& b) { return oracle::patch_exact(r, b); });
  }
}

const BenchRow* find_row(const BenchResult& r, const std::string& prim, const std::string& method,
                         const std::string& prec, const std::string& mode, const std::string& fam) {
  for (const BenchRow& b : r.rows)
    if (b.primitive == prim && b.method == method && b.precision == prec && b.mode == mode && b.family == fam)
      return &b;
  return nullptr;
}

std::string fmt2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

// The targets (targets.cpp), checked on the numbers of this run.
void target_notes(BenchResult& r) {
  for (const KernelTarget& t : kernel_targets()) {
    const BenchRow* num = find_row(r, t.num.primitive, t.num.method, "f32", t.num.mode, t.num.family);
    const BenchRow* den = find_row(r, t.den.primitive, t.den.method, "f32", t.den.mode, t.den.family);
    if (num && den && den->ns_per_case > 0) r.notes.push_back(target_text(t.what, num->ns_per_case / den->ns_per_case, t.op, t.value));
  }
  // Information, not targets: the one-ray kernels with a ray per pack (each ray's preparation, in
  // scalar code, paid per 8 pairs: not the layout the kernels are for), and the unfused kernel
  // against the FMA peer (different arithmetic).
  const std::string one = kOneRayFamily, one8 = kOneRayFamily8;
  const BenchRow* m8b = find_row(r, "triangle", "moller_trumbore", "f32", "batch8", one8);
  const BenchRow* w1b = find_row(r, "triangle", "watertight_1ray", "f32", "batch8", one8);
  const BenchRow* m1b = find_row(r, "triangle", "moller_trumbore_1ray", "f32", "batch8", one8);
  if (m8b && w1b && m1b)
    r.notes.push_back("information: with a ray per pack (" + one8 + "), batch8 watertight_1ray / batch8 "
                      "moller_trumbore = " + fmt2(w1b->ns_per_case / m8b->ns_per_case) + ", / batch8 "
                      "moller_trumbore_1ray = " + fmt2(w1b->ns_per_case / m1b->ns_per_case) +
                      " (each ray's preparation paid per 8 pairs)");
  const BenchRow* mb = find_row(r, "triangle", "moller_trumbore", "f32", "batch8", "random");
  const BenchRow* hf = find_row(r, "triangle", "moller_trumbore_fma_avx2_handwritten", "f32", "peer", "random");
  if (mb && hf)
    r.notes.push_back("information: batch8 moller_trumbore (unfused) / hand-written AVX2 FMA (random) = " +
                      fmt2(mb->ns_per_case / hf->ns_per_case) + " (different arithmetic: the FMA kernel computes "
                      "moller_trumbore_fma's answers, not moller_trumbore's)");
  for (const KernelNote& k : r.kernels)
    if (k.family == "random" || (k.family == one && k.method.find("_1ray") != std::string::npos))
      r.notes.push_back("achieved/limit " + k.primitive + "/" + k.method + " (" + k.family + "): " + fmt2(100 * k.achieved) +
                        "% (want >= " + std::to_string(int(100 * kAchievedLimitTarget + 0.5)) + "%)");
  std::size_t bad = 0, all = 0;
  for (const KernelNote& k : r.kernels) {
    bad += k.mismatches;
    all += k.checked;
  }
  r.notes.push_back("batch8 answers identical to the scalar twins: " + std::to_string(all - bad) + "/" +
                    std::to_string(all) + " lanes");
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
  BenchResult res;
  res.machine = describe_machine();
  // Pinned to the CPU it starts on: a migration mid-run would mix two CPUs' states into one
  // ratio, and on the development VM the two vCPUs differ (one often shares its core with a
  // neighbour: everything there is ~1.5x slower). `taskset -c K isect bench` chooses the CPU.
  if (const int cpu = sched_getcpu(); cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) == 0) res.machine.pinned_cpu = cpu;
  }
  res.machine.peaks = measure_peaks();
  res.machine.peak_vfma_per_ns = res.machine.peaks.fma;
  res.machine.peak_spread = res.machine.peaks.fma_spread;
  Ctx c{o, res, res.machine.peaks};
  std::vector<Primitive> prims = o.primitives;
  if (prims.empty()) prims = {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch};
  for (const std::string& f : o.families) {  // a family no chosen primitive has is a usage error
    bool known = false;
    for (Primitive p : prims) {
      const auto all = families_of(p);
      known = known || std::find(all.begin(), all.end(), f) != all.end();
    }
    if (!known) throw std::invalid_argument("unknown family `" + f + "` for the chosen primitives");
  }
  check_timing_options(o.repetitions, o.min_rep_ms);
  if (o.cases < 8 || o.cases > io::kMaxBenchCases)
    throw std::invalid_argument("cases must be in 8.." + std::to_string(io::kMaxBenchCases));
  set_stop_flag(o.stop);
  try {
    for (Primitive p : prims) {
      switch (p) {
        case Primitive::triangle: bench_triangle(c); break;
        case Primitive::box: bench_box(c); break;
        case Primitive::sphere: bench_sphere(c); break;
        case Primitive::patch: bench_patch(c); break;
      }
    }
  } catch (const Interrupted&) {
    set_stop_flag(nullptr);
    res.interrupted = true;
    res.notes.push_back("interrupted: the rows above are the measurements finished before the signal");
    return res;
  }
  set_stop_flag(nullptr);
  // The peak again at the end: the rate the kernels saw lies between (clocks drift on shared VMs).
  double sp = 0;
  const double peak2 = measure_peak_vfma(&sp);
  res.notes.push_back("peak vector FMA rate at the end of the run: " + fmt2(peak2) + " G/s (start: " +
                      fmt2(res.machine.peak_vfma_per_ns) + ")");
  target_notes(res);
  return res;
}

}  // namespace isect::bench
