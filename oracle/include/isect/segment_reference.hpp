// isect/segment_reference.hpp — certified answers for secondary rays: where does a ray that leaves
// the *exact* hit point of its parent first meet the scene? The tracer's artifact check (render/)
// compares what an offset strategy did with what these say (docs/epsilon-lab.md).
//
// - ExactHit: the exact point x where a ray meets a primitive (the root of the primitive along the
//   ray within [tmin, tmax] nearest the run's t), held as the ray, the primitive and which root, so
//   that it can be evaluated to any precision. Its status says when the run's hit has no exact
//   counterpart (no root in range: the run's hit was a false hit) or the roots cannot be told
//   apart (a tangent hit).
// - first_hit: the first proper hit of the segment x + s d, s in (0, smax], with a primitive:
//   "proper" excludes s = 0, the surface the segment starts on (for the primitive x lies on: every
//   hit of a planar one, and the root at x of a curved one; for any other primitive a hit at exactly
//   s = 0 as well). The answer is certain: each predicate (root existence, the sign of s, s <= smax,
//   the root inside the primitive) is evaluated in double interval arithmetic with outward rounding,
//   and, where an interval cannot decide, again in MPFI intervals at 128 and then 1024 bits, and
//   for a planar primitive seen from a planar one's point (everything rational) in exact rational
//   arithmetic (GMP), which decides every case: a closed primitive is met on its edge. What even
//   1024 bits cannot decide with a curved primitive involved (a segment through a tangent point or
//   an edge exactly, or starting exactly on another surface) is `unknown`, never guessed.
// Inputs are double (the run's float or double values, exact). A moving primitive is displaced by
// vel * time, the exact product of the two values given. No CGAL, GMP or MPFR type appears here.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "isect/types.hpp"

namespace isect::oracle {

struct RefPrim {
  enum class Kind : std::uint8_t { triangle, sphere, box, patch, cone };
  Kind kind = Kind::triangle;
  // triangle: a b c; sphere: centre; box: lo hi; patch: p00 p10 p01 p11; cone: base apex
  glm::dvec3 v[4]{};
  double r0 = 0, r1 = 0;  // sphere: radius; cone: radius at base, at apex
  glm::dvec3 vel{0.0};    // the primitive is displaced by vel * time (exact)
  double time = 0;
};

enum class Certain : std::uint8_t { no, yes, unknown };

class ExactHit {
 public:
  enum class Status : std::uint8_t { ok, no_root, ambiguous };
  // The exact point of `ray` on `prim` nearest t_hint (the run's t) among the roots in [tmin, tmax].
  ExactHit(const Ray<double>& ray, const RefPrim& prim, double t_hint);
  Status status() const { return status_; }
  // An enclosure of the exact point (valid when status() == ok).
  const glm::dvec3& lo() const { return lo_; }
  const glm::dvec3& hi() const { return hi_; }
  const RefPrim& prim() const { return prim_; }
  const Ray<double>& ray() const { return ray_; }
  int level() const { return level_; }  // 0 double, 1 MPFI 128, 2 MPFI 1024, 3 exact: where it was isolated
  // The root's parameter along the ray: an enclosure [t_lo, t_hi] that isolates it; for a box,
  // the axis and side of the face it lies on.
  double t_lo() const { return t_lo_; }
  double t_hi() const { return t_hi_; }
  int face_axis() const { return axis_; }
  bool face_hi() const { return hi_face_; }

 private:
  Ray<double> ray_;
  RefPrim prim_;
  Status status_ = Status::no_root;
  int level_ = 0;
  double t_lo_ = 0, t_hi_ = 0;
  int axis_ = -1;
  bool hi_face_ = false;
  glm::dvec3 lo_{0.0}, hi_{0.0};
};

struct SegmentHit {
  Certain hit = Certain::unknown;
  double s_lo = 0, s_hi = 0;  // hit == yes: an enclosure of the first proper hit's s
  int level = 0;              // the level that decided (0 double, 1 MPFI 128, 2 MPFI 1024, 3 exact)
};

// The first proper hit of x + s d, s in (0, smax] (smax may be +inf), with q; q_is_origin: q is the
// primitive x lies on (from.prim()). Starts at `level` and escalates while undecided.
SegmentHit first_hit(const ExactHit& from, const glm::dvec3& d, double smax, const RefPrim& q, bool q_is_origin,
                     int level = 0);

// The proper roots of x + s d with q (the origin's root excluded when q_is_origin), as enclosures
// s_lo[k] <= s <= s_hi[k], at most 2, for matching a run's hit to one of them; `origin_root` is set
// when q_is_origin and q has a root at x (curved primitives), with its enclosure in *origin_lo/hi.
struct RootList {
  int n = 0;
  double s_lo[2]{}, s_hi[2]{};
  bool origin = false;
  double origin_lo = 0, origin_hi = 0;
};
RootList proper_roots(const ExactHit& from, const glm::dvec3& d, const RefPrim& q, bool q_is_origin);

// How often the fallback levels ran (this thread, since the last reset).
struct SegmentStats {
  std::uint64_t tests = 0, level1 = 0, level2 = 0, level3 = 0, unknown = 0;
};
SegmentStats segment_stats();
void reset_segment_stats();

}  // namespace isect::oracle
