// Cases of the shipped LHS sweep (scenarios/sweeps/pedestrian_below_knee_lhs.toml) that diverged
// before the knee's stops left their Cardan angle (ADR 0020): 167 of the 1000 diverged at both 0.1
// and 0.05 ms, 30-95 ms in, after the ligaments had failed and the knee had folded to about 90 deg
// of valgus. These eight (the first of them in case order) now complete at both steps, with an
// energy balance inside the run's own tolerance. bench/sweep_throughput.sh runs the whole sweep.
#include <gtest/gtest.h>

#include "support/SweepFiles.h"
#include "sweep/CaseRunner.h"
#include "sweep/SweepSpec.h"

using namespace legsim;

TEST(LhsSweepSample, FormerlyDivergingCasesCompleteAtTheShippedStepAndHalfOfIt) {
  const std::string file =
      std::string(LEGSIM_SOURCE_DIR) + "/scenarios/sweeps/pedestrian_below_knee_lhs.toml";
  for (const char* step : {"0.1 ms", "0.05 ms"}) {
    SweepSpec spec = loadSweep(file, {std::string("simulation.time_step=\"") + step + "\""});
    ASSERT_EQ(spec.cases.size(), 1000u);
    auto header = resultsHeader(spec);
    const auto status = std::find(header.begin(), header.end(), "status") - header.begin();
    const auto simulated =
        std::find(header.begin(), header.end(), "simulated_time [s]") - header.begin();
    for (int id : {18, 20, 29, 32, 37, 44, 57, 66}) {
      CaseRow row = runCase(spec, spec.cases[id]);
      EXPECT_EQ(row.fields[status], "completed")
          << "case " << id << " at " << step << ": " << row.message;
      EXPECT_NEAR(std::stod(row.fields[simulated]), 0.15, 1e-9) << "case " << id << " at " << step;
    }
  }
}
