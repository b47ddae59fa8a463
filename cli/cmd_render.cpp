// `isect render SCENE ...`: the distribution ray tracer (render/).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "isect/files.hpp"
#include "isect/numbers.hpp"
#include "options.hpp"
#include "signals.hpp"

#ifdef ISECT_HAVE_RENDER
#include "isect/render.hpp"

namespace {

struct RenderArgs {
  std::string scene, out = "render.exr", png, maps, aa = "none", offset = "rtg6", light = "stratified",
                     precision = "f32", spp_map, map_scale = "linear", scene_offset, leaves = "batched",
                     heightfield = "cells";
  double scene_scale = 1;
  isect::render::RenderOptions o;
  bool no_times = false, quiet = false, map_overlay = false;
  bool epsilon_given = false, spp_given = false;
};

std::string offset_names() {
  std::string s;
  for (isect::OffsetStrategy o : isect::kOffsetStrategies) s += (s.empty() ? "" : ", ") + std::string(isect::offset_strategy_name(o));
  return s;
}

// "X,Y,Z": three finite numbers.
isect::render::dvec3 parse_vec3(const std::string& opt, const std::string& v) {
  double x[3];
  std::size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    std::size_t used = 0;
    try {
      x[k] = std::stod(v.substr(pos), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    pos += used;
    if (!used || !std::isfinite(x[k]) || (k < 2 && (pos >= v.size() || v[pos] != ',')))
      throw isect::cli::Exit(2, opt + ": expected X,Y,Z (three finite numbers), got '" + v + "'");
    if (k < 2) ++pos;
  }
  if (pos != v.size()) throw isect::cli::Exit(2, opt + ": expected X,Y,Z (three finite numbers), got '" + v + "'");
  return {x[0], x[1], x[2]};
}

void run(const RenderArgs& a_in) {
  using namespace isect::render;
  RenderArgs a = a_in;
  if (!parse(a.aa, a.o.aa)) throw isect::cli::Exit(2, "--aa: unknown strategy '" + a.aa + "' (none, regular, random, stratified, adaptive, corners)");
  if (!parse(a.offset, a.o.offset)) throw isect::cli::Exit(2, "--offset: unknown strategy '" + a.offset + "' (" + offset_names() + ")");
  // Options that do not apply are refused, never recorded as if they applied.
  if (a.epsilon_given && !isect::offset_uses_epsilon(a.o.offset))
    throw isect::cli::Exit(2, "--epsilon does not apply to --offset " + a.offset + " (only eps-ray, eps-normal, scaled-eps use it)");
  if (a.spp_given && a.o.aa != PixelSampling::regular && a.o.aa != PixelSampling::random &&
      a.o.aa != PixelSampling::stratified)
    throw isect::cli::Exit(2, "--spp does not apply to --aa " + a.aa + " (only regular, random, stratified take it)");
  if (a.map_scale != "linear" && a.map_scale != "log") throw isect::cli::Exit(2, "--map-scale: linear or log");
  if ((a.map_overlay || a.map_scale != "linear") && a.maps.empty())
    throw isect::cli::Exit(2, "--map-scale and --map-overlay apply to --maps DIR only");
  if (!parse(a.light, a.o.light_sampling)) throw isect::cli::Exit(2, "--light-sampling: unknown '" + a.light + "' (regular, random, stratified)");
  if (a.precision != "f32" && a.precision != "f64") throw isect::cli::Exit(2, "--precision: f32 or f64");
  if (a.leaves != "batched" && a.leaves != "scalar") throw isect::cli::Exit(2, "--leaves: batched or scalar");
  if (a.heightfield != "cells" && a.heightfield != "triangles")
    throw isect::cli::Exit(2, "--heightfield: cells or triangles");
  a.o.scalar_leaves = a.leaves == "scalar";
  a.o.f64 = a.precision == "f64";
  a.o.maps = !a.maps.empty();
  a.o.progress = !a.quiet;
  try {
    validate(a.o);
  } catch (const std::invalid_argument& e) {
    throw isect::cli::Exit(2, e.what());
  }
  if (!(a.scene_scale > 0) || !std::isfinite(a.scene_scale))
    throw isect::cli::Exit(2, "--scene-scale must be a finite number > 0");
  const dvec3 offset = a.scene_offset.empty() ? dvec3(0.0) : parse_vec3("--scene-offset", a.scene_offset);
  // Every output path is checked before the scene is loaded: a bad one fails at once, not after
  // the render (each file is then written beside its path and renamed over it).
  const std::string json_path = std::filesystem::path(a.out).replace_extension(".json").string();
  std::string spp_path = a.spp_map;
  if (spp_path.empty() && a.o.aa == PixelSampling::adaptive)
    spp_path = std::filesystem::path(a.out).replace_extension("").string() + ".spp.exr";
  try {
    isect::io::check_output_file(a.out, "--out");
    isect::io::check_output_file(json_path, "the statistics file");
    if (!a.png.empty()) isect::io::check_output_file(a.png, "--png");
    if (!spp_path.empty()) isect::io::check_output_file(spp_path, "--spp-map");
    if (!a.maps.empty() && std::filesystem::exists(a.maps) && !std::filesystem::is_directory(a.maps))
      throw isect::io::FileError("--maps " + a.maps + ": exists and is not a directory");
  } catch (const isect::io::FileError& e) {
    throw isect::cli::Exit(2, e.what());
  }
  Scene scene;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    scene = load_scene(a.scene);
  } catch (const SceneError& e) {
    throw isect::cli::Exit(2, std::string("bad scene: ") + e.what());
  } catch (const std::bad_alloc&) {
    throw isect::cli::Exit(2, "bad scene: " + a.scene + ": out of memory while loading it");
  }
  transform_scene(scene, a.scene_scale, offset);
  if (a.heightfield == "triangles") tessellate_heightfields(scene);
  a.o.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& n : scene.notes) std::cerr << "note: " << n << "\n";
  RenderResult r;
  {
    isect::cli::StopOnSignal stop;  // SIGINT and SIGTERM: the partial image is written, exit 1
    a.o.cancel = stop.flag();
    try {
      r = render(scene, a.o);
    } catch (const std::invalid_argument& e) {
      throw isect::cli::Exit(2, e.what());
    } catch (const std::bad_alloc&) {
      throw isect::cli::Exit(2, "render: out of memory: " + a.scene +
                                    " with these options (image size, samples) needs more memory than there is");
    }
  }
  if (!r.precision.resolved) std::cerr << "warning: " << r.precision.warning << "\n";
  // Each image is written to a temporary beside it and renamed over it: never half a file.
  auto atomically = [](const std::string& path, auto&& write) {
    const std::string tmp = isect::io::temp_path_beside(path);
    try {
      write(tmp);
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw;
    }
    isect::io::commit_temp(tmp, path);
  };
  atomically(a.out, [&](const std::string& p) { write_exr(r, p, a.scene, a.o, !a.no_times); });
  if (!a.png.empty()) atomically(a.png, [&](const std::string& p) { write_png(r, p); });
  if (!spp_path.empty()) atomically(spp_path, [&](const std::string& p) { write_spp_map(r, p); });
  if (a.o.maps)
    write_maps(r, a.maps, a.scene, a.o, a.map_scale == "log" ? MapScale::log : MapScale::linear, a.map_overlay);
  isect::io::write_file_atomic(json_path, stats_json(r, a.scene, a.o));
  std::cout << stats_text(r) << "wrote " << a.out << (a.png.empty() ? "" : ", " + a.png) << ", " << json_path
            << (a.o.maps ? ", maps in " + a.maps : "") << "\n";
  if (r.stats.interrupted) throw isect::cli::Exit(1, "interrupted: the partial image was written");
}

void add(CLI::App& root) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = root.add_subcommand("render", "Render a scene with the distribution ray tracer "
                                              "(SCENE: file.toml, file.nff or builtin:NAME[:SIZE])");
  c->add_option("scene", a->scene,
                "scene (builtin: balls, mount, cornell, dof, motion, softshadow; the epsilon lab's: thin, contact, "
                "grazing, terrain, far)")->required();
  using isect::io::kMaxImageSide;
  using isect::io::kMaxSamples;
  isect::cli::add_int(c, "--width", a->o.width, 1, kMaxImageSide, "image width (default: the scene's, else 256)");
  isect::cli::add_int(c, "--height", a->o.height, 1, kMaxImageSide, "image height");
  isect::cli::add_int(c, "--spp", a->o.spp, 1, kMaxSamples, "pixel samples (regular/random/stratified only)")
      ->each([a](const std::string&) { a->spp_given = true; });
  c->add_option("--aa", a->aa, "pixel sampling: none, regular, random, stratified, adaptive, corners (SPD)");
  isect::cli::add_real(c, "--contrast", a->o.adaptive_threshold, 0, 1, "adaptive: contrast threshold");
  isect::cli::add_int(c, "--adaptive-depth", a->o.adaptive_depth, 0, isect::io::kMaxAdaptiveDepth,
                      "adaptive: subdivision levels below a pixel");
  c->add_option("--light-sampling", a->light, "area lights: regular, random, stratified");
  isect::cli::add_int(c, "--light-samples", a->o.light_samples, 1, kMaxSamples,
                      "shadow rays per area light per shading point");
  isect::cli::add_int(c, "--glossy-samples", a->o.glossy_samples, 1, kMaxSamples, "glossy rays per glossy shading point");
  isect::cli::add_threads(c, "--threads", a->o.threads, "threads (0 = all)");
  isect::cli::add_seed(c, "--seed", a->o.seed, "seed of every sample stream");
  isect::cli::add_int(c, "--max-depth", a->o.max_depth, 0, isect::io::kMaxDepth, "ray-tree depth (0 = the scene's)");
  c->add_option("--out", a->out, "EXR output (linear float, metadata); statistics JSON beside it");
  c->add_option("--png", a->png, "PNG output (sRGB, clamped)");
  c->add_option("--spp-map", a->spp_map, "samples-per-pixel EXR (always written for --aa adaptive)");
  c->add_option("--maps", a->maps,
                "judge every secondary ray against the certified reference; write the class maps "
                "(maps.exr, <class>.png) to this directory and the rates to the summary and JSON");
  c->add_option("--map-scale", a->map_scale, "maps' PNG scale: linear (0..1) or log (1e-4..1)")->capture_default_str();
  c->add_flag("--map-overlay", a->map_overlay, "draw the maps' PNGs over the rendered image");
  c->add_option("--offset", a->offset, "secondary-ray strategy: " + offset_names())->capture_default_str();
  isect::cli::add_real(c, "--epsilon", a->o.epsilon, 0, 1e300,
                       "epsilon of eps-ray, eps-normal, scaled-eps (finite, >= 0; default 1e-4)")
      ->each([a](const std::string&) { a->epsilon_given = true; });
  isect::cli::add_real(c, "--scene-scale", a->scene_scale, 0x1p-1000, 1e300,
                       "scale the whole scene (camera and lights too) by S > 0 (default 1)");
  c->add_option("--scene-offset", a->scene_offset, "then move it by X,Y,Z (e.g. 1e7,0,0)");
  c->add_option("--triangle", a->o.triangle, "triangle method (registry name)");
  c->add_option("--sphere", a->o.sphere, "sphere method");
  c->add_option("--patch", a->o.patch,
                "patch method for patches and height-field cells (default: reshetov for general patches, "
                "bilinear for height-field cells; bilinear misses non-height-field patches by contract)");
  c->add_option("--box", a->o.box, "box method (BVH nodes and box primitives)");
  c->add_option("--precision", a->precision, "f32 or f64");
  c->add_option("--heightfield", a->heightfield,
                "height fields as cells (the 2D DDA and bilinear cells) or triangles (2 per cell, in the BVH)")
      ->capture_default_str();
  c->add_option("--leaves", a->leaves,
                "BVH leaf tests: batched (the methods' batched one-ray kernels, f32) or scalar (the registry's "
                "routines one primitive at a time); the same image")
      ->capture_default_str();
  c->add_flag("--primary-only", a->o.primary_only, "eye rays only (normals as colour)");
  c->add_flag("--no-times", a->no_times, "leave the times out of the EXR metadata (byte-identical files)");
  c->add_flag("--quiet", a->quiet, "no progress on stderr");
  c->callback([a] { run(*a); });
}

}  // namespace

ISECT_REGISTER_COMMAND(70, add);
#endif
