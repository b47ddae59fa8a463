// bench/src/cgal_epeck_engine.cpp — the cgal_epeck peer (see cgal_epeck_engine.hpp).
#include "cgal_epeck_engine.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <gmpxx.h>

#include <cmath>
#include <type_traits>
#include <utility>

#include "../../oracle/src/cgal_engine.hpp"
#include "../../oracle/src/rounding.hpp"

namespace isect::bench {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using oracle::Class;
using oracle::detail::finite3;
using oracle::detail::round_to_f32;
using oracle::detail::valid_ray_input;
using oracle::detail::valid_triangle_input;  // the oracle's rule: the same inputs are invalid

Epeck::Point_3 epeck_point(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }
Epeck::Vector_3 epeck_vector(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }

// Epeck's exact number type depends on how CGAL was configured; reach its mpq_t either way.
template <class E> mpq_class to_mpq(const E& e) {
  if constexpr (std::is_same_v<E, mpq_class>) {
    return e;
  } else if constexpr (std::is_same_v<E, CGAL::Gmpq>) {
    return mpq_class(e.mpq());
  } else {
    return mpq_class(e.backend().data());  // boost::multiprecision gmp_rational
  }
}
// As a careful CGAL user would: the lazy number's interval first, the exact value only when the
// interval does not round to one float.
float round_ft_f32(const Epeck::FT& x) {
  const std::pair<double, double> iv = CGAL::to_interval(x);
  const float lo = float(iv.first), hi = float(iv.second);
  if (lo == hi) return lo + 0.0f;
  return round_to_f32(to_mpq(CGAL::exact(x)));
}

bool valid_box_input(const Ray<float>& r, const Box<float>& b) {
  return valid_ray_input(r) && finite3(b.lo) && finite3(b.hi);
}
bool inverted(const Box<float>& b) { return b.lo.x > b.hi.x || b.lo.y > b.hi.y || b.lo.z > b.hi.z; }

Epeck::Ray_3 epeck_ray(const Ray<float>& ray, const Epeck::Point_3& o, const Epeck::Vector_3& d) {
  if (ray.tmin == 0.0f) return Epeck::Ray_3(o, d);
  return Epeck::Ray_3(o + Epeck::FT(double(ray.tmin)) * d, d);
}
}  // namespace

EngineAnswer cgal_epeck_triangle(const Ray<float>& ray, const Triangle<float>& tri) {
  EngineAnswer ans;
  if (!valid_triangle_input(ray, tri)) {
    ans.cls = Class::invalid;
    return ans;
  }
  const Epeck::Point_3 a = epeck_point(tri.a), b = epeck_point(tri.b), c = epeck_point(tri.c);
  if (CGAL::collinear(a, b, c)) {
    ans.cls = Class::degenerate;
    return ans;
  }
  const Epeck::Point_3 o = epeck_point(ray.o);
  const Epeck::Vector_3 d = epeck_vector(ray.d);
  const Epeck::Ray_3 r = epeck_ray(ray, o, d);
  const Epeck::Triangle_3 t3(a, b, c);
  if (!CGAL::do_intersect(r, t3)) return ans;
  const auto res = CGAL::intersection(r, t3);
  if (!res) return ans;
  const Epeck::Point_3* p = boost::get<Epeck::Point_3>(&*res);
  if (!p) {
    ans.cls = Class::degenerate;  // a segment: the ray lies in the plane
    return ans;
  }
  const Epeck::FT t = ((*p - o) * d) / d.squared_length();
  const bool bounded = std::isfinite(ray.tmax);
  if (bounded && t > Epeck::FT(double(ray.tmax))) return ans;
  if (CGAL::coplanar(a, b, c, o) && CGAL::coplanar(a, b, c, o + d)) {
    ans.cls = Class::degenerate;  // in the plane, touching the triangle at one vertex
    return ans;
  }
  const bool on_edge = CGAL::collinear(a, b, *p) || CGAL::collinear(b, c, *p) || CGAL::collinear(c, a, *p);
  const bool at_end = t == Epeck::FT(double(ray.tmin)) || (bounded && t == Epeck::FT(double(ray.tmax)));
  ans.cls = (on_edge || at_end) ? Class::boundary : Class::interior;
  ans.t32 = round_ft_f32(t);
  return ans;
}

EngineAnswer cgal_epeck_box(const Ray<float>& ray, const Box<float>& box) {
  EngineAnswer ans;
  if (!valid_box_input(ray, box)) {
    ans.cls = Class::invalid;
    return ans;
  }
  if (inverted(box)) return ans;  // Iso_cuboid_3 would reorder the corners; the box is empty
  const Epeck::Point_3 o = epeck_point(ray.o);
  const Epeck::Vector_3 d = epeck_vector(ray.d);
  const Epeck::Ray_3 r = epeck_ray(ray, o, d);
  const Epeck::Iso_cuboid_3 cub(epeck_point(box.lo), epeck_point(box.hi));
  if (!CGAL::do_intersect(r, cub)) return ans;
  const auto res = CGAL::intersection(r, cub);
  if (!res) return ans;
  const Epeck::FT dd = d.squared_length();
  const bool bounded = std::isfinite(ray.tmax);
  const Epeck::FT tmax = bounded ? Epeck::FT(double(ray.tmax)) : Epeck::FT(0);
  if (const Epeck::Point_3* p = boost::get<Epeck::Point_3>(&*res)) {
    const Epeck::FT t = ((*p - o) * d) / dd;
    if (bounded && t > tmax) return ans;
    ans.cls = Class::boundary;
    ans.t32 = round_ft_f32(t);
    return ans;
  }
  const Epeck::Segment_3& s = boost::get<Epeck::Segment_3>(*res);
  Epeck::FT t0 = ((s.source() - o) * d) / dd, t1 = ((s.target() - o) * d) / dd;
  if (t1 < t0) std::swap(t0, t1);
  if (bounded && t0 > tmax) return ans;
  if (bounded && t1 > tmax) t1 = tmax;
  bool in_face_plane = false;
  for (int i = 0; i < 3; ++i)
    if (ray.d[i] == 0.0f && (ray.o[i] == box.lo[i] || ray.o[i] == box.hi[i])) in_face_plane = true;
  ans.cls = (t0 == t1 || in_face_plane) ? Class::boundary : Class::interior;
  ans.t32 = round_ft_f32(t0);
  return ans;
}

}  // namespace isect::bench
