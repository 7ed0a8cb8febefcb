// Pre-impact muscle states in the standing-pedestrian impact below the knee (Soni 2007, Soni 2006,
// literature.md §3): activation lowers the knee's loading. The sources report peak ligament forces
// lower by a factor of two or more with active muscles and lower knee bending and shear peaks;
// here the direction is checked (the factor is reported in docs/status.md, not tuned).
#include <gtest/gtest.h>

#include "core/Math.h"
#include "support/ScenarioRun.h"

using legsim::testing::ScenarioRun;

namespace {
struct KneeLoads {
  double shear, acl;
};
KneeLoads peaks(const std::string& scenario) {
  ScenarioRun run(scenario);
  run.run(0.020);  // the impact phase: shear and the first ligament peaks
  return {std::abs(run.extreme("right.knee.shear_displacement")),
          run.peak("right.ACL.force").maxValue};
}
}  // namespace

TEST(MuscleStates, ActivationLowersKneeShearAndAclForceBelowTheKnee) {
  KneeLoads cadaver = peaks("pedestrian_below_knee_s3");
  KneeLoads unaware = peaks("pedestrian_below_knee_s1");
  KneeLoads bracing = peaks("pedestrian_below_knee_s2");
  std::printf("  shear S3 %.1f, S1 %.1f, S2 %.1f mm; ACL S3 %.0f, S1 %.0f, S2 %.0f N\n",
              cadaver.shear * 1e3, unaware.shear * 1e3, bracing.shear * 1e3, cadaver.acl,
              unaware.acl, bracing.acl);
  EXPECT_GT(cadaver.shear, unaware.shear);
  EXPECT_GT(unaware.shear, bracing.shear);
  EXPECT_GT(cadaver.acl, unaware.acl);
  EXPECT_GT(cadaver.acl, bracing.acl);
}

TEST(MuscleStates, UnawareStandingHoldsHalfASecond) {
  // Issue 3: S1 quiet standing holds upright for at least 0.5 s under gravity with the 250 N load,
  // the knee angle drifting less than 2 deg (measured: within 1.2 deg; the ankle leans slowly
  // forward, 7 deg at 0.5 s, which the knee requirement leaves open).
  ScenarioRun run("pedestrian_below_knee_s1",
                  {"impactors[0].speed=\"0 m/s\"", "simulation.end_time=\"500 ms\""});
  double worst = 0.0;
  int flexion = run.channel("right.knee.flexion");
  run.run(-1.0, [&](const legsim::Simulation& s) {
    worst = std::max(worst, std::abs(s.recorder().currentValues()[flexion]));
  });
  EXPECT_LT(worst, 2.0 * legsim::kDeg) << worst / legsim::kDeg << " deg";
  EXPECT_TRUE(run.firstFailures().empty()) << run.firstToFail();
  EXPECT_NEAR(run.sim().time(), 0.5, 1e-9);
}
