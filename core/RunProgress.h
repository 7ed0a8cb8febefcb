#pragma once
// Progress of one run on stderr (`legsim run`; sweeps have sweep/Progress.h): simulated time done
// of the end time, the share, the wall time so far and the time left. A run that ends within
// `silentFor` prints nothing; after that, at most one update every `interval`, rewritten in place
// with '\r' on a terminal (a new line each time otherwise), and a final newline once anything was
// shown. The clock and the output are parameters so the pacing can be tested without waiting.
#include <functional>
#include <string>

namespace legsim {

// "42 s", "3 min 07 s", "2 h 05 min".
std::string formatDuration(double seconds);

class RunProgress {
 public:
  using Clock = std::function<double()>;                 // wall time, s, from any origin
  using Sink = std::function<void(const std::string&)>;  // writes the text as given
  struct Pacing {
    double silentFor = 3.0;  // s of wall time before the first update
    double interval = 1.0;   // s of wall time between updates
  };

  // To stderr with the steady clock; on a terminal every second, otherwise every 10 s.
  RunProgress(double endTime, bool quiet);
  RunProgress(double endTime, bool quiet, Pacing pacing, bool terminal, Clock clock, Sink sink);

  // After each step, with the simulated time reached, s. Costs one clock read when nothing is due,
  // so it can be called after every step: one step of an FE run can take 0.1 s.
  void update(double simulatedTime);
  void finish();  // the newline that ends the line, once something was shown; no update after
  int shown() const { return shown_; }

 private:
  std::string line(double simulatedTime, double elapsed) const;
  double endTime_;
  bool quiet_, terminal_;
  Pacing pacing_;
  Clock clock_;
  Sink sink_;
  double start_, last_;
  int shown_ = 0;  // updates written
  bool finished_ = false;
};

}  // namespace legsim
