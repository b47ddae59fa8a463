// The TOML scene format, the NFF reader and the built-in scenes.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "isect/render.hpp"

using namespace isect::render;

static const char* kGood = R"(
[scene]
background = [0.1, 0.2, 0.3]
shutter = [0.0, 1.0]

[camera]
type = "thin_lens"
from = [0, -5, 1]
at = [0, 0, 0]
up = [0, 0, 1]
fov = 40
aperture = 0.1
focus_distance = 5

[materials.red]
type = "diffuse"
color = [0.8, 0.1, 0.1]

[materials.shiny]
type = "phong"
exponent = 30

[materials.glass]
type = "dielectric"
ior = 1.5

[[lights]]
type = "point"
position = [2, -3, 5]

[[lights]]
type = "rect"
corner = [0, 0, 4]
edge1 = [1, 0, 0]
edge2 = [0, 1, 0]

[[objects]]
type = "sphere"
material = "glass"
center = [0, 0, 1]
radius = 0.5
velocity = [0.2, 0, 0]

[[objects]]
type = "mesh"
material = "red"
vertices = [[-5, -5, 0], [5, -5, 0], [5, 5, 0], [-5, 5, 0]]
triangles = [[0, 1, 2], [0, 2, 3]]

[[objects]]
type = "box"
material = "shiny"
min = [1, 1, 0]
max = [2, 2, 1]

[[objects]]
type = "patch"
material = "red"
p00 = [-2, 1, 0]
p10 = [-1, 1, 0.5]
p01 = [-2, 2, 0.5]
p11 = [-1, 2, 0]

[[objects]]
type = "heightfield"
material = "red"
procedural = "fractal"
origin = [-3, -3]
size = 2
levels = 3
height = 0.3
)";

TEST_CASE("parse_scene_toml: a scene with every kind of object, material, light and camera") {
  const Scene s = parse_scene_toml(kGood, "good.toml");
  CHECK(s.objects.size() == 5);
  CHECK(s.materials.size() == 3);
  CHECK(s.lights.size() == 2);
  CHECK(s.camera.thin_lens);
  CHECK(s.camera.aperture == 0.1);
  CHECK(s.shutter_close == 1.0);
  CHECK(s.objects[0].velocity.x == 0.2);
  CHECK(s.objects[1].triangles.size() == 6);
  CHECK(s.objects[4].hf.nx == 8);
  CHECK(s.objects[4].hf.h.size() == 81);
  // And it renders, with every effect the scene calls for.
  RenderOptions o;
  o.width = o.height = 12;
  o.threads = 2;
  const RenderResult r = render(s, o);
  CHECK(r.plan.lens);
  CHECK(r.plan.time);
  CHECK(r.plan.glossy);
  CHECK(r.plan.area_lights);
  CHECK(r.stats.primary == 144);
  CHECK(r.stats.primary_hits > 0);
}

static SceneError error_of(const std::string& text) {
  try {
    parse_scene_toml(text, "bad.toml");
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  return SceneError("", 0, "", "");
}

TEST_CASE("parse_scene_toml: a bad scene is refused with the file, line and field named") {
  SECTION("an unknown key is an error, not ignored") {
    const SceneError e = error_of("[camera]\nfov = 40\ncolour = 3\n\n[[objects]]\ntype = \"sphere\"\n");
    CHECK(e.file == "bad.toml");
    CHECK(e.line == 3);
    CHECK(e.field == "camera.colour");
    CHECK(std::string(e.what()).find("bad.toml:3") != std::string::npos);
  }
  SECTION("an unknown key in an object") {
    const SceneError e = error_of(
        "[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"sphere\"\nmaterial = \"m\"\ncenter = [0,0,0]\n"
        "radius = 1\nradiuss = 2\n");
    CHECK(e.line == 8);
    CHECK(e.field == "objects[0].radiuss");
  }
  SECTION("a wrong type") {
    const SceneError e = error_of("[camera]\nfov = \"wide\"\n");
    CHECK(e.line == 2);
    CHECK(e.field == "camera.fov");
  }
  SECTION("a missing field names the table's line") {
    const SceneError e = error_of("[materials.m]\ntype = \"diffuse\"\n\n[[objects]]\ntype = \"sphere\"\nmaterial = \"m\"\nradius = 1\n");
    CHECK(e.field == "objects[0].center");
    CHECK(e.line >= 4);
  }
  SECTION("an unknown material") {
    const SceneError e = error_of("[[objects]]\ntype = \"sphere\"\nmaterial = \"nope\"\n");
    CHECK(e.field == "objects[0].material");
    CHECK(e.line == 3);
  }
  SECTION("a TOML syntax error keeps its line") {
    const SceneError e = error_of("[scene]\nbackground = [1, 2\n");
    CHECK(e.line >= 2);
  }
  SECTION("an out-of-range triangle index") {
    const SceneError e = error_of("[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"mesh\"\nmaterial = \"m\"\n"
                                  "vertices = [[0,0,0],[1,0,0],[0,1,0]]\ntriangles = [[0,1,3]]\n");
    CHECK(e.field == "objects[0].triangles[0]");
  }
  SECTION("an aperture on a pinhole camera") {
    CHECK(error_of("[camera]\naperture = 0.1\n").field == "camera.aperture");
  }
}

TEST_CASE("load_scene: meshes from OBJ and height fields from images, paths relative to the scene") {
  const std::string dir = std::string(ISECT_TEST_DATA) + "/render";
  const Scene s = load_scene(dir + "/obj_and_image.toml");
  REQUIRE(s.objects.size() == 2);
  CHECK(s.objects[0].kind == ShapeKind::mesh);
  CHECK(s.objects[0].triangles.size() == 12 * 3);  // a cube
  CHECK(s.objects[1].kind == ShapeKind::heightfield);
  CHECK(s.objects[1].hf.nx == 7);
  CHECK(s.objects[1].hf.ny == 3);
  RenderOptions o;
  o.width = o.height = 8;
  CHECK(render(s, o).stats.primary_hits > 0);
}

TEST_CASE("parse_nff: SPD's neutral file format") {
  const char* nff =
      "# a comment\n"
      "v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle 45\nhither 0.01\nresolution 64 48\n"
      "b 0.1 0.2 0.3\n"
      "l 2 -3 5\nl -2 -3 5 1 1 1\n"
      "f 1 0.9 0.7 0.5 0.5 3.08 0 1\n"
      "s 0 0 0.5 0.5\n"
      "f 1 0.75 0.33 0.8 0 0 0 1\n"
      "p 4\n5 5 0\n-5 5 0\n-5 -5 0\n5 -5 0\n";
  const Scene s = parse_nff(nff, "t.nff");
  CHECK(s.width == 64);
  CHECK(s.height == 48);
  CHECK(s.lights.size() == 2);
  REQUIRE(s.objects.size() == 2);
  CHECK(s.objects[1].triangles.size() == 6);
  CHECK(s.materials[0].ks == 0.5);
  SECTION("errors name the line") {
    try {
      parse_nff("s 0 0 0 1\n", "e.nff");
      FAIL("accepted a sphere without a material");
    } catch (const SceneError& e) {
      CHECK(e.line == 1);
    }
    try {  // cones are read (tessellated), but not one whose base and apex coincide
      parse_nff("f 1 1 1 1 0 0 0 1\nc\n0 0 0 1\n0 0 0 0.5\n", "e.nff");
      FAIL("accepted a cone with coincident base and apex");
    } catch (const SceneError& e) {
      CHECK(e.line == 4);
      CHECK(e.field == "c");
    }
  }
}

TEST_CASE("builtin_scene: SPD balls has sum of 9^i spheres and the floor, every built-in loads") {
  CHECK(builtin_scene("balls", 1).objects.size() == 10 + 1);
  CHECK(builtin_scene("balls", 2).objects.size() == 91 + 1);
  const Scene b4 = load_scene("builtin:balls");
  CHECK(b4.objects.size() == 7381 + 1);
  int bad = 0;  // a child direction along z once normalised a zero cross product into NaNs
  for (const Object& o : b4.objects)
    if (o.kind == ShapeKind::sphere && !(std::isfinite(o.center.x) && std::isfinite(o.center.y) &&
                                         std::isfinite(o.center.z) && o.radius > 0))
      ++bad;
  CHECK(bad == 0);
  for (const std::string& n : builtin_names()) {
    const Scene s = load_scene("builtin:" + n);
    CHECK(!s.objects.empty());
  }
  const Scene m = builtin_scene("mount", 4);
  CHECK(m.objects[0].kind == ShapeKind::heightfield);
  CHECK(m.objects[0].hf.nx == 16);
  CHECK_THROWS_AS(load_scene("builtin:nope"), SceneError);
}

TEST_CASE("render: the built-in scenes render at a tiny size with hits and the effects they call for") {
  RenderOptions o;
  o.width = o.height = 12;
  o.threads = 2;
  o.light_samples = 2;
  for (const std::string& n : builtin_names()) {
    const Scene s = builtin_scene(n, n == "balls" ? 2 : (n == "mount" ? 4 : -1));
    const RenderResult r = render(s, o);
    INFO(n);
    CHECK(r.stats.primary_hits > 0);
    if (n == "dof") CHECK(r.plan.lens);
    if (n == "motion") CHECK(r.plan.time);
    if (n == "cornell") CHECK(r.plan.glossy);
    if (n == "softshadow") CHECK(r.plan.area_lights);
    if (n == "mount") CHECK(r.stats.refraction > 0);
    if (n == "balls") CHECK(r.stats.reflection > 0);
  }
}
