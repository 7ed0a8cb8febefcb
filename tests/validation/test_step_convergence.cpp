// Convergence in the time step: halving the 0.1 ms step must not change the answers a user reads.
#include <gtest/gtest.h>

#include "core/Math.h"
#include "support/ScenarioRun.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

namespace {

ScenarioRun runWithStep(const std::string& scenario, const char* step) {
  ScenarioRun run(scenario, {std::string("simulation.time_step=\"") + step + "\""});
  run.run();
  return run;
}

TEST(StepConvergence, KajzerBending20kmhPeakBendingAngle) {
  auto coarse = runWithStep("kajzer_bending_20kmh", "0.1 ms");
  auto fine = runWithStep("kajzer_bending_20kmh", "0.05 ms");
  double a = coarse.extreme("right.knee.bending_angle"),
         b = fine.extreme("right.knee.bending_angle");
  // Measured: -35.0 vs -35.4 deg (0.025 ms: -35.2 deg).
  EXPECT_NEAR(a, b, 1.0 * kDeg) << a / kDeg << " vs " << b / kDeg << " deg";
  EXPECT_NEAR(coarse.peak("impactor.force").maxValue, fine.peak("impactor.force").maxValue,
              0.02 * fine.peak("impactor.force").maxValue);
  EXPECT_EQ(coarse.firstToFail(), fine.firstToFail());
}

TEST(StepConvergence, KajzerShear20kmhImpactPhase) {
  // The impact phase converges (impactor force within 2 %, the ACL fails within 0.2 ms); after the
  // cruciates and collaterals have failed the dislocating knee is chaotic and is not compared.
  auto coarse = runWithStep("kajzer_shear_20kmh", "0.1 ms");
  auto fine = runWithStep("kajzer_shear_20kmh", "0.05 ms");
  EXPECT_NEAR(coarse.peak("impactor.force").maxValue, fine.peak("impactor.force").maxValue,
              0.02 * fine.peak("impactor.force").maxValue);
  auto fc = coarse.firstFailures(), ff = fine.firstFailures();
  ASSERT_TRUE(fc.count("right.ACL") && ff.count("right.ACL"));
  EXPECT_NEAR(fc["right.ACL"], ff["right.ACL"], 0.2e-3);
  EXPECT_EQ(coarse.firstToFail(), fine.firstToFail());
}

}  // namespace
