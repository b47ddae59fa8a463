// Tests of campaigns: shards merge to the unsharded run, summary counts equal the findings rows,
// interrupted campaigns keep their findings, and every finding holds up against the exact oracle.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <type_traits>

#include "isect/box_slab_rcp.hpp"
#include "isect/casefile.hpp"
#include "isect/evaluate.hpp"
#include "isect/fp.hpp"
#include "isect/registry.hpp"
#include "isect/fuzz/campaign.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/oracle.hpp"
#include "isect/verdict.hpp"
#include "child_process.hpp"
#include "../../fuzz/src/lane_twins.hpp"  // the campaign's batch-kernel twins (private to isect_fuzz)

using namespace isect;
using namespace isect::fuzz;
namespace fs = std::filesystem;

namespace {

fs::path scratch_root() { return fs::temp_directory_path() / ("isect-test-fuzz-" + std::to_string(::getpid())); }
// The scratch outputs of this process are removed when the test program exits.
struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    fs::remove_all(scratch_root(), ec);
  }
} scratch_cleanup;

fs::path scratch(const std::string& name) {
  const fs::path p = scratch_root() / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// Each findings file's rows (header dropped), sorted: a campaign's findings as a multiset.
std::map<std::string, std::vector<std::string>> findings_of(const fs::path& dir) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& e : fs::directory_iterator(dir / "findings")) {
    auto l = lines(e.path());
    REQUIRE(!l.empty());
    l.erase(l.begin());
    std::sort(l.begin(), l.end());
    out[e.path().filename().string()] = l;
  }
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

// Checks that summary counts equal the findings rows (every finding, or min(count, cap)
// representatives and one worst_t row per cell with ULP statistics), kind by kind, for every
// (method, precision).
void check_counts_match_findings(const fs::path& dir, const Campaign& c) {
  for (const auto& method : c.methods)
    for (const char* prec : {"f32", "f64"}) {
      std::map<std::string, std::map<std::string, std::uint64_t>> by_family;  // family -> kind -> rows
      std::map<std::string, std::set<std::string>> leak_groups;              // family -> group ids
      const auto rows = lines(dir / "findings" / (method + "-" + prec + ".csv"));
      REQUIRE(!rows.empty());
      const auto head = fields(rows[0]);
      const std::size_t kind_col = std::find(head.begin(), head.end(), "kind") - head.begin();
      REQUIRE(kind_col < head.size());
      for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto f = fields(rows[i]);
        REQUIRE(f.size() == head.size());
        const std::string& id = f[0];
        const std::string family = id.substr(0, id.find_first_of("0123456789"));
        by_family[family][f[kind_col]]++;
        if (f[kind_col] == "leak") leak_groups[family].insert(id.substr(0, id.size() - 1));
      }
      for (const auto& fam : c.families) {
        const SummaryCell* cell = c.find(method, prec, fam);
        REQUIRE(cell);
        INFO(method << " " << prec << " " << fam);
        auto& k = by_family[fam];
        auto want = [&](std::uint64_t n) { return c.all_findings ? n : std::min<std::uint64_t>(n, c.findings_per_cell); };
        CHECK(want(cell->s.false_miss) == k["false_miss"]);
        CHECK(want(cell->s.false_hit) == k["false_hit"]);
        CHECK(want(cell->s.nan_t) == k["nan_t"]);
        CHECK(want(cell->s.out_of_range) == k["out_of_range"]);
        CHECK(want(cell->s.t_error) == k["t_error"]);
        CHECK(want(cell->s.leaks) == leak_groups[fam].size());
        CHECK(k["worst_t"] == (c.all_findings || cell->s.compared == 0 ? 0u : 1u));
        CHECK(cell->s.compared == cell->s.hist.count());
      }
    }
}

CampaignOptions small(Primitive p, const fs::path& out, std::uint64_t cases) {
  CampaignOptions o;
  o.primitive = p;
  o.out_dir = out.string();
  o.cases = cases;
  o.seed = 20261213;
  o.threads = 2;
  o.progress = false;
  o.t_error_ulps = 64;  // low, so t_error rows appear in small runs
  o.findings_per_cell = 16;  // small, so the cap is reached in small runs
  return o;
}

}  // namespace

TEST_CASE("fuzz::UlpHistogram: exact bins below 1024, 64 per octave above, exact merge", "[fuzz]") {
  for (std::uint64_t v : {0ull, 1ull, 1023ull, 1024ull, 1025ull, 2047ull, 2048ull, 123456789ull, ~0ull}) {
    const int b = UlpHistogram::bin_of(v);
    REQUIRE(b >= 0);
    REQUIRE(b < UlpHistogram::kBins);
    REQUIRE(UlpHistogram::bin_low(b) <= v);
    if (b + 1 < UlpHistogram::kBins) REQUIRE(UlpHistogram::bin_low(b + 1) > v);
    if (v < 1024) REQUIRE(UlpHistogram::bin_low(b) == v);
  }
  UlpHistogram a, b, ab;
  for (std::uint64_t v = 0; v < 100; ++v) { a.add(v); ab.add(v); }
  for (std::uint64_t v = 0; v < 100; ++v) { b.add(v * 1000); ab.add(v * 1000); }
  a.merge(b);
  REQUIRE(a.bins == ab.bins);
  UlpHistogram h;
  for (std::uint64_t v = 1; v <= 100; ++v) h.add(v);
  REQUIRE(h.quantile(0.5) == 50);
  REQUIRE(h.quantile(0.99) == 99);
  REQUIRE(h.quantile(1.0) == 100);
}

TEST_CASE("fuzz::parse_shard: K/N with 1 <= K <= N", "[fuzz]") {
  REQUIRE(parse_shard("1/1") == std::pair<int, int>(1, 1));
  REQUIRE(parse_shard("3/4") == std::pair<int, int>(3, 4));
  REQUIRE_THROWS_AS(parse_shard("0/4"), std::invalid_argument);
  REQUIRE_THROWS_AS(parse_shard("5/4"), std::invalid_argument);
  REQUIRE_THROWS_AS(parse_shard("2"), std::invalid_argument);
  REQUIRE_THROWS_AS(parse_shard("1/2x"), std::invalid_argument);
}

TEST_CASE("fuzz::merge_campaigns: shards merged equal the unsharded run exactly", "[fuzz]") {
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch}) {
    if (method_count(p) == 0) continue;
    INFO(primitive_name(p));
    const fs::path root = scratch(std::string("shards-") + primitive_name(p));
    const std::uint64_t N = 9000;  // not a multiple of the chunk size
    auto whole = small(p, root / "whole", N);
    whole.threads = 1;
    const Campaign w = run_campaign(whole);
    REQUIRE(w.cases == N);
    std::vector<std::string> dirs;
    std::uint64_t sum = 0;
    for (int k = 1; k <= 3; ++k) {
      auto o = small(p, root / ("shard" + std::to_string(k)), N);
      o.shard = k;
      o.shards = 3;
      sum += run_campaign(o).cases;
      dirs.push_back(o.out_dir);
    }
    REQUIRE(sum == N);  // together the shards cover exactly the cases of the unsharded run
    const Campaign m = merge_campaigns(dirs, (root / "merged").string());
    REQUIRE(m.cases == N);
    REQUIRE(m.checks == w.checks);
    REQUIRE(m.shards_done == std::vector<int>{1, 2, 3});
    REQUIRE(slurp(root / "merged" / "summary.csv") == slurp(root / "whole" / "summary.csv"));
    REQUIRE(findings_of(root / "merged") == findings_of(root / "whole"));
    for (std::size_t i = 0; i < w.cells.size(); ++i) {
      REQUIRE(m.cells[i].s.hist.bins == w.cells[i].s.hist.bins);
      REQUIRE(m.cells[i].s.bits_sum == w.cells[i].s.bits_sum);
    }
    // A shard given twice is refused.
    REQUIRE_THROWS_AS(merge_campaigns({dirs[0], dirs[0]}, (root / "bad").string()), std::invalid_argument);
    // So is a shard of another campaign.
    auto other = small(p, root / "other", N);
    other.seed = 1;
    other.shard = 2;
    other.shards = 3;
    run_campaign(other);
    REQUIRE_THROWS_AS(merge_campaigns({dirs[0], other.out_dir}, (root / "bad2").string()), std::invalid_argument);
  }
}

TEST_CASE("fuzz: a record names its generator revision, and merge and resume refuse another", "[fuzz]") {
  const fs::path root = scratch("revision");
  auto a = small(Primitive::box, root / "a", 3000);
  a.shards = 2;
  const Campaign ca = run_campaign(a);
  REQUIRE(ca.generator_revision == kGeneratorRevision);
  REQUIRE(read_campaign_json((root / "a" / "campaign.json").string()).generator_revision == kGeneratorRevision);
  auto b = a;
  b.out_dir = (root / "b").string();
  b.shard = 2;
  run_campaign(b);
  REQUIRE(merge_campaigns({a.out_dir, b.out_dir}, (root / "ab").string()).generator_revision == kGeneratorRevision);
  // Shard 2 recorded as another revision's (a record without the field was made by revision 1).
  const fs::path json = root / "b" / "campaign.json";
  std::string text = slurp(json);
  const std::string field = "\"generator_revision\": " + std::to_string(kGeneratorRevision) + ",\n";
  const std::size_t at = text.find(field);
  REQUIRE(at != std::string::npos);
  text.erase(at, field.size());
  std::ofstream(json, std::ios::binary | std::ios::trunc) << text;
  REQUIRE(read_campaign_json(json.string()).generator_revision == 1);
  try {
    merge_campaigns({a.out_dir, b.out_dir}, (root / "ab2").string());
    FAIL("merged shards of two generator revisions");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains(b.out_dir) && Catch::Contains("generator revision 1") &&
                             Catch::Contains("revision " + std::to_string(kGeneratorRevision)));
  }
  CHECK(!fs::exists(root / "ab2" / "summary.csv"));
  // An interrupted record of another revision is not resumed.
  auto r = small(Primitive::box, root / "r", 3000);
  r.cases = 2000000;
  std::atomic<bool> stop{true};  // stops after the first chunks
  r.stop = &stop;
  const Campaign cr = run_campaign(r);
  REQUIRE(cr.interrupted);
  const fs::path rj = root / "r" / "campaign.json";
  std::string rt = slurp(rj);
  const std::size_t ra = rt.find(field);
  REQUIRE(ra != std::string::npos);
  rt.replace(ra, field.size(), "\"generator_revision\": 1,\n");
  std::ofstream(rj, std::ios::binary | std::ios::trunc) << rt;
  auto again = r;
  again.stop = nullptr;
  again.out_mode = OutMode::resume;
  try {
    run_campaign(again);
    FAIL("resumed a record of another generator revision");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("--resume") && Catch::Contains("generator revision 1"));
  }
}

TEST_CASE("fuzz::run_campaign: reruns and thread counts give the same statistics and findings", "[fuzz]") {
  const fs::path root = scratch("rerun");
  auto a = small(Primitive::triangle, root / "a", 5000);
  a.threads = 1;
  auto b = small(Primitive::triangle, root / "b", 5000);
  b.threads = 2;
  // Four threads also write the files in four ranges of cases (write_representatives).
  auto e4 = small(Primitive::triangle, root / "e", 5000);
  e4.threads = 4;
  run_campaign(a);
  run_campaign(b);
  run_campaign(e4);
  REQUIRE(slurp(root / "a" / "summary.csv") == slurp(root / "b" / "summary.csv"));
  REQUIRE(slurp(root / "a" / "summary.csv") == slurp(root / "e" / "summary.csv"));
  // The representatives are the same files byte for byte (sorted, selected by case alone).
  for (const auto& e : fs::directory_iterator(root / "a" / "findings")) {
    REQUIRE(slurp(e.path()) == slurp(root / "b" / "findings" / e.path().filename()));
    REQUIRE(slurp(e.path()) == slurp(root / "e" / "findings" / e.path().filename()));
  }
  // --all-findings: every finding, the same set in any thread count.
  auto c = small(Primitive::triangle, root / "c", 5000);
  c.threads = 1;
  c.all_findings = true;
  auto d = c;
  d.out_dir = (root / "d").string();
  d.threads = 2;
  const Campaign cc = run_campaign(c);
  run_campaign(d);
  REQUIRE(findings_of(root / "c") == findings_of(root / "d"));
  check_counts_match_findings(root / "c", cc);
}

// Checks that a findings file's rows are in order: by case, then a leak group's rows (member by
// member), then member and kind, each (case, member, kind) once.
void check_rows_in_order(const fs::path& file) {
  INFO(file.string());
  const std::vector<std::string> kinds = {"false_miss", "false_hit", "nan_t", "out_of_range", "t_error", "leak", "worst_t"};
  std::tuple<std::uint64_t, int, int, int> prev{0, -2, 0, 0};
  std::string out_of_order;  // the first row out of order
  std::size_t n = 0;
  for (const std::string& row : lines(file)) {
    if (n++ == 0) continue;  // the header
    std::vector<std::string> col;
    std::stringstream ss(row);
    for (std::string x; std::getline(ss, x, ',');) col.push_back(x);
    const std::string& id = col.at(0);
    const std::size_t d = id.find_first_of("0123456789"), e = id.find_first_not_of("0123456789", d);
    if (col.size() < 22 || d == std::string::npos) FAIL("row " << n << " is not a triangle finding: " << row);
    const std::uint64_t k = std::stoull(id.substr(d, e - d));
    const int member = e == std::string::npos ? -1 : id[e] - 'a';
    const int kind = int(std::find(kinds.begin(), kinds.end(), col[18]) - kinds.begin());
    if (kind == int(kinds.size())) FAIL("row " << n << ": kind " << col[18]);
    const bool leak = col[18] == "leak";
    const std::tuple<std::uint64_t, int, int, int> key{k, leak ? -1 : member, kind, leak ? member : 0};
    if (n > 2 && !(prev < key) && out_of_order.empty()) out_of_order = "row " + std::to_string(n) + ": " + id + " " + col[18];
    prev = key;
  }
  CHECK(out_of_order == "");
  CHECK(n > 1);
}

TEST_CASE("fuzz::run_campaign: files of many ranges are the same bytes on 1, 2 and 5 threads", "[fuzz]") {
  // write_representatives cuts the rows into ranges of about 4096 rows by case; its workers
  // format ranges side by side and append them in turn. Enough rows here for several ranges per
  // worker.
  const fs::path root = scratch("ranges");
  std::vector<std::string> dirs;
  Campaign one;
  for (int threads : {1, 2, 5}) {
    auto o = small(Primitive::triangle, root / ("t" + std::to_string(threads)), 40000);
    o.findings_per_cell = 1000;
    o.threads = threads;
    const Campaign c = run_campaign(o);
    if (threads == 1) one = c;
    dirs.push_back(o.out_dir);
  }
  check_counts_match_findings(dirs[0], one);  // no row lost or doubled at a range's edge
  // Read back through the checker (every row's case regenerated): a merge of the one shard.
  merge_campaigns({dirs[0]}, (root / "merged").string());
  REQUIRE(findings_of(root / "merged") == findings_of(dirs[0]));
  std::size_t rows = 0;
  for (const auto& e : fs::directory_iterator(fs::path(dirs[0]) / "findings")) {
    const std::string text = slurp(e.path());
    rows += std::size_t(std::count(text.begin(), text.end(), '\n')) - 1;
    for (std::size_t i = 1; i < dirs.size(); ++i) REQUIRE(text == slurp(fs::path(dirs[i]) / "findings" / e.path().filename()));
    if (text.size() > 100000) check_rows_in_order(e.path());  // the large files: rows of many ranges
  }
  INFO("rows " << rows);
  CHECK(rows > 5 * 4096);
}

TEST_CASE("fuzz::run_campaign: representatives are bounded per cell, every finding is still counted", "[fuzz]") {
  const fs::path root = scratch("bounded");
  auto o = small(Primitive::triangle, root / "b", 30000);
  o.findings_per_cell = 10;
  const Campaign c = run_campaign(o);
  check_counts_match_findings(root / "b", c);
  std::uint64_t counted = 0, rows = 0;
  for (const auto& cell : c.cells) counted += cell.s.false_miss + cell.s.false_hit + cell.s.t_error;
  for (const auto& [name, r] : findings_of(root / "b")) rows += r.size();
  INFO("counted " << counted << ", rows " << rows);
  CHECK(counted > 10 * rows / 10);  // more findings counted than any file could hold at this cap
  // At this cap the selections are cut back to their quota many times (each part a buffer of
  // a quarter again its quota): other thread counts, and shards merged, cut in other places and
  // orders and must still select the same rows.
  for (int threads : {1, 3}) {
    auto t = o;
    t.out_dir = (root / ("t" + std::to_string(threads))).string();
    t.threads = threads;
    run_campaign(t);
    REQUIRE(findings_of(root / ("t" + std::to_string(threads))) == findings_of(root / "b"));
  }
  std::vector<std::string> shard_dirs;
  for (int k = 1; k <= 2; ++k) {
    auto sh = o;
    sh.out_dir = (root / ("s" + std::to_string(k))).string();
    sh.shard = k;
    sh.shards = 2;
    run_campaign(sh);
    shard_dirs.push_back(sh.out_dir);
  }
  merge_campaigns(shard_dirs, (root / "merged").string());
  REQUIRE(findings_of(root / "merged") == findings_of(root / "b"));
  // The first half of a full cell are the smallest case indices found.
  auto all = o;
  all.out_dir = (root / "all").string();
  all.all_findings = true;
  run_campaign(all);
  // method-prec/family/kind -> (case index, group member)
  std::map<std::string, std::set<std::pair<std::uint64_t, int>>> every, kept;
  auto index_of = [](const std::string& id) {
    const std::size_t d = id.find_first_of("0123456789");
    const bool member = std::isalpha(static_cast<unsigned char>(id.back()));
    return std::make_pair(std::uint64_t(std::stoull(id.substr(d))), member ? id.back() - 'a' : -1);
  };
  for (const char* sub : {"all", "b"})
    for (const auto& [name, r] : findings_of(root / sub))
      for (const auto& row : r) {
        const auto f = fields(row);
        const std::string id = f[0], kind = f[f.size() - 5];
        if (kind == "worst_t" || kind == "leak") continue;
        const std::string fam = id.substr(0, id.find_first_of("0123456789"));
        (std::string(sub) == "all" ? every : kept)[name + "/" + fam + "/" + kind].insert(index_of(id));
      }
  int full = 0;
  for (const auto& [key, ks] : kept) {
    INFO(key);
    const auto& e = every[key];
    REQUIRE(std::includes(e.begin(), e.end(), ks.begin(), ks.end()));
    if (e.size() > 10) {
      ++full;
      REQUIRE(ks.size() == 10);
      auto it = e.begin();
      for (int i = 0; i < 5; ++i, ++it) CHECK(ks.count(*it));  // the first five by index
    } else {
      REQUIRE(ks == e);
    }
  }
  CHECK(full > 0);
}

TEST_CASE("fuzz::run_campaign: summary counts equal the findings rows, and the output files are complete", "[fuzz]") {
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch}) {
    if (method_count(p) == 0) continue;
    INFO(primitive_name(p));
    const fs::path dir = scratch(std::string("counts-") + primitive_name(p));
    const Campaign c = run_campaign(small(p, dir, 12000));
    REQUIRE(c.cases == 12000);
    REQUIRE(!c.interrupted);
    REQUIRE(c.families == family_names(p));
    REQUIRE(c.cells.size() == c.families.size() * c.methods.size() * 2);
    check_counts_match_findings(dir, c);
    // summary.csv: the columns, one row per cell.
    const auto sum = lines(dir / "summary.csv");
    REQUIRE(sum[0] == "primitive,method,precision,family,cases,false_miss,false_hit,boundary,nan_t,"
                      "out_of_range,leaks,groups,bits_mean,bits_max,ulp_p50,ulp_p99,ulp_max");
    REQUIRE(sum.size() == c.cells.size() + 1);
    REQUIRE(fs::exists(dir / "summary.md"));
    // campaign.json round-trips.
    const Campaign back = read_campaign_json((dir / "campaign.json").string());
    REQUIRE(back.cases == c.cases);
    REQUIRE(back.seed == c.seed);
    REQUIRE(back.methods == c.methods);
    REQUIRE(summary_csv({back}) == summary_csv({c}));
    REQUIRE(back.cases_per_second() > 0);
  }
}

TEST_CASE("fuzz::run_campaign: the stop flag interrupts, keeps the findings and writes a summary of the cases done", "[fuzz]") {
  const fs::path dir = scratch("stopflag");
  std::atomic<bool> stop{false};
  auto o = small(Primitive::triangle, dir, 0);
  o.seconds = 60;  // would run for a minute
  o.stop = &stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    stop.store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const Campaign c = run_campaign(o);
  stopper.join();
  REQUIRE(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20));
  REQUIRE(c.interrupted);
  REQUIRE(c.cases > 0);
  const Campaign back = read_campaign_json((dir / "campaign.json").string());
  REQUIRE(back.interrupted);
  REQUIRE(back.cases == c.cases);
  check_counts_match_findings(dir, back);
}

TEST_CASE("fuzz::run_campaign: every finding holds up against the exact oracle and the method itself", "[fuzz]") {
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch}) {
    if (method_count(p) == 0) continue;
    INFO(primitive_name(p));
    const fs::path dir = scratch(std::string("recheck-") + primitive_name(p));
    const Campaign c = run_campaign(small(p, dir, 6000));
    std::size_t checked = 0;
    for (std::size_t mi = 0; mi < c.methods.size(); ++mi)
      for (io::Precision prec : {io::Precision::f32, io::Precision::f64}) {
        const std::string file = (dir / "findings" / (c.methods[mi] + "-" + io::precision_name(prec) + ".csv")).string();
        std::size_t index = 0;
        while (index < method_count(p) && c.methods[mi] != method_info(p, index).name) ++index;
        REQUIRE(index < method_count(p));
        const auto rows = io::read_case_file(file, p);  // the findings are valid case files
        std::size_t n = 0;
        for (const auto& row : rows) {
          if (++n > 300) break;  // enough per file to stay fast
          INFO(file << ":" << row.line << " " << row.id);
          REQUIRE(row.extra.size() == 5);
          const std::string& kind = row.extra[0];
          const std::string& cls = row.extra[1];
          oracle::Answer exact;
          switch (p) {
            case Primitive::triangle: exact = oracle::triangle_exact(io::ray_of(row), io::triangle_of(row)); break;
            case Primitive::box: exact = oracle::box_exact(io::ray_of(row), io::box_of(row)); break;
            case Primitive::sphere: exact = oracle::sphere_exact(io::ray_of(row), io::sphere_of(row)); break;
            case Primitive::patch: exact = oracle::patch_exact(io::ray_of(row), io::patch_of(row)); break;
          }
          REQUIRE(cls == oracle::class_name(exact.cls));
          if (kind == "false_miss") REQUIRE(exact.cls == oracle::Class::interior);
          if (kind == "false_hit") REQUIRE((exact.cls == oracle::Class::miss || exact.cls == oracle::Class::invalid));
          // The method, run again through the generic evaluator, gives the recorded hit.
          const io::MethodAnswer m = io::evaluate(p, index, prec, row);
          REQUIRE(m.hit == (row.extra[2] == "1"));
          if (kind == "false_miss" || kind == "leak") REQUIRE_FALSE(m.hit);
          if (kind == "false_hit" || kind == "t_error" || kind == "worst_t") REQUIRE(m.hit);
          ++checked;
        }
      }
    REQUIRE(checked > 0);
  }
}

TEST_CASE("fuzz::run_campaign: a leak is a group whose exact union is hit and the method hits none of it", "[fuzz]") {
  const fs::path dir = scratch("leaks");
  auto o = small(Primitive::triangle, dir, 20000);
  o.families = {"edge", "vertex"};
  const Campaign c = run_campaign(o);
  std::size_t groups_checked = 0;
  for (const auto& method : c.methods) {
    std::map<std::string, std::vector<io::CaseRow>> groups;
    for (const auto& row : io::read_case_file((dir / "findings" / (method + "-f32.csv")).string(), Primitive::triangle))
      if (row.extra[0] == "leak") groups[row.id.substr(0, row.id.size() - 1)].push_back(row);
    for (const auto& [prefix, rows] : groups) {
      INFO(method << " " << prefix);
      REQUIRE(rows.size() >= 2);
      bool exact_hit = false;
      for (const auto& row : rows) {
        exact_hit = exact_hit || oracle::triangle_exact(io::ray_of(row), io::triangle_of(row)).hit();
        // Same ray for every member of the group.
        REQUIRE(std::equal(row.ray, row.ray + 8, rows[0].ray));
      }
      REQUIRE(exact_hit);
      ++groups_checked;
    }
  }
  // A watertight method (contract flag) never leaks.
  for (const auto& m : triangle_methods())
    if (m.info.contract & kWatertight)
      for (const char* prec : {"f32", "f64"}) {
        const SummaryCell* e = c.find(m.info.name, prec, "edge");
        const SummaryCell* v = c.find(m.info.name, prec, "vertex");
        REQUIRE(e);
        REQUIRE(v);
        INFO(m.info.name << " " << prec);
        CHECK(e->s.leaks == 0);
        CHECK(v->s.leaks == 0);
        CHECK(e->s.groups > 0);
      }
  INFO("leak groups re-checked: " << groups_checked);
  SUCCEED();
}

TEST_CASE("isect fuzz: SIGINT stops a campaign, keeps its findings, writes its summary, exits non-zero", "[fuzz]") {
  const std::string bin = std::string(ISECT_BIN_DIR) + "/isect";
  REQUIRE(fs::exists(bin));  // build the `isect` target with test_fuzz
  const fs::path dir = scratch("sigint");
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (devnull >= 0) ::dup2(devnull, 2);
    ::execl(bin.c_str(), bin.c_str(), "fuzz", "triangle", "--out", dir.c_str(), "--time", "60", "--threads", "2",
            "--seed", "5", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  wait_for_handler(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  REQUIRE(::kill(pid, SIGINT) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 1);
  REQUIRE(fs::exists(dir / "summary.csv"));
  REQUIRE(fs::exists(dir / "summary.md"));
  const Campaign c = read_campaign_json((dir / "campaign.json").string());
  REQUIRE(c.interrupted);
  REQUIRE(c.cases > 0);
  check_counts_match_findings(dir, c);
}

namespace {
std::string run_output(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  status = ::pclose(p);
  return out;
}
}  // namespace

TEST_CASE("isect fuzz merge and isect table accuracy: the CLI merges shards and prints the campaign's table", "[fuzz]") {
  const std::string bin = std::string(ISECT_BIN_DIR) + "/isect";
  REQUIRE(fs::exists(bin));
  const fs::path root = scratch("cli-table");
  int st = 0;
  for (const char* shard : {"1/2", "2/2"}) {
    const std::string dir = (root / (std::string("s") + shard[0])).string();
    run_output(bin + " fuzz box --out " + dir + " --cases 5000 --seed 3 -q --shard " + shard, st);
    REQUIRE(st == 0);
  }
  run_output(bin + " fuzz box --out " + (root / "whole").string() + " --cases 5000 --seed 3 -q", st);
  REQUIRE(st == 0);
  run_output(bin + " fuzz merge --out " + (root / "merged").string() + " " + (root / "s1").string() + " " +
                 (root / "s2").string() + " 2>/dev/null",
             st);
  REQUIRE(st == 0);
  REQUIRE(slurp(root / "merged" / "summary.csv") == slurp(root / "whole" / "summary.csv"));
  const std::string csv = run_output(bin + " table accuracy --format csv --from " + (root / "merged").string(), st);
  REQUIRE(st == 0);
  REQUIRE(csv == slurp(root / "whole" / "summary.csv"));
  const std::string md = run_output(bin + " table accuracy --from " + root.string(), st);  // a directory of outputs
  REQUIRE(st == 0);
  REQUIRE(md.find("## box") != std::string::npos);
  REQUIRE(md.find("| slab_robust | f32 | edge |") != std::string::npos);
  run_output(bin + " table accuracy --format xml --from " + (root / "whole").string() + " 2>/dev/null", st);
  REQUIRE(WEXITSTATUS(st) == 2);
  run_output(bin + " fuzz box --out " + (root / "bad").string() + " --shard 3/2 2>/dev/null", st);
  REQUIRE(WEXITSTATUS(st) == 2);
}

TEST_CASE("fuzz::run_campaign: a box campaign holds the BVH node tests, with no false or conservative miss", "[fuzz]") {
  const fs::path root = scratch("node-tests");
  auto o = small(Primitive::box, root / "box", 20000);  // seconds under the sanitizers
  const Campaign c = run_campaign(o);
  for (const char* m : {"slab_robust_rcp", "slab_robust_rcp_folded", "slab_robust_rcp_narrow"}) {
    INFO(m);
    REQUIRE(std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end());
    std::uint64_t cases = 0;
    for (const SummaryCell& cell : c.cells) {
      if (cell.method != m) continue;
      INFO(cell.precision << " " << cell.family);
      cases += cell.s.cases;
      CHECK(cell.s.false_miss == 0);
      CHECK(cell.s.conservative_miss == 0);
    }
    CHECK(cases == 2 * c.cases);
  }
}

// The campaign answers the node-test rows from one box::rcp_ray per case and precision; that twin
// must return exactly the registry row's bits on every family's cases (bits: NaN, Inf, zeros).
TEST_CASE("box::slab_robust_rcp_form on a prepared ray: the registry rows' bits on every box family", "[fuzz]") {
  const auto methods = box_methods();
  auto same = [](const auto& a, const auto& b) {
    return a.hit == b.hit && std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && std::memcmp(&a.t_exit, &b.t_exit, sizeof a.t_exit) == 0;
  };
  int rows = 0;
  for (box::RcpForm f : {box::RcpForm::narrow, box::RcpForm::folded, box::RcpForm::widening}) {
    const BoxMethod* m = methods.find(box::rcp_form_name(f));
    REQUIRE(m != nullptr);
    ++rows;
    for (int fam = 0; fam < int(family_names(Primitive::box).size()); ++fam)
      for (std::uint64_t k = 0; k < 3000; ++k) {
        BoxCase c;
        generate(fam, 7, k, c);
        const Ray<double> r64{vec3<double>(c.ray.o), vec3<double>(c.ray.d), double(c.ray.tmin), double(c.ray.tmax)};
        const Box<double> b64{vec3<double>(c.box.lo), vec3<double>(c.box.hi)};
        INFO(m->info.name << " " << family_names(Primitive::box)[std::size_t(fam)] << " case " << k);
        REQUIRE(same(box::slab_robust_rcp_form(c.ray, box::rcp_ray(c.ray), c.box, f), m->f32(c.ray, c.box)));
        REQUIRE(same(box::slab_robust_rcp_form(r64, box::rcp_ray(r64), b64, f), m->f64(r64, b64)));
      }
  }
  REQUIRE(rows == 3);
}

// The campaign takes the answers of some methods from the library's batch kernels: the (case,
// member) pairs of a batch eight side by side, single-shape cases and triangle group members alike,
// in float and (triangles, patches) in double on the widened input. Each must give the registry
// method's hit and t bits on every family, or the campaign would count something else than the
// method.
Triangle<double> widen_shape(const Triangle<float>& t) { return {vec3<double>(t.a), vec3<double>(t.b), vec3<double>(t.c)}; }
Patch<double> widen_shape(const Patch<float>& p) {
  return {vec3<double>(p.p00), vec3<double>(p.p10), vec3<double>(p.p01), vec3<double>(p.p11)};
}
Ray<double> widen_ray(const Ray<float>& r) { return {vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)}; }
template <class Case, bool Double = false, class Methods, class LanesOf, class ShapeOf>
int check_lanes(Primitive p, const Methods& methods, LanesOf lanes_of, ShapeOf shape_of) {
  using T = std::conditional_t<Double, double, float>;
  int twins = 0;
  for (const auto& m : methods) {
    const auto lanes = lanes_of(m.info.name);
    if (!lanes) continue;
    ++twins;
    for (int fam = 0; fam < int(family_names(p).size()); ++fam) {
      std::uint64_t k = 0;
      for (int b = 0; b < 200; ++b) {
        const int n = 1 + b % 8;  // 1..8 lanes
        Ray<float> rays[8];
        std::remove_cv_t<std::remove_reference_t<decltype(shape_of(Case{}, 0))>> shapes[8];
        for (int i = 0; i < n;) {  // the members of consecutive cases, as a campaign packs them
          Case c;
          generate(fam, 11, k++, c);
          int members = 1;
          if constexpr (std::is_same_v<Case, TriangleCase>) members = c.count;
          for (int j = 0; j < members && i < n; ++j, ++i) {
            rays[i] = c.ray;
            shapes[i] = shape_of(c, j);
          }
        }
        unsigned hits = ~0u;
        T t[8];
        Pairs8<std::remove_cv_t<std::remove_reference_t<decltype(shape_of(Case{}, 0))>>> pairs;
        set_pairs(pairs, rays, shapes, n);
        lanes(pairs, n, hits, t);
        REQUIRE((hits >> n) == 0u);  // only the n pairs' bits
        for (int i = 0; i < n; ++i) {
          const auto h = [&] {
            if constexpr (Double) return m.f64(widen_ray(rays[i]), widen_shape(shapes[i]));
            else return m.f32(rays[i], shapes[i]);
          }();
          INFO(m.info.name << (Double ? " f64 " : " f32 ") << family_names(p)[std::size_t(fam)] << " batch " << b << " lane " << i);
          REQUIRE(((hits >> i) & 1u) == unsigned(h.hit));
          REQUIRE(std::memcmp(&t[i], &h.t, sizeof(T)) == 0);
        }
      }
    }
  }
  return twins;
}

TEST_CASE("fuzz lanes: the batch kernels a campaign uses give the registry methods' bits", "[fuzz]") {
  CHECK(check_lanes<TriangleCase>(Primitive::triangle, triangle_methods(), triangle_lanes_f32,
                                  [](const TriangleCase& c, int j) { return c.tri[j]; }) == 7);
  CHECK(check_lanes<TriangleCase, true>(Primitive::triangle, triangle_methods(), triangle_lanes_f64,
                                        [](const TriangleCase& c, int j) { return c.tri[j]; }) == 7);
  CHECK(check_lanes<BoxCase>(Primitive::box, box_methods(), box_lanes_f32, [](const BoxCase& c, int) { return c.box; }) == 2);
  CHECK(check_lanes<SphereCase>(Primitive::sphere, sphere_methods(), sphere_lanes_f32,
                                [](const SphereCase& c, int) { return c.sphere; }) == 2);
  CHECK(check_lanes<PatchCase>(Primitive::patch, patch_methods(), patch_lanes_f32,
                               [](const PatchCase& c, int) { return c.patch; }) == 4);
  CHECK(check_lanes<PatchCase, true>(Primitive::patch, patch_methods(), patch_lanes_f64,
                                     [](const PatchCase& c, int) { return c.patch; }) == 4);
}

// Every count of a campaign's summary, recounted here one (case, member, method, precision) at a
// time with the registry's scalar functions, the oracle and oracle::verdict(), as the campaign
// defines them (fuzz/README.md): the campaign's batched per-case path (lanes twins, hit words,
// the inline counts and check_rest) must give exactly these numbers, every histogram bin included.
namespace {
using ::widen_shape;  // the triangle's and the patch's, above
Box<double> widen_shape(const Box<float>& b) { return {vec3<double>(b.lo), vec3<double>(b.hi)}; }
Sphere<double> widen_shape(const Sphere<float>& s) { return {vec3<double>(s.c), double(s.r)}; }
int members_of(const TriangleCase& c) { return c.count; }
template <class Case> int members_of(const Case&) { return 1; }
const Triangle<float>& member_of(const TriangleCase& c, int j) { return c.tri[j]; }
const Box<float>& member_of(const BoxCase& c, int) { return c.box; }
const Sphere<float>& member_of(const SphereCase& c, int) { return c.sphere; }
const Patch<float>& member_of(const PatchCase& c, int) { return c.patch; }
oracle::Answer exact_of(const Ray<float>& r, const Triangle<float>& s) { return oracle::triangle(r, s, oracle::kT32); }
oracle::Answer exact_of(const Ray<float>& r, const Box<float>& s) { return oracle::box(r, s, oracle::kT32); }
oracle::Answer exact_of(const Ray<float>& r, const Sphere<float>& s) { return oracle::sphere(r, s, oracle::kT32); }
oracle::Answer exact_of(const Ray<float>& r, const Patch<float>& s) { return oracle::patch(r, s, oracle::kT32); }

template <class Case, class Methods>
void recount(Primitive p, const Methods& methods, const std::vector<std::string>& fams, std::uint64_t seed,
             std::uint64_t cases, const Campaign& c, std::uint64_t t_error_ulps) {
  const auto& names = family_names(p);
  std::map<std::tuple<std::string, int, std::string>, CellStats> want;  // (method, precision, family)
  for (std::uint64_t k = 0; k < cases; ++k) {
    const std::string& fam = fams[k % fams.size()];
    const int f = int(std::find(names.begin(), names.end(), fam) - names.begin());
    Case cs;
    generate(f, seed, k, cs);
    const int n = members_of(cs);
    oracle::Answer a[kMaxGroup];
    bool union_hit = false;
    for (int j = 0; j < n; ++j) {
      a[j] = exact_of(cs.ray, member_of(cs, j));
      union_hit = union_hit || a[j].hit();
    }
    const Ray<double> r64{vec3<double>(cs.ray.o), vec3<double>(cs.ray.d), double(cs.ray.tmin), double(cs.ray.tmax)};
    for (const auto& m : methods)
      for (int prec = 0; prec < 2; ++prec) {
        CellStats& s = want[{m.info.name, prec, fam}];
        bool any = false;
        for (int j = 0; j < n; ++j) {
          bool hit;
          double t;
          if (prec == 0) {
            const auto h = m.f32(cs.ray, member_of(cs, j));
            hit = h.hit;
            t = double(h.t);
          } else {
            const auto h = m.f64(r64, widen_shape(member_of(cs, j)));
            hit = h.hit;
            t = h.t;
          }
          any = any || hit;
          ++s.cases;
          if (a[j].cls == oracle::Class::boundary) ++s.boundary;
          bool t_ok = true;
          if (hit && std::isnan(t)) {
            ++s.nan_t;
            t_ok = false;
          } else if (hit && !(t >= r64.tmin && t <= r64.tmax && std::isfinite(t))) {
            ++s.out_of_range;
            t_ok = false;
          }
          switch (oracle::verdict(hit, a[j].cls, m.info.contract)) {
            case oracle::Verdict::false_miss: ++s.false_miss; break;
            case oracle::Verdict::false_hit: ++s.false_hit; break;
            case oracle::Verdict::boundary_miss: ++s.conservative_miss; break;
            case oracle::Verdict::right:
            case oracle::Verdict::either:
              if (a[j].cls == oracle::Class::interior && hit && t_ok) {
                const std::uint64_t u = ulp_distance(float(t), a[j].t32);
                ++s.compared;
                s.hist.add(u);
                s.bits_sum += std::uint64_t(std::llround(std::log2(1.0 + double(u)) * (1 << kBitsFracBits)));
                s.ulp_max = std::max(s.ulp_max, u);
                if (u > t_error_ulps) ++s.t_error;
              }
              break;
          }
        }
        if (is_group_family(p, f) && union_hit) {
          ++s.groups;
          if (!any) ++s.leaks;
        }
      }
  }
  std::size_t cells = 0;
  for (const auto& [key, s] : want) {
    const auto& [method, prec, fam] = key;
    const SummaryCell* got = c.find(method, prec == 0 ? "f32" : "f64", fam);
    REQUIRE(got);
    INFO(primitive_name(p) << " " << method << (prec == 0 ? " f32 " : " f64 ") << fam);
    using C = CellCounters;
    const std::pair<const char*, std::uint64_t C::*> counters[] = {
        {"cases", &C::cases}, {"false_miss", &C::false_miss}, {"false_hit", &C::false_hit},
        {"boundary", &C::boundary}, {"nan_t", &C::nan_t}, {"out_of_range", &C::out_of_range},
        {"leaks", &C::leaks}, {"groups", &C::groups}, {"t_error", &C::t_error},
        {"conservative_miss", &C::conservative_miss}, {"compared", &C::compared}, {"bits_sum", &C::bits_sum},
        {"ulp_max", &C::ulp_max}};
    for (const auto& [name, field] : counters) {
      INFO(name);
      CHECK(got->s.*field == s.*field);
    }
    CHECK(got->s.hist.bins == s.hist.bins);
    ++cells;
  }
  CHECK(cells == c.cells.size());
}
}  // namespace

TEST_CASE("fuzz::run_campaign: every count equals a scalar recount by the methods and the oracle", "[fuzz]") {
  auto run = [](Primitive p, std::uint64_t cases, auto methods, auto tag) {
    using Case = typename decltype(tag)::type;
    INFO(primitive_name(p));
    const fs::path dir = scratch(std::string("recount-") + primitive_name(p));
    auto o = small(p, dir, cases);
    o.t_error_ulps = 4;  // low: t_error counts in every family with ULP errors
    const Campaign c = run_campaign(o);
    REQUIRE(c.cases == cases);
    recount<Case>(p, methods, family_names(p), o.seed, cases, c, o.t_error_ulps);
  };
  run(Primitive::triangle, 3000, triangle_methods(), std::type_identity<TriangleCase>{});
  run(Primitive::box, 1500, box_methods(), std::type_identity<BoxCase>{});
  run(Primitive::sphere, 1500, sphere_methods(), std::type_identity<SphereCase>{});
  run(Primitive::patch, 1500, patch_methods(), std::type_identity<PatchCase>{});
}
