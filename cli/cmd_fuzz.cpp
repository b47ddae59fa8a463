// isect fuzz PRIMITIVE --out DIR [--cases N | --time SECONDS] [--seed S] [--families LIST]
//            [--methods LIST] [--threads T] [--shard K/N] [--t-error ULPS] [--quiet]
// isect fuzz merge --out DIR SHARD_DIR...
// A campaign (fuzz/include/isect/fuzz/campaign.hpp): every generated case against the oracle with
// every chosen method in both precisions; summary.csv, summary.md, findings/, campaign.json.
// SIGINT/SIGTERM stop the workers; the findings so far and a summary of the cases done are kept,
// and the exit code is 1.
#include <csignal>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "isect/numbers.hpp"
#include "options.hpp"
#include "signals.hpp"
#include "isect/files.hpp"
#include "isect/fuzz/campaign.hpp"

namespace isect::cli {
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Options {
  std::string primitive, out, families, methods, shard = "1/1";
  std::uint64_t cases = 1'000'000, seed = 1, t_error = 1024;
  double seconds = 0;
  int threads = 0;
  bool quiet = false, replace = false, resume = false, all_findings = false, allow_partial = false;
  std::uint64_t findings = 2000;
  std::string merge_out;
  std::vector<std::string> merge_dirs;
};

void run(const Options& o, CLI::App* cmd) {
  if (o.primitive.empty()) throw Exit(2, "fuzz: PRIMITIVE is required (triangle, box, sphere or patch)");
  if (o.out.empty()) throw Exit(2, "fuzz: --out DIR is required");
  fuzz::CampaignOptions c;
  c.primitive = primitive_arg(o.primitive);
  c.out_dir = o.out;
  c.seed = o.seed;
  c.families = split_list(o.families);
  c.methods = split_list(o.methods);
  c.threads = o.threads;
  c.t_error_ulps = o.t_error;
  c.progress = !o.quiet;
  if (o.replace && o.resume) throw Exit(2, "fuzz: give --replace or --resume, not both");
  c.out_mode = o.replace ? fuzz::OutMode::replace : o.resume ? fuzz::OutMode::resume : fuzz::OutMode::fresh;
  if (o.all_findings && cmd->count("--findings")) throw Exit(2, "fuzz: give --findings or --all-findings, not both");
  c.all_findings = o.all_findings;
  c.findings_per_cell = o.findings;
  if (o.resume)
    for (const char* opt : {"--cases", "--time", "--seed", "--families", "--methods", "--shard", "--t-error",
                            "--findings", "--all-findings"})
      if (cmd->count(opt))
        throw Exit(2, std::string("fuzz --resume: the campaign's options come from its campaign.json, not ") + opt);
  if (o.resume) {
    // cases, seed and the rest come from the record
  } else if (cmd->count("--time")) {
    if (cmd->count("--cases")) throw Exit(2, "fuzz: give --cases or --time, not both");
    if (!(o.seconds > 0)) throw Exit(2, "fuzz: --time wants a positive number of seconds");
    c.seconds = o.seconds;
  } else {
    if (o.cases == 0) throw Exit(2, "fuzz: --cases wants a positive number");
    c.cases = o.cases;
  }
  try {
    std::tie(c.shard, c.shards) = fuzz::parse_shard(o.shard);
  } catch (const std::invalid_argument& e) {
    throw Exit(2, e.what());
  }
  StopOnSignal signals;
  c.stop = signals.flag();
  fuzz::Campaign result;
  try {
    result = fuzz::run_campaign(c);
  } catch (const std::invalid_argument& e) {
    throw Exit(2, std::string("fuzz: ") + e.what());
  } catch (const io::FileError& e) {
    throw Exit(1, std::string("fuzz: ") + e.what());
  }
  if (result.interrupted)
    throw Exit(1, "fuzz: interrupted after " + std::to_string(result.cases) +
                      " cases; findings and a summary of those cases are in " + o.out);
}

void merge(const Options& o) {
  try {
    const auto m = fuzz::merge_campaigns(o.merge_dirs, o.merge_out, o.allow_partial,
                                         o.replace ? fuzz::OutMode::replace : fuzz::OutMode::fresh);
    std::fprintf(stderr, "merged %zu outputs: %llu cases, shards", o.merge_dirs.size(),
                 (unsigned long long)m.cases);
    for (int s : m.shards_done) std::fprintf(stderr, " %d", s);
    std::fprintf(stderr, " of %d -> %s%s\n", m.shards, o.merge_out.c_str(),
                 m.complete_shard_set() && !m.interrupted ? "" : " (INCOMPLETE)");
  } catch (const std::invalid_argument& e) {
    throw Exit(2, e.what());
  } catch (const std::runtime_error& e) {
    throw Exit(2, std::string("merge: ") + e.what());
  }
}

void add(CLI::App& root) {
  static Options o;
  auto* cmd = root.add_subcommand("fuzz", "Run a fuzz campaign against the oracle (or merge shards)");
  cmd->add_option("primitive", o.primitive, "triangle, box, sphere or patch");
  cmd->add_option("-o,--out", o.out, "output directory (created)");
  add_unsigned(cmd, "-n,--cases", o.cases, 1, io::kMaxCampaignCases, "number of cases (default 1000000)");
  add_real(cmd, "--time", o.seconds, 1e-3, io::kMaxCampaignSeconds,
           "run for this many seconds instead of a number of cases (at most 30 days)");
  add_seed(cmd, "-s,--seed", o.seed, "seed (default 1)");
  cmd->add_option("-f,--families", o.families, "comma-separated families (default: all)");
  cmd->add_option("-m,--methods", o.methods, "comma-separated methods (default: all)");
  add_threads(cmd, "-j,--threads", o.threads, "worker threads (default: all cores)");
  cmd->add_option("--shard", o.shard, "K/N: run shard K of N (default 1/1)");
  add_unsigned(cmd, "--t-error", o.t_error, 0, std::uint64_t(1) << 32,
               "write a t_error finding above this many float32 ULPs (default 1024)");
  cmd->add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  add_unsigned(cmd, "--findings", o.findings, 0, std::uint64_t(1) << 24,
               "representatives written per (method, precision, family, kind): the first half by case index, "
               "the rest a deterministic sample (default 2000); every finding is counted either way");
  cmd->add_flag("--all-findings", o.all_findings, "write every finding (files grow with the cases: ~0.7 KB per finding)");
  cmd->add_flag("--replace", o.replace, "DIR holds an earlier campaign: delete its files first");
  cmd->add_flag("--resume", o.resume, "DIR holds an interrupted campaign: run the rest of its cases");
  cmd->footer(
      "DIR is locked while a campaign writes it and must be empty unless --replace or --resume is given.\n"
      "Families: triangle random,edge,vertex,far,grazing,sliver,selfhit,scale,bits; box random,parallel,\n"
      "edge,flat,far,bits; sphere random,far,grazing,selfhit,inside,ground,bits; patch random,grazing,\n"
      "edge,planar,far,saddle,bits. Outputs: DIR/summary.csv, summary.md, findings/METHOD-PRECISION.csv,\n"
      "campaign.json. Exit codes: 0 done, 1 interrupted (outputs kept for the cases done; --resume goes on)\n"
      "or the outputs could not be written, 2 bad usage or input.");
  auto* m = cmd->add_subcommand("merge", "Combine the outputs of shards of one campaign");
  m->add_option("dirs", o.merge_dirs, "shard output directories")->required();
  m->add_option("-o,--out", o.merge_out, "merged output directory")->required();
  m->add_flag("--allow-partial", o.allow_partial, "merge an incomplete set of shards (the outputs say INCOMPLETE)");
  m->add_flag("--replace", o.replace, "the output directory holds an earlier campaign: delete its files first");
  m->callback([] { merge(o); });
  cmd->callback([cmd, m] {
    if (m->parsed()) return;
    run(o, cmd);
  });
}

}  // namespace
ISECT_REGISTER_COMMAND(40, add);
}  // namespace isect::cli
