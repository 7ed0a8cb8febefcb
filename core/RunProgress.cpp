#include "core/RunProgress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace legsim {

std::string formatDuration(double s) {
  char text[32];
  if (s < 60)
    std::snprintf(text, sizeof text, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  else
    std::snprintf(text, sizeof text, "%d h %02d min", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  return text;
}

namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void toStderr(const std::string& text) {
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace

RunProgress::RunProgress(double endTime, bool quiet)
    : RunProgress(endTime, quiet, {}, ::isatty(STDERR_FILENO) != 0, steadySeconds, toStderr) {
  // A log file gets a line every 10 s, not a screenful of rewrites.
  if (!terminal_) pacing_.interval = 10.0;
}

RunProgress::RunProgress(double endTime, bool quiet, Pacing pacing, bool terminal, Clock clock,
                         Sink sink)
    : endTime_(endTime),
      quiet_(quiet),
      terminal_(terminal),
      pacing_(pacing),
      clock_(std::move(clock)),
      sink_(std::move(sink)),
      start_(quiet ? 0.0 : clock_()),
      last_(start_) {}

void RunProgress::update(double simulatedTime) {
  if (quiet_ || finished_) return;
  const double now = clock_();
  if (now - start_ < pacing_.silentFor || (shown_ > 0 && now - last_ < pacing_.interval)) return;
  last_ = now;
  ++shown_;
  sink_(line(simulatedTime, now - start_));
}

void RunProgress::finish() {
  // Off a terminal every update is a line of its own already.
  if (shown_ > 0 && terminal_ && !finished_) sink_("\n");
  finished_ = true;
}

std::string RunProgress::line(double t, double elapsed) const {
  const double share = endTime_ > 0 ? t / endTime_ : 1.0;
  const std::string left = share > 0 ? formatDuration(elapsed * (1.0 / share - 1.0)) : "-";
  char text[160];
  std::snprintf(text, sizeof text, "%st = %.1f ms of %.1f ms (%.0f %%), %s elapsed, ETA %s%s",
                terminal_ ? "\r  " : "  ", t * 1e3, endTime_ * 1e3, 100.0 * share,
                formatDuration(elapsed).c_str(), left.c_str(), terminal_ ? "   " : "\n");
  return text;
}

}  // namespace legsim
