// Whether the run's precision resolves the scene: the extent of its coordinates (geometry and
// camera), the precision's ULP there, and each object's smallest non-zero size (a sphere's
// diameter, a box's or a mesh's thinnest side, a height field's cell, a cone's radius or height)
// against 2^10 ULPs: below that, the offsets and the routines' errors are of the order of the
// feature, and a clean map would mean nothing (the warning says so on stderr and in the JSON).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <glm/common.hpp>

#include "frame.hpp"
#include "isect/fp.hpp"

namespace isect::render::detail {

constexpr double kResolvableUlps = 1024;

template <class T> PrecisionCheck precision_check(const Frame<T>& fr) {
  PrecisionCheck pc;
  const Scene& sc = fr.sc;
  double extent = std::max({std::fabs(sc.camera.from.x), std::fabs(sc.camera.from.y), std::fabs(sc.camera.from.z)});
  double feature = std::numeric_limits<double>::infinity();
  std::string what;
  auto grow = [&](const dvec3& p) { extent = std::max({extent, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}); };
  auto feat = [&](double f, const Object& o) {
    if (f > 0 && f < feature) { feature = f; what = o.name.empty() ? "an object" : "'" + o.name + "'"; }
  };
  auto box_feature = [&](const dvec3& lo, const dvec3& hi, const Object& o) {
    const dvec3 e = hi - lo;
    double m = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
      if (e[a] > 0) m = std::min(m, e[a]);
    feat(m, o);
  };
  for (const Object& o : sc.objects) {
    switch (o.kind) {
      case ShapeKind::sphere:
        grow(o.center - dvec3(o.radius)); grow(o.center + dvec3(o.radius));
        feat(2 * o.radius, o);
        break;
      case ShapeKind::box:
        grow(o.lo); grow(o.hi);
        box_feature(o.lo, o.hi, o);
        break;
      case ShapeKind::mesh: case ShapeKind::patch: {
        dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        auto add = [&](const dvec3& p) { grow(p); lo = glm::min(lo, p); hi = glm::max(hi, p); };
        if (o.kind == ShapeKind::mesh) for (const dvec3& p : o.triangles) add(p);
        else for (const dvec3& p : o.patch) add(p);
        if (lo.x <= hi.x) box_feature(lo, hi, o);
        break;
      }
      case ShapeKind::heightfield: {
        const HeightFieldData& h = o.hf;
        double zl = std::numeric_limits<double>::infinity(), zh = -zl;
        for (double z : h.h) { zl = std::min(zl, z); zh = std::max(zh, z); }
        grow({h.x0, h.y0, zl});
        grow({h.x0 + h.nx * h.sx, h.y0 + h.ny * h.sy, zh});
        feat(std::min(h.sx, h.sy), o);
        break;
      }
      case ShapeKind::cone:
        grow(o.center - dvec3(o.radius)); grow(o.center + dvec3(o.radius));
        grow(o.apex - dvec3(o.apex_radius)); grow(o.apex + dvec3(o.apex_radius));
        feat(std::min(glm::length(o.apex - o.center), 2 * std::max(o.radius, o.apex_radius)), o);
        break;
    }
  }
  const T e = T(extent);
  pc.extent = extent;
  pc.ulp = std::isfinite(double(e)) ? double(next_up(std::fabs(e)) - std::fabs(e)) : 0;
  pc.smallest_feature = std::isfinite(feature) ? feature : 0;
  pc.smallest_what = what;
  pc.resolvable = kResolvableUlps * pc.ulp;
  pc.resolved = !(pc.smallest_feature > 0 && pc.smallest_feature < pc.resolvable);
  if (!pc.resolved) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "beyond what %s resolves: the scene reaches %.3g from the origin, where one ULP is %.3g; "
                  "features below %.3g (2^10 ULPs) are not separated, and the smallest here is %.3g (%s)",
                  sizeof(T) == 4 ? "f32" : "f64", pc.extent, pc.ulp, pc.resolvable, pc.smallest_feature, what.c_str());
    pc.warning = buf;
  }
  return pc;
}

}  // namespace isect::render::detail
