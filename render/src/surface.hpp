// The surface at a hit: the hit point (by the offset strategy's rule), the geometric normal, the
// shading normal of smooth meshes, the material. One definition for the integrator and for the
// primary-only normal colour, so both see the same bits.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/geometric.hpp>

#include "cone.hpp"
#include "frame.hpp"
#include "isect/hit_point.hpp"
#include "isect/offset.hpp"
#include "isect/simd8.hpp"

namespace isect::render::detail {

template <class T> struct Surface {
  vec3<T> p;   // hit point (by the strategy's rule)
  vec3<T> n;   // unit geometric normal (outward for closed shapes, e1 x e2 for triangles)
  const Material* mat;
  std::uint8_t kind;
  bool convex;
  bool smooth = false;  // shade with `shading` (interpolated vertex normals), offset with n
  dvec3 shading{0.0};   // unit, on the side of n
  std::uint32_t prim = 0, object = 0, index = 0;  // BVH primitive, scene object, per-kind index
  int ci = 0, cj = 0;   // height field: the cell hit
  SurfacePoint<T> sp;   // the point and normal the offset strategy starts from (error-bound: with bounds)
  Ray<T> in{};          // the ray that hit the surface, and its hit (the artifact check's parent)
  PrimHit<T> hit{};
};

// The displacement of pr's object at `time` (zero unless it moves): the hit point in the
// object's own frame is (o - shift) + t d.
template <class T> vec3<T> shift_of(const Geometry<T>& g, const PrimRef& pr, T time) {
  return g.moving[pr.object] ? g.velocity[pr.object] * time : vec3<T>(T(0));
}

template <class T> vec3<T> patch_normal(const Patch<T>& p, T u, T v) {
  const vec3<T> du = (T(1) - v) * (p.p10 - p.p00) + v * (p.p11 - p.p01);
  const vec3<T> dv = (T(1) - u) * (p.p01 - p.p00) + u * (p.p11 - p.p10);
  vec3<T> n = glm::cross(du, dv);
  if (!(glm::dot(n, n) > T(0))) n = glm::cross(p.p11 - p.p00, p.p01 - p.p10);
  return n;
}

// The geometric normal at lo (the hit point in the primitive's frame) before its final
// normalisation (a sphere's is normalised once already: rtg6 re-projects with it).
template <class T> vec3<T> raw_normal(const Geometry<T>& g, const PrimRef& pr, const PrimHit<T>& h, const vec3<T>& lo) {
  switch (pr.kind) {
    case kSphere: return glm::normalize(lo - g.spheres[pr.index].c);
    case kTriangle: {
      const Triangle<T>& t = g.triangles[pr.index];
      return glm::cross(t.b - t.a, t.c - t.a);
    }
    case kBoxPrim: {
      const Box<T>& b = g.boxes[pr.index];
      T best = std::numeric_limits<T>::infinity();
      int axis = 0; bool hi = false;
      for (int a = 0; a < 3; ++a) {
        const T dl = std::fabs(lo[a] - b.lo[a]), dh = std::fabs(lo[a] - b.hi[a]);
        if (dl < best) { best = dl; axis = a; hi = false; }
        if (dh < best) { best = dh; axis = a; hi = true; }
      }
      vec3<T> n(T(0));
      n[axis] = hi ? T(1) : T(-1);
      return n;
    }
    case kPatch: return patch_normal(g.patches[pr.index], h.u, h.v);
    case kCone: return TV<T>(ConeFrame(g.cones[pr.index]).normal(D(lo)));
    case kHeightField: {
      const vec3<T> n = patch_normal(g.hfields[pr.index].cell(h.ci, h.cj), h.u, h.v);
      return n.z < T(0) ? -n : n;
    }
  }
  return vec3<T>(0, 0, 1);
}

template <class T> vec3<T> unit_normal(const vec3<T>& n) {
  const T len = glm::length(n);
  return len > T(0) ? n / len : vec3<T>(0, 0, 1);
}

// primary_only: the colour is the geometric normal facing the ray, nothing else of the surface:
// the normal alone, by surface()'s arithmetic (raw_normal, unit_normal), so the image is the
// same bits as through surface(). dn: the unit ray direction in double, as the integrator has it.
template <class T> dvec3 normal_colour(const Geometry<T>& g, const Ray<T>& r, const PrimHit<T>& h, const dvec3& dn, T time) {
  const PrimRef& pr = g.prims[h.prim];
  const vec3<T> lo = (r.o - shift_of(g, pr, time)) + h.t * r.d;
  // A sphere (the common case) inline: raw_normal's sphere expression, without the call.
  const vec3<T> n = pr.kind == kSphere ? glm::normalize(lo - g.spheres[pr.index].c) : raw_normal(g, pr, h, lo);
  const dvec3 ng = D(unit_normal(n));
  return 0.5 * ((glm::dot(ng, dn) < 0 ? ng : -ng) + dvec3(1.0));
}

// normal_colour() of the hits among n <= 8 (ray, hit) pairs, in out[k] where hits[k].hit (float
// runs): each lane's raw normal as normal_colour() takes it (a sphere's lo - c, before its
// normalisation; raw_normal() for the other kinds), then both normalisations, the facing test and
// the colour in the SIMD layer's lanes with glm's operations in glm's order (dot: (x x + y y) + z z;
// normalize: v * (1 / sqrt(dot)); length: sqrt(dot); v / len per component), each one IEEE
// operation per lane: the same bits as normal_colour(), lane by lane (tests/render/bvh.cpp). The
// square roots and divisions of eight pixels then share their instructions.
inline void normal_colours8(const Geometry<float>& g, const Ray<float>* rays, const PrimHit<float>* hits, int n,
                            float time, dvec3* out) {
  using namespace simd8;
  alignas(32) float vx[8], vy[8], vz[8], dx[8], dy[8], dz[8];
  unsigned sph = 0;
  for (int k = 0; k < 8; ++k) {
    vec3<float> v(0, 0, 1), d(0, 0, 1);
    if (k < n && hits[k].hit) {
      const Ray<float>& r = rays[k];
      const PrimRef& pr = g.prims[hits[k].prim];
      // shift_of's zero without its per-object lookup when nothing moves (the same subtraction).
      const vec3<float> shift = g.any_moving ? shift_of(g, pr, time) : vec3<float>(0.0f);
      const vec3<float> lo = (r.o - shift) + hits[k].t * r.d;
      if (pr.kind == kSphere) {
        v = lo - g.spheres[pr.index].c;
        sph |= 1u << k;
      } else if (pr.kind == kTriangle) {  // raw_normal's triangle expression, without the call
        const Triangle<float>& t = g.triangles[pr.index];
        v = glm::cross(t.b - t.a, t.c - t.a);
      } else {
        v = raw_normal(g, pr, hits[k], lo);
      }
      d = r.d;
    }
    vx[k] = v.x; vy[k] = v.y; vz[k] = v.z;
    dx[k] = d.x; dy[k] = d.y; dz[k] = d.z;
  }
  auto dot = [](auto x, auto y, auto z) { return (x * x + y * y) + z * z; };
  f8 x = load(vx), y = load(vy), z = load(vz);
  const f8 one = splat(1.0f);
  const f8 inv = one / sqrt(dot(x, y, z));  // a sphere's glm::normalize(lo - c)
  const m8 s = from_bits(sph);
  x = select(s, x, x * inv); y = select(s, y, y * inv); z = select(s, z, z * inv);
  const f8 len = sqrt(dot(x, y, z));  // unit_normal
  const m8 ok = len > splat(0.0f);
  x = select(ok, splat(0.0f), x / len); y = select(ok, splat(0.0f), y / len); z = select(ok, one, z / len);
  const d8 nx = to_double(x), ny = to_double(y), nz = to_double(z);
  d8 ex = to_double(load(dx)), ey = to_double(load(dy)), ez = to_double(load(dz));
  const d8 dinv = splatd(1.0) / sqrt(dot(ex, ey, ez));  // glm::normalize(D(r.d))
  ex = ex * dinv; ey = ey * dinv; ez = ez * dinv;
  const md8 front = ((nx * ex + ny * ey) + nz * ez) < splatd(0.0);
  const d8 half = splatd(0.5), done = splatd(1.0);
  alignas(32) double cx[8], cy[8], cz[8];
  auto put = [&](double* c, d8 a) {
    const d8 v = half * (select(front, -a, a) + done);
    store(c, v.lo);
    store(c + 4, v.hi);
  };
  put(cx, nx); put(cy, ny); put(cz, nz);
  for (int k = 0; k < n; ++k)
    if (hits[k].hit) out[k] = dvec3(cx[k], cy[k], cz[k]);
}

// error-bound's hit point with its bound (isect/hit_point.hpp), in the world frame: a moving
// primitive's point is shifted back, one more rounding (u |p_c|, doubled for the bound's own
// evaluation) in the bound.
template <class T>
SurfacePoint<T> error_bound_point(const Geometry<T>& g, const PrimRef& pr, const PrimHit<T>& h, const vec3<T>& lo,
                                  const vec3<T>& shift) {
  SurfacePoint<T> sp;
  switch (pr.kind) {
    case kSphere: sp = sphere_point(g.spheres[pr.index], lo); break;
    case kTriangle: sp = triangle_point(g.triangles[pr.index], h.u, h.v); break;
    case kBoxPrim: sp = box_point(g.boxes[pr.index], lo); break;
    case kPatch: sp = patch_point(g.patches[pr.index], h.u, h.v); break;
    case kHeightField: sp = patch_point(g.hfields[pr.index].cell(h.ci, h.cj), h.u, h.v); break;
    case kCone: {
      // Re-projected onto the side in double (cone.hpp), then rounded to T: half a ULP of T per
      // component, plus the double evaluation's error (far below it for float; for double runs a
      // few ULPs of the cone's coordinates). Curvature 1/(2 r) at the point's radius.
      const ConeFrame f(g.cones[pr.index]);
      const dvec3 q = f.project(D(lo));
      sp.p = TV<T>(q);
      sp.n = TV<T>(f.normal(q));
      const double scale = glm::length(f.b) + f.h + f.r0 + std::fabs(f.k) * f.h;
      for (int c = 0; c < 3; ++c)
        sp.p_error[c] = T(double(unit_roundoff<T>()) * 2 * std::fabs(q[c]) + 64 * double(unit_roundoff<double>()) * scale);
      sp.n_error = gamma<T>(4);
      const double rad = f.r0 + f.k * glm::dot(q - f.b, f.a);
      sp.curvature = rad > 0 ? T(1 / rad) : std::numeric_limits<T>::infinity();
      break;
    }
  }
  if (shift != vec3<T>(T(0))) {
    sp.p = sp.p + shift;
    for (int c = 0; c < 3; ++c) sp.p_error[c] = sp.p_error[c] * (T(1) + gamma<T>(2)) + gamma<T>(2) * std::fabs(sp.p[c]);
  }
  return sp;
}

template <class T> Surface<T> surface(const Frame<T>& fr, const Ray<T>& r, const PrimHit<T>& h, T time) {
  const Geometry<T>& g = fr.g;
  const PrimRef& pr = g.prims[h.prim];
  const Object& ob = fr.sc.objects[pr.object];
  Surface<T> s;
  s.mat = &fr.sc.materials[ob.material];
  s.kind = pr.kind;
  // The side of a cone bounds a convex solid (the frustum): outward rays cannot re-hit it.
  s.convex = pr.kind == kSphere || pr.kind == kBoxPrim || pr.kind == kCone;
  s.prim = h.prim; s.object = pr.object; s.index = pr.index;
  s.ci = h.ci; s.cj = h.cj;
  const vec3<T> shift = shift_of(g, pr, time);
  const vec3<T> lo = (r.o - shift) + h.t * r.d;  // o + t d in the object's frame
  s.in = r;
  s.hit = h;
  const Offset rule = origin_rule(fr.opt.offset);
  const bool interp = rule == Offset::rtg6;  // rtg6 wants the interpolated point
  auto bilerp = [](const Patch<T>& p, T u, T v) {
    return (T(1) - u) * (T(1) - v) * p.p00 + u * (T(1) - v) * p.p10 + (T(1) - u) * v * p.p01 + u * v * p.p11;
  };
  const vec3<T> n = raw_normal(g, pr, h, lo);
  vec3<T> p = lo;
  switch (pr.kind) {
    case kSphere: {
      const Sphere<T>& sp = g.spheres[pr.index];
      if (interp) p = sp.c + sp.r * n;  // the point re-projected onto the sphere
      break;
    }
    case kTriangle: {
      const Triangle<T>& t = g.triangles[pr.index];
      if (interp) p = (T(1) - h.u - h.v) * t.a + h.u * t.b + h.v * t.c;
      if (const std::int64_t vn = fr.tri_normal[pr.index]; vn >= 0) {
        // Phong shading normal: the vertex normals interpolated with the hit's barycentrics.
        const double u = double(h.u), v = double(h.v);
        const dvec3 sn = (1 - u - v) * fr.vertex_normals[std::size_t(vn)] + u * fr.vertex_normals[std::size_t(vn) + 1] +
                         v * fr.vertex_normals[std::size_t(vn) + 2];
        const double l = glm::length(sn);
        if (l > 0) { s.smooth = true; s.shading = sn / l; }
      }
      break;
    }
    case kBoxPrim: {
      const Box<T>& b = g.boxes[pr.index];
      const int axis = n.x != T(0) ? 0 : n.y != T(0) ? 1 : 2;  // raw_normal's face: +-1 on one axis
      if (interp) p[axis] = n[axis] > T(0) ? b.hi[axis] : b.lo[axis];  // snapped onto the face plane
      break;
    }
    case kPatch:
      if (interp) p = bilerp(g.patches[pr.index], h.u, h.v);
      break;
    case kCone:
      if (interp) p = TV<T>(ConeFrame(g.cones[pr.index]).project(D(lo)));  // re-projected onto the side
      break;
    case kHeightField:
      if (interp) p = bilerp(g.hfields[pr.index].cell(h.ci, h.cj), h.u, h.v);
      break;
  }
  s.n = unit_normal(n);
  s.p = p + shift;
  s.sp.p = s.p;
  s.sp.n = s.n;
  if (rule == Offset::error_bound) {
    s.sp = error_bound_point(g, pr, h, lo, shift);
    s.p = s.sp.p;
  }
  // The vertex normals may disagree with the winding: keep the shading normal on n's side.
  if (s.smooth && glm::dot(s.shading, D(s.n)) < 0) s.shading = -s.shading;
  return s;
}

}  // namespace isect::render::detail
