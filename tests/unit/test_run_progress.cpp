// Run progress (core/RunProgress.h) with a fake clock: silent for a short run, then paced updates
// with the time done and the time left, a final newline, nothing with --quiet; and
// Simulation::run reports after every step, so that a run of slow steps (FE) is seen.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/RunProgress.h"
#include "core/Simulation.h"
#include "input/Scenario.h"

using namespace legsim;

namespace {

struct FakeRun {
  double now = 0.0;  // s of wall time
  std::vector<std::string> written;
  RunProgress progress(double endTime, bool quiet, bool terminal) {
    return RunProgress(
        endTime, quiet, {}, terminal, [this] { return now; },
        [this](const std::string& s) { written.push_back(s); });
  }
  // `steps` steps of 1 ms of simulated time, each taking `wallPerStep` s, then the end of the run.
  void steps(RunProgress& p, int steps, double wallPerStep) {
    for (int step = 1; step <= steps; ++step) {
      now += wallPerStep;
      p.update(1e-3 * step);
    }
    p.finish();
  }
};

}  // namespace

TEST(RunProgress, SilentForAShortRun) {
  FakeRun run;
  RunProgress p = run.progress(0.1, false, true);
  run.steps(p, 100, 0.02);  // 2 s in all
  EXPECT_TRUE(run.written.empty());
}

TEST(RunProgress, SlowStepsReportTimeDoneAndTimeLeft) {
  FakeRun run;
  RunProgress p = run.progress(0.1, false, true);
  // 100 steps of 0.5 s each (an FE run's pace): 50 s, shown once a second after the first 3 s.
  run.steps(p, 100, 0.5);
  ASSERT_GE(run.written.size(), 20u);
  EXPECT_LE(run.written.size(), 50u);
  EXPECT_EQ(run.written.front(), "\r  t = 6.0 ms of 100.0 ms (6 %), 3 s elapsed, ETA 47 s   ");
  EXPECT_NE(run.written[run.written.size() - 2].find("ETA 0 s"), std::string::npos);
  EXPECT_EQ(run.written.back(), "\n");  // the line ends, so the next output starts on its own
}

TEST(RunProgress, OffATerminalEachUpdateIsALine) {
  FakeRun run;
  RunProgress p = run.progress(0.1, false, false);
  run.now = 10.0;
  p.update(0.05);
  p.finish();
  ASSERT_EQ(run.written.size(), 1u);
  EXPECT_EQ(run.written[0], "  t = 50.0 ms of 100.0 ms (50 %), 10 s elapsed, ETA 10 s\n");
}

TEST(RunProgress, QuietShowsNothing) {
  FakeRun run;
  RunProgress p = run.progress(0.1, true, true);
  run.steps(p, 100, 1.0);
  EXPECT_TRUE(run.written.empty());
}

TEST(RunProgress, DurationsReadAsMinutesAndHours) {
  EXPECT_EQ(formatDuration(42.4), "42 s");
  EXPECT_EQ(formatDuration(187.0), "3 min 07 s");
  EXPECT_EQ(formatDuration(7500.0), "2 h 05 min");
}

TEST(RunProgress, SimulationReportsAfterEveryStep) {
  auto model = loadScenarioFile(kDefaultScenario, {"simulation.end_time=\"2 ms\""});
  Simulation sim(*model);
  std::vector<double> times;
  sim.run([&](double t) { times.push_back(t); });
  ASSERT_EQ(static_cast<long>(times.size()), sim.steps());
  EXPECT_NEAR(times.front(), model->timeStep, 1e-12);
  EXPECT_NEAR(times.back(), sim.time(), 1e-12);
}
