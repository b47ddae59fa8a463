// Ray and sample counts: only the effects a scene calls for are simulated, exactly.
#include <catch2/catch.hpp>

#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

TEST_CASE("render: a pinhole static scene with a point light and none AA casts one ray per pixel and one shadow ray per hit") {
  const Scene s = wall();
  const RenderResult r = render(s, tiny(8, 6));
  CHECK(r.stats.primary == 48);
  CHECK(r.stats.primary_hits == 48);
  CHECK(r.stats.shadow == 48);
  CHECK(r.stats.reflection == 0);
  CHECK(r.stats.refraction == 0);
  CHECK(r.stats.glossy == 0);
  CHECK(r.stats.lens_samples == 0);
  CHECK(r.stats.time_samples == 0);
  CHECK(r.stats.light_samples == 0);
  CHECK(r.stats.glossy_samples == 0);
  CHECK_FALSE(r.plan.lens);
  CHECK_FALSE(r.plan.time);
  for (float n : r.spp) CHECK(n == 1.f);
}

TEST_CASE("render: pixel samples, area-light samples, lens and time samples are counted exactly per effect") {
  Scene s = wall();
  RenderOptions o = tiny(6, 4);
  o.aa = PixelSampling::stratified;
  o.spp = 4;
  SECTION("stratified 4 spp, point light") {
    const RenderResult r = render(s, o);
    CHECK(r.stats.primary == 96);
    CHECK(r.stats.shadow == 96);
    CHECK(r.stats.lens_samples == 0);
    CHECK(r.stats.time_samples == 0);
  }
  // Area lights are visible: they sit behind the camera (z > 5) so that every eye ray still hits the wall.
  SECTION("plus a rectangle light with 9 samples: 1 + 9 shadow rays per shading point") {
    Light a;
    a.kind = LightKind::rect;
    a.position = {-0.5, -0.5, 6};
    a.edge1 = {1, 0, 0};
    a.edge2 = {0, 1, 0};
    s.lights.push_back(a);
    o.light_samples = 9;
    for (LightSampling ls : {LightSampling::regular, LightSampling::random, LightSampling::stratified}) {
      o.light_sampling = ls;
      const RenderResult r = render(s, o);
      CHECK(r.plan.area_lights);
      CHECK(r.stats.primary == 96);
      CHECK(r.stats.shadow == 96 * 10);
      CHECK(r.stats.light_samples == 96 * 9);
    }
  }
  SECTION("disc and sphere lights take light_samples shadow rays too") {
    Light d;
    d.kind = LightKind::disc;
    d.position = {0, 0, 6};
    d.normal = {0, 0, -1};
    d.radius = 0.5;
    Light sp;
    sp.kind = LightKind::sphere;
    sp.position = {1, 1, 7};
    sp.radius = 0.3;
    s.lights = {d, sp};
    o.light_samples = 4;
    const RenderResult r = render(s, o);
    CHECK(r.stats.shadow == 96 * 8);
  }
  SECTION("a thin lens takes one lens sample per eye ray, nothing else changes") {
    s.camera.thin_lens = true;
    s.camera.aperture = 0.2;
    const RenderResult r = render(s, o);
    CHECK(r.plan.lens);
    CHECK(r.stats.lens_samples == 96);
    CHECK(r.stats.time_samples == 0);
    CHECK(r.stats.shadow == 96);
  }
  SECTION("a thin lens with zero aperture is a pinhole: no lens samples") {
    s.camera.thin_lens = true;
    s.camera.aperture = 0;
    CHECK(render(s, o).stats.lens_samples == 0);
  }
  SECTION("motion inside an open shutter takes one time sample per eye ray") {
    s.shutter_open = 0;
    s.shutter_close = 1;
    s.objects.push_back(ball({0, 0, 1}, 0.2, 0));
    s.objects.back().velocity = {0.1, 0, 0};
    const RenderResult r = render(s, o);
    CHECK(r.plan.time);
    CHECK(r.stats.time_samples == 96);
    CHECK(r.stats.lens_samples == 0);
  }
  SECTION("a velocity without a shutter interval is a static scene") {
    s.objects[0].velocity = {0.1, 0, 0};
    CHECK(render(s, o).stats.time_samples == 0);
  }
}

TEST_CASE("render: regular and random pixel sampling take spp eye rays per pixel, none takes one") {
  const Scene s = wall();
  RenderOptions o = tiny(5, 3);
  o.spp = 6;
  for (PixelSampling p : {PixelSampling::regular, PixelSampling::random, PixelSampling::stratified}) {
    o.aa = p;
    const RenderResult r = render(s, o);
    CHECK(r.stats.primary == 15 * 6);
    for (float n : r.spp) CHECK(n == 6.f);
  }
  o.aa = PixelSampling::none;
  CHECK(render(s, o).stats.primary == 15);
  o.aa = PixelSampling::corners;  // SPD rule 6: (W+1)(H+1) corner rays
  CHECK(render(s, o).stats.primary == 6 * 4);
}

TEST_CASE("render: a mirror casts one reflection ray per hit and no shadow ray, glossy rays only with glossy materials") {
  SECTION("mirror") {
    const RenderResult r = render(wall(MaterialKind::mirror), tiny());
    CHECK(r.stats.reflection == 64);
    CHECK(r.stats.shadow == 0);
    CHECK(r.stats.glossy == 0);
    CHECK_FALSE(r.plan.glossy);
  }
  SECTION("phong: glossy_samples lobe samples per hit, a ray for each one above the surface") {
    RenderOptions o = tiny();
    o.glossy_samples = 4;
    const RenderResult r = render(wall(MaterialKind::phong), o);
    CHECK(r.plan.glossy);
    CHECK(r.stats.glossy_samples == 64 * 4);
    CHECK(r.stats.glossy <= r.stats.glossy_samples);
    CHECK(r.stats.glossy > 64 * 3);  // exponent 20 around a near-normal mirror direction
    CHECK(r.stats.reflection == 0);
    CHECK(r.stats.shadow == 64);
  }
  SECTION("diffuse: none") {
    const RenderResult r = render(wall(), tiny());
    CHECK(r.stats.glossy_samples == 0);
    CHECK(r.stats.reflection == 0);
  }
}

TEST_CASE("render: a dielectric sphere spawns reflection and refraction rays up to the depth limit") {
  Scene s = wall();
  Material g;
  g.kind = MaterialKind::dielectric;
  g.ior = 1.5;
  s.materials.push_back(g);
  s.objects.clear();
  s.objects.push_back(ball({0, 0, 0}, 1.0, 1));
  RenderOptions o = tiny(16, 16);
  o.max_depth = 2;
  const RenderResult r = render(s, o);
  // Depth 2: every eye hit spawns exactly one reflection and one refraction (no TIR entering glass).
  CHECK(r.stats.primary_hits > 0);
  CHECK(r.stats.reflection == r.stats.primary_hits);
  CHECK(r.stats.refraction == r.stats.primary_hits);
  CHECK(r.stats.shadow == 0);
  o.max_depth = 1;
  const RenderResult r1 = render(s, o);
  CHECK(r1.stats.reflection == 0);
  CHECK(r1.stats.refraction == 0);
}

TEST_CASE("render: primary-only mode casts eye rays only") {
  RenderOptions o = tiny();
  o.primary_only = true;
  const RenderResult r = render(wall(MaterialKind::mirror), o);
  CHECK(r.stats.primary == 64);
  CHECK(r.stats.total_rays() == 64);
}
