// One progress line on stderr (isect/progress.hpp).
#include "isect/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace isect::io {

Progress::Progress(std::string label, std::uint64_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && total > 0), tty_(isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::set_note(std::string note) {
  std::lock_guard<std::mutex> lk(mu_);
  note_ = std::move(note);
}

void Progress::update(std::uint64_t d) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lk(mu_);
  // Counts are compared under the lock, so lines come out in order: a worker that finished
  // earlier but reached the printer later has nothing newer to say (no stale line after 100%).
  if (d <= last_done_) return;
  last_done_ = d;
  const int pct = int(100.0 * double(d) / double(total_));
  const int step = tty_ ? 1 : 10;
  if (pct / step == last_pct_ / step && d != total_) return;
  last_pct_ = pct;
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = el * double(total_ - d) / double(d);
  const char* sep = note_.empty() ? "" : "  ";
  if (tty_) {
    char bar[41];
    const int f = pct * 40 / 100;
    for (int i = 0; i < 40; ++i) bar[i] = i < f ? '#' : '.';
    bar[40] = 0;
    std::fprintf(stderr, "\r%s: [%s] %3d%% %6.1fs ETA %6.1fs%s%s", label_.c_str(), bar, pct, el, eta, sep,
                 note_.c_str());
    if (d == total_) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "%s: %3d%% (%llu/%llu) elapsed %.1fs ETA %.1fs%s%s\n", label_.c_str(), pct,
                 static_cast<unsigned long long>(d), static_cast<unsigned long long>(total_), el, eta, sep,
                 note_.c_str());
  }
}

}  // namespace isect::io
