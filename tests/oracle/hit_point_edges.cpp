// The hit-point bounds of isect/hit_point.hpp at their edge: inputs (found by
// scripts/hit-point-edges.cpp, pinned here as hex floats) whose exact error lies inside each bound
// but beyond half of it, so a halved constant fails here. Exact arithmetic: GMP rationals for the
// triangle, the patch and the sphere's normal angle, MPFR at 256 bits for the sphere's point.
#include <catch2/catch.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <cmath>

#include "isect/hit_point.hpp"

using namespace isect;

namespace {
mpq_class q(float x) { return mpq_class(double(x)); }
mpq_class qabs(const mpq_class& x) { return x < 0 ? mpq_class(-x) : x; }

// err / bound for one component, as a double, with the two exact checks the test is about.
void check_edge(const mpq_class& err, float bound) {
  INFO("error / bound = " << mpq_class(err / q(bound)).get_d());
  CHECK(err <= q(bound));                   // the bound holds
  CHECK(err > q(bound) / 2);                // half of it would not
}

// The angle between the computed n and the exact direction N, against n_error: sin^2 =
// |n x N|^2 / (|n|^2 |N|^2), compared with n_error^2 (the bound holds) and (n_error / 2)^2 (half of
// it would not), exactly.
void check_angle_edge(const vec3<float>& nf, const mpq_class (&N)[3], float n_error) {
  const mpq_class n[3] = {q(nf.x), q(nf.y), q(nf.z)};
  const mpq_class cx = n[1] * N[2] - n[2] * N[1], cy = n[2] * N[0] - n[0] * N[2], cz = n[0] * N[1] - n[1] * N[0];
  const mpq_class lhs = cx * cx + cy * cy + cz * cz;
  const mpq_class nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
  const mpq_class e2 = q(n_error) * q(n_error);
  INFO("sin / n_error = " << std::sqrt(mpq_class(lhs / nn).get_d()) / double(n_error));
  CHECK(lhs <= e2 * nn);
  CHECK(lhs > e2 / 4 * nn);
}

// A patch p00, p10, p01, p11 (12 floats) and (u, v): its computed normal against N = dP/du x dP/dv
// at (u, v), exact, with check_angle_edge.
void check_patch_normal_edge(const float (&x)[14]) {
  const Patch<float> p{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}, {x[9], x[10], x[11]}};
  const SurfacePoint<float> sp = patch_point(p, x[12], x[13]);
  const mpq_class U = q(x[12]), V = q(x[13]);
  mpq_class du[3], dv[3];
  for (int c = 0; c < 3; ++c) {
    const mpq_class e10 = q(x[3 + c]) - q(x[c]), e01 = q(x[6 + c]) - q(x[c]);
    const mpq_class tw = q(x[9 + c]) - q(x[3 + c]) - q(x[6 + c]) + q(x[c]);
    du[c] = e10 + V * tw;
    dv[c] = e01 + U * tw;
  }
  const mpq_class N[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  check_angle_edge(sp.n, N, sp.n_error);
}
}  // namespace

TEST_CASE("triangle_point: pinned inputs whose exact error is beyond half of p_error") {
  // a.x, b.x, c.x, u, v (the other coordinates fixed): error 0.76 of gamma(5) (|a| + |u e1| + |v e2|).
  const float cases[][5] = {
      {-0x1.0001p-15f, 0x1.fffe86p-5f, 0x1.fff842p-3f, 0x1.03ad9cp-3f, 0x1.d82b6ap-24f},
      {-0x1.1d0a3p-25f, -0x1.000004p-1f, -0x1.72dd62p+5f, 0x1.fffffep-4f, 0x1.8289f2p-29f},
      {0x1.c5dd56p-21f, -0x1.00000ap+4f, -0x1.40a4b4p+4f, 0x1.fffffep-4f, 0x1.0fda7ap-18f},
  };
  for (const auto& x : cases) {
    const Triangle<float> t{{x[0], 1, 2}, {x[1], 3, 1}, {x[2], 2, 5}};
    const SurfacePoint<float> s = triangle_point(t, x[3], x[4]);
    const mpq_class X = q(x[0]) + q(x[3]) * (q(x[1]) - q(x[0])) + q(x[4]) * (q(x[2]) - q(x[0]));
    check_edge(qabs(q(s.p.x) - X), s.p_error.x);
  }
}

TEST_CASE("patch_point: pinned inputs whose exact error is beyond half of p_error") {
  // p00.x, p10.x, p01.x, p11.x, u, v: error 0.75 of gamma(6) S.
  const float cases[][6] = {
      {-0x1p-22f, 0x1.1176dcp+2f, 0x1.00008p-6f, 0x1.e52a76p-9f, 0x1.fa05cap-1f, 0x1.413beap-6f},
      {0x1.ffffcp-6f, 0x1.0da82p+0f, -0x1.ffff1ep-4f, -0x1.fffb2ap-9f, 0x1.fede0ep-1f, 0x1.3a9544p-6f},
      {-0x1.f289p-5f, -0x1.80a55cp+3f, 0x1.00049cp-21f, -0x1.ffff3ep-33f, 0x1.598f6ep-1f, 0x1.13bd12p-8f},
  };
  for (const auto& x : cases) {
    const Patch<float> p{{x[0], 0, 0}, {x[1], 1, 0}, {x[2], 0, 1}, {x[3], 1, 1}};
    const SurfacePoint<float> s = patch_point(p, x[4], x[5]);
    const mpq_class U = q(x[4]), V = q(x[5]), one = 1;
    const mpq_class X = (one - U) * (one - V) * q(x[0]) + U * (one - V) * q(x[1]) + (one - U) * V * q(x[2]) + U * V * q(x[3]);
    check_edge(qabs(q(s.p.x) - X), s.p_error.x);
  }
}

TEST_CASE("triangle_point: pinned triangles whose normal is turned beyond half of n_error") {
  // a, b, c (9 floats) at (u, v) = (1/4, 1/4): sin(angle(n, N)) is 0.87 to 0.93 of n_error, and
  // above the bound with cross_error's rounding term or the edges' errors halved (1.16 to 1.25).
  const float cases[][9] = {
      {-0x1.00002p+1f, 0x1.00007cp+7f, 0x1.088924p+3f, 0x1.e70f7cp-10f, -0x1.92462cp+8f, -0x1.000038p+8f,
       0x1.00005cp+6f, -0x1.480802p-4f, 0x1.00001ap+3f},
      {-0x1.af1602p-5f, 0x1.00005cp+6f, -0x1.00001ap+0f, 0x1.00006ap+4f, -0x1.4bdp-6f, -0x1.000044p+0f,
       -0x1.fc2eb2p-9f, -0x1.35bd62p+6f, 0x1.000308p+5f},
      {-0x1.31302p-10f, -0x1.00018ep+9f, 0x1.93e30ep-12f, 0x1.ffffe4p+5f, 0x1.00006p+4f, 0x1.4ca414p-6f,
       0x1.00009p-5f, 0x1.fb104p+3f, -0x1.00003ap+6f},
  };
  for (const auto& x : cases) {
    const Triangle<float> t{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}};
    const SurfacePoint<float> sp = triangle_point(t, 0.25f, 0.25f);
    mpq_class e1[3], e2[3];
    for (int c = 0; c < 3; ++c) { e1[c] = q(x[3 + c]) - q(x[c]); e2[c] = q(x[6 + c]) - q(x[c]); }
    const mpq_class N[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    check_angle_edge(sp.n, N, sp.n_error);
  }
}

TEST_CASE("patch_point: pinned patches whose normal is turned beyond half of n_error") {
  // p00, p10, p01, p11 (12 floats) and (u, v): sin(angle(n, N)) is 0.61 and 0.62 of n_error (N =
  // dP/du x dP/dv at (u, v), exact), and above the bound with du's and dv's errors halved.
  const float cases[][14] = {
      {-0x1.f704dp-2f, -0x1.ba356p-2f, -0x1.a4124p-5f, 0x1.954aap-6f, 0x1.000024p+3f, 0x1.00008p-9f, 0x1.000394p-12f,
       0x1.8e7f3ep-3f, 0x1.bf5c26p+1f, 0x1.91f0e8p-1f, -0x1.2933bep-3f, 0x1.000044p-1f, 0x1.0eefb8p-3f, 0x1.e664bep-1f},
      {-0x1.f704eap-2f, -0x1.ba356p-2f, -0x1.69f676p+6f, 0x1.954abap-6f, 0x1.000024p+3f, 0x1.00006p-9f, 0x1.000326p-12f,
       0x1.8e7f3ep-3f, 0x1.bf5c26p+1f, 0x1.91f0dap-1f, -0x1.2933bep-3f, 0x1.00001ep-1f, 0x1.0eefb8p-3f, 0x1.e664bep-1f},
  };
  for (const auto& x : cases) check_patch_normal_edge(x);
}

TEST_CASE("patch_point: pinned patches at tiny (u, v) whose normal needs c2 in full") {
  // Found by scripts/hit-point-edges.cpp patch-normal-c2: u and v below 2^-14 make the c3 term
  // (|w| m_q) of du's and dv's errors vanish, while fl(e + fl(w q)) can still round by up to u |du| on
  // top of e's own rounding, so c2's 2u |e| is nearly the whole derivative bound. sin(angle(n, N)) is
  // 0.74 of n_error, and 1.10 to 1.11 of it with c2 alone halved (c3 kept; mutant `patch_point c2
  // halved (c3 kept)`).
  const float cases[][14] = {
      {-0x1.950b9ap+6f, 0x1.000054p-9f, -0x1.00008p-13f, 0x1.66c7fep-5f, 0x1.00003ap-9f, 0x1.000052p-6f, 0x1.000038p+5f,
       -0x1.3075b4p-6f, -0x1.43c00ap-10f, -0x1.0002c6p-4f, -0x1.000074p+1f, 0x1.0001cap-12f, 0x1.f576e4p-15f, 0x1.99de5cp-25f},
      {0x1.00006ap-3f, 0x1.2c3b8p-4f, 0x1.0857fcp+4f, 0x1.cfe256p-6f, -0x1.f053a6p+0f, 0x1.f3cc82p-3f, -0x1.0a9e5ap+1f,
       0x1.3ed5cep-5f, 0x1.c50a8p-3f, 0x1.3b20dap-1f, 0x1.000376p+2f, -0x1.6d411ep+5f, 0x1.c515fep-25f, 0x1.00037ep-26f},
      {0x1.000034p-9f, -0x1.7abc4p-14f, 0x1.552036p-4f, -0x1.000092p-9f, 0x1.05fcb8p-13f, -0x1.57e5bp-8f, 0x1.05261ap-9f,
       0x1.000038p-8f, 0x1.0001fep-13f, 0x1.357c08p-9f, -0x1.536134p-10f, -0x1.00028ap-7f, 0x1.23d1bcp-23f, 0x1.7993e6p-21f},
  };
  for (const auto& x : cases) check_patch_normal_edge(x);
}

TEST_CASE("patch_point: pinned patches where q cancels whose normal needs c3 in full") {
  // Found by scripts/hit-point-edges.cpp patch-normal-c3: in one component p11 - p10 and then
  // - p01 round at large partial sums while q = s2 + p00 is small, and e10 is small there, so q's
  // error u (|s1| + |s2| + |q|) is most of that component of du's bound. sin(angle(n, N)) is 0.69 to
  // 0.73 of n_error, and 1.32 to 1.46 of it with c3 alone halved (c2 kept; mutant `patch_point c3
  // halved (c2 kept)`).
  const float cases[][14] = {
      {-0x1.fb05a4p+0f, 0x1.00002ap+7f, -0x1.fe4afp+6f, 0x1.6178a6p+0f, 0x1.00007cp+7f, -0x1.00004p+7f, -0x1.d71fa2p+2f,
       -0x1.fffff4p+5f, 0x1.00daf2p+7f, -0x1.00008cp+2f, -0x1.00004ep+6f, 0x1.00002ap+7f, 0x1.ffffcap-31f, 0x1.d9ac98p-1f},
      {0x1.249974p-2f, 0x1.000074p+0f, -0x1.11bf2cp+0f, 0x1.f98fa4p-3f, 0x1.025cdp+0f, -0x1.11bf4p+0f, 0x1.01c866p-2f,
       0x1p-1f, 0x1.fffffep-1f, 0x1.00003cp-2f, 0x1.00000ap-1f, 0x1.000022p+0f, 0x1.000016p-18f, 0x1.cd890ep-1f},
      {-0x1.a20688p+8f, -0x1.6498c8p+2f, 0x1.000064p+7f, -0x1.a20672p+8f, -0x1.598084p+3f, 0x1.02bd6cp+7f, 0x1.a2bb06p+8f,
       0x1.35f776p+5f, 0x1.285a8p+0f, 0x1.a323b8p+8f, 0x1.000066p+5f, -0x1.ec812ep-8f, 0x1.0000a8p-16f, 0x1.ef4c0ep-1f},
  };
  for (const auto& x : cases) check_patch_normal_edge(x);
}

TEST_CASE("patch_point: the curvature bound holds near X and is within 2.2x of the exact supremum") {
  // Saddles (square, stretched, skewed; twist mostly along the normal) and a general patch (twist
  // mostly tangential): at Y = P(u + a, v + b), (a, b) = h (cos t, sin t) for 360 directions t, the exact
  // ratio dist(Y, X's tangent plane) / |Y - X|^2 (squared, rational) is at most curvature^2, and
  // its maximum, the supremum |Q.N| (|Pu||Pv| + |Pu.Pv|) / (2 |Pu x Pv|^2) up to O(h), is above
  // (0.45 curvature)^2: the bound is the supremum with a factor 2 of room, not looser (the ratio
  // reaches 0.498 to 0.49999 of it).
  struct P {
    float c[12], u, v;
  };
  const P cases[] = {
      {{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.5f}, 0.25f, 0.25f},
      {{0, 0, 0, 8, 0, 0, 0, 0.5f, 0, 8, 0.5f, 0.25f}, 0.5f, 0.375f},
      {{0, 0, 0, 1, 0, 0, 0.625f, 1, 0, 1.625f, 1, 0.375f}, 0.75f, 0.125f},
      {{0x1.8p-1f, -0x1p-3f, 2, 0x1.2p+1f, 0x1p-2f, 2.25f, 0x1p-1f, 0x1.4p+1f, 1.75f, 0x1.1p+2f, 0x1.3p+1f, 0x1.2p+1f},
       0x1.4p-2f, 0x1.8p-1f},
  };
  for (const P& c : cases) {
    const float* x = c.c;
    const Patch<float> p{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}, {x[9], x[10], x[11]}};
    const SurfacePoint<float> sp = patch_point(p, c.u, c.v);
    REQUIRE(std::isfinite(sp.curvature));
    const mpq_class U = q(c.u), V = q(c.v);
    mpq_class du[3], dv[3], tw[3];
    for (int k = 0; k < 3; ++k) {
      tw[k] = q(x[9 + k]) - q(x[3 + k]) - q(x[6 + k]) + q(x[k]);
      du[k] = q(x[3 + k]) - q(x[k]) + V * tw[k];
      dv[k] = q(x[6 + k]) - q(x[k]) + U * tw[k];
    }
    const mpq_class N[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
    const mpq_class NN = N[0] * N[0] + N[1] * N[1] + N[2] * N[2];
    const mpq_class k2 = q(sp.curvature) * q(sp.curvature);
    mpq_class best = 0;
    for (int t = 0; t < 360; ++t) {
      const double h = 0x1p-16, th = t * 3.14159265358979323846 / 180;
      const mpq_class a(h * std::cos(th)), b(h * std::sin(th));
      mpq_class d[3], dn = 0, dd = 0;
      for (int k = 0; k < 3; ++k) {
        d[k] = a * du[k] + b * dv[k] + a * b * tw[k];
        dn += d[k] * N[k];
        dd += d[k] * d[k];
      }
      const mpq_class r2 = dn * dn / (NN * dd * dd);
      CHECK(r2 <= k2);
      if (r2 > best) best = r2;
    }
    INFO("max ratio / curvature = " << std::sqrt(mpq_class(best / k2).get_d()));
    CHECK(best > k2 * mpq_class(0.45 * 0.45));
  }
}

namespace {
struct SphereCase {
  float c[3], r, q[3];
  int comp;
};
}  // namespace

TEST_CASE("sphere_point: pinned points near the sphere whose exact error is beyond half of p_error") {
  // c, r, q, the component at the edge: error 0.66 to 0.72 of the bound where r |n_c| dominates it
  // (|q - c| within 2^-10 r of r); the first, built by hand, where u (1 + 4u) |c_c| does: c_y =
  // 2^14, q at 2r from c with q_y - c_y one ULP, so r N_y is just below half an ULP of c_y, p_y =
  // c_y, and the error is 0.99 of the bound.
  const SphereCase cases[] = {
      {{0, 0x1p+14f, 0}, 1, {2, 0x1.000002p+14f, 0}, 1},
      {{-0x1.000068p-2f, -0x1.e424cap-2f, 0x1p-24f}, 0x1.00000cp+2f, {-0x1.28dd3ep+1f, -0x1.d448f8p+1f, 0x1.40c0e4p+0f}, 2},
      {{0x1.5137p-21f, -0x1.00005p-12f, 0x1.e8a68p-30f}, 0x1.1764bcp-8f, {0x1.0ac2a8p-13f, -0x1.1d589cp-8f, 0x1.27280ep-10f}, 0},
      {{-0x1.20fa26p-7f, -0x1.4947b6p-30f, 0x1.3f1c4p-20f}, 0x1.00007cp-4f, {-0x1.73a0bp-5f, 0x1.9f59f8p-5f, -0x1.013f8ep-14f}, 2},
  };
  mpfr_t s2, t, w[3];
  mpfr_inits2(256, s2, t, w[0], w[1], w[2], (mpfr_ptr)nullptr);
  for (const SphereCase& k : cases) {
    const Sphere<float> sph{{k.c[0], k.c[1], k.c[2]}, k.r};
    const SurfacePoint<float> sp = sphere_point(sph, vec3<float>{k.q[0], k.q[1], k.q[2]});
    mpfr_set_zero(s2, 1);
    for (int c = 0; c < 3; ++c) {
      mpfr_set_d(w[c], double(k.q[c]), MPFR_RNDN);
      mpfr_sub_d(w[c], w[c], double(k.c[c]), MPFR_RNDN);  // exact at 256 bits
      mpfr_sqr(t, w[c], MPFR_RNDN);
      mpfr_add(s2, s2, t, MPFR_RNDN);
    }
    mpfr_sqrt(s2, s2, MPFR_RNDN);
    for (int c = 0; c < 3; ++c) {
      mpfr_div(t, w[c], s2, MPFR_RNDN);
      mpfr_mul_d(t, t, double(k.r), MPFR_RNDN);
      mpfr_add_d(t, t, double(k.c[c]), MPFR_RNDN);  // X_c (relative error ~2^-250)
      mpfr_sub_d(t, t, double(sp.p[c]), MPFR_RNDN);
      mpfr_abs(t, t, MPFR_RNDN);
      INFO("component " << c << ": error / bound = " << mpfr_get_d(t, MPFR_RNDN) / double(sp.p_error[c]));
      CHECK(mpfr_cmp_d(t, double(sp.p_error[c]) * (1 - 1e-30)) <= 0);
      if (c == k.comp) CHECK(mpfr_cmp_d(t, double(sp.p_error[c]) * 0.5 * (1 + 1e-30)) > 0);
    }
  }
  mpfr_clears(s2, t, w[0], w[1], w[2], (mpfr_ptr)nullptr);
}

TEST_CASE("sphere_point: pinned points whose normal is turned beyond half of n_error") {
  // c, r, q: sin(angle(n, q - c)) is 0.53 to 0.55 of gamma(3).
  const SphereCase cases[] = {
      {{0x1.000002p-17f, 0x1.cccedp+3f, -0x1p-19f}, 0x1.8def4cp+7f, {-0x1.0e4ec4p+7f, 0x1.2d8f72p+7f, 0x1.a163eap+5f}, 0},
      {{-0x1.e1be5cp+4f, -0x1.8f0ca8p-15f, -0x1.fe5cdap-20f}, 0x1.7dbd5ep+5f, {-0x1.285012p+5f, -0x1.07aa1cp+5f, 0x1.0e71dcp+5f}, 0},
      {{0x1.6b758p-14f, 0x1.cdd768p+2f, -0x1p-19f}, 0x1.711bc6p+5f, {0x1.905f96p+1f, 0x1.3d399cp+5f, 0x1.054dap+5f}, 0},
  };
  for (const SphereCase& k : cases) {
    const Sphere<float> sph{{k.c[0], k.c[1], k.c[2]}, k.r};
    const SurfacePoint<float> sp = sphere_point(sph, vec3<float>{k.q[0], k.q[1], k.q[2]});
    mpq_class W[3];
    for (int c = 0; c < 3; ++c) W[c] = q(k.q[c]) - q(k.c[c]);
    check_angle_edge(sp.n, W, sp.n_error);
  }
}

TEST_CASE("sphere_point: the curvature bound is at least 1 / (2r), also where 1 / (2r) rounds down") {
  int rounded_down = 0;
  for (int i = 1; i <= 200; ++i) {
    const float r = float(i) * 0.375f;
    const SurfacePoint<float> sp = sphere_point(Sphere<float>{{0, 0, 0}, r}, vec3<float>{r, 0, 0});
    // k (2r) >= 1, exact in double (a product of two floats).
    CHECK(double(sp.curvature) * (2.0 * double(r)) >= 1.0);
    if (double(1.0f / (2.0f * r)) * (2.0 * double(r)) < 1.0) ++rounded_down;
  }
  CHECK(rounded_down > 20);  // the edge is exercised: without the step up these would fail
}
