// What every part of a run reads: the scene, the options, the effect plan, the image, the camera,
// and the scene in the run's precision with its BVH and methods. Built once (scene_convert.hpp),
// read-only while tracing, so any number of threads share it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "isect/render.hpp"
#include "options.hpp"

namespace isect::render::detail {

template <class T> struct Frame {
  Frame(const Scene& s, const RenderOptions& o)
      : sc(s), opt(o), plan(plan_effects(s, o)), W(image_width(s, o)), H(image_height(s, o)), cam(s.camera, W, H),
        max_depth(o.max_depth > 0 ? o.max_depth : s.max_depth) {}
  const Scene& sc;
  const RenderOptions& opt;
  EffectPlan plan;
  int W = 0, H = 0;
  CameraModel cam;
  int max_depth = 5;
  Geometry<T> g;
  std::vector<std::int64_t> tri_normal;  // per triangle: first of its 3 vertex normals, -1 = flat
  std::vector<dvec3> vertex_normals;
  std::map<std::string, std::string> method_name;  // "triangle" -> "watertight", ...
  std::string methods;                             // "triangle=watertight ... precision=f32"
  RayRecorder recorder;                            // the rays traced, when opt.ray_log asks (f32)
};

inline dvec3 D(const vec3<float>& v) { return dvec3(double(v.x), double(v.y), double(v.z)); }
inline dvec3 D(const vec3<double>& v) { return v; }
template <class T> vec3<T> TV(const dvec3& v) { return vec3<T>(T(v.x), T(v.y), T(v.z)); }

}  // namespace isect::render::detail
