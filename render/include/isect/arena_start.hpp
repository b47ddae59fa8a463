// isect/arena_start.hpp — start a TBB arena's threads before a timed run: each of the arena's
// max_concurrency() tasks waits until all have begun (or the time limit, for all of them
// together, has passed). TBB starts workers lazily and lets idle ones sleep; without this, the
// first milliseconds of a timed parallel loop run on fewer threads, and a side that was not
// started pays for it. The tracer's
// scheduler, its replay and the bench's Embree side all call this, so each side is timed with its
// threads running.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace isect {

inline void start_arena_threads(tbb::task_arena& arena,
                                std::chrono::milliseconds limit = std::chrono::milliseconds(5)) {
  const int n = arena.max_concurrency();
  std::atomic<int> arrived{0};
  const auto deadline = std::chrono::steady_clock::now() + limit;
  arena.execute([&] {
    tbb::parallel_for(
        0, n,
        [&](int) {
          arrived.fetch_add(1);
          while (arrived.load() < n && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
        },
        tbb::simple_partitioner());
  });
}

}  // namespace isect
