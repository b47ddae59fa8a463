// Every registered triangle method, in both precisions, through the registry: the table itself,
// the textbook cases, well-formed answers on random input, and the hole counts on edge/vertex
// groups (an observation printed for every method; the kWatertight methods are held to zero, here and in
// triangle_watertight.cpp).
#include "triangle_common.hpp"

#include <cstring>
#include <string>

#include "isect/registry.hpp"
#include "isect/triangle_plane_t.hpp"

using namespace tri_test;

TEST_CASE("triangle_methods: exactly badouel, moller_trumbore, moller_trumbore_fma, segura_feito, segura_feito_accurate, watertight, watertight_accurate", "[triangle][registry]") {
  const auto methods = isect::triangle_methods();
  REQUIRE(methods.size() == 7);
  const std::string names[] = {"badouel",    "moller_trumbore",       "moller_trumbore_fma", "segura_feito",
                               "segura_feito_accurate", "watertight", "watertight_accurate"};
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& m = methods[i];
    INFO("row " << i);
    CHECK(m.info.name == names[i]);
    CHECK(m.info.primitive == isect::Primitive::triangle);
    CHECK(m.f32 != nullptr);
    CHECK(m.f64 != nullptr);
    CHECK(m.info.description != nullptr);
    CHECK(std::strlen(m.info.description) > 0);
    CHECK((m.info.contract & isect::kExactShape) != 0);
    CHECK((m.info.contract & isect::kNoNaN) != 0);
    CHECK(((m.info.contract & isect::kWatertight) != 0) == (names[i] == "watertight" || names[i] == "watertight_accurate"));
    CHECK(((m.info.contract & isect::kCertifiedT) != 0) == (names[i].find("_accurate") != std::string::npos));
    CHECK((m.info.contract & isect::kConservative) == 0);
    CHECK(methods.find(names[i]) == &m);
  }
  CHECK(methods.find("plucker") == nullptr);
  CHECK(isect::method_count(isect::Primitive::triangle) == 7);
}

TEST_CASE("triangle_methods: every method passes the textbook cases in float and double", "[triangle][registry]") {
  for (const auto& m : isect::triangle_methods()) {
    INFO("method " << m.info.name);
    straight_hit<float>(m.f32);
    straight_hit<double>(m.f64);
    misses<float>(m.f32);
    misses<double>(m.f64);
    behind_origin<float>(m.f32);
    behind_origin<double>(m.f64);
    tmax_clipping<float>(m.f32);
    tmax_clipping<double>(m.f64);
    tmin_clipping<float>(m.f32);
    tmin_clipping<double>(m.f64);
    parallel_ray<float>(m.f32);
    parallel_ray<double>(m.f64);
    degenerate_triangle<float>(m.f32);
    degenerate_triangle<double>(m.f64);
    nan_inf_inputs<float>(m.f32);
    nan_inf_inputs<double>(m.f64);
    zero_direction<float>(m.f32);
    zero_direction<double>(m.f64);
    non_unit_direction<float>(m.f32);
    non_unit_direction<double>(m.f64);
    both_windings<float>(m.f32);
    both_windings<double>(m.f64);
    axis_planes<float>(m.f32);
    axis_planes<double>(m.f64);
    closed_boundary<float>(m.f32);
    closed_boundary<double>(m.f64);
  }
}

TEST_CASE("triangle_methods: answers on random and extreme input are well formed (finite t in range)",
          "[triangle][registry]") {
  std::mt19937 g(0xA11u);
  for (int i = 0; i < 20000; ++i) {
    RandomCase c = random_case(g, -20, 20, std::uniform_int_distribution<int>(0, 40)(g));
    // Now and then an exactly degenerate triangle or an extreme tmin/tmax.
    if (i % 17 == 0) c.tri.c = c.tri.b;
    if (i % 19 == 0) c.ray.tmax = c.ray.tmin;
    for (const auto& m : isect::triangle_methods()) {
      INFO("method " << m.info.name << ", case " << i);
      const auto h32 = m.f32(c.ray, c.tri);
      const auto h64 = m.f64(widen(c.ray), widen(c.tri));
      check_well_formed(h32, c.ray);
      check_well_formed(h64, widen(c.ray));
    }
  }
}

TEST_CASE("triangle_methods: holes on rays through shared edges and vertices (counted observation)",
          "[triangle][registry][groups]") {
  const std::vector<Group> groups = seeded_groups(0x0B5E7u, 10000, 4000);
  for (const auto& m : isect::triangle_methods()) {
    const Leaks l32 = count_leaks<float>(m.f32, groups);
    const Leaks l64 = count_leaks<double>(m.f64, groups);
    WARN(m.info.name << ": holes in float " << l32.edge << " edge + " << l32.vertex << " vertex, in double "
                     << l64.edge << " + " << l64.vertex << " (of " << l32.groups << " groups)");
    if (m.info.contract & isect::kWatertight) {
      CHECK(l32.total() == 0);
      CHECK(l64.total() == 0);
    }
  }
}

TEST_CASE("plane_t_dw: a ray in the plane from a vertex is not certified, though its N is exactly 0", "[triangle][accurate]") {
  // o = a and d = b - a (exact), so N = (a - o).n = 0 with every term 0, and D = d.(e1 x e2) = 0
  // exactly, while the double-word D rounds to a non-zero value (~2^-106 of its magnitudes; found by
  // trying random triangles with the gate removed). The bound is then 0 (e = 0 at q = 0), and only
  // the gate "D's sign is known" keeps t = 0 uncertified (docs/bounds/accurate.md, "The gate";
  // mutant `plane_t_dw gate removed`).
  const float cases[][9] = {
      {0x1.5d2bcep-17f, -0x1.8612p-35f, -0x1.f17d56p-35f, -0x1.bab29ep-17f, 0x1.6281e6p-33f, -0x1.d7496cp-35f,
       0x1.5d2bd6p-17f, -0x1.bf1fecp-35f, 0x1.8865p-1f},
      {-0x1.71f098p-5f, 0x1.1fcac8p-2f, -0x1.d4872ep-39f, -0x1.04f65cp-3f, -0x1.07b3f4p+0f, -0x1.92aacp-38f,
       -0x1.6852d2p-5f, 0x1.1efafep-2f, -0x1.cda9d6p-4f},
      {0x1.d4fdacp-38f, -0x1.08d5bap-32f, 0x1.9d204ep-33f, 0x1.ce28ep-37f, -0x1.b835bcp-32f, 0x1.c0f5cep-32f,
       -0x1.4a7882p+0f, -0x1.b227c2p-6f, 0x1.fd1f9ep-26f},
      {-0x1.ea0f22p-37f, 0x1.d71d2cp-5f, -0x1.09ce32p-10f, -0x1.550c1p-36f, 0x1.c0dd02p-6f, -0x1.904f56p-11f,
       0x1.5cfb5ap+0f, 0x1.d71cb4p-5f, -0x1.01dc74p-10f},
  };
  for (const auto& x : cases) {
    const vec3<float> a{x[0], x[1], x[2]}, b{x[3], x[4], x[5]}, c{x[6], x[7], x[8]};
    const vec3<float> d = b - a;
    for (int i = 0; i < 3; ++i) REQUIRE(double(b[i]) - double(a[i]) == double(d[i]));  // D = 0 exactly
    const Ray<float> r{a, d, 0.f, HUGE_VALF};
    CHECK_FALSE(isect::triangle::plane_t_dw(r, Triangle<float>{a, b, c}).certified);
    const Ray<double> rd{vec3<double>(a), vec3<double>(d), 0.0, HUGE_VAL};
    const Triangle<double> td{vec3<double>(a), vec3<double>(b), vec3<double>(c)};
    CHECK_FALSE(isect::triangle::plane_t_dw(rd, td).certified);
  }
}
