// isect/render.hpp — the lab's distribution ray tracer (Cook, Porter & Carpenter 1984) with
// swappable intersection routines and ray-offset strategies, and the epsilon lab: every secondary
// ray judged against a certified reference (self-hits, acne, leaks, false occlusion) as maps and rates.
//
// A Scene is plain data (double precision, the "true" scene); render() converts it to the
// precision of the run (f32/f64), builds a binned-SAH BVH, and traces it with the registry's
// routines chosen by name. Which sample dimensions exist (lens, time, area-light, glossy, pixel)
// is decided once per scene (EffectPlan); every dimension draws from its own counter-based
// stream keyed by (seed, pixel, sample, effect, path), so images are identical for any thread
// count and adding one effect does not change another's noise.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "isect/offset.hpp"

namespace isect::render {

using dvec3 = glm::dvec3;

// ---------------------------------------------------------------- scene model
enum class MaterialKind {
  diffuse,     // Lambert: color
  phong,       // diffuse + glossy reflection sampled from a power-cosine lobe (exponent)
  mirror,      // perfect reflection, tinted
  dielectric,  // Fresnel-weighted reflection + Snell refraction (ior)
  nff,         // NFF "f" line: Kd diffuse, Ks mirror reflection + Phong highlight, T refraction
};
struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::diffuse;
  dvec3 color{0.8};
  double kd = 1.0;        // diffuse weight
  double ks = 0.0;        // phong: glossy weight; nff: reflection + highlight weight
  double exponent = 0.0;  // phong lobe / nff highlight exponent
  double kt = 0.0;        // nff transmission weight
  double ior = 1.5;       // dielectric / nff refraction index
  dvec3 tint{1.0};        // mirror / dielectric colour of reflected and refracted light
};

enum class LightKind { point, rect, disc, sphere };
struct Light {
  LightKind kind = LightKind::point;
  dvec3 color{1.0};
  dvec3 position{0.0};  // point: position; rect: corner; disc/sphere: centre
  dvec3 edge1{0.0}, edge2{0.0};  // rect: the two edges from the corner
  dvec3 normal{0, 0, -1};        // disc
  double radius = 0.0;           // disc, sphere
  // Point lights: color / d^2 (inverse square) when set, else color at any distance (NFF/SPD
  // lights have no fall-off; TOML point lights default to inverse square).
  bool inverse_square = false;
};

struct Camera {
  bool thin_lens = false;
  dvec3 from{0, 0, 5}, at{0, 0, 0}, up{0, 1, 0};
  double fov_deg = 45.0;       // vertical field of view, full angle
  double aperture = 0.0;       // lens radius (thin lens)
  double focus_distance = 0.0; // along the view direction; 0 = |at - from|
  // NFF/SPD: `angle` spans the centres of the top and bottom pixel rows (NFF.txt), not the image
  // edges. (The image's right is view x up for every scene, SPD included: see CameraModel.)
  bool angle_at_pixel_centres = false;
};

enum class ShapeKind { sphere, mesh, box, patch, heightfield, cone };
struct HeightFieldData {
  double x0 = 0, y0 = 0, sx = 1, sy = 1;
  int nx = 0, ny = 0;      // cells; heights at (nx+1)*(ny+1) grid points
  std::vector<double> h;   // h[j*(nx+1)+i]
};
struct Object {
  std::string name;
  ShapeKind kind = ShapeKind::sphere;
  int material = 0;
  dvec3 velocity{0.0};     // linear motion: the object is displaced by velocity * time
  dvec3 center{0.0};       // sphere; cone: the base centre
  double radius = 1.0;     // sphere; cone: the base radius
  dvec3 apex{0.0};         // cone: the apex centre (open truncated cone, no end caps)
  double apex_radius = 0;  // cone: the radius at the apex
  dvec3 lo{0.0}, hi{0.0};  // box
  std::array<dvec3, 4> patch{};       // p00, p10, p01, p11
  std::vector<dvec3> triangles;       // mesh: 3 vertices per triangle
  std::vector<dvec3> normals;         // mesh: empty (flat) or one vertex normal per triangle vertex
  HeightFieldData hf;
};

struct Scene {
  std::string name;
  std::vector<Material> materials;
  std::vector<Object> objects;
  std::vector<Light> lights;
  Camera camera;
  dvec3 background{0.0};
  dvec3 ambient{0.0};
  double shutter_open = 0.0, shutter_close = 0.0;
  int width = 0, height = 0;  // the scene's own resolution (0 = none)
  int max_depth = 5;          // ray-tree depth, the eye ray being depth 1 (SPD rule 7)
  bool spd = false;           // from NFF/SPD: the SPD testing rules apply (corners sampling)
  std::vector<std::string> notes;  // approximations made while loading (printed on stderr, in the JSON)
};

// A refused scene: file, line (0 = unknown) and the field named.
struct SceneError : std::runtime_error {
  std::string file, field;
  std::size_t line = 0;
  SceneError(std::string f, std::size_t l, std::string fld, const std::string& msg);
};

// Scales the whole scene by s about the origin, then moves it by t: objects, camera (from, at,
// focus distance, aperture), lights and motion alike, so the image is the same picture at another
// scale or distance from the origin. s must be finite and > 0, t finite (std::invalid_argument).
void transform_scene(Scene& scene, double s, const dvec3& t);

// Replaces every height field by its 2 nx ny triangles (a mesh of the same material and motion):
// each cell's corners (x0 + i sx, y0 + j sy, h) split along the diagonal from (i, j) to
// (i+1, j+1), flat shaded. The same terrain for the BVH instead of the 2D DDA and bilinear cells.
void tessellate_heightfields(Scene& scene);

// "builtin:NAME" (optionally "builtin:NAME:SIZE"), a .toml file or a .nff file.
Scene load_scene(const std::string& spec);
Scene parse_scene_toml(const std::string& text, const std::string& filename);
Scene parse_nff(const std::string& text, const std::string& filename);
Scene builtin_scene(const std::string& name, int size_factor = -1);
std::vector<std::string> builtin_names();

// ---------------------------------------------------------------- options
struct RayLog;  // below
enum class PixelSampling { none, regular, random, stratified, adaptive, corners };
enum class LightSampling { regular, random, stratified };
using Offset = ::isect::OffsetStrategy;  // the strategies of isect/offset.hpp

const char* name_of(PixelSampling);
const char* name_of(LightSampling);
const char* name_of(Offset);
bool parse(const std::string&, PixelSampling&);
bool parse(const std::string&, LightSampling&);
bool parse(const std::string&, Offset&);

struct RenderOptions {
  int width = 0, height = 0;  // 0 = the scene's resolution, else 256
  int spp = 1;                // pixel samples (regular/random/stratified)
  PixelSampling aa = PixelSampling::none;
  LightSampling light_sampling = LightSampling::stratified;
  int light_samples = 1;      // shadow rays per area light per shading point
  int glossy_samples = 1;     // glossy rays per glossy shading point
  int threads = 0;            // 0 = all cores
  std::uint64_t seed = 1;
  // Registry method names; "" = the default: watertight, stable, slab_robust (box primitives; the
  // BVH nodes default to slab_robust_rcp, its form chosen per ray), and for patches
  // reshetov (general bilinear patches) and bilinear (height-field cells, z = bilinear(x, y)); each
  // falling back to the first registered row while the preferred one is not registered.
  std::string triangle, sphere, patch, box;
  bool f64 = false;           // precision of the geometry and the routines
  // BVH leaves test their primitives one at a time through the registry's routines, not through
  // the batched one-ray kernels (isect/batch8.hpp) of the same methods: the same image, bit for bit.
  bool scalar_leaves = false;
  Offset offset = Offset::rtg6;
  double epsilon = 1e-4;      // eps-ray / eps-normal
  double adaptive_threshold = 0.1;  // contrast (max-min)/(max+min) per channel
  int adaptive_depth = 2;           // subdivision levels below one pixel
  int max_depth = 0;          // 0 = the scene's
  bool primary_only = false;  // eye rays only, colour = hit normal (benchmarks)
  bool maps = false;          // judge every secondary ray against the certified reference (class maps, rates)
  bool brute_force_check = false;  // the reference's candidates: every primitive, not the BVH (tests)
  bool progress = false;      // progress on stderr
  int tile = 16;
  const std::atomic<bool>* cancel = nullptr;  // set => stop after the current tiles
  // Records every ray the run traces (f32 runs) with its answer, per thread in tracing order (the
  // rays `isect bench render` replays through Embree). Null: nothing recorded.
  RayLog* ray_log = nullptr;
  int stop_after_tasks = -1;  // >= 0: behave as cancelled once this many tasks (corner rows, tiles) have started (tests)
  double load_seconds = 0;    // reported as the load time (the caller loaded the scene)
};

// ---------------------------------------------------------------- the rays of a run
struct RayRecord {
  float o[3], d[3], tmin, tmax;
  bool any_hit;  // a shadow ray (any hit in [tmin, tmax]); else a closest-hit ray
  bool hit;      // the run's answer: hit (closest) or occluded (any)
};
struct RayLog {
  std::vector<RayRecord> rays;              // thread 0's rays in order, then thread 1's, ...
  std::vector<std::size_t> thread_begin;    // where each thread's rays start
};

// ---------------------------------------------------------------- results
// The artifact check's classes of a secondary ray (docs/epsilon-lab.md), in this order everywhere.
inline constexpr int kRayClassCount = 7;
inline constexpr const char* kRayClassNames[kRayClassCount] = {"ok", "self_hit", "acne", "leak",
                                                               "false_occlusion", "wrong_hit", "undecided"};
inline constexpr const char* kRayKindNames[4] = {"shadow", "reflection", "refraction", "glossy"};
inline constexpr const char* kPrimKindNames[6] = {"sphere", "triangle", "box", "patch", "heightfield", "cone"};
inline constexpr int kUndecidedCount = 4;
inline constexpr const char* kUndecidedNames[kUndecidedCount] = {"parent_false_hit", "parent_tangent", "degenerate",
                                                                 "escalation_budget"};

struct ClassCounts {
  std::array<std::uint64_t, kRayClassCount> n{};
  std::uint64_t total() const {
    std::uint64_t t = 0;
    for (std::uint64_t v : n) t += v;
    return t;
  }
  std::uint64_t failures() const { return total() - n[0] - n[kRayClassCount - 1]; }  // all but ok, undecided
};
struct CheckStats {
  bool on = false;                        // the run judged its secondary rays (maps)
  ClassCounts all;                        // every secondary ray, one class each
  std::array<ClassCounts, 4> by_ray{};    // by kRayKindNames
  std::array<ClassCounts, 6> by_prim{};   // by the kind of the primitive the ray leaves (kPrimKindNames)
  std::array<std::uint64_t, kUndecidedCount> undecided{};  // by kUndecidedNames (sum: all.n[undecided])
};
// The 95% Wilson score interval of k successes in n trials ([0, 1] when n == 0).
void wilson95(std::uint64_t k, std::uint64_t n, double& lo, double& hi);

// Whether the run's precision resolves the scene: its extent (largest coordinate magnitude), the
// precision's ULP there, and the smallest feature of the scene against what that ULP can still
// separate (2^10 ULPs); a warning when the feature is smaller.
struct PrecisionCheck {
  double extent = 0, ulp = 0, smallest_feature = 0, resolvable = 0;
  std::string smallest_what;  // which object
  bool resolved = true;
  std::string warning;        // empty when resolved
};

struct RenderStats {
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0, glossy = 0;
  std::uint64_t primary_hits = 0;
  // Samples drawn per effect dimension (0 exactly when the scene does not call for the effect).
  std::uint64_t pixel_samples = 0, lens_samples = 0, time_samples = 0, light_samples = 0,
                glossy_samples = 0;
  std::map<std::string, std::uint64_t> tests;  // "sphere/stable" -> intersection tests
  std::uint64_t bvh_nodes = 0;
  // Rays traced per form of the BVH node test, by its registry name (slab_robust_rcp_narrow,
  // slab_robust_rcp_folded, slab_robust_rcp; docs/render-bvh.md); empty with another registry
  // routine at the nodes.
  std::map<std::string, std::uint64_t> node_test_rays;
  CheckStats check;            // the artifact check (maps)
  // Bytes of the scene in the run's precision: the primitives (height fields: their heights), the
  // BVH nodes and the batched leaves' packs.
  std::uint64_t geometry_bytes = 0;
  double t_load = 0, t_build = 0, t_trace = 0;
  // Between build and trace: the image buffers allocated and the threads started, so that the
  // trace time (and rays/s) is the same in a fresh process as in one that rendered before.
  double t_setup = 0;
  double rays_per_second = 0;
  long peak_rss_kb = 0;
  bool interrupted = false;
  std::uint64_t total_rays() const { return primary + shadow + reflection + refraction + glossy; }
};

struct EffectPlan {  // decided once per scene and options
  bool lens = false, time = false, glossy = false, area_lights = false;
  int pixel_samples = 1;  // per pixel (adaptive: the minimum, corners: 1 shared corner grid)
};

struct RenderResult {
  int width = 0, height = 0;
  std::vector<float> rgb;            // linear, row-major, top row first
  std::vector<float> spp;            // primary rays per pixel (always filled)
  // maps: per pixel, the secondary rays judged and the rate of each class among them
  std::vector<float> secondary;
  std::array<std::vector<float>, kRayClassCount> class_rate;
  PrecisionCheck precision;
  RenderStats stats;
  EffectPlan plan;
  std::string methods;               // "triangle=watertight sphere=stable ..."
  std::vector<std::string> notes;    // the scene's load-time approximations (Scene::notes)
};

EffectPlan plan_effects(const Scene&, const RenderOptions&);

// Throws std::invalid_argument with a one-line reason naming the option when a value is out of
// range: negative sizes or counts, counts above the documented caps (isect/numbers.hpp), a
// non-finite or negative epsilon or contrast, an adaptive depth outside 0..8.
void validate(const RenderOptions&);

// The camera of a W x H image: eye ray through image position (px, py) in pixels (y down) with
// the lens point (lx, ly) in the unit disc (ignored by a pinhole or a zero aperture). The tracer
// and the benchmark's Embree side use this one definition.
// Why a camera cannot make rays, or none: the one rule behind the scene parsers' errors (with the
// key's place) and CameraModel's.
enum class CameraProblem { none, coincide, up_parallel };
CameraProblem camera_problem(const Camera&);

struct CameraModel {
  CameraModel(const Camera& c, int width, int height);
  void ray(double px, double py, double lx, double ly, dvec3& o, dvec3& d) const;
  // float(d) of ray(x0 + k + 0.5, y + 0.5, 0, 0) for k < n (0 <= x0, x0 + n <= W; no lens): ray()'s
  // operations in its order, each column's sx computed once (column_sx), four directions at a time
  // in the SIMD layer's double lanes, so the same bits. The tracer's eye rows and the benchmark's
  // Embree side make their eye rays with it.
  void centre_dirs_f32(int x0, int y, int n, float* dx, float* dy, float* dz) const;
  Camera cam;
  int W = 0, H = 0;
  bool lens = false;
  dvec3 fwd{0.0}, right{0.0}, up{0.0};
  double tan_half = 1, aspect = 1, focus = 1;
  std::vector<double> column_sx;  // ray()'s sx at each column's pixel centre, + 3 for the last lanes
};
RenderResult render(const Scene&, const RenderOptions&);

// The rays of a run's RayLog traced again through the run's geometry (the scene built as render()
// builds it for opt, f32): each record's closest hit or any hit, as it was traced, in blocks of
// 1024 consecutive records spread over opt.threads threads — the ray work alone, without camera,
// shading or spawning (`isect bench render` times it beside Embree's replay of the same rays).
struct ReplayResult {
  double t_trace = 0;  // seconds, the threads' work only (started before the clock)
  std::uint64_t rays = 0, hits = 0;
  std::uint64_t disagree = 0;  // answers other than the record's
  std::uint64_t nodes = 0, tests = 0;  // BVH nodes visited, primitive tests
};
ReplayResult replay(const Scene&, const RenderOptions&, const RayLog&);

// ---------------------------------------------------------------- output
std::string stats_text(const RenderResult&);
std::string stats_json(const RenderResult&, const std::string& scene_spec, const RenderOptions&);
// EXR: linear float RGB with metadata; PNG: clamp + sRGB. Throw std::runtime_error on failure.
void write_exr(const RenderResult&, const std::string& path, const std::string& scene_spec,
               const RenderOptions&, bool with_times = true);
void write_png(const RenderResult&, const std::string& path);
void write_spp_map(const RenderResult&, const std::string& path_exr);
// The maps of a --maps run: DIR/maps.exr (a rate channel per class, the secondary-ray count, spp)
// and DIR/<class>.png per class on a fixed scale (linear 0 .. 1, or log 1e-4 .. 1) with a legend,
// over the rendered image when `overlay`; both carry the scene, strategy, epsilon, precision,
// methods and seed as metadata.
enum class MapScale { linear, log };
void write_maps(const RenderResult&, const std::string& dir, const std::string& scene_spec, const RenderOptions&,
                MapScale scale = MapScale::linear, bool overlay = false);

}  // namespace isect::render
