// Scaling and moving a whole scene (--scene-scale, --scene-offset): the same picture at another
// size or distance from the origin, for the epsilon lab's scale sweeps.
#include <cmath>
#include <stdexcept>

#include "isect/render.hpp"

namespace isect::render {

void transform_scene(Scene& sc, double s, const dvec3& t) {
  if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("scene scale must be finite and > 0");
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
    throw std::invalid_argument("scene offset must be finite");
  if (s == 1 && t == dvec3(0.0)) return;
  auto P = [&](const dvec3& p) { return s * p + t; };
  for (Object& o : sc.objects) {
    o.velocity *= s;
    o.center = P(o.center);
    o.radius *= s;
    o.apex = P(o.apex);
    o.apex_radius *= s;
    o.lo = P(o.lo);
    o.hi = P(o.hi);
    for (dvec3& p : o.patch) p = P(p);
    for (dvec3& p : o.triangles) p = P(p);
    HeightFieldData& h = o.hf;
    if (h.nx > 0) {
      h.x0 = s * h.x0 + t.x;
      h.y0 = s * h.y0 + t.y;
      h.sx *= s;
      h.sy *= s;
      for (double& z : h.h) z = s * z + t.z;
    }
  }
  for (Light& l : sc.lights) {
    l.position = P(l.position);
    l.edge1 *= s;
    l.edge2 *= s;
    l.radius *= s;
    // Inverse-square point lights keep their brightness at the scaled distances.
    if (l.kind == LightKind::point && l.inverse_square) l.color *= s * s;
  }
  Camera& c = sc.camera;
  c.from = P(c.from);
  c.at = P(c.at);
  c.aperture *= s;
  c.focus_distance *= s;
}

}  // namespace isect::render
