// Searches for rays through a triangle's vertex on which the triangle oracle's double filter
// (oracle/src/triangle.cpp, `filter`) comes closest to certifying a wrong answer: the exact values
// of two weights (and, with tmin on the vertex's t, of the range test t > tmin) are zero by
// construction, so a computed value on the wrong side of zero by more than err / m is a case that
// a filter bound divided by m would get wrong. The test (tests/oracle/triangle_filter_edges.cpp)
// pins the found inputs as hex floats and checks the oracle against the exact path on them; this
// program only finds candidates and is not part of the build.
//
// Construction: b = o + s d exactly (s a power of two, checked in __float128), so B = b - o = s d
// and wa = d.(B x C) = 0, wc = d.(A x B) = 0 exactly, and the ray reaches b at t = s. The leaves
// A = a - o, e1, e2 round in double when the coordinates' exponents are spread by more than 29.
// The filter's arithmetic is repeated here operation by operation (the objective needs the values
// it compares); keep it in step with oracle/src/triangle.cpp.
// Mode weights climbs c's weight wc (bound c_6), mode wa a's, wa = den - wb - wc (bound c_8).
// Modes flat and parallel (below) search zero-area triangles and in-plane rays for den's and T's
// sign tests instead.
//   g++ -std=c++17 -O2 -ffp-contract=off scripts/triangle-filter-edges.cpp -o /tmp/tfe &&
//     /tmp/tfe [weights|wa|range|flat|parallel] [restarts] [seed] [low bits flipped (default 8)] [steps per restart (default 40000)]
// Output: the best case per restart above 0.2, as `ratio o d a b c tmin` in C99 hex floats.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "search_rng.hpp"

namespace {

constexpr double err_coeff(int k) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  return k * u * (1 + 0x1p-48);
}


struct V3 {
  float x, y, z;
  float& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
};

struct Case {
  V3 o, d, a, c;
  float s;    // b = o + s d
  V3 b;
  bool range; // tmin = s (the range test's exact value is 0) instead of 0
};

float random_float(Rng& g, int emin, int emax, int bits) {
  const int e = emin + g.below(emax - emin + 1);
  const double m = 1 + std::floor(g.uni() * std::ldexp(1.0, bits)) * std::ldexp(1.0, -bits);
  return float((g.below(2) ? -1 : 1) * std::ldexp(m, e));
}

// b = o + s d, exactly, or false.
bool make_b(Case& k) {
  for (int i = 0; i < 3; ++i) {
    const __float128 v = (__float128)k.o[i] + (__float128)k.s * (__float128)k.d[i];
    const float f = float(v);
    if ((__float128)f != v || !std::isfinite(f)) return false;
    k.b[i] = f;
  }
  return true;
}

bool wa_mode = false;  // mode wa: a's weight wa = den - wb - wc instead of c's

// The filter's quantities on the case, and the objective: how far a value whose exact value is 0
// lies on the wrong side, per unit of its bound (> 1/m: a bound divided by m certifies wrongly).
double objective(const Case& k, bool print = false) {
  const double ox = k.o.x, oy = k.o.y, oz = k.o.z;
  const double dx = k.d.x, dy = k.d.y, dz = k.d.z;
  const V3 a = k.a, b = k.b, c = k.c;
  const double Ax = a.x - ox, Ay = a.y - oy, Az = a.z - oz;
  const double e1x = double(b.x) - a.x, e1y = double(b.y) - a.y, e1z = double(b.z) - a.z;
  const double e2x = double(c.x) - a.x, e2y = double(c.y) - a.y, e2z = double(c.z) - a.z;
  const double aAx = std::fabs(Ax), aAy = std::fabs(Ay), aAz = std::fabs(Az);
  const double a1x = std::fabs(e1x), a1y = std::fabs(e1y), a1z = std::fabs(e1z);
  const double a2x = std::fabs(e2x), a2y = std::fabs(e2y), a2z = std::fabs(e2z);
  const double adx = std::fabs(dx), ady = std::fabs(dy), adz = std::fabs(dz);
  const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const double pnx = a1y * a2z + a1z * a2y, pny = a1z * a2x + a1x * a2z, pnz = a1x * a2y + a1y * a2x;
  const double den = dx * nx + dy * ny + dz * nz, pden = adx * pnx + ady * pny + adz * pnz;
  const double eden = err_coeff(6) * pden;
  if (!(std::fabs(den) > 64 * eden)) return 0;  // keep den clearly away from 0
  const double s = den > 0 ? 1.0 : -1.0;
  const double ew = err_coeff(6);
  const double px = dy * Az - dz * Ay, py = dz * Ax - dx * Az, pz = dx * Ay - dy * Ax;
  const double ppx = ady * aAz + adz * aAy, ppy = adz * aAx + adx * aAz, ppz = adx * aAy + ady * aAx;
  // p.e2 = -wb and p.e1 = wc with their magnitude sums; wa = (den + p.e2) - p.e1, bound c_8.
  const double pe2 = px * e2x + py * e2y + pz * e2z, pb = ppx * a2x + ppy * a2y + ppz * a2z;
  const double pe1 = px * e1x + py * e1y + pz * e1z, pc = ppx * a1x + ppy * a1y + ppz * a1z;
  const double sa = s * ((den + pe2) - pe1), ea = err_coeff(8) * ((pden + pb) + pc);
  const double sb = -s * pe2, eb = ew * pb;
  const double sc = s * pe1, ec = ew * pc;
  if (!(sb > 64 * eb) || !(ea > 0) || !(ec > 0)) return 0;  // b's own weight clearly positive
  const double T = Ax * nx + Ay * ny + Az * nz, pT = aAx * pnx + aAy * pny + aAz * pnz;
  double v;
  if (!k.range) {
    // tmin = 0: the vertex must be clearly ahead, so that only the weights are in question.
    if (!(s * T > 64 * err_coeff(8) * pT)) return 0;
    // A bound / m certifies a miss (wc's bound c_6 in mode weights, wa's c_8 in mode wa); an
    // interior hit would need both zero weights certainly positive, which the search never
    // reached.
    v = wa_mode ? -sa / ea : -sc / ec;
  } else {
    const double tmin = k.s;
    const double r0 = s * (T - tmin * den), e0 = err_coeff(8) * (pT + std::fabs(tmin) * pden);
    if (sa < -ea || sc < -ec) return 0;  // the real filter would already say miss (wrongly!)
    v = -r0 / e0;                         // a bound / m certifies t < tmin: a miss
  }
  if (print)
    std::printf("%.4f o %a %a %a d %a %a %a a %a %a %a b %a %a %a c %a %a %a tmin %a\n", v, k.o.x, k.o.y,
                k.o.z, k.d.x, k.d.y, k.d.z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, k.range ? k.s : 0.0f);
  return v;
}

int bits_flipped = 8;
float flip_low_bit(Rng& g, float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  u ^= 1u << g.below(bits_flipped);
  float y;
  std::memcpy(&y, &u, 4);
  return std::isfinite(y) && y != 0 ? y : x;
}

bool random_case(Rng& g, Case& k, bool range) {
  k.range = range;
  const int eo = -10 + g.below(50);
  if (g.below(2)) {
    // The origin near b and the triangle large: a and c 2^30..2^45 beyond them on some axes, so A
    // and the edges round while |A - B| = |e1| ~ |A|: the errors of n = e1 x e2, which enter the
    // range test as (A - B).dn, do not cancel (they nearly do for a small far triangle, A ~ B).
    for (int i = 0; i < 3; ++i) {
      k.o[i] = random_float(g, eo - 4, eo, 6 + g.below(10));
      k.d[i] = random_float(g, -2, 2, 6 + g.below(12));
      const int ea = g.below(2) ? eo + 30 + g.below(16) : eo - 4 + g.below(8);
      const int ec = g.below(2) ? eo + 30 + g.below(16) : eo - 4 + g.below(8);
      k.a[i] = random_float(g, ea - 2, ea + 2, 23);
      k.c[i] = random_float(g, ec - 2, ec + 2, 23);
    }
    k.s = std::ldexp(1.0f, eo - 2 + g.below(4));
    return make_b(k);
  }
  // The origin and the triangle at scales apart by 2^30..2^45 on some coordinates, so the leaves round.
  const int ea = eo - 30 - g.below(16);
  for (int i = 0; i < 3; ++i) {
    k.o[i] = random_float(g, eo - 4, eo, 6 + g.below(10));
    k.a[i] = random_float(g, ea - 4, ea + 4, 23);
    k.c[i] = random_float(g, ea - 4, ea + 4, 23);
    k.d[i] = random_float(g, -2, 2, 6 + g.below(12));
  }
  k.s = std::ldexp(1.0f, eo - 2 + g.below(4));
  // Aim b near the triangle's scale on some axes: d ~ -o / s there.
  for (int i = 0; i < 3; ++i)
    if (g.below(2)) k.d[i] = float(-double(k.o[i]) / k.s) + random_float(g, -20, -8, 4);
  return make_b(k);
}

// ---- zero exact den (mode flat) and zero exact T with den's magnitude sum zero (mode parallel) --
// flat: a zero-area triangle a = al v, b = be v, c = ga v (v small integers, al, be, ga floats at
// scales 2^30 and more apart, so the edges round and n^ != 0 although n = 0): den = 0 and the exact
// path says degenerate; the objective is |den^| / (c_6 P^(den)) while some weight is certainly
// negative (a den bound divided by more than 1 / objective lets the filter say miss).
// parallel: d = (+-2^k, 0, 0), b - a along x, and o, a, c collinear in the yz-plane (o = om w,
// a = al w, c = ga w there): P^(den) = 0, T = 0 (the ray in the plane, degenerate); the objective
// is |T^| / (c_7 P^(T)) (a T bound divided by more than 1 / objective says miss).
struct Flat {
  float al, be, ga, om, vx[3], d[3], ox;  // mode parallel uses om, vx[0..1] as w, ox, a.x, b.x via be
  bool parallel;
};

bool flat_points(const Flat& k, V3& o, V3& d, V3& a, V3& b, V3& c) {
  auto exact = [](double x, float& f) {
    f = float(x);
    return double(f) == x && std::isfinite(f);
  };
  if (!k.parallel) {
    for (int i = 0; i < 3; ++i) {
      if (!exact(double(k.al) * k.vx[i], a[i]) || !exact(double(k.be) * k.vx[i], b[i]) ||
          !exact(double(k.ga) * k.vx[i], c[i]))
        return false;
      d[i] = k.d[i];
      o[i] = k.d[(i + 1) % 3] * 0x1p4f;  // any origin: den and the weights' signs do not need it
    }
    return true;
  }
  d = V3{k.d[0], 0, 0};
  o.x = k.ox;
  a.x = k.al;
  b.x = k.be;
  c.x = k.d[1];
  for (int i = 0; i < 2; ++i) {
    if (!exact(double(k.om) * k.vx[i], o[i + 1]) || !exact(double(k.al) * k.vx[i], a[i + 1]) ||
        !exact(double(k.ga) * k.vx[i], c[i + 1]))
      return false;
    b[i + 1] = a[i + 1];
  }
  return true;
}

double flat_objective(const Flat& k, bool print = false) {
  V3 o{}, dd{}, a{}, b{}, c{};
  if (!flat_points(k, o, dd, a, b, c)) return 0;
  const double ox = o.x, oy = o.y, oz = o.z, dx = dd.x, dy = dd.y, dz = dd.z;
  const double Ax = a.x - ox, Ay = a.y - oy, Az = a.z - oz;
  const double e1x = double(b.x) - a.x, e1y = double(b.y) - a.y, e1z = double(b.z) - a.z;
  const double e2x = double(c.x) - a.x, e2y = double(c.y) - a.y, e2z = double(c.z) - a.z;
  const double a1x = std::fabs(e1x), a1y = std::fabs(e1y), a1z = std::fabs(e1z);
  const double a2x = std::fabs(e2x), a2y = std::fabs(e2y), a2z = std::fabs(e2z);
  const double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
  const double pnx = a1y * a2z + a1z * a2y, pny = a1z * a2x + a1x * a2z, pnz = a1x * a2y + a1y * a2x;
  const double adx = std::fabs(dx), ady = std::fabs(dy), adz = std::fabs(dz);
  const double den = dx * nx + dy * ny + dz * nz, pden = adx * pnx + ady * pny + adz * pnz;
  double v;
  if (k.parallel) {
    if (pden != 0) return 0;
    const double T = Ax * nx + Ay * ny + Az * nz;
    const double pT = std::fabs(Ax) * pnx + std::fabs(Ay) * pny + std::fabs(Az) * pnz;
    if (!(pT > 0)) return 0;
    v = std::fabs(T) / (err_coeff(7) * pT);
  } else {
    if (!(pden > 0)) return 0;
    const double s = den > 0 ? 1.0 : -1.0;
    // The weights the filter would compute once den is taken as certain: one clearly negative.
    const double px = dy * Az - dz * Ay, py = dz * Ax - dx * Az, pz = dx * Ay - dy * Ax;
    const double ppx = ady * std::fabs(Az) + adz * std::fabs(Ay), ppy = adz * std::fabs(Ax) + adx * std::fabs(Az),
                 ppz = adx * std::fabs(Ay) + ady * std::fabs(Ax);
    const double ew = err_coeff(6);
    const double pe2 = px * e2x + py * e2y + pz * e2z, pb = ppx * a2x + ppy * a2y + ppz * a2z;
    const double pe1 = px * e1x + py * e1y + pz * e1z, pc = ppx * a1x + ppy * a1y + ppz * a1z;
    const double sa = s * ((den + pe2) - pe1), ea = err_coeff(8) * ((pden + pb) + pc);
    const double sb = -s * pe2, eb = ew * pb;
    const double sc = s * pe1, ec = ew * pc;
    if (!(sa < -2 * ea || sb < -2 * eb || sc < -2 * ec)) return 0;
    v = std::fabs(den) / (err_coeff(6) * pden);
  }
  if (print)
    std::printf("%.4f o %a %a %a d %a %a %a a %a %a %a b %a %a %a c %a %a %a tmin 0x0p+0\n", v, o.x, o.y, o.z,
                dd.x, dd.y, dd.z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z);
  return v;
}

bool random_flat(Rng& g, Flat& k, bool parallel) {
  k.parallel = parallel;
  const int e0 = -20 + g.below(40);
  const int spread[3] = {0, 30 + g.below(16), -(30 + g.below(16))};
  const int r = g.below(3);
  k.al = random_float(g, e0 + spread[r], e0 + spread[r], 20);
  k.be = random_float(g, e0 + spread[(r + 1) % 3], e0 + spread[(r + 1) % 3], 20);
  k.ga = random_float(g, e0 + spread[(r + 2) % 3], e0 + spread[(r + 2) % 3], 20);
  k.om = random_float(g, e0 + g.below(3) * 30 - 30, e0 + 10, 20);
  for (int i = 0; i < 3; ++i) {
    k.vx[i] = float(1 + g.below(7)) * (g.below(2) ? -1.0f : 1.0f);
    k.d[i] = random_float(g, -2, 2, 6 + g.below(18));
  }
  k.ox = random_float(g, e0 - 5, e0 + 5, 23);
  if (parallel) k.be = k.al + random_float(g, e0 - 40, e0 + 10, 20), k.d[0] = std::ldexp(1.0f, g.below(5) - 2);
  return flat_objective(k) > 0;
}

void flat_search(bool parallel, int restarts, int iterations, Rng& g) {
  double best_all = 0;
  for (int r = 0; r < restarts; ++r) {
    Flat k{};
    int tries = 0;
    while (!random_flat(g, k, parallel) && ++tries < 100000) {
    }
    if (tries >= 100000) continue;
    double best = flat_objective(k);
    for (int it = 0; it < iterations; ++it) {
      Flat m = k;
      const int what = g.below(6), i = g.below(3);
      if (what == 0) m.al = flip_low_bit(g, m.al);
      else if (what == 1) m.be = flip_low_bit(g, m.be);
      else if (what == 2) m.ga = flip_low_bit(g, m.ga);
      else if (what == 3) m.om = flip_low_bit(g, m.om);
      else if (what == 4) m.d[i] = flip_low_bit(g, m.d[i]);
      else m.ox = flip_low_bit(g, m.ox);
      const double v = flat_objective(m);
      if (v >= best) best = v, k = m;
    }
    if (best > 0.2) flat_objective(k, true);
    if (best > best_all) best_all = best;
  }
  std::fprintf(stderr, "best %.4f\n", best_all);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "weights";
  const bool range = mode == "range";
  wa_mode = mode == "wa";
  const int restarts = argc > 2 ? std::atoi(argv[2]) : 200;
  if (argc > 4) bits_flipped = std::atoi(argv[4]);
  const int iterations = argc > 5 ? std::atoi(argv[5]) : 40000;
  Rng g{argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1};
  if (mode == "flat" || mode == "parallel") {
    flat_search(mode == "parallel", restarts, iterations, g);
    return 0;
  }
  double best_all = 0;
  for (int r = 0; r < restarts; ++r) {
    Case k{};
    int tries = 0;
    while ((!random_case(g, k, range) || objective(k) <= 0) && ++tries < 100000) {
    }
    if (tries >= 100000) continue;
    double best = objective(k);
    for (int it = 0; it < iterations; ++it) {
      Case m = k;
      const int what = g.below(4), i = g.below(3);
      if (what == 0) m.a[i] = flip_low_bit(g, m.a[i]);
      else if (what == 1) m.c[i] = flip_low_bit(g, m.c[i]);
      else if (what == 2) m.d[i] = flip_low_bit(g, m.d[i]);
      else m.o[i] = flip_low_bit(g, m.o[i]);
      if (!make_b(m)) continue;
      const double v = objective(m);
      if (v >= best) best = v, k = m;
    }
    if (best > 0.2) objective(k, true);
    if (best > best_all) best_all = best;
  }
  std::fprintf(stderr, "best %.4f\n", best_all);
}
