// cli/signals.hpp — Ctrl-C and SIGTERM for the long-running commands (fuzz, bench, render).
// While a StopOnSignal lives, the first SIGINT or SIGTERM sets its flag (the run stops at its next
// check, keeps what it did and exits 1); a second one ends the process at once with the default
// action, for a run that does not stop.
#pragma once

#include <atomic>
#include <csignal>

namespace isect::cli {

class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  const std::atomic<bool>* flag() const;
  bool stopped() const { return flag()->load(); }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace isect::cli
