// isect/progress.hpp — one progress line for long work on stderr, shared by the tools.
//
// On a terminal the line is redrawn in place ("\r") at every whole percent; otherwise (a file, a
// pipe, CI logs) a new line is printed every 10% so the log stays short. Either way the last line
// is the one for 100%, printed once. Thread-safe: workers call done(k) as units finish, in any order.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace isect::io {

class Progress {
 public:
  // `label` starts every line ("render", "sweep"); `total` units; nothing is printed when !enabled.
  Progress(std::string label, std::uint64_t total, bool enabled);
  // `count` units (of total) are finished now. Counts that arrive late (smaller than one already
  // reported) print nothing.
  void update(std::uint64_t count);
  // An extra note after the counts on the next line ("scene wall, rtg6").
  void set_note(std::string note);

 private:
  std::string label_, note_;
  std::uint64_t total_ = 0, last_done_ = 0;
  int last_pct_ = -1;
  bool enabled_ = false, tty_ = false;
  std::chrono::steady_clock::time_point start_;
  std::mutex mu_;
};

}  // namespace isect::io
