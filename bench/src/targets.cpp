// The targets the benchmark checks its numbers against, as data: one table for the kernel ratios
// (`isect bench`), one for the tracer against Embree (`isect bench render`). The issues they come
// from are named beside each.
#include <cstdio>

#include "internal.hpp"

namespace isect::bench {

const std::vector<KernelTarget>& kernel_targets() {
  static const std::string one = kOneRayFamily;
  static const std::vector<KernelTarget> t = {
      // issue 5: batched kernels
      {"scalar/batch8 moller_trumbore f32 (random)", {"triangle", "moller_trumbore", "scalar", "random"},
       {"triangle", "moller_trumbore", "batch8", "random"}, ">=", 2.5},
      {"batch8 watertight / batch8 moller_trumbore (random)", {"triangle", "watertight", "batch8", "random"},
       {"triangle", "moller_trumbore", "batch8", "random"}, "<=", 1.5},
      // the one-ray layout (random_1x64): watertight's per-ray work once per ray (Woop et al.)
      {"batch8 watertight_1ray / batch8 moller_trumbore (" + one + ")", {"triangle", "watertight_1ray", "batch8", one},
       {"triangle", "moller_trumbore", "batch8", one}, "<=", 1.5},
      {"batch8 watertight_1ray / batch8 moller_trumbore_1ray (" + one + ")", {"triangle", "watertight_1ray", "batch8", one},
       {"triangle", "moller_trumbore_1ray", "batch8", one}, "<=", 1.5},
      // issue 15: the accurate rungs
      {"batch8 watertight_accurate_1ray / batch8 moller_trumbore (" + one + ")",
       {"triangle", "watertight_accurate_1ray", "batch8", one}, {"triangle", "moller_trumbore", "batch8", one}, "<=", 2.5},
      {"batch8 watertight_accurate_1ray / batch8 moller_trumbore_1ray (" + one + ")",
       {"triangle", "watertight_accurate_1ray", "batch8", one}, {"triangle", "moller_trumbore_1ray", "batch8", one}, "<=",
       2.5},
      {"batch8 watertight_accurate / batch8 moller_trumbore (random)", {"triangle", "watertight_accurate", "batch8", "random"},
       {"triangle", "moller_trumbore", "batch8", "random"}, "<=", 2.5},
      // issue 5: scalar watertight's cost
      {"scalar watertight / scalar moller_trumbore f32 (random)", {"triangle", "watertight", "scalar", "random"},
       {"triangle", "moller_trumbore", "scalar", "random"}, "<=", 1.15},
      // each batched kernel against the hand-written kernel of the same arithmetic
      {"batch8 moller_trumbore / hand-written AVX2 unfused (random)", {"triangle", "moller_trumbore", "batch8", "random"},
       {"triangle", "moller_trumbore_avx2_handwritten", "peer", "random"}, "<=", 1.0},
      {"batch8 moller_trumbore_fma / hand-written AVX2 FMA (random)", {"triangle", "moller_trumbore_fma", "batch8", "random"},
       {"triangle", "moller_trumbore_fma_avx2_handwritten", "peer", "random"}, "<=", 1.0},
  };
  return t;
}

const double kAchievedLimitTarget = 0.75;  // issue 5: a kernel's time against its port-class bound

const std::vector<RenderTarget>& render_targets() {
  // issue 13: isect's rays/s over Embree 3's on the same rays, same machine and threads (eye rows:
  // the render; full rows: the replay of the render's recorded rays; render_bench.cpp)
  static const std::vector<RenderTarget> t = {
      {"balls-eye", ">=", 1.0},   {"terrain-eye", ">=", 1.0}, {"mount-eye", ">=", 1.0},
      {"balls-full", ">=", 0.8},  {"terrain-full", ">=", 0.8}, {"mount-full", ">=", 0.8},
  };
  return t;
}

bool meets(const std::string& op, double v, double target) { return op == ">=" ? v >= target : v <= target; }

std::string target_text(const std::string& what, double v, const std::string& op, double target) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " = %.2f (want %s %.2f): ", v, op.c_str(), target);
  return "target: " + what + buf + (meets(op, v, target) ? "met" : "NOT met");
}

}  // namespace isect::bench
