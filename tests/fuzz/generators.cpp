// Tests of the fuzz generators: deterministic, float32-exact, and aimed where their family says.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <sstream>
#include <type_traits>

#include <glm/geometric.hpp>

#include "isect/casefile.hpp"
#include "isect/fp.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/fuzz/hex.hpp"
#include "isect/fuzz/rng.hpp"
#include "isect/oracle.hpp"

using namespace isect;
using namespace isect::fuzz;

namespace {

using d3 = glm::dvec3;
d3 D(const vec3<float>& v) { return {double(v.x), double(v.y), double(v.z)}; }

// Distance from point p to the line o + t d (double; inputs are floats, so nearly exact).
double line_distance(const d3& o, const d3& d, const d3& p) {
  const d3 w = p - o;
  return glm::length(glm::cross(w, d)) / glm::length(d);
}
// Distance between the ray's line and the segment line a-b.
double line_line_distance(const d3& o, const d3& d, const d3& a, const d3& b) {
  const d3 n = glm::cross(d, b - a);
  const double len = glm::length(n);
  if (len == 0) return line_distance(o, d, a);
  return std::abs(glm::dot(a - o, n)) / len;
}

// The smallest cosine between the ray's direction and the normals of triangles 0..n-1 of a group,
// the normals turned to the side of the first (negative when the group is not seen from one side:
// some member is seen from the back).
double one_side_cosine(const TriangleCase& c) {
  const d3 d = glm::normalize(D(c.ray.d));
  double worst = 2, side = 0;
  for (int j = 0; j < c.count; ++j) {
    const d3 a = D(c.tri[j].a), n = glm::normalize(glm::cross(D(c.tri[j].b) - a, D(c.tri[j].c) - a));
    const double cs = glm::dot(d, n);
    if (j == 0) side = cs < 0 ? -1 : 1;
    worst = std::min(worst, side * cs);
  }
  return worst;
}

template <class Case> void fill_row(io::CaseRow& row, const Case& c);
template <> void fill_row(io::CaseRow& row, const TriangleCase& c) { io::set_ray(row, c.ray); io::set_shape(row, c.tri[0]); }
template <> void fill_row(io::CaseRow& row, const BoxCase& c) { io::set_ray(row, c.ray); io::set_shape(row, c.box); }
template <> void fill_row(io::CaseRow& row, const SphereCase& c) { io::set_ray(row, c.ray); io::set_shape(row, c.sphere); }
template <> void fill_row(io::CaseRow& row, const PatchCase& c) { io::set_ray(row, c.ray); io::set_shape(row, c.patch); }

bool same_bits(const io::CaseRow& a, const io::CaseRow& b, int n_shape) {
  return std::memcmp(a.ray, b.ray, sizeof a.ray) == 0 && std::memcmp(a.shape, b.shape, 4 * std::size_t(n_shape)) == 0;
}

// Every family of primitive P: generating twice gives the same bits, and writing the case as hex
// and reading it back gives the same bits (NaN payloads aside: io writes every NaN as `nan`).
template <class Case> void check_deterministic_and_exact(Primitive p) {
  for (int f = 0; f < int(family_names(p).size()); ++f) {
    for (std::uint64_t k = 0; k < 200; ++k) {
      Case a, b, other;
      generate(f, 42, k, a);
      generate(f, 42, k, b);
      generate(f, 43, k, other);
      io::CaseRow ra, rb, ro;
      ra.primitive = rb.primitive = ro.primitive = p;
      fill_row(ra, a);
      fill_row(rb, b);
      fill_row(ro, other);
      const int ns = io::shape_columns(p);
      INFO(primitive_name(p) << " " << family_names(p)[std::size_t(f)] << " case " << k);
      REQUIRE(same_bits(ra, rb, ns));
      REQUIRE_FALSE(same_bits(ra, ro, ns));  // the seed matters
      ra.id = "x";
      std::ostringstream text;
      io::write_case_header(text, p);
      io::write_case_row(text, ra);
      std::string line = text.str().substr(text.str().find('\n') + 1);
      line.pop_back();  // the newline
      const io::CaseRow back = io::parse_case_line(line, p, "test", true);
      bool nan_free = true;
      for (float v : ra.ray) nan_free = nan_free && !std::isnan(v);
      for (int i = 0; i < ns; ++i) nan_free = nan_free && !std::isnan(ra.shape[i]);
      if (nan_free) REQUIRE(same_bits(ra, back, ns));
    }
  }
}

}  // namespace

TEST_CASE("fuzz::Rng: every draw is a pure function of (seed, index, stream, draw number)", "[fuzz]") {
  Rng a(7, 1000, 3), b(7, 1000, 3);
  for (int i = 0; i < 100; ++i) REQUIRE(a.next() == b.next());
  // Case k is independent of whatever was drawn for other cases.
  Rng c(7, 1000, 3);
  for (int i = 0; i < 5; ++i) (void)Rng(7, 999, 3).next();
  Rng d(7, 1000, 3);
  REQUIRE(c.next() == d.next());
  // Neighbouring keys give different streams.
  REQUIRE(Rng(7, 1000, 3).next() != Rng(7, 1001, 3).next());
  REQUIRE(Rng(7, 1000, 3).next() != Rng(7, 1000, 4).next());
  REQUIRE(Rng(7, 1000, 3).next() != Rng(8, 1000, 3).next());
  // unit() stays in [0, 1) and is roughly uniform.
  Rng e(1, 2, 3);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = e.unit();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  REQUIRE(std::abs(sum / 10000 - 0.5) < 0.02);
}

TEST_CASE("fuzz::Rng: peek reads draws ahead without taking them, skip takes them", "[fuzz]") {
  Rng a(5, 77, 2), b(5, 77, 2);
  const std::uint64_t p0 = a.peek(0), p1 = a.peek(1), p3 = a.peek(3);
  REQUIRE(a.peek(0) == p0);  // peeking takes nothing
  REQUIRE(b.next() == p0);
  REQUIRE(b.next() == p1);
  (void)b.next();
  REQUIRE(b.next() == p3);
  a.skip(4);
  REQUIRE(a.draws() == 4);
  REQUIRE(a.next() == b.next());
  REQUIRE(Rng::unit_of(p0) == Rng(5, 77, 2).unit());
  REQUIRE(Rng::range_of(p0, 3, 9) == Rng(5, 77, 2).range(3, 9));
}

// FNV-1a of the bits of cases 0..n-1 of seed 1 of every family of a primitive (the ray, then every
// member's shape).
template <class Case> std::uint64_t digest(Primitive p, std::uint64_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  };
  for (int f = 0; f < int(family_names(p).size()); ++f)
    for (std::uint64_t k = 0; k < n; ++k) {
      Case c;
      generate(f, 1, k, c);
      mix(&c.ray, sizeof c.ray);
      if constexpr (std::is_same_v<Case, TriangleCase>) mix(c.tri, sizeof c.tri[0] * std::size_t(c.count));
      else if constexpr (std::is_same_v<Case, BoxCase>) mix(&c.box, sizeof c.box);
      else if constexpr (std::is_same_v<Case, SphereCase>) mix(&c.sphere, sizeof c.sphere);
      else mix(&c.patch, sizeof c.patch);
    }
  return h;
}

// The generated cases define a campaign's output (its statistics and findings, and which rows a
// resume or merge accepts), so they are pinned: a change to a generator, to Rng or to detmath
// shows here (the generators call no libm routine but the correctly rounded sqrt). A deliberate
// generator revision updates these digests and says so in fuzz/README.md (revision 2 now).
TEST_CASE("fuzz::generate: the cases of every family are pinned bit for bit", "[fuzz]") {
  CHECK(digest<TriangleCase>(Primitive::triangle, 2000) == 0x0fcb5aa9ea4fdd47ull);
  CHECK(digest<BoxCase>(Primitive::box, 2000) == 0x68b17ddfc55eee88ull);
  CHECK(digest<SphereCase>(Primitive::sphere, 2000) == 0x4d90d734f3b5b341ull);
  CHECK(digest<PatchCase>(Primitive::patch, 2000) == 0x8a14c778cd6cb500ull);
}

TEST_CASE("fuzz::generate: cases are deterministic and survive a hex round trip bit for bit", "[fuzz]") {
  check_deterministic_and_exact<TriangleCase>(Primitive::triangle);
  check_deterministic_and_exact<BoxCase>(Primitive::box);
  check_deterministic_and_exact<SphereCase>(Primitive::sphere);
  check_deterministic_and_exact<PatchCase>(Primitive::patch);
}

TEST_CASE("fuzz::family_names: the families of issue 4, bits last", "[fuzz]") {
  using V = std::vector<std::string>;
  REQUIRE(family_names(Primitive::triangle) == V{"random", "edge", "vertex", "far", "grazing", "sliver", "selfhit", "scale", "bits"});
  REQUIRE(family_names(Primitive::box) == V{"random", "parallel", "edge", "flat", "far", "bits"});
  REQUIRE(family_names(Primitive::sphere) == V{"random", "far", "grazing", "selfhit", "inside", "ground", "bits"});
  REQUIRE(family_names(Primitive::patch) == V{"random", "grazing", "edge", "planar", "far", "saddle", "bits"});
  REQUIRE(family_index(Primitive::triangle, "vertex") == 2);
  REQUIRE(family_index(Primitive::box, "nope") == -1);
  REQUIRE(is_group_family(Primitive::triangle, 1));
  REQUIRE(is_group_family(Primitive::triangle, 2));
  REQUIRE_FALSE(is_group_family(Primitive::box, 2));
  REQUIRE(case_id(Primitive::triangle, 1, 12, 0) == "edge12a");
  REQUIRE(case_id(Primitive::triangle, 2, 3, 5) == "vertex3f");
  REQUIRE(case_id(Primitive::sphere, 0, 9) == "random9");
}

TEST_CASE("fuzz::generate: triangle edge rays pass within rounding of the shared edge, and the union is hit", "[fuzz]") {
  const int fam = family_index(Primitive::triangle, "edge");
  int union_hit = 0, one_side = 0;
  for (std::uint64_t k = 0; k < 300; ++k) {
    TriangleCase c;
    generate(fam, 5, k, c);
    REQUIRE(c.count == 2);
    // The two triangles share the edge (a, b) of the first as (b, a) of the second.
    REQUIRE(c.tri[0].a == c.tri[1].b);
    REQUIRE(c.tri[0].b == c.tri[1].a);
    const d3 o = D(c.ray.o), d = D(c.ray.d), a = D(c.tri[0].a), b = D(c.tri[0].b);
    // Within a few float ULPs of the scale of the scene, relative to the distance travelled.
    const double scale = std::max({glm::length(a), glm::length(b), glm::length(o), 1.0});
    INFO("case " << k);
    REQUIRE(line_line_distance(o, d, a, b) < 64 * 0x1p-24 * scale);
    bool hit = false;
    for (int j = 0; j < 2; ++j) hit = hit || oracle::triangle(c.ray, c.tri[j]).hit();
    union_hit += hit;
    one_side += one_side_cosine(c) > 0.02;
  }
  // Seen from one side: the ray meets both triangles' fronts or both backs, at a cosine above
  // 0.02 (aimed at above 0.05 before the rounding to float).
  CHECK(one_side == 300);
  // Both triangles are seen with the same orientation, so the exact union is hit (nearly) always.
  REQUIRE(union_hit >= 297);
}

TEST_CASE("fuzz::generate: triangle vertex fans have 4..12 triangles around one vertex the ray aims at", "[fuzz]") {
  const int fam = family_index(Primitive::triangle, "vertex");
  int union_hit = 0, one_side = 0;
  bool saw4 = false, saw12 = false;
  for (std::uint64_t k = 0; k < 300; ++k) {
    TriangleCase c;
    generate(fam, 9, k, c);
    REQUIRE(c.count >= 4);
    REQUIRE(c.count <= 12);
    saw4 = saw4 || c.count == 4;
    saw12 = saw12 || c.count == 12;
    for (int j = 0; j < c.count; ++j) {
      REQUIRE(c.tri[j].a == c.tri[0].a);                       // the shared vertex
      REQUIRE(c.tri[j].c == c.tri[(j + 1) % c.count].b);       // closed: consecutive triangles share an edge
    }
    const d3 o = D(c.ray.o), d = D(c.ray.d), v = D(c.tri[0].a);
    const double scale = std::max({glm::length(v), glm::length(o), 1.0});
    INFO("case " << k);
    REQUIRE(line_distance(o, d, v) < 64 * 0x1p-24 * scale);
    bool hit = false;
    for (int j = 0; j < c.count; ++j) hit = hit || oracle::triangle(c.ray, c.tri[j]).hit();
    union_hit += hit;
    one_side += one_side_cosine(c) > 0.02;
  }
  // Seen from one side: every member's front (or every member's back) faces the ray, at a cosine
  // above 0.02 (aimed at above 0.05 before the rounding to float; a flattened fan at 1).
  CHECK(one_side == 300);
  REQUIRE(saw4);
  REQUIRE(saw12);
  REQUIRE(union_hit >= 297);
}

TEST_CASE("fuzz::generate: triangle far, grazing, sliver, selfhit and scale cases are what they say", "[fuzz]") {
  const Primitive P = Primitive::triangle;
  for (std::uint64_t k = 0; k < 300; ++k) {
    TriangleCase c;
    INFO("case " << k);
    generate(family_index(P, "far"), 3, k, c);
    const double dist = glm::length(D(c.tri[0].a));
    REQUIRE(dist > 900);
    REQUIRE(dist < 1.1e7);
    // Small, but at least ~2^7 float ULPs of its distance so the vertices stay apart.
    REQUIRE(glm::length(D(c.tri[0].b) - D(c.tri[0].a)) < 4 * std::max(1.0, dist * 0x1p-16));
    REQUIRE(c.tri[0].a != c.tri[0].b);

    generate(family_index(P, "grazing"), 3, k, c);
    {
      const d3 n = glm::normalize(glm::cross(D(c.tri[0].b) - D(c.tri[0].a), D(c.tri[0].c) - D(c.tri[0].a)));
      REQUIRE(std::abs(glm::dot(n, glm::normalize(D(c.ray.d)))) < 0.07);  // within ~4 degrees of the plane
    }

    generate(family_index(P, "sliver"), 3, k, c);
    {
      const d3 a = D(c.tri[0].a), b = D(c.tri[0].b), cc = D(c.tri[0].c);
      const double area2 = glm::length(glm::cross(b - a, cc - a));
      const double longest = std::max({glm::length(b - a), glm::length(cc - a), glm::length(cc - b)});
      REQUIRE(area2 < 0x1p-7 * longest * longest);  // a needle or a cap: tiny area for its size
    }

    generate(family_index(P, "selfhit"), 3, k, c);
    {
      const d3 a = D(c.tri[0].a), n = glm::normalize(glm::cross(D(c.tri[0].b) - a, D(c.tri[0].c) - a));
      REQUIRE(std::abs(glm::dot(D(c.ray.o) - a, n)) < 1e-6);  // the origin is on the plane, up to rounding
    }

    generate(family_index(P, "scale"), 3, k, c);
    {
      double m = 0;
      for (const auto& v : {c.tri[0].a, c.tri[0].b, c.tri[0].c})
        m = std::max({m, double(std::abs(v.x)), double(std::abs(v.y)), double(std::abs(v.z))});
      REQUIRE((m > 0x1p40 || m < 0x1p-40));
    }
  }
}

TEST_CASE("fuzz::generate: bits cases produce NaN, Inf, subnormals and signed zeros, and the oracle calls them invalid", "[fuzz]") {
  for (Primitive p : {Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch}) {
    const int fam = family_index(p, "bits");
    int nan = 0, inf = 0, sub = 0, negzero = 0, invalid = 0, nonfinite_cases = 0;
    for (std::uint64_t k = 0; k < 400; ++k) {
      io::CaseRow row;
      row.primitive = p;
      oracle::Answer a;
      switch (p) {
        case Primitive::triangle: { TriangleCase c; generate(fam, 1, k, c); fill_row(row, c); a = oracle::triangle(c.ray, c.tri[0]); break; }
        case Primitive::box: { BoxCase c; generate(fam, 1, k, c); fill_row(row, c); a = oracle::box(c.ray, c.box); break; }
        case Primitive::sphere: { SphereCase c; generate(fam, 1, k, c); fill_row(row, c); a = oracle::sphere(c.ray, c.sphere); break; }
        case Primitive::patch: { PatchCase c; generate(fam, 1, k, c); fill_row(row, c); a = oracle::patch(c.ray, c.patch); break; }
      }
      bool nonfinite = false;
      auto look = [&](float v, bool is_tmax) {
        if (std::isnan(v)) { ++nan; nonfinite = true; }
        else if (std::isinf(v)) { ++inf; if (!(is_tmax && v > 0)) nonfinite = true; }
        else if (v != 0 && std::fpclassify(v) == FP_SUBNORMAL) ++sub;
        else if (v == 0 && std::signbit(v)) ++negzero;
      };
      for (int i = 0; i < 8; ++i) look(row.ray[i], i == 7);
      for (int i = 0; i < io::shape_columns(p); ++i) look(row.shape[i], false);
      if (nonfinite) {
        ++nonfinite_cases;
        INFO(primitive_name(p) << " bits case " << k);
        REQUIRE(a.cls == oracle::Class::invalid);  // a non-finite input (other than tmax = +inf)
        invalid += 1;
      }
    }
    INFO(primitive_name(p));
    REQUIRE(nan > 20);
    REQUIRE(inf > 20);
    REQUIRE(sub > 20);
    REQUIRE(negzero > 5);
    REQUIRE(nonfinite_cases > 50);
    REQUIRE(nonfinite_cases < 400);  // and some finite cases with odd values too
  }
}

TEST_CASE("fuzz::generate: box, sphere and patch families are what they say", "[fuzz]") {
  for (std::uint64_t k = 0; k < 300; ++k) {
    INFO("case " << k);
    BoxCase b;
    generate(family_index(Primitive::box, "parallel"), 2, k, b);
    REQUIRE((b.ray.d.x == 0 || b.ray.d.y == 0 || b.ray.d.z == 0));
    generate(family_index(Primitive::box, "flat"), 2, k, b);
    REQUIRE((b.box.lo.x == b.box.hi.x || b.box.lo.y == b.box.hi.y || b.box.lo.z == b.box.hi.z));
    generate(family_index(Primitive::box, "edge"), 2, k, b);
    {
      // The ray passes within rounding of a point with at least two coordinates on box bounds.
      const d3 o = D(b.ray.o), d = D(b.ray.d);
      double best = 1e30;
      for (int axis = 0; axis < 3; ++axis)
        for (int s1 = 0; s1 < 2; ++s1)
          for (int s2 = 0; s2 < 2; ++s2) {
            const int i = (axis + 1) % 3, j = (axis + 2) % 3;
            d3 p0, p1;
            p0[axis] = b.box.lo[axis]; p1[axis] = b.box.hi[axis];
            p0[i] = p1[i] = s1 ? b.box.hi[i] : b.box.lo[i];
            p0[j] = p1[j] = s2 ? b.box.hi[j] : b.box.lo[j];
            best = std::min(best, line_line_distance(o, d, p0, p1));
          }
      REQUIRE(best < 1e-5);
    }
    generate(family_index(Primitive::box, "far"), 2, k, b);
    REQUIRE(glm::length(D(b.box.lo)) > 900);

    SphereCase s;
    generate(family_index(Primitive::sphere, "inside"), 2, k, s);
    REQUIRE(glm::length(D(s.ray.o) - D(s.sphere.c)) < double(s.sphere.r));
    generate(family_index(Primitive::sphere, "ground"), 2, k, s);
    REQUIRE(s.sphere.r >= 900.f);
    REQUIRE(D(s.ray.o).y >= 0.0);
    REQUIRE(s.sphere.c.y == -s.sphere.r);
    generate(family_index(Primitive::sphere, "grazing"), 2, k, s);
    {
      const double dist = line_distance(D(s.ray.o), D(s.ray.d), D(s.sphere.c));
      REQUIRE(std::abs(dist - double(s.sphere.r)) < 0.07 * double(s.sphere.r));  // near-tangent
    }
    generate(family_index(Primitive::sphere, "selfhit"), 2, k, s);
    REQUIRE(std::abs(glm::length(D(s.ray.o) - D(s.sphere.c)) - double(s.sphere.r)) < 1e-5 * std::max(1.0, double(s.sphere.r)) * 8);
    generate(family_index(Primitive::sphere, "far"), 2, k, s);
    REQUIRE(glm::length(D(s.sphere.c)) > 900);

    PatchCase p;
    generate(family_index(Primitive::patch, "planar"), 2, k, p);
    // Exactly planar: h11 - h10 == h01 - h00, in exact arithmetic (the heights are multiples of 2^-10).
    REQUIRE(double(p.patch.p11.z) - double(p.patch.p10.z) == double(p.patch.p01.z) - double(p.patch.p00.z));
    generate(family_index(Primitive::patch, "saddle"), 2, k, p);
    REQUIRE((p.patch.p00.z - p.patch.p10.z) * (p.patch.p11.z - p.patch.p01.z) > 0);  // opposite corners up
    generate(family_index(Primitive::patch, "far"), 2, k, p);
    REQUIRE(glm::length(D(p.patch.p00)) > 900);
    generate(family_index(Primitive::patch, "grazing"), 2, k, p);
    REQUIRE(std::abs(p.ray.d.z) < 0.07f);
    // Height-field cells: p00/p10 share y, p00/p01 share x.
    REQUIRE(p.patch.p00.y == p.patch.p10.y);
    REQUIRE(p.patch.p00.x == p.patch.p01.x);
    REQUIRE(p.patch.p10.x > p.patch.p00.x);
    REQUIRE(p.patch.p01.y > p.patch.p00.y);
  }
  // Sphere `inside` origins are uniform in the ball: an eighth of them (0.1254 with the 0.999
  // shrink) within half the radius of the centre.
  int inner = 0;
  for (std::uint64_t k = 0; k < 4000; ++k) {
    SphereCase s;
    generate(family_index(Primitive::sphere, "inside"), 2, k, s);
    inner += glm::length(D(s.ray.o) - D(s.sphere.c)) < 0.5 * double(s.sphere.r);
  }
  CHECK(inner > 430);  // 502 expected, sd 21
  CHECK(inner < 575);
  // Patch `edge` has vertical rays too.
  int vertical = 0;
  for (std::uint64_t k = 0; k < 300; ++k) {
    PatchCase p;
    generate(family_index(Primitive::patch, "edge"), 2, k, p);
    vertical += p.ray.d.x == 0 && p.ray.d.y == 0;
  }
  REQUIRE(vertical > 50);
}

TEST_CASE("fuzz::append_hex: the same text as printf %a, for floats and doubles", "[fuzz]") {
  Rng r(1, 2, 3);
  auto same = [](double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", x);
    std::string mine;
    append_hex(mine, x);
    INFO(buf);
    REQUIRE(mine == std::string(buf));
  };
  for (double x : {0.0, -0.0, 1.0, -1.5, 0x1p-149, 0x1.fffffep+127, 0x1p-1074, 3.0e-310, 1e300})
    same(x);
  for (int i = 0; i < 20000; ++i) {
    const float f = bits_float(r.bits32());
    if (std::isfinite(f)) same(double(f));
    const double d = bits_double(r.next());
    if (std::isfinite(d)) same(d);
  }
  std::string s;
  append_hex(s, std::nan(""));
  REQUIRE(s == "nan");
}
