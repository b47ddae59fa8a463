// CGAL as a peer (the one bench translation unit that includes CGAL):
// - cgal_epick_do_intersect: Exact_predicates_inexact_constructions_kernel, do_intersect of the
//   ray's segment o + [tmin, tmax] d (a Ray_3 when tmax is +inf or FLT_MAX, the case files'
//   "unbounded") with Triangle_3 / Iso_cuboid_3 / Sphere_3 (CGAL's Sphere_3 here is the ball).
//   The CGAL objects are built before the timed loop; only do_intersect is timed. Inputs CGAL's
//   preconditions reject (NaN/Inf, zero direction, an empty range, a collinear triangle) are left
//   out, so `cases` may be below the set's size.
// - cgal_epeck_intersection: the cgal_epeck engine (cgal_epeck_engine.hpp: the exact-constructions
//   kernel, do_intersect + intersection() and t from the point, rounded to float32), timed on a
//   prefix of the set (it takes microseconds per call).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <CGAL/version.h>

#include <cfloat>
#include <cmath>
#include <variant>

#include "cgal_epeck_engine.hpp"
#include "internal.hpp"
#include "isect/fp.hpp"

namespace isect::bench {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Query = std::variant<K::Ray_3, K::Segment_3>;

K::Point_3 pt(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }

// The ray's range as a CGAL object, or false when CGAL cannot take it.
bool make_query(const Ray<float>& r, Query& q) {
  if (!valid_ray(r) || !(r.tmin < r.tmax)) return false;
  const K::Vector_3 d(double(r.d.x), double(r.d.y), double(r.d.z));
  const K::Point_3 o = pt(r.o) + double(r.tmin) * d;
  if (r.tmax == INFINITY || r.tmax == FLT_MAX) {
    q = K::Ray_3(o, d);
  } else {
    const K::Point_3 e = pt(r.o) + double(r.tmax) * d;
    if (o == e) return false;
    q = K::Segment_3(o, e);
  }
  return true;
}

template <class Obj>
Timing time_do_intersect(const std::vector<Query>& q, const std::vector<Obj>& obj, int reps, double min_rep_ms) {
  return time_sweeps(
      [&] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
          h += std::visit([&](const auto& x) { return CGAL::do_intersect(x, obj[i]); }, q[i]);
        return h;
      },
      q.size(), reps, min_rep_ms);
}

template <class Set, class Engine>
PeerTiming epeck_row(const Set& s, int reps, double min_rep_ms, Engine engine) {
  const std::size_t m = std::min<std::size_t>(s.size(), 256);
  PeerTiming p{"cgal_epeck_intersection", "exact", m, {}};
  p.timing = time_sweeps(
      [&] {
        std::uint64_t h = 0;
        for (std::size_t i = 0; i < m; ++i) h += engine(s.rays[i], s.shapes[i]).t32 != 0.0f;
        return h;
      },
      m, std::min(reps, 5), min_rep_ms);
  return p;
}
}  // namespace

std::string cgal_version() { return CGAL_VERSION_STR; }

std::vector<PeerTiming> cgal_triangle_peers(const TriangleSet& s, int reps, double min_rep_ms, bool slow) {
  std::vector<Query> q;
  std::vector<K::Triangle_3> t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    Query x;
    const Triangle<float>& tr = s.shapes[i];
    if (!all_finite(tr.a) || !all_finite(tr.b) || !all_finite(tr.c) || !make_query(s.rays[i], x)) continue;
    const K::Point_3 a = pt(tr.a), b = pt(tr.b), c = pt(tr.c);
    if (CGAL::collinear(a, b, c)) continue;
    q.push_back(x);
    t.emplace_back(a, b, c);
  }
  std::vector<PeerTiming> out;
  if (!q.empty()) out.push_back({"cgal_epick_do_intersect", "exact", q.size(), time_do_intersect(q, t, reps, min_rep_ms)});
  if (slow)
    out.push_back(epeck_row(s, reps, min_rep_ms, [](auto& r, auto& tr) { return cgal_epeck_triangle(r, tr); }));
  return out;
}

std::vector<PeerTiming> cgal_box_peers(const BoxSet& s, int reps, double min_rep_ms, bool slow) {
  std::vector<Query> q;
  std::vector<K::Iso_cuboid_3> b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    Query x;
    const Box<float>& bx = s.shapes[i];
    if (!all_finite(bx.lo) || !all_finite(bx.hi) || !(bx.lo.x <= bx.hi.x && bx.lo.y <= bx.hi.y && bx.lo.z <= bx.hi.z) ||
        !make_query(s.rays[i], x))
      continue;
    q.push_back(x);
    b.emplace_back(pt(bx.lo), pt(bx.hi));
  }
  std::vector<PeerTiming> out;
  if (!q.empty()) out.push_back({"cgal_epick_do_intersect", "exact", q.size(), time_do_intersect(q, b, reps, min_rep_ms)});
  if (slow)
    out.push_back(epeck_row(s, reps, min_rep_ms, [](auto& r, auto& bx) { return cgal_epeck_box(r, bx); }));
  return out;
}

std::vector<PeerTiming> cgal_sphere_peers(const SphereSet& s, int reps, double min_rep_ms, bool) {
  std::vector<Query> q;
  std::vector<K::Sphere_3> b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    Query x;
    const Sphere<float>& sp = s.shapes[i];
    if (!all_finite(sp.c) || !std::isfinite(sp.r) || !(sp.r > 0) || !make_query(s.rays[i], x)) continue;
    q.push_back(x);
    b.emplace_back(pt(sp.c), double(sp.r) * double(sp.r));  // exact: a float squared fits a double
  }
  std::vector<PeerTiming> out;
  if (!q.empty()) out.push_back({"cgal_epick_do_intersect_ball", "exact", q.size(), time_do_intersect(q, b, reps, min_rep_ms)});
  return out;
}

}  // namespace isect::bench
