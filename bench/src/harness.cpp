// The timing harness, the machine's peak FMA rate, and the benchmark's CSV/Markdown output.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "internal.hpp"
#include "isect/numbers.hpp"

namespace isect::bench {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
double quantile(std::vector<double> v, double q) {  // linear interpolation between order stats
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
volatile std::uint64_t g_sink;
std::atomic<const std::atomic<bool>*> g_stop{nullptr};
void poll_stop() {
  const std::atomic<bool>* s = g_stop.load(std::memory_order_relaxed);
  if (s && s->load(std::memory_order_relaxed)) throw Interrupted{};
}
}  // namespace

void set_stop_flag(const std::atomic<bool>* stop) { g_stop.store(stop); }

void check_timing_options(int reps, double min_rep_ms) {
  if (reps < 1 || reps > io::kMaxBenchReps)
    throw std::invalid_argument("repetitions must be in 1.." + std::to_string(io::kMaxBenchReps));
  // NaN fails both tests: a calibration that could never reach it would run forever.
  if (!(min_rep_ms > 0 && min_rep_ms <= io::kMaxBenchRepMs))
    throw std::invalid_argument("the minimum repetition length must be in (0, " + std::to_string(int(io::kMaxBenchRepMs)) + "] ms");
}

Timing time_sweeps(const std::function<std::uint64_t()>& sweep, std::size_t pairs, int reps, double min_rep_ms) {
  check_timing_options(reps, min_rep_ms);
  std::uint64_t sink = sweep();  // warm-up: caches, branch predictors, page faults
  // Calibrate: sweeps per repetition so that one repetition lasts at least min_rep_ms.
  std::size_t n = 1;
  for (;;) {
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < n; ++k) {
      sink += sweep();
      poll_stop();
    }
    const double s = seconds_since(t0);
    if (s * 1e3 >= min_rep_ms || n >= (std::size_t(1) << 30)) break;
    n = s <= 0 ? n * 16 : std::max(n + 1, std::size_t(double(n) * 1.2 * min_rep_ms / (s * 1e3)));
  }
  std::vector<double> ns;
  for (int r = 0; r < std::max(reps, 1); ++r) {
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < n; ++k) {
      sink += sweep();
      poll_stop();
    }
    ns.push_back(seconds_since(t0) * 1e9 / double(n * std::max<std::size_t>(pairs, 1)));
  }
  g_sink = sink;
  return {quantile(ns, 0.5), quantile(ns, 0.75) - quantile(ns, 0.25)};
}

std::vector<Timing> time_interleaved(const std::vector<std::function<std::uint64_t()>>& sweeps, std::size_t pairs,
                                     int reps, double min_rep_ms) {
  check_timing_options(reps, min_rep_ms);
  std::uint64_t sink = 0;
  std::vector<std::size_t> n(sweeps.size(), 1);
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    sink += sweeps[i]();  // warm-up
    for (;;) {
      const auto t0 = Clock::now();
      for (std::size_t k = 0; k < n[i]; ++k) {
        sink += sweeps[i]();
        poll_stop();
      }
      const double s = seconds_since(t0);
      if (s * 1e3 >= min_rep_ms || n[i] >= (std::size_t(1) << 30)) break;
      n[i] = s <= 0 ? n[i] * 16 : std::max(n[i] + 1, std::size_t(double(n[i]) * 1.2 * min_rep_ms / (s * 1e3)));
    }
  }
  std::vector<std::vector<double>> ns(sweeps.size());
  for (int r = 0; r < std::max(reps, 1); ++r)
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      const auto t0 = Clock::now();
      for (std::size_t k = 0; k < n[i]; ++k) {
        sink += sweeps[i]();
        poll_stop();
      }
      ns[i].push_back(seconds_since(t0) * 1e9 / double(n[i] * std::max<std::size_t>(pairs, 1)));
    }
  g_sink = sink;
  std::vector<Timing> out;
  for (const auto& v : ns) out.push_back({quantile(v, 0.5), quantile(v, 0.75) - quantile(v, 0.25)});
  return out;
}

// The peak loops: 12 independent chains of 8-wide operations in named registers, chain i doing
// Ops[i % N] — enough chains to cover any current x86 core's FMA latency (4-5 cycles x up to 2
// pipes). The FMA multiplier is slightly below 1 and the chains converge to 0.1, so nothing
// overflows or goes subnormal; compare chains alternate between a mask and 0, min chains settle on
// m, blend chains keep their value (the mask c is positive): the values do not matter, only that
// each operation waits for its chain's previous one.
namespace op {
using simd8::f8;
struct Fma { static f8 f(f8 a, f8 m, f8 c) { return simd8::fma(a, m, c); } };
struct Add { static f8 f(f8 a, f8, f8 c) { return a + c; } };
struct And { static f8 f(f8 a, f8, f8) { return simd8::keep(simd8::mask_all(), a); } };
struct Cmp { static f8 f(f8 a, f8 m, f8) { return simd8::as_float(a < m); } };
struct Min { static f8 f(f8 a, f8 m, f8) { return simd8::min(a, m); } };
struct Blend { static f8 f(f8 a, f8 m, f8 c) { return simd8::select(simd8::as_mask(c), a, m); } };
}  // namespace op
template <class... Ops> __attribute__((noinline)) static double chains_loop(std::uint64_t iters) {
  constexpr std::size_t n = sizeof...(Ops);
  static_assert(12 % n == 0, "12 chains, an equal number per operation");
  using All = std::tuple<Ops...>;
  simd8::f8 m = simd8::splat(0.999999f), c = simd8::splat(1e-7f);
#define ISECT_CHAIN_INIT(i) simd8::f8 a##i = simd8::splat(1.0f + 0.01f * float(i));
#define ISECT_CHAIN_STEP(i) a##i = std::tuple_element_t<(i) % n, All>::f(a##i, m, c);
#define ISECT_CHAINS(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11)
  ISECT_CHAINS(ISECT_CHAIN_INIT)
  for (std::uint64_t k = 0; k < iters; ++k) {
    // m and c opaque (no instruction): else a blend on a constant mask is folded away.
    simd8::opaque(m);
    simd8::opaque(c);
    ISECT_CHAINS(ISECT_CHAIN_STEP)
  }
  simd8::f8 s = ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7));
  s = s + ((a8 + a9) + (a10 + a11));
#undef ISECT_CHAINS
#undef ISECT_CHAIN_STEP
#undef ISECT_CHAIN_INIT
  alignas(32) float out[8];
  simd8::store(out, s);
  return double(out[0]);
}

// Best of 15 repetitions of loop(iters) (12 vector operations per iteration), in 8-wide ops per ns:
// a peak, and other processes on a shared machine only ever slow it down.
static double best_rate(double (*loop)(std::uint64_t), double* spread) {
  const std::uint64_t iters = 1u << 20;  // 12.6 M vector operations per repetition
  loop(iters / 8);                      // warm-up (and clock ramp-up)
  std::vector<double> rate;
  for (int r = 0; r < 15; ++r) {
    const auto t0 = Clock::now();
    g_sink = std::uint64_t(loop(iters));
    rate.push_back(double(iters) * 12.0 / (seconds_since(t0) * 1e9));
  }
  if (spread) *spread = quantile(rate, 0.75) - quantile(rate, 0.25);
  return *std::max_element(rate.begin(), rate.end());
}

double measure_peak_vfma(double* spread) { return best_rate(&chains_loop<op::Fma>, spread); }

PeakRates measure_peaks() {
  PeakRates p;
  p.fma = best_rate(&chains_loop<op::Fma>, &p.fma_spread);
  p.add = best_rate(&chains_loop<op::Add>, nullptr);
  p.fma_add = best_rate(&chains_loop<op::Fma, op::Add>, nullptr);
  p.all = best_rate(&chains_loop<op::Fma, op::Add, op::And>, nullptr);
  // The pipe probe: an operation interleaved 1:1 with FMAs and with additions. Where the pair runs
  // no faster than the FMAs (additions) alone, the operation shares their pipes.
  p.probe = {{"compare", best_rate(&chains_loop<op::Fma, op::Cmp>, nullptr), best_rate(&chains_loop<op::Add, op::Cmp>, nullptr), "add"},
             {"min/max", best_rate(&chains_loop<op::Fma, op::Min>, nullptr), best_rate(&chains_loop<op::Add, op::Min>, nullptr), "add"},
             {"blend", best_rate(&chains_loop<op::Fma, op::Blend>, nullptr), best_rate(&chains_loop<op::Add, op::Blend>, nullptr), "mul"}};
  return p;
}

std::string pipe_probe_text(const PeakRates& p) {
  std::ostringstream os;
  os << std::setprecision(3);
  bool first = true;
  for (const PipeProbe& q : p.probe) {
    // Sharing: the interleaved pair gains less than a quarter over the single class's rate.
    const bool with_fma = q.with_fma < 1.25 * p.fma, with_add = q.with_add < 1.25 * p.add;
    const std::string measured = with_fma && !with_add ? "mul" : with_add && !with_fma ? "add" : "unclear";
    const char* pipes = measured == "mul" ? "FMA pipes" : measured == "add" ? "add pipes" : "unclear";
    os << (first ? "" : "; ") << q.op << " " << q.with_fma << " with FMAs, " << q.with_add << " with additions: "
       << pipes << (measured == q.model ? "" : std::string(" (the model counts it ") + q.model + "-class)");
    first = false;
  }
  return os.str();
}

void kernel_limit(KernelNote& k, const PeakRates& p) {
  struct Term { double ns; const char* name; };
  const Term terms[] = {{p.fma > 0 ? k.mul_ops_per_case / p.fma : 0, "mul-class"},
                        {p.add > 0 ? k.add_ops_per_case / p.add : 0, "add-class"},
                        {p.fma_add > 0 ? (k.mul_ops_per_case + k.add_ops_per_case) / p.fma_add : 0, "mul+add"},
                        {p.all > 0 ? k.ops_per_case / p.all : 0, "all ops"}};
  k.limit_ns = 0;
  k.bound = "";
  for (const Term& t : terms)
    if (t.ns > k.limit_ns) {
      k.limit_ns = t.ns;
      k.bound = t.name;
    }
}

Machine describe_machine() {
  Machine m;
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      m.cpu = line.substr(line.find(':') + 2);
      break;
    }
  if (m.cpu.empty()) m.cpu = "unknown";
  m.cores = int(std::thread::hardware_concurrency());
#if defined(__clang__)
  m.compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  m.compiler = std::string("g++ ") + __VERSION__;
#endif
#ifdef ISECT_BENCH_CXX_FLAGS
  m.flags = ISECT_BENCH_CXX_FLAGS;
#endif
  m.flags += " -ffp-contract=off -fno-fast-math (library, scalar methods); bench/src and batch8: -mavx2 -mfma";
#ifdef ISECT_BENCH_BUILD_TYPE
  m.build_type = ISECT_BENCH_BUILD_TYPE;
#endif
  m.simd_backend = simd8::backend_name();
  m.embree = embree_version();
  m.cgal = cgal_version();
  return m;
}

static std::string pinned(const Machine& m) {
  return m.pinned_cpu >= 0 ? ", pinned to cpu " + std::to_string(m.pinned_cpu) : std::string(", not pinned");
}

void write_csv(std::ostream& os, const BenchResult& r) {
  const Machine& m = r.machine;
  os << "# isect bench\n# cpu: " << m.cpu << " (" << m.cores << " hardware threads; timed on one" << pinned(m) << ")\n"
     << "# compiler: " << m.compiler << "\n# build: " << m.build_type << "; flags:" << m.flags << "\n"
     << "# batch8 backend: " << m.simd_backend << "; embree: " << (m.embree.empty() ? "not built" : m.embree)
     << "; cgal: " << m.cgal << "\n"
     << std::setprecision(4) << "# peak vector FMA rate: " << m.peak_vfma_per_ns << " G 8-wide FMA/s on one core"
     << " (best of 15 repetitions; IQR " << m.peak_spread << ")\n"
     << "# peak rates (G 8-wide ops/s, one core): add " << m.peaks.add << ", fma+add " << m.peaks.fma_add
     << ", fma+add+and " << m.peaks.all << "\n"
     << "# pipe probe (G 8-wide ops/s, 1:1 interleaved): " << pipe_probe_text(m.peaks) << "\n"
     << "# ns_per_case: median over repetitions; ns_spread: interquartile range; per (ray, shape) pair\n";
  os << "primitive,method,precision,mode,family,cases,ns_per_case,ns_spread\n";
  os << std::setprecision(5);
  for (const BenchRow& b : r.rows)
    os << b.primitive << ',' << b.method << ',' << b.precision << ',' << b.mode << ',' << b.family << ',' << b.cases
       << ',' << b.ns_per_case << ',' << b.ns_spread << '\n';
  os << "# kernel,family,vector_ops_per_case,mul_class_ops,add_class_ops,limit_ns,bound,achieved_over_limit,"
        "identical_to_scalar\n";
  for (const KernelNote& k : r.kernels)
    os << "# " << k.primitive << '/' << k.method << ',' << k.family << ',' << k.ops_per_case << ','
       << k.mul_ops_per_case << ',' << k.add_ops_per_case << ',' << k.limit_ns << ',' << k.bound << ','
       << k.achieved << ',' << (k.checked - k.mismatches) << '/' << k.checked << '\n';
  for (const std::string& n : r.notes) os << "# " << n << '\n';
}

void write_markdown(std::ostream& os, const BenchResult& r) {
  const Machine& m = r.machine;
  os << "# isect bench\n\n- CPU: " << m.cpu << " (" << m.cores << " hardware threads; timed on one" << pinned(m)
     << ")\n- Compiler: "
     << m.compiler << "\n- Build: " << m.build_type << ", flags:" << m.flags << "\n- batch8 backend: "
     << m.simd_backend << "; Embree: " << (m.embree.empty() ? "not built" : m.embree) << "; CGAL: " << m.cgal
     << "\n" << std::setprecision(4) << "- Peak vector FMA rate (measured): " << m.peak_vfma_per_ns
     << " G 8-wide FMA/s on one core; additions " << m.peaks.add << ", FMAs and additions interleaved "
     << m.peaks.fma_add << ", FMAs, additions and ands " << m.peaks.all
     << " G 8-wide ops/s\n- Pipe probe (G 8-wide ops/s, 1:1 interleaved): " << pipe_probe_text(m.peaks)
     << "\n\nns per (ray, shape) pair: median over repetitions (± IQR).\n";
  std::map<std::string, std::vector<const BenchRow*>> by_prim;
  std::vector<std::string> order;
  for (const BenchRow& b : r.rows) {
    if (!by_prim.count(b.primitive)) order.push_back(b.primitive);
    by_prim[b.primitive].push_back(&b);
  }
  for (const std::string& p : order) {
    // One table per primitive: a row per method/precision/mode, a column per family.
    std::vector<std::string> fams;
    std::vector<std::string> keys;
    std::map<std::string, std::map<std::string, const BenchRow*>> cell;
    for (const BenchRow* b : by_prim[p]) {
      if (std::find(fams.begin(), fams.end(), b->family) == fams.end()) fams.push_back(b->family);
      const std::string key = b->method + "|" + b->precision + "|" + b->mode;
      if (!cell.count(key)) keys.push_back(key);
      cell[key][b->family] = b;
    }
    os << "\n## " << p << "\n\n| method | precision | mode |";
    for (auto& f : fams) os << ' ' << f << " |";
    os << "\n|---|---|---|";
    for (std::size_t i = 0; i < fams.size(); ++i) os << "---:|";
    os << '\n';
    for (const std::string& k : keys) {
      const BenchRow* any = cell[k].begin()->second;
      os << "| " << any->method << " | " << any->precision << " | " << any->mode << " |";
      for (auto& f : fams) {
        auto it = cell[k].find(f);
        if (it == cell[k].end()) os << " |";
        else os << ' ' << std::setprecision(3) << it->second->ns_per_case << " ±" << std::setprecision(2)
                << it->second->ns_spread << " |";
      }
      os << '\n';
    }
  }
  os << "\n## Batched kernels against the machine's limit\n\nlimit = the largest of: multiply-class operations"
        " (mul, FMA, div, sqrt, blend) / peak FMA rate; add-class operations (add, sub, compare, min/max) / peak"
        " add rate; both / their interleaved rate; all operations (with logic) / the rate of an FMA, add and and"
        " mix. Per pair; the rates are measured in this run.\n\n| kernel | family | vector ops/pair |"
        " mul-class | add-class | limit ns | bound by | achieved/limit | identical to scalar |\n"
        "|---|---|---:|---:|---:|---:|---|---:|---:|\n";
  for (const KernelNote& k : r.kernels)
    os << "| " << k.primitive << '/' << k.method << " | " << k.family << " | " << std::setprecision(3)
       << k.ops_per_case << " | " << k.mul_ops_per_case << " | " << k.add_ops_per_case << " | " << k.limit_ns
       << " | " << k.bound << " | " << std::setprecision(2) << 100 * k.achieved << "% | "
       << (k.checked - k.mismatches) << '/' << k.checked << " |\n";
  if (!r.notes.empty()) {
    os << '\n';
    for (const std::string& n : r.notes) os << "- " << n << '\n';
  }
}

std::vector<BenchRow> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<BenchRow> rows;
  std::string line;
  std::size_t ln = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "primitive,method,precision,mode,family,cases,ns_per_case,ns_spread")
        throw std::runtime_error(path + ":" + std::to_string(ln) + ": not an `isect bench --format csv` header");
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (f.size() != 8) throw std::runtime_error(path + ":" + std::to_string(ln) + ": expected 8 columns");
    BenchRow b{f[0], f[1], f[2], f[3], f[4], std::size_t(std::stoull(f[5])), std::stod(f[6]), std::stod(f[7])};
    rows.push_back(b);
  }
  if (!header) throw std::runtime_error(path + ": no header line");
  return rows;
}

}  // namespace isect::bench
