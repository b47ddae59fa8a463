// oracle/src/stats.hpp — the per-thread call/fallback counters behind isect::oracle::stats().
// Private to oracle/src. Every public filtered function (triangle, box, sphere, patch) calls
// count_call() once per call, count_exact_stage() when its exact double stage answered, and
// count_fallback() when it had to run the GMP path; the *_exact functions called directly count
// nothing. Inline: a call per oracle call into another translation unit was a visible share of
// the triangle filter's time.
#pragma once

#include "isect/oracle.hpp"

namespace isect::oracle::detail {

// Per thread so that campaigns running on several threads need no synchronisation.
inline thread_local Stats g_stats;

inline void count_call() { ++g_stats.calls; }
inline void count_fallback() { ++g_stats.fallbacks; }
inline void count_exact_stage() { ++g_stats.exact_stage; }

}  // namespace isect::oracle::detail
