// `isect table cost`: a campaign's accuracy beside the benchmark's time, per method, precision and
// mode, sorted by cost, with a Pareto plot per primitive drawn by gnuplot.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"
#include "isect/fuzz/campaign.hpp"

namespace isect::bench {

namespace {
namespace fs = std::filesystem;

// Accuracy of one (primitive, method, precision), merged over the campaign's families.
struct Accuracy {
  std::uint64_t cases = 0, false_miss = 0, false_hit = 0, leaks = 0, groups = 0;
  double bits_mean = 0, bits_max = 0;
  bool has = false;
};
using AccKey = std::tuple<std::string, std::string, std::string>;  // primitive, method, precision

void add_campaign(std::map<AccKey, fuzz::CellStats>& acc, const fuzz::Campaign& c) {
  for (const auto& cell : c.cells) acc[{primitive_name(c.primitive), cell.method, cell.precision}].merge(cell.s);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

// summary.csv (issue 4's columns) when there is no campaign.json: counts are summed exactly; the
// mean bits are weighted by cases (summary.csv does not say how many checks were compared).
std::map<AccKey, Accuracy> read_summary_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> h = split_csv(line);
  auto col = [&](const char* name) {
    auto it = std::find(h.begin(), h.end(), name);
    if (it == h.end()) throw std::runtime_error(path + ":1: no column `" + name + "`");
    return std::size_t(it - h.begin());
  };
  const std::size_t cp = col("primitive"), cm = col("method"), cr = col("precision"), cc = col("cases"),
                    cfm = col("false_miss"), cfh = col("false_hit"), cl = col("leaks"), cg = col("groups"),
                    cb = col("bits_mean"), cx = col("bits_max");
  std::map<AccKey, Accuracy> out;
  std::map<AccKey, double> wsum;
  std::size_t ln = 1;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty()) continue;
    const auto f = split_csv(line);
    if (f.size() < h.size()) throw std::runtime_error(path + ":" + std::to_string(ln) + ": too few columns");
    Accuracy& a = out[{f[cp], f[cm], f[cr]}];
    const std::uint64_t n = std::stoull(f[cc]);
    a.has = true;
    a.cases += n;
    a.false_miss += std::stoull(f[cfm]);
    a.false_hit += std::stoull(f[cfh]);
    a.leaks += std::stoull(f[cl]);
    a.groups += std::stoull(f[cg]);
    if (!f[cb].empty()) {
      a.bits_mean += std::stod(f[cb]) * double(n);
      wsum[{f[cp], f[cm], f[cr]}] += double(n);
    }
    if (!f[cx].empty()) a.bits_max = std::max(a.bits_max, std::stod(f[cx]));
  }
  for (auto& [k, a] : out) a.bits_mean = wsum[k] > 0 ? a.bits_mean / wsum[k] : 0;
  return out;
}

std::map<AccKey, Accuracy> load_accuracy(const CostOptions& o, std::ostream& log) {
  std::vector<fs::path> jsons;
  std::string csv;
  if (o.campaign_dir.empty()) {
    const fs::path root = fs::path(o.out_dir) / "campaign";
    std::map<AccKey, fuzz::CellStats> acc;
    std::vector<Primitive> prims = o.primitives;
    if (prims.empty()) prims = {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch};
    for (Primitive p : prims) {
      if (method_count(p) == 0) continue;
      fuzz::CampaignOptions c;
      c.primitive = p;
      c.out_dir = (root / primitive_name(p)).string();
      c.cases = o.default_cases;
      c.progress = false;
      c.out_mode = fuzz::OutMode::replace;  // the table's own scratch campaign, rerun each time
      log << "table cost: no --from; running a default campaign of " << o.default_cases << " cases for "
          << primitive_name(p) << " into " << c.out_dir << " (use `isect fuzz` for a real one)\n";
      jsons.push_back(fs::path(c.out_dir) / "campaign.json");
      fuzz::run_campaign(c);
    }
  } else {
    const fs::path d(o.campaign_dir);
    if (fs::exists(d / "campaign.json")) jsons.push_back(d / "campaign.json");
    else if (fs::is_directory(d)) {
      for (const auto& e : fs::directory_iterator(d))
        if (e.is_directory() && fs::exists(e.path() / "campaign.json")) jsons.push_back(e.path() / "campaign.json");
      std::sort(jsons.begin(), jsons.end());
    }
    if (jsons.empty() && fs::exists(d / "summary.csv")) csv = (d / "summary.csv").string();
    if (jsons.empty() && csv.empty())
      throw std::invalid_argument("table cost: no campaign.json or summary.csv in " + o.campaign_dir);
  }
  if (!csv.empty()) return read_summary_csv(csv);
  std::map<AccKey, fuzz::CellStats> acc;
  for (const fs::path& j : jsons) add_campaign(acc, fuzz::read_campaign_json(j.string()));
  std::map<AccKey, Accuracy> out;
  for (const auto& [k, s] : acc) {
    Accuracy a;
    a.has = true;
    a.cases = s.cases;
    a.false_miss = s.false_miss;
    a.false_hit = s.false_hit;
    a.leaks = s.leaks;
    a.groups = s.groups;
    a.bits_mean = s.bits_mean();
    a.bits_max = s.bits_max();
    out[k] = a;
  }
  return out;
}

struct CostRow {
  std::string primitive, method, precision, mode;
  double ns = NAN, ns_all = NAN;  // random family; mean over the families timed
  Accuracy acc;
  bool exact = false;  // a peer that is exact by construction (error 0)
  bool pareto_err = false, pareto_bits = false;
  double err() const {
    if (exact) return 0;
    return acc.has && acc.cases ? double(acc.false_miss + acc.false_hit) / double(acc.cases) : NAN;
  }
  double bits() const { return exact ? 0 : (acc.has ? acc.bits_mean : NAN); }
};

// Points not dominated (<= in both, < in one) by another point with both values known.
template <class Y, class Mark> void mark_pareto(std::vector<CostRow*>& v, Y y, Mark mark) {
  for (CostRow* a : v) {
    if (std::isnan(a->ns) || std::isnan(y(*a))) continue;
    bool dominated = false;
    for (CostRow* b : v) {
      if (b == a || std::isnan(b->ns) || std::isnan(y(*b))) continue;
      if (b->ns <= a->ns && y(*b) <= y(*a) && (b->ns < a->ns || y(*b) < y(*a))) dominated = true;
    }
    mark(*a) = !dominated;
  }
}

std::string num(double x, int prec = 3) {
  if (std::isnan(x)) return "";
  std::ostringstream os;
  os << std::setprecision(prec) << x;
  return os.str();
}

// Label placement for the plot, in pixels of the plot area: each label goes to the first of a
// list of positions around its point (right, left, above, below, then further out) where its
// box overlaps no placed label and no point, or, when none is free, to the one overlapping least;
// a label moved away from its point gets a leader line. The boxes are estimates from the font
// size (gnuplot does not report text extents), generous so that near misses do not touch.
struct Placed { double x0, y0, x1, y1; };
double overlap(const Placed& a, const Placed& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}
struct LabelPos { double x, y; bool leader; };
std::vector<LabelPos> place_labels(const std::vector<std::pair<double, double>>& pts, const std::vector<std::string>& text,
                                   const std::vector<std::size_t>& order, double width, double height) {
  constexpr double kCharW = 5.6, kLineH = 12, kGap = 6, kMark = 5;
  std::vector<Placed> taken;
  for (const auto& [x, y] : pts) taken.push_back({x - kMark, y - kMark, x + kMark, y + kMark});
  std::vector<LabelPos> out(pts.size());
  for (std::size_t k : order) {
    const double w = kCharW * double(text[k].size()), x = pts[k].first, y = pts[k].second;
    std::vector<std::pair<double, double>> cand;  // lower-left corners
    for (int ring = 0; ring < 12; ++ring) {
      const double dy = ring * (kLineH + 2);
      for (double sy : {1.0, -1.0}) {
        cand.push_back({x + kGap + kMark, y + sy * dy - kLineH / 2});
        cand.push_back({x - kGap - kMark - w, y + sy * dy - kLineH / 2});
        if (ring == 0) break;
      }
      if (ring < 4) {
        cand.push_back({x - w / 2, y + kGap + kMark + dy});
        cand.push_back({x - w / 2, y - kGap - kMark - kLineH - dy});
      }
    }
    double best = INFINITY;
    Placed pick{};
    for (const auto& [cx, cy] : cand) {
      const Placed b{cx, cy, cx + w, cy + kLineH};
      double cost = 0;
      if (b.x0 < 0 || b.y0 < 0 || b.x1 > width || b.y1 > height) cost += 1e9;  // off the plot area
      for (const Placed& t : taken) cost += overlap(b, t);
      if (cost < best) {
        best = cost;
        pick = b;
      }
      if (cost == 0) break;
    }
    taken.push_back(pick);
    const double lx = pick.x0, ly = pick.y0 + kLineH / 2;  // left end, vertical centre
    const bool near = std::abs(ly - y) < kLineH && (std::abs(lx - x) < kGap + kMark + 2 || std::abs(pick.x1 - x) < kGap + kMark + 2);
    out[k] = {lx, ly, !near};
  }
  return out;
}

// gnuplot: log-log scatter, the frontier as a step line and filled points, a label per point
// placed off the other labels and points (place_labels). The ranges and margins are fixed here so
// that pixel positions are known. Zero values cannot sit on a log axis: they are drawn at `floor`
// (stated in the axis label).
bool plot(const fs::path& dir, const std::string& prim, const std::vector<CostRow*>& rows, bool bits,
          std::ostream& log) {
  const std::string what = bits ? "bits" : "error";
  const fs::path dat = dir / ("cost-" + prim + "-" + what + ".dat");
  const fs::path gp = dir / ("cost-" + prim + "-" + what + ".gp");
  double ymin = INFINITY;
  for (const CostRow* r : rows) {
    const double y = bits ? r->bits() : r->err();
    if (y > 0 && y < ymin) ymin = y;
  }
  const double floor = std::isfinite(ymin) ? ymin / 10 : 1e-6;
  std::vector<const CostRow*> shown, front;
  for (const CostRow* r : rows) {
    const double y = bits ? r->bits() : r->err();
    if (std::isnan(r->ns) || std::isnan(y)) continue;
    shown.push_back(r);
    if (bits ? r->pareto_bits : r->pareto_err) front.push_back(r);
  }
  auto yval = [&](const CostRow* r) {
    const double y = bits ? r->bits() : r->err();
    return y > 0 ? y : floor;
  };
  // Ranges: whole decades around the points, one more decade above for the labels.
  double lx0 = INFINITY, lx1 = -INFINITY, ly0 = INFINITY, ly1 = -INFINITY;
  for (const CostRow* r : shown) {
    lx0 = std::min(lx0, std::log10(r->ns)); lx1 = std::max(lx1, std::log10(r->ns));
    ly0 = std::min(ly0, std::log10(yval(r))); ly1 = std::max(ly1, std::log10(yval(r)));
  }
  if (shown.empty()) { lx0 = -1; lx1 = 1; ly0 = -1; ly1 = 1; }
  lx0 = std::floor(lx0); lx1 = std::ceil(lx1 + 0.15) + 0.6;  // room on the right for labels
  ly0 = std::floor(ly0 - 0.1); ly1 = std::ceil(ly1) + 1;
  // Canvas and plot area (pixels; gnuplot's margins `at screen` fractions of the same).
  constexpr double W = 1400, H = 900, L = 0.08, R = 0.98, B = 0.08, T = 0.93;
  const double pw = (R - L) * W, ph = (T - B) * H;
  auto px = [&](double ns) { return (std::log10(ns) - lx0) / (lx1 - lx0) * pw; };
  auto py = [&](double y) { return (std::log10(y) - ly0) / (ly1 - ly0) * ph; };
  std::vector<std::pair<double, double>> pts;
  std::vector<std::string> text;
  for (const CostRow* r : shown) {
    pts.push_back({px(r->ns), py(yval(r))});
    text.push_back(r->method + " " + r->precision + " " + r->mode);
  }
  // The frontier's labels first (they matter most), then left to right.
  std::vector<std::size_t> order(shown.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool fa = bits ? shown[a]->pareto_bits : shown[a]->pareto_err, fb = bits ? shown[b]->pareto_bits : shown[b]->pareto_err;
    if (fa != fb) return fa;
    return pts[a].first < pts[b].first;
  });
  const std::vector<LabelPos> lab = place_labels(pts, text, order, pw, ph);
  auto unx = [&](double x) { return std::pow(10.0, lx0 + x / pw * (lx1 - lx0)); };
  auto uny = [&](double y) { return std::pow(10.0, ly0 + y / ph * (ly1 - ly0)); };

  std::ofstream d(dat);
  d << "# ns_per_case y pareto label\n";
  for (const CostRow* r : shown) {
    const bool p = bits ? r->pareto_bits : r->pareto_err;
    d << r->ns << ' ' << yval(r) << ' ' << (p ? 1 : 0) << " \"" << r->method << ' ' << r->precision << ' ' << r->mode
      << "\"\n";
  }
  d << "\n\n";  // index 1: the frontier, sorted by ns
  std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ns < b->ns; });
  for (const CostRow* r : front) d << r->ns << ' ' << yval(r) << "\n";
  d.close();
  const std::string ylabel = bits ? "mean bits of error (log; 0 drawn at " + num(floor, 2) + ")"
                                  : "false-miss + false-hit rate (log; 0 drawn at " + num(floor, 2) + ")";
  std::ofstream g(gp);
  g << "# made by isect table cost\n"
    << "set logscale xy\nset grid\nset key top right opaque box\nset format y '%.0e'\n"
    << "set xlabel 'ns per (ray, shape) pair (log)'\nset ylabel '" << ylabel << "'\n"
    << "set title '" << prim << ": what accuracy costs in time (filled: Pareto frontier)'\n"
    << "set lmargin at screen " << L << "\nset rmargin at screen " << R << "\nset bmargin at screen " << B
    << "\nset tmargin at screen " << T << "\n"
    << "set xrange [" << std::pow(10.0, lx0) << ":" << std::pow(10.0, lx1) << "]\nset yrange ["
    << std::pow(10.0, ly0) << ":" << std::pow(10.0, ly1) << "]\n";
  for (std::size_t k = 0; k < shown.size(); ++k) {
    g << "set label " << k + 1 << " '" << text[k] << "' at first " << unx(lab[k].x) << ", first " << uny(lab[k].y)
      << " left font ',8'\n";
    if (lab[k].leader) {
      // from the point to the label's nearer end
      const double ex = lab[k].x > pts[k].first ? lab[k].x - 2 : lab[k].x + 5.6 * double(text[k].size()) + 2;
      g << "set arrow from first " << shown[k]->ns << ", first " << yval(shown[k]) << " to first " << unx(ex)
        << ", first " << uny(lab[k].y) << " nohead lw 0.5 lc rgb '#aaaaaa'\n";
    }
  }
  const std::string plotcmd =
      "plot '" + dat.filename().string() + "' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \\\n"
      "     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \\\n"
      "     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle\n";
  g << "set terminal pngcairo noenhanced size " << W << "," << H << " font ',10'\nset output 'cost-" << prim << "-"
    << what << ".png'\n" << plotcmd << "set terminal svg noenhanced size " << W << "," << H
    << " dynamic font ',10'\nset output 'cost-" << prim << "-" << what << ".svg'\nreplot\nset output\n";
  g.close();
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + gp.filename().string() + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    log << "table cost: gnuplot failed (" << cmd << ", status " << rc << ")\n";
    return false;
  }
  return true;
}

}  // namespace

std::string run_cost_table(const CostOptions& o, std::ostream& log) {
  fs::create_directories(o.out_dir);
  // Timings.
  std::vector<BenchRow> bench_rows;
  if (!o.bench_csv.empty()) {
    bench_rows = read_csv(o.bench_csv);
  } else {
    BenchOptions b;
    b.primitives = o.primitives;
    b.cases = 1024;
    b.repetitions = 5;
    b.min_rep_ms = 1.0;
    b.slow_peers = true;
    b.progress = false;
    log << "table cost: no --bench; running a quick benchmark (1024 cases per set, 5 repetitions; "
           "`isect bench --format csv -o FILE` and --bench FILE for the full one)\n";
    const BenchResult r = run_bench(b);
    std::ofstream f(fs::path(o.out_dir) / "bench.csv");
    write_csv(f, r);
    bench_rows = r.rows;
  }
  const std::map<AccKey, Accuracy> acc = load_accuracy(o, log);

  // One cost row per (primitive, method, precision, mode).
  std::map<std::tuple<std::string, std::string, std::string, std::string>, CostRow> rows;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, std::pair<double, int>> all;
  std::set<std::string> prim_filter;
  for (Primitive p : o.primitives) prim_filter.insert(primitive_name(p));
  const std::string one_ray_suffix = "_1ray";
  auto is_one_ray = [&](const std::string& m) {
    return m.size() > one_ray_suffix.size() && m.compare(m.size() - one_ray_suffix.size(), std::string::npos, one_ray_suffix) == 0;
  };
  for (const BenchRow& b : bench_rows) {
    if (!prim_filter.empty() && !prim_filter.count(b.primitive)) continue;
    // The one-ray set (random_1x64) gives the one-ray kernels their rows; the other methods timed
    // there for comparison keep their rows from the generators' families.
    if (one_ray_group(b.family) && b.family != kOneRayFamily) continue;  // random_1x8: information only
    if ((b.family == kOneRayFamily) != is_one_ray(b.method)) continue;
    auto key = std::make_tuple(b.primitive, b.method, b.precision, b.mode);
    CostRow& r = rows[key];
    r.primitive = b.primitive;
    r.method = b.method;
    r.precision = b.precision;
    r.mode = b.mode;
    if (b.family == "random" || b.family == kOneRayFamily) r.ns = b.ns_per_case;
    all[key].first += b.ns_per_case;
    all[key].second += 1;
    // Batched kernels answer bit for bit as their f32 twin: the twin's accuracy is theirs (a
    // one-ray kernel's twin is the method without the suffix).
    const std::string twin = is_one_ray(b.method) ? b.method.substr(0, b.method.size() - one_ray_suffix.size()) : b.method;
    auto it = acc.find({b.primitive, twin, b.mode == "peer" ? std::string("-") : b.precision});
    if (it != acc.end()) r.acc = it->second;
    r.exact = b.mode == "peer" && b.precision == "exact" && b.method.rfind("exact", 0) == 0;
  }
  for (auto& [k, r] : rows) {
    r.ns_all = all[k].first / all[k].second;
    if (std::isnan(r.ns)) r.ns = r.ns_all;  // no random family in the run: the mean stands in
  }
  std::map<std::string, std::vector<CostRow*>> by_prim;
  for (auto& [k, r] : rows) by_prim[r.primitive].push_back(&r);

  std::ostringstream md, csv;
  csv << "primitive,method,precision,mode,ns_per_case,ns_all_families,checks,false_miss_rate,false_hit_rate,"
         "leaks,groups,bits_mean,bits_max,pareto_error,pareto_bits\n";
  md << "# What accuracy costs in time\n\nns: median ns per (ray, shape) pair on the `random` family (`_1ray` rows: "
        "one ray against 8 triangles, on `" << kOneRayFamily << "`, the random family's triangles 64 to a ray); ns "
        "(all): mean over every family timed. Accuracy: the campaign's counts merged over its families (batch8 rows: their f32 "
        "twin's, being bit-identical). Exact peers have error 0 by construction; other peers were not in the "
        "campaign (empty). P: on the Pareto frontier of (ns, error rate) / (ns, mean bits).\n";
  const std::vector<std::string> order = {"triangle", "box", "sphere", "patch"};
  for (const std::string& prim : order) {
    auto it = by_prim.find(prim);
    if (it == by_prim.end()) continue;
    auto& v = it->second;
    std::sort(v.begin(), v.end(), [](const CostRow* a, const CostRow* b) {
      if (std::isnan(a->ns) != std::isnan(b->ns)) return !std::isnan(a->ns);
      return a->ns < b->ns;
    });
    mark_pareto(v, [](const CostRow& r) { return r.err(); }, [](CostRow& r) -> bool& { return r.pareto_err; });
    mark_pareto(v, [](const CostRow& r) { return r.bits(); }, [](CostRow& r) -> bool& { return r.pareto_bits; });
    md << "\n## " << prim << "\n\n| method | precision | mode | ns | ns (all) | checks | false miss | false hit | "
          "leaks/groups | bits mean | bits max | P(err) | P(bits) |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|:-:|:-:|\n";
    for (const CostRow* r : v) {
      const Accuracy& a = r->acc;
      const bool has = a.has && a.cases;
      auto rate = [&](std::uint64_t x) { return has ? num(double(x) / double(a.cases), 3) : std::string(r->exact ? "0" : ""); };
      md << "| " << r->method << " | " << r->precision << " | " << r->mode << " | " << num(r->ns) << " | "
         << num(r->ns_all) << " | " << (has ? std::to_string(a.cases) : "") << " | " << rate(a.false_miss) << " | "
         << rate(a.false_hit) << " | " << (has ? std::to_string(a.leaks) + "/" + std::to_string(a.groups) : "")
         << " | " << (has ? num(a.bits_mean) : (r->exact ? "0" : "")) << " | " << (has ? num(a.bits_max) : "")
         << " | " << (r->pareto_err ? "✓" : "") << " | " << (r->pareto_bits ? "✓" : "") << " |\n";
      csv << r->primitive << ',' << r->method << ',' << r->precision << ',' << r->mode << ',' << num(r->ns, 5) << ','
          << num(r->ns_all, 5) << ',' << (has ? std::to_string(a.cases) : "") << ',' << rate(a.false_miss) << ','
          << rate(a.false_hit) << ',' << (has ? std::to_string(a.leaks) : "") << ','
          << (has ? std::to_string(a.groups) : "") << ',' << (has ? num(a.bits_mean, 5) : "") << ','
          << (has ? num(a.bits_max, 5) : "") << ',' << r->pareto_err << ',' << r->pareto_bits << '\n';
    }
    if (o.plot) {
      const bool ok1 = plot(o.out_dir, prim, v, false, log);
      const bool ok2 = plot(o.out_dir, prim, v, true, log);
      md << "\nPlots: `cost-" << prim << "-error.png` / `.svg` (error rate), `cost-" << prim
         << "-bits.png` / `.svg` (mean bits)" << (ok1 && ok2 ? "" : " — gnuplot FAILED, see the log") << ".\n";
    }
  }
  std::ofstream(fs::path(o.out_dir) / "cost.md") << md.str();
  std::ofstream(fs::path(o.out_dir) / "cost.csv") << csv.str();
  return md.str();
}

}  // namespace isect::bench
