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

void tessellate_heightfields(Scene& sc) {
  for (Object& o : sc.objects) {
    if (o.kind != ShapeKind::heightfield) continue;
    const HeightFieldData& h = o.hf;
    std::vector<dvec3> tris;
    tris.reserve(std::size_t(h.nx) * std::size_t(h.ny) * 6);
    const std::size_t w = std::size_t(h.nx) + 1;
    auto v = [&](int i, int j) {
      return dvec3(h.x0 + i * h.sx, h.y0 + j * h.sy, h.h[std::size_t(j) * w + std::size_t(i)]);
    };
    for (int j = 0; j < h.ny; ++j)
      for (int i = 0; i < h.nx; ++i) {
        const dvec3 p00 = v(i, j), p10 = v(i + 1, j), p01 = v(i, j + 1), p11 = v(i + 1, j + 1);
        for (const dvec3& p : {p00, p10, p11, p00, p11, p01}) tris.push_back(p);
      }
    o.kind = ShapeKind::mesh;
    o.triangles = std::move(tris);
    o.normals.clear();
    o.hf = {};
  }
}

}  // namespace isect::render
