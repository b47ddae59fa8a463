// Small scenes shared by the render tests (kept tiny: the suite must stay fast on 2 cores).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "isect/render.hpp"

namespace isect::render::test {

inline Object quad(dvec3 a, dvec3 b, dvec3 c, dvec3 d, int mat) {
  Object o;
  o.kind = ShapeKind::mesh;
  o.material = mat;
  o.triangles = {a, b, c, a, c, d};
  return o;
}

inline Object ball(dvec3 c, double r, int mat) {
  Object o;
  o.kind = ShapeKind::sphere;
  o.center = c;
  o.radius = r;
  o.material = mat;
  return o;
}

// A quad filling the whole view of a pinhole camera at distance 5 (every eye ray hits it), lit
// by a point light in front: every primary hit sends exactly one shadow ray per point light.
inline Scene wall(MaterialKind kind = MaterialKind::diffuse) {
  Scene s;
  s.name = "wall";
  s.camera.from = {0, 0, 5};
  s.camera.at = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 40;
  Material m;
  m.kind = kind;
  m.color = dvec3(0.8);
  if (kind == MaterialKind::phong) { m.kd = 0.5; m.ks = 0.5; m.exponent = 20; }
  s.materials.push_back(m);
  s.objects.push_back(quad({-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}, 0));
  Light l;
  l.position = {1, 2, 6};
  s.lights.push_back(l);
  s.background = {0.1, 0.2, 0.3};
  return s;
}

// A white quad covering the view left of image column edge_px (of W) in the plane z = 0 at
// distance 5, lit from the front. edge_px = W / 2 puts the edge at x = 0 exactly, on a pixel
// boundary (even W: no pixel centre on it).
inline Scene half_plane(double edge_px, int W) {
  Scene s;
  s.camera.from = {0, 0, 5};
  s.camera.at = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 40;
  Material m;
  m.color = dvec3(1.0);
  s.materials.push_back(m);
  const double xe = (2 * edge_px / W - 1) * std::tan(20 * 3.14159265358979323846 / 180) * 5;
  s.objects.push_back(quad({-50, -50, 0}, {xe, -50, 0}, {xe, 50, 0}, {-50, 50, 0}, 0));
  Light l;
  l.position = {0, 0, 10};
  s.lights.push_back(l);
  return s;
}

// The secondary rays a run traced (the artifact check judges each of them exactly once).
inline std::uint64_t traced_secondary(const RenderStats& s) { return s.shadow + s.reflection + s.refraction + s.glossy; }
// Count of one class among the judged rays (kRayClassNames order: ok, self_hit, acne, leak,
// false_occlusion, wrong_hit, undecided).
inline std::uint64_t count(const RenderStats& s, const char* cls) {
  for (int k = 0; k < kRayClassCount; ++k)
    if (std::string(kRayClassNames[k]) == cls) return s.check.all.n[std::size_t(k)];
  return ~std::uint64_t(0);
}

inline RenderOptions tiny(int w = 8, int h = 8) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.threads = 2;
  return o;
}

}  // namespace isect::render::test
