// The scene in the run's precision: every object converted to T, its bounds for the BVH, the
// registry methods chosen by name, and the BVH built (Frame::g).
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/common.hpp>

#include "frame.hpp"
#include "isect/registry.hpp"

namespace isect::render::detail {

// The method named `asked`, or the first of `prefs` registered (else the first row).
template <class M> const M* pick(MethodList<M> list, const std::string& asked,
                                 std::initializer_list<const char*> prefs, const char* kind) {
  if (!asked.empty()) {
    if (const M* m = list.find(asked)) return m;
    std::string names;
    for (const M& m : list) names += std::string(names.empty() ? "" : ", ") + m.info.name;
    throw std::invalid_argument(std::string("unknown ") + kind + " method '" + asked + "' (registered: " +
                                (names.empty() ? "none" : names) + ")");
  }
  for (const char* p : prefs)
    if (const M* m = list.find(p)) return m;
  return list.size() ? &list[0] : nullptr;
}

template <class T, class F32, class F64> auto precision_fn(F32 a, F64 b) {
  if constexpr (sizeof(T) == 4) { (void)b; return a; } else { (void)a; return b; }
}

template <class T> void build_scene(Frame<T>& fr) {
  const Scene& sc = fr.sc;
  const RenderOptions& opt = fr.opt;
  bool has[kKinds] = {};
  Geometry<T>& g = fr.g;
  std::vector<bvh::PrimBounds> bp;
  const double t0 = sc.shutter_open, t1 = fr.plan.time ? sc.shutter_close : sc.shutter_open;
  auto cv = [](const dvec3& v) { return vec3<T>(T(v.x), T(v.y), T(v.z)); };
  auto back = [](const vec3<T>& v) { return dvec3(double(v.x), double(v.y), double(v.z)); };
  for (std::uint32_t oi = 0; oi < sc.objects.size(); ++oi) {
    const Object& o = sc.objects[oi];
    g.velocity.push_back(cv(o.velocity));
    g.moving.push_back(fr.plan.time && o.velocity != dvec3(0.0));
    const dvec3 m0 = o.velocity * t0, m1 = o.velocity * t1;
    auto add = [&](std::uint8_t kind, std::uint32_t index, dvec3 lo, dvec3 hi) {
      g.prims.push_back({kind, index, oi});
      has[kind] = true;
      bvh::PrimBounds b;
      const dvec3 l = glm::min(lo + m0, lo + m1), h = glm::max(hi + m0, hi + m1);
      for (int a = 0; a < 3; ++a) { b.lo[a] = l[a]; b.hi[a] = h[a]; b.c[a] = 0.5 * (l[a] + h[a]); }
      bp.push_back(b);
    };
    switch (o.kind) {
      case ShapeKind::sphere: {
        Sphere<T> s{cv(o.center), T(o.radius)};
        g.spheres.push_back(s);
        const dvec3 c = back(s.c);
        const double r = double(s.r) * (1 + 1e-6);  // a margin for the routines' rounding
        add(kSphere, std::uint32_t(g.spheres.size() - 1), c - dvec3(r), c + dvec3(r));
        break;
      }
      case ShapeKind::mesh: {
        const bool smooth = !o.normals.empty();
        if (smooth && o.normals.size() != o.triangles.size())
          throw std::invalid_argument("object '" + o.name + "': one vertex normal per triangle vertex expected");
        for (std::size_t i = 0; i + 2 < o.triangles.size(); i += 3) {
          Triangle<T> t{cv(o.triangles[i]), cv(o.triangles[i + 1]), cv(o.triangles[i + 2])};
          // Vertex normals by triangle index (the BVH keeps per-kind indices): shading only.
          fr.tri_normal.push_back(smooth ? std::int64_t(fr.vertex_normals.size()) : -1);
          if (smooth)
            for (int k = 0; k < 3; ++k) fr.vertex_normals.push_back(o.normals[i + k]);
          g.triangles.push_back(t);
          const dvec3 a = back(t.a), b = back(t.b), c = back(t.c);
          add(kTriangle, std::uint32_t(g.triangles.size() - 1), glm::min(a, glm::min(b, c)),
              glm::max(a, glm::max(b, c)));
        }
        break;
      }
      case ShapeKind::box: {
        Box<T> b{cv(o.lo), cv(o.hi)};
        g.boxes.push_back(b);
        add(kBoxPrim, std::uint32_t(g.boxes.size() - 1), back(b.lo), back(b.hi));
        break;
      }
      case ShapeKind::patch: {
        Patch<T> p{cv(o.patch[0]), cv(o.patch[1]), cv(o.patch[2]), cv(o.patch[3])};
        g.patches.push_back(p);
        dvec3 lo = back(p.p00), hi = lo;
        for (auto q : {p.p10, p.p01, p.p11}) { lo = glm::min(lo, back(q)); hi = glm::max(hi, back(q)); }
        add(kPatch, std::uint32_t(g.patches.size() - 1), lo, hi);
        break;
      }
      case ShapeKind::cone: {
        Cone<T> c{cv(o.center), cv(o.apex), T(o.radius), T(o.apex_radius)};
        if (!(c.r0 >= T(0) && c.r1 >= T(0) && c.r0 + c.r1 > T(0)) || c.base == c.apex)
          throw std::invalid_argument("object '" + o.name + "': degenerate cone");
        g.cones.push_back(c);
        // The box of the two end spheres contains the side (a margin for the rounding).
        const dvec3 b = back(c.base), a = back(c.apex);
        const double r0 = double(c.r0) * (1 + 1e-6), r1 = double(c.r1) * (1 + 1e-6);
        add(kCone, std::uint32_t(g.cones.size() - 1), glm::min(b - dvec3(r0), a - dvec3(r1)),
            glm::max(b + dvec3(r0), a + dvec3(r1)));
        break;
      }
      case ShapeKind::heightfield: {
        HField<T> f;
        f.hf.grid = {T(o.hf.x0), T(o.hf.y0), T(o.hf.sx), T(o.hf.sy), o.hf.nx, o.hf.ny};
        if (!valid_grid(f.hf.grid) || o.hf.h.size() != std::size_t(o.hf.nx + 1) * std::size_t(o.hf.ny + 1))
          throw std::invalid_argument("object '" + o.name + "': bad height-field grid");
        f.hf.h.reserve(o.hf.h.size());
        double zl = 1e300, zh = -1e300;
        for (double z : o.hf.h) { f.hf.h.push_back(T(z)); zl = std::min(zl, double(T(z))); zh = std::max(zh, double(T(z))); }
        f.zmin = T(zl); f.zmax = T(zh);
        const GridSpec<T>& gs = f.hf.grid;
        const dvec3 lo{double(gs.x0), double(gs.y0), zl};
        const dvec3 hi{double(gs.x0) + double(gs.nx) * double(gs.sx), double(gs.y0) + double(gs.ny) * double(gs.sy), zh};
        g.hfields.push_back(std::move(f));
        add(kHeightField, std::uint32_t(g.hfields.size() - 1), lo, hi);
        break;
      }
    }
  }
  // Methods by name from the registry.
  auto note = [&](const char* k, const std::string& n) {
    fr.methods += std::string(fr.methods.empty() ? "" : " ") + k + "=" + n;
    fr.method_name[std::string(k)] = n;
  };
  // BVH nodes: slab_robust_rcp (isect/box_slab_rcp.hpp), its form chosen per ray, unless --box
  // names another row: an rcp row forces that form (the node tests' entry is a lower bound, not a
  // hit distance: box primitives keep slab_robust), any other row is called per child at the nodes
  // and for box primitives.
  const std::string& box = opt.box;
  const bool rcp = box.empty() || box == "slab_robust_rcp_narrow" || box == "slab_robust_rcp_folded" ||
                   box == "slab_robust_rcp";
  g.node_test = box == "slab_robust_rcp_folded" ? NodeTest::rcp_folded
                : box == "slab_robust_rcp"      ? NodeTest::rcp_widening
                : rcp                           ? NodeTest::rcp
                                                : NodeTest::registry;
  if (const BoxMethod* m = pick(box_methods(), rcp ? std::string("slab_robust") : box, {"slab_robust", "slab"}, "box")) {
    g.m.box = precision_fn<T>(m->f32, m->f64);
    note("box", rcp ? std::string(box.empty() ? "slab_robust_rcp_narrow" : box) + "(nodes)+" + m->info.name + "(prims)"
                    : std::string(m->info.name));
  } else {
    throw std::invalid_argument("no box method registered");
  }
  if (has[kSphere]) {
    if (const SphereMethod* m = pick(sphere_methods(), opt.sphere, {"stable"}, "sphere")) {
      g.m.sphere = precision_fn<T>(m->f32, m->f64); note("sphere", m->info.name);
    } else {
      throw std::invalid_argument("no sphere method registered");
    }
  }
  if (has[kTriangle]) {
    const TriangleMethod* m = pick(triangle_methods(), opt.triangle, {"watertight"}, "triangle");
    if (!m) throw std::invalid_argument("no triangle method registered");
    g.m.triangle = precision_fn<T>(m->f32, m->f64); note("triangle", m->info.name);
  }
  // Patches: `bilinear` is a height-field method (z = bilinear(x, y)) that misses general patches
  // by contract, so without --patch general patches take `reshetov` and height-field cells
  // `bilinear`; --patch sets both.
  if (has[kPatch]) {
    const PatchMethod* m = pick(patch_methods(), opt.patch, {"reshetov", "bilinear"}, "patch");
    if (!m) throw std::invalid_argument("no patch method registered (the scene has patches)");
    g.m.patch = precision_fn<T>(m->f32, m->f64); note("patch", m->info.name);
  }
  if (has[kHeightField]) {
    const PatchMethod* m = pick(patch_methods(), opt.patch, {"bilinear"}, "patch");
    if (!m) throw std::invalid_argument("no patch method registered (the scene has height fields)");
    g.hf_method = precision_fn<T>(m->f32, m->f64); note("heightfield", m->info.name);
  }
  if (has[kCone]) note("cone", "analytic_f64");  // render-internal (cone.hpp): no registry family
  // Leaves: the batched one-ray kernels of the chosen methods (float runs), unless --leaves scalar.
  g.batched = sizeof(T) == 4 && !opt.scalar_leaves;
  if (g.batched) {
    if (has[kTriangle]) g.tri_kernel = triangle_kernel_of(fr.method_name["triangle"]);
    if (has[kSphere]) g.sph_kernel = sphere_kernel_of(fr.method_name["sphere"]);
    if (has[kPatch]) g.pat_kernel = patch_kernel_of(fr.method_name["patch"]);
  }
  std::string batched;
  if (g.tri_kernel != TriangleKernel::none) batched += "triangle";
  if (g.sph_kernel) batched += std::string(batched.empty() ? "" : ",") + "sphere";
  if (g.pat_kernel) batched += std::string(batched.empty() ? "" : ",") + "patch";
  g.batched = g.batched && !batched.empty();
  note("leaves", g.batched ? "batched(" + batched + ")" : std::string("scalar"));
  fr.methods += std::string(" precision=") + (sizeof(T) == 8 ? "f64" : "f32");
  if (opt.ray_log) {
    if (sizeof(T) != 4) throw std::invalid_argument("the ray log records f32 runs only");
    g.recorder = &fr.recorder;
  }
  g.build(bp);
  // A pinhole's eye rays all start at the camera's position (PixelSampler::camera_ray).
  if (!fr.cam.lens) g.set_eye(vec3<T>(T(fr.cam.cam.from.x), T(fr.cam.cam.from.y), T(fr.cam.cam.from.z)));
}

}  // namespace isect::render::detail
