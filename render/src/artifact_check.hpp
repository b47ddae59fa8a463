// The artifact check (--maps): every secondary ray of a run judged against a certified reference.
// The reference is what a tracer with an exact hit point would have found: the parent ray's exact
// intersection x with the surface it hit (oracle::ExactHit), the run's secondary direction, and the
// first proper hit of the segment x + s d, s in (0, tmax] (oracle::first_hit: certified, or unknown).
// The run's answer and the reference give one class per ray (docs/epsilon-lab.md):
//   shadow rays:  ok (same occluded / unoccluded), acne (blocked by its own primitive where the
//                 reference is unoccluded), false_occlusion (blocked by another primitive where the
//                 reference is unoccluded), leak (the reference is blocked, the run's ray is not);
//   other rays:   ok (the reference's first hit: the same primitive and the same root), self_hit
//                 (the run's hit is the root at the origin of the primitive it left), leak (the
//                 run's ray missed, or hit farther than, the reference's first hit), wrong_hit
//                 (another primitive or root, nearer than the reference's or not met by it at all);
//   undecided, with its reason, when the reference cannot be certified.
// Candidates for the reference come from the run's BVH, walked with a conservative segment test
// (the segment's origin box widened); brute force (every primitive) is an option for tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>
#include <vector>

#include "isect/segment_reference.hpp"
#include "surface.hpp"
#include "trace_stats.hpp"

namespace isect::render::detail {

enum RayClassIndex : int { kOk = 0, kSelfHit, kAcne, kLeak, kFalseOcclusion, kWrongHit, kUndecided };
enum RayKindIndex : int { kShadowRay = 0, kReflectionRay, kRefractionRay, kGlossyRay };
enum UndecidedIndex : int { kParentFalseHit = 0, kParentTangent, kDegenerate, kBudget };
// A ray whose reference needs more candidates than this beyond double intervals (a scene collapsed
// below its precision: every primitive overlapping every other) is undecided (escalation_budget)
// rather than judged at MPFI and GMP cost for each of thousands of candidates.
constexpr int kEscalationBudget = 8;

struct Verdict {
  int cls = kOk;
  int reason = -1;  // cls == kUndecided: an UndecidedIndex
};

template <class T> class ArtifactChecker {
 public:
  explicit ArtifactChecker(const Frame<T>& fr, bool brute_force = false) : fr_(fr), g_(fr.g), brute_(brute_force) {}

  // A shadow ray: the run's ray r (as traced), whether it was blocked and whether by the primitive left.
  Verdict shadow(const Surface<T>& s, const Ray<T>& r, bool run_occluded, bool run_own, T time) const {
    Verdict v;
    const Origin o = origin(s, time);
    if (o.reason >= 0) return {kUndecided, o.reason};
    const glm::dvec3 d = D(r.d);
    bool unknown = false, over = false;
    const bool ref = any_hit(*o.hit, s, d, double(r.tmax), time, unknown, over);
    if (over) return {kUndecided, kBudget};
    if (!ref && unknown) return {kUndecided, kDegenerate};
    if (ref == run_occluded) return v;
    if (run_occluded) return {run_own ? kAcne : kFalseOcclusion, -1};
    return {kLeak, -1};
  }

  // A reflection, refraction or glossy ray: the run's ray r and its closest hit h.
  Verdict bounce(const Surface<T>& s, const Ray<T>& r, const PrimHit<T>& h, T time) const {
    const Origin o = origin(s, time);
    if (o.reason >= 0) return {kUndecided, o.reason};
    const glm::dvec3 d = D(r.d);
    Nearest ref = nearest(*o.hit, s, d, time);
    if (ref.over) return {kUndecided, kBudget};
    if (ref.unknown) return {kUndecided, kDegenerate};
    if (!h.hit) return {ref.found ? kLeak : kOk, -1};
    // The run's hit in the reference's parameter: o_run + t d = x + s d.
    const glm::dvec3 xm = 0.5 * (o.hit->lo() + o.hit->hi());
    const double s_run = double(h.t) + glm::dot(D(r.o) - xm, d) / glm::dot(d, d);
    const bool own = same_prim(s, h);
    const oracle::RootList roots = oracle::proper_roots(*o.hit, d, ref_prim(h.prim, h.ci, h.cj, time), own);
    // The root of the run's primitive that its hit stands for: the nearest one.
    int best = -1;  // -2: the origin's root
    double bd = std::numeric_limits<double>::infinity();
    auto dist = [&](double l, double u) { return s_run < l ? l - s_run : s_run > u ? s_run - u : 0.0; };
    if (roots.origin) { bd = dist(roots.origin_lo, roots.origin_hi); best = -2; }
    for (int k = 0; k < roots.n; ++k) {
      const double dk = dist(roots.s_lo[k], roots.s_hi[k]);
      if (dk < bd) { bd = dk; best = k; }
    }
    if (best == -2) return {kSelfHit, -1};
    if (best < 0) return {kWrongHit, -1};  // the reference's segment does not meet that primitive
    if (!ref.found) return {kWrongHit, -1};
    const double lo = roots.s_lo[best], hi = roots.s_hi[best];
    // The first hit, or tied with it (intervals that overlap the first one's).
    if (ref.is_tied(h.prim, h.ci, h.cj) && lo <= ref.s_hi && hi >= ref.s_lo) return {kOk, -1};
    if (lo > ref.s_hi) return {kLeak, -1};
    return {kWrongHit, -1};
  }

 private:
  struct Origin {
    std::unique_ptr<oracle::ExactHit> hit;
    int reason = -1;
  };
  struct Cand {
    std::uint32_t prim;
    int ci, cj;
    double s_lo, s_hi;
  };
  struct Nearest {
    bool found = false, unknown = false, over = false;
    double s_lo = 0, s_hi = std::numeric_limits<double>::infinity();
    std::vector<Cand> hits;  // certain hits (the first and any tied with it)
    bool is_tied(std::uint32_t prim, int ci, int cj) const {
      for (const Cand& c : hits)
        if (c.prim == prim && c.ci == ci && c.cj == cj && c.s_lo <= s_hi) return true;
      return false;
    }
  };

  static bool same_prim(const Surface<T>& s, const PrimHit<T>& h) {
    return h.prim == s.prim && (s.kind != kHeightField || (h.ci == s.ci && h.cj == s.cj));
  }

  oracle::RefPrim ref_prim(std::uint32_t prim, int ci, int cj, T time) const {
    using K = oracle::RefPrim::Kind;
    const PrimRef& pr = g_.prims[prim];
    oracle::RefPrim q;
    switch (pr.kind) {
      case kTriangle: {
        const Triangle<T>& t = g_.triangles[pr.index];
        q.kind = K::triangle; q.v[0] = D(t.a); q.v[1] = D(t.b); q.v[2] = D(t.c);
        break;
      }
      case kSphere: {
        const Sphere<T>& s = g_.spheres[pr.index];
        q.kind = K::sphere; q.v[0] = D(s.c); q.r0 = double(s.r);
        break;
      }
      case kBoxPrim: {
        const Box<T>& b = g_.boxes[pr.index];
        q.kind = K::box; q.v[0] = D(b.lo); q.v[1] = D(b.hi);
        break;
      }
      case kPatch: case kHeightField: {
        const Patch<T> p = pr.kind == kPatch ? g_.patches[pr.index] : g_.hfields[pr.index].cell(ci, cj);
        q.kind = K::patch; q.v[0] = D(p.p00); q.v[1] = D(p.p10); q.v[2] = D(p.p01); q.v[3] = D(p.p11);
        break;
      }
      case kCone: {
        const Cone<T>& c = g_.cones[pr.index];
        q.kind = K::cone; q.v[0] = D(c.base); q.v[1] = D(c.apex); q.r0 = double(c.r0); q.r1 = double(c.r1);
        break;
      }
    }
    if (g_.moving[pr.object]) { q.vel = D(g_.velocity[pr.object]); q.time = double(time); }
    return q;
  }

  // The exact point of the surface's parent ray (s.in, s.hit).
  Origin origin(const Surface<T>& s, T time) const {
    Origin o;
    const Ray<double> in{D(s.in.o), D(s.in.d), double(s.in.tmin), double(s.in.tmax)};
    o.hit = std::make_unique<oracle::ExactHit>(in, ref_prim(s.prim, s.ci, s.cj, time), double(s.hit.t));
    switch (o.hit->status()) {
      case oracle::ExactHit::Status::ok: break;
      case oracle::ExactHit::Status::no_root: o.reason = kParentFalseHit; break;
      case oracle::ExactHit::Status::ambiguous: o.reason = kParentTangent; break;
    }
    return o;
  }

  // Whether the segment from the origin box [xl, xh] along d for s in [0, smax] may meet the box
  // [bl, bh]: the box widened by the origin box's width and a relative margin far above the
  // rounding of this test, then a slab test from the origin box's centre.
  static bool may_meet(const glm::dvec3& xl, const glm::dvec3& xh, const glm::dvec3& d, double smax,
                       const double bl[3], const double bh[3]) {
    double t0 = 0, t1 = smax;
    for (int a = 0; a < 3; ++a) {
      const double c = 0.5 * (xl[a] + xh[a]);
      const double m = (xh[a] - xl[a]) + 0x1p-40 * (std::fabs(bl[a]) + std::fabs(bh[a]) + std::fabs(c)) + 1e-300;
      const double lo = bl[a] - m, hi = bh[a] + m;
      if (d[a] == 0) {
        if (c < lo || c > hi) return false;
        continue;
      }
      double n = (lo - c) / d[a], f = (hi - c) / d[a];
      if (n > f) std::swap(n, f);
      t0 = std::max(t0, n - 0x1p-40 * std::fabs(n));
      t1 = std::min(t1, f + 0x1p-40 * std::fabs(f));
      if (t0 > t1) return false;
    }
    return true;
  }

  // Visits every primitive (heightfield: every cell) whose bounds the segment may meet within
  // (0, smax()], smax() read at each step (the nearest search shrinks it); visit(prim, ci, cj)
  // returns false to stop.
  template <class SMax, class F>
  void candidates(const oracle::ExactHit& x, const glm::dvec3& d, SMax smax, F&& visit) const {
    const glm::dvec3 xl = x.lo(), xh = x.hi();
    auto leaf_prim = [&](std::uint32_t i) -> bool {
      const PrimRef& pr = g_.prims[i];
      if (pr.kind == kHeightField) return cells(g_.hfields[pr.index], i, xl, xh, d, smax(), visit);
      return visit(i, 0, 0);
    };
    if (brute_) {
      for (std::uint32_t i = 0; i < g_.prims.size(); ++i)
        if (!leaf_prim(i)) return;
      return;
    }
    if (g_.bvh.nodes.empty()) return;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
      const typename Geometry<T>::Node& n = g_.bvh.nodes[stack.back()];
      stack.pop_back();
      for (int c = 0; c < Geometry<T>::kWidth; ++c) {
        if (n.child[c] == Geometry<T>::Node::kEmpty) continue;
        const double bl[3] = {n.lo[0][c], n.lo[1][c], n.lo[2][c]}, bh[3] = {n.hi[0][c], n.hi[1][c], n.hi[2][c]};
        if (!may_meet(xl, xh, d, smax(), bl, bh)) continue;
        if (n.count[c] == 0) { stack.push_back(n.child[c]); continue; }
        for (std::uint32_t i = n.child[c]; i < n.child[c] + n.count[c]; ++i)
          if (!leaf_prim(i)) return;
      }
    }
  }

  // The height-field cells whose box the segment may meet: a DDA along the segment's xy
  // projection from its origin box's centre, each visited cell with its 8 neighbours (so rounding
  // in the DDA and the origin box's width cannot lose a cell), each cell's box tested.
  template <class F>
  bool cells(const HField<T>& f, std::uint32_t prim, const glm::dvec3& xl, const glm::dvec3& xh, const glm::dvec3& d,
             double smax, F&& visit) const {
    const GridSpec<T>& gs = f.hf.grid;
    const double x0 = double(gs.x0), y0 = double(gs.y0), sx = double(gs.sx), sy = double(gs.sy);
    const glm::dvec3 c = 0.5 * (xl + xh);
    // The xy segment's parameter range inside the grid's footprint.
    double t0 = 0, t1 = smax;
    const double gl[3] = {x0, y0, double(f.zmin)}, gh[3] = {x0 + gs.nx * sx, y0 + gs.ny * sy, double(f.zmax)};
    if (!may_meet(xl, xh, d, smax, gl, gh)) return true;
    for (int a = 0; a < 2; ++a) {
      if (d[a] == 0) continue;
      double n = (gl[a] - c[a]) / d[a], fa = (gh[a] - c[a]) / d[a];
      if (n > fa) std::swap(n, fa);
      t0 = std::max(t0, n);
      t1 = std::min(t1, fa);
    }
    t0 = std::max(0.0, t0 - 1e-9 * std::fabs(t0));
    std::unordered_set<std::uint64_t> seen;
    auto cell_of = [&](double t, int& i, int& j) {
      const double px = c.x + t * d.x, py = c.y + t * d.y;
      i = std::clamp(int(std::floor((px - x0) / sx)), 0, gs.nx - 1);
      j = std::clamp(int(std::floor((py - y0) / sy)), 0, gs.ny - 1);
    };
    auto test_block = [&](int i, int j) -> bool {
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ci = i + di, cj = j + dj;
          if (ci < 0 || cj < 0 || ci >= gs.nx || cj >= gs.ny) continue;
          if (!seen.insert(std::uint64_t(std::uint32_t(cj)) << 32 | std::uint32_t(ci)).second) continue;
          const Patch<T> p = f.cell(ci, cj);
          double bl[3], bh[3];
          for (int a = 0; a < 3; ++a) {
            bl[a] = std::min({double(p.p00[a]), double(p.p10[a]), double(p.p01[a]), double(p.p11[a])});
            bh[a] = std::max({double(p.p00[a]), double(p.p10[a]), double(p.p01[a]), double(p.p11[a])});
          }
          if (!may_meet(xl, xh, d, smax, bl, bh)) continue;
          if (!visit(prim, ci, cj)) return false;
        }
      return true;
    };
    if (!(t0 <= t1)) return true;
    int i, j;
    cell_of(t0, i, j);
    if (d.x == 0 && d.y == 0) return test_block(i, j);
    // Amanatides & Woo along the centre line, t1 possibly +inf: stop at the footprint's edge.
    const int stx = d.x > 0 ? 1 : -1, sty = d.y > 0 ? 1 : -1;
    auto next_t = [&](int k, double org, double g0, double step, double dir, int s) {
      if (dir == 0) return std::numeric_limits<double>::infinity();
      const double line = g0 + (k + (s > 0 ? 1 : 0)) * step;
      return (line - org) / dir;
    };
    double tx = next_t(i, c.x, x0, sx, d.x, stx), ty = next_t(j, c.y, y0, sy, d.y, sty);
    for (int guard = 0; guard < 4 * (gs.nx + gs.ny) + 8; ++guard) {
      if (!test_block(i, j)) return false;
      const double tn = std::min(tx, ty);
      if (!(tn <= t1) || tn > smax) break;
      if (tx <= ty) { i += stx; tx = next_t(i, c.x, x0, sx, d.x, stx); }
      else { j += sty; ty = next_t(j, c.y, y0, sy, d.y, sty); }
      if (i < 0 || j < 0 || i >= gs.nx || j >= gs.ny) break;
    }
    return true;
  }

  bool is_origin_prim(const Surface<T>& s, std::uint32_t prim, int ci, int cj) const {
    return prim == s.prim && (s.kind != kHeightField || (ci == s.ci && cj == s.cj));
  }

  bool any_hit(const oracle::ExactHit& x, const Surface<T>& s, const glm::dvec3& d, double smax, T time,
               bool& unknown, bool& over) const {
    bool hit = false;
    int escalated = 0;
    candidates(x, d, [&] { return smax; }, [&](std::uint32_t prim, int ci, int cj) {
      const oracle::SegmentHit h = oracle::first_hit(x, d, smax, ref_prim(prim, ci, cj, time), is_origin_prim(s, prim, ci, cj));
      if (h.hit == oracle::Certain::yes) { hit = true; return false; }
      if (h.hit == oracle::Certain::unknown) unknown = true;
      if ((h.level > 0 || h.hit == oracle::Certain::unknown) && ++escalated > kEscalationBudget) { over = true; return false; }
      return true;
    });
    return hit && !over;
  }

  Nearest nearest(const oracle::ExactHit& x, const Surface<T>& s, const glm::dvec3& d, T time) const {
    Nearest n;
    std::vector<Cand> unknowns;
    int escalated = 0;
    candidates(x, d, [&] { return n.s_hi; }, [&](std::uint32_t prim, int ci, int cj) {
      const oracle::SegmentHit h = oracle::first_hit(x, d, n.s_hi, ref_prim(prim, ci, cj, time), is_origin_prim(s, prim, ci, cj));
      if ((h.level > 0 || h.hit == oracle::Certain::unknown) && ++escalated > kEscalationBudget) { n.over = true; return false; }
      if (h.hit == oracle::Certain::yes) {
        n.hits.push_back({prim, ci, cj, h.s_lo, h.s_hi});
        if (!n.found || h.s_hi < n.s_hi) { n.s_hi = h.s_hi; }
        n.found = true;
      } else if (h.hit == oracle::Certain::unknown) {
        unknowns.push_back({prim, ci, cj, 0, 0});
      }
      return true;
    });
    if (n.over) return n;
    // The first hit's enclosure: the smallest upper end, and every hit whose enclosure reaches it
    // is tied with it; a primitive left undecided within that range makes the answer unknown.
    if (n.found) {
      n.s_lo = n.s_hi;
      for (const Cand& c : n.hits)
        if (c.s_lo <= n.s_hi) n.s_lo = std::min(n.s_lo, c.s_lo);
    }
    for (const Cand& u : unknowns) {
      // Undecided within (0, s_hi]: re-asked with smax = the first hit's upper end.
      const oracle::SegmentHit h = oracle::first_hit(x, d, n.s_hi, ref_prim(u.prim, u.ci, u.cj, time),
                                                     is_origin_prim(s, u.prim, u.ci, u.cj));
      if (h.hit != oracle::Certain::no) n.unknown = true;
    }
    return n;
  }

  const Frame<T>& fr_;
  const Geometry<T>& g_;
  bool brute_;
};

}  // namespace isect::render::detail
