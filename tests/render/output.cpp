// Output files: EXR with metadata, PNG, the self-hit/acne maps, the statistics JSON.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json.hpp>

#include "render/scenes.hpp"

using namespace isect::render;
using namespace isect::render::test;

TEST_CASE("write_exr / write_png / write_maps / stats_json: files with the metadata, channels and counts") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("isect_render_output_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Scene s = wall();
  s.objects.push_back(ball({0, 0, 1}, 0.5, 0));
  RenderOptions o = tiny(16, 12);
  o.maps = true;
  o.offset = Offset::none;
  o.seed = 99;
  const RenderResult r = render(s, o);
  write_exr(r, (dir / "a.exr").string(), "test:wall", o);
  write_png(r, (dir / "a.png").string());
  write_maps(r, (dir / "maps").string(), "test:wall", o);

  OIIO::ImageBuf exr((dir / "a.exr").string());
  REQUIRE(exr.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  const OIIO::ImageSpec& sp = exr.spec();
  CHECK(sp.width == 16);
  CHECK(sp.height == 12);
  CHECK(sp.nchannels == 3);
  CHECK(sp.format == OIIO::TypeDesc::FLOAT);
  CHECK(sp.get_string_attribute("isect:scene") == "test:wall");
  CHECK(sp.get_string_attribute("isect:offset") == "none");
  CHECK(sp.get_string_attribute("isect:seed") == "99");
  CHECK(sp.get_string_attribute("isect:methods").find("triangle=") != std::string::npos);
  CHECK(sp.get_string_attribute("isect:times").find("trace") != std::string::npos);
  float px[3];
  exr.getpixel(3, 4, px, 3);
  CHECK(px[0] == r.rgb[3 * (4 * 16 + 3)]);  // linear float, bit for bit

  OIIO::ImageBuf png((dir / "a.png").string());
  REQUIRE(png.read());
  CHECK(png.spec().width == 16);

  OIIO::ImageBuf maps((dir / "maps" / "maps.exr").string());
  REQUIRE(maps.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  // A channel per class, the secondary-ray count and spp, sorted by name (EXR's order).
  const std::vector<std::string> want = {"acne", "false_occlusion", "leak", "ok", "secondary_rays",
                                         "self_hit", "spp", "undecided", "wrong_hit"};
  REQUIRE(maps.spec().nchannels == int(want.size()));
  for (std::size_t c = 0; c < want.size(); ++c) CHECK(maps.spec().channelnames[c] == want[c]);
  CHECK(maps.spec().get_string_attribute("isect:offset") == "none");
  CHECK(maps.spec().get_string_attribute("isect:epsilon").empty());  // none takes no epsilon
  double acne = 0, sum = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      float v[9];
      maps.getpixel(x, y, v, 9);
      const std::size_t i = std::size_t(y) * 16 + x;
      CHECK(v[0] == r.class_rate[2][i]);  // acne
      CHECK(v[5] == r.class_rate[1][i]);  // self_hit
      CHECK(v[4] == r.secondary[i]);
      acne += v[0];
      if (v[4] > 0) sum += v[0] + v[1] + v[2] + v[3] + v[5] + v[7] + v[8];
    }
  CHECK(acne > 0);  // offset none on a triangle and a sphere: shadow acne somewhere
  // The classes of a pixel sum to 1 wherever it sent secondary rays.
  std::size_t with = 0;
  for (float n : r.secondary) with += n > 0;
  CHECK(sum == Approx(double(with)).epsilon(1e-5));
  OIIO::ImageBuf legend((dir / "maps" / "acne.png").string());
  REQUIRE(legend.read());
  CHECK(legend.spec().height > 12);  // the legend strip below the map
  CHECK(legend.spec().get_string_attribute("isect:map_scale") == "linear 0..1");
  for (const char* c : {"self_hit", "leak", "false_occlusion", "wrong_hit", "undecided"})
    CHECK(std::filesystem::exists(dir / "maps" / (std::string(c) + ".png")));

  const auto j = nlohmann::json::parse(stats_json(r, "test:wall", o));
  CHECK(j["rays"]["primary"] == r.stats.primary);
  CHECK(j["rays"]["shadow"] == r.stats.shadow);
  CHECK(j["check"]["all"]["acne"]["count"] == count(r.stats, "acne"));
  std::uint64_t classes = 0;
  for (int k = 0; k < kRayClassCount; ++k) classes += j["check"]["all"][kRayClassNames[k]]["count"].get<std::uint64_t>();
  CHECK(classes == j["check"]["secondary_rays_traced"].get<std::uint64_t>());
  CHECK(classes == traced_secondary(r.stats));
  CHECK(j["offset"] == "none");
  CHECK(j.contains("peak_memory_kb"));
  CHECK(j["times"].contains("trace"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("render: a cancel flag set before the run gives a partial (here: empty) image, flagged interrupted") {
  std::atomic<bool> cancel{true};
  RenderOptions o = tiny(16, 16);
  o.cancel = &cancel;
  const RenderResult r = render(wall(), o);
  CHECK(r.stats.interrupted);
  CHECK(r.stats.primary == 0);
  CHECK(r.rgb.size() == 16 * 16 * 3);
}

TEST_CASE("render: interrupted in the corner pass, corners and adaptive keep the rows whose corners were traced") {
  // Was: a stop during the corner pass left the whole image black.
  const Scene sc = builtin_scene("cornell");
  RenderOptions o = tiny(16, 16);
  o.threads = 1;
  o.aa = PixelSampling::corners;
  const RenderResult full = render(sc, o);
  REQUIRE_FALSE(full.stats.interrupted);
  for (PixelSampling aa : {PixelSampling::corners, PixelSampling::adaptive}) {
    INFO("aa " << int(aa));
    o.aa = aa;
    o.stop_after_tasks = 8;  // of 16 corner rows
    const RenderResult part = render(sc, o);
    CHECK(part.stats.interrupted);
    int filled = 0, empty = 0, same = 0;
    for (std::size_t pi = 0; pi < part.spp.size(); ++pi) {
      const bool lit = part.spp[pi] > 0;
      filled += lit;
      empty += !lit;
      if (lit) {
        CHECK(part.spp[pi] == 1.f);
        // the corners' mean: the same lattice samples as the full corners render
        same += part.rgb[3 * pi] == full.rgb[3 * pi] && part.rgb[3 * pi + 1] == full.rgb[3 * pi + 1] &&
                part.rgb[3 * pi + 2] == full.rgb[3 * pi + 2];
      } else {
        CHECK(part.rgb[3 * pi] == 0.f);
      }
    }
    CHECK(filled > 0);  // some rows kept
    CHECK(empty > 0);   // and the rest not invented
    CHECK(filled % 16 == 0);  // whole rows: a row needs its two corner rows
    if (aa == PixelSampling::corners) CHECK(same == filled);
  }
}

TEST_CASE("render: slab_robust_rcp BVH nodes (each form) find the same closest hits as the registry's slab_robust") {
  const Scene s = builtin_scene("cornell");
  for (int f64 = 0; f64 < 2; ++f64) {
    RenderOptions o = tiny(20, 20);
    o.f64 = f64 != 0;
    o.box = "slab_robust";
    const RenderResult a = render(s, o);
    CHECK(a.methods.find("box=slab_robust ") != std::string::npos);
    for (const char* form : {"slab_robust_rcp", "slab_robust_rcp_folded", "slab_robust_rcp_narrow", ""}) {
      o.box = form;
      const RenderResult b = render(s, o);
      INFO("--box '" << form << "' f64 " << f64);
      CHECK(b.methods.find(std::string("box=") + (*form ? form : "slab_robust_rcp_narrow") + "(nodes)") != std::string::npos);
      CHECK(a.stats.primary_hits == b.stats.primary_hits);
      CHECK(a.stats.shadow == b.stats.shadow);
      CHECK(a.stats.reflection == b.stats.reflection);
      CHECK(a.rgb == b.rgb);
    }
  }
}

TEST_CASE("render: an unknown method name is refused with the registered names") {
  RenderOptions o = tiny();
  o.triangle = "nope";
  try {
    render(wall(), o);
    FAIL("accepted an unknown triangle method");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("watertight") != std::string::npos);
  }
  o.triangle = "moller_trumbore";
  CHECK(render(wall(), o).methods.find("triangle=moller_trumbore") != std::string::npos);
}
