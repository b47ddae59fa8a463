// The BVH node tests (isect/box_slab_rcp.hpp, 4 and 8 wide in isect/bvh_node.hpp) against the exact
// oracle: no form misses a box the ray segment meets, and each reports an entry that is not beyond
// the exact entry (what lets a BVH skip nodes entered after its best hit).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "isect/box_slab_rcp.hpp"
#include "isect/bvh_node.hpp"
#include "isect/oracle.hpp"
#include "isect/oracle_families.hpp"
#include "isect/registry.hpp"

using namespace isect;

namespace {

template <int N> bvh::Node<float, N> node_of(const Box<float> (&b)[N]) {
  bvh::Node<float, N> n{};
  for (int i = 0; i < N; ++i) {
    for (int a = 0; a < 3; ++a) { n.lo[a][i] = b[i].lo[a]; n.hi[a][i] = b[i].hi[a]; }
    n.child[i] = 0;
    n.count[i] = 1;
  }
  return n;
}

}  // namespace

TEST_CASE("slab_robust_rcp, all forms, scalar rows and 4-wide kernels: never miss what the oracle hits") {
  // Every oracle box family; each case in its own form(s), forced to the widening form, and with
  // a negative tmin; the node kernels with the case's box in one lane and other cases' boxes in
  // the others. t32 is the exact entry correctly rounded: a conservative entry lies at most half a
  // float ulp above it (2^-24 relative), never more.
  int exact_hits = 0, misses = 0, runs[3] = {0, 0, 0};
  double excess = 0;
  for (const std::string fam : oracle::case_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 3000, 23);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      for (int variant = 0; variant < 2; ++variant) {
        Ray<float> r = cases[k].ray;
        if (variant == 1) r.tmin = -float(k % 9);
        if (!valid_ray(r)) continue;
        const Box<float>& b = cases[k].box;
        const oracle::Answer a = oracle::box(r, b, oracle::kT32);
        if (!a.hit()) continue;
        ++exact_hits;
        Box<float> boxes[8];
        const int lane = int(k % 8);
        for (int i = 0; i < 8; ++i) boxes[i] = cases[(k + std::size_t(i) + 1) % cases.size()].box;
        boxes[lane] = b;
        const bvh::Node<float, 8> n = node_of<8>(boxes);
        const bvh::NodeRay<float, 8> q = bvh::node_ray<float, 8>(r);
        Box<float> boxes4[4];
        for (int i = 0; i < 4; ++i) boxes4[i] = boxes[(lane / 4) * 4 + i];
        const bvh::Node<float, 4> n4 = node_of<4>(boxes4);
        const bvh::NodeRay<float, 4> q4 = bvh::node_ray<float, 4>(r);
        for (int f = 0; f < 3; ++f) {
          const auto form = box::RcpForm(f);
          if (form == box::RcpForm::narrow && !(q.r.tame && box::rcp_tame_box(b))) continue;
          if (form == box::RcpForm::folded && !q.r.fold) continue;
          ++runs[f];
          float e[8], e4[4];
          const unsigned m = bvh::node_test(q, form, n, r.tmax, e);
          const unsigned m4 = bvh::node_test(q4, form, n4, r.tmax, e4);
          if (!(m >> lane & 1) || !(m4 >> (lane % 4) & 1)) {
            ++misses;
            UNSCOPED_INFO(fam << " case " << k << " variant " << variant << " form " << box::rcp_form_name(form));
            continue;
          }
          if (a.t32 != 0.f) excess = std::max(excess, (e[lane] - double(a.t32)) / std::fabs(double(a.t32)));
        }
        // The registry rows (and their double versions on the same float input).
        const Ray<double> r64{vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
        const Box<double> b64{vec3<double>(b.lo), vec3<double>(b.hi)};
        for (const char* name : {"slab_robust_rcp", "slab_robust_rcp_folded", "slab_robust_rcp_narrow"}) {
          const BoxMethod* m = box_methods().find(name);
          REQUIRE(m);
          if (!m->f32(r, b).hit || !m->f64(r64, b64).hit) {
            ++misses;
            UNSCOPED_INFO(fam << " case " << k << " variant " << variant << " row " << name);
          }
        }
      }
    }
  }
  CHECK(misses == 0);
  CHECK(exact_hits > 2000);
  CHECK(runs[0] > 1000);  // every form ran on many exact hits
  CHECK(runs[1] > 1000);
  CHECK(runs[2] == exact_hits);
  CHECK(excess <= 0x1p-24);
}

TEST_CASE("slab_robust_rcp in double: the 4-wide kernels never miss what the oracle hits (float input)") {
  int exact_hits = 0, misses = 0;
  for (const std::string fam : oracle::case_families("box")) {
    const auto cases = oracle::make_box_cases(fam, 1500, 31);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Ray<float>& rf = cases[k].ray;
      if (!valid_ray(rf)) continue;
      const oracle::Answer a = oracle::box(rf, cases[k].box, oracle::kClassOnly);
      if (!a.hit()) continue;
      ++exact_hits;
      const Ray<double> r{vec3<double>(rf.o), vec3<double>(rf.d), double(rf.tmin), double(rf.tmax)};
      bvh::Node<double, 4> n{};
      for (int i = 0; i < 4; ++i) {
        const Box<float>& b = cases[(k + std::size_t(i)) % cases.size()].box;
        for (int ax = 0; ax < 3; ++ax) { n.lo[ax][i] = b.lo[ax]; n.hi[ax][i] = b.hi[ax]; }
      }
      const bvh::NodeRay<double, 4> q = bvh::node_ray<double, 4>(r);
      for (int f = 0; f < 3; ++f) {
        const auto form = box::RcpForm(f);
        if (form == box::RcpForm::narrow && !(q.r.tame && box::rcp_tame_box(n.box(0)))) continue;
        if (form == box::RcpForm::folded && !q.r.fold) continue;
        double e[4];
        if (!(bvh::node_test(q, form, n, r.tmax, e) & 1u)) ++misses;
      }
    }
  }
  CHECK(misses == 0);
  CHECK(exact_hits > 2000);
}
