// Pre-impact muscle states in the standing-pedestrian impact below the knee (Soni 2007, Soni 2006,
// literature.md §3): activation lowers the knee's loading. The sources report peak ligament forces
// lower by a factor of two or more with active muscles and lower knee bending and shear peaks;
// here the direction is checked (the factor is reported in docs/status.md, not tuned).
#include <gtest/gtest.h>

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
