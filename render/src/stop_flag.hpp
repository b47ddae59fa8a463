// The run's stop flag (render-internal).
#pragma once

#include <atomic>

namespace isect::render::detail {

// Set once the run must stop: the caller's flag (SIGINT/SIGTERM) or the scheduler's own. Work
// polls it between tasks, per pixel and inside long sample loops.
class StopFlag {
 public:
  explicit StopFlag(const std::atomic<bool>* external) : ext_(external) {}
  bool operator()() const {
    return own_.load(std::memory_order_relaxed) || (ext_ && ext_->load(std::memory_order_relaxed));
  }
  void set() { own_.store(true, std::memory_order_relaxed); }

 private:
  const std::atomic<bool>* ext_;
  std::atomic<bool> own_{false};
};

}  // namespace isect::render::detail
