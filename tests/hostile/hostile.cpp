// Hostile input, one case per class (issue 14): the input, the exit code, the message's place and
// reason, nothing on stdout, nothing half-written. Everything runs the `isect` program as a user
// would; every case is fast (parse-time refusals, tiny campaigns).
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int code;
  std::string out, err;
};

fs::path root() { return fs::temp_directory_path() / ("isect-hostile-" + std::to_string(::getpid())); }
struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    fs::remove_all(root(), ec);
  }
} cleanup;

fs::path scratch(const std::string& name) {
  const fs::path p = root() / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Runs `isect ARGS` through sh (so ARGS may hold redirections and `ulimit`).
Run isect(const std::string& args, const std::string& prefix = "") {
  fs::create_directories(root());
  const std::string err = (root() / "stderr.txt").string();
  const std::string cmd = prefix + std::string(ISECT_BIN_DIR) + "/isect " + args + " 2>" + err;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out, slurp(err)};
}

// The refusal every class shares: exit 2, the message holds each of `want`, stdout empty.
void refused(const Run& r, const std::vector<std::string>& want) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  for (const auto& w : want) CHECK_THAT(r.err, Catch::Contains(w));
}

const std::string kScene = std::string(ISECT_TEST_DATA) + "/render/";



// A minimal TOML scene with one extra table text.
std::string toml_scene(const std::string& extra, const std::string& object = "center = [0, 0, 0]\nradius = 1\n") {
  return extra + "\n[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"sphere\"\nmaterial = \"m\"\n" + object;
}

}  // namespace

namespace {
struct Opt { std::string cmd, opt; };
// Every option with a negative value (CLI11 wrapped -5 into 2^64 - 5); overflow and non-finite
// values on the options listed in `more` (each run loads the whole program: keep the count low).
void check_options(const std::vector<Opt>& opts, const std::vector<std::size_t>& more) {
  for (const auto& o : opts) {
    INFO(o.cmd << " " << o.opt);
    refused(isect(o.cmd + " " + o.opt + " -5"), {o.opt});
  }
  for (std::size_t i : more)
    for (const char* v : {"18446744073709551616", "nan"}) {
      INFO(opts[i].cmd << " " << opts[i].opt << " " << v);
      refused(isect(opts[i].cmd + " " + opts[i].opt + " " + v), {opts[i].opt});
    }
  CHECK(!fs::exists(root() / "never"));
}
}  // namespace

TEST_CASE("hostile: every numeric option of render goes through the checked parser", "[hostile]") {
  check_options({{"render builtin:softshadow", "--width"}, {"render builtin:softshadow", "--height"},
                 {"render builtin:softshadow", "--spp"}, {"render builtin:softshadow", "--threads"},
                 {"render builtin:softshadow", "--seed"}, {"render builtin:softshadow", "--max-depth"},
                 {"render builtin:softshadow", "--contrast"}, {"render builtin:softshadow", "--light-samples"},
                 {"render builtin:softshadow", "--glossy-samples"}, {"render builtin:softshadow", "--adaptive-depth"}},
                {0, 6});
  refused(isect("render builtin:softshadow --threads 100000"), {"--threads", "out of range"});
  refused(isect("render builtin:softshadow --spp 2147483647 --aa stratified"), {"--spp", "1..65536"});
  refused(isect("render builtin:softshadow --width 65536 --height 65536"), {"larger than the limit"});
  refused(isect("render builtin:softshadow --width 0"), {"--width"});
  refused(isect("render builtin:softshadow --contrast inf"), {"--contrast", "not a finite number"});
}

TEST_CASE("hostile: every numeric option of fuzz and table accuracy goes through the checked parser (negative, overflow, NaN, junk)", "[hostile]") {
  const std::vector<Opt> opts = {
      {"fuzz triangle --out " + (root() / "never").string(), "--cases"},
      {"fuzz triangle --out " + (root() / "never").string(), "--seed"},
      {"fuzz triangle --out " + (root() / "never").string(), "--threads"},
      {"fuzz triangle --out " + (root() / "never").string(), "--t-error"},
      {"fuzz triangle --out " + (root() / "never").string(), "--time"},
      {"fuzz triangle --out " + (root() / "never").string(), "--findings"},
      {"table accuracy", "--cases"}, {"table accuracy", "--seed"}, {"table accuracy", "--threads"}};
  check_options(opts, {0, 1});
  // Caps on what an option may ask for, each with its documented range in the message.
  refused(isect("fuzz triangle --out " + (root() / "never").string() + " --threads 100000"), {"--threads", "out of range"});
  refused(isect("fuzz triangle --out " + (root() / "never").string() + " --cases 1,5"), {"--cases", "not an integer"});
}

// `bench` and `table cost` exist only where the bench module is built (not in the sanitizer build).
#ifdef ISECT_HAVE_BENCH
TEST_CASE("hostile: every numeric option of bench and table cost goes through the checked parser (negative, overflow, NaN, junk)", "[hostile]") {
  const std::vector<Opt> opts = {
      {"bench triangle", "--cases"}, {"bench triangle", "--reps"}, {"bench triangle", "--min-rep-ms"},
      {"bench triangle", "--seed"}, {"table cost", "--cases"}};
  check_options(opts, {0, 2});
  refused(isect("bench triangle --cases 18446744073709551615"), {"--cases"});
  refused(isect("bench triangle --cases 16 --reps 1 --min-rep-ms nan"), {"--min-rep-ms", "not a finite number"});
  refused(isect("bench triangle --reps 0"), {"--reps"});
}
#endif

TEST_CASE("hostile: explain and report check their whole input before printing anything", "[hostile]") {
  refused(isect("explain sphere 0,0,-5,0,0,1,0,inf,0,0,0,1,2"), {"13 fields"});          // one extra field
  refused(isect("explain sphere 0 0 -5 0 0 1 0 inf 0 0 0 1,5"), {"13 fields"});          // a decimal comma
  refused(isect("explain sphere 0,0,-5,0,0,1,0,inf,0,0,0,1 --precision f128"), {"f128"});
  refused(isect("explain sphere id,0,0,-5,0,0,1,0,inf,0,0,0,1,extra"), {"'extra'"});
  refused(isect("report --primitives triangle,cone"), {"cone"});
  CHECK(isect("explain sphere 0,0,-5,0,0,1,0,inf,0,0,0,1").code == 0);
}

TEST_CASE("hostile: case files: special files, encodings and bytes", "[hostile]") {
  const fs::path d = scratch("cases");
  fs::create_directories(d);
  const std::string head = "id,ox,oy,oz,dx,dy,dz,tmin,tmax,cx,cy,cz,r\n";
  // Unbounded input: a file without newlines is refused after a bounded line, not read forever.
  refused(isect("eval sphere --input /dev/zero"), {"/dev/zero:1", "line longer than"});
  refused(isect("eval sphere --input " + d.string()), {"is a directory"});
  refused(isect("eval sphere --input " + (d / "missing.csv").string()), {"missing.csv", "No such file or directory"});
  static const char nul_row[] = "a\0b,0,0,-5,0,0,1,0,inf,0,0,0,1\n";  // a NUL inside the id
  put(d / "nul.csv", head + std::string(nul_row, sizeof nul_row - 1));
  refused(isect("eval sphere --input " + (d / "nul.csv").string()), {"nul.csv:2:1", "control character"});
  // A byte-order mark and +infinity are what they look like.
  put(d / "bom.csv", "\xEF\xBB\xBF" + head + "s,0,0,-5,0,0,1,0,+infinity,0,0,0,1\n");
  const Run ok = isect("eval sphere --input " + (d / "bom.csv").string() + " --methods stable --precision f32");
  INFO(ok.err);
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Catch::Contains("s,stable,f32,1,"));
}

TEST_CASE("hostile: scene values in TOML, NFF and OBJ: one set of rules, file:line and key", "[hostile]") {
  const fs::path d = scratch("scenes");
  struct Case { std::string name, text, where, why; };
  const std::vector<Case> cases = {
      {"nan.toml", toml_scene("[[lights]]\ntype = \"point\"\nposition = [0, 0, 5]\ncolor = [nan, 1, 1]"),
       "nan.toml:4: 'lights[0].color'", "finite"},
      {"inf.toml", toml_scene("", "center = [0, inf, 0]\nradius = 1\n"), "inf.toml:7: 'objects[0].center'", "finite"},
      {"wrap.toml", toml_scene("[scene]\nmax_depth = 4294967297"), "wrap.toml:2: 'scene.max_depth'", "out of range"},
      {"levels.toml", "[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"heightfield\"\nmaterial = \"m\"\n"
                      "procedural = \"fractal\"\nlevels = 4294967301\n",
       "levels.toml:7: 'objects[0].levels'", "1..12"},
      {"res.toml", toml_scene("[scene]\nresolution = [100000, 100000]"), "res.toml:2: 'scene.resolution'", "out of range"},
      {"radius.toml", toml_scene("", "center = [0, 0, 0]\nradius = -1\n"), "radius.toml:8: 'objects[0].radius'", "positive"},
      {"cam.toml", toml_scene("[camera]\nfrom = [0, 0, 0]\nat = [0, 0, 0]"), "cam.toml:3: 'camera.at'", "coincide"},
      {"up.toml", toml_scene("[camera]\nfrom = [0, 0, 5]\nat = [0, 0, 0]\nup = [0, 0, 1]"), "up.toml:4: 'camera.up'", "parallel"},
      {"huge.toml", toml_scene("", "center = [1e30, 0, 0]\nradius = 1\n"), "huge.toml:7: 'objects[0].center'", "out of range"},
      {"aperture.toml", toml_scene("[camera]\ntype = \"thin_lens\"\naperture = nan"), "aperture.toml:3: 'camera.aperture'", "finite"},
      {"a0.nff", "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 0\nhither 1\nresolution 8 8\n", "a0.nff:5: 'angle'", "(0, 180)"},
      {"a180.nff", "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 180\nhither 1\nresolution 8 8\n", "a180.nff:5: 'angle'", "(0, 180)"},
      {"aneg.nff", "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle -30\nhither 1\nresolution 8 8\n", "aneg.nff:5: 'angle'", "(0, 180)"},
      {"junk.nff", "f 1 1 1 1 0 0 0 0\ns 0 0 0 1 junk\n", "junk.nff:2: 's'", "trailing text 'junk'"},
      {"colour.nff", "l 0 0 5 1 1\n", "colour.nff:1: 'l'", "all three components"},
      {"nanc.nff", "f nan 1 1 1 0 0 0 0\n", "nanc.nff:1: 'f'", "finite"},
      {"count.nff", "f 1 1 1 1 0 0 0 0\np 50000000\n0 0 0\n", "count.nff:2: 'p'", "only 1 lines follow"},
      {"count2.nff", "f 1 1 1 1 0 0 0 0\np 2000000000\n", "count2.nff:2: 'p'", "only 0 lines follow"},
      {"nffcam.nff", "v\nfrom nan 0 5\nat 0 0 0\nup 0 1 0\nangle 30\nhither 1\nresolution 8 8\n", "nffcam.nff:2: 'from'", "finite"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    put(d / c.name, c.text);
    const fs::path out = d / (c.name + ".exr");
    refused(isect("render " + (d / c.name).string() + " --quiet --out " + out.string()), {c.where, c.why});
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("hostile: OBJ files: the scene rules at the OBJ's own line, indices in 64 bits, no material libraries", "[hostile]") {
  const fs::path d = scratch("objs");
  // OBJ: the same rules, with the OBJ's own line, and indices checked in 64 bits.
  put(d / "short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  put(d / "big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1431655766\n");
  put(d / "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  put(d / "mtl.obj", "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const auto& [obj, why] : std::vector<std::pair<std::string, std::string>>{
           {"short.obj", "short.obj:1: 'v'"}, {"big.obj", "big.obj:4: 'f'"}, {"nan.obj", "nan.obj:2: 'v'"}}) {
    INFO(obj);
    put(d / (obj + ".toml"), toml_scene("", "").substr(0, toml_scene("", "").find("[[objects]]")) +
                                 "[[objects]]\ntype = \"mesh\"\nmaterial = \"m\"\nfile = \"" + obj + "\"\n");
    refused(isect("render " + (d / (obj + ".toml")).string() + " --quiet --out " + (d / "o.exr").string()), {why});
  }
  // Material libraries are never opened (mtllib /dev/zero would never end).
  put(d / "mtl.toml", toml_scene("", "").substr(0, toml_scene("", "").find("[[objects]]")) +
                          "[[objects]]\ntype = \"mesh\"\nmaterial = \"m\"\nfile = \"mtl.obj\"\n");
  const Run m = isect("render " + (d / "mtl.toml").string() + " --quiet --width 4 --height 4 --out " + (d / "m.exr").string());
  INFO(m.err);
  CHECK(m.code == 0);
  // A scene path that is not a regular file.
  refused(isect("render " + (d / "dir.toml").string() + " --quiet", ""), {"dir.toml"});
}

namespace {
// A PNG header describing a huge image (no pixel data): a small file that asks for gigabytes.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}
std::string be32(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 255), char((v >> 8) & 255), char(v & 255)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}
}  // namespace

TEST_CASE("hostile: a height image larger than the cap is refused from its header", "[hostile]") {
  const fs::path d = scratch("bigpng");
  const std::string ihdr = be32(20000) + be32(20000) + std::string("\x08\x00\x00\x00\x00", 5);
  put(d / "h.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string(16, '\0')) +
                       chunk("IEND", ""));
  put(d / "s.toml", "[materials.m]\ntype = \"diffuse\"\n[[objects]]\ntype = \"heightfield\"\nmaterial = \"m\"\n"
                    "image = \"h.png\"\n");
  refused(isect("render " + (d / "s.toml").string() + " --quiet --out " + (d / "o.exr").string()),
          {"s.toml:6: 'image'", "20000x20000", "limit"});
}

TEST_CASE("hostile: render checks its output paths before rendering and never writes half a file", "[hostile]") {
  const fs::path d = scratch("outputs");
  fs::create_directories(d);
  const auto t0 = std::chrono::steady_clock::now();
  // A render that would take minutes (65536 shadow rays per shading point) is refused at once.
  refused(isect("render builtin:softshadow --light-samples 65536 --quiet --out /nonexistent-dir/x.exr"),
          {"/nonexistent-dir", "does not exist"});
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(15));
  fs::create_directories(d / "o.json");  // the statistics path is a directory
  refused(isect("render builtin:softshadow --quiet --out " + (d / "o.exr").string()), {"o.json", "is a directory"});
  CHECK(!fs::exists(d / "o.exr"));
  refused(isect("render builtin:softshadow --quiet --out " + (d / "p.exr").string() + " --png " + d.string()), {"is a directory"});
  CHECK(!fs::exists(d / "p.exr"));
}

TEST_CASE("hostile: SIGTERM and SIGINT stop a render within a second whatever the sample counts, keep the partial image, exit 1", "[hostile]") {
  const fs::path d = scratch("sigterm");
  fs::create_directories(d);
  for (int sig : {SIGTERM, SIGINT}) {
    INFO("signal " << sig);
    const fs::path out = d / ("r" + std::to_string(sig) + ".exr");
    // 65536 shadow rays per shading point: one tile takes minutes, so only a check inside the
    // tile (the tracer's, per light sample) stops it in time.
    const pid_t pid = spawn(std::string(ISECT_BIN_DIR) + "/isect",
                            {"render", "builtin:softshadow", "--width", "64", "--height", "64", "--light-samples",
                             "65536", "--quiet", "--out", out.string()},
                            true);
    const Stopped st = stop_after(pid, sig, std::chrono::milliseconds(1500));  // into the tiles
    const int status = st.status;
    // A second for the stop, one more for writing the partial image and the JSON on a loaded machine.
    CHECK(st.after < std::chrono::seconds(2));
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(fs::exists(out));
    CHECK(fs::exists(fs::path(out).replace_extension(".json")));
  }
}

#ifdef ISECT_HAVE_BENCH
TEST_CASE("hostile: SIGINT stops a benchmark within a second, keeps the rows timed, exits 1", "[hostile]") {
  const fs::path d = scratch("bench");
  fs::create_directories(d);
  const pid_t pid = spawn(std::string(ISECT_BIN_DIR) + "/isect",
                          {"bench", "triangle", "--no-peers", "-q", "-o", (d / "b.csv").string()});
  const Stopped st = stop_after(pid, SIGINT, std::chrono::milliseconds(1500));  // into the measurements
  const int status = st.status;
  CHECK(st.after < std::chrono::seconds(1));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(slurp(d / "b.csv"), Catch::Contains("interrupted"));
}
// The other benchmarks: the oracle's (families), the tracer's against Embree (rows) and the height
// field's (levels) stop at their next check, write what they finished to --output, exit 1.
TEST_CASE("hostile: SIGINT stops bench oracle, render and heightfield within a second, keeps what was done, exits 1", "[hostile]") {
  const fs::path d = scratch("bench-others");
  fs::create_directories(d);
  const std::string bin = std::string(ISECT_BIN_DIR) + "/isect";
  struct Cmd { std::vector<std::string> args; std::string header; };
  const std::vector<Cmd> cmds = {
      // Ten times the default repetitions: the default run can end (~1.2 s) before the signal.
      {{"bench", "oracle", "--reps", "50", "--format", "csv"}, "primitive,family,engine,cases"},
      {{"bench", "render", "--rows", "balls-eye", "--width", "64", "--height", "64", "--reps", "200", "--format", "csv"},
       "row,"},
      // Small levels only: the BVH builds between repetitions do not poll the flag.
      {{"bench", "heightfield", "--levels", "5,5,5,5,5,5,5,5,5,5,5,5", "--width", "64", "--height", "64", "--reps", "100",
        "--format", "csv"},
       "n,triangles"}};
  for (const Cmd& c : cmds) {
    INFO(c.args[1]);
    const fs::path out = d / (c.args[1] + ".csv");
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"-o", out.string()});
    const Stopped st = stop_after(spawn(bin, args), SIGINT, std::chrono::milliseconds(1500));  // into the measurements
    const int status = st.status;
    CHECK(st.after < std::chrono::seconds(2));
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(slurp(out).rfind(c.header, 0) == 0);
  }
}
#endif

TEST_CASE("hostile: a campaign's --out is owned by one run: lock, non-empty refusal, replace, resume", "[hostile]") {
  const fs::path d = scratch("owned");
  const std::string bin = std::string(ISECT_BIN_DIR) + "/isect";
  // A second campaign into a directory another one is writing fails at once.
  const pid_t pid = spawn(bin, {"fuzz", "box", "--out", (d / "a").string(), "--time", "30", "-q"});
  wait_for_handler(pid, SIGINT);
  for (int i = 0; i < 3000 && !fs::exists(d / "a" / "campaign.lock"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = std::chrono::steady_clock::now();
  refused(isect("fuzz box --out " + (d / "a").string() + " --cases 1000 -q"), {"another isect run"});
  // At once: not after the first run's 30 s (the bound is the program's start on a busy machine).
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(15));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  // Re-using the directory: refused, unless --replace (which removes the old files) or --resume.
  refused(isect("fuzz box --out " + (d / "a").string() + " --cases 1000 -q"), {"not empty", "--replace"});
  REQUIRE(isect("fuzz box --out " + (d / "a").string() + " --cases 1000 -q --replace").code == 0);
  put(d / "a" / "mine.txt", "not a campaign's");
  refused(isect("fuzz box --out " + (d / "a").string() + " --cases 1000 -q --replace"), {"mine.txt"});
  CHECK(fs::exists(d / "a" / "mine.txt"));
  put(d / "c" / "findings" / "stray.csv", "x");
  refused(isect("fuzz box --out " + (d / "c").string() + " --cases 1000 -q"), {"findings/stray.csv"});
}

TEST_CASE("hostile: an interrupted campaign resumed gives the uninterrupted campaign's files", "[hostile]") {
  const fs::path d = scratch("resume");
  const std::string bin = std::string(ISECT_BIN_DIR) + "/isect";
  const std::string args = " --cases 3000000 --seed 7 --findings 50 -q";
  // One worker (about half the rate of two, the same files), so 3M cases outlast the signal.
  const int status = stop_after(spawn(bin, {"fuzz", "box", "--out", (d / "r").string(), "--cases", "3000000", "--seed", "7",
                                            "--findings", "50", "--threads", "1", "-q"}),
                                 SIGINT, std::chrono::milliseconds(500))
                         .status;
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 1);  // if this fails the machine ran 3M cases on one thread in 0.5 s: raise --cases
  CHECK_THAT(slurp(d / "r" / "campaign.json"), Catch::Contains("\"interrupted\": true"));
  refused(isect("fuzz box --out " + (d / "r").string() + " --resume --seed 8"), {"--seed"});
  const Run res = isect("fuzz box --out " + (d / "r").string() + " --resume -q");
  INFO(res.err);
  REQUIRE(res.code == 0);
  REQUIRE(isect("fuzz box --out " + (d / "w").string() + args).code == 0);
  CHECK(slurp(d / "r" / "summary.csv") == slurp(d / "w" / "summary.csv"));
  for (const auto& e : fs::directory_iterator(d / "w" / "findings"))
    CHECK(slurp(e.path()) == slurp(d / "r" / "findings" / e.path().filename()));
  refused(isect("fuzz box --out " + (d / "r").string() + " --resume -q"), {"complete"});
}

TEST_CASE("hostile: a write error (full disk, file-size limit) is reported and leaves a marked partial state", "[hostile]") {
  const fs::path d = scratch("full");
  // ulimit -f: writes beyond 64 KB fail (EFBIG), as a full disk fails them (ENOSPC).
  const Run all = isect("fuzz triangle --out " + (d / "all").string() + " --cases 200000 --all-findings -q", "ulimit -f 64; ");
  INFO(all.err);
  CHECK(all.code == 1);
  CHECK_THAT(all.err, Catch::Contains("File too large"));
  CHECK(fs::exists(d / "all" / "INCOMPLETE"));
  CHECK(!fs::exists(d / "all" / "campaign.json"));
  const Run rep = isect("fuzz triangle --out " + (d / "rep").string() + " --cases 20000 -q", "ulimit -f 16; ");
  CHECK(rep.code == 1);
  CHECK_THAT(rep.err, Catch::Contains("File too large"));
  CHECK(fs::exists(d / "rep" / "INCOMPLETE"));
  // A marked directory is refused by merge, table and resume.
  refused(isect("fuzz merge --out " + (d / "m").string() + " " + (d / "rep").string()), {"INCOMPLETE"});
  refused(isect("fuzz triangle --out " + (d / "rep").string() + " --resume"), {"INCOMPLETE"});
}

TEST_CASE("hostile: fuzz merge checks every input file and refuses incomplete shard sets", "[hostile]") {
  const fs::path d = scratch("merge");
  for (int k : {1, 2}) {
    const Run r = isect("fuzz box --out " + (d / ("s" + std::to_string(k))).string() + " --cases 20000 --seed 3 -q --shard " +
                        std::to_string(k) + "/2");
    REQUIRE(r.code == 0);
  }
  const std::string s1 = (d / "s1").string(), s2 = (d / "s2").string();
  // Merging 1 of 2 shards: refused; with --allow-partial the outputs say INCOMPLETE.
  refused(isect("fuzz merge --out " + (d / "m1").string() + " " + s1), {"shards 2 of 2 missing"});
  CHECK(!fs::exists(d / "m1" / "summary.csv"));
  REQUIRE(isect("fuzz merge --allow-partial --out " + (d / "m2").string() + " " + s1).code == 0);
  CHECK_THAT(slurp(d / "m2" / "summary.md"), Catch::Contains("INCOMPLETE"));
  CHECK_THAT(slurp(d / "m2" / "campaign.json"), Catch::Contains("\"complete\": false"));
  REQUIRE(isect("fuzz merge --out " + (d / "m3").string() + " " + s1 + " " + s2).code == 0);
  CHECK_THAT(slurp(d / "m3" / "campaign.json"), Catch::Contains("\"complete\": true"));
  // Corrupted inputs, each refused with the file and line, and nothing written.
  const std::string f = "findings/slab-f32.csv";
  auto corrupt = [&](const std::string& name, auto edit, const std::vector<std::string>& want) {
    INFO(name);
    const fs::path c = d / name;
    fs::copy(d / "s2", c, fs::copy_options::recursive);
    edit(c);
    refused(isect("fuzz merge --out " + (d / ("out-" + name)).string() + " " + s1 + " " + c.string()), want);
    CHECK(!fs::exists(d / ("out-" + name) / "summary.csv"));
  };
  corrupt("stray", [&](const fs::path& c) { put(c / "findings" / "x-f32.csv", "junk"); }, {"x-f32.csv"});
  corrupt("torn", [&](const fs::path& c) {
    std::string t = slurp(c / f);
    const std::size_t nl = t.find('\n', t.find('\n') + 1);  // cut the first row in half
    t.erase(nl / 2 + t.find('\n') / 2, nl - (nl / 2 + t.find('\n') / 2));
    put(c / f, t);
  }, {"slab-f32.csv:2"});
  corrupt("seed", [&](const fs::path& c) {  // a row of another run: its numbers are not this seed's case
    std::string t = slurp(c / f);
    const std::size_t a = t.find(',', t.find('\n')) + 1;  // the first row's ox
    t.replace(a, t.find(',', a) - a, "0x1.5p+77");
    put(c / f, t);
  }, {"slab-f32.csv:2", "not case"});
  corrupt("count", [&](const fs::path& c) {  // a row dropped: the counts disagree
    std::string t = slurp(c / f);
    const std::size_t a = t.find('\n');
    t.erase(a + 1, t.find('\n', a + 1) - a);
    put(c / f, t);
  }, {"slab-f32.csv", "disagree"});
  corrupt("json", [&](const fs::path& c) { put(c / "campaign.json", "{\"primitive\": \"box\"}"); }, {"campaign.json"});
}
