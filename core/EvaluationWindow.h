#pragma once
// The span of a run over which the injury criteria and the channel peaks are read (ADR 0021).
// Whole-run peaks taken after a knee has failed describe a destroyed knee (a Tibia Index of 7.6 at
// 97 ms, 4 kN*m of tibia bending); a test reads its criteria over the impact, up to the injury.
// - Impact (the default): from t = 0 until `margin` after the first structural failure (a knee
//   ligament whose every fibre has failed, the first eroded element of an FE bone), else the run.
// - Fixed: from t = 0 to `end`.
// - Run: the whole run.
// Whole-run peaks stay available beside the window's (ChannelRecorder::runPeak).
#include <string>
#include <vector>

namespace legsim {

struct EvaluationWindowSpec {
  enum class Kind { Impact, Fixed, Run };
  Kind kind = Kind::Impact;
  double end = 0.0;  // Fixed: s
  // Impact: s after the first failure. 10 ms [U]: the length of one phase of the pedestrian knee's
  // response (Soni 2007: shear while the impactor force builds, the first ~10 ms, then bending), so
  // that the load the failure sheds onto the bones is read, and what follows the collapse is not.
  double margin = 10e-3;
  // A structural failure: channel reaching `count` (e.g. "right.MCL.failed_fibres" at 16).
  struct Failure {
    std::string channel;
    double count = 1.0;
    std::string what;  // e.g. "right.MCL ruptured (all 16 fibres failed)"
  };
  std::vector<Failure> failures;
};

class ChannelRecorder;

// Follows the run step by step and says when the window closes, and why.
class EvaluationWindow {
 public:
  EvaluationWindow(const EvaluationWindowSpec& spec, const ChannelRecorder& recorder);
  // After each step, with the step's channel values: true at the step whose sample is the last
  // one inside the window.
  bool update(double t, double h, const std::vector<double>& values);
  bool closed() const { return closed_; }
  double end() const { return end_; }  // the close time (valid once closed)
  // For summary.json and the report, e.g. "impact: 0-21.8 ms, 10 ms after right.MCL ruptured
  // (all 16 fibres failed) at 11.8 ms"; `runEnd` is the time reached, for an open window.
  std::string describe(double runEnd) const;
  const char* kindName() const;

 private:
  EvaluationWindowSpec spec_;
  std::vector<int> channels_;  // per failure
  int failed_ = -1;            // the failure that came first
  double failureTime_ = 0.0, end_ = 0.0;
  bool closed_ = false;
};

}  // namespace legsim
