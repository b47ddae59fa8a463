// The epsilon lab in the tracer: every secondary ray judged, the BVH's candidates against brute
// force, the leak scene's leaks where the pixels are wrong, the far scene never clean, every
// strategy usable, skip-self crossing spheres, scaling a scene by 2 changing nothing.
#include <catch2/catch.hpp>

#include <cstring>

#include "isect/render.hpp"
#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

namespace {
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}
}  // namespace

TEST_CASE("epsilon lab: the BVH's reference candidates give brute force's classes, pixel for pixel") {
  for (const char* name : {"cornell", "thin", "contact", "terrain"}) {
    for (Offset off : {Offset::none, Offset::rtg6, Offset::eps_ray}) {
      const Scene s = builtin_scene(name);
      RenderOptions o = tiny(20, 15);
      o.maps = true;
      o.max_depth = 3;
      o.offset = off;
      o.epsilon = 1e-2;
      const RenderResult bvh = render(s, o);
      o.brute_force_check = true;
      const RenderResult brute = render(s, o);
      INFO(name << " " << name_of(off) << "\n" << stats_text(bvh));
      CHECK(bvh.stats.check.all.total() == traced_secondary(bvh.stats));
      CHECK(bvh.stats.check.all.n == brute.stats.check.all.n);
      for (int k = 0; k < kRayClassCount; ++k) CHECK(same_bits(bvh.class_rate[std::size_t(k)], brute.class_rate[std::size_t(k)]));
    }
  }
}

TEST_CASE("epsilon lab: thin wall, eps-ray 1e-2 leaks where the floor is wrongly lit, rtg6 does not") {
  const Scene s = builtin_scene("thin");
  RenderOptions o = tiny(100, 75);
  o.maps = true;
  o.offset = Offset::eps_ray;
  o.epsilon = 1e-2;
  const RenderResult eps = render(s, o);
  o.offset = Offset::rtg6;
  const RenderResult r6 = render(s, o);
  INFO(stats_text(eps) << stats_text(r6));
  CHECK(count(eps.stats, "leak") > 100);
  CHECK(count(r6.stats, "leak") == 0);
  CHECK(r6.stats.check.all.failures() == 0);
  // The shadow leaks are light where the exact tracer sees shadow: those pixels are brighter than
  // rtg6's (which is right there: no failure). A pixel with one secondary ray is a diffuse surface
  // under the one point light: its leak is a shadow leak (the pane's pixels leak refracted rays).
  int brighter = 0, leaky = 0;
  for (std::size_t i = 0; i < eps.secondary.size(); ++i) {
    if (!(eps.class_rate[3][i] > 0) || eps.secondary[i] != 1) continue;
    ++leaky;
    const float a = eps.rgb[3 * i] + eps.rgb[3 * i + 1] + eps.rgb[3 * i + 2];
    const float b = r6.rgb[3 * i] + r6.rgb[3 * i + 1] + r6.rgb[3 * i + 2];
    brighter += a > b * 1.05f;
  }
  CHECK(leaky > 20);
  CHECK(brighter == leaky);
}

TEST_CASE("epsilon lab: the far scene in f32 warns and is never clean, whatever the strategy") {
  const Scene s = builtin_scene("far");
  for (Offset off : isect::kOffsetStrategies) {
    RenderOptions o = tiny(48, 36);
    o.maps = true;
    o.offset = off;
    o.epsilon = 1e-2;
    const RenderResult r = render(s, o);
    INFO(name_of(off) << "\n" << stats_text(r));
    CHECK_FALSE(r.precision.resolved);
    CHECK(r.precision.warning.find("f32") != std::string::npos);
    CHECK(r.precision.ulp == 1.0);  // a float ULP at 1e7
    CHECK(r.stats.check.all.failures() + count(r.stats, "undecided") > 0);
  }
  // f64 resolves it.
  RenderOptions o = tiny(16, 12);
  o.f64 = true;
  CHECK(render(s, o).precision.resolved);
}

TEST_CASE("epsilon lab: every strategy judges every secondary ray, undecided reasons add up") {
  for (const char* name : {"cornell", "contact", "grazing"})
    for (Offset off : isect::kOffsetStrategies) {
      RenderOptions o = tiny(16, 12);
      o.maps = true;
      o.offset = off;
      o.epsilon = 1e-3;
      const RenderResult r = render(builtin_scene(name), o);
      INFO(name << " " << name_of(off));
      CHECK(r.stats.check.all.total() == traced_secondary(r.stats));
      std::uint64_t by_ray = 0, by_prim = 0, reasons = 0;
      for (const ClassCounts& c : r.stats.check.by_ray) by_ray += c.total();
      for (const ClassCounts& c : r.stats.check.by_prim) by_prim += c.total();
      for (std::uint64_t n : r.stats.check.undecided) reasons += n;
      CHECK(by_ray == r.stats.check.all.total());
      CHECK(by_prim == r.stats.check.all.total());
      CHECK(reasons == count(r.stats, "undecided"));
    }
}

TEST_CASE("epsilon lab: skip-self crosses the glass sphere (no self-hit), none does not") {
  const Scene s = builtin_scene("contact");
  RenderOptions o = tiny(64, 48);
  o.maps = true;
  o.offset = Offset::skip_self;
  const RenderResult sk = render(s, o);
  o.offset = Offset::none;
  const RenderResult none = render(s, o);
  INFO(stats_text(sk) << stats_text(none));
  CHECK(sk.stats.refraction > 100);
  CHECK(count(sk.stats, "self_hit") == 0);
  CHECK(sk.stats.check.by_ray[2].n[0] > sk.stats.check.by_ray[2].total() * 99 / 100);  // refraction ok
  CHECK(count(none.stats, "self_hit") > 100);
}

TEST_CASE("transform_scene: scaling by 2 and moving by a float-exact step changes no bit (offset none, f64)") {
  for (const char* name : {"contact", "thin"}) {
    const Scene s = builtin_scene(name);
    RenderOptions o = tiny(24, 18);
    o.offset = Offset::none;
    o.f64 = true;
    const RenderResult a = render(s, o);
    Scene t = s;
    transform_scene(t, 2.0, dvec3(0.0));
    const RenderResult b = render(t, o);
    INFO(name);
    CHECK(same_bits(a.rgb, b.rgb));
  }
  Scene s = builtin_scene("contact");
  CHECK_THROWS_AS(transform_scene(s, 0.0, dvec3(0.0)), std::invalid_argument);
  CHECK_THROWS_AS(transform_scene(s, 1.0, dvec3(0, std::nan(""), 0)), std::invalid_argument);
}

TEST_CASE("render options that cannot apply or are out of range are refused with a reason") {
  const Scene s = builtin_scene("thin");
  RenderOptions o = tiny(8, 8);
  o.epsilon = -1;
  CHECK_THROWS_WITH(render(s, o), Catch::Contains("--epsilon"));
  o.epsilon = std::nan("");
  CHECK_THROWS_WITH(render(s, o), Catch::Contains("--epsilon"));
  o.epsilon = HUGE_VAL;
  CHECK_THROWS_WITH(render(s, o), Catch::Contains("--epsilon"));
  o.epsilon = 1e-4;
  o.light_samples = 0;
  CHECK_THROWS_WITH(render(s, o), Catch::Contains("--light-samples"));
  o.light_samples = 1;
  o.threads = 1 << 30;
  CHECK_THROWS_WITH(render(s, o), Catch::Contains("--threads"));
}
