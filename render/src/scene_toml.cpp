// The TOML scene format (docs/scene-format.md) through toml++. Every table is checked against the
// keys it may hold: an unknown key is an error naming file, line and key, never ignored.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "isect/files.hpp"
#include "isect/numbers.hpp"

#include <glm/geometric.hpp>

#include "isect/render.hpp"
#include "scene_util.hpp"

namespace isect::render {
namespace {

struct Ctx {
  std::string file;
  std::filesystem::path dir;
};

std::size_t line_of(const toml::node& n) { return n.source().begin.line; }

[[noreturn]] void fail(const Ctx& c, const toml::node& n, const std::string& field, const std::string& msg) {
  throw SceneError(c.file, line_of(n), field, msg);
}

void check_keys(const Ctx& c, const toml::table& t, const std::string& where,
                std::initializer_list<const char*> allowed) {
  for (auto&& [k, v] : t) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || k.str() == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(c, v, where + std::string(k.str()), "unknown key (allowed: " + list + ")");
    }
  }
}

using detail::Rule;
using detail::Where;

Where where(const Ctx& c, const toml::node& n, const std::string& field) { return Where{c.file, line_of(n), field}; }

// Every number is checked with its rule (scene_util.hpp) at the line of its own key.
double num(const Ctx& c, const toml::table& t, const std::string& where_, const char* key, double def, Rule rule,
           bool required = false) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(c, t, where_ + key, "missing");
    return def;
  }
  if (auto v = n->value<double>()) return detail::check(where(c, *n, where_ + key), *v, rule);
  fail(c, *n, where_ + key, "must be a number");
}

// An integer key in [lo, hi], range-checked in 64 bits before it is narrowed.
std::int64_t integer(const Ctx& c, const toml::table& t, const std::string& where_, const char* key, std::int64_t def,
                     std::int64_t lo, std::int64_t hi) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  if (const auto* v = n->as_integer()) return detail::check_int(where(c, *n, where_ + key), v->get(), lo, hi);
  fail(c, *n, where_ + key, "must be an integer");
}

std::string str(const Ctx& c, const toml::table& t, const std::string& where_, const char* key,
                const std::string& def, bool required = false) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(c, t, where_ + key, "missing");
    return def;
  }
  if (auto v = n->value<std::string>()) return *v;
  fail(c, *n, where_ + key, "must be a string");
}

dvec3 vec_of(const Ctx& c, const toml::node& n, const std::string& field, Rule rule) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(c, n, field, "must be an array of 3 numbers");
  dvec3 r;
  for (int i = 0; i < 3; ++i) {
    auto v = (*a)[i].value<double>();
    if (!v) fail(c, n, field, "must be an array of 3 numbers");
    r[i] = *v;
  }
  return detail::check(where(c, n, field), r, rule);
}

dvec3 vec(const Ctx& c, const toml::table& t, const std::string& where_, const char* key, dvec3 def, Rule rule,
          bool required = false) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(c, t, where_ + key, "missing");
    return def;
  }
  return vec_of(c, *n, where_ + key, rule);
}

dvec3 direction(const Ctx& c, const toml::table& t, const std::string& where_, const char* key, dvec3 def) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  return detail::check_direction(where(c, *n, where_ + key), vec_of(c, *n, where_ + key, Rule::coordinate));
}

std::pair<double, double> pair2(const Ctx& c, const toml::table& t, const std::string& where_, const char* key,
                                std::pair<double, double> def, Rule rule) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].value<double>() || !(*a)[1].value<double>())
    fail(c, *n, where_ + key, "must be an array of 2 numbers");
  const Where w = where(c, *n, where_ + key);
  return {detail::check(w, *(*a)[0].value<double>(), rule), detail::check(w, *(*a)[1].value<double>(), rule)};
}

const toml::table& table_of(const Ctx& c, const toml::node& n, const std::string& field) {
  if (const toml::table* t = n.as_table()) return *t;
  fail(c, n, field, "must be a table");
}

// The line of a key when it is there, else of its table.
const toml::node& at_key(const toml::table& t, const char* key) {
  const toml::node* n = t.get(key);
  return n ? *n : static_cast<const toml::node&>(t);
}

Material parse_material(const Ctx& c, const std::string& name, const toml::table& t) {
  const std::string w = "materials." + name + ".";
  Material m;
  m.name = name;
  const std::string type = str(c, t, w, "type", "", true);
  if (type == "diffuse") {
    check_keys(c, t, w, {"type", "color"});
    m.kind = MaterialKind::diffuse;
  } else if (type == "phong") {
    check_keys(c, t, w, {"type", "color", "kd", "ks", "exponent", "tint"});
    m.kind = MaterialKind::phong;
    m.kd = num(c, t, w, "kd", 0.5, Rule::non_negative);
    m.ks = num(c, t, w, "ks", 0.5, Rule::non_negative);
    m.exponent = num(c, t, w, "exponent", 0, Rule::non_negative, true);
  } else if (type == "mirror") {
    check_keys(c, t, w, {"type", "tint"});
    m.kind = MaterialKind::mirror;
    m.kd = 0;
  } else if (type == "dielectric") {
    check_keys(c, t, w, {"type", "ior", "tint"});
    m.kind = MaterialKind::dielectric;
    m.kd = 0;
    m.ior = num(c, t, w, "ior", 1.5, Rule::length);
  } else {
    fail(c, *t.get("type"), w + "type", "unknown material type '" + type +
                                            "' (diffuse, phong, mirror, dielectric)");
  }
  m.color = vec(c, t, w, "color", m.color, Rule::colour);
  m.tint = vec(c, t, w, "tint", m.tint, Rule::colour);
  return m;
}

Light parse_light(const Ctx& c, const toml::table& t, std::size_t i) {
  const std::string w = "lights[" + std::to_string(i) + "].";
  Light l;
  const std::string type = str(c, t, w, "type", "", true);
  l.color = vec(c, t, w, "color", dvec3(1.0), Rule::colour);
  if (type == "point") {
    check_keys(c, t, w, {"type", "color", "position", "falloff"});
    l.kind = LightKind::point;
    l.position = vec(c, t, w, "position", {}, Rule::coordinate, true);
    const std::string f = str(c, t, w, "falloff", "inverse_square");
    if (f != "inverse_square" && f != "none")
      fail(c, *t.get("falloff"), w + "falloff", "unknown fall-off '" + f + "' (inverse_square, none)");
    l.inverse_square = f == "inverse_square";
  } else if (type == "rect") {
    check_keys(c, t, w, {"type", "color", "corner", "edge1", "edge2"});
    l.kind = LightKind::rect;
    l.position = vec(c, t, w, "corner", {}, Rule::coordinate, true);
    l.edge1 = vec(c, t, w, "edge1", {}, Rule::coordinate, true);
    l.edge2 = vec(c, t, w, "edge2", {}, Rule::coordinate, true);
    if (!(glm::length(glm::cross(l.edge1, l.edge2)) > 0))
      fail(c, at_key(t, "edge2"), w + "edge2", "the edges must span a parallelogram (not zero or parallel)");
  } else if (type == "disc") {
    check_keys(c, t, w, {"type", "color", "center", "normal", "radius"});
    l.kind = LightKind::disc;
    l.position = vec(c, t, w, "center", {}, Rule::coordinate, true);
    l.normal = direction(c, t, w, "normal", {0, 0, -1});
    l.radius = num(c, t, w, "radius", 0, Rule::length, true);
  } else if (type == "sphere") {
    check_keys(c, t, w, {"type", "color", "center", "radius"});
    l.kind = LightKind::sphere;
    l.position = vec(c, t, w, "center", {}, Rule::coordinate, true);
    l.radius = num(c, t, w, "radius", 0, Rule::length, true);
  } else {
    fail(c, *t.get("type"), w + "type", "unknown light type '" + type + "' (point, rect, disc, sphere)");
  }
  return l;
}

// A point of an object as it is placed and moved: inside the coordinate rule over the shutter.
void check_placed(const Ctx& c, const toml::node& n, const std::string& field, const dvec3& p, const dvec3& velocity,
                  const Scene& s) {
  const Where w = where(c, n, field);
  detail::check(w, p, Rule::coordinate);
  detail::check(w, p + velocity * s.shutter_open, Rule::coordinate);
  detail::check(w, p + velocity * s.shutter_close, Rule::coordinate);
}

Object parse_object(const Ctx& c, const toml::table& t, std::size_t i, const std::map<std::string, int>& mats,
                    const Scene& scene) {
  const std::string w = "objects[" + std::to_string(i) + "].";
  Object o;
  const std::string type = str(c, t, w, "type", "", true);
  o.name = str(c, t, w, "name", type + "#" + std::to_string(i));
  const std::string mat = str(c, t, w, "material", "", true);
  auto it = mats.find(mat);
  if (it == mats.end()) fail(c, *t.get("material"), w + "material", "no material named '" + mat + "'");
  o.material = it->second;
  o.velocity = vec(c, t, w, "velocity", dvec3(0.0), Rule::coordinate);
  // Every point the object has, moved to the shutter's ends, in range (the key of the velocity
  // when it is the motion that leaves the range).
  auto placed = [&](const char* key, const dvec3& p) {
    check_placed(c, t.get("velocity") ? *t.get("velocity") : at_key(t, key),
                 t.get("velocity") ? w + "velocity" : w + key, p, o.velocity, scene);
  };
  if (type == "sphere") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "center", "radius"});
    o.kind = ShapeKind::sphere;
    o.center = vec(c, t, w, "center", {}, Rule::coordinate, true);
    o.radius = num(c, t, w, "radius", 0, Rule::length, true);
    placed("center", o.center + dvec3(o.radius));
    placed("center", o.center - dvec3(o.radius));
  } else if (type == "cone") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "base", "base_radius", "apex", "apex_radius"});
    o.kind = ShapeKind::cone;
    o.center = vec(c, t, w, "base", {}, Rule::coordinate, true);
    o.radius = num(c, t, w, "base_radius", 0, Rule::non_negative, true);
    o.apex = vec(c, t, w, "apex", {}, Rule::coordinate, true);
    o.apex_radius = num(c, t, w, "apex_radius", 0, Rule::non_negative, true);
    if (std::max(o.radius, o.apex_radius) < detail::kMinSceneLength)
      fail(c, at_key(t, "base_radius"), w + "base_radius", "radii must be >= 0 and not both 0 (the larger >= 1e-30)");
    if (dvec3(glm::vec3(o.center)) == dvec3(glm::vec3(o.apex)))
      fail(c, at_key(t, "apex"), w + "apex", "must differ from base (in float32)");
    placed("base", o.center);
    placed("apex", o.apex);
  } else if (type == "box") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "min", "max"});
    o.kind = ShapeKind::box;
    o.lo = vec(c, t, w, "min", {}, Rule::coordinate, true);
    o.hi = vec(c, t, w, "max", {}, Rule::coordinate, true);
    if (!(o.lo.x <= o.hi.x && o.lo.y <= o.hi.y && o.lo.z <= o.hi.z))
      fail(c, at_key(t, "max"), w + "max", "must be >= min");
    placed("min", o.lo);
    placed("max", o.hi);
  } else if (type == "patch") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "p00", "p10", "p01", "p11"});
    o.kind = ShapeKind::patch;
    o.patch = {vec(c, t, w, "p00", {}, Rule::coordinate, true), vec(c, t, w, "p10", {}, Rule::coordinate, true),
               vec(c, t, w, "p01", {}, Rule::coordinate, true), vec(c, t, w, "p11", {}, Rule::coordinate, true)};
    const char* keys[4] = {"p00", "p10", "p01", "p11"};
    for (int k = 0; k < 4; ++k) placed(keys[k], o.patch[std::size_t(k)]);
  } else if (type == "mesh") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "vertices", "normals", "triangles", "file", "scale",
                         "translate"});
    o.kind = ShapeKind::mesh;
    const double scale = num(c, t, w, "scale", 1.0, Rule::coordinate);
    const dvec3 tr = vec(c, t, w, "translate", dvec3(0.0), Rule::coordinate);
    if (t.get("file")) {
      if (t.get("vertices") || t.get("triangles") || t.get("normals"))
        fail(c, t, w + "file", "give either 'file' or 'vertices'+'triangles' (+'normals')");
      std::filesystem::path p = str(c, t, w, "file", "");
      if (p.is_relative()) p = c.dir / p;
      o.triangles = detail::load_obj(p.string(), c.file, line_of(*t.get("file")), &o.normals);
    } else {
      const toml::node* vn = t.get("vertices");
      const toml::node* tn = t.get("triangles");
      if (!vn) fail(c, t, w + "vertices", "missing (or give 'file')");
      if (!tn) fail(c, t, w + "triangles", "missing");
      const toml::array* va = vn->as_array();
      const toml::array* ta = tn->as_array();
      if (!va) fail(c, *vn, w + "vertices", "must be an array of [x, y, z]");
      if (!ta) fail(c, *tn, w + "triangles", "must be an array of [i, j, k]");
      std::vector<dvec3> verts, vnorms;
      for (std::size_t k = 0; k < va->size(); ++k)
        verts.push_back(vec_of(c, (*va)[k], w + "vertices[" + std::to_string(k) + "]", Rule::coordinate));
      if (const toml::node* nn = t.get("normals")) {  // one per vertex: smooth shading
        const toml::array* na = nn->as_array();
        if (!na || na->size() != va->size()) fail(c, *nn, w + "normals", "must be an array of [nx, ny, nz], one per vertex");
        for (std::size_t k = 0; k < na->size(); ++k) {
          const std::string f = w + "normals[" + std::to_string(k) + "]";
          vnorms.push_back(glm::normalize(detail::check_direction(where(c, (*na)[k], f), vec_of(c, (*na)[k], f, Rule::coordinate))));
        }
      }
      for (std::size_t k = 0; k < ta->size(); ++k) {
        const std::string f = w + "triangles[" + std::to_string(k) + "]";
        const toml::array* tri = (*ta)[k].as_array();
        if (!tri || tri->size() != 3) fail(c, (*ta)[k], f, "must be [i, j, k]");
        for (int q = 0; q < 3; ++q) {
          const auto* ix = (*tri)[q].as_integer();
          if (!ix || ix->get() < 0 || std::uint64_t(ix->get()) >= verts.size())
            fail(c, (*ta)[k], f, "vertex index out of range (0.." + std::to_string(verts.size()) + ")");
          o.triangles.push_back(verts[std::size_t(ix->get())]);
          if (!vnorms.empty()) o.normals.push_back(vnorms[std::size_t(ix->get())]);
        }
      }
      if (o.triangles.empty()) fail(c, t, w + "triangles", "empty mesh");
    }
    for (dvec3& v : o.triangles) {
      v = v * scale + tr;
      placed(t.get("scale") ? "scale" : t.get("translate") ? "translate" : t.get("file") ? "file" : "vertices", v);
    }
    if (scale < 0)  // normals transform by the inverse transpose: a negative scale turns them round
      for (dvec3& n : o.normals) n = -n;
  } else if (type == "heightfield") {
    check_keys(c, t, w, {"type", "name", "material", "velocity", "origin", "cell", "size", "image", "height",
                         "procedural", "levels", "roughness", "seed"});
    o.kind = ShapeKind::heightfield;
    const auto org = pair2(c, t, w, "origin", {0, 0}, Rule::coordinate);
    const double height = num(c, t, w, "height", 1.0, Rule::coordinate);
    const char* grid_key = "size";
    if (t.get("image")) {
      if (t.get("procedural")) fail(c, t, w + "image", "give either 'image' or 'procedural'");
      const auto cell = pair2(c, t, w, "cell", {1, 1}, Rule::length);
      std::filesystem::path p = str(c, t, w, "image", "");
      if (p.is_relative()) p = c.dir / p;
      o.hf = detail::image_heightfield(p.string(), org.first, org.second, cell.first, cell.second, height, c.file,
                                       line_of(*t.get("image")));
      grid_key = t.get("cell") ? "cell" : "image";
    } else {
      const std::string proc = str(c, t, w, "procedural", "", true);
      if (proc != "fractal") fail(c, *t.get("procedural"), w + "procedural", "unknown generator '" + proc + "' (fractal)");
      const int levels = int(integer(c, t, w, "levels", 5, 1, 12));
      const double size = num(c, t, w, "size", 1.0, Rule::length);
      const double rough = num(c, t, w, "roughness", 0.5, Rule::unit);
      const auto seed = std::uint64_t(integer(c, t, w, "seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
      o.hf = detail::fractal_heightfield(levels, org.first, org.second, size, height, rough, seed);
    }
    detail::check_heightfield(where(c, at_key(t, grid_key), w + grid_key), o.hf);
    const HeightFieldData& hf = o.hf;
    placed(grid_key, dvec3(hf.x0, hf.y0, 0));
    placed(grid_key, dvec3(hf.x0 + hf.nx * hf.sx, hf.y0 + hf.ny * hf.sy, 0));
  } else {
    fail(c, *t.get("type"), w + "type", "unknown object type '" + type + "' (sphere, mesh, box, patch, heightfield, cone)");
  }
  return o;
}

}  // namespace

Scene parse_scene_toml(const std::string& text, const std::string& filename) {
  Ctx c{filename, std::filesystem::path(filename).parent_path()};
  toml::table root;
  try {
    root = toml::parse(text, filename);
  } catch (const toml::parse_error& e) {
    throw SceneError(filename, e.source().begin.line, "", std::string(e.description()));
  }
  check_keys(c, root, "", {"scene", "camera", "materials", "lights", "objects"});
  Scene s;
  s.name = std::filesystem::path(filename).stem().string();
  if (const toml::node* n = root.get("scene")) {
    const toml::table& t = table_of(c, *n, "scene");
    check_keys(c, t, "scene.", {"name", "background", "ambient", "max_depth", "resolution", "shutter"});
    s.name = str(c, t, "scene.", "name", s.name);
    s.background = vec(c, t, "scene.", "background", s.background, Rule::colour);
    s.ambient = vec(c, t, "scene.", "ambient", s.ambient, Rule::colour);
    s.max_depth = int(integer(c, t, "scene.", "max_depth", s.max_depth, 1, io::kMaxDepth));
    if (const toml::node* rn = t.get("resolution")) {
      const toml::array* ra = rn->as_array();
      if (!ra || ra->size() != 2 || !(*ra)[0].as_integer() || !(*ra)[1].as_integer())
        fail(c, *rn, "scene.resolution", "must be an array of 2 integers");
      const std::int64_t rw = (*ra)[0].as_integer()->get(), rh = (*ra)[1].as_integer()->get();
      detail::check_resolution(where(c, *rn, "scene.resolution"), rw, rh);
      s.width = int(rw);
      s.height = int(rh);
    }
    const auto sh = pair2(c, t, "scene.", "shutter", {0, 0}, Rule::coordinate);
    s.shutter_open = sh.first; s.shutter_close = sh.second;
    if (s.shutter_close < s.shutter_open) fail(c, *t.get("shutter"), "scene.shutter", "close must be >= open");
  }
  if (const toml::node* n = root.get("camera")) {
    const toml::table& t = table_of(c, *n, "camera");
    check_keys(c, t, "camera.", {"type", "from", "at", "up", "fov", "aperture", "focus_distance"});
    Camera& cam = s.camera;
    const std::string type = str(c, t, "camera.", "type", "pinhole");
    if (type == "thin_lens") cam.thin_lens = true;
    else if (type != "pinhole") fail(c, *t.get("type"), "camera.type", "unknown camera '" + type + "' (pinhole, thin_lens)");
    cam.from = vec(c, t, "camera.", "from", cam.from, Rule::coordinate);
    cam.at = vec(c, t, "camera.", "at", cam.at, Rule::coordinate);
    cam.up = direction(c, t, "camera.", "up", cam.up);
    cam.fov_deg = num(c, t, "camera.", "fov", cam.fov_deg, Rule::angle);
    if (!cam.thin_lens && (t.get("aperture") || t.get("focus_distance")))
      fail(c, at_key(t, t.get("aperture") ? "aperture" : "focus_distance"),
           t.get("aperture") ? "camera.aperture" : "camera.focus_distance",
           "only a thin_lens camera has an aperture / focus_distance");
    cam.aperture = num(c, t, "camera.", "aperture", 0, Rule::non_negative, cam.thin_lens);
    cam.focus_distance = num(c, t, "camera.", "focus_distance", 0, Rule::non_negative);
    detail::check_camera(cam, where(c, at_key(t, "at"), "camera.at"), where(c, at_key(t, "up"), "camera.up"));
  }
  std::map<std::string, int> mats;
  if (const toml::node* n = root.get("materials")) {
    const toml::table& t = table_of(c, *n, "materials");
    for (auto&& [k, v] : t) {
      const std::string name(k.str());
      s.materials.push_back(parse_material(c, name, table_of(c, v, "materials." + name)));
      mats[name] = int(s.materials.size() - 1);
    }
  }
  if (const toml::node* n = root.get("lights")) {
    const toml::array* a = n->as_array();
    if (!a) fail(c, *n, "lights", "must be an array of tables ([[lights]])");
    for (std::size_t i = 0; i < a->size(); ++i)
      s.lights.push_back(parse_light(c, table_of(c, (*a)[i], "lights[" + std::to_string(i) + "]"), i));
  }
  if (const toml::node* n = root.get("objects")) {
    const toml::array* a = n->as_array();
    if (!a) fail(c, *n, "objects", "must be an array of tables ([[objects]])");
    for (std::size_t i = 0; i < a->size(); ++i)
      s.objects.push_back(parse_object(c, table_of(c, (*a)[i], "objects[" + std::to_string(i) + "]"), i, mats, s));
  }
  if (s.objects.empty()) throw SceneError(filename, 0, "objects", "the scene has no objects");
  return s;
}

Scene load_scene(const std::string& spec) {
  if (spec.rfind("builtin:", 0) == 0) {
    std::string name = spec.substr(8);
    int size = -1;
    if (auto colon = name.find(':'); colon != std::string::npos) {
      try {
        size = int(io::parse_integer(name.substr(colon + 1), 0, 1000));
      } catch (const std::invalid_argument& e) {
        throw SceneError(spec, 0, "size", std::string("bad size factor: ") + e.what());
      }
      name = name.substr(0, colon);
    }
    return builtin_scene(name, size);
  }
  const std::string ext = std::filesystem::path(spec).extension().string();
  if (ext != ".nff" && ext != ".toml")
    throw SceneError(spec, 0, "", "unknown scene format '" + ext + "' (.toml, .nff, builtin:NAME)");
  std::string text;
  try {
    text = io::read_text_file(spec, io::kMaxSceneFileBytes);
  } catch (const io::FileError& e) {
    throw SceneError(spec, 0, "", std::string("cannot read the scene file: ") + e.what());
  }
  if (ext == ".nff") return parse_nff(text, spec);
  return parse_scene_toml(text, spec);
}

}  // namespace isect::render
