// isect explain PRIMITIVE [CASE...] — one case, every method beside the exact answer, for a human.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <unistd.h>

#include "commands.hpp"
#include "common.hpp"
#include "isect/fp.hpp"
#include "isect/fuzz/campaign.hpp"

namespace isect::cli {
namespace {

struct Options {
  std::string primitive;
  std::vector<std::string> fields;
  std::string precision = "all";
};

std::string verdict(const oracle::Answer& ex, bool hit) {
  switch (ex.cls) {
    case oracle::Class::interior: return hit ? "right" : "WRONG (false miss)";
    case oracle::Class::miss: return hit ? "WRONG (false hit)" : "right";
    case oracle::Class::boundary: return "either is right (boundary)";
    case oracle::Class::degenerate: return "either is right (degenerate)";
    case oracle::Class::invalid: return hit ? "WRONG (hit on invalid input)" : "right (defined miss)";
  }
  return "?";
}

void run(const Options& o) {
  const Primitive p = primitive_arg(o.primitive);
  std::string text;
  for (const auto& f : o.fields) text += (text.empty() ? "" : ",") + f;
  std::string source = "<command line>";
  if (text.empty()) {
    if (isatty(0)) throw Exit(2, "explain: give the case on the command line or as one line on stdin");
    std::getline(std::cin, text);
    source = "<stdin>";
  }
  const std::size_t nums = 8 + std::size_t(io::shape_columns(p));
  {  // Commas, spaces and tabs all separate fields.
    std::string norm, tok;
    for (char c : text + ",") {
      if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
        if (!tok.empty()) norm += (norm.empty() ? "" : ",") + tok;
        tok.clear();
      } else {
        tok += c;
      }
    }
    text = norm;
  }
  const auto precs = select_precisions(o.precision);  // before anything is printed
  std::size_t nfields = io::split_csv(text).size();
  // An id is never a number: with one field too many and a number first, the columns would shift
  // silently (an extra value, a decimal comma), so that is an error.
  bool id_first = false;
  if (nfields >= nums + 1) {
    const std::string first(io::split_csv(text)[0]);
    try {
      (void)io::parse_float32(first);
    } catch (const std::invalid_argument&) {
      id_first = true;
    }
    if (!id_first)
      throw Exit(2, "explain: " + source + ": " + std::to_string(nfields) + " fields, expected " +
                        std::to_string(nums) + " numbers (ox,oy,oz,dx,dy,dz,tmin,tmax and " +
                        std::to_string(nums - 8) + " " + primitive_name(p) +
                        " columns), optionally after an id (a decimal comma or an extra value?)");
  }
  if (nfields > nums + 1) {
    // A findings row (id, the case, then kind,class,hit,t...): explain the case part. Anything
    // else after the case is an error, not ignored.
    const std::string kind(io::split_csv(text)[nums + 1]);
    bool known = false;
    for (const std::string& k : fuzz::finding_kinds()) known = known || kind == k;
    if (!known)
      throw Exit(2, "explain: " + source + ": " + std::to_string(nfields) + " fields: after the id and the " +
                        std::to_string(nums) + " numbers of a " + primitive_name(p) +
                        " case only a findings row's kind,class,hit,t may follow, not '" + kind + "'");
    std::size_t cut = 0;
    for (std::size_t k = 0; k < nums + 1; ++k) cut = text.find(',', cut) + 1;
    text.resize(cut - 1);
    nfields = nums + 1;
  }
  io::CaseRow row;
  try {
    row = io::parse_case_line(text, p, source, nfields == nums + 1);
  } catch (const io::CaseFileError& e) {
    throw Exit(2, e.what());
  }
  const auto ray = io::ray_of(row);
  std::printf("%s case %s\n", primitive_name(p), row.id.c_str());
  std::printf("  origin    (%s, %s, %s)\n  direction (%s, %s, %s)\n  t range   [%s, %s]\n",
              io::hex(ray.o.x).c_str(), io::hex(ray.o.y).c_str(), io::hex(ray.o.z).c_str(), io::hex(ray.d.x).c_str(),
              io::hex(ray.d.y).c_str(), io::hex(ray.d.z).c_str(), io::hex(ray.tmin).c_str(), io::hex(ray.tmax).c_str());
  const oracle::Answer ex = exact_answer(p, row);
  std::printf("\nexact: %s", oracle::class_name(ex.cls));
  if (ex.hit()) {
    std::printf(", t = %s (%.9g; double %s)", io::hex(ex.t32).c_str(), double(ex.t32), io::hex(ex.t64).c_str());
    if (p == Primitive::triangle || p == Primitive::patch)
      std::printf(", u = %.9g, v = %.9g", double(ex.u32), double(ex.v32));
    if (p == Primitive::box) std::printf(", exit t = %s", io::hex(ex.t_exit32).c_str());
  }
  if (ex.feature != oracle::Feature::none) std::printf(", on %s", oracle::feature_name(ex.feature));
  std::printf("%s\n\n", ex.filtered ? "" : "  (decided by the exact path: the filter could not certify it)");
  std::printf("%-16s %-4s %-5s %-22s %-16s %-10s %s\n", "method", "prec", "hit", "t", "t (decimal)", "err (ulp)",
              "verdict");
  for (std::size_t m = 0; m < method_count(p); ++m)
    for (io::Precision prec : precs) {
      const io::MethodAnswer a = io::evaluate(p, m, prec, row);
      std::string t = "-", dec = "-", err = "-";
      if (a.hit) {
        t = prec == io::Precision::f32 ? io::hex(float(a.t)) : io::hex(a.t);
        char b[32];
        std::snprintf(b, sizeof b, "%.9g", a.t);
        dec = b;
        if (ex.hit()) {
          // Error in float32 ULPs against the correctly rounded t (an f64 answer is rounded first).
          err = std::to_string(ulp_distance(float(a.t), ex.t32));
        }
      }
      std::printf("%-16s %-4s %-5s %-22s %-16s %-10s %s\n", method_info(p, m).name, io::precision_name(prec),
                  a.hit ? "hit" : "miss", t.c_str(), dec.c_str(), err.c_str(), verdict(ex, a.hit).c_str());
    }
}

void add(CLI::App& root) {
  static Options o;
  auto* cmd = root.add_subcommand("explain", "Explain one case: every method's answer beside the exact one");
  cmd->add_option("primitive", o.primitive, "triangle, box, sphere or patch")->required();
  cmd->add_option("case", o.fields,
                  "the case's columns (comma- or space-separated, id optional); read from stdin when absent");
  cmd->add_option("-p,--precision", o.precision, "f32, f64 or all (default all)");
  cmd->footer("Example: isect explain sphere 0,0,-5,0,0,1,0,inf,0,0,0,1\n"
              "A row of a campaign's findings file can be piped in as it is (trailing columns are ignored):\n"
              "  sed -n 2p out/findings/watertight-f32.csv | isect explain triangle");
  cmd->callback([] { run(o); });
}

}  // namespace
ISECT_REGISTER_COMMAND(30, add);
}  // namespace isect::cli
