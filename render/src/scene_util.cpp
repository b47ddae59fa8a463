#include "scene_util.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>

#include "isect/files.hpp"
#include "isect/numbers.hpp"
#include "sampling.hpp"

namespace isect::render::detail {

namespace {
std::string g(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
[[noreturn]] void refuse(const Where& w, const std::string& why) { throw SceneError(w.file, w.line, w.key, why); }
}  // namespace

// Why v breaks the rule, or "" when it keeps it.
std::string problem(double v, Rule rule) {
  if (!std::isfinite(v)) return "must be a finite number, not " + g(v);
  switch (rule) {
    case Rule::coordinate:
      if (!(std::fabs(v) <= kMaxSceneValue)) return g(v) + " is out of range (|x| <= 1e18)";
      break;
    case Rule::colour:
      if (!(v >= 0 && v <= kMaxSceneValue)) return g(v) + " is out of range (a colour is 0..1e18)";
      break;
    case Rule::non_negative:
      if (!(v >= 0 && v <= kMaxSceneValue)) return g(v) + " is out of range (0..1e18)";
      break;
    case Rule::length:
      if (!(v >= kMinSceneLength && v <= kMaxSceneValue)) return g(v) + " is out of range (must be positive, 1e-30..1e18)";
      break;
    case Rule::angle:
      if (!(v > 0 && v < 180)) return g(v) + " is out of range (an angle in (0, 180) degrees)";
      break;
    case Rule::unit:
      if (!(v >= 0 && v <= 1)) return g(v) + " is out of range (0..1)";
      break;
  }
  return "";
}

double check(const Where& w, double v, Rule rule) {
  const std::string why = problem(v, rule);
  if (!why.empty()) refuse(w, why);
  return v;
}

dvec3 check(const Where& w, const dvec3& v, Rule rule) {
  for (int i = 0; i < 3; ++i) {
    const std::string why = problem(v[i], rule);
    if (!why.empty()) refuse(w, "component " + std::to_string(i + 1) + ": " + why);
  }
  return v;
}

dvec3 check_direction(const Where& w, const dvec3& v) {
  check(w, v, Rule::coordinate);
  if (!(glm::length(v) > 0)) refuse(w, "must be a non-zero vector");
  return v;
}

std::int64_t check_int(const Where& w, std::int64_t v, std::int64_t lo, std::int64_t hi) {
  if (v < lo || v > hi)
    refuse(w, std::to_string(v) + " is out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  return v;
}

void check_resolution(const Where& w, std::int64_t width, std::int64_t height) {
  check_int(w, width, 1, io::kMaxImageSide);
  check_int(w, height, 1, io::kMaxImageSide);
  if (std::uint64_t(width) * std::uint64_t(height) > io::kMaxImagePixels)
    refuse(w, std::to_string(width) + "x" + std::to_string(height) + " is more than the limit of " +
                  std::to_string(io::kMaxImagePixels) + " pixels");
}

void check_camera(const Camera& c, const Where& at, const Where& up) {
  switch (camera_problem(c)) {
    case CameraProblem::coincide: refuse(at, "'from' and 'at' coincide (or are too far apart)");
    case CameraProblem::up_parallel: refuse(up, "'up' is parallel to the view direction");
    case CameraProblem::none: break;
  }
}

void check_heightfield(const Where& w, const HeightFieldData& hf) {
  if (hf.nx < 1 || hf.ny < 1 || hf.h.size() != std::size_t(hf.nx + 1) * std::size_t(hf.ny + 1))
    refuse(w, "bad height-field grid");
  check(w, hf.x0, Rule::coordinate);
  check(w, hf.y0, Rule::coordinate);
  check(w, hf.sx, Rule::length);
  check(w, hf.sy, Rule::length);
  check(w, hf.x0 + hf.nx * hf.sx, Rule::coordinate);
  check(w, hf.y0 + hf.ny * hf.sy, Rule::coordinate);
  for (double z : hf.h)
    if (!std::isfinite(z) || !(std::fabs(z) <= kMaxSceneValue)) refuse(w, "a height is " + g(z) + " (|z| <= 1e18)");
}

Tokens::Tokens(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) t.push_back(line.substr(start, i - start));
  }
}

double real_token(const Where& w, std::string_view token, Rule rule) {
  double v = 0;
  try {
    v = io::parse_real(token, -HUGE_VAL, HUGE_VAL);
  } catch (const std::invalid_argument& e) {
    refuse(w, e.what());
  }
  return check(w, v, rule);
}

std::int64_t int_token(const Where& w, std::string_view token, std::int64_t lo, std::int64_t hi) {
  try {
    return io::parse_integer(token, lo, hi);
  } catch (const std::invalid_argument& e) {
    refuse(w, e.what());
  }
}

HeightFieldData fractal_heightfield(int k, double x0, double y0, double size, double height,
                                    double roughness, std::uint64_t seed) {
  const int n = 1 << k, w = n + 1;
  HeightFieldData hf;
  hf.x0 = x0; hf.y0 = y0; hf.sx = size / n; hf.sy = size / n; hf.nx = n; hf.ny = n;
  hf.h.assign(std::size_t(w) * w, 0.0);
  auto H = [&](int i, int j) -> double& { return hf.h[std::size_t(j) * w + i]; };
  auto rnd = [&](int i, int j) {  // keyed by the grid point: independent of the visiting order
    Stream s(seed, std::uint64_t(j) * w + i, 0, 99);
    return 2 * s.next() - 1;
  };
  double amp = height;
  for (int step = n; step > 1; step /= 2, amp *= roughness) {
    const int half = step / 2;
    for (int j = half; j < n; j += step)  // diamond: centres of squares
      for (int i = half; i < n; i += step)
        H(i, j) = 0.25 * (H(i - half, j - half) + H(i + half, j - half) + H(i - half, j + half) +
                          H(i + half, j + half)) + amp * rnd(i, j);
    for (int j = 0; j <= n; j += half)  // square: edge midpoints
      for (int i = (j / half) % 2 == 0 ? half : 0; i <= n; i += step) {
        double sum = 0;
        int c = 0;
        if (i - half >= 0) { sum += H(i - half, j); ++c; }
        if (i + half <= n) { sum += H(i + half, j); ++c; }
        if (j - half >= 0) { sum += H(i, j - half); ++c; }
        if (j + half <= n) { sum += H(i, j + half); ++c; }
        H(i, j) = sum / c + amp * rnd(i, j);
      }
  }
  return hf;
}

HeightFieldData image_heightfield(const std::string& path, double x0, double y0, double sx, double sy,
                                  double height, const std::string& scene_file, std::size_t line) {
  {  // the size from the header first: a small file can describe a huge image
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw SceneError(scene_file, line, "image", "cannot read height image '" + path + "': " + OIIO::geterror());
    const OIIO::ImageSpec& sp = in->spec();
    if (std::uint64_t(std::max(sp.width, 0)) * std::uint64_t(std::max(sp.height, 0)) > io::kMaxHeightFieldPoints)
      throw SceneError(scene_file, line, "image",
                       "height image '" + path + "' is " + std::to_string(sp.width) + "x" + std::to_string(sp.height) +
                           ", more than the limit of " + std::to_string(io::kMaxHeightFieldPoints) + " grid points");
  }
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw SceneError(scene_file, line, "image", "cannot read height image '" + path + "': " + buf.geterror());
  const OIIO::ImageSpec& sp = buf.spec();
  if (sp.width < 2 || sp.height < 2)
    throw SceneError(scene_file, line, "image", "height image '" + path + "' needs at least 2x2 pixels");
  HeightFieldData hf;
  hf.x0 = x0; hf.y0 = y0; hf.sx = sx; hf.sy = sy; hf.nx = sp.width - 1; hf.ny = sp.height - 1;
  hf.h.resize(std::size_t(sp.width) * sp.height);
  for (int j = 0; j < sp.height; ++j)
    for (int i = 0; i < sp.width; ++i) {
      float v = 0;
      // Image row 0 is the top: grid row j = image row (height-1-j), so +y points up the image.
      buf.getpixel(i, sp.height - 1 - j, 0, &v, 1);
      hf.h[std::size_t(j) * sp.width + i] = height * double(v);
    }
  return hf;
}

namespace {

// The OBJ statements the loader uses, checked line by line with the scene rules before
// tinyobjloader reads them (it fills a short `v 0 0` with zeros and takes any index).
void check_obj_text(const std::string& text, const std::string& name) {
  std::int64_t nv = 0, nt = 0, nn = 0;
  std::size_t ln = 0, pos = 0;
  while (pos <= text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++ln;
    if (line.size() > io::kMaxLineBytes)
      throw SceneError(name, ln, "", "line longer than " + std::to_string(io::kMaxLineBytes) + " bytes");
    if (line.find('\0') != std::string_view::npos) throw SceneError(name, ln, "", "a NUL byte in the file");
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const Tokens tk(line);
    if (tk.size() == 0) continue;
    const std::string cmd(tk.t[0]);
    const Where w{name, ln, cmd};
    const std::size_t n = tk.size() - 1;
    if (cmd == "v") {
      if (n != 3 && n != 4 && n != 6)
        throw SceneError(name, ln, cmd, "expected 'v x y z' (or x y z w, or x y z r g b), got " + std::to_string(n) + " numbers");
      for (std::size_t i = 1; i <= n; ++i) real_token(w, tk.t[i], Rule::coordinate);
      ++nv;
    } else if (cmd == "vn") {
      if (n != 3) throw SceneError(name, ln, cmd, "expected 'vn x y z', got " + std::to_string(n) + " numbers");
      for (std::size_t i = 1; i <= n; ++i) real_token(w, tk.t[i], Rule::coordinate);
      ++nn;
    } else if (cmd == "vt") {
      if (n < 1 || n > 3) throw SceneError(name, ln, cmd, "expected 'vt u [v [w]]'");
      for (std::size_t i = 1; i <= n; ++i) real_token(w, tk.t[i], Rule::coordinate);
      ++nt;
    } else if (cmd == "f" || cmd == "l" || cmd == "p") {
      const std::size_t need = cmd == "f" ? 3 : 1;
      if (n < need) throw SceneError(name, ln, cmd, "expected at least " + std::to_string(need) + " vertices");
      for (std::size_t i = 1; i <= n; ++i) {
        // v, v/t, v//n or v/t/n: 1-based, or negative = relative to the end; 0 is no index.
        const std::string_view ref = tk.t[i];
        std::size_t a = 0;
        const std::int64_t counts[3] = {nv, nt, nn};
        const char* what[3] = {"vertex", "texture coordinate", "normal"};
        for (int k = 0; k < 3; ++k) {
          const std::size_t slash = ref.find('/', a);
          const std::string_view part = ref.substr(a, slash == std::string_view::npos ? std::string_view::npos : slash - a);
          if (!(k > 0 && part.empty())) {
            if (counts[k] == 0) throw SceneError(name, ln, cmd, std::string("a ") + what[k] + " index before any such line");
            const std::int64_t ix = int_token(w, part, -counts[k], counts[k]);
            if (ix == 0) throw SceneError(name, ln, cmd, std::string(what[k]) + " index 0 (OBJ indices start at 1)");
          }
          if (slash == std::string_view::npos) break;
          if (k == 2) throw SceneError(name, ln, cmd, "bad vertex reference " + io::quoted(ref));
          a = slash + 1;
        }
      }
    }
    // Other statements (o, g, s, usemtl, mtllib, ...) do not change the triangles; material
    // libraries are never opened.
  }
}

}  // namespace

std::vector<dvec3> load_obj_text(const std::string& text, const std::string& name, std::vector<dvec3>* normals) {
  check_obj_text(text, name);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true, false))
    throw SceneError(name, 0, "", "cannot read OBJ: " + err);
  const auto& v = attrib.vertices;
  const auto& vn = attrib.normals;
  std::vector<dvec3> tris, ns;
  bool all_normals = true;
  for (const auto& sh : shapes)
    for (const auto& ix : sh.mesh.indices) {
      // Indices in 64 bits: 3 * index + 2 must not wrap (a huge index passed an int check once).
      const std::int64_t vi = ix.vertex_index;
      if (vi < 0 || std::uint64_t(3 * vi + 2) >= v.size()) throw SceneError(name, 0, "f", "a bad vertex index");
      tris.emplace_back(v[std::size_t(3 * vi)], v[std::size_t(3 * vi + 1)], v[std::size_t(3 * vi + 2)]);
      const std::int64_t ni = ix.normal_index;
      if (ni < 0) { all_normals = false; continue; }
      if (std::uint64_t(3 * ni + 2) >= vn.size()) throw SceneError(name, 0, "f", "a bad normal index");
      const dvec3 n(vn[std::size_t(3 * ni)], vn[std::size_t(3 * ni + 1)], vn[std::size_t(3 * ni + 2)]);
      if (!(glm::length(n) > 0)) throw SceneError(name, 0, "vn", "a face uses a zero normal");
      ns.push_back(glm::normalize(n));
    }
  if (tris.empty()) throw SceneError(name, 0, "", "the OBJ file has no triangles");
  // Normals on some faces only: shade the whole mesh flat rather than mix (stated in the docs).
  if (normals) *normals = all_normals ? std::move(ns) : std::vector<dvec3>{};
  return tris;
}

std::vector<dvec3> load_obj(const std::string& path, const std::string& scene_file, std::size_t line,
                            std::vector<dvec3>* normals) {
  std::string text;
  try {
    text = io::read_text_file(path, io::kMaxSceneFileBytes);
  } catch (const io::FileError& e) {
    throw SceneError(scene_file, line, "file", std::string("cannot read OBJ: ") + e.what());
  }
  try {
    return load_obj_text(text, path, normals);
  } catch (const SceneError& e) {
    throw SceneError(scene_file, line, "file", e.what());
  } catch (const std::bad_alloc&) {
    throw SceneError(scene_file, line, "file", "OBJ '" + path + "': out of memory while reading it");
  }
}

}  // namespace isect::render::detail
