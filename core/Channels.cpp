#include "core/Channels.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace legsim {

int ChannelRecorder::add(const std::vector<ChannelSpec>& specs) {
  int first = size();
  for (const auto& s : specs) {
    specs_.push_back(s);
    values_.push_back(0.0);
    peaks_.push_back({});
  }
  return first;
}

int ChannelRecorder::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (specs_[i].name == name) return i;
  return -1;
}

void ChannelRecorder::open(const std::string& path) {
  file_ = std::fopen(path.c_str(), "w");
  path_ = path;
  if (!file_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  std::fprintf(file_, "time [s]");
  for (const auto& s : specs_) std::fprintf(file_, ",%s [%s]", s.name.c_str(), s.unit.c_str());
  std::fprintf(file_, "\n");
  if (std::fflush(file_) != 0 || std::ferror(file_))
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

namespace {

void updatePeak(ChannelPeak& p, double v, double t) {
  if (!p.seen || v > p.maxValue) p.maxValue = v, p.maxTime = t;
  if (!p.seen || v < p.minValue) p.minValue = v, p.minTime = t;
  p.seen = true;
}

}  // namespace

void ChannelRecorder::updatePeaks(double t) {
  std::vector<ChannelPeak>& open = windowClosed_ ? runPeaks_ : peaks_;
  for (size_t i = 0; i < values_.size(); ++i) updatePeak(open[i], values_[i], t);
  if (kept_.empty()) return;
  historyTimes_.push_back(t);
  for (int c : kept_) histories_[c].push_back(values_[c]);
}

void ChannelRecorder::closeWindow(double t) {
  runPeaks_ = peaks_;
  windowClosed_ = true;
  windowEnd_ = t;
  windowSamples_ = historyTimes_.size();
}

void ChannelRecorder::keepHistory(const std::vector<std::string>& names) {
  histories_.resize(specs_.size());
  for (const auto& n : names)
    if (int c = find(n); c >= 0 && std::find(kept_.begin(), kept_.end(), c) == kept_.end())
      kept_.push_back(c);
}

const std::vector<double>& ChannelRecorder::history(int channel) const {
  static const std::vector<double> none;
  return channel >= 0 && channel < static_cast<int>(histories_.size()) ? histories_[channel] : none;
}

void ChannelRecorder::writeRow(double t) {
  if (!file_) return;
  std::fprintf(file_, "%.9g", t);
  for (double v : values_) std::fprintf(file_, ",%.9g", v);
  std::fprintf(file_, "\n");
  // Flush regularly: a run that diverges or is killed keeps what it wrote.
  if (++rowsSinceFlush_ >= 50) {
    rowsSinceFlush_ = 0;
    if (std::fflush(file_) != 0 || std::ferror(file_))
      throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
}

void ChannelRecorder::close() {
  if (!file_) return;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_);
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed)
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(failed ? err : errno));
}

ChannelRecorder::~ChannelRecorder() {
  if (file_) std::fclose(file_);  // no throw from a destructor: close() reports the failure
}

}  // namespace legsim
