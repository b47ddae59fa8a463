// Images and ray counts against independent references: every expected pixel comes from closed-form
// geometry computed here (the eye ray of CameraModel, its exact intersection with the plane or the
// sphere, the Lambert term of docs/scene-format.md, shadows from the exact distance of the shadow
// segment to the sphere), and every expected count from the same per-pixel geometry.
//
// Tolerances. The renderer computes the geometry in float (or double) from the double scene and
// stores the image as float. Its hit point is off the exact one by a few float ulps of the
// coordinates (|p| <= 3 here: about 1e-6 absolute); the shading terms cos/d^2 and cos change by at
// most about 3|dp|/d relative for d >= 1, i.e. below 1e-5: pixels are compared to 1e-5 relative
// (f32; 1e-6 for f64, where the float image is the limit). Pixels whose decision the rounding of
// the geometry could turn (a shadow segment, an eye ray or a light direction within 1e-4 of
// tangent: a hundred times the geometry's error) are left out, and the tests check that they are
// few.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>

#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

namespace {

constexpr double kMargin = 1e-4;  // geometric margin of the decisions left out (see above)

// The nearest t > 0 where the ray o + t d (d unit) meets the sphere, or -1; `grazing` when the ray
// passes within kMargin of the sphere's silhouette.
double sphere_t(const dvec3& o, const dvec3& d, const dvec3& c, double r, bool& grazing) {
  const dvec3 f = o - c;
  const double b = glm::dot(f, d);
  const double dist = glm::length(f - b * d);  // distance of the centre from the ray's line
  grazing = std::fabs(dist - r) < kMargin;
  if (dist > r) return -1;
  const double h = std::sqrt(r * r - dist * dist);
  const double t = -b - h;
  return t > 0 ? t : -1;
}

// The distance of c from the segment p -> q.
double segment_distance(const dvec3& p, const dvec3& q, const dvec3& c) {
  const dvec3 e = q - p;
  const double s = std::clamp(glm::dot(c - p, e) / glm::dot(e, e), 0.0, 1.0);
  return glm::length(p + s * e - c);
}

// A diffuse plane z = 0 (a large square), a diffuse sphere above it, a camera looking down.
struct PlaneSphere {
  dvec3 plane_color{0.7, 0.6, 0.5}, ball_color{0.3, 0.5, 0.8};
  double plane_kd = 1.0, ball_kd = 0.9;
  dvec3 c{0.3, -0.2, 0.8};
  double r = 0.5;
  dvec3 ambient{0.02, 0.03, 0.04};
  Scene scene() const {
    Scene s;
    s.camera.from = {0.2, 0.1, 6};
    s.camera.at = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.camera.fov_deg = 40;
    Material pm, bm;
    pm.color = plane_color;
    pm.kd = plane_kd;
    bm.color = ball_color;
    bm.kd = ball_kd;
    s.materials = {pm, bm};
    s.objects.push_back(quad({-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}, 0));
    s.objects.push_back(ball(c, r, 1));
    s.ambient = ambient;
    s.background = {1, 0, 1};  // never seen: the plane fills the view
    return s;
  }
};

// What an eye ray sees: the surface point, its outward normal, its material's colour and kd;
// `ambiguous` when the ray grazes the sphere.
struct Seen {
  dvec3 p, n, color;
  double kd = 0;
  bool ambiguous = false;
};
Seen see(const PlaneSphere& g, const dvec3& o, const dvec3& d) {
  Seen s;
  const double ts = sphere_t(o, d, g.c, g.r, s.ambiguous);
  const double tp = -o.z / d.z;
  if (ts > 0 && ts < tp) {
    s.p = o + ts * d;
    s.n = (s.p - g.c) / g.r;
    s.color = g.ball_color;
    s.kd = g.ball_kd;
  } else {
    s.p = o + tp * d;
    s.n = {0, 0, 1};
    s.color = g.plane_color;
    s.kd = g.plane_kd;
  }
  return s;
}

// One light sample y seen from the surface point: its cosine and whether the sphere occludes it;
// `ambiguous` when either is within kMargin of the decision.
struct Sample {
  double cos = 0;
  bool visible = true, ambiguous = false;
};
Sample light_sample(const PlaneSphere& g, const Seen& s, const dvec3& y) {
  Sample k;
  const dvec3 ld = y - s.p;
  k.cos = glm::dot(s.n, ld) / glm::length(ld);
  k.ambiguous = std::fabs(k.cos) < kMargin;
  const bool on_ball = glm::length(s.p - g.c) < g.r + 1e-9;  // the sphere cannot shadow its own lit side
  if (!on_ball) {
    const double dist = segment_distance(s.p, y, g.c);
    k.visible = dist > g.r;
    k.ambiguous = k.ambiguous || std::fabs(dist - g.r) < kMargin;
  }
  return k;
}

struct Compared {
  int compared = 0, left_out = 0, shadowed = 0, lit = 0;
};

// Every pixel against the closed form; expected(x, y, seen) gives the colour or false to leave it out.
template <class Expected>
Compared compare_image(const Scene& s, const RenderResult& r, double rel, Expected expected) {
  Compared c;
  const CameraModel cam(s.camera, r.width, r.height);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      dvec3 o, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, o, d);
      d = glm::normalize(d);
      dvec3 want;
      int kind = 0;  // 1 lit, 2 in shadow
      if (!expected(o, d, want, kind)) {
        ++c.left_out;
        continue;
      }
      ++c.compared;
      c.lit += kind == 1;
      c.shadowed += kind == 2;
      for (int ch = 0; ch < 3; ++ch) {
        const double got = r.rgb[std::size_t(3 * (y * r.width + x) + ch)];
        INFO("pixel " << x << "," << y << " channel " << ch << ": rendered " << got << ", closed form " << want[ch]);
        REQUIRE(std::fabs(got - want[ch]) <= rel * std::fabs(want[ch]) + 1e-7);
      }
    }
  return c;
}

}  // namespace

TEST_CASE("render: a Lambert plane and sphere under a point light, shadow included, equal the closed form",
          "[render][closed-form]") {
  const PlaneSphere g;
  Scene s = g.scene();
  Light l;
  l.position = {1.5, 1.0, 4};
  l.color = {10, 9, 8};
  l.inverse_square = true;
  s.lights.push_back(l);
  auto expected = [&](const dvec3& o, const dvec3& d, dvec3& want, int& kind) {
    const Seen v = see(g, o, d);
    if (v.ambiguous) return false;
    const Sample k = light_sample(g, v, l.position);
    if (k.ambiguous) return false;
    want = g.ambient * v.color;
    kind = 2;
    if (k.cos > 0 && k.visible) {
      const double d2 = glm::dot(l.position - v.p, l.position - v.p);
      want += v.kd * v.color * k.cos * l.color / d2;
      kind = 1;
    }
    return true;
  };
  for (const bool f64 : {false, true}) {
    INFO((f64 ? "f64" : "f32"));
    RenderOptions o = tiny(48, 48);
    o.f64 = f64;
    const RenderResult r = render(s, o);
    const Compared c = compare_image(s, r, f64 ? 1e-6 : 1e-5, expected);
    INFO(c.compared << " pixels compared (" << c.lit << " lit, " << c.shadowed << " unlit), " << c.left_out
                    << " left out");
    CHECK(c.left_out < 48 * 48 / 50);
    CHECK(c.shadowed > 50);  // the sphere's shadow on the plane and its own dark side
    CHECK(c.lit > 1000);
  }
}

TEST_CASE("render: ray counts of the plane-and-sphere scene equal the counts from its geometry",
          "[render][closed-form]") {
  const PlaneSphere g;
  Scene s = g.scene();
  Light l;
  l.position = {1.5, 1.0, 4};
  l.inverse_square = true;
  s.lights.push_back(l);
  const int W = 40, H = 30;
  RenderOptions o = tiny(W, H);
  const RenderResult r = render(s, o);
  // One eye ray per pixel centre (aa none), each hits the plane or the sphere; one shadow ray per
  // hit whose surface faces the light (cos > 0, SPD rule 10), diffuse materials: nothing else.
  const CameraModel cam(s.camera, W, H);
  std::uint64_t facing_lo = 0, facing_hi = 0;  // cos > margin; cos > -margin (the rounding may turn the rest)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      dvec3 eo, d;
      cam.ray(x + 0.5, y + 0.5, 0, 0, eo, d);
      const Seen v = see(g, eo, glm::normalize(d));
      const dvec3 ld = l.position - v.p;
      const double cos = glm::dot(v.n, ld) / glm::length(ld);
      facing_lo += cos > kMargin;
      facing_hi += cos > -kMargin;
    }
  CHECK(r.stats.primary == std::uint64_t(W * H));
  CHECK(r.stats.primary_hits == std::uint64_t(W * H));
  CHECK(r.stats.shadow >= facing_lo);
  CHECK(r.stats.shadow <= facing_hi);
  CHECK(facing_hi - facing_lo <= 2);  // the count is pinned, not just bracketed
  CHECK(facing_lo < std::uint64_t(W * H));  // some of the sphere faces away: the rule is exercised
  CHECK(r.stats.reflection == 0);
  CHECK(r.stats.refraction == 0);
  CHECK(r.stats.glossy == 0);
  CHECK(r.stats.pixel_samples == std::uint64_t(W * H));  // the one centre sample per pixel
  CHECK(r.stats.lens_samples + r.stats.time_samples + r.stats.light_samples == 0);  // no lens, motion, area light
}

TEST_CASE("render: the soft shadow of a sphere under a rectangular light, regular light samples, equals the closed form",
          "[render][closed-form]") {
  // Regular light sampling puts the n samples at the centres of an nx x ny grid of the rectangle
  // (square_sample, strata_grid: 16 -> 4 x 4); a rectangle light adds kd color cos light_color per
  // visible sample, averaged over the n samples (no fall-off: docs/scene-format.md).
  const PlaneSphere g;
  Scene s = g.scene();
  Light l;
  l.kind = LightKind::rect;
  l.position = {2.3, -0.4, 2.5};  // outside the view: eye rays never see the light itself
  l.edge1 = {0.7, 0, 0};
  l.edge2 = {0, 0.8, 0};
  l.color = {0.9, 1.0, 1.1};
  s.lights.push_back(l);
  const int n = 16, nx = 4, ny = 4;
  auto expected = [&](const dvec3& o, const dvec3& d, dvec3& want, int& kind) {
    const Seen v = see(g, o, d);
    if (v.ambiguous) return false;
    dvec3 acc(0.0);
    int visible = 0;
    for (int k = 0; k < n; ++k) {
      const double u = (k % nx + 0.5) / nx, w = (k / nx + 0.5) / ny;
      const dvec3 y = l.position + u * l.edge1 + w * l.edge2;
      const Sample sm = light_sample(g, v, y);
      if (sm.ambiguous) return false;
      if (sm.cos > 0 && sm.visible) {
        acc += v.kd * v.color * sm.cos * l.color;
        ++visible;
      }
    }
    want = g.ambient * v.color + acc / double(n);
    kind = visible == n ? 1 : 2;
    return true;
  };
  RenderOptions o = tiny(48, 48);
  o.light_sampling = LightSampling::regular;
  o.light_samples = n;
  const RenderResult r = render(s, o);
  REQUIRE(r.plan.area_lights);
  const Compared c = compare_image(s, r, 1e-5, expected);
  INFO(c.compared << " pixels compared (" << c.lit << " fully lit, " << c.shadowed << " in (part) shadow), "
                  << c.left_out << " left out");
  CHECK(c.left_out < 48 * 48 / 20);
  CHECK(c.shadowed > 200);  // umbra, penumbra and the sphere's dark side
  CHECK(c.lit > 1000);
  // n light samples per shading point (every eye ray hits a diffuse surface), and a shadow ray for
  // each sample the surface faces.
  CHECK(r.stats.light_samples == std::uint64_t(n) * 48 * 48);
  CHECK(r.stats.shadow <= r.stats.light_samples);
}
