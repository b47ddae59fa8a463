// cli/report.hpp — the pieces of `isect report` that live in their own files.
#pragma once

#include <string>
#include <vector>

#include "isect/registry.hpp"

namespace isect::cli {

// The primitives of a comma-separated list (Exit(2) naming a bad one, before anything is printed).
std::vector<Primitive> report_primitives(const std::string& list);
// The sample suites' Markdown table on stdout: every method on cases/<primitive>.csv.
void print_suites_report(const std::string& cases, const std::string& primitives);

}  // namespace isect::cli
