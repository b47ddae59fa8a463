// Tests of a campaign's selections (fuzz/src/selection.hpp): the same representatives in any
// order of offers and cuts, ties of priority broken by case, sorted by case.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "isect/fuzz/campaign.hpp"
#include "../../fuzz/src/selection.hpp"  // private to isect_fuzz

using namespace isect;
using namespace isect::fuzz;
namespace fs = std::filesystem;

namespace {

std::vector<Rep> reps(std::size_t n, std::mt19937_64& g) {
  std::vector<Rep> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i].k = i / 3;  // three members of a case share its index
    v[i].member = std::int8_t(i % 3);
    v[i].ulps = std::uint32_t(g());
  }
  std::shuffle(v.begin(), v.end(), g);
  return v;
}

using Key = std::pair<std::uint64_t, int>;
Key key_of(const Rep& r) { return {r.k, r.member}; }

std::set<Key> keys(const RepVec& a, const RepVec& b) {
  std::set<Key> s;
  for (const Rep& r : a) s.insert(key_of(r));
  for (const Rep& r : b) s.insert(key_of(r));
  return s;
}

}  // namespace

TEST_CASE("fuzz::Selection: the ns smallest priorities in any order, ties broken by case", "[fuzz]") {
  std::mt19937_64 g(7);
  // Priorities of a few values (every cut meets ties, a bound at a tie), then of 64 bits.
  for (std::uint64_t values : {std::uint64_t(3), std::uint64_t(40), std::uint64_t(0)}) {
    INFO("values " << values);
    const std::vector<Rep> all = reps(3000, g);
    std::vector<std::uint64_t> prio(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) prio[i] = values ? g() % values : g();
    for (std::size_t ns : {std::size_t(1), std::size_t(7), std::size_t(100), std::size_t(5000)}) {
      INFO("ns " << ns);
      // The reference: sorted by (priority, case, member), the first ns.
      std::vector<std::size_t> order(all.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return prio[a] != prio[b] ? prio[a] < prio[b] : key_less(all[a], all[b]);
      });
      std::set<Key> want;
      for (std::size_t i = 0; i < std::min(ns, order.size()); ++i) want.insert(key_of(all[order[i]]));
      for (int run = 0; run < 3; ++run) {
        std::vector<std::size_t> by(all.size());
        for (std::size_t i = 0; i < by.size(); ++i) by[i] = i;
        std::shuffle(by.begin(), by.end(), g);
        Selection s;
        for (std::size_t i : by) {
          s.offer_sample(all[i], prio[i], ns);
          REQUIRE(s.sample.size() <= ns + Selection::slack(ns));
          REQUIRE(s.sample.size() == s.sample_prio.size());
        }
        if (all.size() > ns) {
          // The bound is the ns-th (priority, key) as of the last cut: never below the answer's.
          REQUIRE(s.b.has_sample);
          const Rep& last = all[order[ns - 1]];
          const bool at_or_above = s.b.sample_prio > prio[order[ns - 1]] ||
                                   (s.b.sample_prio == prio[order[ns - 1]] && !key_less(s.b.sample, last));
          REQUIRE(at_or_above);
        }
        s.finalize(0, ns, PrioKey{});
        REQUIRE(keys(s.first, s.sample) == want);
        for (std::size_t i = 0; i < s.sample.size(); ++i) {  // each member kept its own priority
          const std::size_t at = std::size_t(std::find_if(all.begin(), all.end(), [&](const Rep& r) {
                                   return key_of(r) == key_of(s.sample[i]);
                                 }) - all.begin());
          REQUIRE(s.sample_prio[i] == prio[at]);
        }
      }
    }
  }
}

TEST_CASE("fuzz::Selection: the first nf by case and the hashed sample of the rest, in any order", "[fuzz]") {
  std::mt19937_64 g(11);
  const std::vector<Rep> all = reps(4000, g);
  const PrioKey pk{12345, 678};
  for (std::size_t nf : {std::size_t(0), std::size_t(1), std::size_t(50), std::size_t(3000)}) {
    const std::size_t ns = 60;
    INFO("nf " << nf);
    std::vector<Rep> sorted = all;
    std::sort(sorted.begin(), sorted.end(), key_less);
    std::set<Key> want;
    std::vector<std::pair<std::uint64_t, Key>> rest;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (i < nf) want.insert(key_of(sorted[i]));
      else rest.push_back({pk.of(sorted[i]), key_of(sorted[i])});
    }
    std::sort(rest.begin(), rest.end());
    for (std::size_t i = 0; i < std::min(ns, rest.size()); ++i) want.insert(rest[i].second);
    for (int run = 0; run < 3; ++run) {
      std::vector<Rep> by = all;
      if (run == 1) std::sort(by.begin(), by.end(), key_less);  // in case order, as a campaign's chunks come
      else std::shuffle(by.begin(), by.end(), g);
      Selection s;
      for (const Rep& r : by) s.offer(r, nf, ns, pk);
      s.finalize(nf, ns, pk);
      REQUIRE(s.first.size() == std::min(nf, all.size()));
      REQUIRE(keys(s.first, s.sample) == want);
    }
  }
}

TEST_CASE("fuzz::Selection::nth_priority: the i-th smallest with the counts below and at it", "[fuzz]") {
  std::mt19937_64 g(3);
  const std::uint64_t top = ~std::uint64_t(0);
  std::vector<std::vector<std::uint64_t>> inputs = {{0}, {top}, {5, 5, 5, 5}, {top, 0, top, 1}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  for (int shape = 0; shape < 4; ++shape)
    for (int rep = 0; rep < 5; ++rep) {
      std::vector<std::uint64_t> v(1 + g() % 3000);
      for (auto& x : v) {
        const std::uint64_t r = g();
        x = shape == 0 ? r : shape == 1 ? r % 300 : shape == 2 ? r >> (g() % 64) : (r % 4) * (top / 3);
      }
      inputs.push_back(v);
    }
  for (const auto& v : inputs) {
    std::vector<std::uint64_t> s = v;
    std::sort(s.begin(), s.end());
    for (std::size_t i : {std::size_t(0), v.size() / 3, v.size() / 2, v.size() - 1}) {
      std::size_t below = 99, at = 99;
      const std::uint64_t p = Selection::nth_priority(v.data(), v.size(), i, below, at);
      INFO("n " << v.size() << " i " << i);
      REQUIRE(p == s[i]);
      REQUIRE(below == std::size_t(std::lower_bound(s.begin(), s.end(), p) - s.begin()));
      REQUIRE(at == std::size_t(std::upper_bound(s.begin(), s.end(), p) - s.begin()) - below);
    }
  }
}

TEST_CASE("fuzz::run_campaign: shares that meet a busy set keep their offers, the same rows", "[fuzz]") {
  // A worker that finds the run's selections busy keeps its offers for a later share (waiting
  // once it holds kMaxPending) and what its last share kept is shared after the join. Here every
  // share of the workers finds the set busy (shares_busy), on 1 and 8 threads, at a cap the
  // pending offers pass the wait (every finding is kept: no share brings bounds back), and one
  // where they do not.
  const fs::path root = fs::temp_directory_path() / ("isect-test-selection-" + std::to_string(::getpid()));
  struct Busy {
    Busy() { shares_busy.store(true); }
    ~Busy() { shares_busy.store(false); }
  };
  for (std::uint64_t cap : {std::uint64_t(10), std::uint64_t(1000)}) {
    std::map<std::string, std::string> one;
    for (int i = 0; i < 3; ++i) {
      CampaignOptions o;
      o.primitive = Primitive::triangle;
      o.out_dir = (root / std::to_string(i)).string();
      o.cases = cap == 10 ? 8 * kChunk : 16 * kChunk;
      o.seed = 20261222;
      o.threads = i < 2 ? 1 : 8;
      o.progress = false;
      o.t_error_ulps = 64;
      o.findings_per_cell = cap;
      fs::remove_all(o.out_dir);
      {
        std::unique_ptr<Busy> busy(i > 0 ? new Busy : nullptr);  // run 0 shares as a campaign does
        run_campaign(o);
      }
      std::map<std::string, std::string> files;
      for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "findings")) {
        std::ifstream in(e.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        files[e.path().filename().string()] = text.str();
      }
      if (i == 0) one = files;
      INFO("cap " << cap << " run " << i);
      REQUIRE(files.size() > 0);
      REQUIRE(files == one);
    }
  }
  fs::remove_all(root);
}

TEST_CASE("fuzz::sort_by_case: the order of key_less, members -1 and up, cases far apart", "[fuzz]") {
  std::mt19937_64 g(9);
  for (int shape = 0; shape < 5; ++shape)
    for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(300), std::size_t(5000)}) {
      RepVec v(n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t base = shape == 3 ? ~std::uint64_t(0) - 5000 : 123456789;
        // Cases within a few thousand, within 2^39 and beyond 2^40 apart (std::sort then), near 2^64.
        v[i].k = shape == 0 ? base + g() % 3000
               : shape == 1 ? base + (g() >> 25)
               : shape == 2 ? g()
               : shape == 3 ? base + g() % 5000
               : base + g() % 4;  // many equal cases: the members order them
        v[i].member = std::int8_t(int(g() % 14) - 1);
        v[i].ulps = std::uint32_t(i);
      }
      std::vector<Rep> want(v.begin(), v.end());
      std::stable_sort(want.begin(), want.end(), key_less);
      sort_by_case(v);
      INFO("shape " << shape << " n " << n);
      REQUIRE(v.size() == want.size());
      for (std::size_t i = 0; i < n; ++i) {
        REQUIRE(v[i].k == want[i].k);
        REQUIRE(v[i].member == want[i].member);
        REQUIRE(v[i].ulps == want[i].ulps);  // the same records, equal keys in their order
      }
    }
  // More than 2^16 records: the comparison sort.
  RepVec big(70000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i].k = g() % 100000;
  sort_by_case(big);
  REQUIRE(std::is_sorted(big.begin(), big.end(), key_less));
}
