// fuzz/targets/scene_check.hpp — the parser targets' check of a scene they accepted.
#pragma once

#include "isect/render.hpp"
#include "parsers.hpp"

namespace isect::fuzz_target {

inline void require_vec(const render::dvec3& v, const char* what) {
  for (int i = 0; i < 3; ++i) require_scene_value(v[i], what);
}

inline void check_scene(const render::Scene& s) {
  require_vec(s.camera.from, "camera.from");
  require_vec(s.camera.at, "camera.at");
  require_vec(s.camera.up, "camera.up");
  if (!(s.camera.fov_deg > 0 && s.camera.fov_deg < 180)) violated("fov");
  if (s.width < 0 || s.height < 0 || double(s.width) * double(s.height) > double(1u << 26)) violated("resolution");
  for (const auto& l : s.lights) {
    require_vec(l.position, "light position");
    require_vec(l.color, "light colour");
  }
  for (const auto& m : s.materials) require_vec(m.color, "material colour");
  for (const auto& o : s.objects) {
    if (o.material < 0 || std::size_t(o.material) >= s.materials.size()) violated("material index");
    require_vec(o.center, "center");
    require_scene_value(o.radius, "radius");
    for (const auto& v : o.triangles) require_vec(v, "mesh vertex");
    if (!o.normals.empty() && o.normals.size() != o.triangles.size()) violated("normals per vertex");
    for (double h : o.hf.h) require_scene_value(h, "height");
  }
}

}  // namespace isect::fuzz_target
