// The renderer's later features: the SPD view convention, NFF cones, point-light fall-off,
// visible area lights, smooth normals, shared adaptive samples, self-hit maps of patches and
// height fields, the default patch methods and the progress printer.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Hit mask of a primary-only render: background is black, any hit has a colour > 0.
std::vector<bool> hit_mask(const RenderResult& r) {
  std::vector<bool> m(std::size_t(r.width) * r.height);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = r.rgb[3 * i] + r.rgb[3 * i + 1] + r.rgb[3 * i + 2] > 0;
  return m;
}

const char* kSideView = R"(v
from 0 -5 0
at 0 0 0
up 0 0 1
angle 40
hither 1
resolution 16 16
f 1 1 1 1 0 0 0 1
l 0 -5 5
s -1 0 0 0.6
)";

}  // namespace

TEST_CASE("CameraModel: NFF/SPD scenes keep the SPD's view, image right = view direction x up") {
  // Looking along +y with z up, the image's right is +x (SPD's preview and POV-Ray output agree):
  // the sphere at x = -1 lands in the left half, the same sphere moved to x = +1 in the right half.
  RenderOptions o = tiny(16, 16);
  o.primary_only = true;
  auto halves = [](const RenderResult& r) {
    const std::vector<bool> m = hit_mask(r);
    int left = 0, right = 0;
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x)
        if (m[std::size_t(y) * r.width + x]) (x < r.width / 2 ? left : right) += 1;
    return std::pair<int, int>(left, right);
  };
  const auto [l1, r1] = halves(render(parse_nff(kSideView, "side.nff"), o));
  CHECK(l1 > 10);
  CHECK(r1 == 0);
  std::string moved = kSideView;
  moved.replace(moved.find("s -1 0 0"), 8, "s 1 0 0");
  const auto [l2, r2] = halves(render(parse_nff(moved, "side.nff"), o));
  CHECK(l2 == 0);
  CHECK(r2 > 10);
}

TEST_CASE("CameraModel: NFF's angle spans the centres of the top and bottom pixel rows") {
  Camera c;
  c.from = {0, 0, 0};
  c.at = {0, 0, -1};
  c.up = {0, 1, 0};
  c.fov_deg = 40;
  c.angle_at_pixel_centres = true;
  const CameraModel m(c, 16, 16);
  dvec3 o, d;
  m.ray(8.0, 0.5, 0, 0, o, d);  // centre of the top row, middle column
  CHECK(std::acos(glm::dot(glm::normalize(d), dvec3(0, 0, -1))) * 180 / kPi == Approx(20.0).epsilon(1e-12));
  c.angle_at_pixel_centres = false;  // TOML: the angle spans the image edges
  const CameraModel e(c, 16, 16);
  e.ray(8.0, 0.0, 0, 0, o, d);
  CHECK(std::acos(glm::dot(glm::normalize(d), dvec3(0, 0, -1))) * 180 / kPi == Approx(20.0).epsilon(1e-12));
}

TEST_CASE("parse_nff: cones and cylinders are cone primitives, rendered as the true open cylinder") {
  const std::string nff = R"(v
from 0 -6 0
at 0 0 0
up 0 0 1
angle 40
hither 1
resolution 48 48
f 1 1 1 1 0 0 0 1
l 0 -6 4
c
0 0 -1 -1
0 0 1 -1
)";
  const Scene s = parse_nff(nff, "cyl.nff");
  REQUIRE(s.objects.size() == 1);
  const Object& cyl = s.objects[0];
  CHECK(cyl.kind == ShapeKind::cone);
  CHECK(cyl.radius == 1.0);  // NFF's negative radii (inside visible) are read as their magnitude
  CHECK(cyl.apex_radius == 1.0);
  CHECK(cyl.apex == dvec3(0, 0, 1));
  CHECK(s.notes.empty());

  // Brute force: every pixel-centre eye ray sees the open cylinder x^2 + y^2 = 1, |z| <= 1 as the
  // analytic solution says, up to rays grazing the silhouette or the rims.
  RenderOptions o = tiny(48, 48);
  o.primary_only = true;
  const RenderResult r = render(s, o);
  CHECK(r.methods.find("cone=analytic_f64") != std::string::npos);
  CHECK(r.stats.tests.count("cone/analytic_f64") == 1);
  const std::vector<bool> m = hit_mask(r);
  const CameraModel cam(s.camera, 48, 48);
  int compared = 0, hits = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      dvec3 org, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, org, d);
      const double dxy = std::hypot(d.x, d.y);
      const double dist = std::fabs(org.x * d.y - org.y * d.x) / dxy;  // ray to axis, in xy
      const double A = d.x * d.x + d.y * d.y, B = 2 * (org.x * d.x + org.y * d.y), C = org.x * org.x + org.y * org.y - 1;
      const double disc = B * B - 4 * A * C;
      const double z = disc >= 0 ? org.z + d.z * (-B - std::sqrt(disc)) / (2 * A) : 0;
      if (std::fabs(dist - 1) < 1e-6) continue;            // grazing the silhouette
      if (std::fabs(std::fabs(z) - 1) < 1e-6) continue;    // at the rims
      // Open ends: above or below the rim the ray may still meet the inside far wall.
      const double zfar = disc >= 0 ? org.z + d.z * (-B + std::sqrt(disc)) / (2 * A) : 0;
      const bool truth = dist < 1 && (std::fabs(z) < 1 || std::fabs(zfar) < 1);
      ++compared;
      hits += truth;
      CHECK(m[std::size_t(y) * 48 + x] == truth);
    }
  CHECK(compared > 2200);
  CHECK(hits > 300);
  SECTION("maps: every ray leaving the side is judged, rtg6 shows no self-hits") {
    Scene mir = s;
    Material mm;
    mm.kind = MaterialKind::mirror;
    mir.materials = {mm};
    RenderOptions om = tiny(32, 32);
    om.maps = true;
    om.max_depth = 2;
    const RenderResult rr = render(mir, om);
    INFO(stats_text(rr));
    CHECK(rr.stats.reflection > 100);
    CHECK(rr.stats.check.all.total() == traced_secondary(rr.stats));
    CHECK(rr.stats.check.by_prim[5].total() == rr.stats.reflection);  // every one leaves the cone
    CHECK(count(rr.stats, "self_hit") == 0);
    om.offset = Offset::none;
    const RenderResult rn = render(mir, om);
    CHECK(rn.stats.check.all.total() == traced_secondary(rn.stats));
  }
}

TEST_CASE("render: point lights fall off with the inverse square in TOML scenes, not in NFF ones") {
  auto scene = [](const std::string& falloff, double dist) {
    std::ostringstream t;
    t << "[camera]\nfrom = [0, 0, 5]\nat = [0, 0, 0]\nup = [0, 1, 0]\nfov = 10\n"
      << "[materials.white]\ntype = \"diffuse\"\ncolor = [1, 1, 1]\n"
      << "[[lights]]\ntype = \"point\"\nposition = [0, 0, " << dist << "]\n" << falloff
      << "[[objects]]\ntype = \"mesh\"\nmaterial = \"white\"\n"
      << "vertices = [[-9, -9, 0], [9, -9, 0], [9, 9, 0], [-9, 9, 0]]\ntriangles = [[0, 1, 2], [0, 2, 3]]\n";
    return parse_scene_toml(t.str(), "falloff.toml");
  };
  const RenderOptions o = tiny(1, 1);  // the one eye ray hits the foot of the light: cos = 1
  CHECK(scene("", 1).lights[0].inverse_square);
  CHECK(render(scene("", 1), o).rgb[0] == Approx(1.0).epsilon(1e-5));
  CHECK(render(scene("", 2), o).rgb[0] == Approx(0.25).epsilon(1e-5));
  CHECK(render(scene("", 4), o).rgb[0] == Approx(1.0 / 16).epsilon(1e-5));
  CHECK_FALSE(scene("falloff = \"none\"\n", 2).lights[0].inverse_square);
  CHECK(render(scene("falloff = \"none\"\n", 2), o).rgb[0] == Approx(1.0).epsilon(1e-5));
  CHECK_THROWS_AS(scene("falloff = \"linear\"\n", 2), SceneError);
  CHECK_FALSE(parse_nff(kSideView, "side.nff").lights[0].inverse_square);  // SPD lights: none
}

TEST_CASE("render: area lights are visible to eye and reflection rays") {
  Scene s = wall();
  s.lights.clear();
  Light rect;
  rect.kind = LightKind::rect;
  rect.position = {-0.5, -0.5, 2};  // between the camera (z = 5) and the wall (z = 0)
  rect.edge1 = {1, 0, 0};
  rect.edge2 = {0, 1, 0};
  rect.color = {2, 3, 4};
  s.lights.push_back(rect);
  const RenderResult r = render(s, tiny(1, 1));
  CHECK(r.rgb[0] == 2.f);
  CHECK(r.rgb[1] == 3.f);
  CHECK(r.rgb[2] == 4.f);
  CHECK(r.stats.primary == 1);
  CHECK(r.stats.primary_hits == 0);  // a light is not an object: no shading, no shadow ray
  CHECK(r.stats.shadow == 0);
  SECTION("seen in a mirror (a disc behind the camera), and a sphere light") {
    Scene m = wall(MaterialKind::mirror);
    m.lights.clear();
    Light disc;
    disc.kind = LightKind::disc;
    disc.position = {0, 0, 7};
    disc.radius = 0.5;
    disc.color = {0.5, 0.25, 1};
    m.lights.push_back(disc);
    const RenderResult rm = render(m, tiny(1, 1));
    CHECK(rm.stats.reflection == 1);
    CHECK(rm.rgb[0] == 0.5f);
    CHECK(rm.rgb[1] == 0.25f);
    CHECK(rm.rgb[2] == 1.f);
    m.lights[0].kind = LightKind::sphere;
    m.lights[0].position = {0, 0, 9};
    m.lights[0].radius = 0.25;
    CHECK(render(m, tiny(1, 1)).rgb[1] == 0.25f);
    m.lights[0].position = {3, 0, 9};  // off the mirror direction: the background is seen
    CHECK(render(m, tiny(1, 1)).rgb[1] == float(m.background.y));
  }
}

TEST_CASE("render: meshes with vertex normals are shaded with the interpolated normal, offset with the geometric one") {
  Scene s = wall();
  s.background = dvec3(0.0);
  s.lights[0].position = {0, 0, 1000};  // straight above: cos = n . z
  const RenderOptions o = tiny(1, 1);
  const float flat = render(s, o).rgb[0];
  CHECK(flat == Approx(0.8).epsilon(1e-4));
  const dvec3 lean = glm::normalize(dvec3(0.6, 0, 0.8));
  s.objects[0].normals.assign(s.objects[0].triangles.size(), lean);
  const float smooth = render(s, o).rgb[0];
  CHECK(smooth == Approx(0.8 * 0.8).epsilon(1e-4));
  SECTION("normals against the winding are turned to the geometric side") {
    s.objects[0].normals.assign(s.objects[0].triangles.size(), -lean);
    CHECK(render(s, o).rgb[0] == Approx(0.8 * 0.8).epsilon(1e-4));
  }
  SECTION("the shadow ray still leaves along the geometric normal: no acne with rtg6") {
    RenderOptions om = tiny(8, 8);
    om.maps = true;
    const RenderResult r = render(s, om);
    CHECK(r.stats.check.by_ray[0].total() == 64);
    CHECK(count(r.stats, "acne") == 0);
    CHECK(count(r.stats, "ok") == 64);
  }
  SECTION("OBJ vn and NFF pp normals are read") {
    const std::string dir = std::string(ISECT_TEST_DATA) + "/render/";
    const Scene t = parse_scene_toml("[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"mesh\"\nmaterial = \"m\"\n"
                                     "file = \"smooth_quad.obj\"\n", dir + "smooth.toml");
    REQUIRE(t.objects[0].normals.size() == 6);
    CHECK(t.objects[0].normals[0].x == Approx(0.6));
    const Scene n = parse_nff("f 1 1 1 1 0 0 0 1\npp 3\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 0.6 0 0.8\n", "pp.nff");
    REQUIRE(n.objects[0].normals.size() == 3);
    CHECK(n.objects[0].normals[0] == dvec3(0, 0, 1));  // normalised
    CHECK(n.objects[0].normals[2].x == Approx(0.6));
    CHECK_THROWS_AS(parse_nff("f 1 1 1 1 0 0 0 1\npp 3\n0 0 0\n1 0 0\n0 1 0\n", "pp.nff"), SceneError);
  }
}

TEST_CASE("render: adaptive sampling traces each pixel corner and each shared edge refinement once") {
  const Scene s = half_plane(8.3, 16);  // the edge inside column 8: no depth-2 lattice point on it
  RenderOptions o = tiny(16, 16);
  o.aa = PixelSampling::adaptive;
  o.adaptive_depth = 2;
  const RenderResult r = render(s, o);
  // Column 8 holds the edge: split to quarter pixels on its left half (corners lit at x = 8 and
  // 8.25, dark from 8.5): 14 new lattice points per pixel, 2 of them on its top edge and 2 on its
  // bottom edge, which the pixels above and below share. Distinct rays: the 17 x 17 corners, 12
  // per column-8 pixel and the 2 on the top edge of the first row.
  CHECK(r.stats.primary == 17u * 17u + 12u * 16u + 2u);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) CHECK(r.spp[std::size_t(y) * 16 + x] == (x == 8 ? 18.f : 4.f));
  SECTION("depth 0: the corners only, (W+1)(H+1) rays for W x H pixels") {
    o.adaptive_depth = 0;
    const RenderResult c = render(s, o);
    CHECK(c.stats.primary == 17u * 17u);
  }
  SECTION("the same rays and image for any thread count") {
    o.threads = 1;
    o.tile = 4;
    const RenderResult a = render(s, o);
    o.threads = 3;
    const RenderResult b = render(s, o);
    CHECK(a.stats.primary == r.stats.primary);
    CHECK(b.stats.primary == r.stats.primary);
    CHECK(a.rgb == b.rgb);
    CHECK(a.rgb == r.rgb);
  }
}

// A strongly twisted mirror patch (a saddle: some of its reflection rays may legitimately meet it
// again) over a diffuse height field, seen from above.
static Scene patch_scene() {
  Scene s;
  s.camera.from = {0.3, -3, 3};
  s.camera.at = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 45;
  Material mirror;
  mirror.kind = MaterialKind::mirror;
  Material ground;
  ground.color = dvec3(0.7);
  s.materials = {mirror, ground};
  Object p;
  p.kind = ShapeKind::patch;
  p.material = 0;
  p.patch = {dvec3(-1, -1, 0), dvec3(1, -1, 1.8), dvec3(-1, 1, 1.8), dvec3(1, 1, 0)};
  s.objects.push_back(p);
  Object h;
  h.kind = ShapeKind::heightfield;
  h.material = 1;
  h.hf = HeightFieldData{-3, -3, 0.25, 0.25, 24, 24, {}};
  for (int j = 0; j <= 24; ++j)
    for (int i = 0; i <= 24; ++i) h.hf.h.push_back(0.15 * std::sin(0.9 * i) * std::cos(0.7 * j) - 0.2);
  s.objects.push_back(h);
  Light l;
  l.position = {2, -2, 6};
  s.lights.push_back(l);
  return s;
}

TEST_CASE("render: the artifact check judges rays leaving patches and height-field cells") {
  const Scene s = patch_scene();
  RenderOptions o = tiny(32, 32);
  o.maps = true;
  o.max_depth = 2;
  o.offset = Offset::none;
  const RenderResult none = render(s, o);
  INFO(stats_text(none));
  // Mirror rays leave the patch, shadow rays leave the patch and the terrain cells: every one is
  // judged, those whose other root lies ahead inside the patch included.
  const std::uint64_t n = traced_secondary(none.stats);
  CHECK(none.stats.reflection > 100);
  CHECK(none.stats.shadow > 300);
  CHECK(none.stats.check.all.total() == n);
  CHECK(none.stats.check.by_prim[3].total() > 100);  // from the patch
  CHECK(none.stats.check.by_prim[4].total() > 100);  // from height-field cells
  CHECK(count(none.stats, "self_hit") + count(none.stats, "acne") > n / 20);  // a measurable fraction
  // With offsets that clear the surface no ray re-hits its own patch or cell where the reference
  // does not: a legitimate re-hit (the other root ahead) is `ok`, because the reference finds it too.
  for (Offset off : {Offset::eps_normal, Offset::rtg6}) {
    o.offset = off;
    o.epsilon = 1e-3;
    const RenderResult r = render(s, o);
    INFO(name_of(off) << ": " << stats_text(r));
    CHECK(r.stats.check.all.total() == traced_secondary(r.stats));
    CHECK(count(r.stats, "self_hit") == 0);
    CHECK(count(r.stats, "acne") == 0);
    CHECK(count(r.stats, "undecided") < r.stats.check.all.total() / 100);
  }
  const std::vector<float>& m = none.class_rate[1];  // self_hit
  const std::vector<float>& a = none.class_rate[2];  // acne
  CHECK(std::max(*std::max_element(m.begin(), m.end()), *std::max_element(a.begin(), a.end())) > 0.f);
}

TEST_CASE("render: general patches default to reshetov, height-field cells to bilinear") {
  Scene s = patch_scene();
  RenderOptions o = tiny(16, 16);
  o.primary_only = true;
  const RenderResult r = render(s, o);
  CHECK(r.methods.find("patch=reshetov") != std::string::npos);
  CHECK(r.methods.find("heightfield=bilinear") != std::string::npos);
  CHECK(r.stats.tests.count("patch/reshetov") == 1);
  CHECK(r.stats.tests.count("heightfield-cells/bilinear") == 1);
  // A vertical (non-height-field) patch is seen with the default, missed by bilinear's contract.
  Scene v = wall();
  v.objects.clear();
  Object p;
  p.kind = ShapeKind::patch;
  p.patch = {dvec3(-1, -1, 0), dvec3(1, -1, 0.5), dvec3(-1, 1, 0.5), dvec3(1, 1, 0)};
  // Rotated to stand up: the patch spans z, so it is no height field over the camera's view.
  for (dvec3& q : p.patch) q = dvec3(q.x, q.z, q.y);
  v.camera.from = {0, -5, 0};
  v.camera.up = {0, 0, 1};
  v.objects.push_back(p);
  const RenderResult dflt = render(v, o);
  CHECK(dflt.stats.primary_hits > 20);
  o.patch = "reshetov";
  CHECK(render(v, o).stats.primary_hits == dflt.stats.primary_hits);
}

TEST_CASE("render: the progress lines end with one 100% line, never a stale one after it") {
  const Scene s = wall();
  RenderOptions o = tiny(64, 64);
  o.tile = 4;  // 256 tiles
  o.threads = 4;
  o.progress = true;
  const std::string path = "/tmp/isect_progress_" + std::to_string(getpid()) + ".txt";
  for (int run = 0; run < 5; ++run) {
    std::fflush(stderr);
    const int saved = dup(2);
    REQUIRE(saved >= 0);
    FILE* f = std::fopen(path.c_str(), "w");
    REQUIRE(f);
    dup2(fileno(f), 2);
    render(s, o);
    std::fflush(stderr);
    dup2(saved, 2);
    close(saved);
    std::fclose(f);
    std::ifstream in(path);
    std::string line;
    std::vector<int> pct;
    while (std::getline(in, line)) {
      int p = -1;
      if (std::sscanf(line.c_str(), "render: %d%%", &p) == 1) pct.push_back(p);
    }
    REQUIRE(!pct.empty());
    CHECK(pct.back() == 100);
    CHECK(std::count(pct.begin(), pct.end(), 100) == 1);
    for (std::size_t i = 1; i < pct.size(); ++i) CHECK(pct[i] > pct[i - 1]);
  }
  std::remove(path.c_str());
}

TEST_CASE("parse_scene_toml: cone objects, with their radii checked") {
  const std::string head = "[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"cone\"\nmaterial = \"m\"\n";
  const Scene s = parse_scene_toml(head + "base = [0, 0, 0]\nbase_radius = 1\napex = [0, 0, 2]\napex_radius = 0\n", "c.toml");
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].kind == ShapeKind::cone);
  CHECK(s.objects[0].apex == dvec3(0, 0, 2));
  CHECK(s.objects[0].apex_radius == 0.0);
  try {
    parse_scene_toml(head + "base = [0, 0, 0]\nbase_radius = -1\napex = [0, 0, 2]\napex_radius = 0\n", "c.toml");
    FAIL("accepted a negative radius");
  } catch (const SceneError& e) {
    CHECK(e.field == "objects[0].base_radius");
  }
  CHECK_THROWS_AS(parse_scene_toml(head + "base = [0, 0, 0]\nbase_radius = 1\napex = [0, 0, 0]\napex_radius = 1\n", "c.toml"),
                  SceneError);
}
