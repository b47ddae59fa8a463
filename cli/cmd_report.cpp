// `isect report`: the lab's main job end to end, written as one browsable report (index.html,
// index.md) with every figure's command, commit, compiler, flags, machine and wall time.
//
// Each stage is the isect program itself run with the arguments the report prints (so "the
// command that made it" is the command that made it): the sample suites' table, short campaigns
// of the four primitives, a short benchmark and the cost table with its Pareto plots, the tracer's
// artifact maps on a built-in scene per failure kind, and the default offset sweep. A progress
// line per stage goes to stderr; Ctrl-C or SIGTERM stops the running stage (it keeps what it did),
// runs no further one, and the report says which stages finished.
#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "isect/files.hpp"
#include "report.hpp"
#include "signals.hpp"

extern char** environ;

namespace isect::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string out = "report";
  std::string cases = std::string(ISECT_SOURCE_DIR) + "/tests/data/cases";
  std::string primitives = "triangle,box,sphere,patch";
  bool full = false, quick = false, open = false;
};

// How large each stage is: the default (what the quick start runs, <= 3 minutes on 2 cores),
// --full (the figures set) and --quick (seconds: the report's own tests).
struct Size {
  const char* campaign_cases;
  const char* bench_cases;
  const char* bench_reps;
  bool bench_peers;
  const char* render_width;
  std::vector<std::string> sweep;  // extra arguments of the sweep stage
};
Size size_of(const ReportArgs& a) {
  if (a.quick)
    return {"20000", "64", "3", false, "80",
            {"builtin:thin", "builtin:contact", "--offsets", "none,rtg6,eps-ray,skip-self", "--epsilons", "1e-4,1e-2",
             "--scales", "1,100", "--distances", "0,1e6", "--precision", "f32", "--width", "32", "--height", "24"}};
  if (a.full) return {"1000000", "2048", "31", true, "320", {}};
  return {"200000", "256", "5", false, "200", {}};
}

struct Stage {
  std::string id, section, title;
  std::vector<std::string> args;  // of the isect program
  std::string stdout_file;        // relative to the report's directory ("" : into the log)
  enum State { not_run, ok, failed, interrupted } state = not_run;
  int code = 0;
  double seconds = 0;
};

std::string quote_arg(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t'\"\\$`*?;&|<>()") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
std::string command_text(const Stage& s) {
  std::string c = "isect";
  for (const std::string& a : s.args) c += " " + quote_arg(a);
  if (!s.stdout_file.empty()) c += " > " + s.stdout_file;
  return c;
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("isect") : p.string();
}

std::string sh(const std::string& cmd) {  // the first line a shell command prints ("" on failure)
  std::string out;
  if (FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[512];
    if (fgets(buf, sizeof buf, p)) out = buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// What the figures were made with: commit, compiler, flags, machine.
struct Provenance {
  std::string commit, compiler, flags, cpu, date;
  unsigned cores = 0;
};
Provenance provenance() {
  Provenance p;
  const std::string src = ISECT_SOURCE_DIR;
  p.commit = sh("git -C " + quote_arg(src) + " rev-parse --short HEAD");
  if (p.commit.empty()) p.commit = "unknown (not a git checkout)";
  else if (!sh("git -C " + quote_arg(src) + " status --porcelain --untracked-files=no").empty()) p.commit += " (with local changes)";
  p.compiler = __VERSION__;
#ifdef __clang__
  p.compiler = "clang " + p.compiler;
#elif defined(__GNUC__)
  p.compiler = "g++ " + p.compiler;
#endif
  p.flags = ISECT_BUILD_FLAGS;
  p.cpu = sh("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'");
  p.cores = std::thread::hardware_concurrency();
  char d[40];
  const std::time_t now = std::time(nullptr);
  std::strftime(d, sizeof d, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  p.date = d;
  return p;
}

// Runs one stage as a child process; polls the stop flag and passes a stop on to the child.
void run_stage(Stage& s, const std::string& dir, const std::atomic<bool>* stop) {
  const std::string exe = self_exe();
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), s.args.begin(), s.args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = dir + "/logs/" + s.id + ".log";
  const std::string out = s.stdout_file.empty() ? log : dir + "/" + s.stdout_file;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | (s.stdout_file.empty() ? O_APPEND : O_TRUNC), 0644);
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    s.state = Stage::failed;
    s.code = -1;
    return;
  }
  bool signalled = false;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (stop && stop->load() && !signalled) {
      kill(pid, SIGINT);  // the stage stops at its next check and keeps what it did
      signalled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  s.state = signalled || (stop && stop->load()) ? Stage::interrupted : s.code == 0 ? Stage::ok : Stage::failed;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Markdown pulled in from a stage's output one heading level down (its "# title" becomes "##").
std::string demote(const std::string& md, int levels) {
  std::stringstream in(md), out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '#') line = std::string(std::size_t(levels), '#') + line;
    out << line << "\n";
  }
  return out.str();
}

std::string markdown_to_html(const std::string& md) {
  cmark_gfm_core_extensions_ensure_registered();
  cmark_parser* p = cmark_parser_new(CMARK_OPT_DEFAULT | CMARK_OPT_UNSAFE);
  for (const char* ext : {"table", "autolink"})
    if (cmark_syntax_extension* e = cmark_find_syntax_extension(ext)) cmark_parser_attach_syntax_extension(p, e);
  cmark_parser_feed(p, md.data(), md.size());
  cmark_node* doc = cmark_parser_finish(p);
  char* html = cmark_render_html(doc, CMARK_OPT_DEFAULT | CMARK_OPT_UNSAFE, cmark_parser_get_syntax_extensions(p));
  std::string out(html);
  free(html);
  cmark_node_free(doc);
  cmark_parser_free(p);
  return out;
}

// The page around the Markdown: a style sheet, and a self-check that the browser test reads
// (every image loaded, every table with rows), nothing fetched from the network.
std::string html_page(const std::string& body) {
  return R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>isect report</title>
<style>
body { font-family: DejaVu Sans, sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 12px; display: block; overflow-x: auto; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; white-space: nowrap; }
th { background: #f0f0f0; } td:first-child, th:first-child { text-align: left; }
img { max-width: 100%; border: 1px solid #ddd; margin: 4px 0; }
code { background: #f4f4f4; padding: 1px 3px; font-size: 12px; }
pre code { display: block; padding: 6px; white-space: pre-wrap; }
.gallery img { max-width: 32%; vertical-align: top; }
</style></head><body>
)" + body + R"(
<div id="selfcheck"></div>
<script>
window.addEventListener('load', () => {
  const imgs = [...document.images];
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
  const tables = [...document.querySelectorAll('table')];
  const empty = tables.filter(t => t.querySelectorAll('tbody tr').length < 1).length;
  const d = document.getElementById('selfcheck');
  d.setAttribute('data-images', imgs.length);
  d.setAttribute('data-broken', broken.join(' '));
  d.setAttribute('data-tables', tables.length);
  d.setAttribute('data-empty-tables', empty);
  d.setAttribute('data-done', '1');
});
</script>
</body></html>
)";
}

// The JSON of a render as a one-line class summary: "ok 98.1%, leak 1.9% of 1234 rays".
std::string render_classes(const std::string& json_path) {
  const std::string j = slurp(json_path);
  if (j.empty()) return "";
  // The "all" block of "check": counts by class, written by stats_json in a fixed order.
  const auto at = j.find("\"all\"");
  if (at == std::string::npos) return "";
  std::string out;
  std::uint64_t total = 0;
  std::vector<std::pair<std::string, std::uint64_t>> cls;
  for (const char* c : {"ok", "self_hit", "acne", "leak", "false_occlusion", "wrong_hit", "undecided"}) {
    const auto k = j.find("\"" + std::string(c) + "\"", at);
    const auto n = k == std::string::npos ? k : j.find("\"count\":", k);
    if (n == std::string::npos) continue;
    const std::uint64_t v = std::strtoull(j.c_str() + n + 8, nullptr, 10);
    total += v;
    cls.push_back({c, v});
  }
  for (const auto& [c, v] : cls) {
    if (!v) continue;
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %.3g%%", out.empty() ? "" : ", ", c.c_str(), total ? 100.0 * double(v) / double(total) : 0.0);
    out += b;
  }
  return out + " of " + std::to_string(total) + " secondary rays";
}

struct RenderCase {
  std::string id, title, scene;
  std::vector<std::string> opts;
  std::vector<const char*> maps;  // the class maps to show
};

void run(const ReportArgs& a) {
  const std::vector<Primitive> prims = report_primitives(a.primitives);
  const Size sz = size_of(a);
  // The directory belongs to this run: a lock, and an earlier report's files are replaced, never
  // anything else's.
  std::error_code ec;
  if (fs::exists(a.out) && !fs::is_directory(a.out)) throw Exit(2, "report: --out " + a.out + " exists and is not a directory");
  if (fs::exists(a.out) && !fs::is_empty(a.out) && !fs::exists(fs::path(a.out) / ".isect-report"))
    throw Exit(2, "report: --out " + a.out + " is not empty and holds no earlier report (choose another directory)");
  fs::create_directories(a.out, ec);
  if (ec) throw Exit(2, "report: cannot create " + a.out + ": " + ec.message());
  const int lock = ::open((fs::path(a.out) / ".isect-report").c_str(), O_RDWR | O_CREAT, 0644);
  if (lock < 0 || flock(lock, LOCK_EX | LOCK_NB) != 0)
    throw Exit(2, "report: " + a.out + " is in use by another report run");
  for (const auto& e : fs::directory_iterator(a.out))
    if (e.path().filename() != ".isect-report") fs::remove_all(e.path(), ec);
  fs::create_directories(fs::path(a.out) / "logs");
  const std::string D = a.out;

  std::vector<Stage> st;
  const std::string prim_list = a.primitives;
  st.push_back({"suites", "suites", "the sample suites", {"report", "suites", "--cases", a.cases, "--primitives", prim_list}, "suites.md"});
  for (Primitive p : prims) {
    const std::string n = primitive_name(p);
    st.push_back({"campaign-" + n, "campaigns", "campaign: " + n,
                  {"fuzz", n, "--cases", sz.campaign_cases, "--seed", "1", "--out", D + "/campaigns/" + n, "-q"}, ""});
  }
  {
    std::vector<std::string> b = {"bench"};
    for (Primitive p : prims) b.push_back(primitive_name(p));
    for (const std::string& x : {std::string("--cases"), std::string(sz.bench_cases), std::string("--reps"), std::string(sz.bench_reps),
                                 std::string("--format"), std::string("csv"), std::string("-o"), D + "/bench.csv", std::string("-q")})
      b.push_back(x);
    if (!sz.bench_peers) b.push_back("--no-slow-peers");
    st.push_back({"bench", "cost", "benchmark", b, ""});
    st.push_back({"cost", "cost", "cost table", {"table", "cost", "--from", D + "/campaigns", "--bench", D + "/bench.csv", "-o", D + "/cost"}, "cost.md"});
  }
  const std::vector<RenderCase> renders = {
      {"leaks", "Leaks: a 2 mm wall and a 2 mm glass pane, eps-ray with a 1 cm tmin", "thin", {"--offset", "eps-ray", "--epsilon", "1e-2"}, {"leak"}},
      {"clean", "The same scene with rtg6: nothing jumps past the wall", "thin", {"--offset", "rtg6"}, {"leak", "acne"}},
      {"acne", "Self-hits and acne: spheres on a plane and on each other, no offset", "contact", {"--offset", "none"}, {"self_hit", "acne"}},
      {"contact", "Lost contact shadows: the same spheres, eps-ray 1e-2", "contact", {"--offset", "eps-ray", "--epsilon", "1e-2"}, {"leak"}},
      {"neighbours", "False occlusion by neighbours: a corrugated mesh at (1e3, 1e3, 0), rtg6", "grazing",
       {"--offset", "rtg6", "--scene-offset", "1e3,1e3,0"}, {"false_occlusion", "leak"}},
      {"far", "Beyond f32: a sphere on a plane at x = 1e7, rtg6", "far", {"--offset", "rtg6"}, {"false_occlusion", "leak", "undecided"}},
      {"terrain", "A height field under a low sun, error-bound", "terrain", {"--offset", "error-bound"}, {"acne", "leak"}},
  };
  for (const RenderCase& r : renders) {
    std::vector<std::string> args = {"render", "builtin:" + r.scene};
    args.insert(args.end(), r.opts.begin(), r.opts.end());
    for (const std::string& x : {std::string("--width"), std::string(sz.render_width), std::string("--maps"), D + "/render/" + r.id,
                                 std::string("--map-overlay"), std::string("--png"), D + "/render/" + r.id + ".png",
                                 std::string("--out"), D + "/render/" + r.id + ".exr", std::string("--quiet"), std::string("--no-times")})
      args.push_back(x);
    st.push_back({"render-" + r.id, "render", "render: " + r.id, args, "render/" + r.id + ".txt"});
  }
  fs::create_directories(fs::path(D) / "render");
  {
    std::vector<std::string> args = {"sweep"};
    args.insert(args.end(), sz.sweep.begin(), sz.sweep.end());
    for (const std::string& x : {std::string("--out"), D + "/sweep", std::string("--quiet")}) args.push_back(x);
    st.push_back({"sweep", "sweep", "offset sweep", args, ""});
  }
  if (a.full) {
    st.push_back({"bench-oracle", "oracle", "oracle against CGAL", {"bench", "oracle", "--format", "csv", "-o", D + "/oracle-bench.csv", "-q"}, ""});
    st.push_back({"bench-render", "render-bench", "tracer against Embree", {"bench", "render", "-o", D + "/render-bench.md"}, ""});
  }

  // ---------------------------------------------------------------- run the stages
  StopOnSignal stop;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (stop.stopped()) break;
    std::fprintf(stderr, "report: [%zu/%zu] %s: %s\n", i + 1, st.size(), st[i].title.c_str(), command_text(st[i]).c_str());
    run_stage(st[i], D, stop.flag());
    const char* what = st[i].state == Stage::ok ? "done" : st[i].state == Stage::interrupted ? "INTERRUPTED" : "FAILED";
    std::fprintf(stderr, "report: [%zu/%zu] %s: %s in %.1f s%s\n", i + 1, st.size(), st[i].title.c_str(), what, st[i].seconds,
                 st[i].state == Stage::failed ? (" (exit " + std::to_string(st[i].code) + ", see " + D + "/logs/" + st[i].id + ".log)").c_str() : "");
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool interrupted = stop.stopped();

  // ---------------------------------------------------------------- index.md
  const Provenance pv = provenance();
  std::ostringstream md;
  auto find = [&](const std::string& id) -> const Stage* {
    for (const Stage& s : st)
      if (s.id == id) return &s;
    return nullptr;
  };
  auto made_by = [&](const Stage& s) {
    std::ostringstream o;
    const char* state = s.state == Stage::ok ? "" : s.state == Stage::interrupted ? " — **interrupted: partial**"
                        : s.state == Stage::failed ? " — **failed** (see logs/)" : " — **not run**";
    char t[32];
    std::snprintf(t, sizeof t, "%.1f s", s.seconds);
    o << "\n*Made by* `" << command_text(s) << "` *in " << (s.state == Stage::not_run ? std::string("—") : std::string(t)) << "*" << state << "\n\n";
    return o.str();
  };
  md << "# isect report\n\n"
     << "The lab's main job: every method against exact answers on the sample suites and on campaigns, what "
     << "accuracy costs in time, and what the offset strategies do in the tracer.\n\n"
     << "| | |\n|---|---|\n"
     << "| commit | " << pv.commit << " |\n"
     << "| compiler | " << pv.compiler << " |\n"
     << "| flags | `" << pv.flags << "` |\n"
     << "| machine | " << pv.cpu << ", " << pv.cores << " hardware threads |\n"
     << "| made | " << pv.date << ", " << [&] { char b[32]; std::snprintf(b, sizeof b, "%.0f s", total); return std::string(b); }()
     << (a.full ? " (--full)" : a.quick ? " (--quick)" : "") << " |\n\n";
  if (interrupted) {
    md << "**Interrupted.** The stages that finished are below; the rest did not run:";
    for (const Stage& s : st)
      if (s.state != Stage::ok) md << " " << s.title << (s.state == Stage::interrupted ? " (partial)" : "") << ";";
    md << "\n\n";
  }
  md << "Contents: [sample suites](#suites) · [campaigns](#campaigns) · [cost](#cost) · [tracer](#tracer) · "
     << "[sweep](#sweep) · [how each figure was made](#provenance)\n\n";
  // Sample suites.
  md << "<a id=\"suites\"></a>\n\n";
  if (const Stage* s = find("suites"); s && s->state != Stage::not_run) md << demote(slurp(D + "/suites.md"), 1) << made_by(*s);
  // Campaigns.
  md << "<a id=\"campaigns\"></a>\n\n## Campaigns\n\nEvery case of seeded generators aimed at known sources of error, every method in both "
     << "precisions, against the oracle (fuzz/README.md). Per method, precision and family: false misses and hits, "
     << "leaks in edge and vertex groups, t error in ULPs. Representative findings are in each campaign's "
     << "`findings/` (one file per method and precision); each row can be replayed with `isect explain`.\n\n";
  for (Primitive p : prims) {
    const std::string n = primitive_name(p);
    const Stage* s = find("campaign-" + n);
    if (!s || s->state == Stage::not_run) continue;
    // The campaign's own title lines give way to this section's heading.
    std::string summary;
    {
      std::stringstream in(slurp(D + "/campaigns/" + n + "/summary.md"));
      for (std::string line; std::getline(in, line);)
        if (line.empty() || line[0] != '#') summary += line + "\n";
    }
    md << "### " << n << "\n\n" << summary;
    // Two representative findings with their explain commands.
    std::vector<std::string> files;
    if (fs::is_directory(D + "/campaigns/" + n + "/findings"))
      for (const auto& e : fs::directory_iterator(D + "/campaigns/" + n + "/findings")) files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    int shown = 0;
    md << "\nFindings: ";
    for (const std::string& f : files) md << "[" << f << "](campaigns/" << n << "/findings/" << f << ") ";
    md << "\n\n";
    for (const std::string& f : files) {
      if (shown >= 2) break;
      std::ifstream in(D + "/campaigns/" + n + "/findings/" + f);
      std::string header, row;
      if (!std::getline(in, header) || !std::getline(in, row)) continue;
      md << "- `" << f << "`, first row: `sed -n 2p campaigns/" << n << "/findings/" << f << " | isect explain " << n << "`\n";
      ++shown;
    }
    md << made_by(*s);
  }
  // Cost.
  if (const Stage* s = find("cost"); s && s->state != Stage::not_run) {
    md << "<a id=\"cost\"></a>\n\n## What accuracy costs\n\n"
       << "ns per (ray, shape) pair from a short benchmark beside the campaigns' error rates; the Pareto plots "
       << "put every method, scalar and batched, between speed and accuracy (docs/cost.md).\n\n"
       << demote(slurp(D + "/cost.md"), 2) << "\n<div class=\"gallery\">\n\n";
    for (Primitive p : prims) {
      const std::string png = std::string("cost/cost-") + primitive_name(p) + "-error.png";
      if (fs::exists(D + "/" + png)) md << "![cost of " << primitive_name(p) << "](" << png << ") ";
    }
    md << "\n\n</div>\n" << made_by(*find("bench")) << made_by(*s);
  }
  // Tracer.
  md << "<a id=\"tracer\"></a>\n\n## The tracer's artifact maps\n\n"
     << "Every secondary ray judged against a certified reference: what a tracer with an exact hit point finds "
     << "(docs/epsilon-lab.md). The image, then per class the rate map on a fixed scale (0 .. 1) over the image.\n\n";
  for (const RenderCase& r : renders) {
    const Stage* s = find("render-" + r.id);
    if (!s || s->state == Stage::not_run) continue;
    md << "### " << r.title << "\n\n" << render_classes(D + "/render/" + r.id + ".json") << ".\n\n<div class=\"gallery\">\n\n"
       << "![" << r.id << "](render/" << r.id << ".png) ";
    for (const char* m : r.maps)
      if (fs::exists(D + "/render/" + r.id + "/" + m + ".png")) md << "![" << m << "](render/" << r.id << "/" << m << ".png) ";
    md << "\n\n</div>\n" << made_by(*s);
  }
  // Sweep.
  if (const Stage* s = find("sweep"); s && s->state != Stage::not_run) {
    md << "<a id=\"sweep\"></a>\n\n" << demote(slurp(D + "/sweep/summary.md"), 1) << "\nThe full table: [sweep.md](sweep/sweep.md), [sweep.csv](sweep/sweep.csv).\n\n";
    std::vector<std::string> sheets, plots;
    if (fs::is_directory(D + "/sweep"))
      for (const auto& e : fs::directory_iterator(D + "/sweep"))
        if (e.path().extension() == ".png") sheets.push_back(e.path().filename().string());
    if (fs::is_directory(D + "/sweep/plots"))
      for (const auto& e : fs::directory_iterator(D + "/sweep/plots"))
        if (e.path().extension() == ".png") plots.push_back(e.path().filename().string());
    std::sort(sheets.begin(), sheets.end());
    std::sort(plots.begin(), plots.end());
    md << "### Contact sheets\n\nOne tile per combination: the image in grey, failures in red, undecided in blue.\n\n";
    for (const std::string& f : sheets) md << "![" << f << "](sweep/" << f << ")\n\n";
    md << "### Plots\n\n<div class=\"gallery\">\n\n";
    for (const std::string& f : plots) md << "![" << f << "](sweep/plots/" << f << ") ";
    md << "\n\n</div>\n" << made_by(*s);
  }
  if (a.full) {
    for (const char* id : {"bench-oracle", "bench-render"})
      if (const Stage* s = find(id); s && s->state != Stage::not_run) {
        md << "## " << s->title << "\n\n";
        if (std::string(id) == "bench-render") md << demote(slurp(D + "/render-bench.md"), 2);
        else md << "[oracle-bench.csv](oracle-bench.csv)\n";
        md << made_by(*s);
      }
  }
  // Provenance of every stage.
  md << "<a id=\"provenance\"></a>\n\n## How each figure was made\n\nEvery stage is the isect program run with these arguments (the report "
     << "directory was `" << D << "`); the commit, compiler, flags and machine are at the top.\n\n"
     << "| stage | command | wall time | state |\n|---|---|--:|---|\n";
  for (const Stage& s : st) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f s", s.seconds);
    md << "| " << s.title << " | `" << command_text(s) << "` | " << (s.state == Stage::not_run ? "—" : t) << " | "
       << (s.state == Stage::ok ? "done" : s.state == Stage::interrupted ? "interrupted (partial)" : s.state == Stage::failed ? "failed (exit " + std::to_string(s.code) + ")" : "not run")
       << " |\n";
  }
  const std::string index_md = md.str();
  io::write_file_atomic(D + "/index.md", index_md);
  io::write_file_atomic(D + "/index.html", html_page(markdown_to_html(index_md)));
  const std::string html = fs::absolute(D + "/index.html").string();
  std::printf("report: %s (%.0f s)%s\n", html.c_str(), total, interrupted ? " — interrupted, partial" : "");
  if (a.open) {
    const std::string cmd = "xdg-open " + quote_arg(html) + " >/dev/null 2>&1 &";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "report: could not open a browser; open %s\n", html.c_str());
  }
  bool failed = false;
  for (const Stage& s : st) failed |= s.state == Stage::failed;
  ::close(lock);
  if (interrupted) throw Exit(1, "interrupted: the finished stages are in the report");
  if (failed) throw Exit(1, "some stages failed: see the report's last table and " + D + "/logs/");
}

void add(CLI::App& root) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = root.add_subcommand(
      "report", "The main job, end to end: sample suites, campaigns, cost table, the tracer's artifact maps and "
                "the offset sweep, written to DIR/index.html and DIR/index.md (about 3 minutes on 2 cores)");
  cmd->add_option("--out", a->out, "report directory (default: report; an earlier report there is replaced)");
  cmd->add_flag("--full", a->full, "the full figures set: 1M-case campaigns, the full benchmark with its peers, "
                                   "the oracle and render benchmarks (tens of minutes)");
  cmd->add_flag("--quick", a->quick, "a small report in seconds (for tests): fewer cases, a small sweep");
  cmd->add_flag("--open", a->open, "open index.html in a browser when done");
  cmd->add_option("--cases", a->cases, "directory with the sample suites' <primitive>.csv (default: tests/data/cases)");
  cmd->add_option("--primitives", a->primitives, "comma-separated primitives (default: all four)");
  cmd->callback([a, cmd] {
    if (cmd->got_subcommand("suites")) return;
    if (a->full && a->quick) throw Exit(2, "report: --full and --quick exclude each other");
    run(*a);
  });
  auto s = std::make_shared<ReportArgs>();
  auto* suites = cmd->add_subcommand("suites", "Only the sample suites' table, as Markdown on stdout");
  suites->add_option("--cases", s->cases, "directory with <primitive>.csv case files")->capture_default_str();
  suites->add_option("--primitives", s->primitives, "comma-separated primitives")->capture_default_str();
  suites->callback([s] { print_suites_report(s->cases, s->primitives); });
}

}  // namespace
ISECT_REGISTER_COMMAND(90, add);
}  // namespace isect::cli
