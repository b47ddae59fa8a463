// The epsilon lab's sweep (isect/sweep.hpp): the renders, the table, the contact sheets and the plots.
#include "isect/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "isect/progress.hpp"

namespace isect::render {
namespace {

namespace fs = std::filesystem;
const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// One column of a contact sheet: a placement of the scene.
struct Placement {
  double scale, distance;
};
// One row: a strategy with its epsilon (-1: none).
struct Strategy {
  Offset offset;
  double eps;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", 100 * v);
  return b;
}
std::string strategy_label(const Strategy& s) {
  return std::string(name_of(s.offset)) + (s.eps >= 0 ? " " + num(s.eps) : "");
}
std::string file_safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}
// The scene's short name for files and labels: builtin:thin -> thin, dir/x.toml -> x.
std::string scene_name(const std::string& spec) {
  if (spec.rfind("builtin:", 0) == 0) return file_safe(spec.substr(8));
  return file_safe(fs::path(spec).stem().string());
}

float srgb(float x) {
  x = std::clamp(x, 0.f, 1.f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

// A sheet tile: the image in grey, failures (every class but ok and undecided) in red,
// undecided in blue, each by its rate in the pixel.
void draw_tile(OIIO::ImageBuf& sheet, int x0, int y0, const RenderResult& r) {
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const std::size_t i = std::size_t(y) * r.width + x;
      const float* p = &r.rgb[3 * i];
      const float g = 0.7f * srgb(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
      float f = 0, u = 0;
      if (!r.secondary.empty() && r.secondary[i] > 0) {
        u = r.class_rate[kRayClassCount - 1][i];
        f = std::max(0.f, 1.f - r.class_rate[0][i] - u);
      }
      const float k = 1 - std::min(1.f, f + u);
      const float c[3] = {g * k + f, g * k, g * k + u};
      sheet.setpixel(x0 + x, y0 + y, c, 3);
    }
}

void text(OIIO::ImageBuf& b, int x, int y, const std::string& s, int size) {
  static const bool have = fs::exists(kFont);
  if (!have) return;
  const float white[3] = {1, 1, 1};
  OIIO::ImageBufAlgo::render_text(b, x, y, s, size, kFont, white);
}

class Sheet {
 public:
  Sheet(int cols, int rows, int tw, int th) : cols_(cols), rows_(rows), tw_(tw), th_(th) {
    const int W = kLabel + cols * (tw + kGap), H = kHeader + rows * (th + kGap) + kFooter;
    buf_ = OIIO::ImageBuf(OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::FLOAT));
    const float bg[3] = {0.08f, 0.08f, 0.08f};
    OIIO::ImageBufAlgo::fill(buf_, bg);
  }
  void tile(int col, int row, const RenderResult& r) { draw_tile(buf_, kLabel + col * (tw_ + kGap), kHeader + row * (th_ + kGap), r); }
  void column_label(int col, const std::string& a, const std::string& b) {
    text(buf_, kLabel + col * (tw_ + kGap) + 2, 12, a, 10);
    text(buf_, kLabel + col * (tw_ + kGap) + 2, 24, b, 10);
  }
  void row_label(int row, const std::string& s) { text(buf_, 4, kHeader + row * (th_ + kGap) + th_ / 2 + 4, s, 11); }
  void footer(const std::string& s) { text(buf_, 4, kHeader + rows_ * (th_ + kGap) + 14, s, 11); }
  void write(const std::string& path) {
    OIIO::ImageBuf out;
    out.copy(buf_, OIIO::TypeDesc::UINT8);
    if (!out.write(path)) throw std::runtime_error("cannot write '" + path + "': " + out.geterror());
  }

 private:
  static constexpr int kLabel = 150, kHeader = 30, kGap = 2, kFooter = 20;
  int cols_, rows_, tw_, th_;
  OIIO::ImageBuf buf_;
};

void check_list(const char* what, std::size_t n) {
  if (n == 0) throw std::invalid_argument(std::string("sweep: no ") + what);
}

// The epsilon in the list nearest `want` in log scale (want when the list is empty).
double eps_or(const std::vector<double>& eps, double want) {
  double best = -1;
  for (double e : eps)
    if (e > 0 && (best < 0 || std::fabs(std::log10(e / want)) < std::fabs(std::log10(best / want)))) best = e;
  return best > 0 ? best : want;
}

double rate(const ClassCounts& c, std::initializer_list<int> classes) {
  const std::uint64_t n = c.total();
  if (!n) return 0;
  std::uint64_t k = 0;
  for (int i : classes) k += c.n[std::size_t(i)];
  return double(k) / double(n);
}

// gnuplot: the data file and script written beside each other, run in the plots directory.
bool gnuplot(const fs::path& dir, const std::string& name, const std::string& script, std::vector<std::string>& notes) {
  const fs::path gp = dir / (name + ".gp");
  std::ofstream(gp) << script;
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + gp.filename().string() + "' 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) notes.push_back("gnuplot failed for " + name + " (status " + std::to_string(rc) + ")");
  return rc == 0;
}

// The plot terminals: PNG for the report, SVG beside it.
std::string terminals(const std::string& name, const std::string& plot) {
  return "set terminal pngcairo noenhanced size 720,460 font ',10'\nset output '" + name + ".png'\n" + plot +
         "set terminal svg noenhanced size 720,460\nset output '" + name + ".svg'\nreplot\n";
}

}  // namespace

SweepConfig SweepConfig::defaults() {
  SweepConfig c;
  c.scenes = {"builtin:thin", "builtin:contact", "builtin:grazing", "builtin:terrain"};
  c.offsets.assign(std::begin(kOffsetStrategies), std::end(kOffsetStrategies));
  c.epsilons = {1e-6, 1e-4, 1e-2, 1};
  c.scales = {1e-3, 1, 1e3};
  c.distances = {0, 1e4, 1e7};
  c.f64 = {false, true};
  return c;
}

SweepResult run_sweep(const SweepConfig& cfg) {
  check_list("scenes", cfg.scenes.size());
  check_list("offset strategies", cfg.offsets.size());
  check_list("scales", cfg.scales.size());
  check_list("distances", cfg.distances.size());
  check_list("precisions", cfg.f64.size());
  for (double e : cfg.epsilons)
    if (!(e >= 0) || !std::isfinite(e)) throw std::invalid_argument("sweep: every epsilon must be finite and >= 0");
  for (double s : cfg.scales)
    if (!(s > 0) || !std::isfinite(s)) throw std::invalid_argument("sweep: every scale must be finite and > 0");
  for (double d : cfg.distances)
    if (!std::isfinite(d)) throw std::invalid_argument("sweep: every distance must be finite");
  std::vector<Strategy> strategies;
  for (Offset o : cfg.offsets) {
    if (!offset_uses_epsilon(o)) { strategies.push_back({o, -1}); continue; }
    if (cfg.epsilons.empty()) throw std::invalid_argument(std::string("sweep: ") + name_of(o) + " needs --epsilons");
    for (double e : cfg.epsilons) strategies.push_back({o, e});
  }
  std::vector<Placement> places;
  for (double s : cfg.scales)
    for (double d : cfg.distances) places.push_back({s, d});
  RenderOptions base;
  base.width = cfg.width;
  base.height = cfg.height;
  base.threads = cfg.threads;
  base.seed = cfg.seed;
  base.maps = true;
  base.cancel = cfg.cancel;
  validate(base);

  std::vector<Scene> scenes;
  for (const std::string& spec : cfg.scenes) scenes.push_back(load_scene(spec));  // SceneError names the file
  std::error_code ec;
  fs::create_directories(fs::path(cfg.out_dir) / "plots", ec);
  if (ec) throw std::runtime_error("cannot create '" + cfg.out_dir + "/plots': " + ec.message());

  SweepResult res;
  const std::uint64_t total = std::uint64_t(scenes.size()) * cfg.f64.size() * strategies.size() * places.size();
  io::Progress progress("sweep", total, cfg.progress);
  std::uint64_t done = 0;
  for (std::size_t si = 0; si < scenes.size() && !res.interrupted; ++si) {
    const std::string sname = scene_name(cfg.scenes[si]);
    for (bool f64 : cfg.f64) {
      if (res.interrupted) break;
      Sheet sheet(int(places.size()), int(strategies.size()), cfg.width, cfg.height);
      for (std::size_t c = 0; c < places.size(); ++c)
        sheet.column_label(int(c), "scale " + num(places[c].scale), "offset " + num(places[c].distance));
      for (std::size_t r = 0; r < strategies.size(); ++r) {
        sheet.row_label(int(r), strategy_label(strategies[r]));
        for (std::size_t c = 0; c < places.size(); ++c) {
          if (cfg.cancel && cfg.cancel->load()) { res.interrupted = true; break; }
          Scene sc = scenes[si];
          const double D = places[c].distance;
          transform_scene(sc, places[c].scale, {D, D, D});
          RenderOptions o = base;
          o.f64 = f64;
          o.offset = strategies[r].offset;
          if (strategies[r].eps >= 0) o.epsilon = strategies[r].eps;
          progress.set_note(sname + " " + (f64 ? "f64 " : "f32 ") + strategy_label(strategies[r]) + " x" +
                            num(places[c].scale) + " +" + num(D));
          const RenderResult rr = render(sc, o);
          if (rr.stats.interrupted) { res.interrupted = true; break; }
          SweepRow row;
          row.scene = sname;
          row.strategy = name_of(o.offset);
          row.precision = f64 ? "f64" : "f32";
          row.epsilon = strategies[r].eps;
          row.scale = places[c].scale;
          row.distance = D;
          row.counts = rr.stats.check.all;
          row.seconds = rr.stats.t_build + rr.stats.t_trace;
          row.resolved = rr.precision.resolved;
          res.rows.push_back(row);
          sheet.tile(int(c), int(r), rr);
          progress.update(++done);
        }
        if (res.interrupted) break;
      }
      sheet.footer(sname + " " + (f64 ? "f64" : "f32") + ": red = failures, blue = undecided" +
                   (res.interrupted ? "  [INTERRUPTED: partial]" : ""));
      const std::string sheet_name = "sheet-" + sname + "-" + (f64 ? "f64" : "f32") + ".png";
      sheet.write((fs::path(cfg.out_dir) / sheet_name).string());
      res.files.push_back(sheet_name);
    }
  }

  // ---------------------------------------------------------------- the table
  {
    std::ofstream csv(fs::path(cfg.out_dir) / "sweep.csv");
    csv << "scene,strategy,epsilon,scale,offset,precision,rays";
    for (int k = 0; k < kRayClassCount; ++k)
      csv << "," << kRayClassNames[k] << "," << kRayClassNames[k] << "_lo," << kRayClassNames[k] << "_hi";
    csv << ",failures,failures_lo,failures_hi,resolved" << (cfg.with_times ? ",seconds" : "") << "\n";
    for (const SweepRow& r : res.rows) {
      const std::uint64_t n = r.counts.total();
      csv << r.scene << "," << r.strategy << "," << (r.epsilon >= 0 ? num(r.epsilon) : "") << "," << num(r.scale) << ","
          << num(r.distance) << "," << r.precision << "," << n;
      auto put = [&](std::uint64_t k) {
        double lo, hi;
        wilson95(k, n, lo, hi);
        char b[96];
        std::snprintf(b, sizeof b, ",%.6g,%.6g,%.6g", n ? double(k) / double(n) : 0.0, lo, hi);
        csv << b;
      };
      for (int k = 0; k < kRayClassCount; ++k) put(r.counts.n[std::size_t(k)]);
      put(r.counts.failures());
      csv << "," << (r.resolved ? "yes" : "no");
      if (cfg.with_times) csv << "," << num(r.seconds);
      csv << "\n";
    }
    if (!csv) throw std::runtime_error("cannot write '" + cfg.out_dir + "/sweep.csv'");
    res.files.push_back("sweep.csv");

    std::ofstream md(fs::path(cfg.out_dir) / "sweep.md");
    md << "# Offset strategies swept\n\n"
       << "Every secondary ray of every render judged against the certified reference (docs/epsilon-lab.md). "
       << "Rates in % of the judged rays, with the 95% Wilson interval; failures = self_hit + acne + leak + "
       << "false_occlusion + wrong_hit. Renders " << cfg.width << "x" << cfg.height << ", seed " << cfg.seed
       << "; `resolved` = no precision warning.\n";
    std::string last;
    for (const SweepRow& r : res.rows) {
      const std::string key = r.scene + " " + r.precision;
      if (key != last) {
        md << "\n## " << r.scene << ", " << r.precision << "\n\n| strategy | ε | scale | offset | rays | failures | self_hit | "
           << "acne | leak | false_occlusion | wrong_hit | undecided | resolved" << (cfg.with_times ? " | time (s)" : "")
           << " |\n|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---" << (cfg.with_times ? "|--:" : "") << "|\n";
        last = key;
      }
      const std::uint64_t n = r.counts.total();
      auto cell = [&](std::uint64_t k) {
        if (!k) return std::string("0");
        double lo, hi;
        wilson95(k, n, lo, hi);
        return pct(double(k) / double(n)) + " (" + pct(lo) + "–" + pct(hi) + ")";
      };
      md << "| " << r.strategy << " | " << (r.epsilon >= 0 ? num(r.epsilon) : "—") << " | " << num(r.scale) << " | "
         << num(r.distance) << " | " << n << " | " << cell(r.counts.failures());
      for (int k = 1; k < kRayClassCount; ++k) md << " | " << cell(r.counts.n[std::size_t(k)]);
      md << " | " << (r.resolved ? "yes" : "**no**");
      if (cfg.with_times) md << " | " << num(r.seconds);
      md << " |\n";
    }
    if (res.interrupted) md << "\n**Interrupted**: the table holds the renders that finished.\n";
    res.files.push_back("sweep.md");
  }

  // ---------------------------------------------------------------- the summary
  // Which strategy is clean where: per precision, strategy (with epsilon) and scene, how many of
  // the placements had no failure among the judged rays (and none undecided), and the worst
  // failure rate; then what each strategy costs in render time with --maps off.
  {
    std::ofstream sm(fs::path(cfg.out_dir) / "summary.md");
    sm << "# Which offset strategy is clean where\n\n"
       << "From `isect sweep` (" << cfg.width << "x" << cfg.height << " renders, seed " << cfg.seed << "). A cell: "
       << "the placements (scale x offset from the origin) where no judged secondary ray failed and none was "
       << "undecided, of " << places.size() << "; then the worst failure rate (and, marked u, the worst undecided "
       << "rate) over the placements. Placements beyond what the precision resolves (a warning) count like "
       << "the others.\n";
    for (bool f64 : cfg.f64) {
      const std::string prec = f64 ? "f64" : "f32";
      sm << "\n## " << prec << "\n\n| strategy | ε |";
      for (const std::string& spec : cfg.scenes) sm << " " << scene_name(spec) << " |";
      sm << "\n|---|--:|";
      for (std::size_t k = 0; k < cfg.scenes.size(); ++k) sm << "---|";
      sm << "\n";
      for (const Strategy& st : strategies) {
        sm << "| " << name_of(st.offset) << " | " << (st.eps >= 0 ? num(st.eps) : "—") << " |";
        for (const std::string& spec : cfg.scenes) {
          const std::string sname = scene_name(spec);
          int clean = 0, n = 0;
          double worst = 0, worst_u = 0;
          for (const SweepRow& r : res.rows) {
            if (r.scene != sname || r.precision != prec || r.strategy != name_of(st.offset) || r.epsilon != st.eps) continue;
            ++n;
            const double t = double(std::max<std::uint64_t>(1, r.counts.total()));
            const double f = double(r.counts.failures()) / t, u = double(r.counts.n[kRayClassCount - 1]) / t;
            if (f == 0 && u == 0) ++clean;
            worst = std::max(worst, f);
            worst_u = std::max(worst_u, u);
          }
          if (!n) { sm << " |"; continue; }
          sm << " " << clean << "/" << n;
          if (worst > 0) sm << ", " << pct(worst) << "%";
          if (worst_u > 0) sm << ", u " << pct(worst_u) << "%";
          sm << " |";
        }
        sm << "\n";
      }
    }
    if (cfg.with_times && !res.interrupted) {
      // The cost: each strategy's render time with --maps off, at 4x the sweep's resolution, scale 1,
      // offset 0, f32, the median of 3, relative to `none` on the same scene.
      sm << "\n## Render time with --maps off\n\n"
         << "Each scene at " << 4 * cfg.width << "x" << 4 * cfg.height << ", scale 1, offset 0, f32, "
         << (cfg.threads ? std::to_string(cfg.threads) : std::string("all")) << " threads, --maps off; the median "
         << "of 3 renders (build + trace), relative to `none` on the same scene.\n\n| strategy |";
      for (const std::string& spec : cfg.scenes) sm << " " << scene_name(spec) << " |";
      sm << "\n|---|";
      for (std::size_t k = 0; k < cfg.scenes.size(); ++k) sm << "--:|";
      sm << "\n";
      std::vector<std::vector<double>> secs(cfg.offsets.size(), std::vector<double>(scenes.size(), 0));
      for (std::size_t si = 0; si < scenes.size(); ++si)
        for (std::size_t k = 0; k < cfg.offsets.size(); ++k) {
          RenderOptions o = base;
          o.maps = false;
          o.width = 4 * cfg.width;
          o.height = 4 * cfg.height;
          o.offset = cfg.offsets[k];
          o.epsilon = eps_or(cfg.epsilons, 1e-4);
          double t[3];
          for (double& x : t) {
            const RenderResult rr = render(scenes[si], o);
            x = rr.stats.t_build + rr.stats.t_trace;
          }
          std::sort(t, t + 3);
          secs[k][si] = t[1];
        }
      std::size_t none_k = cfg.offsets.size();
      for (std::size_t k = 0; k < cfg.offsets.size(); ++k)
        if (cfg.offsets[k] == Offset::none) none_k = k;
      for (std::size_t k = 0; k < cfg.offsets.size(); ++k) {
        sm << "| " << name_of(cfg.offsets[k]) << " |";
        for (std::size_t si = 0; si < scenes.size(); ++si) {
          char b[48];
          if (none_k < cfg.offsets.size() && secs[none_k][si] > 0)
            std::snprintf(b, sizeof b, " %.2fx (%.3g s) |", secs[k][si] / secs[none_k][si], secs[k][si]);
          else
            std::snprintf(b, sizeof b, " %.3g s |", secs[k][si]);
          sm << b;
        }
        sm << "\n";
      }
    }
    res.files.push_back("summary.md");
  }

  // ---------------------------------------------------------------- the plots
  const fs::path pd = fs::path(cfg.out_dir) / "plots";
  const double floor_rate = 1e-5;  // log axes: a rate of 0 is drawn at this floor
  auto clamp_rate = [&](double r) { return std::max(r, floor_rate); };
  std::map<std::string, std::vector<const SweepRow*>> by_scene;
  for (const SweepRow& r : res.rows) by_scene[r.scene + "-" + r.precision].push_back(&r);
  // The epsilon of the eps strategies in the scale and distance plots: the one nearest 1e-4.
  const double eps_ref = cfg.epsilons.empty() ? -1 : eps_or(cfg.epsilons, 1e-4);
  double scale_ref = cfg.scales[0];
  for (double s : cfg.scales)
    if (std::fabs(std::log10(s)) < std::fabs(std::log10(scale_ref))) scale_ref = s;
  const double dist_ref = *std::min_element(cfg.distances.begin(), cfg.distances.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  for (const auto& [key, rows] : by_scene) {
    // Rate against epsilon, one curve pair per scale (at the distance nearest 0).
    for (Offset o : cfg.offsets) {
      if (!offset_uses_epsilon(o) || cfg.epsilons.size() < 2) continue;
      const std::string name = "eps-" + key + "-" + file_safe(name_of(o));
      std::ofstream dat(pd / (name + ".dat"));
      dat << "# epsilon, then per scale: acne+self_hit rate, leak+false_occlusion rate\n";
      std::vector<double> eps = cfg.epsilons;
      std::sort(eps.begin(), eps.end());
      for (double e : eps) {
        if (!(e > 0)) continue;
        dat << num(e);
        for (double s : cfg.scales) {
          double a = 0, l = 0;
          for (const SweepRow* r : rows)
            if (r->strategy == name_of(o) && r->epsilon == e && r->scale == s && r->distance == dist_ref) {
              a = rate(r->counts, {1, 2});
              l = rate(r->counts, {3, 4});
            }
          dat << " " << clamp_rate(a) << " " << clamp_rate(l);
        }
        dat << "\n";
      }
      dat.close();
      std::ostringstream p;
      p << "set title '" << key << ": " << name_of(o) << " (offset " << num(dist_ref) << "; rates of 0 drawn at 1e-5)'\n"
        << "set logscale xy\nset format y '%.0e'\nset format x '%.0e'\nset xlabel 'epsilon'\nset ylabel 'rate of judged rays'\nset yrange [" << floor_rate / 2
        << ":1.5]\nset key outside right\nset grid\nplot ";
      for (std::size_t k = 0; k < cfg.scales.size(); ++k)
        p << (k ? ", " : "") << "'" << name << ".dat' using 1:" << 2 + 2 * k << " with linespoints lw 2 dt 1 lc " << k + 1
          << " title 'acne+self, scale " << num(cfg.scales[k]) << "', '" << name << ".dat' using 1:" << 3 + 2 * k
          << " with linespoints lw 2 dt 2 lc " << k + 1 << " title 'leak+false occl., scale " << num(cfg.scales[k]) << "'";
      p << "\n";
      if (gnuplot(pd, name, terminals(name, p.str()), res.notes)) {
        res.files.push_back("plots/" + name + ".png");
        res.files.push_back("plots/" + name + ".svg");
      }
    }
    // Failure rate against scale (at the distance nearest 0) and against distance (at the scale
    // nearest 1), one curve per strategy; eps strategies at eps_ref.
    for (int axis = 0; axis < 2; ++axis) {
      const std::vector<double>& xs = axis == 0 ? cfg.scales : cfg.distances;
      if (xs.size() < 2) continue;
      const std::string name = std::string(axis == 0 ? "scale-" : "distance-") + key;
      std::ofstream dat(pd / (name + ".dat"));
      dat << "# " << (axis == 0 ? "scale" : "distance") << ", then per strategy: failure rate\n";
      std::vector<double> sorted = xs;
      std::sort(sorted.begin(), sorted.end());
      for (double x : sorted) {
        dat << (axis == 1 && x == 0 ? num(1.0) : num(x));  // distance 0 drawn at 1 on the log axis
        for (Offset o : cfg.offsets) {
          const double e = offset_uses_epsilon(o) ? eps_ref : -1;
          double f = 0;
          for (const SweepRow* r : rows)
            if (r->strategy == name_of(o) && r->epsilon == e && (axis == 0 ? r->scale == x && r->distance == dist_ref
                                                                           : r->distance == x && r->scale == scale_ref))
              f = double(r->counts.failures()) / double(std::max<std::uint64_t>(1, r->counts.total()));
          dat << " " << clamp_rate(f);
        }
        dat << "\n";
      }
      dat.close();
      std::ostringstream p;
      p << "set title '" << key << ": failure rate against " << (axis == 0 ? "scale" : "distance from the origin")
        << (eps_ref >= 0 ? " (eps strategies at " + num(eps_ref) + ")" : std::string()) << "'\n"
        << "set logscale xy\nset format y '%.0e'\nset format x '%.0e'\nset xlabel '" << (axis == 0 ? "scene scale" : "offset of the scene (0 drawn at 1)")
        << "'\nset ylabel 'failures / judged rays'\nset yrange [" << floor_rate / 2 << ":1.5]\nset key outside right\nset grid\nplot ";
      for (std::size_t k = 0; k < cfg.offsets.size(); ++k)
        p << (k ? ", " : "") << "'" << name << ".dat' using 1:" << 2 + k << " with linespoints lw 2 title '"
          << name_of(cfg.offsets[k]) << "'";
      p << "\n";
      if (gnuplot(pd, name, terminals(name, p.str()), res.notes)) {
        res.files.push_back("plots/" + name + ".png");
        res.files.push_back("plots/" + name + ".svg");
      }
    }
  }
  return res;
}

}  // namespace isect::render
