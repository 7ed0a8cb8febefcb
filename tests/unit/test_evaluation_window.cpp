// The evaluation window (core/EvaluationWindow.h, ADR 0021): when it closes, what the recorder
// keeps inside it and over the whole run, the criteria over each span, and the [criteria] input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/EvaluationWindow.h"
#include "core/Simulation.h"
#include "injury/Criteria.h"
#include "injury/Summary.h"
#include "input/Embedded.h"
#include "input/Scenario.h"

using namespace legsim;

namespace {

// A recorder with a failure count and a signal that peaks at 100 before the failure and at 300
// long after it; the failure count reaches 4 at t = 5 ms. Sampled every 0.1 ms to 50 ms.
struct Feed {
  ChannelRecorder rec;
  EvaluationWindowSpec spec;
  Feed() {
    rec.add({{"right.MCL.failed_fibres", "1"}, {"signal", "N"}});
    spec.failures = {{"right.MCL.failed_fibres", 4.0, "right.MCL ruptured (all 4 fibres failed)"}};
  }
  void run(EvaluationWindow& w) {
    for (int i = 1; i <= 500; ++i) {
      const double t = i * 1e-4;
      rec.values()[0] = t >= 5e-3 - 1e-9 ? 4.0 : std::floor(t / 2e-3);
      rec.values()[1] = t < 4e-3 + 1e-9 ? 100.0 * t / 4e-3 : t > 30e-3 ? 300.0 : 50.0;
      rec.updatePeaks(t);
      if (w.update(t, 1e-4, rec.currentValues())) rec.closeWindow(t);
    }
  }
};

std::string errorOf(const std::vector<std::string>& sets) {
  try {
    loadScenario(embeddedFile("scenarios/pedestrian_below_knee_passive.toml"), "test.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EvaluationWindow, ImpactClosesAMarginAfterTheFirstFailure) {
  Feed f;
  EvaluationWindow w(f.spec, f.rec);
  f.run(w);
  ASSERT_TRUE(w.closed());
  EXPECT_NEAR(w.end(), 15e-3, 1e-9);  // 5 ms + the 10 ms margin
  EXPECT_NEAR(f.rec.windowEnd(), 15e-3, 1e-9);
  const ChannelPeak& inside = f.rec.peak(1);
  const ChannelPeak& whole = f.rec.runPeak(1);
  EXPECT_DOUBLE_EQ(inside.maxValue, 100.0);
  EXPECT_NEAR(inside.maxTime, 4e-3, 1e-9);
  EXPECT_DOUBLE_EQ(whole.maxValue, 300.0);
  EXPECT_GT(whole.maxTime, 30e-3);
  EXPECT_EQ(w.describe(0.05),
            "impact: 0-15.0 ms: right.MCL ruptured (all 4 fibres failed) at 5.0 ms, + 10 ms");
}

TEST(EvaluationWindow, FixedRunAndNoFailure) {
  {
    Feed f;
    f.spec.kind = EvaluationWindowSpec::Kind::Fixed;
    f.spec.end = 20e-3;
    EvaluationWindow w(f.spec, f.rec);
    f.run(w);
    EXPECT_NEAR(w.end(), 20e-3, 1e-9);
    EXPECT_DOUBLE_EQ(f.rec.peak(1).maxValue, 100.0);
  }
  {
    Feed f;
    f.spec.kind = EvaluationWindowSpec::Kind::Run;
    EvaluationWindow w(f.spec, f.rec);
    f.run(w);
    EXPECT_FALSE(w.closed());
    EXPECT_DOUBLE_EQ(f.rec.peak(1).maxValue, 300.0);
    EXPECT_EQ(w.describe(0.05), "run: the whole run, 0-50.0 ms");
  }
  {
    Feed f;
    f.spec.failures[0].count = 5.0;  // never reached
    EvaluationWindow w(f.spec, f.rec);
    f.run(w);
    EXPECT_FALSE(w.closed());
    EXPECT_DOUBLE_EQ(f.rec.peak(1).maxValue, 300.0);
    EXPECT_EQ(w.describe(0.05), "impact: 0-50.0 ms, the whole run (no structural failure)");
  }
}

// The Tibia Index over the window is read from the first samples of the filtered signal; the
// whole run's from all of them.
TEST(EvaluationWindow, CriteriaOverTheWindowAndTheWholeRun) {
  ChannelRecorder rec;
  rec.add({{"right.MCL.failed_fibres", "1"},
           {"right.tibia.upper.bending_moment", "N*m"},
           {"right.tibia.upper.axial_force", "N"}});
  rec.keepHistory(criteriaChannels({"right."}));
  EvaluationWindowSpec spec;
  spec.kind = EvaluationWindowSpec::Kind::Fixed;
  spec.end = 30e-3;
  EvaluationWindow w(spec, rec);
  for (int i = 0; i <= 600; ++i) {  // half-sines of 120 N*m at 10-20 ms and 240 N*m at 40-50 ms
    const double t = i * 1e-4;
    auto pulse = [t](double t0) {
      return t >= t0 && t <= t0 + 0.01 ? std::sin(kPi * (t - t0) / 0.01) : 0.0;
    };
    rec.values()[1] = 120.0 * pulse(0.01) + 240.0 * pulse(0.04);
    rec.values()[2] = 0.0;
    rec.updatePeaks(t);
    if (w.update(t, 1e-4, rec.currentValues())) rec.closeWindow(t);
  }
  RunCriteria c = evaluateRunCriteria(rec, {"right."});
  ASSERT_FALSE(c.window.empty());
  ASSERT_EQ(c.window[0].name, "right.tibia.upper.tibia_index_revised");
  EXPECT_NEAR(c.window[0].value, 0.5, 0.01);
  EXPECT_NEAR(c.window[0].time, 0.015, 2e-4);
  EXPECT_NEAR(c.wholeRun[0].value, 1.0, 0.01);
  EXPECT_NEAR(c.wholeRun[0].time, 0.045, 2e-4);
}

// The default scenario: a knee ligament ruptures first (the ACL at 11.0 ms since ADR 0023, the MCL
// at 12.6 ms before); the window closes 10 ms later, and every criterion and headline inside it is
// at most its whole-run value.
TEST(EvaluationWindow, DefaultScenarioClosesAfterTheFirstRupture) {
  auto m = loadScenarioFile("pedestrian_below_knee_passive");
  // The right ACL, PCL, MCL, LCL, and its four glued bone sections (ADR 0022).
  EXPECT_EQ(m->window.failures.size(), 8u);
  Simulation sim(*m);
  sim.recorder().keepHistory(criteriaChannels({"right."}));
  sim.run();
  ASSERT_TRUE(sim.window().closed());
  EXPECT_NE(sim.window().describe(sim.time()).find("right.ACL ruptured"), std::string::npos)
      << sim.window().describe(sim.time());
  EXPECT_LT(sim.window().end(), 0.05);
  RunCriteria c = evaluateRunCriteria(sim.recorder(), {"right."});
  ASSERT_EQ(c.window.size(), c.wholeRun.size());
  for (size_t i = 0; i < c.window.size(); ++i) {
    EXPECT_EQ(c.window[i].name, c.wholeRun[i].name);
    EXPECT_LE(c.window[i].time, sim.window().end() + 1e-9) << c.window[i].name;
    if (c.window[i].name.find("risk") == std::string::npos &&
        c.window[i].name.find("at_peak_axial") == std::string::npos) {
      EXPECT_LE(c.window[i].value, c.wholeRun[i].value + 1e-9) << c.window[i].name;
    }
  }
}

TEST(EvaluationWindow, CriteriaTableErrorsNameTheKey) {
  EXPECT_NE(errorOf({"criteria.window=\"sometimes\""}).find("criteria.window"), std::string::npos);
  EXPECT_NE(errorOf({"criteria.window=\"sometimes\""}).find("impact"), std::string::npos);
  EXPECT_NE(errorOf({"criteria.window=\"fixed\""}).find("criteria.end"), std::string::npos);
  EXPECT_NE(errorOf({"criteria.window=\"fixed\"", "criteria.end=\"1 s\""})
                .find("criteria.end: must be a time within the run"),
            std::string::npos);
  EXPECT_NE(errorOf({"criteria.window=\"run\"", "criteria.margin=\"5 ms\""})
                .find("criteria.margin: is read only with window = \"impact\""),
            std::string::npos);
  EXPECT_NE(errorOf({"criteria.margin=\"-5 ms\""}).find("criteria.margin"), std::string::npos);
  EXPECT_EQ(errorOf({"criteria.window=\"fixed\"", "criteria.end=\"60 ms\""}), "");
  EXPECT_EQ(errorOf({"criteria.margin=\"5 ms\""}), "");
}

// A peak in the window's last step is the window's edge (session 9): in the at-ankle case the
// window closes 10 ms after the lower tibia breaks (15.9 ms) with the PCL still loading;
// summary.json flags it, not the impactor's peak at 8 ms.
TEST(EvaluationWindow, APeakInTheWindowsLastStepIsFlagged) {
  auto m = loadScenarioFile("pedestrian_at_ankle_passive");
  Simulation sim(*m);
  sim.recorder().keepHistory(criteriaChannels({"right."}));
  sim.run();
  ASSERT_TRUE(sim.window().closed());
  const auto j = summaryJson(sim, RunStatus{}, evaluateRunCriteria(sim.recorder(), {"right."}));
  const auto& pcl = j["peaks"]["right.PCL.force"];
  EXPECT_NEAR(pcl["max_time_s"].get<double>(), sim.window().end(), 1.5 * m->timeStep);
  EXPECT_TRUE(pcl["max_at_window_end"].get<bool>());
  EXPECT_FALSE(j["peaks"]["impactor.force"]["max_at_window_end"].get<bool>());
  bool flaggedCriterion = false;
  for (const auto& c : j["criteria"]) {
    EXPECT_EQ(c["at_window_end"].get<bool>(),
              c["time_s"].get<double>() >= sim.window().end() - 1.5 * m->timeStep)
        << c["name"];
    flaggedCriterion = flaggedCriterion || c["at_window_end"].get<bool>();
  }
  EXPECT_TRUE(flaggedCriterion);  // the femur's bending, still rising at 15.9 ms
}
