#pragma once
// Output channels: named time histories with their SI unit. Every step refreshes all channel
// values; the recorder writes a row to channels.csv at the output interval and keeps peaks at every
// step: over the evaluation window (core/EvaluationWindow.h) and over the whole run.
#include <cstdio>
#include <string>
#include <vector>

namespace legsim {

struct ChannelSpec {
  std::string name;  // e.g. "impactor.force"
  std::string unit;  // SI symbol, e.g. "N", "m", "rad", "1"
};

struct ChannelPeak {
  double maxValue = 0.0, maxTime = 0.0;  // largest value and when
  double minValue = 0.0, minTime = 0.0;  // smallest value and when
  bool seen = false;
};

class ChannelRecorder {
 public:
  // Registers the channels; returns the index of the first one.
  int add(const std::vector<ChannelSpec>& specs);
  int size() const { return static_cast<int>(specs_.size()); }
  const ChannelSpec& spec(int i) const { return specs_[i]; }
  int find(const std::string& name) const;  // -1 when absent

  double* values() { return values_.data(); }
  const std::vector<double>& currentValues() const { return values_; }
  // Peak within the evaluation window (the whole run until closeWindow), and over the whole run.
  const ChannelPeak& peak(int i) const { return peaks_[i]; }
  const ChannelPeak& runPeak(int i) const { return windowClosed_ ? runPeaks_[i] : peaks_[i]; }
  // After the sample at time t: later samples count for runPeak only, and the kept histories'
  // samples up to now are the window's (windowSamples).
  void closeWindow(double t);
  bool windowClosed() const { return windowClosed_; }
  double windowEnd() const { return windowEnd_; }  // valid once closed
  size_t windowSamples() const { return windowClosed_ ? windowSamples_ : historyTimes_.size(); }

  // Opens channels.csv and writes the header "time [s],name [unit],...". Throws std::runtime_error.
  void open(const std::string& path);
  void updatePeaks(double t);  // also appends the kept histories
  // Keeps the per-step history of the named channels (those present), for criteria that need a
  // whole signal (filtering, Tibia Index); history(i) is empty for channels not kept.
  void keepHistory(const std::vector<std::string>& names);
  const std::vector<double>& historyTimes() const { return historyTimes_; }
  const std::vector<double>& history(int channel) const;
  // Flushed so that a crash keeps what was written. writeRow and close throw std::runtime_error
  // naming the file when a write fails (a full disk), at the write.
  void writeRow(double t);
  void close();
  ~ChannelRecorder();

 private:
  std::vector<ChannelSpec> specs_;
  std::vector<double> values_;
  // While the window is open both peaks are the same, so only peaks_ is kept; closeWindow copies
  // it to runPeaks_, which alone is updated afterwards.
  std::vector<ChannelPeak> peaks_, runPeaks_;
  bool windowClosed_ = false;
  double windowEnd_ = 0.0;
  size_t windowSamples_ = 0;
  std::vector<int> kept_;                       // channel indices with a history
  std::vector<std::vector<double>> histories_;  // per channel (empty when not kept)
  std::vector<double> historyTimes_;
  std::FILE* file_ = nullptr;
  std::string path_;  // of the open file, for error messages
  int rowsSinceFlush_ = 0;
};

}  // namespace legsim
