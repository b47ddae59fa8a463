// The epsilon lab from the command line: isect render's maps and statistics, its refusals, and
// isect sweep's files, reproducible byte for byte with --no-times.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "run.hpp"

using namespace isect::test;
namespace fs = std::filesystem;

TEST_CASE("isect render --maps: the thin wall leaks with eps-ray 1e-2, not with rtg6, classes sum to the rays", "[cli]") {
  const std::string dir = scratch("lab");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::uint64_t leaks[2] = {};
  int k = 0;
  for (const char* off : {"--offset eps-ray --epsilon 1e-2", "--offset rtg6"}) {
    const Run r = run("render builtin:thin --width 100 --height 75 --quiet --maps " + dir + "/m" + std::to_string(k) +
                      " " + off + " --out " + dir + "/r" + std::to_string(k) + ".exr");
    INFO(r.err << r.out);
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("judged against the certified reference"));
    const auto j = nlohmann::json::parse(slurp(dir + "/r" + std::to_string(k) + ".json"));
    std::uint64_t sum = 0;
    for (const char* c : {"ok", "self_hit", "acne", "leak", "false_occlusion", "wrong_hit", "undecided"})
      sum += j["check"]["all"][c]["count"].get<std::uint64_t>();
    CHECK(sum == j["check"]["secondary_rays_traced"].get<std::uint64_t>());
    CHECK(sum == j["check"]["all"]["rays"].get<std::uint64_t>());
    leaks[k] = j["check"]["all"]["leak"]["count"].get<std::uint64_t>();
    CHECK(fs::exists(dir + "/m" + std::to_string(k) + "/maps.exr"));
    CHECK(fs::exists(dir + "/m" + std::to_string(k) + "/leak.png"));
    ++k;
  }
  CHECK(leaks[0] > 100);
  CHECK(leaks[1] == 0);
  fs::remove_all(dir);
}

TEST_CASE("isect render: the far scene in f32 warns on stderr and in the JSON", "[cli]") {
  const std::string out = scratch("far.exr");
  const Run r = run("render builtin:far --width 32 --height 24 --quiet --maps " + scratch("farmaps") + " --out " + out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("warning: beyond what f32 resolves"));
  const auto j = nlohmann::json::parse(slurp(scratch("far.json")));
  CHECK(j["precision_check"]["resolved"] == false);
  CHECK(j["precision_check"]["ulp"] == 1.0);
  fs::remove_all(scratch("farmaps"));
}

TEST_CASE("isect render: options that do not apply or are bad exit 2 with one line, before rendering", "[cli]") {
  const char* bad[][2] = {
      {"--offset rtg6 --epsilon 1e-3", "--epsilon"},
      {"--offset error-bound --epsilon 1e-3", "--epsilon"},
      {"--offset skip-self --epsilon 1e-3", "--epsilon"},
      {"--offset eps-ray --epsilon -1", "--epsilon"},
      {"--offset eps-ray --epsilon nan", "--epsilon"},
      {"--offset eps-ray --epsilon inf", "--epsilon"},
      {"--spp 16", "--spp"},
      {"--aa corners --spp 4", "--spp"},
      {"--light-samples 0", "--light-samples"},
      {"--offset bogus", "--offset"},
      {"--scene-scale 0", "--scene-scale"},
      {"--scene-offset 1,2", "--scene-offset"},
      {"--scene-offset 1,nan,3", "--scene-offset"},
      {"--map-overlay", "--maps"},
  };
  for (const auto& b : bad) {
    const Run r = run(std::string("render builtin:thin --width 8 --height 8 --quiet --out ") + scratch("bad.exr") + " " + b[0]);
    INFO(b[0] << " -> " << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err).size() == 1);
    CHECK_THAT(r.err, Catch::Contains(b[1]));
    CHECK_FALSE(fs::exists(scratch("bad.exr")));
  }
  // What applies is accepted: --spp with a pattern that takes it, --epsilon with eps-normal.
  const Run ok = run(std::string("render builtin:thin --width 8 --height 8 --quiet --aa stratified --spp 4 --offset eps-normal "
                                 "--epsilon 1e-3 --out ") + scratch("ok.exr"));
  CHECK(ok.code == 0);
}

TEST_CASE("isect sweep: the table, the sheets and the plots, --no-times reproduces them byte for byte", "[cli]") {
  const std::string a = scratch("sweep_a"), b = scratch("sweep_b");
  fs::remove_all(a);
  fs::remove_all(b);
  const std::string args = "sweep builtin:thin builtin:contact --offsets rtg6,eps-ray --epsilons 1e-4..1e-2 --scales 1,100 "
                           "--distances 0,1e5 --precision f32 --width 24 --height 18 --no-times --quiet --out ";
  const Run r = run(args + a);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("renders"));
  // 2 scenes x (rtg6 + eps-ray x 3 epsilons) x 2 scales x 2 distances = 32 rows.
  const std::vector<std::string> csv = lines(slurp(a + "/sweep.csv"));
  REQUIRE(csv.size() == 33);
  CHECK_THAT(csv[0], Catch::StartsWith("scene,strategy,epsilon,scale,offset,precision,rays,ok,ok_lo,ok_hi,self_hit"));
  CHECK_THAT(slurp(a + "/sweep.md"), Catch::Contains("## thin, f32"));
  for (const char* f : {"sheet-thin-f32.png", "sheet-contact-f32.png", "plots/eps-thin-f32-eps-ray.png",
                        "plots/scale-contact-f32.png", "plots/distance-thin-f32.svg"})
    CHECK(fs::file_size(a + "/" + f) > 500);
  REQUIRE(run(args + b).code == 0);
  for (const char* f : {"sweep.csv", "sweep.md", "sheet-thin-f32.png", "sheet-contact-f32.png", "plots/eps-thin-f32-eps-ray.dat"})
    CHECK(slurp(a + "/" + f) == slurp(b + "/" + f));
  // Bad lists are refused.
  CHECK(run("sweep --offsets rtg6,nope --quiet --out " + a).code == 2);
  CHECK(run("sweep --epsilons 1e-2..1e-4 --quiet --out " + a).code == 2);
  CHECK(run("sweep --scales 0 --quiet --out " + a).code == 2);
  fs::remove_all(a);
  fs::remove_all(b);
}
