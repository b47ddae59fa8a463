// The accurate rungs against the exact oracle, on the campaigns' own families: every registry
// method with kCertifiedT reports a t within one float32 ULP of the correctly rounded t on every
// check the oracle calls interior (f32, and f64 rounded to float as campaigns compare it); the
// kWatertight ones leave no hole in the edge and vertex groups, the kConservative ones miss no
// hit, and the sphere rung misses nothing on the ground and far families. A few thousand cases per
// family: the long campaigns are `isect fuzz` (docs/cost.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "isect/fp.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/oracle.hpp"
#include "isect/registry.hpp"

using namespace isect;
using namespace isect::fuzz;

namespace {

constexpr std::uint64_t kSeed = 0xACC0;
constexpr int kCases = 2500;

template <class T> vec3<double> W(const vec3<T>& v) { return vec3<double>(v); }
Ray<double> W(const Ray<float>& r) { return {W(r.o), W(r.d), double(r.tmin), double(r.tmax)}; }

// The t checks of one method on one family: interior checks compared, and those beyond one ULP.
struct Tally {
  int compared = 0, beyond = 0, false_miss = 0;
  void check(const oracle::Answer& a, bool hit, double t, const std::string& what) {
    if (a.cls == oracle::Class::interior && !hit) ++false_miss;
    if (a.cls != oracle::Class::interior || !hit) return;
    ++compared;
    if (ulp_distance(float(t), a.t32) > 1) {
      if (beyond == 0) UNSCOPED_INFO(what << ": t " << float(t) << " against " << a.t32);
      ++beyond;
    }
  }
};

}  // namespace

TEST_CASE("accurate rungs: triangle t within one ULP on every family, no holes in groups", "[fuzz][accurate]") {
  for (const auto& m : triangle_methods()) {
    if (!(m.info.contract & kCertifiedT)) continue;
    for (std::size_t f = 0; f < family_names(Primitive::triangle).size(); ++f) {
      Tally t32, t64;
      int groups = 0, leaks32 = 0, leaks64 = 0;
      for (int k = 0; k < kCases; ++k) {
        TriangleCase c;
        generate(int(f), kSeed, std::uint64_t(k), c);
        bool any_exact = false, any32 = false, any64 = false;
        for (int j = 0; j < c.count; ++j) {
          const oracle::Answer a = oracle::triangle(c.ray, c.tri[j], oracle::kT32);
          const auto h32 = m.f32(c.ray, c.tri[j]);
          const auto h64 = m.f64(W(c.ray), Triangle<double>{W(c.tri[j].a), W(c.tri[j].b), W(c.tri[j].c)});
          const std::string what = std::string(m.info.name) + " " + case_id(Primitive::triangle, int(f), std::uint64_t(k), j);
          t32.check(a, h32.hit, h32.t, what + " f32");
          t64.check(a, h64.hit, h64.t, what + " f64");
          any_exact = any_exact || a.hit();
          any32 = any32 || h32.hit;
          any64 = any64 || h64.hit;
        }
        if (is_group_family(Primitive::triangle, int(f)) && any_exact) {
          ++groups;
          leaks32 += !any32;
          leaks64 += !any64;
        }
      }
      INFO(m.info.name << " family " << family_names(Primitive::triangle)[f] << ": " << t32.compared << " f32 and "
                       << t64.compared << " f64 interior checks compared");
      CHECK(t32.beyond == 0);
      CHECK(t64.beyond == 0);
      if (!is_bits_family(Primitive::triangle, int(f))) CHECK(t32.compared > kCases / 20);
      if (m.info.contract & kWatertight) {
        CHECK(leaks32 == 0);
        CHECK(leaks64 == 0);
        if (is_group_family(Primitive::triangle, int(f))) CHECK(groups > kCases / 2);
      }
    }
  }
}

TEST_CASE("accurate rungs: sphere t within one ULP on every family, no false miss on ground and far", "[fuzz][accurate]") {
  for (const auto& m : sphere_methods()) {
    if (!(m.info.contract & kCertifiedT)) continue;
    for (std::size_t f = 0; f < family_names(Primitive::sphere).size(); ++f) {
      const std::string fam = family_names(Primitive::sphere)[f];
      Tally t32, t64;
      for (int k = 0; k < kCases; ++k) {
        SphereCase c;
        generate(int(f), kSeed, std::uint64_t(k), c);
        const oracle::Answer a = oracle::sphere(c.ray, c.sphere, oracle::kT32);
        const auto h32 = m.f32(c.ray, c.sphere);
        const auto h64 = m.f64(W(c.ray), Sphere<double>{W(c.sphere.c), double(c.sphere.r)});
        const std::string what = std::string(m.info.name) + " " + case_id(Primitive::sphere, int(f), std::uint64_t(k));
        t32.check(a, h32.hit, h32.t, what + " f32");
        t64.check(a, h64.hit, h64.t, what + " f64");
      }
      INFO(m.info.name << " family " << fam << ": " << t32.compared << " interior checks compared");
      CHECK(t32.beyond == 0);
      CHECK(t64.beyond == 0);
      if (fam == "ground" || fam == "far") {
        CHECK(t32.false_miss == 0);
        CHECK(t64.false_miss == 0);
        CHECK(t32.compared > kCases / 4);
      }
    }
  }
}

TEST_CASE("accurate rungs: box t within one ULP, no false miss (conservative)", "[fuzz][accurate]") {
  for (const auto& m : box_methods()) {
    if (!(m.info.contract & kCertifiedT)) continue;
    for (std::size_t f = 0; f < family_names(Primitive::box).size(); ++f) {
      Tally t32, t64;
      int missed = 0;
      for (int k = 0; k < kCases; ++k) {
        BoxCase c;
        generate(int(f), kSeed, std::uint64_t(k), c);
        const oracle::Answer a = oracle::box(c.ray, c.box, oracle::kT32);
        const auto h32 = m.f32(c.ray, c.box);
        const auto h64 = m.f64(W(c.ray), Box<double>{W(c.box.lo), W(c.box.hi)});
        const std::string what = std::string(m.info.name) + " " + case_id(Primitive::box, int(f), std::uint64_t(k));
        t32.check(a, h32.hit, h32.t, what + " f32");
        t64.check(a, h64.hit, h64.t, what + " f64");
        if (a.hit() && (m.info.contract & kConservative)) missed += !h32.hit + !h64.hit;
      }
      INFO(m.info.name << " family " << family_names(Primitive::box)[f]);
      CHECK(t32.beyond == 0);
      CHECK(t64.beyond == 0);
      CHECK(missed == 0);
    }
  }
}
