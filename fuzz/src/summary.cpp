// Campaign records: histograms, summary.csv / summary.md, campaign.json, and merging shards.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "isect/fuzz/campaign.hpp"
#include "isect/casefile.hpp"
#include "isect/files.hpp"

namespace isect::fuzz {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- histogram ----------------------------------------------------------------------------------
int UlpHistogram::bin_of(std::uint64_t v) {
  if (v < std::uint64_t(kExact)) return int(v);
  const int e = 63 - std::countl_zero(v);  // floor(log2 v) >= 10
  const int m = int((v >> (e - 6)) & 63);
  return kExact + (e - 10) * kPerOctave + m;
}
std::uint64_t UlpHistogram::bin_low(int b) {
  if (b < kExact) return std::uint64_t(b);
  const int e = 10 + (b - kExact) / kPerOctave, m = (b - kExact) % kPerOctave;
  return std::uint64_t(64 + m) << (e - 6);
}
void UlpHistogram::merge(const UlpHistogram& o, std::size_t n) {
  n = std::min(n, bins.size());
  for (std::size_t i = 0; i < n; ++i) bins[i] += o.bins[i];
}
std::uint64_t UlpHistogram::count() const {
  std::uint64_t n = 0;
  for (auto b : bins) n += b;
  return n;
}
std::uint64_t UlpHistogram::quantile(double q) const {
  const std::uint64_t n = count();
  if (n == 0) return 0;
  // rank = ceil(q n), at least 1, computed without floating error for q = 0.5 and 0.99.
  std::uint64_t rank = std::uint64_t(std::ceil(q * double(n) - 1e-9));
  rank = std::clamp<std::uint64_t>(rank, 1, n);
  std::uint64_t cum = 0;
  for (int b = 0; b < kBins; ++b) {
    cum += bins[std::size_t(b)];
    if (cum >= rank) return bin_low(b);
  }
  return bin_low(kBins - 1);
}

void CellStats::merge(const CellStats& o) {
  merge_counters(o);
  hist.merge(o.hist);
}
void CellCounters::merge_counters(const CellCounters& o) {
  cases += o.cases; false_miss += o.false_miss; false_hit += o.false_hit; boundary += o.boundary;
  nan_t += o.nan_t; out_of_range += o.out_of_range; leaks += o.leaks; groups += o.groups;
  t_error += o.t_error; conservative_miss += o.conservative_miss; compared += o.compared;
  bits_sum += o.bits_sum; ulp_max = std::max(ulp_max, o.ulp_max);
}
double CellStats::bits_mean() const {
  return compared ? std::ldexp(double(bits_sum), -kBitsFracBits) / double(compared) : 0;
}
double CellStats::bits_max() const { return std::log2(1.0 + double(ulp_max)); }

const SummaryCell* Campaign::find(const std::string& m, const std::string& p, const std::string& f) const {
  for (const auto& c : cells)
    if (c.method == m && c.precision == p && c.family == f) return &c;
  return nullptr;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    const int k = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || k < 1 || n < 1 || k > n) throw std::invalid_argument("");
    return {k, n};
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard wants K/N with 1 <= K <= N, not '" + text + "'");
  }
}

// ---- summaries ----------------------------------------------------------------------------------
namespace {

const char* kColumns =
    "primitive,method,precision,family,cases,false_miss,false_hit,boundary,nan_t,out_of_range,"
    "leaks,groups,bits_mean,bits_max,ulp_p50,ulp_p99,ulp_max";

// One row's fields; ULP statistics are empty when no check was compared.
std::vector<std::string> row_fields(const Campaign& c, const SummaryCell& cell) {
  const CellStats& s = cell.s;
  auto u = [](std::uint64_t v) { return std::to_string(v); };
  auto f = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v);
    return std::string(b);
  };
  std::vector<std::string> r = {primitive_name(c.primitive), cell.method, cell.precision, cell.family,
                                u(s.cases), u(s.false_miss), u(s.false_hit), u(s.boundary), u(s.nan_t),
                                u(s.out_of_range), u(s.leaks), u(s.groups)};
  if (s.compared) {
    for (auto v : {f(s.bits_mean()), f(s.bits_max()), u(s.hist.quantile(0.5)), u(s.hist.quantile(0.99)), u(s.ulp_max)})
      r.push_back(v);
  } else {
    r.insert(r.end(), 5, "");
  }
  return r;
}

// Each file is written beside its name and renamed over it: never half a file.
void write_text(const std::string& path, const std::string& text) { io::write_file_atomic(path, text); }

// The summaries of campaigns [cs, cs + n): write_outputs passes its one record without a copy.
std::string csv_text(const Campaign* cs, std::size_t n) {
  std::string out = std::string(kColumns) + "\n";
  for (const Campaign* c = cs; c != cs + n; ++c)
    for (const auto& cell : c->cells) {
      const auto r = row_fields(*c, cell);
      for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + r[i];
      out += '\n';
    }
  return out;
}

std::string markdown_text(const Campaign* cs, std::size_t n) {
  std::string out;
  for (const Campaign* cp = cs; cp != cs + n; ++cp) {
    const Campaign& c = *cp;
    char head[512];
    std::snprintf(head, sizeof head,
                  "## %s\n\nseed %llu, %llu cases (%llu checks)%s, %.2f M cases/s; ULPs are float32 "
                  "ULPs of t against the correctly rounded t, over checks both call interior.\n\n",
                  primitive_name(c.primitive), (unsigned long long)c.seed, (unsigned long long)c.cases,
                  (unsigned long long)c.checks, c.interrupted ? " (interrupted)" : "", c.cases_per_second() / 1e6);
    out += head;
    if (!c.complete_shard_set()) {
      std::string have;
      for (int s : c.shards_done) have += (have.empty() ? "" : ", ") + std::to_string(s);
      out += "**INCOMPLETE: shards " + have + " of " + std::to_string(c.shards) +
             " only; the counts cover those shards' cases.**\n\n";
    }
    out += c.all_findings ? std::string("Findings: every finding (--all-findings).\n\n")
                          : "Findings: every one counted here; the files hold at most " +
                                std::to_string(c.findings_per_cell) +
                                " per (method, precision, family, kind) (the first ones and a deterministic "
                                "sample) and the worst t error per cell.\n\n";
    out += "| method | precision | family | cases | false_miss | false_hit | boundary | nan_t | "
           "out_of_range | leaks | groups | bits_mean | bits_max | ulp_p50 | ulp_p99 | ulp_max |\n";
    out += "|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const auto& cell : c.cells) {
      const auto r = row_fields(c, cell);
      out += "|";
      for (std::size_t i = 1; i < r.size(); ++i) out += " " + (r[i].empty() ? std::string("–") : r[i]) + " |";
      out += "\n";
    }
    if (c.cells.empty()) out += "\n(no methods registered for this primitive)\n";
    out += "\n";
  }
  return out;
}

const char* const kMarkdownTitle = "# isect fuzz campaign\n\n";

}  // namespace

std::string summary_csv(const std::vector<Campaign>& campaigns) { return csv_text(campaigns.data(), campaigns.size()); }
std::string summary_markdown(const std::vector<Campaign>& campaigns) {
  return markdown_text(campaigns.data(), campaigns.size());
}

void write_summary_csv(const std::string& path, const std::vector<Campaign>& c) { write_text(path, summary_csv(c)); }
void write_summary_md(const std::string& path, const std::vector<Campaign>& c) {
  write_text(path, kMarkdownTitle + summary_markdown(c));
}

// ---- campaign.json ------------------------------------------------------------------------------
void write_campaign_json(const std::string& path, const Campaign& c) {
  json j;
  j["primitive"] = primitive_name(c.primitive);
  j["seed"] = c.seed;
  j["version"] = c.version;
  j["generator_revision"] = c.generator_revision;
  j["families"] = c.families;
  j["methods"] = c.methods;
  j["cases_requested"] = c.cases_requested;
  j["time_limit_seconds"] = c.time_limit;
  j["shards"] = c.shards;
  j["shards_done"] = c.shards_done;
  j["t_error_ulps"] = c.t_error_ulps;
  j["threads"] = c.threads;
  j["cases"] = c.cases;
  j["checks"] = c.checks;
  j["wall_seconds"] = c.wall_seconds;
  j["cases_per_second"] = c.cases_per_second();
  j["checks_per_second"] = c.wall_seconds > 0 ? double(c.checks) / c.wall_seconds : 0.0;
  j["interrupted"] = c.interrupted;
  j["oracle_calls"] = c.oracle_calls;
  j["oracle_fallbacks"] = c.oracle_fallbacks;
  j["findings_mode"] = c.all_findings ? "all" : "representatives";
  j["findings_per_cell"] = c.findings_per_cell;
  j["slots_done"] = c.slots_done;
  j["complete"] = c.complete_shard_set() && !c.interrupted;
  // The cells are put in one at a time (a tree of every histogram pair was most of a campaign's
  // memory at its end): the text is that of the whole tree's dump(1), a cell's object indented to
  // its depth (2) in the array.
  j["cells"] = json::array();
  const std::string outer = j.dump(1);
  const std::string slot = "\n \"cells\": []";
  const std::size_t at = outer.find(slot);
  if (at == std::string::npos) throw std::logic_error("write_campaign_json: no cells slot");
  std::string text = outer.substr(0, at);
  text += c.cells.empty() ? slot : "\n \"cells\": [";
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const SummaryCell& cell = c.cells[i];
    const CellStats& s = cell.s;
    json h = json::array();
    for (int b = 0; b < UlpHistogram::kBins; ++b)
      if (s.hist.bins[std::size_t(b)]) h.push_back({b, s.hist.bins[std::size_t(b)]});
    const json one = {{"method", cell.method}, {"precision", cell.precision}, {"family", cell.family},
                      {"cases", s.cases}, {"false_miss", s.false_miss}, {"false_hit", s.false_hit},
                      {"boundary", s.boundary}, {"nan_t", s.nan_t}, {"out_of_range", s.out_of_range},
                      {"leaks", s.leaks}, {"groups", s.groups}, {"t_error", s.t_error},
                      {"conservative_miss", s.conservative_miss}, {"compared", s.compared},
                      {"bits_sum_2^-20", s.bits_sum}, {"ulp_max", s.ulp_max}, {"ulp_histogram", h}};
    text += i == 0 ? "\n  " : ",\n  ";
    for (char ch : one.dump(1)) {
      text += ch;
      if (ch == '\n') text += "  ";
    }
  }
  if (!c.cells.empty()) text += "\n ]";
  text.append(outer, at + slot.size(), std::string::npos);
  text += '\n';
  write_text(path, text);
}

Campaign read_campaign_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  json j;
  try {
    in >> j;
    Campaign c;
    const auto p = io::parse_primitive(j.at("primitive").get<std::string>());
    if (!p) throw std::runtime_error("unknown primitive");
    c.primitive = *p;
    c.seed = j.at("seed").get<std::uint64_t>();
    c.version = j.at("version").get<std::string>();
    // Records from before the field were all made by revision 1.
    c.generator_revision = j.value("generator_revision", 1);
    c.families = j.at("families").get<std::vector<std::string>>();
    c.methods = j.at("methods").get<std::vector<std::string>>();
    c.cases_requested = j.at("cases_requested").get<std::uint64_t>();
    c.time_limit = j.at("time_limit_seconds").get<double>();
    c.shards = j.at("shards").get<int>();
    c.shards_done = j.at("shards_done").get<std::vector<int>>();
    c.t_error_ulps = j.at("t_error_ulps").get<std::uint64_t>();
    c.threads = j.at("threads").get<int>();
    c.cases = j.at("cases").get<std::uint64_t>();
    c.checks = j.at("checks").get<std::uint64_t>();
    c.wall_seconds = j.at("wall_seconds").get<double>();
    c.interrupted = j.at("interrupted").get<bool>();
    c.oracle_calls = j.value("oracle_calls", std::uint64_t(0));
    c.oracle_fallbacks = j.value("oracle_fallbacks", std::uint64_t(0));
    const std::string mode = j.value("findings_mode", std::string("all"));
    if (mode != "all" && mode != "representatives") throw std::runtime_error("findings_mode '" + mode + "'");
    c.all_findings = mode == "all";
    c.findings_per_cell = j.value("findings_per_cell", std::uint64_t(0));
    c.slots_done = j.value("slots_done", std::uint64_t(0));
    if (c.shards < 1) throw std::runtime_error("shards < 1");
    {
      std::set<int> seen;
      for (int s : c.shards_done)
        if (s < 1 || s > c.shards || !seen.insert(s).second) throw std::runtime_error("bad shards_done");
      if (c.shards_done.empty()) throw std::runtime_error("no shards_done");
    }
    for (const auto& e : j.at("cells")) {
      SummaryCell cell;
      cell.method = e.at("method").get<std::string>();
      cell.precision = e.at("precision").get<std::string>();
      cell.family = e.at("family").get<std::string>();
      CellStats& s = cell.s;
      s.cases = e.at("cases"); s.false_miss = e.at("false_miss"); s.false_hit = e.at("false_hit");
      s.boundary = e.at("boundary"); s.nan_t = e.at("nan_t"); s.out_of_range = e.at("out_of_range");
      s.leaks = e.at("leaks"); s.groups = e.at("groups"); s.t_error = e.at("t_error");
      s.conservative_miss = e.at("conservative_miss"); s.compared = e.at("compared");
      s.bits_sum = e.at("bits_sum_2^-20"); s.ulp_max = e.at("ulp_max");
      for (const auto& b : e.at("ulp_histogram")) {
        const int bin = b.at(0).get<int>();
        if (bin < 0 || bin >= UlpHistogram::kBins) throw std::runtime_error("histogram bin out of range");
        s.hist.bins[std::size_t(bin)] = b.at(1).get<std::uint64_t>();
      }
      if (s.hist.count() != s.compared) throw std::runtime_error("cell " + cell.method + " " + cell.family +
                                                                 ": the ULP histogram does not hold 'compared' checks");
      c.cells.push_back(std::move(cell));
    }
    if (c.cells.size() != c.families.size() * c.methods.size() * 2)
      throw std::runtime_error("cells: not one per family, method and precision");
    for (std::size_t fi = 0, i = 0; fi < c.families.size(); ++fi)
      for (std::size_t mi = 0; mi < c.methods.size(); ++mi)
        for (const char* p : {"f32", "f64"}) {
          const SummaryCell& cell = c.cells[i++];
          if (cell.family != c.families[fi] || cell.method != c.methods[mi] || cell.precision != p)
            throw std::runtime_error("cells out of order");
        }
    return c;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a campaign record: " + e.what());
  }
}

void write_outputs(const std::string& dir, const Campaign& c) {
  fs::create_directories(dir);
  const fs::path d(dir);
  write_text((d / "summary.csv").string(), csv_text(&c, 1));
  write_text((d / "summary.md").string(), kMarkdownTitle + markdown_text(&c, 1));
  write_campaign_json((d / "campaign.json").string(), c);
}

}  // namespace isect::fuzz
