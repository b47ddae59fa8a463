// Render options: the names of the sampling and offset strategies, and the effect plan (which
// sample dimensions a scene and its options call for, decided once per run).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "isect/numbers.hpp"
#include "isect/render.hpp"
#include "options.hpp"

namespace isect::render {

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

namespace {
void range(const char* name, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw std::invalid_argument(std::string(name) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                                " (got " + std::to_string(v) + ")");
}
void finite_nonneg(const char* name, double v) {
  if (!(v >= 0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(name) + " must be a finite number >= 0 (got " + std::to_string(v) + ")");
}
}  // namespace

void validate(const RenderOptions& o) {
  range("--width", o.width, 0, io::kMaxImageSide);
  range("--height", o.height, 0, io::kMaxImageSide);
  range("--spp", o.spp, 1, io::kMaxSamples);
  range("--light-samples", o.light_samples, 1, io::kMaxSamples);
  range("--glossy-samples", o.glossy_samples, 1, io::kMaxSamples);
  range("--threads", o.threads, 0, io::max_threads());
  range("--max-depth", o.max_depth, 0, io::kMaxDepth);
  range("--adaptive-depth", o.adaptive_depth, 0, io::kMaxAdaptiveDepth);
  range("tile", o.tile, 1, 1 << 16);
  finite_nonneg("--epsilon", o.epsilon);
  finite_nonneg("--contrast", o.adaptive_threshold);
}

namespace detail {
int image_width(const Scene& sc, const RenderOptions& opt) {
  return opt.width > 0 ? opt.width : (sc.width > 0 ? sc.width : 256);
}
int image_height(const Scene& sc, const RenderOptions& opt) {
  if (opt.height > 0) return opt.height;
  if (opt.width > 0)
    return sc.width > 0 && sc.height > 0 ? std::max(1, int(std::lround(double(opt.width) * sc.height / sc.width)))
                                         : opt.width;
  return sc.height > 0 ? sc.height : 256;
}
}  // namespace detail

}  // namespace isect::render
