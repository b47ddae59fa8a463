// The triangle oracle's filter bounds (oracle/src/triangle.cpp, err_coeff in oracle/src/filter.hpp)
// at their edge: rays through a vertex b = o + s d, so two weights (and, with tmin = s, the range
// test t > tmin) are exactly zero, on which the filter's computed value lies on the wrong side of
// zero by a large part of its bound (the part, found by scripts/triangle-filter-edges.cpp, is in
// each case's comment). The filter must leave them to the exact stages; a bound divided by more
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
  // tmin = 0: wa and wc are exactly 0, and one of them is computed below -part * its bound (a
  // divided bound would say miss), or both above +part * their bounds (it would say interior).
  static const VertexRay cases[] = {
      {{-0x1.97a6p+10f, 0x1.3008p+11f, 0x1.1p+11f}, {0x1.d806p+1f, -0x1.13104p-4f, 0x1.02p+1f},
       {-0x1.84833cp-21f, -0x1.a980c2p-26f, 0x1.ffffc4p-19f},
       {0x1.d1a768p+16f, 0x1.cf7cp+7f, 0x1.0a8p+16f},
       {-0x1.b637acp-26f, 0x1.fdbacp-19f, 0x1.91580ep-25f}, 0x0p+0f, 0.5013},
      {{-0x1.68776p+10f, -0x1.04p+11f, 0x1p+11f}, {0x1.14p+1f, 0x1.017b4ep-2f, 0x1.0002p+1f},
       {0x1.4bdbdep-26f, -0x1.ff7e86p-28f, 0x1.ff8df8p-30f},
       {0x1.faf114p+13f, -0x1.4259p+4f, 0x1.2002p+14f},
       {0x1.a7c78ep-27f, -0x1.8ea3acp-24f, 0x1.fd9112p-27f}, 0x0p+0f, 0.4639},
      {{-0x1.4p+31f, -0x1.8p+31f, 0x1.c02p+34f}, {0x1.444cp-2f, 0x1.f08p+1f, 0x1.4p-1f},
       {0x1.0008acp-4f, 0x1.28bb66p-2f, -0x1.040d2cp-6f},
       {0x1.13p+25f, 0x1.c08p+34f, 0x1.081p+35f},
       {-0x1.843ff2p-10f, 0x1.7715c8p-10f, -0x1.b2ba2p-6f}, 0x0p+0f, 0.4518},
  };
  check_vertex_rays(cases, sizeof cases / sizeof cases[0]);
}

TEST_CASE("oracle::triangle filter: rays reaching a vertex at exactly tmin, the range test computed on the wrong side",
          "[oracle][filter][margins]") {
  // tmin = s: T - tmin den is exactly 0 and computed below -part * its bound (a divided bound would
  // say the hit is before tmin).
  static const VertexRay cases[] = {
      {{0x1.48b08p+31f, -0x1.820108p+32f, 0x1.15cp+30f}, {0x1.fe58p+2f, 0x1.a601ep-1f, 0x1.cbeep-1f},
       {-0x1.0147f8p-14f, 0x1.f58a48p-7f, -0x1.1d86dcp-11f},
       {0x1.097184p+36f, 0x1.2006cp+29f, 0x1.08afp+33f},
       {0x1.8b0512p-8f, -0x1.34160ap-14f, 0x1.2af834p-15f}, 0x1p+33f, 0.3569},
      {{0x1.1318p+27f, -0x1.9de41p+24f, -0x1.fff84p+23f}, {0x1.e0008p+1f, 0x1.a4b008p-1f, 0x1.410ep+2f},
       {-0x1.6baab6p-8f, 0x1.654008p-11f, -0x1.454e4p-8f},
       {0x1.018c2p+28f, 0x1.b2fep+18f, 0x1.210e7cp+27f},
       {-0x1.8fd52ap-8f, -0x1.d9d348p-8f, -0x1.b7bdfp-15f}, 0x1p+25f, 0.3532},
      {{0x1.20ap+7f, 0x1.02p+8f, -0x1.0914p+5f}, {0x1p-2f, 0x1.f2p+2f, 0x1.026p-4f},
       {-0x1.4c000ap-39f, -0x1.28p-37f, 0x1.d4p-34f},
       {0x1.105p+8f, 0x1.092p+12f, -0x1.adp-1f},
       {0x1.5p-36f, -0x1.bffff6p-38f, -0x1.9ep-32f}, 0x1p+9f, 0.3385},
  };
  check_vertex_rays(cases, sizeof cases / sizeof cases[0]);
}
