// oracle/src/stats.hpp — the per-thread call/fallback counters behind isect::oracle::stats().
// Private to oracle/src. Every public filtered function (triangle, box, sphere, patch) calls
// count_call() once per call, count_exact_stage() when its exact double stage answered, and
// count_fallback() when it had to run the GMP path; the *_exact functions called directly count nothing.
#pragma once

namespace isect::oracle::detail {

void count_call();
void count_fallback();
void count_exact_stage();

}  // namespace isect::oracle::detail
