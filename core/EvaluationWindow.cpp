#include "core/EvaluationWindow.h"

#include <cstdio>

#include "core/Channels.h"
#include "core/Error.h"

namespace legsim {

EvaluationWindow::EvaluationWindow(const EvaluationWindowSpec& spec, const ChannelRecorder& rec)
    : spec_(spec) {
  for (const auto& f : spec_.failures) {
    int c = rec.find(f.channel);
    LEGSIM_ASSERT(c >= 0, "evaluation window: no channel " + f.channel);
    channels_.push_back(c);
  }
}

bool EvaluationWindow::update(double t, double h, const std::vector<double>& values) {
  if (closed_ || spec_.kind == EvaluationWindowSpec::Kind::Run) return false;
  if (spec_.kind == EvaluationWindowSpec::Kind::Impact && failed_ < 0) {
    for (size_t k = 0; k < channels_.size() && failed_ < 0; ++k)
      if (values[channels_[k]] >= spec_.failures[k].count - 0.5)  // counts are whole numbers
        failed_ = static_cast<int>(k), failureTime_ = t;
    if (failed_ < 0) return false;
  }
  const double close =
      spec_.kind == EvaluationWindowSpec::Kind::Fixed ? spec_.end : failureTime_ + spec_.margin;
  if (t < close - 0.5 * h) return false;  // the sample nearest `close` is the last inside
  closed_ = true, end_ = t;
  return true;
}

const char* EvaluationWindow::kindName() const {
  switch (spec_.kind) {
    case EvaluationWindowSpec::Kind::Impact:
      return "impact";
    case EvaluationWindowSpec::Kind::Fixed:
      return "fixed";
    case EvaluationWindowSpec::Kind::Run:
      return "run";
  }
  return "";
}

std::string EvaluationWindow::describe(double runEnd) const {
  char text[320];
  const double end = closed_ ? end_ : runEnd;
  if (spec_.kind == EvaluationWindowSpec::Kind::Run) {
    std::snprintf(text, sizeof text, "run: the whole run, 0-%.1f ms", 1e3 * end);
  } else if (spec_.kind == EvaluationWindowSpec::Kind::Fixed) {
    std::snprintf(text, sizeof text, "fixed: 0-%.1f ms%s", 1e3 * end,
                  closed_ ? "" : " (the run ended before the window's end)");
  } else if (failed_ < 0) {
    std::snprintf(text, sizeof text, "impact: 0-%.1f ms, the whole run (no structural failure)",
                  1e3 * end);
  } else {
    char tail[64];
    if (closed_)
      std::snprintf(tail, sizeof tail, ", + %.3g ms", 1e3 * spec_.margin);
    else
      std::snprintf(tail, sizeof tail, " (the run ended within the %.3g ms margin)",
                    1e3 * spec_.margin);
    std::snprintf(text, sizeof text, "impact: 0-%.1f ms: %s at %.1f ms%s", 1e3 * end,
                  spec_.failures[failed_].what.c_str(), 1e3 * failureTime_, tail);
  }
  return text;
}

}  // namespace legsim
