// NFF (Neutral File Format, Eric Haines' SPD): v/from/at/up/angle/hither/resolution, b, l, f, s,
// p, pp, c. Polygons are fanned into triangles; `pp` patches keep their vertex normals (smooth
// shading, SPD rule 3); cones/cylinders are cone primitives (render/src/cone.hpp). NFF's angle
// convention and the SPD testing rules are flagged (camera.angle_at_pixel_centres, scene.spd).
// Every number goes through the scene rules (scene_util.hpp) with the line and the command; a line
// holds exactly the numbers its command takes (trailing text is an error, not ignored).
#include <algorithm>
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>

#include "isect/numbers.hpp"
#include "isect/render.hpp"
#include "scene_util.hpp"

namespace isect::render {
namespace {

using detail::Rule;
using detail::Tokens;
using detail::Where;

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    out.push_back(text.substr(pos, eol - pos));
    pos = eol + 1;
  }
  return out;
}

}  // namespace

Scene parse_nff(const std::string& text_in, const std::string& filename) {
  Scene s;
  s.name = filename;
  s.spd = true;
  s.max_depth = 5;
  s.camera.angle_at_pixel_centres = true;
  std::string_view text(text_in);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  const std::vector<std::string_view> lines = split_lines(text);
  std::size_t ln = 0;  // 1-based number of the line last read
  int material = -1;
  // Per material, flushed into mesh objects on material change: flat polygons, and smooth ones
  // (pp patches) with a vertex normal per triangle vertex.
  std::vector<dvec3> tris, stris, snormals;
  int tris_material = -1;
  auto flush = [&] {
    if (!tris.empty()) {
      Object o;
      o.kind = ShapeKind::mesh;
      o.material = tris_material;
      o.name = "polygons";
      o.triangles.swap(tris);
      s.objects.push_back(std::move(o));
    }
    if (!stris.empty()) {
      Object o;
      o.kind = ShapeKind::mesh;
      o.material = tris_material;
      o.name = "smooth polygons";
      o.triangles.swap(stris);
      o.normals.swap(snormals);
      s.objects.push_back(std::move(o));
    }
    tris.clear(); stris.clear(); snormals.clear();
  };
  auto tokens_of = [&](std::string_view line) {
    if (line.size() > io::kMaxLineBytes)
      throw SceneError(filename, ln, "", "line longer than " + std::to_string(io::kMaxLineBytes) + " bytes");
    if (line.find('\0') != std::string_view::npos) throw SceneError(filename, ln, "", "a NUL byte in the line");
    return Tokens(line);
  };
  // The next line, for a command that continues on it.
  auto need_line = [&](const char* what) {
    if (ln >= lines.size()) throw SceneError(filename, ln, what, "unexpected end of file");
    return tokens_of(lines[ln++]);
  };
  // Exactly `n` numbers after the first `skip` tokens, or the usage message.
  auto want = [&](const Tokens& tk, std::size_t skip, std::size_t n, const char* key, const char* usage) {
    if (tk.size() != skip + n)
      throw SceneError(filename, ln, key,
                       std::string("expected '") + usage + "'" +
                           (tk.size() > skip + n ? ", not trailing text '" + std::string(tk.t[skip + n]) + "'" : ""));
  };
  auto num = [&](const Tokens& tk, std::size_t i, const char* key, Rule r) {
    return detail::real_token(Where{filename, ln, key}, tk.t[i], r);
  };
  auto vec3 = [&](const Tokens& tk, std::size_t i, const char* key, Rule r) {
    return dvec3(num(tk, i, key, r), num(tk, i + 1, key, r), num(tk, i + 2, key, r));
  };
  auto need_material = [&](const char* what) {
    if (material < 0) throw SceneError(filename, ln, what, "primitive before any 'f' material line");
  };
  while (ln < lines.size()) {
    const Tokens ls = tokens_of(lines[ln++]);
    if (ls.size() == 0 || ls.t[0][0] == '#') continue;
    const std::string cmd(ls.t[0]);
    if (cmd == "v") {
      want(ls, 1, 0, "v", "v");
      Where at, up;
      auto read3 = [&](const char* key, dvec3& v, Where* where) {
        const Tokens l2 = need_line(key);
        if (l2.size() == 0 || l2.t[0] != key) throw SceneError(filename, ln, key, std::string("expected '") + key + " x y z'");
        want(l2, 1, 3, key, (std::string(key) + " x y z").c_str());
        v = std::string(key) == "up" ? detail::check_direction(Where{filename, ln, key},
                                                                dvec3(num(l2, 1, key, Rule::coordinate),
                                                                      num(l2, 2, key, Rule::coordinate),
                                                                      num(l2, 3, key, Rule::coordinate)))
                                     : vec3(l2, 1, key, Rule::coordinate);
        if (where) *where = Where{filename, ln, key};
      };
      read3("from", s.camera.from, nullptr);
      read3("at", s.camera.at, &at);
      read3("up", s.camera.up, &up);
      detail::check_camera(s.camera, at, up);
      {
        const Tokens l2 = need_line("angle");
        if (l2.size() == 0 || l2.t[0] != "angle") throw SceneError(filename, ln, "angle", "expected 'angle degrees'");
        want(l2, 1, 1, "angle", "angle degrees");
        s.camera.fov_deg = num(l2, 1, "angle", Rule::angle);
      }
      {
        const Tokens l2 = need_line("hither");
        if (l2.size() == 0 || l2.t[0] != "hither") throw SceneError(filename, ln, "hither", "expected 'hither d'");
        want(l2, 1, 1, "hither", "hither d");
        num(l2, 1, "hither", Rule::non_negative);  // read and checked; the tracer starts rays at the eye
      }
      {
        const Tokens l2 = need_line("resolution");
        if (l2.size() == 0 || l2.t[0] != "resolution")
          throw SceneError(filename, ln, "resolution", "expected 'resolution w h'");
        want(l2, 1, 2, "resolution", "resolution w h");
        const Where w{filename, ln, "resolution"};
        const std::int64_t rw = detail::int_token(w, l2.t[1], 1, io::kMaxImageSide);
        const std::int64_t rh = detail::int_token(w, l2.t[2], 1, io::kMaxImageSide);
        detail::check_resolution(w, rw, rh);
        s.width = int(rw);
        s.height = int(rh);
      }
    } else if (cmd == "b") {
      want(ls, 1, 3, "b", "b r g b");
      s.background = vec3(ls, 1, "b", Rule::colour);
    } else if (cmd == "l") {
      if (ls.size() != 4 && ls.size() != 7)
        throw SceneError(filename, ln, "l",
                         ls.size() > 7 ? "expected 'l x y z [r g b]', not trailing text '" + std::string(ls.t[7]) + "'"
                                       : "expected 'l x y z [r g b]' (a colour has all three components)");
      Light l;
      l.position = vec3(ls, 1, "l", Rule::coordinate);
      if (ls.size() == 7) l.color = vec3(ls, 4, "l", Rule::colour);
      s.lights.push_back(l);
    } else if (cmd == "f") {
      want(ls, 1, 8, "f", "f r g b Kd Ks Shine T ior");
      Material m;
      m.kind = MaterialKind::nff;
      m.color = vec3(ls, 1, "f", Rule::colour);
      m.kd = num(ls, 4, "f", Rule::non_negative);
      m.ks = num(ls, 5, "f", Rule::non_negative);
      m.exponent = num(ls, 6, "f", Rule::non_negative);
      m.kt = num(ls, 7, "f", Rule::non_negative);
      // ior 0 is common in SPD files for opaque materials: it means 1 (no refraction).
      const double ior = num(ls, 8, "f", Rule::non_negative);
      m.ior = ior > 0 ? detail::check(Where{filename, ln, "f"}, ior, Rule::length) : 1.0;
      m.name = "f@" + std::to_string(ln);
      material = detail::add_material(s, m);
    } else if (cmd == "s") {
      need_material("s");
      want(ls, 1, 4, "s", "s x y z radius");
      Object o;
      o.kind = ShapeKind::sphere;
      o.material = material;
      o.center = vec3(ls, 1, "s", Rule::coordinate);
      o.radius = num(ls, 4, "s", Rule::length);
      s.objects.push_back(o);
    } else if (cmd == "p" || cmd == "pp") {
      need_material(cmd.c_str());
      const bool smooth = cmd == "pp";
      want(ls, 1, 1, cmd.c_str(), (cmd + " count").c_str());
      // The count against what the file can hold: one line per vertex follows.
      const std::size_t left = lines.size() - ln;
      const std::int64_t n = detail::int_token(Where{filename, ln, cmd}, ls.t[1], 3, std::int64_t(1) << 40);
      if (std::uint64_t(n) > left)
        throw SceneError(filename, ln, cmd, "vertex count " + std::to_string(n) + " but only " + std::to_string(left) +
                                                " lines follow");
      std::vector<dvec3> v, vn;
      for (std::int64_t i = 0; i < n; ++i) {
        const Tokens l2 = need_line(cmd.c_str());
        want(l2, 0, smooth ? 6 : 3, cmd.c_str(), smooth ? "x y z nx ny nz" : "x y z");
        v.push_back(vec3(l2, 0, cmd.c_str(), Rule::coordinate));
        if (smooth) {
          const dvec3 nrm = detail::check_direction(Where{filename, ln, cmd}, dvec3(num(l2, 3, cmd.c_str(), Rule::coordinate),
                                                                                 num(l2, 4, cmd.c_str(), Rule::coordinate),
                                                                                 num(l2, 5, cmd.c_str(), Rule::coordinate)));
          vn.push_back(glm::normalize(nrm));
        }
      }
      if (tris_material != material) { flush(); tris_material = material; }
      // A closing vertex equal to the first (SPD's balls floor) adds nothing to the fan.
      if (n > 3 && v.back() == v.front()) { v.pop_back(); if (smooth) vn.pop_back(); }
      for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        std::vector<dvec3>& out = smooth ? stris : tris;
        out.push_back(v[0]); out.push_back(v[i]); out.push_back(v[i + 1]);
        if (smooth) { snormals.push_back(vn[0]); snormals.push_back(vn[i]); snormals.push_back(vn[i + 1]); }
      }
    } else if (cmd == "c") {
      need_material("c");
      want(ls, 1, 0, "c", "c");
      const std::size_t at = ln;
      dvec3 base, apex;
      double r0, r1;
      {
        const Tokens l2 = need_line("c");
        want(l2, 0, 4, "c", "base.x base.y base.z base_radius");
        base = vec3(l2, 0, "c", Rule::coordinate);
        r0 = num(l2, 3, "c", Rule::coordinate);
      }
      {
        const Tokens l2 = need_line("c");
        want(l2, 0, 4, "c", "apex.x apex.y apex.z apex_radius");
        apex = vec3(l2, 0, "c", Rule::coordinate);
        r1 = num(l2, 3, "c", Rule::coordinate);
      }
      // Negative radii mark an inside-visible cone (NFF.txt); every surface here is two-sided.
      if (r0 < 0) { r0 = -r0; r1 = -r1; }
      if (!(r0 >= 0 && r1 >= 0 && r0 + r1 > 0)) throw SceneError(filename, ln, "c", "radii must have one sign and not both be 0");
      if (std::max(r0, r1) < detail::kMinSceneLength)
        throw SceneError(filename, ln, "c", "the larger radius must be at least 1e-30");
      if (dvec3(glm::vec3(apex)) == dvec3(glm::vec3(base)))
        throw SceneError(filename, ln, "c", "base and apex coincide (in float32)");
      Object o;
      o.kind = ShapeKind::cone;
      o.material = material;
      o.name = "cone@" + std::to_string(at);
      o.center = base; o.radius = r0; o.apex = apex; o.apex_radius = r1;
      s.objects.push_back(o);
    } else {
      throw SceneError(filename, ln, cmd, "unknown NFF command");
    }
  }
  flush();
  if (s.objects.empty()) throw SceneError(filename, 0, "", "the scene has no objects");
  if (s.materials.empty()) s.materials.push_back({});
  // SPD: ambient sqrt(#lights) / (#lights * 2) and each light the same relative intensity.
  if (!s.lights.empty()) {
    const double k = std::sqrt(double(s.lights.size())) / (2.0 * double(s.lights.size()));
    s.ambient = dvec3(k);
    for (Light& l : s.lights) l.color *= k;
  }
  return s;
}

}  // namespace isect::render
