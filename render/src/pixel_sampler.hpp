// Pixel sampling: eye samples through the camera (lens and time samples in their strata), the
// pixel patterns (regular, random, stratified), the shared pixel-corner lattice of `corners` and
// Whitted/Mitchell adaptive supersampling, and the two-pass tile of primary-only eye rays.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <tbb/concurrent_hash_map.h>

#include "integrator.hpp"

namespace isect::render::detail {

template <class T> class PixelSampler {
 public:
  PixelSampler(const Frame<T>& fr, const Integrator<T>& in, const StopFlag& stop)
      : fr_(fr), in_(in), sc_(fr.sc), opt_(fr.opt), plan_(fr.plan), W_(fr.W), H_(fr.H), stop_(&stop) {
    G_ = opt_.aa == PixelSampling::adaptive ? 1 << std::clamp(opt_.adaptive_depth, 0, 8) : 1;
    const bool lattice = opt_.aa == PixelSampling::corners || opt_.aa == PixelSampling::adaptive;
    corner_grid_.assign(lattice ? std::size_t(W_ + 1) * (H_ + 1) : 0, dvec3(0.0));
  }

  void set_maps(PixelMaps* maps) { maps_ = maps; }
  const dvec3& corner(int i, int j) const { return corner_grid_[std::size_t(j) * (W_ + 1) + i]; }

  // Corner row j of the lattice (corners / adaptive), traced once and shared by the pixels that touch it.
  void corner_row(int j, ThreadStats& st) {
    for (int i = 0; i <= W_; ++i) corner_grid_[std::size_t(j) * (W_ + 1) + i] = lattice_sample(i * G_, j * G_, st);
  }

  Ray<T> camera_ray(double px, double py, double lx, double ly) const {
    dvec3 o, d;
    fr_.cam.ray(px, py, lx, ly, o, d);
    return {vec3<T>(T(o.x), T(o.y), T(o.z)), vec3<T>(T(d.x), T(d.y), T(d.z)), T(0),
            std::numeric_limits<T>::infinity()};
  }

  // camera_ray(x0 + k + 0.5, y + 0.5, 0, 0) for k < n: the same rays, from the camera's row of
  // directions (CameraModel::centre_dirs_f32) for a float pinhole.
  void camera_row(int x0, int y, int n, Ray<T>* rays) const {
    const CameraModel& c = fr_.cam;
    if (c.lens || !std::is_same_v<T, float>) {
      for (int k = 0; k < n; ++k) rays[k] = camera_ray(x0 + k + 0.5, y + 0.5, 0, 0);
      return;
    }
    constexpr int kMax = 64;
    float dx[kMax], dy[kMax], dz[kMax];
    const T o[3] = {T(c.cam.from.x), T(c.cam.from.y), T(c.cam.from.z)};
    for (int k0 = 0; k0 < n; k0 += kMax) {
      const int m = std::min(kMax, n - k0);
      c.centre_dirs_f32(x0 + k0, y, m, dx, dy, dz);
      for (int i = 0; i < m; ++i)
        rays[k0 + i] = {vec3<T>(o[0], o[1], o[2]), vec3<T>(T(dx[i]), T(dy[i]), T(dz[i])), T(0),
                        std::numeric_limits<T>::infinity()};
    }
  }

  // A tile of eye_sample(x + 0.5, y + 0.5, ...) with primary_only and no lens or time samples (the
  // same rays, counts and colours), in two passes: all closest hits of a row of the tile, then
  // their normal colours. The colour's chain of square roots and divisions then overlaps between
  // pixels instead of stalling each eye ray; the image is the same bits.
  void primary_tile(int x0, int y0, int x1, int y1, RenderResult& res, ThreadStats& st) const {
    constexpr int kRow = 64;
    Ray<T> rays[kRow];
    PrimHit<T> hits[kRow];
    const T tau = T(sc_.shutter_open);
    for (int y = y0; y < y1; ++y)
      for (int xs = x0; xs < x1; xs += kRow) {
        const int n = std::min(kRow, x1 - xs);
        // The rays first: written well before closest() copies them, so the copy's wide loads
        // find them in the cache rather than waiting on the narrow stores.
        camera_row(xs, y, n, rays);
        st.pixel_samples += std::uint64_t(n);
        st.primary += std::uint64_t(n);
        int k = 0;
        for (; k + 1 < n; k += 2) fr_.g.closest2(rays[k], rays[k + 1], tau, st.c, hits[k], hits[k + 1]);
        if (k < n) hits[k] = fr_.g.closest(rays[k], tau, st.c);
        dvec3 colour[kRow];
        if constexpr (std::is_same_v<T, float>) {
          for (int k = 0; k < n; k += 8) normal_colours8(fr_.g, rays + k, hits + k, std::min(8, n - k), tau, colour + k);
        } else {
          for (int k = 0; k < n; ++k)
            if (hits[k].hit) colour[k] = normal_colour(fr_.g, rays[k], hits[k], glm::normalize(D(rays[k].d)), tau);
        }
        for (int k = 0; k < n; ++k) {
          dvec3 c = sc_.background;
          if (hits[k].hit) {
            ++st.primary_hits;
            c = colour[k];
          }
          const std::size_t pi = std::size_t(y) * W_ + std::size_t(xs + k);
          res.rgb[3 * pi] = float(c.x); res.rgb[3 * pi + 1] = float(c.y); res.rgb[3 * pi + 2] = float(c.z);
          res.spp[pi] = 1.f;
        }
      }
  }

  // The pixel (x, y) by the run's pattern; `rays` = the eye rays it traced (adaptive: the distinct
  // lattice samples its estimate uses).
  dvec3 pixel(int x, int y, ThreadStats& st, int& rays) {
    if (opt_.aa == PixelSampling::adaptive) return adaptive_pixel(x, y, st, rays);
    const std::size_t pi = std::size_t(y) * W_ + x;
    PixelMaps* pm = maps_ ? &maps_[pi] : nullptr;
    const std::uint64_t before = st.primary;
    dvec3 sum(0.0);
    Pattern pat = Pattern::stratified;
    switch (opt_.aa) {
      case PixelSampling::none:
        sum = eye_sample(x + 0.5, y + 0.5, pi, 0, 1, st, pm);
        break;
      case PixelSampling::adaptive: break;  // above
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
          if ((*stop_)()) break;  // the caller drops an interrupted pixel
          Stream ps(opt_.seed, pi, std::uint64_t(s), kPixel);
          double u, v;
          square_sample(pat, s, n, ps, u, v);
          sum += eye_sample(x + u, y + v, pi, std::uint64_t(s), n, st, pm, plan_.lens ? &lp : nullptr,
                            plan_.time ? &tp : nullptr, s);
        }
        sum /= double(n);
        break;
      }
      case PixelSampling::corners: break;  // the corner lattice (run())
    }
    rays = int(st.primary - before);
    return sum;
  }

 private:
  // One eye sample at image position (px, py). `sample` keys the streams, (s, n) places the lens
  // and time samples in their strata (n = 0: unstratified).
  dvec3 eye_sample(double px, double py, std::uint64_t pixel, std::uint64_t sample, int n, ThreadStats& st,
                   PixelMaps* pm, const std::vector<int>* lens_perm = nullptr,
                   const std::vector<int>* time_perm = nullptr, int s = 0) const {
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
    Ctx<T> cx{pixel, sample, T(tau), pm, stop_};
    if (opt_.primary_only && !plan_.area_lights) return in_.primary_radiance(camera_ray(px, py, lx, ly), cx, st);
    return in_.radiance(camera_ray(px, py, lx, ly), 1, 1, cx, st, nullptr);
  }

  static double contrast(const dvec3& a, const dvec3& b) {
    double c = 0;
    for (int k = 0; k < 3; ++k) {
      const double s = a[k] + b[k];
      if (s > 0) c = std::max(c, std::fabs(a[k] - b[k]) / s);
    }
    return c;
  }

  // The sample at global lattice point (X, Y) (image position (X/G, Y/G)): its streams are keyed by
  // the point, not by a pixel, so every pixel that uses it sees the same value whoever traces it.
  // Its map counters go to the pixel (X/G, Y/G) clamped to the image.
  dvec3 lattice_sample(int X, int Y, ThreadStats& st) const {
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

  using SharedMap = tbb::concurrent_hash_map<std::uint64_t, dvec3>;
  const Frame<T>& fr_;
  const Integrator<T>& in_;
  const Scene& sc_;
  const RenderOptions& opt_;
  const EffectPlan& plan_;
  int W_ = 0, H_ = 0;
  const StopFlag* stop_;
  int G_ = 1;                       // adaptive lattice points per pixel side
  std::vector<dvec3> corner_grid_;  // corners/adaptive: the (W+1)(H+1) pixel-corner samples
  SharedMap shared_;                // adaptive: refinements on pixel edges
  PixelMaps* maps_ = nullptr;       // per-pixel map counters of the run (maps on)
};

}  // namespace isect::render::detail
