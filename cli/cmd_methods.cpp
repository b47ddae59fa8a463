// isect methods [PRIMITIVE]: the registry, as a table.
#include <algorithm>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "common.hpp"

namespace isect::cli {
namespace {

std::string flags(unsigned c) {
  std::string s;
  auto add = [&](unsigned bit, const char* name) {
    if (c & bit) s += std::string(s.empty() ? "" : ",") + name;
  };
  add(kWatertight, "watertight");
  add(kConservative, "conservative");
  add(kExactShape, "exact-shape");
  add(kNoNaN, "no-nan");
  add(kCertifiedT, "certified-t");
  return s.empty() ? "-" : s;
}

void add(CLI::App& root) {
  auto* cmd = root.add_subcommand("methods", "List every registered method with its precisions and description");
  static std::string prim;
  cmd->add_option("primitive", prim, "triangle, box, sphere or patch (default: all)");
  cmd->callback([] {
    std::vector<Primitive> prims{Primitive::triangle, Primitive::box, Primitive::sphere, Primitive::patch};
    if (!prim.empty()) prims = {primitive_arg(prim)};
    // The method column as wide as the longest name listed (aligned columns for any registry).
    int w = 16;
    for (Primitive p : prims)
      for (std::size_t i = 0; i < method_count(p); ++i)
        w = std::max(w, int(std::string(method_info(p, i).name).size()));
    std::printf("%-9s %-*s %-12s %-46s %s\n", "primitive", w, "method", "precisions", "contract", "description");
    for (Primitive p : prims) {
      for (std::size_t i = 0; i < method_count(p); ++i) {
        const MethodInfo& m = method_info(p, i);
        std::printf("%-9s %-*s %-12s %-46s %s\n", primitive_name(p), w, m.name, "f32,f64",
                    flags(m.contract).c_str(), m.description);
      }
      std::printf("%-9s %-*s %-12s %-46s %s\n", primitive_name(p), w, "exact", "exact", "oracle",
                  "exact class and correctly rounded t (CGAL/GMP/MPFR, filtered)");
    }
  });
}

}  // namespace
ISECT_REGISTER_COMMAND(10, add);
}  // namespace isect::cli
