// isect/fuzz/campaign.hpp — fuzz campaigns: every generated case against the oracle with every
// chosen method in both precisions; statistics whose merge is exact; findings streamed to disk.
//
// Output directory (issue 4):
//   summary.csv   primitive,method,precision,family,cases,false_miss,false_hit,boundary,nan_t,
//                 out_of_range,leaks,groups,bits_mean,bits_max,ulp_p50,ulp_p99,ulp_max
//   summary.md    the same, one Markdown table per primitive
//   findings/METHOD-PRECISION.csv   case rows + kind,class,hit,t,ulps: representatives (below)
//   campaign.json seed, version, families, methods, cases, wall time, cases per second, and the
//                 raw per-cell counters and ULP histograms that `merge` sums.
//
// Counting. A case is one case index (`--cases N` runs indices 0..N-1; a triangle edge or vertex
// group is one case). The summary's `cases` column counts (ray, shape) checks, so a group of n
// triangles adds n there. ULP statistics are over checks where the oracle says `interior` and the
// method hits with a finite t: |t - t*| in float32 ULPs (a double t rounded to float first) against
// the correctly rounded t*, and bits = log2(1 + ulps) as Herbie counts them.
//
// Exact merging. Counters are integers; bits are summed in fixed point (2^-20 bits, exact for
// ~5e11 checks per cell); ULPs go into a histogram with an exact bin for every value below 1024
// and 64 bins per octave above, so p50/p99 are exact below 1024 ULPs and are the lower edge of
// their 1/64-octave bin above (ulp_max is always exact). Summing shard histograms gives the
// unsharded histogram bit for bit.
//
// Findings. Every disagreement is counted in the summary, per method x precision x family x
// kind. The files hold representatives, at most `findings_per_cell` per (family, kind) of a
// (method, precision): the first ones by case index and a deterministic sample of the others (the
// smallest of a hash of (seed, case, cell)), plus per (family) the worst case by t error (kind
// worst_t, above the threshold or not). Both selections depend on the cases alone, not on the
// order they were found in: threads, shards, resume and merge give the same files. A leak counts
// as one finding with a row per member. --all-findings writes every finding as it is found.
//
// Sharding. Case indices come in chunks of kChunk; shard K of N owns the chunks c with
// c mod N == K-1. Case k is generated from (seed, k, family) alone, so it is the same case in
// whichever shard or thread owns it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "isect/fuzz/outdir.hpp"
#include "isect/registry.hpp"

namespace isect::fuzz {

constexpr std::uint64_t kChunk = 1024;

struct UlpHistogram {
  static constexpr int kExact = 1024;
  static constexpr int kPerOctave = 64;
  static constexpr int kBins = kExact + (64 - 10) * kPerOctave;
  std::array<std::uint64_t, kBins> bins{};

  static int bin_of(std::uint64_t ulps);
  static std::uint64_t bin_low(int bin);  // the smallest ULP count in the bin
  void add(std::uint64_t ulps) {  // the exact bins inline: nearly every check lands there
    ++bins[ulps < std::uint64_t(kExact) ? std::size_t(ulps) : std::size_t(bin_of(ulps))];
  }
  void merge(const UlpHistogram& o, std::size_t n = kBins);  // adds o's first n bins
  std::uint64_t count() const;
  // The q-quantile (0 < q <= 1): the smallest v with #{x <= v} >= ceil(q n), as a bin's low edge.
  std::uint64_t quantile(double q) const;
};

constexpr int kBitsFracBits = 20;  // fixed-point scale of the bits sum

// A cell's counters: every statistic but the ULP histogram (a campaign's workers keep these side
// by side, apart from the histograms' long tails).
struct CellCounters {
  std::uint64_t cases = 0, false_miss = 0, false_hit = 0, boundary = 0, nan_t = 0, out_of_range = 0;
  std::uint64_t leaks = 0, groups = 0;
  std::uint64_t t_error = 0;            // findings of kind t_error (ULPs above the threshold)
  std::uint64_t conservative_miss = 0;  // kConservative methods missing an oracle `boundary` hit
  std::uint64_t compared = 0;           // checks in the ULP statistics
  std::uint64_t bits_sum = 0;           // sum of log2(1+ulps) in units of 2^-kBitsFracBits
  std::uint64_t ulp_max = 0;

  void merge_counters(const CellCounters& o);
};

struct CellStats : CellCounters {
  UlpHistogram hist;

  void merge(const CellStats& o);
  double bits_mean() const;
  double bits_max() const;
};

struct SummaryCell {
  std::string method, precision, family;  // precision "f32" or "f64"
  CellStats s;
};

// A campaign's record: what campaign.json holds.
struct Campaign {
  Primitive primitive = Primitive::triangle;
  std::uint64_t seed = 1;
  std::string version;
  int generator_revision = 0;         // kGeneratorRevision of the generators that made the cases
  std::vector<std::string> families, methods;
  std::uint64_t cases_requested = 0;  // 0 for a --time campaign
  double time_limit = 0;              // seconds, 0 for a --cases campaign
  int shards = 1;
  std::vector<int> shards_done;       // 1-based shard numbers this record covers
  std::uint64_t t_error_ulps = 0;
  int threads = 1;
  std::uint64_t cases = 0;            // case indices done
  std::uint64_t checks = 0;           // (ray, shape) oracle checks done
  double wall_seconds = 0;
  bool interrupted = false;
  std::uint64_t oracle_calls = 0, oracle_fallbacks = 0;
  std::vector<SummaryCell> cells;            // families x methods x {f32, f64}, in that nesting order
  bool all_findings = false;                 // every finding written (else representatives)
  std::uint64_t findings_per_cell = 0;       // the representatives' cap per (family, kind)
  std::uint64_t slots_done = 0;              // chunk slots of this shard done (0..slots_done-1)

  bool complete_shard_set() const { return int(shards_done.size()) == shards; }

  double cases_per_second() const { return wall_seconds > 0 ? double(cases) / wall_seconds : 0; }
  const SummaryCell* find(const std::string& method, const std::string& precision, const std::string& family) const;
};

struct CampaignOptions {
  Primitive primitive = Primitive::triangle;
  std::string out_dir;
  std::uint64_t cases = 10'000'000;  // used when seconds == 0
  double seconds = 0;                // > 0: run until this much wall time has passed
  std::uint64_t seed = 1;
  std::vector<std::string> families;  // empty: every family
  std::vector<std::string> methods;   // empty: every method of the primitive
  int threads = 0;                    // 0: hardware concurrency
  int shard = 1, shards = 1;          // --shard K/N
  // A hit whose t is more than this many float32 ULPs from the correctly rounded t is written
  // as a `t_error` finding (it is in the ULP statistics either way).
  std::uint64_t t_error_ulps = 1024;
  std::uint64_t findings_per_cell = 2000;  // representatives per (family, kind); see above
  bool all_findings = false;               // every finding (today's unbounded files)
  OutMode out_mode = OutMode::fresh;       // an existing DIR: refused, replaced or resumed
  bool progress = true;                    // progress lines on stderr
  const std::atomic<bool>* stop = nullptr;  // set from outside (a signal handler) to interrupt
};

// Runs a campaign and writes every output file into options.out_dir (created). Throws
// std::invalid_argument on a bad option (unknown family or method, bad shard) and
// std::runtime_error when the output cannot be written. The result's `interrupted` says whether
// the stop flag ended it early.
Campaign run_campaign(const CampaignOptions& options);

// The files derived from a record.
void write_summary_csv(const std::string& path, const std::vector<Campaign>& campaigns);
void write_summary_md(const std::string& path, const std::vector<Campaign>& campaigns);
void write_campaign_json(const std::string& path, const Campaign& c);
Campaign read_campaign_json(const std::string& path);
// Writes summary.csv, summary.md and campaign.json of `c` into dir.
void write_outputs(const std::string& dir, const Campaign& c);

// Combines shard outputs (same primitive, seed, families, methods, threshold, findings mode;
// disjoint shards) into out_dir: summed statistics and the findings (representatives selected
// again from the shards', or every row). Every input file is checked: campaign.json, the set of
// findings files, every row (its columns, its case regenerated from seed and index, its shard,
// its counts against the statistics). Throws std::invalid_argument naming the file and line.
// An incomplete set of shards is refused unless allow_partial (the record then says which
// shards it covers, and summary.md says INCOMPLETE).
Campaign merge_campaigns(const std::vector<std::string>& dirs, const std::string& out_dir,
                         bool allow_partial = false, OutMode mode = OutMode::fresh);

// The kinds of findings rows: false_miss, false_hit, nan_t, out_of_range, t_error, leak, worst_t.
const std::vector<std::string>& finding_kinds();

// The summary as text: CSV (summary.csv's columns) or Markdown (one table per primitive).
std::string summary_csv(const std::vector<Campaign>& campaigns);
std::string summary_markdown(const std::vector<Campaign>& campaigns);

// Parses "K/N" (1 <= K <= N); throws std::invalid_argument.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace isect::fuzz
