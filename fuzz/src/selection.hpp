// selection.hpp — a campaign's representatives (Rep), their selection per (cell, kind)
// (Selection: the first by case index and a sample of the smallest hash priorities). Private
// to isect_fuzz (and its tests).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "isect/fuzz/rng.hpp"
#include "isect/oracle.hpp"

namespace isect::fuzz {

// For tests: while true, a campaign worker's share finds the run's selections busy whenever it
// could (as another worker's share makes it), so every offer takes the path of kept offers.
extern std::atomic<bool> shares_busy;

// One representative: a case (and group member, -1 for a whole leak group) with what the method
// answered; 24 bytes (the representatives are most of a campaign's memory). Its sample priority is
// a hash of (seed, cell, kind, case, member), computed when needed (PrioKey), not stored.
struct Rep {
  std::uint64_t k = 0;
  double t = 0;
  std::uint32_t ulps = 0;  // a float32 ULP distance: below 2^32
  std::int8_t member = -1;
  oracle::Class cls = oracle::Class::miss;
  bool hit = false;
};
static_assert(sizeof(Rep) == 24, "a compact record");
inline bool key_less(const Rep& a, const Rep& b) { return a.k != b.k ? a.k < b.k : a.member < b.member; }
using RepVec = std::vector<Rep>;

struct PrioKey {  // the sample's hash of one (seed, cell, kind)
  std::uint64_t seed = 0, cell = 0;
  static std::uint64_t inner(const Rep& r) { return splitmix64(r.k * 64 + std::uint64_t(r.member + 1)); }  // the case's part
  std::uint64_t of_inner(std::uint64_t h) const { return splitmix64(seed ^ splitmix64(cell ^ h)); }
  std::uint64_t of(const Rep& r) const { return of_inner(inner(r)); }
};

// A selection's bounds (see Selection): bounds only tighten as a selection is offered more, so an
// offer outside the bounds a selection had at some time can never be selected in it.
struct SelectionBounds {
  Rep first, sample;
  std::uint64_t sample_prio = 0;
  bool has_first = false, has_sample = false;
  bool first_open(const Rep& r) const { return !(has_first && key_less(first, r)); }  // could be among the first nf
  bool sample_open(const Rep& r, std::uint64_t prio) const {  // could be among the sample (prio its priority)
    return !has_sample || prio < sample_prio || (prio == sample_prio && key_less(r, sample));
  }
};

// The first `nf` representatives by case index, and the `ns` smallest priorities (ties by case)
// among the rest. Offering the same set in any order (threads, shards, files read back) gives the
// same selection once finalize()d. Each part is a buffer with a bound: once a part has held its
// quota, the quota's largest key (priority) is a bound that every later member must beat, so
// nearly every offer is one comparison; the buffer takes up to a quarter again the quota
// before it is cut back to the quota (nth_element), so insertions cost O(1) amortized and touch
// memory in order (a heap's sift touched ~10 scattered cache lines per replacement).
struct Selection {
  RepVec first;   // unordered; the nf smallest keys once finalized
  RepVec sample;  // unordered; the ns smallest priorities once finalized
  std::vector<std::uint64_t> sample_prio;  // sample[i]'s priority (a cut ranks them)
  // b.first (when b.has_first): no key above it is among the first nf; b.sample and
  // b.sample_prio (when b.has_sample): no (priority, key) above them is among the sample.
  SelectionBounds b;

  static std::size_t slack(std::size_t n) { return n / 4 + 1; }
  template <class V> static void push(V& v, const typename V::value_type& r, std::size_t most) {
    if (v.size() == v.capacity()) [[unlikely]] grow(v, most);
    v.push_back(r);
  }
  // The first reservation up to the bound, then doubling: no trail of outgrown buffers.
  template <class V> [[gnu::noinline]] static void grow(V& v, std::size_t most) {
    v.reserve(std::min(most, v.capacity() == 0 ? std::size_t(1) << 16 : 2 * v.capacity()));
  }
  const SelectionBounds& bounds() const { return b; }

  void offer(const Rep& r, std::size_t nf, std::size_t ns, const PrioKey& pk) {
    if (nf > 0 && b.first_open(r)) {
      push(first, r, nf + slack(nf));
      if (!b.has_first && first.size() == nf) {
        b.first = *std::max_element(first.begin(), first.end(), key_less);
        b.has_first = true;
      } else if (first.size() >= nf + slack(nf)) {
        cut_first(nf, ns, pk);
      }
      return;
    }
    offer_sample(r, pk.of(r), ns);
  }
  void offer_sample(const Rep& r, std::uint64_t prio, std::size_t ns) {
    if (ns == 0 || !b.sample_open(r, prio)) return;
    push(sample, r, ns + slack(ns));
    push(sample_prio, prio, ns + slack(ns));
    if (!b.has_sample && sample.size() == ns) {
      set_sample_bound();
    } else if (sample.size() >= ns + slack(ns)) {
      cut_sample(ns);
    }
  }
  void finalize(std::size_t nf, std::size_t ns, const PrioKey& pk) {
    if (first.size() > nf) cut_first(nf, ns, pk);
    if (sample.size() > ns) cut_sample(ns);
  }
  std::size_t size() const { return first.size() + sample.size(); }

 private:
  void cut_first(std::size_t nf, std::size_t ns, const PrioKey& pk) {
    std::nth_element(first.begin(), first.begin() + std::ptrdiff_t(nf - 1), first.end(), key_less);
    b.first = first[nf - 1];
    b.has_first = true;
    static thread_local std::vector<Rep> out;  // the thread's scratch, reused
    out.assign(first.begin() + std::ptrdiff_t(nf), first.end());
    first.resize(nf);
    for (const Rep& e : out) offer_sample(e, pk.of(e), ns);
  }
  void set_sample_bound() {
    std::size_t m = 0;
    for (std::size_t i = 1; i < sample.size(); ++i)
      if (sample_prio[i] > sample_prio[m] || (sample_prio[i] == sample_prio[m] && key_less(sample[m], sample[i]))) m = i;
    b.sample_prio = sample_prio[m];
    b.sample = sample[m];
    b.has_sample = true;
  }
  // Keeps the ns smallest (priority, key): the ns-th smallest priority P, found by a histogram
  // of the priorities' top 8 bits below their maximum's (no data-dependent branch: a quickselect
  // mispredicted about one comparison in two) and a selection among the one bin's priorities;
  // every member below P kept and, of those at P (one but for a 64-bit hash collision), the
  // smallest keys.
  void cut_sample(std::size_t ns) {
    std::size_t below = 0, at = 0;
    const std::uint64_t P = nth_priority(sample_prio.data(), sample_prio.size(), ns - 1, below, at);
    // below < ns <= below + at. The members at P kept: those with a key up to `last`.
    Rep last{};
    bool all_at = at == ns - below;
    if (!all_at) {
      static thread_local std::vector<Rep> ties;
      ties.clear();
      for (std::size_t i = 0; i < sample.size(); ++i)
        if (sample_prio[i] == P) ties.push_back(sample[i]);
      std::nth_element(ties.begin(), ties.begin() + std::ptrdiff_t(ns - below - 1), ties.end(), key_less);
      last = ties[ns - below - 1];
    }
    std::size_t j = 0;  // every member written at j, j advanced past the kept (no branch on keeping)
    bool has_bound = false;
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const std::uint64_t q = sample_prio[i];
      const Rep r = sample[i];
      bool keep = q < P;
      if (q == P) {
        keep = all_at || !key_less(last, r);
        if (keep && (!has_bound || key_less(b.sample, r))) {
          b.sample = r;
          has_bound = true;
        }
      }
      sample_prio[j] = q;
      sample[j] = r;
      j += keep;
    }
    b.sample_prio = P;
    b.has_sample = true;
    sample.resize(ns);
    sample_prio.resize(ns);
  }

 public:
  // The i-th smallest P of p[0, n) (i < n), p unchanged; `below` and `at` the number of
  // priorities below and equal to P.
  static std::uint64_t nth_priority(const std::uint64_t* p, std::size_t n, std::size_t i, std::size_t& below,
                                    std::size_t& at) {
    std::uint64_t top = 0;
    for (std::size_t j = 0; j < n; ++j) top = std::max(top, p[j]);
    const int width = 64 - __builtin_clzll(top | 1);
    const int shift = width > 8 ? width - 8 : 0;  // bins 0..255
    std::uint32_t count[256] = {};
    for (std::size_t j = 0; j < n; ++j) ++count[p[j] >> shift];
    std::size_t bin = 0, before = 0;
    while (before + count[bin] <= i) before += count[bin++];
    static thread_local std::vector<std::uint64_t> in;  // the thread's scratch, reused
    in.clear();
    for (std::size_t j = 0; j < n; ++j)
      if ((p[j] >> shift) == bin) in.push_back(p[j]);
    std::nth_element(in.begin(), in.begin() + std::ptrdiff_t(i - before), in.end());
    const std::uint64_t P = in[i - before];
    below = before;
    at = 0;
    for (std::uint64_t q : in) {
      below += q < P;
      at += q == P;
    }
    return P;
  }
};

// Sorts v by key_less (case, then member; equal keys keep their order): a selection's part
// before it is written. A least-significant-digit radix sort of 8-bit digits over the case's
// offset from the smallest and the member, each packed with the member's place (4 passes for the
// cases of 1M), a comparison sort where they do not pack.
inline void sort_by_case(RepVec& v) {
  const std::size_t n = v.size();
  if (n < 2) return;
  std::uint64_t lo = v[0].k, hi = v[0].k;
  for (const Rep& r : v) {
    lo = std::min(lo, r.k);
    hi = std::max(hi, r.k);
  }
  constexpr int kIndexBits = 16;
  if (n > (std::size_t(1) << kIndexBits) || hi - lo >= (std::uint64_t(1) << 40)) {
    std::stable_sort(v.begin(), v.end(), key_less);
    return;
  }
  static thread_local std::vector<std::uint64_t> a, b;  // the thread's scratch, reused
  static thread_local std::vector<Rep> out;
  a.resize(n);
  b.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    a[i] = (((v[i].k - lo) << 8 | std::uint64_t(std::uint8_t(v[i].member + 128))) << kIndexBits) | i;
  const std::uint64_t top = ((hi - lo) << 8 | 255) << kIndexBits;
  for (int shift = kIndexBits; shift < 64 && (top >> shift) != 0; shift += 8) {
    std::uint32_t count[256] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[(a[i] >> shift) & 255];
    std::uint32_t at = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t m = c;
      c = at;
      at += m;
    }
    for (std::size_t i = 0; i < n; ++i) b[count[(a[i] >> shift) & 255]++] = a[i];
    a.swap(b);
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = v[a[i] & ((std::uint64_t(1) << kIndexBits) - 1)];
  std::copy(out.begin(), out.end(), v.begin());
}

}  // namespace isect::fuzz
