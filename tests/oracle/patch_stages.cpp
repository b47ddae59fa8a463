// The patch oracle's stages for height-field cells (oracle/src/patch.cpp) against the GMP exact
// path: the bracketing stage (cell_bracket; docs/oracle-filter.md, "The bracketing stage (patch
// cells)"), the cell's interval filter (cell_filter; docs/oracle-exact.md, "The filters") and the
// small-grid stage (cell_grid_stage; docs/oracle-filter.md, "The small-grid stage (patch
// cells)"). Whenever one answers, the answer is the exact one, on the benchmark's and the
// campaigns' families, small-integer cells (either orientation) with irrational roots, tangents,
// planar cells, scaled copies and range ends on the exact t; the grid stage's domain (11 bits;
// one input off the grid is left to the exact stage); and what each is for: the bracketing stage
// and the filter decide nearly every campaign case, the grid stage the rays exactly through cell
// edges and corners; roots on a float32 midpoint are not rounded from rounding noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../../oracle/src/stages.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/oracle_families.hpp"
#include "triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;
namespace od = isect::oracle::detail;
using isect::Patch;

namespace {

struct PCase {
  Ray<float> ray;
  Patch<float> p;
};

std::string describe(const PCase& c) {
  auto v = [](const vec3<float>& q) { return "(" + hexf(q.x) + "," + hexf(q.y) + "," + hexf(q.z) + ")"; };
  return tbtest::describe(c.ray) + " p00=" + v(c.p.p00) + " p10=" + v(c.p.p10) + " p01=" + v(c.p.p01) +
         " p11=" + v(c.p.p11);
}

template <class F> vec3<float> map(const vec3<float>& v, F f) { return {f(v.x), f(v.y), f(v.z)}; }

// Positions scaled by 2^kp, the direction by 2^kd (t scales by 2^(kp - kd), tmin and tmax with it).
PCase scaled(PCase c, int kp, int kd) {
  auto fp = [kp](float x) { return std::ldexp(x, kp); };
  auto fd = [kd](float x) { return std::ldexp(x, kd); };
  c.p = {map(c.p.p00, fp), map(c.p.p10, fp), map(c.p.p01, fp), map(c.p.p11, fp)};
  c.ray.o = map(c.ray.o, fp);
  c.ray.d = map(c.ray.d, fd);
  c.ray.tmin = std::ldexp(c.ray.tmin, kp - kd);
  if (!std::isinf(c.ray.tmax)) c.ray.tmax = std::ldexp(c.ray.tmax, kp - kd);
  return c;
}

// A cell on the integer grid [-r, r] with an integer ray: mostly irrational roots (D not a square),
// some rational ones, planar and flat cells, axis-parallel and vertical directions.
PCase small_integer_case(std::mt19937_64& g, int r) {
  auto i = [&](int lo, int hi) { return float(lo + int(g() % std::uint64_t(hi - lo + 1))); };
  PCase c;
  const float x0 = i(-r, r - 1), y0 = i(-r, r - 1);
  const float x1 = std::min(float(r), x0 + i(1, r)), y1 = std::min(float(r), y0 + i(1, r));
  float h[4] = {i(-r, r), i(-r, r), i(-r, r), i(-r, r)};
  switch (g() % 4) {
    case 0: h[1] = h[2] = h[3] = h[0]; break;                             // flat
    case 1: h[3] = std::max(-float(r), std::min(float(r), h[1] + h[2] - h[0])); break;  // (often) planar
    default: break;
  }
  const bool flip = g() % 2;  // either orientation of the cell
  c.p = {{flip ? x1 : x0, y0, h[0]}, {flip ? x0 : x1, y0, h[1]}, {flip ? x1 : x0, y1, h[2]}, {flip ? x0 : x1, y1, h[3]}};
  c.ray.o = {i(-r, r), i(-r, r), i(-r, r)};
  do {
    c.ray.d = {i(-r, r), i(-r, r), i(-r, r)};
    if (g() % 4 == 0) c.ray.d[int(g() % 3)] = 0;
  } while (c.ray.d.x == 0 && c.ray.d.y == 0 && c.ray.d.z == 0);
  c.ray.tmin = g() % 3 == 0 ? -kFltMax : 0.0f;
  c.ray.tmax = g() % 3 == 0 ? float(i(1, 4)) : kInf;
  return c;
}

// Tangent rays of the saddle z = x y (on [0, 8]^2): its tangent plane at (x*, y*) is
// z = y* x + x* y - x* y*, and a ray in that plane through the point meets the surface where
// (x - x*)(y - y*) = 0, i.e. at the point only, a double root, when dx and dy are both non-zero.
PCase saddle_tangent(std::mt19937_64& g) {
  auto i = [&](int lo, int hi) { return float(lo + int(g() % std::uint64_t(hi - lo + 1))); };
  PCase c;
  c.p = {{0, 0, 0}, {8, 0, 0}, {0, 8, 0}, {8, 8, 64}};  // z = x y on [0, 8]^2
  const float xs = i(0, 8), ys = i(0, 8);
  const float dx = i(1, 4) * (g() % 2 ? 1 : -1), dy = i(1, 4) * (g() % 2 ? 1 : -1);
  const float dz = ys * dx + xs * dy;  // in the tangent plane
  const float s = i(1, 3);
  c.ray.o = {xs - s * dx, ys - s * dy, xs * ys - s * dz};
  c.ray.d = {dx, dy, dz};
  c.ray.tmin = 0;
  c.ray.tmax = kInf;
  return c;
}

const unsigned kNeeds[] = {oracle::kClassOnly, oracle::kT32};

using Stage = bool (*)(const Ray<float>&, const Patch<float>&, unsigned, Answer&);

// The stage on every case and both needs it takes; returns how many kT32 calls it answered.
std::size_t check_against_exact(const std::string& name, const std::vector<PCase>& cases, std::size_t* eligible = nullptr,
                                Stage stage = od::patch_grid_stage) {
  std::size_t answered = 0;
  for (const PCase& c : cases) {
    const Answer e = oracle::patch_exact(c.ray, c.p);
    if (e.cls == Class::invalid || c.ray.tmin > c.ray.tmax) continue;
    if (eligible) ++*eligible;
    for (unsigned need : kNeeds) {
      Answer a;
      if (!stage(c.ray, c.p, need, a)) continue;
      const Answer want = trimmed(e, need, false);
      if (!same(a, want)) {
        INFO(name << ", need " << need << ": " << describe(c));
        INFO("exact: " << tbtest::describe(want));
        INFO("stage: " << tbtest::describe(a));
        REQUIRE(same(a, want));
      }
      if (need == oracle::kT32) ++answered;
    }
    for (unsigned need : {unsigned(oracle::kUV32), unsigned(oracle::kF64), unsigned(oracle::kAll)}) {
      Answer a;
      CHECK_FALSE(stage(c.ray, c.p, need, a));  // u, v and doubles: the exact stage's
    }
  }
  return answered;
}

// tmin or tmax on the exact t of a hit, or one float beside it.
void add_range_ends(std::vector<PCase>& cs, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const std::size_t n = cs.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Answer e = oracle::patch_exact(cs[i].ray, cs[i].p);
    if (!e.hit()) continue;
    PCase r = cs[i];
    const int w = int(g() % 3) - 1;
    const float t = w < 0 ? std::nextafter(e.t32, -kInf) : w > 0 ? std::nextafter(e.t32, kInf) : e.t32;
    if (g() % 2) r.ray.tmin = t;
    else r.ray.tmax = t;
    if (r.ray.tmin > r.ray.tmax) std::swap(r.ray.tmin, r.ray.tmax);
    cs.push_back(r);
  }
}

// n cases of campaign family f (fuzz::generate), as `isect fuzz patch --seed seed` makes them.
std::vector<PCase> campaign_cases(int f, std::uint64_t seed, std::size_t n) {
  std::vector<PCase> cs;
  for (std::uint64_t i = 0; i < n; ++i) {
    isect::fuzz::PatchCase c;
    isect::fuzz::generate(f, seed, i, c);
    cs.push_back({c.ray, c.patch});
  }
  return cs;
}

std::vector<PCase> bench_cases(const std::string& family, std::size_t n, std::uint64_t seed) {
  std::vector<PCase> out;
  for (const auto& c : oracle::make_patch_cases(family, n, seed)) out.push_back({c.ray, c.patch});
  return out;
}

}  // namespace

TEST_CASE("patch grid stage: its answer is the exact path's on on-grid and near-grid cells", "[oracle][patch]") {
  std::mt19937_64 g(0x9a7c11);
  for (const std::string fam : {"edges", "vertices", "grazing", "random"}) {
    auto cs = bench_cases(fam, 700, 11);
    add_range_ends(cs, 5);
    const std::size_t n = cs.size();
    for (std::size_t i = 0; i < n; i += 4) {  // scaled, positions and direction apart
      const int kp = int(g() % 240) - 140, kd = int(g() % 60) - 30;
      cs.push_back(scaled(cs[i], kp, kd));
    }
    check_against_exact("bench " + fam, cs);
  }
  const auto& names = isect::fuzz::family_names(isect::Primitive::patch);
  for (int f = 0; f < int(names.size()); ++f) {
    check_against_exact("campaign " + names[std::size_t(f)], campaign_cases(f, 3, 1500));
  }
  // Small integers: irrational roots (passed on) beside rational ones (answered).
  for (int r : {2, 5, 40, 1000}) {
    std::vector<PCase> cs;
    for (int i = 0; i < 3000; ++i) cs.push_back(small_integer_case(g, r));
    add_range_ends(cs, 7);
    std::size_t eligible = 0;
    const std::size_t answered = check_against_exact("small integers " + std::to_string(r), cs, &eligible);
    INFO("range " << r << ": answered " << answered << " of " << eligible);
    CHECK(answered > 0);
    CHECK(answered < eligible);  // the irrational roots are left to the exact stage
  }
  // Tangents on the grid (all answered) and scaled copies (positions and direction apart: most
  // beyond 11 bits, passed on).
  std::vector<PCase> tangents, apart;
  for (int i = 0; i < 400; ++i) tangents.push_back(saddle_tangent(g));
  for (const PCase& c : tangents) apart.push_back(scaled(c, int(g() % 100) - 50, int(g() % 20) - 10));
  CHECK(check_against_exact("saddle tangents", tangents) == tangents.size());
  check_against_exact("saddle tangents, scaled", apart);
  std::size_t boundary = 0;
  for (const PCase& c : tangents) boundary += oracle::patch_exact(c.ray, c.p).cls == Class::boundary;
  CHECK(boundary > tangents.size() / 2);
}

TEST_CASE("patch grid stage: it decides the rays exactly through cell edges and corners", "[oracle][patch]") {
  // The benchmark's edges and vertices: half the rays exactly through the feature (on a grid of at
  // most 9 bits), half moved off by one ulp (not on a small grid: the filter's or the exact stage's;
  // a few of those still meet the edge: a ray moved within the edge's plane).
  for (const std::string fam : {"edges", "vertices"}) {
    std::size_t on_edge = 0, answered = 0;
    for (const PCase& c : bench_cases(fam, 3000, 2)) {
      const Answer e = oracle::patch_exact(c.ray, c.p);
      if (e.cls != Class::boundary) continue;
      ++on_edge;
      Answer a;
      answered += od::patch_grid_stage(c.ray, c.p, oracle::kT32, a);
    }
    INFO(fam << ": " << answered << " of " << on_edge << " boundary hits");
    CHECK(on_edge > 1000);
    CHECK(answered * 100 >= on_edge * 95);
  }
  // The rays in a flat cell's plane (the grazing family's degenerate half).
  std::size_t in_plane = 0, answered = 0;
  for (const PCase& c : bench_cases("grazing", 3000, 2)) {
    if (oracle::patch_exact(c.ray, c.p).cls != Class::degenerate) continue;
    ++in_plane;
    Answer a;
    answered += od::patch_grid_stage(c.ray, c.p, oracle::kClassOnly, a) && a.cls == Class::degenerate;
  }
  CHECK(in_plane > 500);
  CHECK(answered == in_plane);
  // Through the filtered function: the exact stage is rare on these families.
  for (const std::string fam : {"edges", "vertices", "grazing"}) {
    const auto cs = bench_cases(fam, 4000, 3);
    oracle::reset_stats();
    for (const PCase& c : cs) {
      const Answer a = oracle::patch(c.ray, c.p, oracle::kT32);
      const Answer want = trimmed(oracle::patch_exact(c.ray, c.p), oracle::kT32, false);
      if (!same(a, want)) {
        INFO(fam << ": " << describe(c));
        REQUIRE(same(a, want));
      }
    }
    const oracle::Stats s = oracle::stats();
    INFO(fam << ": exact stage " << s.exact_stage << ", GMP " << s.fallbacks << " of " << s.calls);
    CHECK(s.exact_stage + s.fallbacks <= s.calls / 20);
  }
}

TEST_CASE("patch grid stage: its domain is 11 bits, and one input off the grid is passed on", "[oracle][patch]") {
  // A ray exactly through the corner (x1, y1) of a curved cell at t = 1, every input a multiple of
  // 2^-4 and the largest below 2^7: an 11-bit spread.
  // The cell [1, 2] x [0.5, 0.75]; the hit at its corner p11.
  PCase c;
  c.p = {{1.0f, 0.5f, 0.125f}, {2.0f, 0.5f, 2.0f}, {1.0f, 0.75f, 1.5f}, {2.0f, 0.75f, 1.9375f}};
  c.ray.o = {-0x1.fp6f, 0.5f, 3.0f};  // -124, a multiple of 2^-4 below 2^7 in magnitude
  c.ray.d = {c.p.p11.x - c.ray.o.x, c.p.p11.y - c.ray.o.y, c.p.p11.z - c.ray.o.z};  // exact
  c.ray.tmin = 0;
  c.ray.tmax = kInf;
  const Answer e = oracle::patch_exact(c.ray, c.p);
  REQUIRE(e.cls == Class::boundary);
  REQUIRE(e.t32 == 1.0f);
  Answer a;
  REQUIRE(od::patch_grid_stage(c.ray, c.p, oracle::kT32, a));  // 2^7 / 2^-4: 11 bits, taken
  CHECK(same(a, trimmed(e, oracle::kT32, false)));
  // One bit finer (an input on 2^-5: a 12-bit spread) or one ulp off, for each of the ray's
  // inputs and the heights: passed on.
  auto input = [](PCase& m, int i) -> float& {
    vec3<float>* v[] = {&m.ray.o, &m.ray.d, &m.p.p00, &m.p.p10, &m.p.p01, &m.p.p11};
    return i < 6 ? (*v[i / 3])[i % 3] : (*v[2 + (i - 6)]).z;
  };
  for (int i = 0; i < 10; ++i) {
    PCase m = c;
    float& y = input(m, i);
    const float was = y;
    y = was + 0x1p-5f;
    Answer b;
    CHECK_FALSE(od::patch_grid_stage(m.ray, m.p, oracle::kT32, b));
    y = std::nextafter(was, kInf);  // one ulp off the grid
    CHECK_FALSE(od::patch_grid_stage(m.ray, m.p, oracle::kT32, b));
  }
  // The cell's x and y (each shared by two corners) off the grid.
  for (int axis = 0; axis < 2; ++axis) {
    PCase m = c;
    const float x = std::nextafter(m.p.p00[axis], kInf);
    m.p.p00[axis] = x;
    (axis == 0 ? m.p.p01 : m.p.p10)[axis] = x;
    Answer b;
    CHECK_FALSE(od::patch_grid_stage(m.ray, m.p, oracle::kT32, b));
  }
  // The same case scaled so that the largest input reaches 2^7 exactly: 12 bits, passed on.
  PCase big = c;
  big.ray.o.x = -0x1p7f;
  big.ray.d.x = big.p.p11.x - big.ray.o.x;
  Answer b;
  CHECK_FALSE(od::patch_grid_stage(big.ray, big.p, oracle::kT32, b));
  // Rays through a corner of integer cells, the largest input in [2^10, 2^11): the unit is 1, so
  // the roots (t = 1 and the other, rational too) are integers over integers with odd parts, and
  // each must be found (the square root on the unit grid, not a coarser one).
  std::mt19937_64 g(0x51de);
  auto i = [&](int lo, int hi) { return float(lo + int(g() % std::uint64_t(hi - lo + 1))); };
  std::size_t through = 0, taken = 0;
  for (int n = 0; n < 600; ++n) {
    PCase q;
    const float qx0 = i(-1000, 900), qy0 = i(-1000, 900), qx1 = qx0 + i(1, 99), qy1 = qy0 + i(1, 99);
    q.p = {{qx0, qy0, i(-999, 999)}, {qx1, qy0, i(-999, 999)}, {qx0, qy1, i(-999, 999)}, {qx1, qy1, i(-999, 999)}};
    const vec3<float>* corner[4] = {&q.p.p00, &q.p.p10, &q.p.p01, &q.p.p11};
    const vec3<float> at = *corner[g() % 4];
    q.ray.o = {i(-1000, 1000), i(-1000, 1000), i(-1000, 1000)};
    q.ray.d = {at.x - q.ray.o.x, at.y - q.ray.o.y, at.z - q.ray.o.z};
    q.ray.tmin = 0;
    q.ray.tmax = kInf;
    if (q.ray.d.x == 0 && q.ray.d.y == 0 && q.ray.d.z == 0) continue;
    const float m = std::max({std::fabs(q.ray.d.x), std::fabs(q.ray.d.y), std::fabs(q.ray.d.z)});
    if (m < 1024) continue;  // a coarser unit
    ++through;
    const Answer want = trimmed(oracle::patch_exact(q.ray, q.p), oracle::kT32, false);
    Answer got;
    if (!od::patch_grid_stage(q.ray, q.p, oracle::kT32, got)) continue;
    ++taken;
    INFO(describe(q));
    REQUIRE(same(got, want));
  }
  CHECK(through > 200);
  CHECK(taken == through);
  // Not a cell: passed on whatever the grid.
  PCase skew = c;
  skew.p.p11.x = 2.5f;
  CHECK_FALSE(od::patch_grid_stage(skew.ray, skew.p, oracle::kT32, b));
}

namespace {

// A cell stage against the exact path on the campaign families (seed 5; then with range ends and
// scaled copies), the benchmark's families (with range ends) and small-integer cells of either
// orientation. What it must answer: more than 99% of each campaign family but edge (60%: a third
// are vertical rays on edges), far (far_percent) and bits, and more than 1 / small_divisor of the
// small integers.
void check_cell_stage(const std::string& what, Stage stage, std::mt19937_64& g, int far_percent, int small_divisor) {
  const auto& names = isect::fuzz::family_names(isect::Primitive::patch);
  for (int f = 0; f < int(names.size()); ++f) {
    const std::string& name = names[std::size_t(f)];
    std::vector<PCase> cs = campaign_cases(f, 5, 2000);
    const std::size_t n = cs.size();
    std::size_t eligible = 0;
    const std::size_t answered = check_against_exact("campaign " + name, cs, &eligible, stage);
    INFO(name << ": " << what << " answered " << answered << " of " << eligible);
    if (name == "edge") CHECK(answered * 10 > eligible * 6);
    else if (name == "far") CHECK(answered * 100 > eligible * std::size_t(far_percent));
    else if (name != "bits") CHECK(answered * 100 > eligible * 99);
    add_range_ends(cs, 9);
    for (std::size_t i = 0; i < n; i += 3) cs.push_back(scaled(cs[i], int(g() % 200) - 100, int(g() % 40) - 20));
    check_against_exact("campaign " + name + " with variants", cs, nullptr, stage);
  }
  for (const std::string fam : {"edges", "vertices", "grazing", "random"}) {
    auto cs = bench_cases(fam, 1500, 13);
    add_range_ends(cs, 3);
    check_against_exact("bench " + fam, cs, nullptr, stage);
  }
  for (int r : {2, 40, 1000}) {  // either orientation, planar and flat cells, axis-parallel rays
    std::vector<PCase> cs;
    for (int i = 0; i < 3000; ++i) cs.push_back(small_integer_case(g, r));
    add_range_ends(cs, 11);
    std::size_t eligible = 0;
    const std::size_t answered = check_against_exact("small integers " + std::to_string(r), cs, &eligible, stage);
    INFO("range " << r << ": " << what << " answered " << answered << " of " << eligible);
    CHECK(answered * std::size_t(small_divisor) > eligible);
  }
}

}  // namespace

TEST_CASE("patch cell filter: its answer is the exact path's, and it decides nearly every campaign case",
          "[oracle][patch]") {
  std::mt19937_64 g(0xce11);
  check_cell_stage("the cell filter", od::patch_cell_filter_stage, g, 99, 2);
}

TEST_CASE("patch bracketing stage: its answer is the exact path's, and it decides nearly every campaign case",
          "[oracle][patch]") {
  std::mt19937_64 g(0xb7ac);
  check_cell_stage("the bracketing stage", od::patch_bracket_stage, g, 93, 3);
  std::vector<PCase> tangents;
  for (int i = 0; i < 400; ++i) tangents.push_back(saddle_tangent(g));
  check_against_exact("saddle tangents", tangents, nullptr, od::patch_bracket_stage);
}

// A root exactly on the midpoint m of two floats (a tie, which the exact path rounds to the even
// one), with f(m) = 0 exactly but computed with rounding errors: a flat cell at height h00 under
// o = (., ., oz) with oz - h00 = 3 m exactly and d = (dx, dy, -3), so t = m, and sx sy, B = -3 sx sy
// and C = sx sy (oz - h00) each rounded. Without the bound on f's sign the stage takes the rounding
// noise at m for a sign and answers the float on the wrong side of the tie for about a quarter of
// them.
TEST_CASE("patch bracketing stage: roots on a float32 midpoint are not taken from rounding noise",
          "[oracle][patch]") {
  std::mt19937_64 g(0x71e5);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<PCase> cs;
  std::size_t ties = 0;
  for (int i = 0; i < 4000; ++i) {
    const float fl = float(0.5 + 3.5 * U(g));
    const double m = (double(fl) + double(std::nextafter(fl, kInf))) / 2;  // 25 significant bits
    const double w = 3 * m;                                                 // exact
    PCase c;
    const float oz = float(w), h00 = float(double(oz) - w);  // oz - h00 = w exactly (a few bits)
    REQUIRE(double(oz) - double(h00) == w);
    const float dx = float(0.3 * (U(g) - 0.5)), dy = float(0.3 * (U(g) - 0.5));
    const float ox = float(4 * (U(g) - 0.5)), oy = float(4 * (U(g) - 0.5));
    // The cell around the hit's (x, y), with full significands so that sx sy rounds.
    const double hx = ox + m * dx, hy = oy + m * dy;
    const float x0 = float(hx - 0.2 - 0.5 * U(g)), x1 = float(hx + 0.2 + 0.5 * U(g));
    const float y0 = float(hy - 0.2 - 0.5 * U(g)), y1 = float(hy + 0.2 + 0.5 * U(g));
    c.p = {{x0, y0, h00}, {x1, y0, h00}, {x0, y1, h00}, {x1, y1, h00}};
    c.ray.o = {ox, oy, oz};
    c.ray.d = {dx, dy, -3.0f};
    c.ray.tmin = 0;
    c.ray.tmax = kInf;
    const Answer e = oracle::patch_exact(c.ray, c.p);
    REQUIRE(e.cls == Class::interior);
    ties += double(e.t32) != m && std::fabs(double(e.t32) - m) < 1e-6;  // the even neighbour of m
    cs.push_back(c);
  }
  CHECK(ties == cs.size());
  check_against_exact("ties", cs, nullptr, od::patch_bracket_stage);
}

TEST_CASE("patch hull test: its misses are the exact path's, and it takes most misses of far corners",
          "[oracle][patch]") {
  auto check = [](const std::string& name, const std::vector<PCase>& cs) {
    std::size_t misses = 0;
    for (const PCase& c : cs) {
      const Answer e = oracle::patch_exact(c.ray, c.p);
      if (e.cls == Class::invalid || c.ray.tmin > c.ray.tmax) continue;
      Answer a;
      if (!od::patch_hull_stage(c.ray, c.p, a)) continue;
      ++misses;
      INFO(name << ": " << describe(c) << " exact: " << tbtest::describe(e));
      REQUIRE(a.cls == Class::miss);
      REQUIRE(e.cls == Class::miss);
    }
    return misses;
  };
  const auto& names = isect::fuzz::family_names(isect::Primitive::patch);
  for (int f = 0; f < int(names.size()); ++f) {
    auto cs = campaign_cases(f, 5, 1500);
    add_range_ends(cs, 4);
    check("campaign " + names[std::size_t(f)], cs);
  }
  for (const std::string fam : {"edges", "vertices", "grazing", "random"}) check("bench " + fam, bench_cases(fam, 1500, 13));
  // Rays exactly through a corner p_i (d = p_i - o exactly, by Sterbenz) of a general patch: every
  // det(d, q_i, q_j) is exactly 0 but computed with rounding errors, so without its bound the
  // test would read noise of one sign as a separating plane about a quarter of the time.
  std::mt19937_64 g(0x4011);
  std::uniform_real_distribution<double> U(1, 2), S(0.6, 1.6);
  std::vector<PCase> through;
  for (int n = 0; n < 600; ++n) {
    PCase c;
    vec3<float>* corner[4] = {&c.p.p00, &c.p.p10, &c.p.p01, &c.p.p11};
    for (vec3<float>* q : corner) *q = {float(U(g)), float(U(g)), float(U(g))};
    const vec3<float> at = *corner[g() % 4];
    c.ray.o = {float(at.x * S(g)), float(at.y * S(g)), float(at.z * S(g))};
    c.ray.d = {at.x - c.ray.o.x, at.y - c.ray.o.y, at.z - c.ray.o.z};  // exact
    c.ray.tmin = 0;
    c.ray.tmax = kInf;
    REQUIRE(c.ray.o.x + c.ray.d.x == at.x);
    if (c.ray.d.x == 0 && c.ray.d.y == 0 && c.ray.d.z == 0) continue;
    REQUIRE(oracle::patch_exact(c.ray, c.p).hit());
    through.push_back(c);
  }
  CHECK(check("rays through a corner", through) == 0);
}

// The bits family (raw bit patterns; most valid ones are patches with one far or tiny corner,
// not cells): the hull test takes the misses whose bounding box holds the ray, and the interval
// filter on the corners relabelled (u to 1 - u, v to 1 - v) the roots within 2^-53 of an edge
// parameter. Through the filtered function, against the exact path; the GMP fallbacks were 1.7% of
// the family's calls with neither, 0.55% with the hull test alone.
TEST_CASE("patch: the filtered path equals the exact path on the bits family and rarely needs GMP",
          "[oracle][patch]") {
  const auto& names = isect::fuzz::family_names(isect::Primitive::patch);
  const auto bits = campaign_cases(int(names.size()) - 1, 5, 20000);
  oracle::reset_stats();
  for (const PCase& c : bits)
    for (unsigned need : kNeeds) {
      const Answer a = oracle::patch(c.ray, c.p, need);
      const Answer want = trimmed(oracle::patch_exact(c.ray, c.p), need, false);
      if (!same(a, want)) {
        INFO("need " << need << ": " << describe(c) << " exact: " << tbtest::describe(want));
        REQUIRE(same(a, want));
      }
    }
  const oracle::Stats s = oracle::stats();
  INFO("bits: " << s.fallbacks << " GMP fallbacks of " << s.calls << " calls");
  CHECK(s.fallbacks * 1000 < s.calls * 3);
}
