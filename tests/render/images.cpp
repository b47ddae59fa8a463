// Image properties: determinism across thread counts, the focal plane, adaptive sampling,
// self-hit maps. (Images against closed-form references: closed_form.cpp.)
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>


#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

static bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST_CASE("render: images are bit-identical for any thread count, with every effect on") {
  Scene s = builtin_scene("cornell");
  s.camera.thin_lens = true;
  s.camera.aperture = 0.02;
  s.shutter_close = 1;
  s.objects[5].velocity = {0.05, 0, 0};
  RenderOptions o = tiny(24, 24);
  o.aa = PixelSampling::stratified;
  o.spp = 4;
  o.light_samples = 4;
  o.seed = 7;
  o.maps = true;
  o.tile = 5;  // many small tiles: a different schedule per thread count
  o.threads = 1;
  const RenderResult a = render(s, o);
  o.threads = 3;
  const RenderResult b = render(s, o);
  o.threads = 2;
  o.tile = 16;
  const RenderResult c = render(s, o);
  CHECK(a.plan.lens);
  CHECK(a.plan.time);
  CHECK(a.plan.glossy);
  CHECK(same_bits(a.rgb, b.rgb));
  CHECK(same_bits(a.rgb, c.rgb));
  for (int k = 0; k < kRayClassCount; ++k) CHECK(same_bits(a.class_rate[std::size_t(k)], b.class_rate[std::size_t(k)]));
  CHECK(a.stats.check.all.n == c.stats.check.all.n);
  CHECK(a.stats.total_rays() == b.stats.total_rays());
  CHECK(a.stats.tests == c.stats.tests);
  SECTION("adaptive and corners too") {
    for (PixelSampling p : {PixelSampling::adaptive, PixelSampling::corners}) {
      o.aa = p;
      o.threads = 1;
      const RenderResult x = render(s, o);
      o.threads = 3;
      const RenderResult y = render(s, o);
      CHECK(same_bits(x.rgb, y.rgb));
      CHECK(same_bits(x.spp, y.spp));
    }
  }
  SECTION("a different seed changes the noise") {
    o.seed = 8;
    CHECK_FALSE(same_bits(a.rgb, render(s, o).rgb));
  }
}

TEST_CASE("render: adding an effect does not change the noise of another") {
  // The area-light stream is keyed by (seed, pixel, sample, effect, path): switching the lens on
  // with a zero-size effect on the image (aperture tiny) leaves the light samples the same, so the
  // soft shadow is unchanged up to the (tiny) lens displacement.
  Scene s = builtin_scene("softshadow");
  RenderOptions o = tiny(16, 16);
  o.light_samples = 4;
  o.light_sampling = LightSampling::random;
  const RenderResult a = render(s, o);
  s.camera.thin_lens = true;
  s.camera.aperture = 1e-9;
  const RenderResult b = render(s, o);
  REQUIRE(b.plan.lens);
  double maxd = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) maxd = std::max(maxd, double(std::fabs(a.rgb[i] - b.rgb[i])));
  CHECK(maxd < 1e-3);
}

TEST_CASE("render: a point on the focal plane stays sharp under a wide aperture") {
  Scene s = half_plane(8, 16);
  RenderOptions o = tiny(16, 16);
  o.aa = PixelSampling::stratified;
  o.spp = 16;
  const RenderResult pin = render(s, o);
  s.camera.thin_lens = true;
  s.camera.aperture = 1.0;  // very wide: lens points up to 1 unit from the eye, object at 5
  s.camera.focus_distance = 5;
  const RenderResult focused = render(s, o);
  s.camera.focus_distance = 2.5;
  const RenderResult blurred = render(s, o);
  double d_focus = 0, d_blur = 0;
  for (std::size_t i = 0; i < pin.rgb.size(); ++i) {
    d_focus = std::max(d_focus, double(std::fabs(pin.rgb[i] - focused.rgb[i])));
    d_blur = std::max(d_blur, double(std::fabs(pin.rgb[i] - blurred.rgb[i])));
  }
  CHECK(focused.stats.lens_samples == 16 * 16 * 16);
  CHECK(d_focus < 1e-5);  // every lens ray of a sample meets at the same point of the plane
  CHECK(d_blur > 0.2);    // out of focus the edge spreads over neighbouring pixels
}

TEST_CASE("render: adaptive sampling spends more rays on edges than on flat regions") {
  const Scene s = half_plane(8, 16);
  RenderOptions o = tiny(16, 16);
  o.aa = PixelSampling::adaptive;
  o.adaptive_depth = 2;
  const RenderResult r = render(s, o);
  // Columns 7 and 8 touch the edge at x = 0 (pixel boundary 8): their corner samples differ.
  double edge = 0, flat = 0;
  int ne = 0, nf = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const float n = r.spp[std::size_t(y) * 16 + x];
      if (x == 7 || x == 8) { edge += n; ++ne; }
      else if (x < 6 || x > 9) { flat += n; ++nf; }
    }
  CHECK(flat / nf == Approx(4.0));  // flat: the four corners only
  CHECK(edge / ne > 6.0);           // edges: subdivided
  // The map counts the samples each pixel uses; shared corners and edge points are traced once,
  // so the rays are fewer than the map's sum (the exact count: "adaptive: ... traced once").
  double sum = 0;
  for (float n : r.spp) sum += n;
  CHECK(double(r.stats.primary) < sum);
  CHECK(r.stats.primary >= 17u * 17u);
}

TEST_CASE("render: none offsets show self-hits on a sphere and rtg6 none on the same scene") {
  Scene s;
  s.camera.from = {3, 4, 20};
  s.camera.at = {3, 4, 10};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 30;
  Material mirror;
  mirror.kind = MaterialKind::mirror;
  Material diffuse;
  s.materials = {mirror, diffuse};
  s.objects.push_back(ball({3, 4, 10}, 1.7, 0));     // reflection rays leave it outward
  s.objects.push_back(ball({5.2, 6.1, 10.5}, 0.6, 1)); // shadow rays leave this one
  Light l;
  l.position = {8, 9, 16};
  s.lights.push_back(l);
  RenderOptions o = tiny(32, 32);
  o.maps = true;
  o.max_depth = 2;
  o.offset = Offset::none;
  const RenderResult none = render(s, o);
  o.offset = Offset::rtg6;
  const RenderResult rtg6 = render(s, o);
  INFO(stats_text(none));
  INFO(stats_text(rtg6));
  REQUIRE(none.stats.reflection > 100);
  REQUIRE(none.stats.shadow > 20);
  CHECK(none.stats.check.all.total() == traced_secondary(none.stats));
  CHECK(count(none.stats, "self_hit") > none.stats.reflection / 20);  // a measurable fraction
  CHECK(count(none.stats, "acne") > 0);
  CHECK(rtg6.stats.check.all.total() == traced_secondary(rtg6.stats));
  CHECK(count(rtg6.stats, "self_hit") == 0);
  CHECK(count(rtg6.stats, "acne") == 0);
  // The per-pixel map agrees with the totals.
  float mx = 0;
  for (float v : none.class_rate[1]) mx = std::max(mx, v);
  CHECK(mx > 0);
  for (float v : rtg6.class_rate[1]) CHECK(v == 0.f);
  SECTION("eps-normal with a sensible epsilon removes them too; f64 with none still self-hits") {
    o.offset = Offset::eps_normal;
    o.epsilon = 1e-3;
    CHECK(count(render(s, o).stats, "self_hit") == 0);
    o.offset = Offset::none;
    o.f64 = true;
    CHECK(count(render(s, o).stats, "self_hit") > 0);
  }
}

TEST_CASE("render: primary-only tiles (hits first, colours after) give the per-pixel path's image") {
  // aa none takes the tile passes; aa regular with one sample traces the same centre ray per pixel
  // through eye_sample. The same image bits and counts, for f32 and f64, one and two threads, and
  // an image size that leaves partial tiles and rows.
  const Scene s = builtin_scene("balls", 1);
  for (const bool f64 : {false, true})
    for (const int threads : {1, 2}) {
      RenderOptions o;
      o.width = 83;
      o.height = 37;
      o.threads = threads;
      o.f64 = f64;
      o.primary_only = true;
      o.aa = PixelSampling::none;
      const RenderResult a = render(s, o);
      o.aa = PixelSampling::regular;
      o.spp = 1;
      const RenderResult b = render(s, o);
      CHECK(same_bits(a.rgb, b.rgb));
      CHECK(same_bits(a.spp, b.spp));
      CHECK(a.stats.primary == b.stats.primary);
      CHECK(a.stats.primary_hits == b.stats.primary_hits);
      CHECK(a.stats.primary_hits > a.stats.primary / 2);  // not vacuous: most pixels hit
      CHECK(a.stats.bvh_nodes == b.stats.bvh_nodes);
    }
}
