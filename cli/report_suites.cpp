// The sample suites' table (`isect report suites`, the report's first section): every method on
// the bundled example suites, side by side with the exact answers. Per primitive and family: how
// many cases each method gets right (hit/miss agrees with the exact class; boundary and degenerate
// cases accept either; oracle::verdict decides, as in the campaigns), its false misses and false
// hits, the leaks in edge/vertex groups (rows with one ray and triangles around a shared vertex), and the
// worst t error in float32 ULPs.
#include <cctype>
#include <cstdio>
#include <map>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "isect/fp.hpp"
#include "isect/verdict.hpp"
#include "report.hpp"

namespace isect::cli {
namespace {

struct Cell {
  int cases = 0, right = 0, false_miss = 0, false_hit = 0, leaks = 0, groups = 0;
  std::uint64_t ulp_max = 0;
};

std::string family_of(const std::string& id) {
  // Sample ids: `<family><n>` or a group `<family><n><letter>`; strip digits and the group letter.
  std::string f = id;
  if (!f.empty() && std::isalpha(static_cast<unsigned char>(f.back())) && f.size() > 1 &&
      std::isdigit(static_cast<unsigned char>(f[f.size() - 2])))
    f.pop_back();
  while (!f.empty() && std::isdigit(static_cast<unsigned char>(f.back()))) f.pop_back();
  return f;
}

// Leak groups come from the cases themselves: rows with the same ray (bit for bit) whose triangles
// form a small mesh, each sharing a vertex with another member (the samples' edge and vertex groups).
std::string ray_key(const io::CaseRow& r) {
  std::string k;
  for (float x : r.ray) k += std::to_string(float_bits(x)) + ",";
  return k;
}

bool is_mesh_group(const std::vector<io::CaseRow>& rows, const std::vector<std::size_t>& members) {
  if (members.size() < 2) return false;
  auto shares_vertex = [&](std::size_t a, std::size_t b) {
    for (int u = 0; u < 3; ++u)
      for (int v = 0; v < 3; ++v) {
        bool same = true;
        for (int c = 0; c < 3; ++c)
          same = same && float_bits(rows[a].shape[3 * u + c]) == float_bits(rows[b].shape[3 * v + c]);
        if (same) return true;
      }
    return false;
  };
  for (std::size_t i : members) {
    bool linked = false;
    for (std::size_t j : members) linked = linked || (i != j && shares_vertex(i, j));
    if (!linked) return false;
  }
  return true;
}

std::string suite_path(Primitive p, const std::string& dir) { return dir + "/" + primitive_name(p) + ".csv"; }

std::vector<io::CaseRow> read_suite(Primitive p, const std::string& dir) {
  try {
    return io::read_case_file(suite_path(p, dir), p);
  } catch (const io::CaseFileError& e) {
    throw Exit(2, e.what());
  }
}

void report_primitive(Primitive p, const std::string& dir, const std::vector<io::CaseRow>& rows) {
  const std::string path = suite_path(p, dir);
  const std::size_t nm = method_count(p);
  // key: family, then method*2+precision
  std::map<std::string, std::vector<Cell>> table;
  std::map<std::string, std::vector<std::size_t>> group_rows;
  std::vector<oracle::Answer> exact(rows.size());
  std::vector<std::vector<bool>> hits(rows.size(), std::vector<bool>(nm * 2));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    exact[i] = exact_answer(p, rows[i], oracle::kT32);
    const std::string fam = family_of(rows[i].id);
    auto& cells = table[fam];
    cells.resize(nm * 2);
    if (p == Primitive::triangle) group_rows[ray_key(rows[i])].push_back(i);
    for (std::size_t m = 0; m < nm; ++m)
      for (int k = 0; k < 2; ++k) {
        const auto prec = k == 0 ? io::Precision::f32 : io::Precision::f64;
        const io::MethodAnswer a = io::evaluate(p, m, prec, rows[i]);
        hits[i][m * 2 + k] = a.hit;
        Cell& c = cells[m * 2 + k];
        ++c.cases;
        const auto cls = exact[i].cls;
        // The campaigns' and fuzz targets' rule (isect/verdict.hpp); a conservative method's
        // missed boundary hit is counted with the false misses.
        switch (oracle::verdict(a.hit, cls, method_info(p, m).contract)) {
          case oracle::Verdict::right:
          case oracle::Verdict::either: ++c.right; break;
          case oracle::Verdict::false_miss:
          case oracle::Verdict::boundary_miss: ++c.false_miss; break;
          case oracle::Verdict::false_hit: ++c.false_hit; break;
        }
        if (cls == oracle::Class::interior && a.hit) {
          const std::uint64_t u = ulp_distance(float(a.t), exact[i].t32);
          if (u > c.ulp_max) c.ulp_max = u;
        }
      }
  }
  for (const auto& [key, members] : group_rows) {
    if (!is_mesh_group(rows, members)) continue;
    bool union_hit = false;
    for (auto i : members) union_hit |= exact[i].hit();
    auto& cells = table[family_of(rows[members[0]].id)];
    for (std::size_t mk = 0; mk < nm * 2; ++mk) {
      bool any = false;
      for (auto i : members) any |= hits[i][mk];
      const oracle::GroupVerdict g = oracle::group_verdict(union_hit, any);
      cells[mk].groups += g.counted;
      cells[mk].leaks += g.leak;
    }
  }
  std::printf("\n## %s (%zu cases from %s)\n\n", primitive_name(p), rows.size(), path.c_str());
  std::printf("Each cell: right/cases, then fm = false misses, fh = false hits, leaks/groups for edge and vertex\n"
              "groups, and the worst t error in float32 ULPs against the correctly rounded t.\n\n");
  std::printf("| family |");
  for (std::size_t m = 0; m < nm; ++m) std::printf(" %s f32 | %s f64 |", method_info(p, m).name, method_info(p, m).name);
  std::printf("\n|---|");
  for (std::size_t m = 0; m < nm * 2; ++m) std::printf("---|");
  std::printf("\n");
  for (const auto& [fam, cells] : table) {
    std::printf("| %s |", fam.c_str());
    for (const Cell& c : cells) {
      std::printf(" %d/%d", c.right, c.cases);
      if (c.false_miss) std::printf(" fm %d", c.false_miss);
      if (c.false_hit) std::printf(" fh %d", c.false_hit);
      if (c.groups) std::printf(" leaks %d/%d", c.leaks, c.groups);
      std::printf(" ulp<=%llu |", static_cast<unsigned long long>(c.ulp_max));
    }
    std::printf("\n");
  }
}

}  // namespace

std::vector<Primitive> report_primitives(const std::string& list_arg) {
  std::vector<Primitive> prims;  // every name checked before anything is printed
  std::string list = list_arg + ",";
  for (std::size_t pos; (pos = list.find(',')) != std::string::npos; list.erase(0, pos + 1))
    if (pos) prims.push_back(primitive_arg(list.substr(0, pos)));
  if (prims.empty()) throw Exit(2, "report: --primitives names no primitive");
  return prims;
}

void print_suites_report(const std::string& cases, const std::string& primitives) {
  const std::vector<Primitive> prims = report_primitives(primitives);
  std::vector<std::vector<io::CaseRow>> suites;  // read and checked before anything is printed
  for (Primitive p : prims) suites.push_back(read_suite(p, cases));
  std::printf("# Every method on the example suites, against the exact oracle\n");
  std::printf("\nSuites: %s (float32-exact case files). Oracle: exact class and correctly rounded t.\n",
              cases.c_str());
  for (std::size_t i = 0; i < prims.size(); ++i) report_primitive(prims[i], cases, suites[i]);
}

}  // namespace isect::cli
