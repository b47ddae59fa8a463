// The integrator: Whitted / Cook distribution ray tracing over the run's Frame. Direct light
// with shadow rays, mirror reflection, Fresnel refraction and glossy (power-cosine) reflection,
// each secondary ray leaving its surface by the run's offset strategy.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/geometric.hpp>

#include "isect/offset.hpp"
#include "lights.hpp"
#include "sampling.hpp"
#include "artifact_check.hpp"
#include "spawn.hpp"
#include "surface.hpp"
#include "stop_flag.hpp"
#include "trace_stats.hpp"

// The artifact check is compiled in unless ISECT_ARTIFACT_CHECK is 0 (a build that measures what
// the check's counters cost a render with --maps off: scripts/check-overhead.sh).
#ifndef ISECT_ARTIFACT_CHECK
#define ISECT_ARTIFACT_CHECK 1
#endif

namespace isect::render::detail {

inline constexpr bool kArtifactCheck = ISECT_ARTIFACT_CHECK != 0;

// One eye sample's identity (it keys the sample streams), its time, its pixel's map counters
// (null without maps) and the run's stop flag (polled inside long sample loops).
template <class T> struct Ctx {
  std::uint64_t pixel, sample;
  T time;
  PixelMaps* pm;
  const StopFlag* stop;
  bool stopped() const { return (*stop)(); }
};

template <class T> class Integrator {
 public:
  explicit Integrator(const Frame<T>& fr) : fr_(fr), g_(fr.g), sc_(fr.sc), opt_(fr.opt), checker_(fr) {}

  // An eye ray with primary_only: radiance() without what cannot apply (no area lights are
  // visible, plan_effects; no self-hit check): the closest hit's normal colour or the background.
  dvec3 primary_radiance(const Ray<T>& r, Ctx<T>& cx, ThreadStats& st) const {
    const PrimHit<T> h = g_.closest(r, cx.time, st.c);
    if (!h.hit) return sc_.background;
    ++st.primary_hits;
    return normal_colour(g_, r, h, glm::normalize(D(r.d)), cx.time);
  }

  // The light along r (an eye ray: from == null; a secondary ray of kind `kind` leaving *from,
  // skipping what `skip` says of the primitive left, judged by the artifact check with maps on).
  dvec3 radiance(const Ray<T>& r, int depth, std::uint64_t path, Ctx<T>& cx, ThreadStats& st, const Surface<T>* from,
                 const Skip<T>& skip = {}, int kind = kReflectionRay) const {
    const PrimHit<T> h = g_.closest(r, cx.time, st.c, skip);
    const bool primary = from == nullptr;
    if (kArtifactCheck && from && cx.pm) record(checker_.bounce(*from, r, h, cx.time), kind, *from, cx, st);
    // Visible area lights: a ray that meets a light's shape before any surface sees its emission.
    if (fr_.plan.area_lights) {
      double tl;
      if (const Light* l = light_hit(sc_, r, h.hit ? double(h.t) : std::numeric_limits<double>::infinity(), tl))
        return l->color;
    }
    if (!h.hit) return sc_.background;
    if (primary) ++st.primary_hits;
    const dvec3 dn = glm::normalize(D(r.d));
    if (opt_.primary_only) return normal_colour(g_, r, h, dn, cx.time);
    const Surface<T> s = surface(fr_, r, h, cx.time);
    const dvec3 ng = D(s.n);
    const bool front = glm::dot(ng, dn) < 0;
    const dvec3 geo = front ? ng : -ng;  // facing the incoming ray
    // Shading normal: interpolated for smooth meshes (turned with the geometric one), unless it
    // faces away from the incoming ray (then reflection about it would point into the surface).
    dvec3 ns = geo;
    if (s.smooth) {
      const dvec3 sh = front ? s.shading : -s.shading;
      if (glm::dot(sh, dn) < 0) ns = sh;
    }
    const Material& m = *s.mat;
    const dvec3 p = D(s.p);
    const dvec3 refl = dn - 2 * glm::dot(dn, ns) * ns;
    dvec3 c = sc_.ambient * m.color;

    // Direct light: one shadow ray per point light, light_samples per area light; none when the
    // surface faces away from the light (SPD rule 10).
    const bool diffuse_like = m.kind != MaterialKind::mirror && m.kind != MaterialKind::dielectric;
    if (diffuse_like) {
      for (std::size_t li = 0; li < sc_.lights.size(); ++li) {
        const Light& l = sc_.lights[li];
        const int n = l.kind == LightKind::point ? 1 : std::max(1, opt_.light_samples);
        Stream ls(opt_.seed, cx.pixel, cx.sample, kLight, combine(path, li));
        const Pattern pat = opt_.light_sampling == LightSampling::regular  ? Pattern::regular
                            : opt_.light_sampling == LightSampling::random ? Pattern::random
                                                                           : Pattern::stratified;
        dvec3 acc(0.0);
        for (int k = 0; k < n; ++k) {
          if (cx.stopped()) return c;  // the caller drops an interrupted sample
          double u = 0.5, v = 0.5;
          if (l.kind != LightKind::point) {
            square_sample(pat, k, n, ls, u, v);
            ++st.light_samples;
          }
          const dvec3 y = light_point(l, u, v, p);
          const dvec3 ld = y - p;
          const double dl = glm::length(ld);
          if (!(dl > 0)) continue;
          const dvec3 lu = ld / dl;
          const double cosl = glm::dot(ns, lu);
          if (cosl <= 0) continue;
          if (shadowed(s, y, cx, st)) continue;
          dvec3 term = m.kd * m.color * cosl;
          if (m.kind == MaterialKind::nff && m.ks > 0 && m.exponent > 0)
            term += dvec3(m.ks * std::pow(std::max(0.0, glm::dot(refl, lu)), m.exponent));
          // TOML point lights fall off with the inverse square of the distance (NFF lights do not).
          acc += term * l.color / (l.kind == LightKind::point && l.inverse_square ? dl * dl : 1.0);
        }
        c += acc / double(n);
      }
    }
    if (depth >= fr_.max_depth) return c;

    switch (m.kind) {
      case MaterialKind::diffuse: break;
      case MaterialKind::mirror:
        ++st.reflection;
        c += m.tint * secondary(s, refl, depth + 1, combine(path, 1), cx, st, kReflectionRay);
        break;
      case MaterialKind::phong: {
        if (!(m.ks > 0)) break;
        const int n = std::max(1, opt_.glossy_samples);
        Stream gs(opt_.seed, cx.pixel, cx.sample, kGlossy, path);
        const dvec3 a = std::fabs(refl.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        const dvec3 t1 = glm::normalize(glm::cross(refl, a)), t2 = glm::cross(refl, t1);
        dvec3 acc(0.0);
        for (int k = 0; k < n; ++k) {
          if (cx.stopped()) return c;
          double u, v;
          square_sample(Pattern::stratified, k, n, gs, u, v);
          ++st.glossy_samples;
          // Power-cosine lobe around the mirror direction: cos = u^(1/(e+1)).
          const double ct = std::pow(u, 1.0 / (m.exponent + 1)), stt = std::sqrt(std::max(0.0, 1 - ct * ct));
          const double phi = 2 * 3.14159265358979323846 * v;
          const dvec3 dir = ct * refl + stt * (std::cos(phi) * t1 + std::sin(phi) * t2);
          if (glm::dot(dir, ns) <= 0) continue;  // below the surface: no ray, no light
          ++st.glossy;
          acc += secondary(s, dir, depth + 1, combine(path, 3 + k), cx, st, kGlossyRay);
        }
        c += m.ks * m.tint * acc / double(n);
        break;
      }
      case MaterialKind::dielectric:
      case MaterialKind::nff: {
        const bool transmits = m.kind == MaterialKind::dielectric || m.kt > 0;
        const bool reflects = m.kind == MaterialKind::dielectric || m.ks > 0;
        double kr = m.kind == MaterialKind::nff ? m.ks : 0.0;
        double kt = m.kind == MaterialKind::nff ? m.kt : 0.0;
        dvec3 tdir(0.0);
        bool tir = false;
        if (transmits) {
          const double eta = front ? 1.0 / m.ior : m.ior;
          const double ci = -glm::dot(dn, ns);
          const double k = 1 - eta * eta * (1 - ci * ci);
          if (k < 0) {
            tir = true;
          } else {
            const double ct = std::sqrt(k);
            tdir = eta * dn + (eta * ci - ct) * ns;
            if (m.kind == MaterialKind::dielectric) {
              // Fresnel for unpolarised light between the two media.
              const double n1 = front ? 1.0 : m.ior, n2 = front ? m.ior : 1.0;
              const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
              const double rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);
              kr = 0.5 * (rs * rs + rp * rp);
              kt = 1 - kr;
            }
          }
          if (tir) {  // all of it is reflected (SPD rule 9: a reflection ray is still generated)
            kr = m.kind == MaterialKind::dielectric ? 1.0 : kr + kt;
            kt = 0;
          }
        }
        if ((reflects || tir) && kr > 0) {
          ++st.reflection;
          c += kr * m.tint * secondary(s, refl, depth + 1, combine(path, 1), cx, st, kReflectionRay);
        }
        if (transmits && !tir && kt > 0) {
          ++st.refraction;
          c += kt * m.tint * secondary(s, tdir, depth + 1, combine(path, 2), cx, st, kRefractionRay);
        }
        break;
      }
    }
    return c;
  }

 private:
  // Traces a secondary ray of `kind` leaving s in direction dir.
  dvec3 secondary(const Surface<T>& s, const dvec3& dir, int depth, std::uint64_t path, Ctx<T>& cx, ThreadStats& st,
                  int kind) const {
    const Spawned<T> sp = spawn(fr_, s, TV<T>(dir), std::numeric_limits<T>::infinity(), cx.time);
    return radiance(sp.ray, depth, path, cx, st, &s, sp.skip, kind);
  }

  // Whether the shadow ray r is blocked by the primitive it leaves (height field: its own cell),
  // under the same skip as the traversal.
  bool own_blocks(const Surface<T>& s, const Ray<T>& r, const Skip<T>& skip, Counters& c, T time) const {
    if (s.kind != kHeightField) return g_.test(s.prim, r, time, c, skip).hit;
    Ray<T> q = r;
    if (g_.moving[s.object]) q.o = q.o - g_.velocity[s.object] * time;
    if (skip.prim == s.prim) {
      if (skip.rule.all) return false;
      q.tmin = std::max(q.tmin, skip.rule.tmin);
      if (!(q.tmin <= q.tmax)) return false;
    }
    ++c.tests[kHeightField];
    ++c.tests[kPatch];  // cells count under both, as in the traversal
    const auto ph = g_.hf_method(q, g_.hfields[s.index].cell(s.ci, s.cj));
    return ph.hit && ph.t >= q.tmin && ph.t <= q.tmax;
  }

  // Shadow ray from the surface towards the point y (segment, tmax just short of y).
  bool shadowed(const Surface<T>& s, const dvec3& y, Ctx<T>& cx, ThreadStats& st) const {
    ++st.shadow;
    const dvec3 p = D(s.p);
    Ray<T> r = secondary_ray<T>(opt_.offset, s.sp, TV<T>(glm::normalize(y - p)), T(opt_.epsilon), T(0));
    // Re-aimed at y from the (possibly moved) origin with a unit direction (so eps is a
    // distance); tmax just short of y so the light's own position never blocks.
    const dvec3 to = y - D(r.o);
    const double dist = glm::length(to);
    r.d = TV<T>(to / dist);
    r.tmax = T(dist * (1 - 1.0 / 1024));
    const Skip<T> skip = skips_self(opt_.offset) ? self_skip_of(g_, s, r, cx.time) : Skip<T>{};
    if (!(r.tmax >= r.tmin)) {
      if (kArtifactCheck && cx.pm) record(checker_.shadow(s, r, false, false, cx.time), kShadowRay, s, cx, st);
      return false;
    }
    if (!kArtifactCheck || !cx.pm) return g_.occluded(r, cx.time, st.c, skip);
    const bool own = own_blocks(s, r, skip, st.c, cx.time);
    const bool occ = own || g_.occluded(r, cx.time, st.c, skip);
    record(checker_.shadow(s, r, occ, own, cx.time), kShadowRay, s, cx, st);
    return occ;
  }

  static void record(const Verdict& v, int kind, const Surface<T>& from, Ctx<T>& cx, ThreadStats& st) {
    ++cx.pm->n[v.cls];
    st.check.add(v, kind, from.kind);
  }

  const Frame<T>& fr_;
  const Geometry<T>& g_;
  const Scene& sc_;
  const RenderOptions& opt_;
  ArtifactChecker<T> checker_;
};

}  // namespace isect::render::detail
