// A tracer that links isect: every public header must compile as C++17, and every registered
// method must answer a plain hit through the middle of its shape.
#include <isect/batch8.hpp>  // not in isect.hpp: the batched kernels (here the portable backend)
#include <isect/isect.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

int main() {
  using namespace isect;
  static_assert(__cplusplus == 201703L, "the consumer test must compile as C++17");
  int failures = 0;
  const Ray<float> ray{{0.25f, 0.25f, -1.0f}, {0.0f, 0.0f, 1.0f}, 0.0f, 100.0f};
  const Triangle<float> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const auto& m : triangle_methods())
    if (!m.f32(ray, tri).hit || !m.f64(Ray<double>{{0.25, 0.25, -1}, {0, 0, 1}, 0, 100},
                                        Triangle<double>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).hit) {
      std::printf("triangle %s missed\n", m.info.name);
      ++failures;
    }
  const Box<float> box{{0, 0, 0}, {1, 1, 1}};
  for (const auto& m : box_methods())
    if (!m.f32(ray, box).hit) { std::printf("box %s missed\n", m.info.name); ++failures; }
  const Sphere<float> sph{{0.25f, 0.25f, 2.0f}, 0.5f};
  for (const auto& m : sphere_methods())
    if (!m.f32(ray, sph).hit) { std::printf("sphere %s missed\n", m.info.name); ++failures; }
  const Patch<float> patch{{0, 0, 0.5f}, {1, 0, 0.5f}, {0, 1, 0.5f}, {1, 1, 0.5f}};
  for (const auto& m : patch_methods())
    if (!m.f32(ray, patch).hit) { std::printf("patch %s missed\n", m.info.name); ++failures; }
  // The batched triangle kernels in both layouts: 8 rays against 8 triangles, one ray against 8.
  batch8::Rays8 rays8;
  batch8::Triangles8 tris8;
  for (int i = 0; i < 8; ++i) {
    batch8::set_lane(rays8, i, ray);
    batch8::set_lane(tris8, i, tri);
  }
  if (batch8::triangle::watertight(rays8, tris8).mask != 0xffu ||
      batch8::triangle::moller_trumbore(rays8, tris8).mask != 0xffu ||
      batch8::triangle::watertight(batch8::watertight_one_ray(ray), tris8).mask != 0xffu ||
      batch8::triangle::moller_trumbore(batch8::one_ray(ray), tris8).mask != 0xffu) {
    std::printf("batch8 triangle kernels missed (backend %s)\n", simd8::backend_name());
    ++failures;
  }
  // The BVH without the tracer: two triangles, the nearer one found through the rcp node test.
  {
    const Triangle<float> tris[2] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -0.5f}, {1, 0, -0.5f}, {0, 1, -0.5f}}};
    std::vector<bvh::PrimBounds> bounds(2);
    for (int i = 0; i < 2; ++i)
      for (int a = 0; a < 3; ++a) {
        const float v[3] = {tris[i].a[a], tris[i].b[a], tris[i].c[a]};
        bounds[std::size_t(i)].lo[a] = std::min({v[0], v[1], v[2]});
        bounds[std::size_t(i)].hi[a] = std::max({v[0], v[1], v[2]});
        bounds[std::size_t(i)].c[a] = 0.5 * (bounds[std::size_t(i)].lo[a] + bounds[std::size_t(i)].hi[a]);
      }
    std::vector<std::uint32_t> order;
    const auto tree = bvh::build<float, 4>(bounds, order);
    float tmax = ray.tmax;
    std::uint32_t best = 99;
    bvh::Counters c;
    bvh::closest(tree, bvh::RcpNodes<float, 4>(ray, tree), tmax, [&](std::uint32_t first, std::uint32_t count, float& t) {
      for (std::uint32_t i = first; i < first + count; ++i) {
        Ray<float> r = ray;
        r.tmax = t;
        const auto h = triangle::watertight(r, tris[order[i]]);
        if (h.hit && h.t < t) { t = h.t; best = order[i]; }
      }
    }, c);
    if (best != 1 || tmax != 0.5f) { std::printf("bvh: closest hit %u at t %g\n", best, double(tmax)); ++failures; }
  }
  const std::size_t n = triangle_methods().size() + box_methods().size() + sphere_methods().size() +
                        patch_methods().size();
  if (n < 14) { std::printf("only %zu methods registered\n", n); ++failures; }
  if (failures == 0) std::printf("consumer ok: %zu methods\n", n);
  return failures == 0 ? 0 : 1;
}
