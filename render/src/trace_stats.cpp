// Summing the per-thread counters of a run into its statistics.
#include "trace_stats.hpp"

namespace isect::render::detail {

void add_thread_stats(RenderStats& s, const ThreadStats& t, const std::map<std::string, std::string>& method_name) {
  s.primary += t.primary; s.shadow += t.shadow; s.reflection += t.reflection;
  s.refraction += t.refraction; s.glossy += t.glossy; s.primary_hits += t.primary_hits;
  s.pixel_samples += t.pixel_samples; s.lens_samples += t.lens_samples; s.time_samples += t.time_samples;
  s.light_samples += t.light_samples; s.glossy_samples += t.glossy_samples;
  s.bvh_nodes += t.c.nodes;
  for (int f = 0; f < 3; ++f)
    if (t.c.rcp_form[f]) s.node_test_rays[box::rcp_form_name(box::RcpForm(f))] += t.c.rcp_form[f];
  // Height-field cells are counted under both kHeightField and kPatch by the traversal; the
  // general patches are the difference (their method may differ from the cells').
  const std::uint64_t counts[kKinds] = {t.c.tests[kSphere], t.c.tests[kTriangle], t.c.tests[kBoxPrim],
                                        t.c.tests[kPatch] - t.c.tests[kHeightField], t.c.tests[kHeightField],
                                        t.c.tests[kCone]};
  static const char* kinds[kKinds] = {"sphere", "triangle", "box", "patch", "heightfield-cells", "cone"};
  static const char* method_key[kKinds] = {"sphere", "triangle", "box", "patch", "heightfield", "cone"};
  for (int k = 0; k < kKinds; ++k) {
    if (!counts[k]) continue;
    const auto it = method_name.find(method_key[k]);
    s.tests[std::string(kinds[k]) + (it != method_name.end() ? "/" + it->second : std::string())] += counts[k];
  }
  const auto box = method_name.find("box");
  s.tests["bvh-box/" + (box != method_name.end() ? box->second : std::string())] += t.c.box_tests;
}

}  // namespace isect::render::detail
