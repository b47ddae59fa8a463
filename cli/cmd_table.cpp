// isect table accuracy [--from DIR] [--format md|csv] [--cases N] [--seed S]
// The accuracy table (per primitive, method, precision and family) of a campaign's output. DIR is
// one campaign's output (it has campaign.json) or a directory of them (DIR/*/campaign.json, e.g.
// one per primitive or merged shards). Without --from, a small default campaign of every primitive
// that has methods runs first, into a temporary directory that is kept and named on stderr.
// The `table` subcommand is created here (order 50); other files add theirs to it with
// root.get_subcommand("table")->add_subcommand(...).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "isect/fuzz/campaign.hpp"
#include "isect/numbers.hpp"
#include "options.hpp"

namespace isect::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string from, format = "md";
  std::uint64_t cases = 200'000, seed = 1;
  int threads = 0;
};

std::vector<fuzz::Campaign> load(const std::string& dir) {
  std::vector<fuzz::Campaign> out;
  try {
    if (fs::exists(fs::path(dir) / "campaign.json")) {
      fuzz::require_complete_dir(dir);
      out.push_back(fuzz::read_campaign_json((fs::path(dir) / "campaign.json").string()));
      return out;
    }
    if (!fs::is_directory(dir)) throw Exit(2, "table: no such directory: " + dir);
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory() && fs::exists(e.path() / "campaign.json")) subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    for (const auto& s : subs) {
      fuzz::require_complete_dir(s.string());
      out.push_back(fuzz::read_campaign_json((s / "campaign.json").string()));
    }
  } catch (const std::invalid_argument& e) {
    throw Exit(2, std::string("table: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const Exit*>(&e)) throw;
    throw Exit(2, std::string("table: ") + e.what());
  }
  if (out.empty()) throw Exit(2, "table: no campaign.json in " + dir + " or its subdirectories");
  return out;
}

std::vector<fuzz::Campaign> default_campaign(const Options& o) {
  const fs::path root = fs::temp_directory_path() / ("isect-table-" + std::to_string(::getpid()));
  std::vector<fuzz::Campaign> out;
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch}) {
    if (method_count(p) == 0) continue;
    fuzz::CampaignOptions c;
    c.primitive = p;
    c.out_dir = (root / primitive_name(p)).string();
    c.cases = o.cases;
    c.seed = o.seed;
    c.threads = o.threads;
    c.progress = false;
    c.out_mode = fuzz::OutMode::replace;  // a directory of this program's own, named by its pid
    out.push_back(fuzz::run_campaign(c));
  }
  std::fprintf(stderr, "table: ran a default campaign of %llu cases per primitive (seed %llu); outputs in %s\n",
               (unsigned long long)o.cases, (unsigned long long)o.seed, root.c_str());
  return out;
}

void accuracy(const Options& o) {
  if (o.format != "md" && o.format != "csv") throw Exit(2, "table: --format is md or csv");
  const auto campaigns = o.from.empty() ? default_campaign(o) : load(o.from);
  const std::string text = o.format == "csv" ? fuzz::summary_csv(campaigns) : fuzz::summary_markdown(campaigns);
  std::fwrite(text.data(), 1, text.size(), stdout);
}

void add(CLI::App& root) {
  static Options o;
  auto* table = root.add_subcommand("table", "Print the lab's tables (accuracy; others add theirs)");
  table->require_subcommand(1);
  auto* acc = table->add_subcommand("accuracy", "Accuracy per primitive, method, precision and family");
  acc->add_option("--from", o.from, "a campaign's output directory (default: run a small campaign first)");
  acc->add_option("--format", o.format, "md or csv (default md)");
  add_unsigned(acc, "-n,--cases", o.cases, 1, io::kMaxCampaignCases, "cases per primitive of the default campaign (default 200000)");
  add_seed(acc, "-s,--seed", o.seed, "seed of the default campaign (default 1)");
  add_threads(acc, "-j,--threads", o.threads, "threads of the default campaign (default: all cores)");
  acc->footer("Columns: those of summary.csv (see `isect fuzz --help`). Exit codes: 0 ok, 2 bad usage or input.");
  acc->callback([] { accuracy(o); });
}

}  // namespace
ISECT_REGISTER_COMMAND(50, add);
}  // namespace isect::cli
