// Secondary rays leaving a surface by the run's offset strategy: the origin and tmin
// (isect/offset.hpp) and, for the skip-self strategies, what the traversal skips of the primitive
// left (isect/skip_self.hpp; cone.hpp for cones).
#pragma once

#include "isect/offset.hpp"
#include "isect/skip_self.hpp"
#include "surface.hpp"

namespace isect::render::detail {

template <class T> struct Spawned {
  Ray<T> ray;
  Skip<T> skip;  // prim == kNone unless the strategy skips the primitive left
};

// The skip of the surface s for the ray r (in the world frame; a moving primitive's own frame is
// the ray moved back by its displacement at `time`).
template <class T> Skip<T> self_skip_of(const Geometry<T>& g, const Surface<T>& s, const Ray<T>& r, T time) {
  Skip<T> k;
  k.prim = s.prim;
  Ray<T> q = r;
  if (g.moving[s.object]) q.o = q.o - g.velocity[s.object] * time;
  switch (s.kind) {
    case kTriangle: k.rule = self_skip(g.triangles[s.index], q); break;
    case kSphere: k.rule = self_skip(g.spheres[s.index], q); break;
    case kBoxPrim: k.rule = self_skip(g.boxes[s.index], q, s.n); break;
    case kPatch: k.rule = self_skip(g.patches[s.index], q); break;
    case kHeightField:
      k.rule = self_skip(g.hfields[s.index].cell(s.ci, s.cj), q);
      k.ci = s.ci;
      k.cj = s.cj;
      break;
    case kCone: k.rule = cone_self_skip(q, g.cones[s.index], D(s.n)); break;
  }
  return k;
}

template <class T>
Spawned<T> spawn(const Frame<T>& fr, const Surface<T>& s, const vec3<T>& dir, T tmax, T time) {
  Spawned<T> out;
  out.ray = secondary_ray<T>(fr.opt.offset, s.sp, dir, T(fr.opt.epsilon), tmax);
  if (skips_self(fr.opt.offset)) out.skip = self_skip_of(fr.g, s, out.ray, time);
  return out;
}

}  // namespace isect::render::detail
