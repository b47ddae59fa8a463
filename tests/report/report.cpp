// `isect report` end to end, as a user opens it: the report's sections and files, then index.html
// in headless Chromium (Debian's chromium): every image loads, every table has rows; a screenshot
// is kept as a test artifact (build/<preset>/test-artifacts/report.png).
#include <catch2/catch.hpp>

#include <filesystem>

#include "../cli/run.hpp"

using namespace isect::test;
namespace fs = std::filesystem;

namespace {
// Chromium's flags as the machine's notes give them (headless, no sandbox as root, no background
// networking: the machine has no network), with a fresh profile.
std::string chromium(const std::string& profile, const std::string& what) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
         profile + " " + what + " 2>/dev/null";
}
std::string attr(const std::string& dom, const std::string& name) {
  const auto at = dom.find("id=\"selfcheck\"");
  if (at == std::string::npos) return "?";
  const auto k = dom.find(name + "=\"", at);
  if (k == std::string::npos) return "?";
  const auto b = k + name.size() + 2;
  return dom.substr(b, dom.find('"', b) - b);
}
}  // namespace

TEST_CASE("isect report --quick: every section, every figure's command, Chromium loads every image and table") {
  const std::string dir = scratch("report");
  fs::remove_all(dir);
  const Run r = run("report --quick --out " + dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("index.html"));
  // A progress line per stage, each with its command.
  CHECK_THAT(r.err, Catch::Contains("report: [1/"));
  CHECK_THAT(r.err, Catch::Contains("isect sweep"));
  const std::string md = slurp(dir + "/index.md");
  for (const char* section : {"# isect report", "## Every method on the example suites", "## Campaigns", "### triangle",
                              "### patch", "## What accuracy costs", "## The tracer's artifact maps", "### Leaks",
                              "## Which offset strategy is clean where", "### Contact sheets", "## How each figure was made"})
    CHECK_THAT(md, Catch::Contains(section));
  for (const char* prov : {"| commit |", "| compiler |", "| flags |", "| machine |", "*Made by* `isect fuzz triangle"})
    CHECK_THAT(md, Catch::Contains(prov));
  CHECK_THAT(md, Catch::Contains("| isect explain triangle`"));
  CHECK(fs::exists(dir + "/sweep/summary.md"));
  CHECK(fs::exists(dir + "/cost/cost-triangle-error.png"));
  CHECK(fs::exists(dir + "/render/leaks/leak.png"));

  // The browser: Chromium must be there (scripts/deps.sh installs it); a missing one fails.
  REQUIRE(std::system("command -v chromium >/dev/null") == 0);
  const std::string profile = scratch("chromium-profile");
  const std::string url = "file://" + fs::absolute(dir + "/index.html").string();
  FILE* p = popen(chromium(profile, "--virtual-time-budget=20000 --dump-dom " + url).c_str(), "r");
  REQUIRE(p);
  std::string dom;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) dom.append(buf, n);
  pclose(p);
  INFO("selfcheck: images " << attr(dom, "data-images") << ", broken '" << attr(dom, "data-broken") << "', tables "
                            << attr(dom, "data-tables") << ", empty " << attr(dom, "data-empty-tables"));
  REQUIRE(attr(dom, "data-done") == "1");
  CHECK(std::stoi(attr(dom, "data-images")) > 20);
  CHECK(attr(dom, "data-broken").empty());
  CHECK(std::stoi(attr(dom, "data-tables")) > 10);
  CHECK(attr(dom, "data-empty-tables") == "0");
  const std::string shots = std::string(ISECT_BIN_DIR) + "/../test-artifacts";
  fs::create_directories(shots);
  const std::string shot = shots + "/report.png";
  fs::remove(shot);
  CHECK(std::system(chromium(profile, "--window-size=1280,2400 --screenshot=" + shot + " " + url).c_str()) == 0);
  CHECK(fs::file_size(shot) > 10000);
  fs::remove_all(profile);
  fs::remove_all(dir);
}
