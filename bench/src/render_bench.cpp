// `isect bench render`: our tracer vs Embree 3 on SPD balls' eye rays.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "isect/render.hpp"
#include "isect/render_bench.hpp"

namespace isect::render {
namespace {

struct EmbreeResult {
  double build_s = 0, trace_s = 0;
  std::uint64_t rays = 0, hits = 0;
};

// The eye rays of the image, one through each pixel centre (as `--aa none`), in float.
EmbreeResult run_embree(const Scene& sc, int W, int H, int threads) {
  EmbreeResult res;
  RTCDevice dev = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
  if (!dev) throw std::runtime_error("embree: rtcNewDevice failed");
  const auto t0 = std::chrono::steady_clock::now();
  RTCScene scene = rtcNewScene(dev);
  std::size_t nsph = 0;
  for (const Object& o : sc.objects) nsph += o.kind == ShapeKind::sphere;
  if (nsph) {
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    float* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), nsph));
    std::size_t k = 0;
    for (const Object& o : sc.objects)
      if (o.kind == ShapeKind::sphere) {
        v[4 * k] = float(o.center.x); v[4 * k + 1] = float(o.center.y); v[4 * k + 2] = float(o.center.z);
        v[4 * k + 3] = float(o.radius);
        ++k;
      }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  std::vector<float> tv;
  for (const Object& o : sc.objects)
    if (o.kind == ShapeKind::mesh)
      for (const dvec3& p : o.triangles) { tv.push_back(float(p.x)); tv.push_back(float(p.y)); tv.push_back(float(p.z)); }
  if (!tv.empty()) {
    const std::size_t nv = tv.size() / 3;
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    float* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    unsigned* ix = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nv / 3));
    for (std::size_t i = 0; i < tv.size(); ++i) v[i] = tv[i];
    for (std::size_t i = 0; i < nv; ++i) ix[i] = unsigned(i);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  const auto t1 = std::chrono::steady_clock::now();
  const CameraModel cam(sc.camera, W, H);
  std::vector<std::uint64_t> row_hits(std::size_t(H), 0);
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  tbb::task_arena arena(threads);
  const auto t2 = std::chrono::steady_clock::now();
  arena.execute([&] {
    tbb::parallel_for(0, H, [&](int y) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      std::uint64_t hits = 0;
      for (int x = 0; x < W; ++x) {
        dvec3 o, d;
        cam.ray(x + 0.5, y + 0.5, 0, 0, o, d);
        RTCRayHit rh{};
        rh.ray.org_x = float(o.x); rh.ray.org_y = float(o.y); rh.ray.org_z = float(o.z);
        rh.ray.dir_x = float(d.x); rh.ray.dir_y = float(d.y); rh.ray.dir_z = float(d.z);
        rh.ray.tnear = 0.f;
        rh.ray.tfar = INFINITY;
        rh.ray.mask = 0xffffffffu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
      row_hits[std::size_t(y)] = hits;
    });
  });
  const auto t3 = std::chrono::steady_clock::now();
  for (auto h : row_hits) res.hits += h;
  res.rays = std::uint64_t(W) * H;
  res.build_s = std::chrono::duration<double>(t1 - t0).count();
  res.trace_s = std::chrono::duration<double>(t3 - t2).count();
  rtcReleaseScene(scene);
  rtcReleaseDevice(dev);
  return res;
}

}  // namespace
}  // namespace isect::render

namespace isect {
using namespace isect::render;

int run_render_bench(const RenderBenchOptions& bo, std::ostream& out) {
  const Scene sc = builtin_scene("balls", bo.size_factor);
  std::size_t nsph = 0;
  for (const Object& o : sc.objects) nsph += o.kind == ShapeKind::sphere;
  RenderOptions o;
  o.width = bo.width;
  o.height = bo.height;
  o.threads = bo.threads;
  o.primary_only = true;
  o.aa = PixelSampling::none;
  // Best of five for every side, the sides interleaved (ours, ours with the registry's node test,
  // Embree, and again): the machine is shared, and a burst of load then hits all three alike. Ours
  // twice: the renderer's default (in f32 the BVH nodes through the render-internal 4-wide twin
  // slab_robust_rcp), which is the row compared with Embree, and the registry's slab_robust called
  // at every node, for reference.
  constexpr int kReps = 5;
  RenderResult def, reg;
  EmbreeResult eb;
  auto keep = [](RenderResult& best, RenderResult r, int i) {
    if (i == 0 || r.stats.t_trace < best.stats.t_trace) best = std::move(r);
  };
  for (int i = 0; i < kReps; ++i) {
    o.box = "";
    keep(def, isect::render::render(sc, o), i);
    o.box = "slab_robust";
    keep(reg, isect::render::render(sc, o), i);
    EmbreeResult e = run_embree(sc, bo.width, bo.height, bo.threads);
    if (i == 0 || e.trace_s < eb.trace_s) eb = e;
  }
  const double ours = double(def.stats.primary) / def.stats.t_trace;
  const double theirs = double(eb.rays) / eb.trace_s;
  const double ours_reg = double(reg.stats.primary) / reg.stats.t_trace;
  const double ratio = ours / theirs, ratio_reg = ours_reg / theirs;
  const double hit_diff = std::max(std::fabs(double(def.stats.primary_hits) - double(eb.hits)),
                                   std::fabs(double(reg.stats.primary_hits) - double(eb.hits))) /
                          double(eb.rays);
  const char* bvh = "4-wide BVH (binned SAH, binary tree collapsed), nearest child first";
  // Which node test the default row ran: the eye rays per form of slab_robust_rcp (float: four
  // children per SSE float instruction; double-folded / double-widening: two per SSE double one).
  auto forms = [](const RenderResult& r) {
    std::string f;
    for (const auto& [k, v] : r.stats.node_test_rays) f += (f.empty() ? "" : ", ") + k + " " + std::to_string(v);
    return f.empty() ? std::string("none (a registry routine at every node)") : f;
  };
  const std::string def_forms = forms(def);
  const std::string def_methods = def.methods + " node_test_rays: " + def_forms;
  char buf[4096];
  if (bo.format == "csv") {
    std::snprintf(buf, sizeof buf,
                  "tracer,methods,spheres,width,height,threads,rays,hits,build_s,trace_s,rays_per_s\n"
                  "isect,\"%s\",%zu,%d,%d,%d,%llu,%llu,%.6f,%.6f,%.0f\n"
                  "embree3,\"bvh+sphere_point\",%zu,%d,%d,%d,%llu,%llu,%.6f,%.6f,%.0f\n"
                  "isect,\"%s\",%zu,%d,%d,%d,%llu,%llu,%.6f,%.6f,%.0f\n",
                  def_methods.c_str(), nsph, bo.width, bo.height, bo.threads,
                  (unsigned long long)def.stats.primary, (unsigned long long)def.stats.primary_hits,
                  def.stats.t_build, def.stats.t_trace, ours, nsph, bo.width, bo.height, bo.threads,
                  (unsigned long long)eb.rays, (unsigned long long)eb.hits, eb.build_s, eb.trace_s, theirs,
                  reg.methods.c_str(), nsph, bo.width, bo.height, bo.threads, (unsigned long long)reg.stats.primary,
                  (unsigned long long)reg.stats.primary_hits, reg.stats.t_build, reg.stats.t_trace, ours_reg);
  } else if (bo.format == "json") {
    std::snprintf(buf, sizeof buf,
                  "{\"scene\": \"balls:%d\", \"spheres\": %zu, \"width\": %d, \"height\": %d, \"threads\": %d,\n"
                  " \"bvh\": \"%s\", \"node_test_rays\": \"%s\",\n"
                  " \"isect\": {\"methods\": \"%s\", \"rays\": %llu, \"hits\": %llu, \"build_s\": %.6f, "
                  "\"trace_s\": %.6f, \"rays_per_s\": %.0f},\n"
                  " \"embree3\": {\"rays\": %llu, \"hits\": %llu, \"build_s\": %.6f, \"trace_s\": %.6f, "
                  "\"rays_per_s\": %.0f},\n \"isect_slab_robust\": {\"methods\": \"%s\", \"hits\": %llu, "
                  "\"trace_s\": %.6f, \"rays_per_s\": %.0f},\n \"ratio\": %.4f, \"ratio_slab_robust\": %.4f}\n",
                  bo.size_factor, nsph, bo.width, bo.height, bo.threads, bvh, def_forms.c_str(), def.methods.c_str(),
                  (unsigned long long)def.stats.primary, (unsigned long long)def.stats.primary_hits,
                  def.stats.t_build, def.stats.t_trace, ours, (unsigned long long)eb.rays,
                  (unsigned long long)eb.hits, eb.build_s, eb.trace_s, theirs, reg.methods.c_str(),
                  (unsigned long long)reg.stats.primary_hits, reg.stats.t_trace, ours_reg, ratio, ratio_reg);
  } else {
    std::snprintf(buf, sizeof buf,
                  "SPD balls size factor %d (%zu spheres), %dx%d eye rays, %d threads, best of %d (interleaved)\n"
                  "isect: %s; default row's eye rays by node test form: %s\n\n"
                  "| tracer | methods | hits | build s | trace s | rays/s |\n"
                  "|---|---|---|---|---|---|\n"
                  "| isect (default) | %s | %llu | %.3f | %.3f | %.3g |\n"
                  "| embree3 | own BVH + sphere_point | %llu | %.3f | %.3f | %.3g |\n"
                  "| isect | %s | %llu | %.3f | %.3f | %.3g |\n\n"
                  "isect / embree = %.2f with the default node test (goal >= 0.5; wanted >= 0.6); %.2f with the registry's "
                  "slab_robust at every node\n",
                  bo.size_factor, nsph, bo.width, bo.height, bo.threads, kReps, bvh, def_forms.c_str(), def.methods.c_str(),
                  (unsigned long long)def.stats.primary_hits, def.stats.t_build, def.stats.t_trace, ours,
                  (unsigned long long)eb.hits, eb.build_s, eb.trace_s, theirs, reg.methods.c_str(),
                  (unsigned long long)reg.stats.primary_hits, reg.stats.t_build, reg.stats.t_trace, ours_reg, ratio,
                  ratio_reg);
  }
  out << buf;
  if (hit_diff > 1e-3) {
    out << "hit counts disagree on " << hit_diff * 100 << "% of the rays\n";
    return 1;
  }
  return 0;
}

}  // namespace isect
