// isect table cost [PRIMITIVE...] [--from DIR] [--bench FILE] [-o OUTDIR] [--format md|csv]
// The cost table: a campaign's accuracy beside the benchmark's ns per case, one row per method,
// precision and mode, sorted by cost; per primitive a Pareto plot (PNG + SVG, gnuplot).
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "common.hpp"
#include "isect/bench.hpp"
#include "isect/numbers.hpp"
#include "options.hpp"

namespace isect::cli {
namespace {

struct Args {
  std::vector<std::string> prims;
  std::string from, bench, out = "cost", format = "md";
  std::uint64_t cases = 20000;
  bool no_plot = false;
};

void add(CLI::App& root) {
  CLI::App* table = nullptr;
  try {
    table = root.get_subcommand("table");
  } catch (const CLI::OptionNotFound&) {
    table = nullptr;
  }
  if (!table) table = root.add_subcommand("table", "Print the lab's tables");  // only if cmd_table.cpp is absent
  static Args a;
  auto* cmd = table->add_subcommand(
      "cost", "Accuracy (a fuzz campaign) beside time (isect bench): one row per method, precision and mode, "
              "sorted by cost, and a Pareto plot per primitive (PNG and SVG)");
  cmd->add_option("primitives", a.prims, "primitives (default: all)");
  cmd->add_option("--from", a.from, "a campaign's output dir (campaign.json or summary.csv), or a dir of them; "
                                    "default: run a small campaign first");
  cmd->add_option("--bench", a.bench, "an `isect bench --format csv` file; default: run a quick benchmark first");
  cmd->add_option("-o,--out", a.out, "output directory for cost.md, cost.csv and the plots (default ./cost)");
  cmd->add_option("--format", a.format, "what to print: md (default) or csv")->check(CLI::IsMember({"md", "csv"}));
  add_unsigned(cmd, "--cases", a.cases, 1, io::kMaxCampaignCases, "cases per primitive of the default campaign (default 20000)");
  cmd->add_flag("--no-plot", a.no_plot, "skip gnuplot");
  cmd->callback([] {
    bench::CostOptions o;
    for (const std::string& p : a.prims) o.primitives.push_back(primitive_arg(p));
    o.campaign_dir = a.from;
    o.bench_csv = a.bench;
    o.out_dir = a.out;
    o.default_cases = a.cases;
    o.plot = !a.no_plot;
    std::string md;
    try {
      md = bench::run_cost_table(o, std::cerr);
    } catch (const std::invalid_argument& e) {
      throw Exit(2, e.what());
    } catch (const std::runtime_error& e) {
      throw Exit(2, std::string("table cost: ") + e.what());
    }
    if (a.format == "csv") {
      std::ifstream in(a.out + "/cost.csv");
      std::cout << in.rdbuf();
    } else {
      std::cout << md;
    }
    std::cerr << "table cost: wrote " << a.out << "/cost.md, cost.csv and cost-<primitive>-{error,bits}.{png,svg}\n";
  });
}

}  // namespace
ISECT_REGISTER_COMMAND(51, add);
}  // namespace isect::cli
