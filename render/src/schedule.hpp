// Scheduling a render: its tasks (corner rows, tiles) on a TBB arena of the run's thread count,
// cancellation (a signal flag from the caller, or a task limit in tests) polled between tasks
// and inside them, and the progress line.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "isect/arena_start.hpp"
#include "isect/progress.hpp"
#include "isect/render.hpp"
#include "stop_flag.hpp"

namespace isect::render::detail {

class Scheduler {
 public:
  // `total` tasks will run (for the progress line).
  Scheduler(const RenderOptions& opt, int total)
      : opt_(opt), stop_(opt.cancel), progress_("render", std::uint64_t(std::max(0, total)), opt.progress) {}

  const StopFlag& stop() const { return stop_; }

  // Creates the arena and starts its threads (isect/arena_start.hpp), before the trace clock.
  void start() { start_arena_threads(arena()); }
  bool stopped() const { return stop_(); }

  // Runs task(i) for i in [0, n) in parallel; a task that starts after the run was stopped is
  // skipped (task must not be called then), and each finished one advances the progress line.
  template <class F> void run(int n, F&& task) {
    if (n <= 0) return;
    arena().execute([&] {
      tbb::parallel_for(0, n, [&](int i) {
        if (begin()) return;
        task(i);
        progress_.update(std::uint64_t(done_.fetch_add(1) + 1));
      });
    });
  }

 private:
  // Whether the task about to start is cancelled (then the run is stopped).
  bool begin() {
    const bool limit = opt_.stop_after_tasks >= 0 && started_.fetch_add(1) >= opt_.stop_after_tasks;
    if (limit || stop_()) {
      stop_.set();
      return true;
    }
    return false;
  }
  tbb::task_arena& arena() {
    if (!arena_) {
      const int threads = opt_.threads > 0 ? opt_.threads : tbb::this_task_arena::max_concurrency();
      // Allow `threads` even above TBB's default worker limit (hardware threads).
      gc_ = std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism,
          std::max<std::size_t>(std::size_t(threads),
                                tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
      arena_ = std::make_unique<tbb::task_arena>(threads);
    }
    return *arena_;
  }

  const RenderOptions& opt_;
  StopFlag stop_;
  io::Progress progress_;
  std::atomic<int> started_{0}, done_{0};
  std::unique_ptr<tbb::global_control> gc_;
  std::unique_ptr<tbb::task_arena> arena_;
};

}  // namespace isect::render::detail
