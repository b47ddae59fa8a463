// isect/heightfield.hpp — a grid of heights traversed by a 2D DDA.
// (The grid types below are shared by the traversal, the oracle and the tracer.)
//
// Precision contract of the traversal (traverse_cells)
// - The rules are those of oracle::heightfield_cells (oracle/src/cells.cpp), decided exactly (not
//   "up to rounding"):
//   * grid lines are the exact reals X_i = x0 + i*sx, Y_j = y0 + j*sy;
//   * the ray's xy projection P(t) = (ox + t dx, oy + t dy) is taken for t in [lo, hi] = [tmin, tmax]
//     clipped to the closed footprint [X_0, X_nx] x [Y_0, Y_ny]; the crossings of grid lines strictly
//     inside (lo, hi) cut it into open pieces, and each piece gives one cell: the cell containing
//     it, where a point on a grid line belongs to the cell above it (i = floor((x - x0)/sx)) and the
//     far edge to the last cell (i clamped to nx-1; the same for j);
//   * so a ray through a grid corner goes to the diagonal neighbour next (the two cells touched only
//     at the corner are not visited: an x- and a y-crossing at the same t are one breakpoint), and a
//     ray running along an interior grid line visits the cells above that line only;
//   * when [lo, hi] is a single point (tmin == tmax, or a ray touching the footprint at one point)
//     and for a vertical ray (dx == dy == 0), the one cell containing that point (same rule);
//     nothing when the clipped range is empty.
//   Apart from those ties (measure zero), this is the set of cells whose closed box the xy segment
//   meets in a piece of positive length, sorted by entry t.
// - How: every decision (which of two line crossings comes first, whether a crossing is before
//   tmin/tmax, which side of a grid line the origin lies on) is the sign of a small sum of products
//   of the inputs, evaluated exactly with error-free transformations (TwoSum; TwoProduct via
//   std::fma — the FMA is used only to get the exact rounding error of a product) and a
//   Shewchuk-style expansion, all in double, behind a floating-point filter that answers only
//   when the rounded value is farther from 0 than 8u times its terms' magnitude. Exact for every finite float input (float products
//   and their error terms stay far inside double's range); for double input exact as long as no
//   partial product overflows or underflows (magnitudes roughly within 1e-140 .. 1e140).
// - No division by a zero direction component: dx == 0 or dy == 0 are separate branches.
// - NaN/Inf in the ray, a zero direction (valid_ray), or a bad grid (non-finite, sx or sy <= 0,
//   nx or ny <= 0): no cell is visited.
//
// cell_patch: the cell's corners are computed in T as x0 + T(i)*sx (two roundings), so they can
// differ from the exact grid lines by gamma(2)·(|x0| + |i*sx|); neighbouring cells compute their
// shared corner identically, so the patches of a grid share their edges bit for bit.
//
// intersect_heightfield: walks the cells in order, tests each with the given patch method and
// returns the smallest-t hit; it stops once a cell's (rounded) entry t exceeds the best hit found.
// A ray crossing a shared cell edge visits both cells, and the patch methods accept the closed
// [0,1] interval, so a hit exactly on the edge is tested in both. A ray with dx == 0 (dy == 0,
// or vertical) stays in one column (row) by the exact rule, but the patches have rounded corners:
// when its x lies on or beyond the rounded edge of that column, the neighbouring column is tested
// too (on a grid vertex, up to four cells), so the hit is not lost between an exact grid line and
// the rounded corner next to it. Whether the rounded (u, v) lands inside [0,1] in at least one
// of the cells is up to the method's own rounding (docs/bounds/patch.md).
#pragma once

#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

#include "isect/double_word.hpp"
#include "isect/fp.hpp"
#include "isect/types.hpp"

namespace isect {

// The xy footprint of a grid: nx × ny cells, cell (i, j) covers
// [x0 + i*sx, x0 + (i+1)*sx] × [y0 + j*sy, y0 + (j+1)*sy] (exact reals; sx, sy > 0).
template <class T> struct GridSpec {
  T x0 = 0, y0 = 0;
  T sx = 1, sy = 1;
  int nx = 0, ny = 0;
};

struct Cell {
  int i = 0, j = 0;
  friend bool operator==(const Cell& a, const Cell& b) { return a.i == b.i && a.j == b.j; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

// Heights at the grid's (nx+1) × (ny+1) vertices: h[j*(nx+1) + i] is the height at (X_i, Y_j).
template <class T> struct HeightField {
  GridSpec<T> grid;
  std::vector<T> h;
};

template <class T> struct HeightFieldHit {
  bool hit = false;
  T t = 0;
  T u = 0;  // patch parameters inside the hit cell
  T v = 0;
  Cell cell{};
};

// A height-field cell: an axis-aligned footprint with p00=(x0,y0,·), p10=(x1,y0,·), p01=(x0,y1,·),
// p11=(x1,y1,·), x0 != x1, y0 != y1 (either orientation). Exact comparisons.
template <class T> inline bool is_heightfield_cell(const Patch<T>& p) {
  return p.p00.x == p.p01.x && p.p10.x == p.p11.x && p.p00.y == p.p10.y && p.p01.y == p.p11.y &&
         p.p00.x != p.p10.x && p.p00.y != p.p01.y;
}

template <class T> inline bool all_finite(const Patch<T>& p) {
  return all_finite(p.p00) && all_finite(p.p10) && all_finite(p.p01) && all_finite(p.p11);
}

template <class T> inline bool valid_grid(const GridSpec<T>& g) {
  return std::isfinite(g.x0) && std::isfinite(g.y0) && std::isfinite(g.sx) && std::isfinite(g.sy) &&
         g.sx > T(0) && g.sy > T(0) && g.nx > 0 && g.ny > 0;
}

// The cell (i, j) as a height-field patch. Precondition: 0 <= i < nx, 0 <= j < ny and
// h.size() == (nx+1)*(ny+1).
template <class T> Patch<T> cell_patch(const HeightField<T>& hf, Cell c) {
  const GridSpec<T>& g = hf.grid;
  assert(c.i >= 0 && c.i < g.nx && c.j >= 0 && c.j < g.ny);
  assert(hf.h.size() == std::size_t(g.nx + 1) * std::size_t(g.ny + 1));
  const T xa = g.x0 + T(c.i) * g.sx, xb = g.x0 + T(c.i + 1) * g.sx;
  const T ya = g.y0 + T(c.j) * g.sy, yb = g.y0 + T(c.j + 1) * g.sy;
  const std::size_t w = std::size_t(g.nx) + 1;
  const std::size_t k = std::size_t(c.j) * w + std::size_t(c.i);
  return {{xa, ya, hf.h[k]}, {xb, ya, hf.h[k + 1]}, {xa, yb, hf.h[k + w]}, {xb, yb, hf.h[k + w + 1]}};
}

namespace detail {

template <class X> struct Identity { using type = X; };  // std::type_identity is C++20

// Error-free transformations: double_word.hpp's (Knuth's TwoSum; TwoProduct with std::fma, which
// yields the exact rounding error of a*b). Valid without overflow/underflow.
using dw::two_prod;
using dw::two_sum;

// An exact sum of up to kCap doubles as a non-overlapping expansion (Shewchuk 1997,
// Grow-Expansion with zero elimination); its sign is the sign of its largest component.
struct ExactSum {
  static constexpr int kCap = 24;
  double c[kCap];
  int n = 0;
  void add(double x) {
    int k = 0;
    double q = x;
    for (int i = 0; i < n; ++i) {
      double s, e;
      two_sum(q, c[i], s, e);
      if (e != 0) c[k++] = e;
      q = s;
    }
    c[k++] = q;
    n = k;
  }
  void add_product(double a, double b) {
    double p, e;
    two_prod(a, b, p, e);
    add(p);
    if (e != 0) add(e);
  }
  // Adds (base + idx*step - o) * m exactly.
  void add_line_times(double base, double step, int idx, double o, double m) {
    double p, e;
    two_prod(double(idx), step, p, e);
    add_product(base, m);
    add_product(p, m);
    if (e != 0) add_product(e, m);
    add_product(-o, m);
  }
  int sign() const {
    for (int i = n - 1; i >= 0; --i)
      if (c[i] != 0) return c[i] > 0 ? 1 : -1;
    return 0;
  }
};

inline int sgn(double x) { return (x > 0) - (x < 0); }

// A point in ray time named symbolically: a value (tmin or tmax), or the crossing of grid line
// X_idx (axis 0) or Y_idx (axis 1).
struct SymTime {
  int kind;  // 0 value, 1 x-line, 2 y-line
  int idx;
  double value;
};

// A floating-point filter in front of every exact sign. The double evaluation's error is at most
// gamma(k) times the exact magnitude sum of its terms: k = 3 for a line offset X_i - o
// ((base + RN(i step)) - o), 4 for an offset against a time (one more product and difference), 5
// for the cross test ax dy - ay dx (a product and the difference); the magnitude itself is
// computed with at most 5 roundings of non-negative terms, (1 - u)^5. 2^-50 = 8u covers
// 5u (1 + 5u) (1 - u)^-5 with room, and is exact to apply. Halved (4u) it would fail only where
// the cross test's five roundings reach over 4/5 of their summed worst case at once: no such input
// is known, so no test kills it (docs/mutants.md). When the value is within the bound (ties,
// near-ties, or magnitudes near underflow) the exact expansion decides.
inline int filtered_sign(double value, double magnitude) {
  const double bound = magnitude * 0x1p-50;
  if (!(bound > 0x1p-900) || !std::isfinite(bound) || !std::isfinite(value)) return 2;  // undecided
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return 2;
}

struct GridRay {
  double ox, oy, dx, dy;
  double x0, y0, sx, sy;

  // X_i - ox (axis 0) or Y_i - oy (axis 1) in double, and the magnitude of its terms.
  double offset(int axis, int i, double& mag) const {
    const double base = axis == 0 ? x0 : y0, step = axis == 0 ? sx : sy, o = axis == 0 ? ox : oy;
    const double p = double(i) * step;
    mag = std::fabs(base) + std::fabs(p) + std::fabs(o);
    return (base + p) - o;
  }

  // sign(X_i - ox) (axis 0) or sign(Y_i - oy) (axis 1), exactly.
  int side(int axis, int i) const {
    // Two statements: in one call, `mag` could be read before offset() sets it (the order in which
    // function arguments are evaluated is unspecified; GCC warned, and read it uninitialized).
    double mag = 0;
    const double off = offset(axis, i, mag);
    const double f = filtered_sign(off, mag);
    if (f != 2) return int(f);
    ExactSum s;
    if (axis == 0) s.add_line_times(x0, sx, i, ox, 1.0);
    else s.add_line_times(y0, sy, i, oy, 1.0);
    return s.sign();
  }

  // sign(a - b) for two symbolic times, exactly.
  int compare(const SymTime& a, const SymTime& b) const {
    if (a.kind == 0 && b.kind == 0) return (a.value > b.value) - (a.value < b.value);
    if (a.kind == 0) return -compare(b, a);
    const double d = a.kind == 1 ? dx : dy;  // nonzero: a line time exists only then
    if (b.kind == a.kind) return sgn(double(a.idx - b.idx)) * sgn(d);
    if (b.kind == 0) {
      // t_a - tau = (L - o - tau*d) / d
      if (std::isinf(b.value)) return b.value > 0 ? -1 : 1;
      double mag;
      const double off = offset(a.kind - 1, a.idx, mag);
      const double td = b.value * d;
      const int f = filtered_sign(off - td, mag + std::fabs(td));
      if (f != 2) return f * sgn(d);
      ExactSum s;
      if (a.kind == 1) s.add_line_times(x0, sx, a.idx, ox, 1.0);
      else s.add_line_times(y0, sy, a.idx, oy, 1.0);
      s.add_product(-b.value, d);
      return s.sign() * sgn(d);
    }
    // one x-line, one y-line: t_x - t_y = ((X - ox) dy - (Y - oy) dx) / (dx dy)
    const SymTime& xs = a.kind == 1 ? a : b;
    const SymTime& ys = a.kind == 1 ? b : a;
    double mx, my;
    const double ax = offset(0, xs.idx, mx), ay = offset(1, ys.idx, my);
    int f = filtered_sign(ax * dy - ay * dx, mx * std::fabs(dy) + my * std::fabs(dx));
    if (f == 2) {
      ExactSum s;
      s.add_line_times(x0, sx, xs.idx, ox, dy);
      s.add_line_times(y0, sy, ys.idx, oy, -dx);
      f = s.sign();
    }
    const int r = f * sgn(dx) * sgn(dy);
    return a.kind == 1 ? r : -r;
  }

  // Rounded value of a symbolic time (only to order hits in intersect_heightfield).
  double approx(const SymTime& a) const {
    if (a.kind == 0) return a.value;
    if (a.kind == 1) return (x0 + double(a.idx) * sx - ox) / dx;
    return (y0 + double(a.idx) * sy - oy) / dy;
  }
};

// Largest i in [0, n] with L_i <= o (L_i = base + i*step), or -1 when o < L_0.
inline int last_line_at_or_below(const GridRay& g, int axis, int n) {
  if (g.side(axis, 0) > 0) return -1;
  int lo = 0, hi = n;  // invariant: L_lo <= o; answer in [lo, hi]
  while (lo < hi) {
    const int mid = lo + (hi - lo + 1) / 2;
    if (g.side(axis, mid) <= 0) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// The walk behind traverse_cells; visit(Cell, T t_enter_rounded) -> bool.
// both_sides: along an interior grid line also visit the cells below it (before those above).
template <class T, class F>
void walk_cells(const Ray<T>& ray, const GridSpec<T>& grid, bool both_sides, F&& visit) {
  if (!valid_ray(ray) || !valid_grid(grid)) return;
  const GridRay g{double(ray.o.x), double(ray.o.y), double(ray.d.x), double(ray.d.y),
                  double(grid.x0), double(grid.y0), double(grid.sx), double(grid.sy)};
  const int nx = grid.nx, ny = grid.ny;
  const int n[2] = {nx, ny};
  const double d[2] = {g.dx, g.dy};

  // For an axis with zero direction: the column (row) the ray stays in. With both_sides, also
  // the neighbour whose footprint, as cell_patch rounds it, contains the ray's coordinate: the
  // ray on an interior grid line, or between the exact line and its rounded corner (pair[a]:
  // cells fixed-1 and fixed).
  int fixed[2] = {0, 0};
  bool pair[2] = {false, false};
  for (int a = 0; a < 2; ++a) {
    if (d[a] != 0) continue;
    const int k = last_line_at_or_below(g, a, n[a]);
    if (k < 0) return;                               // below L_0
    if (k == n[a] && g.side(a, k) != 0) return;      // beyond L_n
    fixed[a] = k == n[a] ? n[a] - 1 : k;
    if (both_sides) {
      const T base = a == 0 ? grid.x0 : grid.y0, step = a == 0 ? grid.sx : grid.sy;
      const T o = a == 0 ? ray.o.x : ray.o.y;
      const T near_edge = base + T(fixed[a]) * step, far_edge = base + T(fixed[a] + 1) * step;  // as cell_patch
      if (o <= near_edge && fixed[a] > 0) {
        pair[a] = true;
      } else if (o >= far_edge && fixed[a] + 1 < n[a]) {
        fixed[a] += 1;
        pair[a] = true;
      }
    }
  }

  if (g.dx == 0 && g.dy == 0) {  // vertical: its one cell (half-open rule, see contract)
    // (with both_sides, on a grid line or corner also the neighbours below, up to four cells)
    for (int di = pair[0] ? -1 : 0; di <= 0; ++di)
      for (int dj = pair[1] ? -1 : 0; dj <= 0; ++dj)
        if (!visit(Cell{fixed[0] + di, fixed[1] + dj}, ray.tmin)) return;
    return;
  }

  SymTime lo{0, 0, double(ray.tmin)}, hi{0, 0, double(ray.tmax)};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0) continue;
    const SymTime in{a + 1, d[a] > 0 ? 0 : n[a], 0.0}, out{a + 1, d[a] > 0 ? n[a] : 0, 0.0};
    if (g.compare(in, lo) > 0) lo = in;
    if (g.compare(out, hi) < 0) hi = out;
  }
  const int range = g.compare(lo, hi);
  if (range > 0) return;  // empty

  // The cell index along a moving axis at time lo: just after lo for a range of positive length
  // (the first open piece), at lo itself for a single point. Both are "the last line at or before
  // the position", counted in the direction of travel, clamped to the grid.
  int idx[2] = {fixed[0], fixed[1]};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0) continue;
    if (d[a] > 0) {  // last i in [0, n-1] whose line is crossed at or before lo
      int l = 0, h = n[a] - 1;
      while (l < h) {
        const int mid = l + (h - l + 1) / 2;
        if (g.compare(SymTime{a + 1, mid, 0.0}, lo) <= 0) l = mid;
        else h = mid - 1;
      }
      idx[a] = l;
    } else if (range < 0) {  // first k in [1, n] whose line is crossed at or before lo; cell k-1
      int l = 1, h = n[a];
      while (l < h) {
        const int mid = l + (h - l) / 2;
        if (g.compare(SymTime{a + 1, mid, 0.0}, lo) <= 0) h = mid;
        else l = mid + 1;
      }
      idx[a] = l - 1;
    } else {  // single point, moving down: last i in [0, n-1] whose line is at or below x(lo),
              // i.e. crossed at or after lo
      int l = 0, h = n[a] - 1;
      while (l < h) {
        const int mid = l + (h - l + 1) / 2;
        if (g.compare(SymTime{a + 1, mid, 0.0}, lo) >= 0) l = mid;
        else h = mid - 1;
      }
      idx[a] = l;
    }
  }
  if (range == 0) {
    visit(Cell{idx[0], idx[1]}, T(g.approx(lo)));
    return;
  }

  T t_enter = T(g.approx(lo));
  for (;;) {
    if (pair[0]) {
      if (!visit(Cell{idx[0] - 1, idx[1]}, t_enter)) return;
    } else if (pair[1]) {
      if (!visit(Cell{idx[0], idx[1] - 1}, t_enter)) return;
    }
    if (!visit(Cell{idx[0], idx[1]}, t_enter)) return;

    // The next crossing of each moving axis: the cell's far line in the direction of travel.
    bool step[2] = {false, false};
    SymTime next{0, 0, 0.0};
    SymTime ev[2] = {next, next};
    for (int a = 0; a < 2; ++a)
      if (d[a] != 0) ev[a] = SymTime{a + 1, d[a] > 0 ? idx[a] + 1 : idx[a], 0.0};
    if (d[0] != 0 && d[1] != 0) {
      const int c = g.compare(ev[0], ev[1]);
      step[0] = c <= 0;
      step[1] = c >= 0;  // c == 0: through a grid corner, straight to the diagonal neighbour
      next = c <= 0 ? ev[0] : ev[1];
    } else {
      const int a = d[0] != 0 ? 0 : 1;
      step[a] = true;
      next = ev[a];
    }
    if (g.compare(next, hi) >= 0) return;  // the rest would have zero length
    for (int a = 0; a < 2; ++a)
      if (step[a]) idx[a] += d[a] > 0 ? 1 : -1;
    if (idx[0] < 0 || idx[0] >= nx || idx[1] < 0 || idx[1] >= ny) return;  // unreachable guard
    t_enter = T(g.approx(next));
  }
}

}  // namespace detail

// Visits, in order, the cells the ray's xy projection crosses for t in [tmin, tmax] clipped to the
// grid (rules above); visit(Cell) returns false to stop.
template <class T, class F> void traverse_cells(const Ray<T>& ray, const GridSpec<T>& grid, F&& visit) {
  detail::walk_cells(ray, grid, false, [&](Cell c, T) { return bool(visit(c)); });
}

// The first hit of the ray with the height field, each visited cell c tested with
// test(ray, cell_patch(hf, c), c) -> PatchHit<T> (a method with per-cell bookkeeping: counting,
// or skipping the cell a secondary ray leaves). A miss when h has the wrong size.
template <class T, class F>
HeightFieldHit<T> intersect_heightfield_cells(const Ray<T>& ray, const HeightField<T>& hf, F&& test) {
  HeightFieldHit<T> best;
  const GridSpec<T>& g = hf.grid;
  if (g.nx <= 0 || g.ny <= 0 || hf.h.size() != std::size_t(g.nx + 1) * std::size_t(g.ny + 1)) return best;
  detail::walk_cells(ray, g, true, [&](Cell c, T t_enter) {
    if (best.hit && t_enter > best.t) return false;  // every later cell starts beyond the hit
    const PatchHit<T> h = test(ray, cell_patch(hf, c), c);
    if (h.hit && (!best.hit || h.t < best.t)) best = {true, h.t, h.u, h.v, c};
    return true;
  });
  return best;
}

// The first hit of the ray with the height field, each visited cell tested with `method`.
// A miss when method is null or h has the wrong size.
// (method is a non-deduced parameter, so nullptr or a captureless lambda converts to PatchFn<T>.)
template <class T>
HeightFieldHit<T> intersect_heightfield(const Ray<T>& ray, const HeightField<T>& hf,
                                        typename detail::Identity<PatchFn<T>>::type method) {
  if (method == nullptr) return {};
  return intersect_heightfield_cells(ray, hf, [method](const Ray<T>& r, const Patch<T>& p, Cell) { return method(r, p); });
}

}  // namespace isect
