// traverse_cells: the visited cell sequence, by hand on the special rays and against a brute-force
// reference on random ones.
#include <catch2/catch.hpp>

#include <algorithm>
#include <tuple>
#include <vector>

#include "isect/heightfield.hpp"
#include "patch_test_util.hpp"

using namespace isect;
using namespace isect::test;

namespace {

using Cells = std::vector<Cell>;

template <class T> Cells walk(const Ray<T>& r, const GridSpec<T>& g) {
  Cells out;
  traverse_cells(r, g, [&](Cell c) {
    out.push_back(c);
    return out.size() < 100000;  // a runaway walk would fail the comparison, not hang
  });
  return out;
}

// Both precisions on the same (float-valued) input: the walk is exact, so they must agree.
Cells walk_both(vec3<float> o, vec3<float> d, float tmin = 0, float tmax = std::numeric_limits<float>::infinity(),
                GridSpec<float> g = {0, 0, 1, 1, 4, 3}) {
  const Cells c32 = walk(Ray<float>{o, d, tmin, tmax}, g);
  const GridSpec<double> gd{g.x0, g.y0, g.sx, g.sy, g.nx, g.ny};
  const Cells c64 = walk(Ray<double>{vec3<double>(o), vec3<double>(d), double(tmin), double(tmax)}, gd);
  CHECK(c32 == c64);
  return c32;
}

std::string show(const Cells& cs) {
  std::string s;
  for (const Cell& c : cs) s += "(" + std::to_string(c.i) + "," + std::to_string(c.j) + ")";
  return s;
}

// The reference: every cell whose closed box meets the xy segment in a piece of positive length,
// sorted by entry t (long double; exact for the small dyadic inputs used with it), except that a
// segment lying on an interior grid line belongs to the cells above that line only (the oracle's
// rule). A zero-length clipped range is not handled here (the hand-written tests cover it).
Cells brute(const Ray<float>& r, const GridSpec<float>& g, bool* tie = nullptr) {
  using L = long double;
  std::vector<std::tuple<L, int, int>> hits;
  const L ox = r.o.x, oy = r.o.y, dx = r.d.x, dy = r.d.y;
  auto axis = [](L o, L d, L a, L b, bool far_is_interior, L& ta, L& tb) {
    if (d == 0) {
      if (o < a || o > b) return false;
      if (o == b && far_is_interior) return false;  // on the line: the cell above owns it
      return true;
    }
    L t1 = (a - o) / d, t2 = (b - o) / d;
    if (t1 > t2) std::swap(t1, t2);
    ta = std::max(ta, t1);
    tb = std::min(tb, t2);
    return true;
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      L ta = r.tmin, tb = r.tmax;
      const L xa = L(g.x0) + L(i) * g.sx, xb = L(g.x0) + L(i + 1) * g.sx;
      const L ya = L(g.y0) + L(j) * g.sy, yb = L(g.y0) + L(j + 1) * g.sy;
      if (!axis(ox, dx, xa, xb, i + 1 < g.nx, ta, tb)) continue;
      if (!axis(oy, dy, ya, yb, j + 1 < g.ny, ta, tb)) continue;
      if (tb > ta) hits.emplace_back(ta, i, j);
    }
  std::sort(hits.begin(), hits.end());
  Cells out;
  for (std::size_t k = 0; k < hits.size(); ++k) {
    if (tie && k > 0 && std::get<0>(hits[k]) == std::get<0>(hits[k - 1])) *tie = true;
    out.push_back({std::get<1>(hits[k]), std::get<2>(hits[k])});
  }
  return out;
}

}  // namespace

TEST_CASE("traverse_cells: rays along and between grid rows, both directions", "[heightfield][dda]") {
  // 4 x 3 unit grid at the origin
  CHECK(show(walk_both({-1, 1.5f, 5}, {1, 0, 0})) == "(0,1)(1,1)(2,1)(3,1)");
  CHECK(show(walk_both({5, 1.5f, 5}, {-1, 0, 0})) == "(3,1)(2,1)(1,1)(0,1)");
  // along the interior line y = 1: the cells above it (oracle rule), in both directions
  CHECK(show(walk_both({-1, 1, 5}, {1, 0, 0})) == "(0,1)(1,1)(2,1)(3,1)");
  CHECK(show(walk_both({5, 1, 5}, {-2, 0, 0})) == "(3,1)(2,1)(1,1)(0,1)");
  // along the grid's outer edges y = 0 and y = 3 (clamped to the last row)
  CHECK(show(walk_both({-1, 0, 5}, {1, 0, 0})) == "(0,0)(1,0)(2,0)(3,0)");
  CHECK(show(walk_both({-1, 3, 5}, {1, 0, 0})) == "(0,2)(1,2)(2,2)(3,2)");
  // just outside the outer edge: nothing
  CHECK(walk_both({-1, next_up(3.0f), 5}, {1, 0, 0}).empty());
  CHECK(walk_both({-1, next_down(0.0f), 5}, {1, 0, 0}).empty());
}

TEST_CASE("traverse_cells: zero x direction (columns) and negative zero", "[heightfield][dda]") {
  CHECK(show(walk_both({2.5f, -1, 5}, {0, 1, 0})) == "(2,0)(2,1)(2,2)");
  CHECK(show(walk_both({2.5f, 7, 5}, {-0.0f, -3, 1})) == "(2,2)(2,1)(2,0)");
  CHECK(show(walk_both({2, -1, 5}, {0, 1, 0})) == "(2,0)(2,1)(2,2)");  // on the line x = 2
  CHECK(show(walk_both({4, -1, 5}, {0, 1, 0})) == "(3,0)(3,1)(3,2)");  // on the far edge
  CHECK(show(walk_both({0, -1, 5}, {0, 1, -1})) == "(0,0)(0,1)(0,2)");
}

TEST_CASE("traverse_cells: rays through grid corners go to the diagonal neighbour", "[heightfield][dda]") {
  CHECK(show(walk_both({-1, -1, 5}, {1, 1, 0})) == "(0,0)(1,1)(2,2)");
  CHECK(show(walk_both({5, 4, 5}, {-1, -1, 0})) == "(3,2)(2,1)(1,0)");
  CHECK(show(walk_both({0, 0, 5}, {1, 2, -1})) == "(0,0)(0,1)(1,2)");  // corner (1,2) at t = 1
  CHECK(show(walk_both({4, 0, 5}, {-1, 1, 0})) == "(3,0)(2,1)(1,2)");   // anti-diagonal
  // a scaled grid whose lines are not integers: x0 = -1.5, sx = 0.25, y0 = 2, sy = 0.5
  const GridSpec<float> g{-1.5f, 2, 0.25f, 0.5f, 8, 4};
  // through the corners (-1.25, 2.5), (-1.0, 3.0), ...: direction (0.25, 0.5)
  CHECK(show(walk_both({-1.5f, 2, 0}, {0.25f, 0.5f, 0}, 0, 100, g)) == "(0,0)(1,1)(2,2)(3,3)");
  // a hair beside the corner the ray visits one extra cell
  CHECK(show(walk_both({-1.5f, 2, 0}, {0.25f, next_up(0.5f), 0}, 0, 100, g)) ==
        "(0,0)(0,1)(1,1)(1,2)(2,2)(2,3)(3,3)");
  CHECK(show(walk_both({-1.5f, 2, 0}, {next_up(0.25f), 0.5f, 0}, 0, 100, g)) ==
        "(0,0)(1,0)(1,1)(2,1)(2,2)(3,2)(3,3)(4,3)");  // x passes -0.5 just before y reaches 4
}

TEST_CASE("traverse_cells: exact decisions resolve a sliver of 1e-45 beside a corner", "[heightfield][dda]") {
  const GridSpec<float> g{1, -0.5f, 0.5f, 0.25f, 4, 3};
  // leaves the grid exactly through the corner (2, -0.5)
  CHECK(show(walk_both({-1, 0, 0}, {1.5f, -0.25f, 0}, 0, 100, g)) == "(0,0)(1,0)");
  // one subnormal above: it crosses x = 2 a hair before reaching y = -0.5, so cell (2,0) is
  // entered for a length of ~1e-45
  CHECK(show(walk_both({-1, 0x1p-149f, 0}, {1.5f, -0.25f, 0}, 0, 100, g)) == "(0,0)(1,0)(2,0)");
  CHECK(show(walk_both({-1, -0x1p-149f, 0}, {1.5f, -0.25f, 0}, 0, 100, g)) == "(0,0)(1,0)");
}

TEST_CASE("traverse_cells: vertical rays visit their one cell", "[heightfield][dda]") {
  CHECK(show(walk_both({1.5f, 2.5f, 5}, {0, 0, -1})) == "(1,2)");
  CHECK(show(walk_both({1.5f, 2.5f, 5}, {0, 0, 3})) == "(1,2)");     // upwards too: xy does not move
  CHECK(show(walk_both({2, 1, 5}, {0, 0, -1})) == "(2,1)");          // on a corner: the cell above
  CHECK(show(walk_both({4, 3, 5}, {-0.0f, 0, -1})) == "(3,2)");      // far corner: clamped
  CHECK(walk_both({4.5f, 1, 5}, {0, 0, -1}).empty());
  CHECK(walk_both({1, -0.25f, 5}, {0, 0, -1}).empty());
}

TEST_CASE("traverse_cells: origin outside or inside, tmin and tmax cut the walk", "[heightfield][dda]") {
  CHECK(show(walk_both({1.5f, 1.5f, 0}, {1, 0, 0})) == "(1,1)(2,1)(3,1)");
  CHECK(show(walk_both({1.5f, 1.5f, 0}, {1, 0, 0}, -1)) == "(0,1)(1,1)(2,1)(3,1)");  // tmin < 0 reaches back
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 0, 2.5f)) == "(0,1)(1,1)");
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 0, 2)) == "(0,1)");        // tmax exactly on x = 1
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 2, 3.5f)) == "(1,1)(2,1)");  // tmin exactly on x = 1
  CHECK(show(walk_both({-1, 1.5f, 0}, {0.5f, 0, 0}, 0, 4)) == "(0,1)");      // non-unit: t in units of d
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 0, 1)) == "(0,1)");        // tmax on the grid's edge: one point
  CHECK(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 0, 0.5f).empty());
  CHECK(walk_both({-1, 1.5f, 0}, {-1, 0, 0}).empty());                     // pointing away
  CHECK(walk_both({-1, 5, 0}, {1, 0.1f, 0}).empty());                      // beside the grid
}

TEST_CASE("traverse_cells: a range of one point gives the cell containing it", "[heightfield][dda]") {
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 2.5f, 2.5f)) == "(1,1)");
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 3, 3)) == "(2,1)");      // on x = 2: the cell above
  CHECK(show(walk_both({5, 1.5f, 0}, {-1, 0, 0}, 3, 3)) == "(2,1)");      // same point, other way
  CHECK(show(walk_both({-1, 2, 0}, {1, 1, 0})) == "(0,2)");               // touches the corner (0,3)
  CHECK(show(walk_both({5, 1, 0}, {-1, -1, 0})) == "(3,0)");              // touches the corner (4,0)
  CHECK(show(walk_both({-1, 1.5f, 0}, {1, 0, 0}, 0, 1)) == "(0,1)");      // tmax where it enters
  CHECK(show(walk_both({5, 1.5f, 0}, {-1, 0, 0}, 0, 1)) == "(3,1)");
}

TEST_CASE("traverse_cells: invalid rays and grids visit nothing, visit can stop the walk", "[heightfield][dda]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const GridSpec<float> g{0, 0, 1, 1, 4, 3};
  CHECK(walk(Ray<float>{{nan, 1.5f, 0}, {1, 0, 0}, 0, inf}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {inf, 0, 0}, 0, inf}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, nan, 0}, 0, inf}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, nan, inf}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, nan}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {0, 0, 0}, 0, inf}, g).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, inf}, GridSpec<float>{0, 0, 0, 1, 4, 3}).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, inf}, GridSpec<float>{0, 0, 1, -1, 4, 3}).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, inf}, GridSpec<float>{0, 0, 1, 1, 0, 3}).empty());
  CHECK(walk(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, inf}, GridSpec<float>{nan, 0, 1, 1, 4, 3}).empty());
  int n = 0;
  traverse_cells(Ray<float>{{-1, 1.5f, 0}, {1, 0, 0}, 0, inf}, g, [&](Cell) { return ++n < 2; });
  CHECK(n == 2);
}

TEST_CASE("traverse_cells: random rays match the brute-force cell list", "[heightfield][dda]") {
  Rng rng(20261213);
  int compared = 0, nonempty = 0;
  for (int k = 0; k < 6000; ++k) {
    GridSpec<float> g;
    Ray<float> r;
    if (k % 2 == 0) {
      // generic: random float grid and ray
      g = {float(rng.uni(-3, 3)), float(rng.uni(-3, 3)), float(rng.uni(0.1, 1)), float(rng.uni(0.1, 1)),
           1 + rng.below(12), 1 + rng.below(12)};
      r.o = {float(rng.uni(-6, 6)), float(rng.uni(-6, 6)), 0};
      r.d = {float(rng.uni(-1, 1)), float(rng.uni(-1, 1)), float(rng.uni(-1, 1))};
      if (k % 8 == 0) r.d.x = 0;
      if (k % 8 == 4) r.d.y = 0;
    } else {
      // on the lattice: integer-ish origins and small integer directions, many corner crossings,
      // rays along grid lines (exact in long double, so the reference is exact too)
      g = {float(rng.below(5) - 2) * 0.5f, float(rng.below(5) - 2) * 0.5f, 0.5f, 0.25f, 1 + rng.below(10), 1 + rng.below(10)};
      r.o = {float(rng.below(17) - 4) * 0.25f, float(rng.below(17) - 4) * 0.25f, 0};
      r.d = {float(rng.below(7) - 3) * 0.5f, float(rng.below(7) - 3) * 0.25f, 1};
      if (r.d.x == 0 && r.d.y == 0) r.d.x = 0.5f;
      if (k % 4 == 3) {
        // a few ULPs beside the lattice: near-ties that only the exact fallback of the filtered
        // predicates can order (the differences, ~1e-7 relative, are far above long double rounding)
        for (int n = rng.below(4); n > 0; --n) r.d.x = rng.below(2) ? next_up(r.d.x) : next_down(r.d.x);
        // (o.y == 0 is left alone: its neighbours are subnormal, and a 1e-45 sliver of a cell is
        // beyond the long double reference, though the exact walk does resolve it)
        if (r.o.y != 0)
          for (int n = rng.below(4); n > 0; --n) r.o.y = rng.below(2) ? next_up(r.o.y) : next_down(r.o.y);
      }
    }
    r.tmin = k % 3 == 0 ? float(rng.uni(-2, 2)) : 0.0f;
    r.tmax = k % 5 == 0 ? float(r.tmin + rng.uni(0, 8)) : std::numeric_limits<float>::infinity();
    bool tie = false;
    const Cells ref = brute(r, g, &tie);
    REQUIRE_FALSE(tie);  // ties in entry t exist only for the oracle-rule cases excluded above
    if (ref.empty()) {
      // the reference does not model a zero-length range; it must then be empty or one cell
      const Cells got = walk(r, g);
      CHECK(got.size() <= 1);
      continue;
    }
    INFO("k=" << k << " ray o=(" << r.o.x << "," << r.o.y << ") d=(" << r.d.x << "," << r.d.y << ") t=[" << r.tmin
              << "," << r.tmax << "] grid " << g.x0 << "," << g.y0 << " " << g.sx << "x" << g.sy << " " << g.nx
              << "x" << g.ny);
    const Cells got = walk(r, g);
    CHECK(show(got) == show(ref));
    const GridSpec<double> gd{g.x0, g.y0, g.sx, g.sy, g.nx, g.ny};
    CHECK(show(walk(to<double>(r), gd)) == show(ref));
    ++compared;
    nonempty += !ref.empty();
  }
  CHECK(compared > 1000);
}
