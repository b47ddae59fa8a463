// Scene-building helpers shared by the TOML loader, the NFF reader and the built-in scenes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "isect/render.hpp"

namespace isect::render::detail {

// ---- the one set of rules for every number a scene gives, in TOML, NFF and OBJ alike ----------
// Coordinates, lengths and colours are finite with |x| <= kMaxSceneValue, so that sums and
// squares of a few of them stay finite in float32 (a float render converts the scene); positive
// lengths are at least kMinSceneLength (nonzero in float32). docs/scene-format.md lists the rules.
constexpr double kMaxSceneValue = 1e18;
constexpr double kMinSceneLength = 1e-30;
enum class Rule {
  coordinate,    // finite, |x| <= kMaxSceneValue
  colour,        // finite, 0 <= x <= kMaxSceneValue
  non_negative,  // finite, 0 <= x <= kMaxSceneValue (weights, exponents, aperture, hither)
  length,        // finite, kMinSceneLength <= x <= kMaxSceneValue (radii, sizes, ior)
  angle,         // finite, 0 < x < 180 (degrees: fov, NFF angle)
  unit,          // finite, 0 <= x <= 1 (roughness)
};
// Where a value was read: the file, its line and the key ("objects[2].radius", NFF "s").
struct Where {
  std::string file;
  std::size_t line = 0;
  std::string key;
};
// Throws SceneError(file, line, key, reason) unless v keeps the rule; returns v.
double check(const Where& w, double v, Rule rule);
dvec3 check(const Where& w, const dvec3& v, Rule rule);
dvec3 check_direction(const Where& w, const dvec3& v);  // coordinates, not zero
// An integer read as int64 (TOML) or text: in [lo, hi] or SceneError.
std::int64_t check_int(const Where& w, std::int64_t v, std::int64_t lo, std::int64_t hi);
// A scene's own resolution: each side 1..kMaxImageSide, w*h <= kMaxImagePixels.
void check_resolution(const Where& w, std::int64_t width, std::int64_t height);
// The camera's geometry, tested as CameraModel tests it: 'at' apart from 'from' (key_at), 'up'
// not parallel to the view direction (key_up).
void check_camera(const Camera& c, const Where& at, const Where& up);
// A height field's grid: cells positive, the extent and every height within the coordinate rule.
void check_heightfield(const Where& w, const HeightFieldData& hf);

// One line of an NFF or OBJ file split at blanks, each token parsed strictly (isect/numbers.hpp).
struct Tokens {
  std::vector<std::string_view> t;
  explicit Tokens(std::string_view line);
  std::size_t size() const { return t.size(); }
};
double real_token(const Where& w, std::string_view token, Rule rule);
std::int64_t int_token(const Where& w, std::string_view token, std::int64_t lo, std::int64_t hi);

// Diamond-square fractal terrain (Fournier, Fussell & Carpenter 1982) on a (2^k+1)^2 grid of
// heights, deterministic in `seed`; roughness in (0,1) scales the displacement per level.
HeightFieldData fractal_heightfield(int k, double x0, double y0, double size, double height,
                                    double roughness, std::uint64_t seed);
// Heights from the first channel of an image (OpenImageIO), scaled by `height`; the grid has one
// cell less than the image in each direction. Throws SceneError naming `file`.
HeightFieldData image_heightfield(const std::string& path, double x0, double y0, double sx, double sy,
                                  double height, const std::string& scene_file, std::size_t line);
// Triangles of an OBJ file (tinyobjloader, triangulated). With `normals`, the file's vertex
// normals (vn) one per triangle vertex when every face vertex has one, else left empty (flat).
// Every v/vn/f line is checked first with the scene rules (obj file:line); material libraries are
// not read. Throws SceneError.
std::vector<dvec3> load_obj(const std::string& path, const std::string& scene_file, std::size_t line,
                            std::vector<dvec3>* normals = nullptr);
// The same from the text of an OBJ file named `name` in messages (the fuzz target's entry).
std::vector<dvec3> load_obj_text(const std::string& text, const std::string& name, std::vector<dvec3>* normals);

inline int add_material(Scene& s, Material m) {
  s.materials.push_back(std::move(m));
  return int(s.materials.size() - 1);
}

}  // namespace isect::render::detail
