#include "sweep/Progress.h"

#include <unistd.h>

#include <cstdio>

#include "core/RunProgress.h"  // formatDuration

namespace legsim {

Progress::Progress(std::string name, int total, bool quiet)
    : name_(std::move(name)),
      total_(total),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::caseDone(const CaseRow& row) {
  constexpr int kShownFailures = 3;
  ++done_;
  if (!row.completed && ++failed_ <= kShownFailures && !quiet_)
    std::fprintf(stderr, "%slegsim: case %d%s: %s%s\n", terminal_ ? "\r" : "", row.index,
                 failed_ == kShownFailures ? " (further failures: see results.csv)" : "",
                 row.message.c_str(), terminal_ ? "   " : "");
  auto now = std::chrono::steady_clock::now();
  if (now - last_ >= std::chrono::seconds(terminal_ ? 1 : 10)) {
    last_ = now;
    print(false);
  }
}

void Progress::finish() { print(true); }

void Progress::print(bool last) {
  if (quiet_) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  std::string eta = last ? "in " + formatDuration(elapsed)
                         : (rate > 0 ? "ETA " + formatDuration((total_ - done_) / rate) : "ETA -");
  std::fprintf(stderr, "%ssweep %s: %d/%d cases (%.0f %%), %d failed, %.1f cases/s, %s%s",
               terminal_ ? "\r" : "", name_.c_str(), done_, total_,
               total_ ? 100.0 * done_ / total_ : 100.0, failed_, rate, eta.c_str(),
               terminal_ && !last ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace legsim
