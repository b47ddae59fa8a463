// The README's example: a ray against a triangle, then a shadow ray that leaves the hit point.
#include <cstdio>

#include "isect/hit_point.hpp"
#include "isect/offset.hpp"
#include "isect/triangle_watertight.hpp"

int main() {
  using namespace isect;
  const Triangle<float> tri{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  const Ray<float> eye{{0.1f, 0.2f, 3}, {0, 0, -1}, 0, HUGE_VALF};
  const TriangleHit<float> h = triangle::watertight(eye, tri);  // hit, t, barycentrics u, v
  if (!h.hit) return 1;
  // The hit point with a bound on its error, and a shadow ray that starts past that bound.
  const SurfacePoint<float> p = triangle_point(tri, h.u, h.v);
  const vec3<float> to_light = vec3<float>(2, 2, 5) - p.p;
  const Ray<float> shadow = secondary_ray(OffsetStrategy::rtg6, p, to_light, 0.f, 1.f);
  std::printf("t = %a, shadow ray from (%a, %a, %a) %s the triangle\n", h.t, shadow.o.x, shadow.o.y, shadow.o.z,
              triangle::watertight(shadow, tri).hit ? "re-hits" : "leaves");
  return triangle::watertight(shadow, tri).hit ? 1 : 0;
}
