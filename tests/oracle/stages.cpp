// Each stage of the filtered triangle and box oracles (oracle/src/stages.hpp) against the GMP exact
// path: whenever a stage answers, its answer is the exact one, field by field, for every `need`; on
// the campaigns' and the benchmark's families, and on variants of them (scaled, moved, range ends
// on the exact t). Also what each stage is for: the filter answers most random cases, the exact
// stage every case the filter leaves, and the GMP path only inputs beyond the float range.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "../../oracle/src/stages.hpp"
#include "intersect/box_widening_cases.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/oracle_families.hpp"
#include "triangle_box_support.hpp"

using namespace tbtest;
namespace oracle = isect::oracle;
namespace od = isect::oracle::detail;

namespace {

const unsigned kNeeds[] = {oracle::kClassOnly, oracle::kT32, oracle::kT32 | oracle::kUV32, oracle::kAll};

struct TriCase {
  Ray<float> ray;
  Triangle<float> tri;
};
struct BoxCase {
  Ray<float> ray;
  Box<float> box;
};

struct SphCase {
  Ray<float> ray;
  isect::Sphere<float> s;
};
struct PatCase {
  Ray<float> ray;
  isect::Patch<float> p;
};
template <class Case> using Families = std::vector<std::pair<std::string, std::vector<Case>>>;

// The campaign's families (every member of a group; the raw-bits family left out: invalid mostly)
// and the benchmark's, n cases each. `add` appends a campaign case's pairs, `make` and `from` give
// the benchmark's cases.
template <class Case, class FuzzCase, class Add, class Make, class From>
Families<Case> campaign_and_bench(isect::Primitive p, const char* prim, std::size_t n, Add add, Make make, From from) {
  Families<Case> out;
  const auto& names = isect::fuzz::family_names(p);
  for (int f = 0; f < int(names.size()); ++f) {
    if (isect::fuzz::is_bits_family(p, f)) continue;
    std::vector<Case> cs;
    for (std::uint64_t i = 0; cs.size() < n; ++i) {
      FuzzCase c;
      isect::fuzz::generate(f, 7, i, c);
      add(c, cs, n);
    }
    out.push_back({"campaign " + names[std::size_t(f)], cs});
  }
  for (const std::string& fam : oracle::case_families(prim)) {
    std::vector<Case> cs;
    for (const auto& c : make(fam, n, 7)) cs.push_back(from(c));
    out.push_back({"bench " + fam, cs});
  }
  return out;
}

Families<TriCase> triangle_families(std::size_t n) {
  return campaign_and_bench<TriCase, isect::fuzz::TriangleCase>(
      isect::Primitive::triangle, "triangle", n,
      [](const isect::fuzz::TriangleCase& c, std::vector<TriCase>& cs, std::size_t m) {
        for (int j = 0; j < c.count && cs.size() < m; ++j) cs.push_back({c.ray, c.tri[j]});
      },
      oracle::make_triangle_cases, [](const oracle::TriangleCase& c) { return TriCase{c.ray, c.tri}; });
}
Families<SphCase> sphere_families(std::size_t n) {
  return campaign_and_bench<SphCase, isect::fuzz::SphereCase>(
      isect::Primitive::sphere, "sphere", n,
      [](const isect::fuzz::SphereCase& c, std::vector<SphCase>& cs, std::size_t) { cs.push_back({c.ray, c.sphere}); },
      oracle::make_sphere_cases, [](const oracle::SphereCase& c) { return SphCase{c.ray, c.sphere}; });
}
Families<PatCase> patch_families(std::size_t n) {
  return campaign_and_bench<PatCase, isect::fuzz::PatchCase>(
      isect::Primitive::patch, "patch", n,
      [](const isect::fuzz::PatchCase& c, std::vector<PatCase>& cs, std::size_t) { cs.push_back({c.ray, c.patch}); },
      oracle::make_patch_cases, [](const oracle::PatchCase& c) { return PatCase{c.ray, c.patch}; });
}
Families<BoxCase> box_families(std::size_t n) {
  Families<BoxCase> out = campaign_and_bench<BoxCase, isect::fuzz::BoxCase>(
      isect::Primitive::box, "box", n,
      [](const isect::fuzz::BoxCase& c, std::vector<BoxCase>& cs, std::size_t) { cs.push_back({c.ray, c.box}); },
      oracle::make_box_cases, [](const oracle::BoxCase& c) { return BoxCase{c.ray, c.box}; });
  // Touching rays whose differences bound - o are not exact in double (the box near the world
  // origin, the ray's origin 2^20..2^80 away): the plain rounded slab distances can come out in
  // the wrong order, which the filter must not trust.
  std::vector<BoxCase> far;
  for (const auto& c : isect::test::far_origin_edges<float>(0x5eed0201, int(n))) far.push_back({c.ray, c.box});
  out.push_back({"far-origin edges", far});
  return out;
}

// tmin or tmax on the exact t (or one ulp beside it), and the case scaled by 2^k: the range ends
// and the exponent range, which the families alone rarely reach.
template <class Case, class Exact, class Scale>
void add_variants(std::vector<Case>& cs, Exact exact, Scale scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t n = cs.size();
  for (std::size_t i = 0; i < n; i += 3) {
    Case s = cs[i];
    const int k = int(rng() % 200) - 100;
    scale(s, k);
    cs.push_back(s);
    const Answer e = exact(cs[i]);
    if (!e.hit()) continue;
    Case r = cs[i];
    const int w = int(rng() % 3) - 1;
    const float t = w < 0 ? std::nextafter(e.t32, -kInf) : w > 0 ? std::nextafter(e.t32, kInf) : e.t32;
    if (rng() % 2) r.ray.tmin = t;
    else r.ray.tmax = t;
    if (r.ray.tmin > r.ray.tmax) std::swap(r.ray.tmin, r.ray.tmax);
    cs.push_back(r);
  }
}

template <class F> vec3<float> map(const vec3<float>& v, F f) { return {f(v.x), f(v.y), f(v.z)}; }

struct StageTally {
  std::size_t cases = 0, filter = 0, grid = 0, exact = 0, none = 0;
};

}  // namespace

TEST_CASE("oracle::triangle stages: each stage's answer is the exact path's, and the exact stage leaves nothing",
          "[oracle][stages]") {
  auto exact = [](const TriCase& c) { return oracle::triangle_exact(c.ray, c.tri); };
  auto scale = [](TriCase& c, int k) {
    auto f = [k](float x) { return std::ldexp(x, k); };
    c.tri = {map(c.tri.a, f), map(c.tri.b, f), map(c.tri.c, f)};
    c.ray.o = map(c.ray.o, f);
  };
  for (auto& [name, cases] : triangle_families(600)) {
    add_variants(cases, exact, scale, 31);
    StageTally tally;
    for (const TriCase& c : cases) {
      const Answer e = exact(c);
      if (e.cls == Class::invalid) continue;
      for (unsigned need : kNeeds) {
        const Answer want = trimmed(e, need, false);
        bool answered = false;
        const struct {
          const char* stage;
          bool (*fn)(const Ray<float>&, const Triangle<float>&, unsigned, Answer&);
          std::size_t StageTally::*count;
        } stages[] = {{"filter", od::triangle_filter_stage, &StageTally::filter},
                      {"grid", od::triangle_grid_stage, &StageTally::grid},
                      {"compensated t", od::triangle_compensated_t_stage, &StageTally::filter},
                      {"exact t", od::triangle_exact_t_stage, &StageTally::exact},
                      {"exact", od::triangle_exact_stage, &StageTally::exact}};
        for (const auto& st : stages) {
          Answer a;
          if (!st.fn(c.ray, c.tri, need, a)) continue;
          if (!same(a, want)) {
            INFO(name << ", stage " << st.stage << ", need " << need << ": " << describe(c.ray) << " " << describe(c.tri));
            INFO("exact: " << describe(want));
            INFO("stage: " << describe(a));
            REQUIRE(same(a, want));
          }
          if (!answered && need == oracle::kT32) ++(tally.*st.count);
          answered = true;
        }
        if (need == oracle::kT32) {
          ++tally.cases;
          tally.none += !answered;
        }
      }
    }
    INFO(name << ": " << tally.cases << " cases; first answered by the filter " << tally.filter << ", the grid "
              << tally.grid << ", the exact stage " << tally.exact << ", none " << tally.none);
    CHECK(tally.none == 0);  // nothing in these families needs the GMP path
    if (name == "campaign random" || name == "bench random") CHECK(tally.filter > tally.cases * 9 / 10);
  }
}

TEST_CASE("oracle::box stages: each stage's answer is the exact path's, and the exact stage leaves nothing",
          "[oracle][stages]") {
  auto exact = [](const BoxCase& c) { return oracle::box_exact(c.ray, c.box); };
  auto scale = [](BoxCase& c, int k) {
    auto f = [k](float x) { return std::ldexp(x, k); };
    c.box = {map(c.box.lo, f), map(c.box.hi, f)};
    c.ray.o = map(c.ray.o, f);
  };
  for (auto& [name, cases] : box_families(1000)) {
    add_variants(cases, exact, scale, 37);
    StageTally tally;
    for (const BoxCase& c : cases) {
      const Answer e = exact(c);
      if (e.cls == Class::invalid) continue;
      for (unsigned need : kNeeds) {
        const Answer want = trimmed(e, need, true);
        bool answered = false;
        const struct {
          const char* stage;
          bool (*fn)(const Ray<float>&, const Box<float>&, unsigned, Answer&);
          std::size_t StageTally::*count;
        } stages[] = {{"filter", od::box_filter_stage, &StageTally::filter},
                      {"exact", od::box_exact_stage, &StageTally::exact}};
        for (const auto& st : stages) {
          Answer a;
          if (!st.fn(c.ray, c.box, need, a)) continue;
          if (!same(a, want)) {
            INFO(name << ", stage " << st.stage << ", need " << need << ": " << describe(c.ray) << " " << describe(c.box));
            INFO("exact: " << describe(want));
            INFO("stage: " << describe(a));
            REQUIRE(same(a, want));
          }
          if (!answered && need == oracle::kT32) ++(tally.*st.count);
          answered = true;
        }
        if (need == oracle::kT32) {
          ++tally.cases;
          tally.none += !answered;
        }
      }
    }
    INFO(name << ": " << tally.cases << " cases; first answered by the filter " << tally.filter
              << ", the exact stage " << tally.exact << ", none " << tally.none);
    CHECK(tally.none == 0);
    if (name == "campaign random" || name == "bench random") CHECK(tally.filter > tally.cases * 9 / 10);
  }
}

TEST_CASE("oracle stages: the GMP path is left only t beyond the float range", "[oracle][stages]") {
  // Rays of direction ~2^-149 touch a unit triangle's edge, or a unit box at a single point, at
  // t ~ 2^149 > FLT_MAX: t32 is +inf (unbounded rays), which the exact stage does not round (the
  // bounded-error stages cannot decide these boundary cases); the GMP path does.
  const float tiny = std::numeric_limits<float>::denorm_min();
  const Ray<float> rt{{0.5f, 0, -1}, {0, 0, tiny}, 0, kInf};
  const Triangle<float> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Ray<float> rb{{-1, 0.5f, 3}, {tiny, 0, -tiny}, 0, kInf};  // leaves x = 1 as it enters z = 1
  const Box<float> box{{0, 0, 0}, {1, 1, 1}};
  Answer a;
  CHECK_FALSE(od::triangle_exact_stage(rt, tri, oracle::kT32, a));
  CHECK_FALSE(od::box_exact_stage(rb, box, oracle::kT32, a));
  oracle::reset_stats();
  const Answer t = oracle::triangle(rt, tri, oracle::kT32), b = oracle::box(rb, box, oracle::kT32);
  CHECK(oracle::stats().fallbacks == 2);
  CHECK(t.cls == Class::boundary);
  CHECK(t.t32 == kInf);
  CHECK(b.cls == Class::boundary);
  CHECK(b.t32 == kInf);
  // The class alone needs no rounding: the exact stage decides it.
  CHECK(od::triangle_exact_stage(rt, tri, oracle::kClassOnly, a));
  CHECK(a.cls == Class::boundary);
  CHECK(od::box_exact_stage(rb, box, oracle::kClassOnly, a));
  CHECK(a.cls == Class::boundary);
}

TEST_CASE("oracle::sphere exact stage: its answer is the exact path's on every family, and the GMP path is left nothing",
          "[oracle][stages]") {
  auto fams = sphere_families(500);
  auto exact = [](const SphCase& c) { return oracle::sphere_exact(c.ray, c.s); };
  auto scale = [](SphCase& c, int k) {
    auto f = [k](float x) { return std::ldexp(x, k); };
    c.s = {map(c.s.c, f), f(c.s.r)};
    c.ray.o = map(c.ray.o, f);
  };
  for (auto& [name, cases] : fams) {
    add_variants(cases, exact, scale, 41);
    std::size_t n = 0, answered = 0;
    for (const SphCase& c : cases) {
      const Answer e = exact(c);
      if (e.cls == Class::invalid || c.ray.tmin > c.ray.tmax) continue;
      for (unsigned need : {unsigned(oracle::kClassOnly), unsigned(oracle::kT32), unsigned(oracle::kAll)}) {
        Answer a;
        if (!od::sphere_exact_stage(c.ray, c.s, need, a)) continue;
        Answer want = trimmed(e, need, true);
        if (!same(a, want)) {
          INFO(name << ", need " << need << ": " << describe(c.ray) << " c=(" << hexf(c.s.c.x) << "," << hexf(c.s.c.y)
                    << "," << hexf(c.s.c.z) << ") r=" << hexf(c.s.r));
          INFO("exact: " << describe(want));
          INFO("stage: " << describe(a));
          REQUIRE(same(a, want));
        }
        if (need == oracle::kT32) ++answered;
      }
      ++n;
    }
    INFO(name << ": the exact stage answered " << answered << " of " << n);
    CHECK(answered == n);
  }
}

TEST_CASE("oracle::patch cell stage: its answer is the exact path's on every family of height-field cells",
          "[oracle][stages]") {
  auto fams = patch_families(400);
  auto exact = [](const PatCase& c) { return oracle::patch_exact(c.ray, c.p); };
  auto scale = [](PatCase& c, int k) {
    auto f = [k](float x) { return std::ldexp(x, k); };
    c.p = {map(c.p.p00, f), map(c.p.p10, f), map(c.p.p01, f), map(c.p.p11, f)};
    c.ray.o = map(c.ray.o, f);
  };
  for (auto& [name, cases] : fams) {
    add_variants(cases, exact, scale, 43);
    std::size_t cells = 0, answered = 0;
    for (const PatCase& c : cases) {
      const Answer e = exact(c);
      if (e.cls == Class::invalid || c.ray.tmin > c.ray.tmax) continue;
      bool any = false;
      for (unsigned need : kNeeds) {
        Answer a;
        if (!od::patch_cell_stage(c.ray, c.p, need, a)) continue;
        any = true;
        Answer want = trimmed(e, need, false);
        if (!same(a, want)) {
          INFO(name << ", need " << need << ": " << describe(c.ray) << " p00=(" << hexf(c.p.p00.x) << "," << hexf(c.p.p00.y)
                    << "," << hexf(c.p.p00.z) << ") p10=(" << hexf(c.p.p10.x) << "," << hexf(c.p.p10.y) << ","
                    << hexf(c.p.p10.z) << ") p01=(" << hexf(c.p.p01.x) << "," << hexf(c.p.p01.y) << ","
                    << hexf(c.p.p01.z) << ") p11=(" << hexf(c.p.p11.x) << "," << hexf(c.p.p11.y) << ","
                    << hexf(c.p.p11.z) << ")");
          INFO("exact: " << describe(want));
          INFO("stage: " << describe(a));
          REQUIRE(same(a, want));
        }
        if (need == oracle::kT32) ++answered;
      }
      const bool cell = c.p.p01.x == c.p.p00.x && c.p.p11.x == c.p.p10.x && c.p.p10.y == c.p.p00.y &&
                        c.p.p11.y == c.p.p01.y && c.p.p00.x != c.p.p10.x && c.p.p00.y != c.p.p01.y;
      cells += cell;
      if (!cell) CHECK_FALSE(any);
    }
    INFO(name << ": the cell stage answered " << answered << " of " << cells << " cells");
    // Everything but a ray lying along a straight line of a curved cell (f identically zero in t).
    CHECK(answered + cells / 100 >= cells);
  }
}
