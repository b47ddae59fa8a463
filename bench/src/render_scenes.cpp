// The scenes `isect bench render` writes: a fractal terrain as an OBJ mesh (shared vertices,
// vertex normals) in a TOML scene with a light and four mirror spheres (isect/render_bench.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "isect/render_bench.hpp"

namespace isect {

namespace {

// Diamond-square heights on a (cells + 1)^2 grid (cells a power of two), amplitude halving by
// `rough` per level; a seeded splitmix64 stream, so the terrain is the same everywhere.
std::vector<double> fractal(int cells, std::uint64_t seed, double rough) {
  std::uint64_t s = seed;
  auto rnd = [&] {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1p-53 * 2 - 1;
  };
  const int n = cells + 1;
  std::vector<double> h(std::size_t(n) * std::size_t(n), 0.0);
  auto at = [&](int i, int j) -> double& { return h[std::size_t(j) * std::size_t(n) + std::size_t(i)]; };
  double amp = 1.0;
  for (int step = cells; step > 1; step /= 2, amp *= rough) {
    const int half = step / 2;
    for (int j = half; j < n; j += step)
      for (int i = half; i < n; i += step)
        at(i, j) = 0.25 * (at(i - half, j - half) + at(i + half, j - half) + at(i - half, j + half) + at(i + half, j + half)) +
                   amp * rnd();
    for (int j = 0; j < n; j += half)
      for (int i = (j / half) % 2 ? 0 : half; i < n; i += step) {
        double sum = 0;
        int k = 0;
        if (i >= half) { sum += at(i - half, j); ++k; }
        if (i + half < n) { sum += at(i + half, j); ++k; }
        if (j >= half) { sum += at(i, j - half); ++k; }
        if (j + half < n) { sum += at(i, j + half); ++k; }
        at(i, j) = sum / k + amp * rnd();
      }
  }
  return h;
}

}  // namespace

std::string write_terrain_scene(const std::string& dir, int cells) {
  if (cells < 2 || cells > 4096 || (cells & (cells - 1)))
    throw std::invalid_argument("terrain: cells must be a power of two in 2..4096");
  std::filesystem::create_directories(dir);
  const std::vector<double> h = fractal(cells, 13, 0.55);
  const int n = cells + 1;
  const double size = 4.0, height = 0.6;
  auto P = [&](int i, int j) {
    return std::array<double, 3>{-size / 2 + size * i / cells, -size / 2 + size * j / cells,
                                 height * h[std::size_t(j) * std::size_t(n) + std::size_t(i)]};
  };
  const std::string obj = (std::filesystem::path(dir) / "terrain.obj").string();
  {
    std::ofstream f(obj);
    f.precision(9);
    f << "# isect bench render: a " << cells << "x" << cells << " fractal terrain, " << 2 * cells * cells
      << " triangles\n";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto p = P(i, j);
        f << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {  // the normal of the central differences
        const auto a = P(std::max(i - 1, 0), j), b = P(std::min(i + 1, cells), j);
        const auto c = P(i, std::max(j - 1, 0)), d = P(i, std::min(j + 1, cells));
        const double dx = (b[2] - a[2]) / (b[0] - a[0]), dy = (d[2] - c[2]) / (d[1] - c[1]);
        const double l = std::sqrt(dx * dx + dy * dy + 1);
        f << "vn " << -dx / l << ' ' << -dy / l << ' ' << 1 / l << '\n';
      }
    auto idx = [&](int i, int j) { return std::to_string(j * n + i + 1); };
    auto corner = [&](int i, int j) { return idx(i, j) + "//" + idx(i, j); };
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        f << "f " << corner(i, j) << ' ' << corner(i + 1, j) << ' ' << corner(i + 1, j + 1) << '\n';
        f << "f " << corner(i, j) << ' ' << corner(i + 1, j + 1) << ' ' << corner(i, j + 1) << '\n';
      }
    if (!f) throw std::runtime_error("terrain: cannot write " + obj);
  }
  const std::string toml = (std::filesystem::path(dir) / "terrain.toml").string();
  std::ofstream t(toml);
  t << "# isect bench render: the OBJ terrain, a point light and four mirror spheres.\n"
       "[camera]\nfrom = [-2.6, -3.4, 2.2]\nat = [0, 0, 0]\nup = [0, 0, 1]\nfov = 45\n\n"
       "[materials.rock]\ntype = \"diffuse\"\ncolor = [0.7, 0.62, 0.5]\n\n"
       "[materials.chrome]\ntype = \"mirror\"\ntint = [0.9, 0.9, 0.9]\n\n"
       "[[lights]]\ntype = \"point\"\nposition = [-4, -6, 8]\ncolor = [1, 1, 1]\nfalloff = \"none\"\n\n"
       "[[objects]]\ntype = \"mesh\"\nmaterial = \"rock\"\nfile = \"terrain.obj\"\n\n";
  const double cs[4][4] = {{-0.8, -0.6, 0.9, 0.35}, {0.7, -0.9, 0.9, 0.3}, {0.3, 0.6, 1.0, 0.4}, {-0.6, 0.9, 0.9, 0.25}};
  for (const auto& c : cs)
    t << "[[objects]]\ntype = \"sphere\"\nmaterial = \"chrome\"\ncenter = [" << c[0] << ", " << c[1] << ", " << c[2]
      << "]\nradius = " << c[3] << "\n\n";
  if (!t) throw std::runtime_error("terrain: cannot write " + toml);
  return toml;
}

}  // namespace isect
