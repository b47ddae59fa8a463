// The integrator: Whitted / Cook distribution ray tracing over Geometry<T>.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include <tbb/concurrent_hash_map.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <glm/geometric.hpp>

#include "geometry.hpp"
#include "isect/registry.hpp"
#include "isect/render.hpp"
#include "isect/offset.hpp"
#include "sampling.hpp"

namespace isect::render {

SceneError::SceneError(std::string f, std::size_t l, std::string fld, const std::string& msg)
    : std::runtime_error(f + (l ? ":" + std::to_string(l) : std::string()) + ": " +
                         (fld.empty() ? std::string() : "'" + fld + "': ") + msg),
      file(std::move(f)), field(std::move(fld)), line(l) {}

const char* name_of(PixelSampling s) {
  switch (s) {
    case PixelSampling::none: return "none";
    case PixelSampling::regular: return "regular";
    case PixelSampling::random: return "random";
    case PixelSampling::stratified: return "stratified";
    case PixelSampling::adaptive: return "adaptive";
    case PixelSampling::corners: return "corners";
  }
  return "?";
}
const char* name_of(LightSampling s) {
  switch (s) {
    case LightSampling::regular: return "regular";
    case LightSampling::random: return "random";
    case LightSampling::stratified: return "stratified";
  }
  return "?";
}
const char* name_of(Offset s) { return offset_strategy_name(s); }
template <class E, int N> static bool parse_enum(const std::string& s, E& out, const E (&all)[N]) {
  for (E e : all)
    if (s == name_of(e)) { out = e; return true; }
  return false;
}
bool parse(const std::string& s, PixelSampling& o) {
  const PixelSampling all[] = {PixelSampling::none, PixelSampling::regular, PixelSampling::random,
                               PixelSampling::stratified, PixelSampling::adaptive, PixelSampling::corners};
  return parse_enum(s, o, all);
}
bool parse(const std::string& s, LightSampling& o) {
  const LightSampling all[] = {LightSampling::regular, LightSampling::random, LightSampling::stratified};
  return parse_enum(s, o, all);
}
bool parse(const std::string& s, Offset& o) {
  const auto r = parse_offset_strategy(s);
  if (r) o = *r;
  return bool(r);
}

static bool scene_moves(const Scene& sc) {
  if (!(sc.shutter_close > sc.shutter_open)) return false;
  for (const Object& o : sc.objects)
    if (o.velocity != dvec3(0.0)) return true;
  return false;
}

EffectPlan plan_effects(const Scene& sc, const RenderOptions& opt) {
  EffectPlan p;
  p.lens = sc.camera.thin_lens && sc.camera.aperture > 0;
  p.time = scene_moves(sc);
  if (!opt.primary_only) {
    for (const Light& l : sc.lights)
      if (l.kind != LightKind::point) p.area_lights = true;
    for (const Material& m : sc.materials)
      if (m.kind == MaterialKind::phong && m.ks > 0) p.glossy = true;
  }
  switch (opt.aa) {
    case PixelSampling::none: case PixelSampling::corners: p.pixel_samples = 1; break;
    case PixelSampling::adaptive: p.pixel_samples = 4; break;  // the corners of the pixel
    default: p.pixel_samples = std::max(1, opt.spp);
  }
  return p;
}

CameraModel::CameraModel(const Camera& c, int width, int height) : cam(c), W(width), H(height) {
  const dvec3 f = c.at - c.from;
  const double flen = glm::length(f);
  if (!(flen > 0)) throw std::invalid_argument("camera: 'from' and 'at' coincide");
  fwd = f / flen;
  // The image's right is view x up. This is also the SPD's convention: its preview
  // (lib_create_view_matrix) maps right = up x view to screen x with a negative scale, and its
  // POV-Ray output writes `right -(up x view)`, so SPD images are not mirrored under it.
  right = glm::cross(fwd, c.up);
  if (!(glm::length(right) > 0)) throw std::invalid_argument("camera: 'up' is parallel to the view direction");
  right = glm::normalize(right);
  up = glm::cross(right, fwd);
  tan_half = std::tan(c.fov_deg * 3.14159265358979323846 / 360.0);
  // NFF's angle reaches the centres of the outer pixel rows, half a pixel inside the image edge.
  if (c.angle_at_pixel_centres && height > 1) tan_half *= double(height) / double(height - 1);
  aspect = double(W) / double(H);
  focus = c.focus_distance > 0 ? c.focus_distance : flen;
  lens = c.thin_lens && c.aperture > 0;
}

void CameraModel::ray(double px, double py, double lx, double ly, dvec3& o, dvec3& d) const {
  const double sx = (2 * px / W - 1) * tan_half * aspect;
  const double sy = (1 - 2 * py / H) * tan_half;
  const dvec3 dir = fwd + sx * right + sy * up;
  o = cam.from;
  d = dir;
  if (lens) {
    // dir has a unit component along fwd, so focus * dir lies on the focal plane: every lens
    // point of one image position aims at that same point.
    const dvec3 focal = cam.from + focus * dir;
    o = cam.from + cam.aperture * (lx * right + ly * up);
    d = focal - o;
  }
}

namespace {
using namespace detail;

int image_width(const Scene& sc, const RenderOptions& opt) {
  return opt.width > 0 ? opt.width : (sc.width > 0 ? sc.width : 256);
}
int image_height(const Scene& sc, const RenderOptions& opt) {
  if (opt.height > 0) return opt.height;
  if (opt.width > 0) return sc.width > 0 && sc.height > 0 ? std::max(1, int(std::lround(double(opt.width) * sc.height / sc.width))) : opt.width;
  return sc.height > 0 ? sc.height : 256;
}

long peak_rss_kb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

// Per-thread statistics (integer sums: independent of the schedule).
struct ThreadStats {
  Counters c;
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0, glossy = 0, primary_hits = 0;
  std::uint64_t pixel_samples = 0, lens_samples = 0, time_samples = 0, light_samples = 0, glossy_samples = 0;
};
// Per-pixel map counters. Atomic: a sample shared between pixels (adaptive lattice points) is
// credited to one pixel by a fixed rule while another pixel's task may be writing its counters.
struct PixelMaps {
  std::atomic<std::uint64_t> sec{0}, self{0}, sh{0}, acne{0};
};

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

template <class T> class Tracer {
 public:
  Tracer(const Scene& sc, const RenderOptions& opt)
      : sc_(sc), opt_(opt), plan_(plan_effects(sc, opt)), W_(image_width(sc, opt)), H_(image_height(sc, opt)),
        cam_(sc.camera, W_, H_) {
    max_depth_ = opt.max_depth > 0 ? opt.max_depth : sc.max_depth;
  }

  void build(RenderResult& res) {
    bool has[kKinds] = {};
    Geometry<T>& g = g_;
    std::vector<typename Geometry<T>::BuildPrim> bp;
    const double t0 = sc_.shutter_open, t1 = plan_.time ? sc_.shutter_close : sc_.shutter_open;
    auto cv = [](const dvec3& v) { return vec3<T>(T(v.x), T(v.y), T(v.z)); };
    auto back = [](const vec3<T>& v) { return dvec3(double(v.x), double(v.y), double(v.z)); };
    for (std::uint32_t oi = 0; oi < sc_.objects.size(); ++oi) {
      const Object& o = sc_.objects[oi];
      g.velocity.push_back(cv(o.velocity));
      g.moving.push_back(plan_.time && o.velocity != dvec3(0.0));
      const dvec3 m0 = o.velocity * t0, m1 = o.velocity * t1;
      auto add = [&](std::uint8_t kind, std::uint32_t index, dvec3 lo, dvec3 hi) {
        g.prims.push_back({kind, index, oi});
        has[kind] = true;
        typename Geometry<T>::BuildPrim b;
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
            tri_normal_.push_back(smooth ? std::int64_t(vertex_normals_.size()) : -1);
            if (smooth)
              for (int k = 0; k < 3; ++k) vertex_normals_.push_back(o.normals[i + k]);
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
    std::string methods;
    auto note = [&](const char* k, const std::string& n) {
      methods += std::string(methods.empty() ? "" : " ") + k + "=" + n;
      method_name_[std::string(k)] = n;
    };
    // f32 default: BVH nodes through slab_robust's render-internal twin (bvh4.hpp, same guarantee);
    // --box slab_robust puts the registry's routine at the nodes.
    const bool rcp = opt_.box == "slab_robust_rcp" || (opt_.box.empty() && sizeof(T) == 4);
    if (rcp && sizeof(T) != 4) throw std::invalid_argument("box method slab_robust_rcp is float-only (--precision f32)");
    if (const BoxMethod* m = pick(box_methods(), rcp ? std::string("slab_robust") : opt_.box, {"slab_robust", "slab"}, "box")) {
      g.m.box = fn(m->f32, m->f64);
      g.rcp_nodes = rcp;
      // With rcp the BVH nodes use the render-internal twin; box primitives keep slab_robust.
      note("box", rcp ? std::string("slab_robust_rcp(nodes)+slab_robust(prims)") : std::string(m->info.name));
    } else {
      throw std::invalid_argument("no box method registered");
    }
    if (has[kSphere]) {
      if (const SphereMethod* m = pick(sphere_methods(), opt_.sphere, {"stable"}, "sphere")) {
        g.m.sphere = fn(m->f32, m->f64); note("sphere", m->info.name);
      } else {
        throw std::invalid_argument("no sphere method registered");
      }
    }
    if (has[kTriangle]) {
      const TriangleMethod* m = pick(triangle_methods(), opt_.triangle, {"watertight"}, "triangle");
      if (!m) throw std::invalid_argument("no triangle method registered");
      g.m.triangle = fn(m->f32, m->f64); note("triangle", m->info.name);
    }
    // Patches: `bilinear` is a height-field method (z = bilinear(x, y)) that misses general patches
    // by contract, so without --patch general patches take `reshetov` and height-field cells
    // `bilinear`; --patch sets both.
    if (has[kPatch]) {
      const PatchMethod* m = pick(patch_methods(), opt_.patch, {"reshetov", "bilinear"}, "patch");
      if (!m) throw std::invalid_argument("no patch method registered (the scene has patches)");
      g.m.patch = fn(m->f32, m->f64); note("patch", m->info.name);
    }
    if (has[kHeightField]) {
      const PatchMethod* m = pick(patch_methods(), opt_.patch, {"bilinear"}, "patch");
      if (!m) throw std::invalid_argument("no patch method registered (the scene has height fields)");
      hf_method_ = fn(m->f32, m->f64); note("heightfield", m->info.name);
      Geometry<T>::hf_method = hf_method_;
    }
    if (has[kCone]) note("cone", "analytic_f64");  // render-internal (cone.hpp): no registry family
    methods += std::string(" precision=") + (sizeof(T) == 8 ? "f64" : "f32");
    res.methods = methods;
    g.build(bp);
  }

  void run(RenderResult& res) {
    const int W = W_, H = H_;
    res.width = W; res.height = H; res.plan = plan_;
    res.notes = sc_.notes;
    res.rgb.assign(std::size_t(W) * H * 3, 0.f);
    res.spp.assign(std::size_t(W) * H, 0.f);
    std::vector<PixelMaps> maps(opt_.maps ? std::size_t(W) * H : 0);
    maps_ = maps.empty() ? nullptr : maps.data();
    tbb::enumerable_thread_specific<ThreadStats> tls;
    const int ts = std::max(4, opt_.tile);
    const int tx = (W + ts - 1) / ts, ty = (H + ts - 1) / ts;
    const bool corners = opt_.aa == PixelSampling::corners, adaptive = opt_.aa == PixelSampling::adaptive;
    // corners and adaptive: first the (W+1)(H+1) pixel-corner samples, each traced once and shared
    // by the up to four pixels that touch it (one task per corner row); then corners averages them
    // and adaptive refines the pixels (tiles), reusing the corners and sharing the refinements on
    // pixel edges between the two pixels of the edge (shared_).
    G_ = adaptive ? 1 << std::clamp(opt_.adaptive_depth, 0, 8) : 1;
    const bool lattice = corners || adaptive;
    const int corner_tasks = lattice ? H : 0, tile_tasks = corners ? 0 : tx * ty;
    const int ntiles = corner_tasks + tile_tasks;
    corner_grid_.assign(lattice ? std::size_t(W + 1) * (H + 1) : 0, dvec3(0.0));
    shared_.clear();
    std::atomic<int> done{0};
    std::atomic<bool> stopped{false};
    std::mutex io;
    int last_pct = -1, last_done = 0;
    const auto start = std::chrono::steady_clock::now();
    const bool tty = isatty(2);

    auto progress = [&] {
      ++done;
      if (!opt_.progress) return;
      std::lock_guard<std::mutex> lk(io);
      // The count is read under the lock, so lines come out in order: a thread that finished
      // earlier but reached the printer later has nothing newer to say (no stale line after 100%).
      const int d = done.load();
      if (d <= last_done) return;
      last_done = d;
      const int pct = int(100.0 * d / ntiles);
      const int step = tty ? 1 : 10;
      if (pct / step == last_pct / step && d != ntiles) return;
      last_pct = pct;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = d ? el * (ntiles - d) / d : 0;
      if (tty) {
        char bar[41];
        const int f = pct * 40 / 100;
        for (int i = 0; i < 40; ++i) bar[i] = i < f ? '#' : '.';
        bar[40] = 0;
        std::fprintf(stderr, "\r[%s] %3d%% %6.1fs ETA %6.1fs", bar, pct, el, eta);
        if (d == ntiles) std::fprintf(stderr, "\n");
      } else {
        std::fprintf(stderr, "render: %3d%% (%d/%d) elapsed %.1fs ETA %.1fs\n", pct, d, ntiles, el, eta);
      }
    };
    std::atomic<int> started{0};
    auto cancelled = [&] {
      const bool limit = opt_.stop_after_tasks >= 0 && started.fetch_add(1) >= opt_.stop_after_tasks;
      if (limit || stopped.load(std::memory_order_relaxed) || (opt_.cancel && opt_.cancel->load())) {
        stopped = true;
        return true;
      }
      return false;
    };

    std::vector<char> corner_row_done(lattice ? std::size_t(H) + 1 : 0, 0);
    std::vector<char> tile_done(std::size_t(tile_tasks), 0);
    auto corner_row = [&](int row) {
      if (cancelled()) return;
      ThreadStats& st = tls.local();
      // Rows H-1 and H go to one task: both are credited to pixel row H-1 in the maps.
      for (int j = row; j <= (row == H - 1 ? H : row); ++j) {
        for (int i = 0; i <= W; ++i)
          corner_grid_[std::size_t(j) * (W + 1) + i] = lattice_sample(i * G_, j * G_, st);
        corner_row_done[std::size_t(j)] = 1;  // one task per row: no two tasks write one element
      }
      progress();
    };
    // Eye rays through pixel centres, primary_only, no lens or time samples: the tile's hits first,
    // then their colours (see primary_tile).
    const bool flat_tiles = opt_.primary_only && opt_.aa == PixelSampling::none && !plan_.lens && !plan_.time;
    auto tile_body = [&](int tile) {
      if (cancelled()) return;
      ThreadStats& st = tls.local();
      const int x0 = (tile % tx) * ts, y0 = (tile / tx) * ts;
      tile_done[std::size_t(tile)] = 1;  // set before the work: only read after an uncancelled task ran
      if (flat_tiles) {
        primary_tile(x0, y0, std::min(W, x0 + ts), std::min(H, y0 + ts), res, st);
        progress();
        return;
      }
      for (int y = y0; y < std::min(H, y0 + ts); ++y)
        for (int x = x0; x < std::min(W, x0 + ts); ++x) {
          const std::size_t pi = std::size_t(y) * W + x;
          int n = 0;
          const dvec3 c = adaptive ? adaptive_pixel(x, y, st, n) : pixel(x, y, pi, st, maps_ ? &maps_[pi] : nullptr, n);
          res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
          res.spp[pi] = float(n);
        }
      progress();
    };
    const int threads = opt_.threads > 0 ? opt_.threads : tbb::this_task_arena::max_concurrency();
    // Allow `threads` even above TBB's default worker limit (hardware threads).
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                           std::max<std::size_t>(std::size_t(threads), tbb::global_control::active_value(
                                                                            tbb::global_control::max_allowed_parallelism)));
    tbb::task_arena arena(threads);
    arena.execute([&] {
      if (corner_tasks) tbb::parallel_for(0, corner_tasks, [&](int t) { corner_row(t); });
      // Refinement needs every corner; after a cancelled corner pass the loop below fills in what it can.
      if (tile_tasks && !stopped) tbb::parallel_for(0, tile_tasks, [&](int t) { tile_body(t); });
    });
    if (lattice) {
      // corners: every pixel is the mean of its four corners. adaptive, interrupted: a pixel its
      // tile did not reach, whose four corners were traced, gets that mean too (the unrefined
      // estimate), so a Ctrl-C in the corner pass still writes the rows it finished. spp 1: the
      // pixel's share of the (W+1)(H+1) corner rays.
      for (int y = 0; y < H; ++y) {
        if (!corner_row_done[std::size_t(y)] || !corner_row_done[std::size_t(y) + 1]) continue;
        for (int x = 0; x < W; ++x) {
          if (adaptive && tile_done[std::size_t((y / ts) * tx + x / ts)]) continue;
          auto at = [&](int i, int j) { return corner_grid_[std::size_t(j) * (W + 1) + i]; };
          const dvec3 c = 0.25 * (at(x, y) + at(x + 1, y) + at(x, y + 1) + at(x + 1, y + 1));
          const std::size_t pi = std::size_t(y) * W + x;
          res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
          res.spp[pi] = 1.f;
        }
      }
    }
    corner_grid_.clear();
    shared_.clear();
    maps_ = nullptr;
    RenderStats& s = res.stats;
    s.interrupted = stopped;
    for (const ThreadStats& t : tls) {
      s.primary += t.primary; s.shadow += t.shadow; s.reflection += t.reflection;
      s.refraction += t.refraction; s.glossy += t.glossy; s.primary_hits += t.primary_hits;
      s.pixel_samples += t.pixel_samples; s.lens_samples += t.lens_samples; s.time_samples += t.time_samples;
      s.light_samples += t.light_samples; s.glossy_samples += t.glossy_samples;
      s.bvh_nodes += t.c.nodes;
      static const char* forms[3] = {"float", "double-folded", "double-widening"};
      for (int f = 0; f < 3; ++f)
        if (t.c.rcp_form[f]) s.node_test_rays[forms[f]] += t.c.rcp_form[f];
      // Height-field cells are counted under both kHeightField and kPatch by the traversal; the
      // general patches are the difference (their method may differ from the cells').
      const std::uint64_t counts[kKinds] = {t.c.tests[kSphere], t.c.tests[kTriangle], t.c.tests[kBoxPrim],
                                            t.c.tests[kPatch] - t.c.tests[kHeightField], t.c.tests[kHeightField],
                                            t.c.tests[kCone]};
      static const char* kinds[kKinds] = {"sphere", "triangle", "box", "patch", "heightfield-cells", "cone"};
      static const char* method_key[kKinds] = {"sphere", "triangle", "box", "patch", "heightfield", "cone"};
      for (int k = 0; k < kKinds; ++k) {
        if (!counts[k]) continue;
        const auto it = method_name_.find(method_key[k]);
        s.tests[std::string(kinds[k]) + (it != method_name_.end() ? "/" + it->second : std::string())] += counts[k];
      }
      s.tests["bvh-box/" + method_name_["box"]] += t.c.box_tests;
    }
    if (!maps.empty()) {
      res.self_hit_rate.assign(maps.size(), 0.f);
      res.acne_rate.assign(maps.size(), 0.f);
      for (std::size_t i = 0; i < maps.size(); ++i) {
        const std::uint64_t sec = maps[i].sec, self = maps[i].self, sh = maps[i].sh, acne = maps[i].acne;
        s.secondary_checked += sec; s.self_hits += self;
        s.shadow_checked += sh; s.acne += acne;
        if (sec) res.self_hit_rate[i] = float(double(self) / double(sec));
        if (sh) res.acne_rate[i] = float(double(acne) / double(sh));
      }
    }
  }

  Ray<T> camera_ray(double px, double py, double lx, double ly) const {
    dvec3 o, d;
    cam_.ray(px, py, lx, ly, o, d);
    return {vec3<T>(T(o.x), T(o.y), T(o.z)), vec3<T>(T(d.x), T(d.y), T(d.z)), T(0),
            std::numeric_limits<T>::infinity()};
  }

 private:
  template <class F32, class F64> static auto fn(F32 a, F64 b) {
    if constexpr (sizeof(T) == 4) { (void)b; return a; } else { (void)a; return b; }
  }

  // One eye sample at image position (px, py). `sample` keys the streams, (s, n) places the lens
  // and time samples in their strata (n = 0: unstratified).
  dvec3 eye_sample(double px, double py, std::uint64_t pixel, std::uint64_t sample, int n, ThreadStats& st,
                   PixelMaps* pm, const std::vector<int>* lens_perm = nullptr,
                   const std::vector<int>* time_perm = nullptr, int s = 0) {
    double lx = 0, ly = 0, tau = sc_.shutter_open;
    if (plan_.lens) {
      Stream ls(opt_.seed, pixel, sample, kLens);
      double u, v;
      if (lens_perm) square_sample(Pattern::stratified, (*lens_perm)[s], n, ls, u, v);
      else { u = ls.next(); v = ls.next(); }
      concentric_disc(u, v, lx, ly);
      ++st.lens_samples;
    }
    if (plan_.time) {
      Stream tsm(opt_.seed, pixel, sample, kTime);
      const double xi = tsm.next();
      const double f = time_perm ? ((*time_perm)[s] + xi) / n : xi;
      tau = sc_.shutter_open + f * (sc_.shutter_close - sc_.shutter_open);
      ++st.time_samples;
    }
    ++st.pixel_samples;
    ++st.primary;
    Ctx cx{pixel, sample, T(tau), pm};
    if (opt_.primary_only && !plan_.area_lights) return primary_radiance(camera_ray(px, py, lx, ly), cx, st);
    return radiance(camera_ray(px, py, lx, ly), 1, 1, cx, st, nullptr, false, true);
  }

  static double contrast(const dvec3& a, const dvec3& b) {
    double c = 0;
    for (int k = 0; k < 3; ++k) {
      const double s = a[k] + b[k];
      if (s > 0) c = std::max(c, std::fabs(a[k] - b[k]) / s);
    }
    return c;
  }

  dvec3 pixel(int x, int y, std::size_t pi, ThreadStats& st, PixelMaps* pm, int& rays) {
    const std::uint64_t before = st.primary;
    dvec3 sum(0.0);
    Pattern pat = Pattern::stratified;
    switch (opt_.aa) {
      case PixelSampling::none:
        sum = eye_sample(x + 0.5, y + 0.5, pi, 0, 1, st, pm);
        break;
      case PixelSampling::adaptive: break;  // adaptive_pixel()
      case PixelSampling::regular: pat = Pattern::regular; [[fallthrough]];
      case PixelSampling::random:
        if (opt_.aa == PixelSampling::random) pat = Pattern::random;
        [[fallthrough]];
      case PixelSampling::stratified: {
        const int n = std::max(1, opt_.spp);
        std::vector<int> lp, tp;
        if (plan_.lens) lp = permutation(n, Stream(opt_.seed, pi, 0, kLensPerm));
        if (plan_.time) tp = permutation(n, Stream(opt_.seed, pi, 0, kTimePerm));
        for (int s = 0; s < n; ++s) {
          Stream ps(opt_.seed, pi, std::uint64_t(s), kPixel);
          double u, v;
          square_sample(pat, s, n, ps, u, v);
          sum += eye_sample(x + u, y + v, pi, std::uint64_t(s), n, st, pm, plan_.lens ? &lp : nullptr,
                            plan_.time ? &tp : nullptr, s);
        }
        sum /= double(n);
        break;
      }
      case PixelSampling::corners: break;  // handled in run()
    }
    rays = int(st.primary - before);
    return sum;
  }

  // The sample at global lattice point (X, Y) (image position (X/G, Y/G)): its streams are keyed by
  // the point, not by a pixel, so every pixel that uses it sees the same value whoever traces it.
  // Its map counters go to the pixel (X/G, Y/G) clamped to the image.
  dvec3 lattice_sample(int X, int Y, ThreadStats& st) {
    const int G = G_;
    const std::uint64_t key = std::uint64_t(Y) * std::uint64_t(std::int64_t(W_) * G + 1) + std::uint64_t(X);
    PixelMaps* pm = maps_ ? &maps_[std::size_t(std::min(Y / G, H_ - 1)) * W_ + std::min(X / G, W_ - 1)] : nullptr;
    return eye_sample(double(X) / G, double(Y) / G, key, 0, 1, st, pm);
  }
  // A refinement on a pixel edge, traced once for the two pixels of the edge: the first to ask
  // traces it under the entry's lock, the other waits and reuses it.
  dvec3 shared_sample(int X, int Y, ThreadStats& st) {
    const std::uint64_t key = std::uint64_t(Y) * std::uint64_t(std::int64_t(W_) * G_ + 1) + std::uint64_t(X);
    typename SharedMap::accessor acc;
    if (shared_.insert(acc, key)) acc->second = lattice_sample(X, Y, st);
    return acc->second;
  }

  // Whitted/Mitchell adaptive supersampling: start from the pixel's four corners (shared with the
  // neighbours); a square whose corners differ by more than the contrast threshold is split in four
  // (centre + edge midpoints), to the depth limit; each leaf square contributes the mean of its
  // corners times its area. Samples sit on a global (W*2^depth+1) x (H*2^depth+1) lattice; each
  // point is traced once: corners in the corner pass, edge refinements through shared_, interior
  // ones here. `rays` = the distinct samples the pixel's estimate uses.
  dvec3 adaptive_pixel(int x, int y, ThreadStats& st, int& rays) {
    const int G = G_;
    std::vector<dvec3> memo(std::size_t(G + 1) * (G + 1));
    std::vector<char> have(memo.size(), 0);
    auto at = [&](int i, int j) -> const dvec3& {
      const std::size_t k = std::size_t(j) * (G + 1) + i;
      if (!have[k]) {
        const int X = x * G + i, Y = y * G + j;
        const bool ei = i == 0 || i == G, ej = j == 0 || j == G;
        if (ei && ej) memo[k] = corner_grid_[std::size_t(Y / G) * (W_ + 1) + X / G];
        else if (ei || ej) memo[k] = shared_sample(X, Y, st);
        else memo[k] = lattice_sample(X, Y, st);
        have[k] = 1;
      }
      return memo[k];
    };
    auto rec = [&](auto& self, int i, int j, int size) -> dvec3 {
      const dvec3 a = at(i, j), b = at(i + size, j), c = at(i, j + size), d = at(i + size, j + size);
      const dvec3 lo = glm::min(glm::min(a, b), glm::min(c, d)), hi = glm::max(glm::max(a, b), glm::max(c, d));
      if (size > 1 && contrast(lo, hi) > opt_.adaptive_threshold) {
        const int h = size / 2;
        return 0.25 * (self(self, i, j, h) + self(self, i + h, j, h) + self(self, i, j + h, h) +
                       self(self, i + h, j + h, h));
      }
      return 0.25 * (a + b + c + d);
    };
    const dvec3 c = rec(rec, 0, 0, G);
    rays = int(std::count(have.begin(), have.end(), char(1)));
    return c;
  }

  struct Ctx {
    std::uint64_t pixel, sample;
    T time;
    PixelMaps* pm;
  };

  struct Surface {
    vec3<T> p;   // hit point (by the strategy's rule)
    vec3<T> n;   // unit geometric normal (outward for closed shapes, e1 x e2 for triangles)
    const Material* mat;
    std::uint8_t kind;
    bool convex;
    bool smooth = false;  // shade with `shading` (interpolated vertex normals), offset with n
    dvec3 shading{0.0};   // unit, on the side of n
    std::uint32_t prim = 0, object = 0, index = 0;  // BVH primitive, scene object, per-kind index
    int ci = 0, cj = 0;   // height field: the cell hit
  };

  // The displacement of pr's object at `time` (zero unless it moves): the hit point in the
  // object's own frame is (o - shift) + t d.
  vec3<T> shift_of(const PrimRef& pr, T time) const {
    return g_.moving[pr.object] ? g_.velocity[pr.object] * time : vec3<T>(T(0));
  }
  static Patch<T> hf_cell(const HField<T>& f, const PrimHit<T>& h) { return f.cell(h.ci, h.cj); }
  static vec3<T> patch_normal(const Patch<T>& p, T u, T v) {
    const vec3<T> du = (T(1) - v) * (p.p10 - p.p00) + v * (p.p11 - p.p01);
    const vec3<T> dv = (T(1) - u) * (p.p01 - p.p00) + u * (p.p11 - p.p10);
    vec3<T> n = glm::cross(du, dv);
    if (!(glm::dot(n, n) > T(0))) n = glm::cross(p.p11 - p.p00, p.p01 - p.p10);
    return n;
  }
  // The geometric normal at lo (the hit point in the primitive's frame) before its final
  // normalisation (a sphere's is normalised once already: rtg6 re-projects with it). One
  // definition for surface() and the primary-only colour, so both see the same bits.
  vec3<T> raw_normal(const PrimRef& pr, const PrimHit<T>& h, const vec3<T>& lo) const {
    switch (pr.kind) {
      case kSphere: return glm::normalize(lo - g_.spheres[pr.index].c);
      case kTriangle: {
        const Triangle<T>& t = g_.triangles[pr.index];
        return glm::cross(t.b - t.a, t.c - t.a);
      }
      case kBoxPrim: {
        const Box<T>& b = g_.boxes[pr.index];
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
      case kPatch: return patch_normal(g_.patches[pr.index], h.u, h.v);
      case kCone: return TV(ConeFrame(g_.cones[pr.index]).normal(D(lo)));
      case kHeightField: {
        const vec3<T> n = patch_normal(hf_cell(g_.hfields[pr.index], h), h.u, h.v);
        return n.z < T(0) ? -n : n;
      }
    }
    return vec3<T>(0, 0, 1);
  }
  static vec3<T> unit_normal(const vec3<T>& n) {
    const T len = glm::length(n);
    return len > T(0) ? n / len : vec3<T>(0, 0, 1);
  }

  Surface surface(const Ray<T>& r, const PrimHit<T>& h, T time) const {
    const PrimRef& pr = g_.prims[h.prim];
    const Object& ob = sc_.objects[pr.object];
    Surface s;
    s.mat = &sc_.materials[ob.material];
    s.kind = pr.kind;
    // The side of a cone bounds a convex solid (the frustum): outward rays cannot re-hit it.
    s.convex = pr.kind == kSphere || pr.kind == kBoxPrim || pr.kind == kCone;
    s.prim = h.prim; s.object = pr.object; s.index = pr.index;
    s.ci = h.ci; s.cj = h.cj;
    const vec3<T> shift = shift_of(pr, time);
    const vec3<T> lo = (r.o - shift) + h.t * r.d;  // o + t d in the object's frame
    const bool interp = opt_.offset == Offset::rtg6;  // rtg6 wants the interpolated point
    auto bilerp = [](const Patch<T>& p, T u, T v) {
      return (T(1) - u) * (T(1) - v) * p.p00 + u * (T(1) - v) * p.p10 + (T(1) - u) * v * p.p01 + u * v * p.p11;
    };
    const vec3<T> n = raw_normal(pr, h, lo);
    vec3<T> p = lo;
    switch (pr.kind) {
      case kSphere: {
        const Sphere<T>& sp = g_.spheres[pr.index];
        if (interp) p = sp.c + sp.r * n;  // the point re-projected onto the sphere
        break;
      }
      case kTriangle: {
        const Triangle<T>& t = g_.triangles[pr.index];
        if (interp) p = (T(1) - h.u - h.v) * t.a + h.u * t.b + h.v * t.c;
        if (const std::int64_t vn = tri_normal_[pr.index]; vn >= 0) {
          // Phong shading normal: the vertex normals interpolated with the hit's barycentrics.
          const double u = double(h.u), v = double(h.v);
          const dvec3 sn = (1 - u - v) * vertex_normals_[std::size_t(vn)] + u * vertex_normals_[std::size_t(vn) + 1] +
                           v * vertex_normals_[std::size_t(vn) + 2];
          const double l = glm::length(sn);
          if (l > 0) { s.smooth = true; s.shading = sn / l; }
        }
        break;
      }
      case kBoxPrim: {
        const Box<T>& b = g_.boxes[pr.index];
        const int axis = n.x != T(0) ? 0 : n.y != T(0) ? 1 : 2;  // raw_normal's face: +-1 on one axis
        if (interp) p[axis] = n[axis] > T(0) ? b.hi[axis] : b.lo[axis];  // snapped onto the face plane
        break;
      }
      case kPatch:
        if (interp) p = bilerp(g_.patches[pr.index], h.u, h.v);
        break;
      case kCone:
        if (interp) p = TV(ConeFrame(g_.cones[pr.index]).project(D(lo)));  // re-projected onto the side
        break;
      case kHeightField:
        if (interp) p = bilerp(hf_cell(g_.hfields[pr.index], h), h.u, h.v);
        break;
    }
    s.n = unit_normal(n);
    s.p = p + shift;
    // The vertex normals may disagree with the winding: keep the shading normal on n's side.
    if (s.smooth && glm::dot(s.shading, D(s.n)) < 0) s.shading = -s.shading;
    return s;
  }

  static dvec3 D(const vec3<T>& v) { return dvec3(double(v.x), double(v.y), double(v.z)); }
  static vec3<T> TV(const dvec3& v) { return vec3<T>(T(v.x), T(v.y), T(v.z)); }

  // Whether the ray r leaving this surface can only re-hit its own primitive by error: triangles
  // (flat) always; spheres and boxes (convex) when the ray points outward; patches and height-field
  // cells when, solved in double, the ray meets the patch's bilinear surface nowhere else in the
  // patch within (0, r.tmax] (the other root of the quadratic).
  bool checkable(const Surface& s, const Ray<T>& r, T time) const {
    if (s.kind == kTriangle) return true;
    if (s.convex) return glm::dot(s.n, r.d) > T(0);
    if (s.kind == kPatch) return leaves_patch(g_.patches[s.index], r, s.object, time);
    if (s.kind == kHeightField) return leaves_patch(g_.hfields[s.index].cell(s.ci, s.cj), r, s.object, time);
    return false;
  }

  // The ray o + t d against the bilinear surface P(u,v) = p00 + u e10 + v e01 + uv q in double:
  // two planes through the ray (normals n1, n2 perpendicular to d) give a_k + b_k u + c_k v + d_k uv
  // = 0; eliminating v leaves A u^2 + B u + C = 0. One root is the ray's own origin (the smallest
  // |t|: the origin lies on the surface up to the offset); the ray leaves for good when the other
  // root is absent, outside the patch, or behind the origin / beyond tmax. Doubtful cases (no real
  // root, an identically vanishing quadratic) are not checkable, so a legitimate re-hit is never
  // counted as an artifact.
  bool leaves_patch(const Patch<T>& pt, const Ray<T>& r, std::uint32_t object, T time) const {
    dvec3 o = D(r.o);
    if (g_.moving[object]) o -= D(g_.velocity[object]) * double(time);  // the patch's own frame
    const dvec3 d = D(r.d);
    const dvec3 p00 = D(pt.p00), e10 = D(pt.p10) - p00, e01 = D(pt.p01) - p00,
                q = D(pt.p11) - D(pt.p10) - D(pt.p01) + p00;
    const dvec3 w = glm::normalize(d);
    const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
    const dvec3 n1 = glm::normalize(glm::cross(w, a)), n2 = glm::cross(w, n1);
    const dvec3 po = p00 - o;
    const double a1 = glm::dot(n1, po), b1 = glm::dot(n1, e10), c1 = glm::dot(n1, e01), d1 = glm::dot(n1, q);
    const double a2 = glm::dot(n2, po), b2 = glm::dot(n2, e10), c2 = glm::dot(n2, e01), d2 = glm::dot(n2, q);
    const double A = b2 * d1 - d2 * b1, B = a2 * d1 + b2 * c1 - c2 * b1 - d2 * a1, C = a2 * c1 - c2 * a1;
    const double scale = std::max({std::fabs(A), std::fabs(B), std::fabs(C)});
    if (!(scale > 0)) return false;
    double us[2];
    int nu = 0;
    if (std::fabs(A) <= 1e-12 * scale) {
      if (std::fabs(B) <= 1e-12 * scale) return false;
      us[nu++] = -C / B;
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc < 0) return false;
      const double sq = std::sqrt(disc), qq = -0.5 * (B + (B < 0 ? -sq : sq));
      us[nu++] = qq / A;
      if (qq != 0) us[nu++] = C / qq;
    }
    struct Root { double u, v, t; };
    Root roots[2];
    for (int k = 0; k < nu; ++k) {
      const double u = us[k];
      const double den1 = c1 + d1 * u, den2 = c2 + d2 * u;
      const double v = std::fabs(den1) >= std::fabs(den2) ? -(a1 + b1 * u) / den1 : -(a2 + b2 * u) / den2;
      const dvec3 P = p00 + u * e10 + v * e01 + u * v * q;
      roots[k] = {u, v, glm::dot(P - o, d) / glm::dot(d, d)};
    }
    if (nu < 2) return true;
    const Root& other = std::fabs(roots[0].t) <= std::fabs(roots[1].t) ? roots[1] : roots[0];
    const double slack = 1e-9;  // borderline points count as inside: doubt makes the ray uncheckable
    const bool inside = other.u >= -slack && other.u <= 1 + slack && other.v >= -slack && other.v <= 1 + slack;
    return !(inside && other.t > -slack * (1 + std::fabs(other.t)) && other.t <= double(r.tmax));
  }

  Ray<T> spawn(const Surface& s, const dvec3& dir, T tmax) const {
    return secondary_ray<T>(opt_.offset, s.p, s.n, TV(dir), T(opt_.epsilon), tmax);
  }

  // Traces a secondary ray and checks whether its first hit is the primitive it left.
  dvec3 secondary(const Surface& s, const dvec3& dir, int depth, std::uint64_t path, Ctx& cx, ThreadStats& st) {
    const Ray<T> r = spawn(s, dir, std::numeric_limits<T>::infinity());
    const bool check = cx.pm && checkable(s, r, cx.time);
    return radiance(r, depth, path, cx, st, &s, check, false);
  }

  // The first hit of a ray that left s is s's own primitive (for a height field: its own cell).
  static bool own_hit(const Surface& s, const PrimHit<T>& h) {
    if (!h.hit || h.prim != s.prim) return false;
    return s.kind != kHeightField || (h.ci == s.ci && h.cj == s.cj);
  }

  // Whether the shadow ray r is blocked by s's own primitive (height field: its own cell only).
  bool blocked_by_own(const Surface& s, const Ray<T>& r, Counters& c, T time) const {
    if (s.kind != kHeightField) return g_.test(s.prim, r, time, c).hit;
    Ray<T> q = r;
    if (g_.moving[s.object]) q.o = q.o - g_.velocity[s.object] * time;
    ++c.tests[kHeightField];
    ++c.tests[kPatch];  // cells count under both, as in the traversal
    const auto ph = hf_method_(q, g_.hfields[s.index].cell(s.ci, s.cj));
    return ph.hit && ph.t >= q.tmin && ph.t <= q.tmax;
  }

  // Shadow ray from the surface towards the point y (segment, tmax just short of y).
  bool shadowed(const Surface& s, const dvec3& y, Ctx& cx, ThreadStats& st) {
    ++st.shadow;
    const dvec3 p = D(s.p);
    Ray<T> r = spawn(s, glm::normalize(y - p), T(0));
    // Re-aimed at y from the (possibly moved) origin with a unit direction (so eps is a
    // distance); tmax just short of y so the light's own position never blocks.
    const dvec3 to = y - D(r.o);
    const double dist = glm::length(to);
    r.d = TV(to / dist);
    r.tmax = T(dist * (1 - 1.0 / 1024));
    if (!(r.tmax >= r.tmin)) return false;
    if (cx.pm && checkable(s, r, cx.time)) {
      ++cx.pm->sh;
      if (blocked_by_own(s, r, st.c, cx.time)) { ++cx.pm->acne; return true; }
    }
    return g_.occluded(r, cx.time, st.c);
  }

  dvec3 light_point(const Light& l, double u, double v, const dvec3& p) const {
    switch (l.kind) {
      case LightKind::point: return l.position;
      case LightKind::rect: return l.position + u * l.edge1 + v * l.edge2;
      case LightKind::disc: {
        double x, y;
        concentric_disc(u, v, x, y);
        const dvec3 w = glm::normalize(l.normal);
        const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        const dvec3 t1 = glm::normalize(glm::cross(w, a)), t2 = glm::cross(w, t1);
        return l.position + l.radius * (x * t1 + y * t2);
      }
      case LightKind::sphere: {
        // Uniform by area over the hemisphere that faces p.
        dvec3 w = p - l.position;
        const double wl = glm::length(w);
        w = wl > 0 ? w / wl : dvec3(0, 0, 1);
        const dvec3 a = std::fabs(w.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        const dvec3 t1 = glm::normalize(glm::cross(w, a)), t2 = glm::cross(w, t1);
        const double z = u, rr = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * 3.14159265358979323846 * v;
        return l.position + l.radius * (rr * std::cos(phi) * t1 + rr * std::sin(phi) * t2 + z * w);
      }
    }
    return l.position;
  }

  // The nearest area light whose shape the ray meets within (tmin, tmax), in the ray's t (double;
  // lights are not in the BVH and cast no shadows). Rects and discs are seen from both sides.
  const Light* light_hit(const Ray<T>& r, double tmax, double& t_out) const {
    const dvec3 o = D(r.o), d = D(r.d);
    const double tmin = double(r.tmin);
    const Light* best = nullptr;
    double bt = tmax;
    for (const Light& l : sc_.lights) {
      double t = -1;
      switch (l.kind) {
        case LightKind::point: continue;
        case LightKind::rect: {
          const dvec3 n = glm::cross(l.edge1, l.edge2);
          const double dd = glm::dot(d, n);
          if (dd == 0) continue;
          t = glm::dot(l.position - o, n) / dd;
          const dvec3 q = o + t * d - l.position;
          const double e11 = glm::dot(l.edge1, l.edge1), e12 = glm::dot(l.edge1, l.edge2), e22 = glm::dot(l.edge2, l.edge2);
          const double q1 = glm::dot(q, l.edge1), q2 = glm::dot(q, l.edge2), det = e11 * e22 - e12 * e12;
          if (!(det > 0)) continue;
          const double u = (q1 * e22 - q2 * e12) / det, v = (q2 * e11 - q1 * e12) / det;
          if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) continue;
          break;
        }
        case LightKind::disc: {
          const dvec3 n = glm::normalize(l.normal);
          const double dd = glm::dot(d, n);
          if (dd == 0) continue;
          t = glm::dot(l.position - o, n) / dd;
          const dvec3 q = o + t * d - l.position;
          if (!(glm::dot(q, q) <= l.radius * l.radius)) continue;
          break;
        }
        case LightKind::sphere: {
          const dvec3 oc = o - l.position;
          const double A = glm::dot(d, d), hb = glm::dot(oc, d), C = glm::dot(oc, oc) - l.radius * l.radius;
          const double disc = hb * hb - A * C;
          if (!(disc >= 0) || !(A > 0)) continue;
          const double sq = std::sqrt(disc);
          t = (-hb - sq) / A;
          if (!(t > tmin)) t = (-hb + sq) / A;
          break;
        }
      }
      if (t > tmin && t < bt) { bt = t; best = &l; }
    }
    t_out = bt;
    return best;
  }

  // primary_only: the colour is the geometric normal facing the ray, nothing else of the surface:
  // the normal alone, by surface()'s arithmetic (raw_normal, unit_normal), so the image is the
  // same bits as through surface(). dn: the unit ray direction in double, as radiance() has it.
  dvec3 normal_colour(const Ray<T>& r, const PrimHit<T>& h, const dvec3& dn, T time) const {
    const PrimRef& pr = g_.prims[h.prim];
    const vec3<T> lo = (r.o - shift_of(pr, time)) + h.t * r.d;
    // A sphere (the common case) inline: raw_normal's sphere expression, without the call.
    const vec3<T> n = pr.kind == kSphere ? glm::normalize(lo - g_.spheres[pr.index].c) : raw_normal(pr, h, lo);
    const dvec3 ng = D(unit_normal(n));
    return 0.5 * ((glm::dot(ng, dn) < 0 ? ng : -ng) + dvec3(1.0));
  }
  // A tile of eye_sample(x + 0.5, y + 0.5, ...) with primary_only and no lens or time samples (the
  // same rays, counts and colours), in two passes: all closest hits of a row of the tile, then
  // their normal colours. The colour's chain of square roots and divisions then overlaps between
  // pixels instead of stalling each eye ray; the image is the same bits.
  void primary_tile(int x0, int y0, int x1, int y1, RenderResult& res, ThreadStats& st) {
    constexpr int kRow = 64;
    Ray<T> rays[kRow];
    PrimHit<T> hits[kRow];
    const T tau = T(sc_.shutter_open);
    for (int y = y0; y < y1; ++y)
      for (int xs = x0; xs < x1; xs += kRow) {
        const int n = std::min(kRow, x1 - xs);
        // The rays first: written well before closest() copies them, so the copy's wide loads
        // find them in the cache rather than waiting on the narrow stores.
        for (int k = 0; k < n; ++k) rays[k] = camera_ray(xs + k + 0.5, y + 0.5, 0, 0);
        for (int k = 0; k < n; ++k) {
          ++st.pixel_samples;
          ++st.primary;
          hits[k] = g_.closest(rays[k], tau, st.c);
        }
        for (int k = 0; k < n; ++k) {
          dvec3 c = sc_.background;
          if (hits[k].hit) {
            ++st.primary_hits;
            c = normal_colour(rays[k], hits[k], glm::normalize(D(rays[k].d)), tau);
          }
          const std::size_t pi = std::size_t(y) * W_ + std::size_t(xs + k);
          res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
          res.spp[pi] = 1.f;
        }
      }
  }
  // An eye ray with primary_only: radiance() without what cannot apply (no area lights are
  // visible, plan_effects; no self-hit check): the closest hit's normal colour or the background.
  dvec3 primary_radiance(const Ray<T>& r, Ctx& cx, ThreadStats& st) {
    const PrimHit<T> h = g_.closest(r, cx.time, st.c);
    if (!h.hit) return sc_.background;
    ++st.primary_hits;
    return normal_colour(r, h, glm::normalize(D(r.d)), cx.time);
  }

  dvec3 radiance(const Ray<T>& r, int depth, std::uint64_t path, Ctx& cx, ThreadStats& st, const Surface* from,
                 bool check, bool primary) {
    const PrimHit<T> h = g_.closest(r, cx.time, st.c);
    if (check) {
      ++cx.pm->sec;
      if (own_hit(*from, h)) ++cx.pm->self;
    }
    // Visible area lights: a ray that meets a light's shape before any surface sees its emission.
    if (plan_.area_lights) {
      double tl;
      if (const Light* l = light_hit(r, h.hit ? double(h.t) : std::numeric_limits<double>::infinity(), tl))
        return l->color;
    }
    if (!h.hit) return sc_.background;
    if (primary) ++st.primary_hits;
    const dvec3 dn = glm::normalize(D(r.d));
    if (opt_.primary_only) return normal_colour(r, h, dn, cx.time);
    const Surface s = surface(r, h, cx.time);
    const dvec3 ng = D(s.n);
    const bool front = glm::dot(ng, dn) < 0;
    const dvec3 geo = front ? ng : -ng;  // facing the incoming ray
    // Shading normal: interpolated for smooth meshes (turned with the geometric one), unless it
    // faces away from the incoming ray (then reflection about it would point into the surface).
    dvec3 ns = geo;
    if (s.smooth) {
      const dvec3 sh = front ? s.shading : -s.shading;
      if (glm::dot(sh, dn) < 0) ns = sh;
    }
    const Material& m = *s.mat;
    const dvec3 p = D(s.p);
    const dvec3 refl = dn - 2 * glm::dot(dn, ns) * ns;
    dvec3 c = sc_.ambient * m.color;

    // Direct light: one shadow ray per point light, light_samples per area light; none when the
    // surface faces away from the light (SPD rule 10).
    const bool diffuse_like = m.kind != MaterialKind::mirror && m.kind != MaterialKind::dielectric;
    if (diffuse_like) {
      for (std::size_t li = 0; li < sc_.lights.size(); ++li) {
        const Light& l = sc_.lights[li];
        const int n = l.kind == LightKind::point ? 1 : std::max(1, opt_.light_samples);
        Stream ls(opt_.seed, cx.pixel, cx.sample, kLight, combine(path, li));
        const Pattern pat = opt_.light_sampling == LightSampling::regular  ? Pattern::regular
                            : opt_.light_sampling == LightSampling::random ? Pattern::random
                                                                           : Pattern::stratified;
        dvec3 acc(0.0);
        for (int k = 0; k < n; ++k) {
          double u = 0.5, v = 0.5;
          if (l.kind != LightKind::point) {
            square_sample(pat, k, n, ls, u, v);
            ++st.light_samples;
          }
          const dvec3 y = light_point(l, u, v, p);
          const dvec3 ld = y - p;
          const double dl = glm::length(ld);
          if (!(dl > 0)) continue;
          const dvec3 lu = ld / dl;
          const double cosl = glm::dot(ns, lu);
          if (cosl <= 0) continue;
          if (shadowed(s, y, cx, st)) continue;
          dvec3 term = m.kd * m.color * cosl;
          if (m.kind == MaterialKind::nff && m.ks > 0 && m.exponent > 0)
            term += dvec3(m.ks * std::pow(std::max(0.0, glm::dot(refl, lu)), m.exponent));
          // TOML point lights fall off with the inverse square of the distance (NFF lights do not).
          acc += term * l.color / (l.kind == LightKind::point && l.inverse_square ? dl * dl : 1.0);
        }
        c += acc / double(n);
      }
    }
    if (depth >= max_depth_) return c;

    switch (m.kind) {
      case MaterialKind::diffuse: break;
      case MaterialKind::mirror:
        ++st.reflection;
        c += m.tint * secondary(s, refl, depth + 1, combine(path, 1), cx, st);
        break;
      case MaterialKind::phong: {
        if (!(m.ks > 0)) break;
        const int n = std::max(1, opt_.glossy_samples);
        Stream gs(opt_.seed, cx.pixel, cx.sample, kGlossy, path);
        const dvec3 a = std::fabs(refl.x) > 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        const dvec3 t1 = glm::normalize(glm::cross(refl, a)), t2 = glm::cross(refl, t1);
        dvec3 acc(0.0);
        for (int k = 0; k < n; ++k) {
          double u, v;
          square_sample(Pattern::stratified, k, n, gs, u, v);
          ++st.glossy_samples;
          // Power-cosine lobe around the mirror direction: cos = u^(1/(e+1)).
          const double ct = std::pow(u, 1.0 / (m.exponent + 1)), stt = std::sqrt(std::max(0.0, 1 - ct * ct));
          const double phi = 2 * 3.14159265358979323846 * v;
          const dvec3 dir = ct * refl + stt * (std::cos(phi) * t1 + std::sin(phi) * t2);
          if (glm::dot(dir, ns) <= 0) continue;  // below the surface: no ray, no light
          ++st.glossy;
          acc += secondary(s, dir, depth + 1, combine(path, 3 + k), cx, st);
        }
        c += m.ks * m.tint * acc / double(n);
        break;
      }
      case MaterialKind::dielectric:
      case MaterialKind::nff: {
        const bool transmits = m.kind == MaterialKind::dielectric || m.kt > 0;
        const bool reflects = m.kind == MaterialKind::dielectric || m.ks > 0;
        double kr = m.kind == MaterialKind::nff ? m.ks : 0.0;
        double kt = m.kind == MaterialKind::nff ? m.kt : 0.0;
        dvec3 tdir(0.0);
        bool tir = false;
        if (transmits) {
          const double eta = front ? 1.0 / m.ior : m.ior;
          const double ci = -glm::dot(dn, ns);
          const double k = 1 - eta * eta * (1 - ci * ci);
          if (k < 0) {
            tir = true;
          } else {
            const double ct = std::sqrt(k);
            tdir = eta * dn + (eta * ci - ct) * ns;
            if (m.kind == MaterialKind::dielectric) {
              // Fresnel for unpolarised light between the two media.
              const double n1 = front ? 1.0 : m.ior, n2 = front ? m.ior : 1.0;
              const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
              const double rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);
              kr = 0.5 * (rs * rs + rp * rp);
              kt = 1 - kr;
            }
          }
          if (tir) {  // all of it is reflected (SPD rule 9: a reflection ray is still generated)
            kr = m.kind == MaterialKind::dielectric ? 1.0 : kr + kt;
            kt = 0;
          }
        }
        if ((reflects || tir) && kr > 0) {
          ++st.reflection;
          c += kr * m.tint * secondary(s, refl, depth + 1, combine(path, 1), cx, st);
        }
        if (transmits && !tir && kt > 0) {
          ++st.refraction;
          c += kt * m.tint * secondary(s, tdir, depth + 1, combine(path, 2), cx, st);
        }
        break;
      }
    }
    return c;
  }

  using SharedMap = tbb::concurrent_hash_map<std::uint64_t, dvec3>;
  const Scene& sc_;
  const RenderOptions& opt_;
  EffectPlan plan_;
  int G_ = 1;                          // adaptive lattice points per pixel side
  std::vector<dvec3> corner_grid_;     // corners/adaptive: the (W+1)(H+1) pixel-corner samples
  SharedMap shared_;                   // adaptive: refinements on pixel edges
  PixelMaps* maps_ = nullptr;          // per-pixel map counters of the run (maps on)
  std::vector<std::int64_t> tri_normal_;  // per triangle: first of its 3 vertex normals, -1 = flat
  std::vector<dvec3> vertex_normals_;
  PatchFn<T> hf_method_ = nullptr;     // the height-field cells' method
  int W_ = 0, H_ = 0;
  CameraModel cam_;
  Geometry<T> g_;
  std::map<std::string, std::string> method_name_;
  int max_depth_ = 5;
};

template <class T> RenderResult render_t(const Scene& sc, const RenderOptions& opt) {
  RenderResult res;
  Tracer<T> tr(sc, opt);
  const auto t0 = std::chrono::steady_clock::now();
  tr.build(res);
  const auto t1 = std::chrono::steady_clock::now();
  tr.run(res);
  const auto t2 = std::chrono::steady_clock::now();
  res.stats.t_load = opt.load_seconds;
  res.stats.t_build = std::chrono::duration<double>(t1 - t0).count();
  res.stats.t_trace = std::chrono::duration<double>(t2 - t1).count();
  res.stats.rays_per_second = res.stats.t_trace > 0 ? double(res.stats.total_rays()) / res.stats.t_trace : 0;
  res.stats.peak_rss_kb = peak_rss_kb();
  return res;
}

}  // namespace

RenderResult render(const Scene& sc, const RenderOptions& opt) {
  if (opt.spp < 1) throw std::invalid_argument("--spp must be at least 1");
  return opt.f64 ? render_t<double>(sc, opt) : render_t<float>(sc, opt);
}

}  // namespace isect::render
