// fuzz/targets/parsers.hpp — what the parser targets assert: a parser either refuses its input
// with its own error type (a message naming the place) or returns values that keep the rules
// (isect/casefile.hpp for cases; scene_util.hpp's rules for scenes). No crash, no undefined
// behaviour, no unbounded allocation (the sanitizers and libFuzzer's -rss_limit_mb decide).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace isect::fuzz_target {

[[noreturn]] inline void violated(const char* what) {
  std::fprintf(stderr, "parser contract violated: %s\n", what);
  std::abort();
}

// A scene value the parser let through must be finite and within the coordinate rule.
inline void require_scene_value(double v, const char* what) {
  if (!std::isfinite(v) || std::fabs(v) > 1e18) violated(what);
}

}  // namespace isect::fuzz_target
