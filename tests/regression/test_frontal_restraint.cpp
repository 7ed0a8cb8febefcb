// Regression on the restraint of the frontal crash A0 (rigid: the FE windows off), the figures of
// docs/vehicles.md "Measured: the matrix with seat, belts and lumbar bushing" (session 5): the
// pelvis's forward travel, the knee's rise, the left femur's pull, the seat and belt peaks and the
// energy balance. Physical bounds too: the buttocks stay within the 100 mm cushion (the foam
// bottoms on its pan; before session 5 they sank 102 mm, through it) and the shoulder belt never
// carries more than its 4.5 kN limiter. If a change moves a figure on purpose, re-measure
// vehicles.md and update the reference here in the same commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/ScenarioRun.h"

using legsim::testing::ScenarioRun;

TEST(FrontalRestraint, A0SeatBeltsAndLegsAsMeasured) {
  std::vector<std::string> rigid;
  for (int i = 0; i < 6; ++i)
    rigid.push_back("substructures[" + std::to_string(i) + "].enabled=false");
  ScenarioRun run("frontal_A0_fwrb_50kmh_passive", rigid);
  const int pelvisX = run.channel("pelvis.x"), kneeY = run.channel("right.tibia_prox.y");
  double pelvis0 = 0.0, knee0 = 0.0, pelvisForward = 0.0, kneeRise = 0.0;
  bool first = true;
  run.run(-1.0, [&](const legsim::Simulation& sim) {
    const auto& v = sim.recorder().currentValues();
    if (first) pelvis0 = v[pelvisX], knee0 = v[kneeY], first = false;
    pelvisForward = std::max(pelvisForward, v[pelvisX] - pelvis0);
    kneeRise = std::max(kneeRise, v[kneeY] - knee0);
  });
  EXPECT_NEAR(pelvisForward, 0.0870, 0.003);  // m
  EXPECT_NEAR(kneeRise, 0.0396, 0.004);       // m (164 mm with the bottomless foam of session 4)
  EXPECT_NEAR(run.peak("left.femur.upper.axial_force").maxValue, 3017.0, 150.0);  // N, tension
  EXPECT_NEAR(run.peak("seat.cushion.force").maxValue, 19.87e3, 1.0e3);           // N
  EXPECT_LT(run.peak("seat.cushion.deflection").maxValue, 0.100);                 // m: the cushion
  EXPECT_LE(run.peak("shoulder_belt.B3.force").maxValue, 4500.0 + 1e-6);          // the limiter
  EXPECT_GT(run.peak("shoulder_belt.B3.force").maxValue, 4400.0);                 // reaches it
  EXPECT_LT(std::abs(run.sim().energy().error()), 0.01 * run.sim().energyScale());
}
