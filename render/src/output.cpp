// Images (image.hpp), statistics text and JSON.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "image.hpp"
#include "isect/render.hpp"

namespace isect::render {
namespace {

float srgb(float x) {
  x = std::clamp(x, 0.f, 1.f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
}

// The run's description as metadata (EXR attributes, PNG text chunks).
void describe(image::Attributes& spec, const RenderResult& r, const std::string& scene_spec, const RenderOptions& opt) {
  spec.set("isect:scene", scene_spec);
  spec.set("isect:methods", r.methods);
  spec.set("isect:precision", opt.f64 ? "f64" : "f32");
  spec.set("isect:offset", name_of(opt.offset));
  // epsilon only where the strategy uses it (never recorded as if it applied)
  if (offset_uses_epsilon(opt.offset)) spec.set("isect:epsilon", float(opt.epsilon));
  spec.set("isect:aa", name_of(opt.aa));
  spec.set("isect:spp", r.plan.pixel_samples);
  spec.set("isect:seed", std::to_string(opt.seed));
}

// A class's rate map on a fixed scale (linear 0 .. 1, or log10 from 1e-4 to 1; 0 is black in
// both), colour-mapped with inferno, optionally over the rendered image (dimmed to grey where the
// rate is 0), with a legend strip below: the gradient and its scale.
void write_map_png(const RenderResult& r, const std::vector<float>& rate, const std::string& title, MapScale scale,
                   bool overlay, const std::string& scene_spec, const RenderOptions& opt, const std::string& path) {
  const int W = r.width, H = r.height;
  const int legend = 40;
  auto level = [&](float v) -> float {
    if (!(v > 0)) return 0.f;
    if (scale == MapScale::linear) return std::clamp(v, 0.f, 1.f);
    return std::clamp(float((std::log10(double(v)) + 4.0) / 4.0), 0.f, 1.f);  // 1e-4 .. 1
  };
  image::Image gray(W, H + legend, 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) *gray.at(x, y) = level(rate[std::size_t(y) * W + x]);
  for (int y = H + 4; y < H + 14; ++y)
    for (int x = 0; x < W; ++x) *gray.at(x, y) = W > 1 ? float(x) / float(W - 1) : 0.f;
  image::Image rgb = image::color_map_inferno(gray);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      if (rate[i] > 0) continue;
      float* c = rgb.at(x, y);
      c[0] = c[1] = c[2] = 0;
      if (overlay) {  // the image in grey, dimmed, where the class does not occur
        const float* p = &r.rgb[3 * i];
        c[0] = c[1] = c[2] = 0.5f * srgb(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
      }
    }
  for (int y = H; y < H + legend; ++y)  // black around the gradient strip
    if (y < H + 4 || y >= H + 14)
      for (int x = 0; x < W; ++x) std::fill_n(rgb.at(x, y), 3, 0.f);
  char txt[200];
  std::snprintf(txt, sizeof txt, "%s: %s", title.c_str(), scale == MapScale::linear ? "0 .. 1" : "1e-4 .. 1 (log)");
  const float white[3] = {1, 1, 1};
  const int fs = std::clamp(W / 16, 8, 16);
  image::draw_text(rgb, 2, H + legend - 6, txt, fs, white);
  image::Attributes spec;
  describe(spec, r, scene_spec, opt);
  spec.set("isect:map", title);
  spec.set("isect:map_scale", scale == MapScale::linear ? "linear 0..1" : "log 1e-4..1");
  image::write(path, rgb, image::Pixel::u8, spec);
}

void add_counts(nlohmann::ordered_json& j, const ClassCounts& c) {
  const std::uint64_t n = c.total();
  j["rays"] = n;
  for (int k = 0; k < kRayClassCount; ++k) {
    double lo, hi;
    wilson95(c.n[std::size_t(k)], n, lo, hi);
    j[kRayClassNames[k]] = {{"count", c.n[std::size_t(k)]},
                            {"rate", n ? double(c.n[std::size_t(k)]) / double(n) : 0.0},
                            {"ci95", {lo, hi}}};
  }
}

}  // namespace

void write_exr(const RenderResult& r, const std::string& path, const std::string& scene_spec,
               const RenderOptions& opt, bool with_times) {
  image::Attributes spec;
  spec.set("compression", "zip");
  describe(spec, r, scene_spec, opt);
  spec.set("isect:interrupted", r.stats.interrupted ? 1 : 0);
  if (with_times) {
    char t[128];
    std::snprintf(t, sizeof t, "load %.6f s, build %.6f s, trace %.6f s", r.stats.t_load, r.stats.t_build,
                  r.stats.t_trace);
    spec.set("isect:times", t);
    spec.set("DateTime", [] {
      char d[32];
      const std::time_t now = std::time(nullptr);
      std::strftime(d, sizeof d, "%Y:%m:%d %H:%M:%S", std::localtime(&now));
      return std::string(d);
    }());
  }
  // Without times the file must depend on the pixels and the options only (byte-identical across
  // thread counts): the EXR writer stamps the current DateTime unless one is given, so an empty
  // one is given ("no time recorded").
  if (!with_times) spec.set("DateTime", "");
  image::Image img(r.width, r.height, 3);
  img.px = r.rgb;
  image::write(path, img, image::Pixel::f32, spec);
}

void write_png(const RenderResult& r, const std::string& path) {
  image::Image b(r.width, r.height, 3);
  for (std::size_t i = 0; i < b.px.size(); ++i) b.px[i] = srgb(r.rgb[i]);
  image::write(path, b, image::Pixel::u8);
}

void write_spp_map(const RenderResult& r, const std::string& path) {
  image::Image b(r.width, r.height, 1);
  b.px = r.spp;
  b.channel_names = {"spp"};
  image::write(path, b, image::Pixel::f32);
}

void wilson95(std::uint64_t k, std::uint64_t n, double& lo, double& hi) {
  if (n == 0) { lo = 0; hi = 1; return; }
  const double z = 1.959963984540054, p = double(k) / double(n), nn = double(n);
  const double den = 1 + z * z / nn, centre = (p + z * z / (2 * nn)) / den;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / den;
  lo = std::max(0.0, centre - half);
  hi = std::min(1.0, centre + half);
  if (k == 0) lo = 0;
  if (k == n) hi = 1;
}

void write_maps(const RenderResult& r, const std::string& dir, const std::string& scene_spec, const RenderOptions& opt,
                MapScale scale, bool overlay) {
  if (r.secondary.empty()) throw std::runtime_error("the render did not judge its secondary rays (maps = false)");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir + "': " + ec.message());
  // EXR stores channels sorted by name: keep them in that order so every reader agrees.
  std::vector<std::pair<std::string, const std::vector<float>*>> ch;
  for (int k = 0; k < kRayClassCount; ++k) ch.push_back({std::string(kRayClassNames[k]), &r.class_rate[std::size_t(k)]});
  ch.push_back({"secondary_rays", &r.secondary});
  ch.push_back({"spp", &r.spp});
  std::sort(ch.begin(), ch.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  image::Image b(r.width, r.height, int(ch.size()));
  for (const auto& c : ch) b.channel_names.push_back(c.first);
  image::Attributes spec;
  spec.set("compression", "zip");
  describe(spec, r, scene_spec, opt);
  spec.set("isect:channels", "per class: the fraction of the pixel's secondary rays in it; secondary_rays: their count");
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const std::size_t i = std::size_t(y) * r.width + x;
      for (std::size_t c = 0; c < ch.size(); ++c) b.at(x, y)[c] = (*ch[c].second)[i];
    }
  image::write((std::filesystem::path(dir) / "maps.exr").string(), b, image::Pixel::f32, spec);
  for (int k = 1; k < kRayClassCount; ++k)
    write_map_png(r, r.class_rate[std::size_t(k)], std::string(kRayClassNames[k]) + " rate", scale, overlay, scene_spec,
                  opt, (std::filesystem::path(dir) / (std::string(kRayClassNames[k]) + ".png")).string());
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
  o << "geometry     " << s.geometry_bytes << " bytes (primitives, BVH, leaf packs)\n";
  if (!s.node_test_rays.empty()) {
    o << "node test    rays per form:";
    for (const auto& [k, v] : s.node_test_rays) o << " " << k << " " << v << ";";
    o << "\n";
  }
  if (s.check.on) {
    const ClassCounts& a = s.check.all;
    const std::uint64_t n = a.total();
    o << "secondary    " << n << " rays judged against the certified reference (every one: "
      << s.shadow + s.reflection + s.refraction + s.glossy << " traced)\n";
    auto line = [&](const char* label, const ClassCounts& c) {
      const std::uint64_t m = c.total();
      if (!m) return;
      o << "  " << label << " (" << m << "):";
      for (int k = 0; k < kRayClassCount; ++k) {
        if (!c.n[std::size_t(k)] && k != 0) continue;
        double lo, hi;
        wilson95(c.n[std::size_t(k)], m, lo, hi);
        char b[160];
        std::snprintf(b, sizeof b, " %s %llu (%.3g%%, 95%% %.3g..%.3g%%)", kRayClassNames[k],
                      static_cast<unsigned long long>(c.n[std::size_t(k)]), 100.0 * double(c.n[std::size_t(k)]) / double(m),
                      100 * lo, 100 * hi);
        o << b;
      }
      o << "\n";
    };
    line("all", a);
    for (int k = 0; k < 4; ++k) line(kRayKindNames[k], s.check.by_ray[std::size_t(k)]);
    for (int k = 0; k < 6; ++k) line((std::string("from ") + kPrimKindNames[k]).c_str(), s.check.by_prim[std::size_t(k)]);
    if (a.n[kRayClassCount - 1]) {
      o << "  undecided:";
      for (int k = 0; k < kUndecidedCount; ++k)
        if (s.check.undecided[std::size_t(k)]) o << " " << kUndecidedNames[k] << " " << s.check.undecided[std::size_t(k)];
      o << "\n";
    }
  }
  if (!r.precision.resolved) o << "WARNING      " << r.precision.warning << "\n";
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
  if (offset_uses_epsilon(opt.offset)) j["epsilon"] = opt.epsilon;
  j["aa"] = name_of(opt.aa);
  j["spp"] = r.plan.pixel_samples;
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
  if (s.check.on) {
    nlohmann::ordered_json c;
    c["secondary_rays_traced"] = s.shadow + s.reflection + s.refraction + s.glossy;
    nlohmann::ordered_json all;
    add_counts(all, s.check.all);
    c["all"] = all;
    for (int k = 0; k < 4; ++k) {
      nlohmann::ordered_json x;
      add_counts(x, s.check.by_ray[std::size_t(k)]);
      c["by_ray"][kRayKindNames[k]] = x;
    }
    for (int k = 0; k < 6; ++k) {
      if (!s.check.by_prim[std::size_t(k)].total()) continue;
      nlohmann::ordered_json x;
      add_counts(x, s.check.by_prim[std::size_t(k)]);
      c["by_primitive_left"][kPrimKindNames[k]] = x;
    }
    for (int k = 0; k < kUndecidedCount; ++k) c["undecided_reasons"][kUndecidedNames[k]] = s.check.undecided[std::size_t(k)];
    j["check"] = c;
  } else {
    j["check"] = nullptr;  // secondary rays were not judged (no --maps)
  }
  j["precision_check"] = {{"extent", r.precision.extent},
                          {"ulp", r.precision.ulp},
                          {"resolvable_feature", r.precision.resolvable},
                          {"smallest_feature", r.precision.smallest_feature},
                          {"smallest_object", r.precision.smallest_what},
                          {"resolved", r.precision.resolved},
                          {"warning", r.precision.warning}};
  j["times"] = {{"load", s.t_load}, {"build", s.t_build}, {"setup", s.t_setup}, {"trace", s.t_trace}};
  j["rays_per_second"] = s.rays_per_second;
  j["peak_memory_kb"] = s.peak_rss_kb;
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace isect::render
