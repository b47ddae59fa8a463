// SPD statistics at full size: Haines' Readme table is the independent reference (his program's
// counts for the same scene and testing rules). Hidden from ctest because it renders 512x512 (about
// 5 s in the release build on 2 cores, several times that under the sanitizers): run by
// scripts/slow-tests.sh, before a release (README, "Tests").
#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>

#include "isect/render.hpp"

using namespace isect::render;

TEST_CASE("render: SPD balls at 512x512 under the SPD testing rules gives the Readme's ray counts within 10% "
          "(slow: 512x512, scripts/slow-tests.sh)",
          "[.slow][spd]") {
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
