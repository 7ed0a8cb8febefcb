// Long bones that break in rigid mode (ADR 0022, issue 16 item 5): a glued section breaks when its
// load reaches the three-point-bending tolerance (Kerrigan 2003, Li 2021's appendix: tibia 254 N*m
// with the revised TI's 12 kN in compression), and carries no bending afterwards.
#include <gtest/gtest.h>

#include <cmath>

#include "rigid/Fixtures.h"
#include "support/ScenarioRun.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

TEST(RigidFracture, IndexIsTheLinearInteractionOfBendingAndCompression) {
  const FixtureSpec::FractureTolerance tibia{254.0, 12000.0, ""};
  EXPECT_DOUBLE_EQ(fractureIndex(tibia, 254.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(fractureIndex(tibia, -127.0, -6000.0), 1.0);  // half of each
  EXPECT_DOUBLE_EQ(fractureIndex(tibia, 127.0, 6000.0), 0.5);    // tension does not count
  const FixtureSpec::FractureTolerance femur{382.0, 0.0, ""};
  EXPECT_DOUBLE_EQ(fractureIndex(femur, 191.0, -50000.0), 0.5);  // bending alone
  EXPECT_EQ(fractureIndex({}, 1e6, -1e6), 0.0);                  // unbreakable
}

namespace {

// The default scenario at 50 km/h aimed at the upper tibia cut (20 % of the shank, 86 mm below
// the knee centre): the cut's bending passes the tolerance in the first milliseconds.
struct CutTrace {
  double indexBefore = 0.0, indexAt = 0.0;  // fracture index the step before and at the break
  double breakTime = -1.0, bendingAfter = 0.0;
  double largestIndex = 0.0;
  std::vector<ElementEvent> fractures;
};

CutTrace traceUpperCut(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"impactors[0].speed=\"50 km/h\"",
                                   "impactors[0].aim_point=\"0 -86 0 mm\"",
                                   "simulation.end_time=\"20 ms\""};
  sets.insert(sets.end(), extra.begin(), extra.end());
  ScenarioRun run("pedestrian_below_knee_passive", sets);
  const FixtureSpec::FractureTolerance tibia{254.0, 12000.0, ""};
  CutTrace t;
  double previous = 0.0;
  run.run(-1.0, [&](const Simulation& sim) {
    const double m = run.value("right.tibia.upper.bending_moment");
    const double index = fractureIndex(tibia, m, run.value("right.tibia.upper.axial_force"));
    const int flag = run.sim().recorder().find("right.tibia.upper.fractured");
    const bool broken = flag >= 0 && run.sim().recorder().currentValues()[flag] > 0.5;
    if (broken && t.breakTime < 0.0)
      t.breakTime = sim.time(), t.indexAt = index, t.indexBefore = previous;
    if (broken && sim.time() > t.breakTime + 1e-3)
      t.bendingAfter = std::max(t.bendingAfter, std::abs(m));
    previous = index;
    t.largestIndex = std::max(t.largestIndex, index);
  });
  for (const auto& e : run.sim().events())
    if (e.kind == ElementEvent::Kind::Fracture) t.fractures.push_back(e);
  return t;
}

}  // namespace

TEST(RigidFracture, TheUpperTibiaBreaksAtItsToleranceAndCarriesNoBendingAfter) {
  const CutTrace t = traceUpperCut({});
  ASSERT_GT(t.breakTime, 0.0) << "the upper tibia section did not break";
  EXPECT_LT(t.breakTime, 5e-3);
  EXPECT_LT(t.indexBefore, 1.0);  // intact while below the tolerance
  EXPECT_GE(t.indexAt, 1.0);      // broken at the first step past it
  // A ball joint carries no bending; what is left is its force times the drift of its anchor from
  // the section point (the constraint error, about a millimetre at kilonewtons): 2 % of 254 N*m.
  EXPECT_LT(t.bendingAfter, 5.0) << "N*m";
  ASSERT_FALSE(t.fractures.empty());
  EXPECT_EQ(t.fractures.front().element, "right.tibia.upper");
  EXPECT_NEAR(t.fractures.front().time, t.breakTime, 1e-12);
  EXPECT_NE(t.fractures.front().what.find("Kerrigan 2003"), std::string::npos);
}

TEST(RigidFracture, WithoutBoneFractureTheSectionCarriesMoreThanItsTolerance) {
  const CutTrace t = traceUpperCut({"model.bone_fracture=false"});
  EXPECT_LT(t.breakTime, 0.0);
  EXPECT_TRUE(t.fractures.empty());
  EXPECT_GT(t.largestIndex, 1.2);  // the load a rigid, unbreakable tibia carried
}
