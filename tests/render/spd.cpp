// SPD statistics (Haines' Readme table) at full size, tagged hidden: it renders 512x512 (run it
// with test_render "[spd]").
#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>

#include "isect/render.hpp"

using namespace isect::render;

TEST_CASE("render: SPD balls at 512x512 under the SPD testing rules gives the Readme's ray counts within 10%",
          "[.][spd]") {
  const Scene s = builtin_scene("balls", 4);
  RenderOptions o;
  o.aa = PixelSampling::corners;  // rule 6: 513 x 513 eye rays at the pixel corners
  o.threads = 2;
  const RenderResult r = render(s, o);
  std::cout << stats_text(r);
  CHECK(r.width == 512);
  CHECK(r.stats.primary == 513ull * 513ull);
  // The Readme: eye hit rays 263169, reflect rays 175095, refract rays 0, shadow rays 954368;
  // "should all be within about 10%".
  CHECK(double(r.stats.primary_hits) == Approx(263169).epsilon(0.10));
  CHECK(double(r.stats.reflection) == Approx(175095).epsilon(0.10));
  CHECK(r.stats.refraction == 0);
  CHECK(double(r.stats.shadow) == Approx(954368).epsilon(0.10));
}
