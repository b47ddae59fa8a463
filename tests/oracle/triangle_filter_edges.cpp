// The triangle oracle's filter bounds (oracle/src/triangle.cpp, err_coeff in oracle/src/filter.hpp)
// at their edge: rays through a vertex b = o + s d, so two weights (and, with tmin = s, the range
// test t > tmin) are exactly zero, on which the filter's computed value lies on the wrong side of
// zero by a large part of its bound (the part, found by scripts/triangle-filter-edges.cpp, is each
// case's last field). The filter must leave them to the exact stages; a bound divided by more
// than 1 / part would certify a miss or an interior hit instead of the vertex.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include "../../oracle/src/stages.hpp"
#include "isect/oracle.hpp"

namespace oracle = isect::oracle;
using isect::Ray;
using isect::Triangle;
using isect::vec3;

namespace {

struct VertexRay {
  float o[3], d[3], a[3], b[3], c[3], tmin;
  double part;  // |computed| / bound on the wrong side, from the search
};

mpq_class q(float x) { return mpq_class(double(x)); }

// s with b - o = s d exactly, checked in rationals; 0 when there is none.
mpq_class vertex_t(const VertexRay& k) {
  mpq_class s = 0;
  bool have = false;
  for (int i = 0; i < 3; ++i) {
    const mpq_class diff = q(k.b[i]) - q(k.o[i]);
    if (k.d[i] == 0) {
      if (diff != 0) return 0;
      continue;
    }
    const mpq_class si = diff / q(k.d[i]);
    if (have && si != s) return 0;
    s = si, have = true;
  }
  return s;
}

void check_vertex_rays(const VertexRay* cases, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const VertexRay& k = cases[i];
    INFO("case " << i << " (the filter's value on the wrong side by " << k.part << " of its bound)");
    const Ray<float> ray{{k.o[0], k.o[1], k.o[2]}, {k.d[0], k.d[1], k.d[2]}, k.tmin, INFINITY};
    const Triangle<float> tri{{k.a[0], k.a[1], k.a[2]}, {k.b[0], k.b[1], k.b[2]}, {k.c[0], k.c[1], k.c[2]}};
    // The construction, exactly: the ray reaches b at t = s, a float, at or after tmin.
    const mpq_class s = vertex_t(k);
    REQUIRE(s > 0);
    REQUIRE(q(float(s.get_d())) == s);
    REQUIRE(q(k.tmin) <= s);
    // The exact path sees the vertex (its weight for b is positive: the triangle is crossed there).
    const oracle::Answer e = oracle::triangle_exact(ray, tri);
    REQUIRE(e.cls == oracle::Class::boundary);
    REQUIRE(e.feature == oracle::Feature::vertex_b);
    REQUIRE(q(e.t32) == s);
    for (unsigned need : {unsigned(oracle::kClassOnly), unsigned(oracle::kT32), unsigned(oracle::kT32 | oracle::kUV32)}) {
      INFO("need " << need);
      oracle::Answer f;
      CHECK_FALSE(oracle::detail::triangle_filter_stage(ray, tri, need, f));  // in doubt: not its call
      const oracle::Answer a = oracle::triangle(ray, tri, need);
      CHECK(a.cls == e.cls);
      CHECK(a.feature == e.feature);
      if (need & oracle::kT32) CHECK(a.t32 == e.t32);
    }
  }
}

}  // namespace

TEST_CASE("oracle::triangle filter: vertex rays whose zero weights it computes far on the wrong side",
          "[oracle][filter][margins]") {
  // tmin = 0: wa and wc are exactly 0, and wc is computed below -part * its sign-test bound c_6 P
  // (a divided bound would say miss). Every part is above 1/2: the bound halved fails on each case.
  static const VertexRay cases[] = {
      {{-0x1.97a6p+10f, 0x1.3008p+11f, 0x1.1p+11f}, {0x1.d806p+1f, -0x1.13104p-4f, 0x1.02p+1f},
       {-0x1.84833cp-21f, -0x1.a980c2p-26f, 0x1.ffffc4p-19f},
       {0x1.d1a768p+16f, 0x1.cf7cp+7f, 0x1.0a8p+16f},
       {-0x1.b637acp-26f, 0x1.fdbacp-19f, 0x1.91580ep-25f}, 0x0p+0f, 0.5849},
      {{-0x1.68776p+10f, -0x1.04p+11f, 0x1p+11f}, {0x1.14p+1f, 0x1.017b4ep-2f, 0x1.0002p+1f},
       {0x1.4bdbdep-26f, -0x1.ff7e86p-28f, 0x1.ff8df8p-30f},
       {0x1.faf114p+13f, -0x1.4259p+4f, 0x1.2002p+14f},
       {0x1.a7c78ep-27f, -0x1.8ea3acp-24f, 0x1.fd9112p-27f}, 0x0p+0f, 0.5412},
      {{-0x1.4p+31f, -0x1.8p+31f, 0x1.c02p+34f}, {0x1.444cp-2f, 0x1.f08p+1f, 0x1.4p-1f},
       {0x1.0008acp-4f, 0x1.28bb66p-2f, -0x1.040d2cp-6f},
       {0x1.13p+25f, 0x1.c08p+34f, 0x1.081p+35f},
       {-0x1.843ff2p-10f, 0x1.7715c8p-10f, -0x1.b2ba2p-6f}, 0x0p+0f, 0.5271},
  };
  check_vertex_rays(cases, sizeof cases / sizeof cases[0]);
}

TEST_CASE("oracle::triangle filter: vertex rays whose zero wa = den - wb - wc it computes far on the wrong side",
          "[oracle][filter][margins]") {
  // tmin = 0: wa is exactly 0 and computed, as (den + p.e2) - p.e1, below -part * its sign-test
  // bound c_8 P with P = P(den) + P(wb) + P(wc): the errors of den and wb, which are equal,
  // do not cancel. The origin near b, a and c 2^30 and more beyond it on some axes. Every part is
  // above 1/4: the bound quartered says miss on each case (halved it does not: 0.49 at most).
  static const VertexRay cases[] = {
      {{-0x1.6101p+18f, 0x1.c1f06p+17f, -0x1.71e58p+16f}, {-0x1.620184p+1f, -0x1.d4p-2f, -0x1.23008p+2f},
       {-0x1.3542p+55f, -0x1.1e88p+15f, -0x1.c8ff3p+21f},
       {-0x1.ba41c4p+20f, -0x1.20fap+13f, -0x1.2e8facp+21f},
       {-0x1.3d41d2p+60f, 0x1.45801p+16f, 0x1.d894p+48f}, 0x0p+0f, 0.4906},
      {{-0x1.c8e6p+17f, 0x1.cbc1cp+21f, -0x1.71e8p+19f}, {-0x1.baf28p+1f, 0x1.7308p+0f, -0x1.3318p-2f},
       {0x1.eb06c4p+20f, 0x1.3d982ap+50f, -0x1.04981cp+59f},
       {-0x1.c21618p+23f, 0x1.2c747p+23f, -0x1.ec0cp+20f},
       {-0x1.4868p+55f, -0x1.305cp+65f, 0x1.096p+60f}, 0x0p+0f, 0.4773},
  };
  check_vertex_rays(cases, sizeof cases / sizeof cases[0]);
}

TEST_CASE("oracle::triangle filter: rays reaching a vertex at exactly tmin, the range test computed on the wrong side",
          "[oracle][filter][margins]") {
  // tmin = s: T - tmin den is exactly 0 and computed below -part * its bound c_8 P (a divided
  // bound would say the hit is before tmin). The first has the origin near the vertex of a large
  // triangle, the others a small triangle far from the origin (scripts/triangle-filter-edges.cpp).
  static const VertexRay cases[] = {
      {{-0x1.3a007p+35f, 0x1.014p+33f, 0x1.6931ap+36f}, {0x1.3ab4p+1f, 0x1.9a42p+1f, -0x1.d08054p+1f},
       {0x1.b99462p+34f, 0x1.0141fep+30f, 0x1.17d002p+72f},
       {0x1.1373f2p+38f, 0x1.a24cp+38f, -0x1.7633ecp+38f},
       {-0x1.5dc814p+78f, 0x1.b0dep+67f, 0x1.406a14p+74f}, 0x1p+37f, 0.4106},
      {{0x1.48b08p+31f, -0x1.820108p+32f, 0x1.15cp+30f}, {0x1.fe58p+2f, 0x1.a601ep-1f, 0x1.cbeep-1f},
       {-0x1.0147f8p-14f, 0x1.f58a48p-7f, -0x1.1d86dcp-11f},
       {0x1.097184p+36f, 0x1.2006cp+29f, 0x1.08afp+33f},
       {0x1.8b0512p-8f, -0x1.34160ap-14f, 0x1.2af834p-15f}, 0x1p+33f, 0.4015},
      {{0x1.1318p+27f, -0x1.9de41p+24f, -0x1.fff84p+23f}, {0x1.e0008p+1f, 0x1.a4b008p-1f, 0x1.410ep+2f},
       {-0x1.6baab6p-8f, 0x1.654008p-11f, -0x1.454e4p-8f},
       {0x1.018c2p+28f, 0x1.b2fep+18f, 0x1.210e7cp+27f},
       {-0x1.8fd52ap-8f, -0x1.d9d348p-8f, -0x1.b7bdfp-15f}, 0x1p+25f, 0.3973},
      {{0x1.20ap+7f, 0x1.02p+8f, -0x1.0914p+5f}, {0x1p-2f, 0x1.f2p+2f, 0x1.026p-4f},
       {-0x1.4c000ap-39f, -0x1.28p-37f, 0x1.d4p-34f},
       {0x1.105p+8f, 0x1.092p+12f, -0x1.adp-1f},
       {0x1.5p-36f, -0x1.bffff6p-38f, -0x1.9ep-32f}, 0x1p+9f, 0.3809},
  };
  check_vertex_rays(cases, sizeof cases / sizeof cases[0]);
}

TEST_CASE("oracle::triangle filter: a zero-area triangle and an in-plane ray whose zero den or T it computes far from zero",
          "[oracle][filter][margins]") {
  // Both degenerate for the exact path. The first: a, b, c = al v, be v, ga v (collinear, at scales
  // 2^30 and more apart, so the edges round and the computed normal is not zero): den is computed
  // at 0.318 of its sign bound c_6 P while a weight is certainly negative, so a den bound divided
  // by 4 lets the filter say miss. The second: d along x, b - a along x (every monomial of den has
  // a zero factor: P(den) = 0) and o, a, c collinear in the yz-plane (T = 0: the ray in the plane):
  // T is computed at 0.312 of its bound c_7 P, and a bound divided by 4 says miss.
  struct Degenerate {
    float o[3], d[3], a[3], b[3], c[3];
  };
  static const Degenerate cases[] = {
      {{0x1.72p+2f, -0x1.cbfffep+3f, -0x1.cdfffep+5f}, {-0x1.cdfffep+1f, 0x1.72p-2f, -0x1.cbfffep-1f},
       {-0x1.fe014p+20f, -0x1.3ec0c8p+21f, 0x1.fe014p+18f}, {-0x1.9ep+55f, -0x1.02cp+56f, 0x1.9ep+53f},
       {-0x1.3ffebp-16f, -0x1.8ffe5cp-16f, 0x1.3ffebp-18f}},
      {{-0x1.a16bp+3f, -0x1.52b326p-21f, -0x1.0ef5b8p-22f}, {0x1.000078p-2f, 0, 0},
       {-0x1.0244p+7f, -0x1.42d5p+9f, -0x1.0244p+8f}, {-0x1.02216ap+7f, -0x1.42d5p+9f, -0x1.0244p+8f},
       {-0x1.3e148p+1f, 0x1.119b5cp-26f, 0x1.b5c56p-28f}},
  };
  for (const Degenerate& k : cases) {
    const Ray<float> ray{{k.o[0], k.o[1], k.o[2]}, {k.d[0], k.d[1], k.d[2]}, 0, INFINITY};
    const Triangle<float> tri{{k.a[0], k.a[1], k.a[2]}, {k.b[0], k.b[1], k.b[2]}, {k.c[0], k.c[1], k.c[2]}};
    const oracle::Answer e = oracle::triangle_exact(ray, tri);
    REQUIRE(e.cls == oracle::Class::degenerate);
    for (unsigned need : {unsigned(oracle::kClassOnly), unsigned(oracle::kT32)}) {
      INFO("need " << need);
      oracle::Answer f;
      CHECK_FALSE(oracle::detail::triangle_filter_stage(ray, tri, need, f));
      CHECK(oracle::triangle(ray, tri, need).cls == e.cls);
    }
  }
}
