// Images (OpenImageIO), statistics text and JSON.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "isect/render.hpp"

namespace isect::render {
namespace {

const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

void write_buf(const OIIO::ImageBuf& b, const std::string& path) {
  if (!b.write(path)) throw std::runtime_error("cannot write '" + path + "': " + b.geterror());
}

float srgb(float x) {
  x = std::clamp(x, 0.f, 1.f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

// A rate map colour-mapped with inferno, scaled to [0, max], with a legend strip below.
void write_map_png(const std::vector<float>& rate, int W, int H, const std::string& title, const std::string& path) {
  float mx = 0;
  for (float r : rate) mx = std::max(mx, r);
  const float scale = mx > 0 ? 1.f / mx : 1.f;
  const int legend = 40;
  OIIO::ImageBuf gray(OIIO::ImageSpec(W, H + legend, 1, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float v = rate[std::size_t(y) * W + x] * scale;
      gray.setpixel(x, y, &v, 1);
    }
  // Gradient bar 0 .. max across the width.
  for (int y = H + 4; y < H + 14; ++y)
    for (int x = 0; x < W; ++x) {
      const float v = W > 1 ? float(x) / float(W - 1) : 0.f;
      gray.setpixel(x, y, &v, 1);
    }
  OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::color_map(gray, 0, "inferno");
  // Black background behind the text.
  const float black[3] = {0, 0, 0};
  OIIO::ImageBufAlgo::fill(rgb, black, OIIO::ROI(0, W, H + 14, H + legend, 0, 1, 0, 3));
  OIIO::ImageBufAlgo::fill(rgb, black, OIIO::ROI(0, W, H, H + 4, 0, 1, 0, 3));
  char txt[160];
  std::snprintf(txt, sizeof txt, "%s: 0 .. %.3g", title.c_str(), double(mx));
  const float white[3] = {1, 1, 1};
  const int fs = std::clamp(W / 16, 8, 16);
  if (std::filesystem::exists(kFont))
    OIIO::ImageBufAlgo::render_text(rgb, 2, H + legend - 6, txt, fs, kFont, white);
  OIIO::ImageBuf out;
  out.copy(rgb, OIIO::TypeDesc::UINT8);
  write_buf(out, path);
}

}  // namespace

void write_exr(const RenderResult& r, const std::string& path, const std::string& scene_spec,
               const RenderOptions& opt, bool with_times) {
  OIIO::ImageSpec spec(r.width, r.height, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  spec.attribute("isect:scene", scene_spec);
  spec.attribute("isect:methods", r.methods);
  spec.attribute("isect:precision", opt.f64 ? "f64" : "f32");
  spec.attribute("isect:offset", name_of(opt.offset));
  spec.attribute("isect:epsilon", float(opt.epsilon));
  spec.attribute("isect:aa", name_of(opt.aa));
  spec.attribute("isect:spp", opt.spp);
  spec.attribute("isect:seed", std::to_string(opt.seed));
  spec.attribute("isect:interrupted", r.stats.interrupted ? 1 : 0);
  if (with_times) {
    char t[128];
    std::snprintf(t, sizeof t, "load %.6f s, build %.6f s, trace %.6f s", r.stats.t_load, r.stats.t_build,
                  r.stats.t_trace);
    spec.attribute("isect:times", t);
    spec.attribute("DateTime", [] {
      char d[32];
      const std::time_t now = std::time(nullptr);
      std::strftime(d, sizeof d, "%Y:%m:%d %H:%M:%S", std::localtime(&now));
      return std::string(d);
    }());
  }
  // Without times the file must depend on the pixels and the options only (byte-identical across
  // thread counts): the EXR writer stamps the current DateTime unless one is given, so an empty
  // one is given ("no time recorded").
  if (!with_times) spec.attribute("DateTime", "");
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, r.rgb.data()) || !out->close())
    throw std::runtime_error("cannot write '" + path + "': " + (out ? out->geterror() : OIIO::geterror()));
}

void write_png(const RenderResult& r, const std::string& path) {
  OIIO::ImageBuf b(OIIO::ImageSpec(r.width, r.height, 3, OIIO::TypeDesc::UINT8));
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const float* p = &r.rgb[3 * (std::size_t(y) * r.width + x)];
      const float c[3] = {srgb(p[0]), srgb(p[1]), srgb(p[2])};
      b.setpixel(x, y, c, 3);
    }
  write_buf(b, path);
}

void write_spp_map(const RenderResult& r, const std::string& path) {
  OIIO::ImageSpec spec(r.width, r.height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"spp"};
  OIIO::ImageBuf b(spec, const_cast<float*>(r.spp.data()));
  write_buf(b, path);
}

void write_maps(const RenderResult& r, const std::string& dir) {
  if (r.self_hit_rate.empty()) throw std::runtime_error("the render did not collect maps (maps = false)");
  std::filesystem::create_directories(dir);
  OIIO::ImageSpec spec(r.width, r.height, 3, OIIO::TypeDesc::FLOAT);
  // EXR stores channels sorted by name: keep them in that order so every reader agrees.
  spec.channelnames = {"acne_rate", "self_hit_rate", "spp"};
  OIIO::ImageBuf b(spec);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const std::size_t i = std::size_t(y) * r.width + x;
      const float v[3] = {r.acne_rate[i], r.self_hit_rate[i], r.spp[i]};
      b.setpixel(x, y, v, 3);
    }
  write_buf(b, (std::filesystem::path(dir) / "maps.exr").string());
  write_map_png(r.self_hit_rate, r.width, r.height, "self-hit rate",
                (std::filesystem::path(dir) / "selfhit.png").string());
  write_map_png(r.acne_rate, r.width, r.height, "acne rate", (std::filesystem::path(dir) / "acne.png").string());
}

std::string stats_text(const RenderResult& r) {
  const RenderStats& s = r.stats;
  std::ostringstream o;
  o << "image        " << r.width << "x" << r.height << (s.interrupted ? " (INTERRUPTED: partial)" : "") << "\n"
    << "methods      " << r.methods << "\n"
    << "effects      lens=" << r.plan.lens << " time=" << r.plan.time << " area_lights=" << r.plan.area_lights
    << " glossy=" << r.plan.glossy << "\n"
    << "rays         primary " << s.primary << " (hit " << s.primary_hits << "), shadow " << s.shadow
    << ", reflection " << s.reflection << ", refraction " << s.refraction << ", glossy " << s.glossy
    << ", total " << s.total_rays() << "\n"
    << "samples      pixel " << s.pixel_samples << ", lens " << s.lens_samples << ", time " << s.time_samples
    << ", area-light " << s.light_samples << ", glossy " << s.glossy_samples << "\n";
  o << "tests       ";
  for (const auto& [k, v] : s.tests) o << " " << k << " " << v << ";";
  o << "\nbvh nodes    " << s.bvh_nodes << "\n";
  if (!s.node_test_rays.empty()) {
    o << "node test    slab_robust_rcp rays:";
    for (const auto& [k, v] : s.node_test_rays) o << " " << k << " " << v << ";";
    o << "\n";
  }
  if (s.secondary_checked || s.shadow_checked)
    o << "self-hits    " << s.self_hits << " of " << s.secondary_checked << " checked secondary rays; acne "
      << s.acne << " of " << s.shadow_checked << " checked shadow rays\n";
  char t[256];
  std::snprintf(t, sizeof t, "time         load %.3f s, build %.3f s, trace %.3f s; %.3g rays/s; peak %.1f MB\n",
                s.t_load, s.t_build, s.t_trace, s.rays_per_second, s.peak_rss_kb / 1024.0);
  o << t;
  for (const std::string& n : r.notes) o << "note         " << n << "\n";
  return o.str();
}

std::string stats_json(const RenderResult& r, const std::string& scene_spec, const RenderOptions& opt) {
  const RenderStats& s = r.stats;
  nlohmann::ordered_json j;
  j["scene"] = scene_spec;
  j["width"] = r.width;
  j["height"] = r.height;
  j["methods"] = r.methods;
  j["precision"] = opt.f64 ? "f64" : "f32";
  j["offset"] = name_of(opt.offset);
  j["epsilon"] = opt.epsilon;
  j["aa"] = name_of(opt.aa);
  j["spp"] = opt.spp;
  j["light_sampling"] = name_of(opt.light_sampling);
  j["light_samples"] = opt.light_samples;
  j["seed"] = opt.seed;
  j["threads"] = opt.threads;
  j["interrupted"] = s.interrupted;
  j["effects"] = {{"lens", r.plan.lens}, {"time", r.plan.time}, {"area_lights", r.plan.area_lights},
                  {"glossy", r.plan.glossy}};
  j["rays"] = {{"primary", s.primary}, {"primary_hits", s.primary_hits}, {"shadow", s.shadow},
               {"reflection", s.reflection}, {"refraction", s.refraction}, {"glossy", s.glossy},
               {"total", s.total_rays()}};
  j["samples"] = {{"pixel", s.pixel_samples}, {"lens", s.lens_samples}, {"time", s.time_samples},
                  {"area_light", s.light_samples}, {"glossy", s.glossy_samples}};
  j["tests"] = s.tests;
  j["bvh_nodes_visited"] = s.bvh_nodes;
  j["node_test_rays"] = s.node_test_rays;
  j["self_hits"] = {{"secondary_checked", s.secondary_checked}, {"self_hits", s.self_hits},
                    {"shadow_checked", s.shadow_checked}, {"acne", s.acne}};
  j["times"] = {{"load", s.t_load}, {"build", s.t_build}, {"trace", s.t_trace}};
  j["rays_per_second"] = s.rays_per_second;
  j["peak_memory_kb"] = s.peak_rss_kb;
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace isect::render
