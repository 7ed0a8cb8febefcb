// The knee's response to lateral loading, against what the sources report (literature.md §3):
// shear first, then varus/valgus bending (Soni 2007: "shear while the impactor force builds, then
// bending"); in shear the ACL fails (Kerrigan shear tests, in Soni 2007); in valgus bending the MCL
// fails (Kerrigan four-point bending). And the knee at rest holds without any ligament failing.
#include <gtest/gtest.h>

#include "core/Math.h"
#include "support/ScenarioRun.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

namespace {

// Runs until the end and returns when the shear displacement first exceeded 5 mm and the bending
// angle 5 deg.
std::pair<double, double> shearAndBendingOnsets(const std::string& scenario) {
  ScenarioRun run(scenario);
  double tShear = std::numeric_limits<double>::infinity(), tBend = tShear;
  int shear = run.channel("right.knee.shear_displacement");
  int bend = run.channel("right.knee.bending_angle");
  run.run(-1.0, [&](const Simulation& s) {
    const auto& v = s.recorder().currentValues();
    if (!std::isfinite(tShear) && std::abs(v[shear]) >= 5e-3) tShear = s.time();
    if (!std::isfinite(tBend) && std::abs(v[bend]) >= 5.0 * kDeg) tBend = s.time();
  });
  return {tShear, tBend};
}

TEST(KneeResponse, ShearComesBeforeBendingBelowTheKnee) {
  for (const char* scenario : {"kajzer_shear_20kmh", "pedestrian_below_knee_passive"}) {
    auto [tShear, tBend] = shearAndBendingOnsets(scenario);
    EXPECT_LT(tShear, 0.010) << scenario << ": shear within the force build-up (~10 ms)";
    EXPECT_LT(tShear, tBend) << scenario;
  }
}

TEST(KneeResponse, InShearTheAclFailsFirst) {
  ScenarioRun run("kajzer_shear_20kmh");
  run.run();
  EXPECT_EQ(run.firstToFail(), "right.ACL");
}

TEST(KneeResponse, InBendingTheTensionSideCollateralFailsFirst) {
  // Struck laterally at the ankle with the femur held, the knee opens laterally (varus).
  ScenarioRun varus("kajzer_bending_20kmh");
  varus.run();
  EXPECT_LT(varus.extreme("right.knee.bending_angle"), -5.0 * kDeg);
  EXPECT_EQ(varus.firstToFail(), "right.LCL");
  // Struck medially the knee bends in valgus, as in Kerrigan's bending tests: the MCL fails.
  ScenarioRun valgus("kajzer_bending_20kmh", {"impactors[0].direction=\"0 0 -1\""});
  valgus.run();
  EXPECT_GT(valgus.extreme("right.knee.bending_angle"), 5.0 * kDeg);
  EXPECT_EQ(valgus.firstToFail(), "right.MCL");
}

TEST(KneeResponse, StandingKneeHoldsWithoutImpact) {
  // The standing case with the impactor at rest. A passive leg cannot balance for long (no muscles:
  // the knee rocks on its condyles), so drift is checked over the 50 ms impact window; over the
  // whole 150 ms no ligament may fail.
  ScenarioRun run("pedestrian_below_knee_passive", {"impactors[0].speed=\"0 m/s\""});
  run.run(0.050);
  EXPECT_LT(std::abs(run.extreme("right.knee.bending_angle")), 2.0 * kDeg);
  EXPECT_LT(std::abs(run.extreme("right.knee.shear_displacement")), 2.5e-3);
  EXPECT_LT(run.peak("impactor.force").maxValue, 1e-9);
  run.run();
  EXPECT_TRUE(run.firstFailures().empty()) << "failed first: " << run.firstToFail();
}

}  // namespace
