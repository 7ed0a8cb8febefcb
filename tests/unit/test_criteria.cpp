// Injury criteria on synthetic channels with known answers, and in a shipped scenario's summary.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Math.h"
#include "core/Simulation.h"
#include "injury/Criteria.h"
#include "input/Scenario.h"

using namespace legsim;

TEST(Criteria, TibiaIndexIsTheSumOfTheNormalisedMomentAndForce) {
  std::vector<double> moment{0.0, 120.0, -240.0}, axial{0.0, -6000.0, -12000.0};
  auto ti = tibiaIndex(moment, axial, kTibiaIndexRevised);
  EXPECT_DOUBLE_EQ(ti[0], 0.0);
  EXPECT_DOUBLE_EQ(ti[1], 0.5 + 0.5);  // 120/240 + 6/12
  EXPECT_DOUBLE_EQ(ti[2], 2.0);
  auto mertz = tibiaIndex(moment, axial, kTibiaIndexMertz);
  EXPECT_NEAR(mertz[2], 240.0 / 225.0 + 12000.0 / 35900.0, 1e-12);
}

TEST(Criteria, KuppaRiskAtTabulatedPoints) {
  // P = 1 / (1 + exp(a - b F)); 50 % where F = a / b.
  EXPECT_NEAR(kthRiskAis2(5.7949 / 0.5196), 0.5, 1e-12);
  EXPECT_NEAR(kthRiskAis3(4.9795 / 0.326), 0.5, 1e-12);
  EXPECT_NEAR(kthRiskAis2(0.0), 1.0 / (1.0 + std::exp(5.7949)), 1e-15);
  EXPECT_NEAR(kthRiskAis2(10.0), 1.0 / (1.0 + std::exp(5.7949 - 5.196)), 1e-12);  // FMVSS limit
  EXPECT_LT(kthRiskAis2(2.0), kthRiskAis2(6.0));
}

TEST(Criteria, PeakOfAFilteredSyntheticLoad) {
  // A 10 ms half-sine of 240 N*m and -12 kN at 10 kHz: CFC 600 barely touches it, TI peaks near 2
  // in the middle.
  ChannelRecorder rec;
  rec.add({{"right.tibia.upper.bending_moment", "N*m"}, {"right.tibia.upper.axial_force", "N"}});
  rec.keepHistory(criteriaChannels({"right."}));
  for (int i = 0; i <= 300; ++i) {
    double t = i * 1e-4, s = (t >= 0.01 && t <= 0.02) ? std::sin(kPi * (t - 0.01) / 0.01) : 0.0;
    rec.values()[0] = 240.0 * s;
    rec.values()[1] = -12000.0 * s;
    rec.updatePeaks(t);
  }
  auto criteria = evaluateCriteria(rec, {"right."});
  ASSERT_EQ(criteria.size(), 3u);  // TI revised and Mertz, and the bending moment, upper tibia
  EXPECT_EQ(criteria[0].name, "right.tibia.upper.tibia_index_revised");
  EXPECT_NEAR(criteria[0].value, 2.0, 0.01);
  EXPECT_NEAR(criteria[0].time, 0.015, 2e-4);
  EXPECT_EQ(criteria[2].name, "right.tibia.upper.bending_moment_peak");
  EXPECT_NEAR(criteria[2].value, 240.0, 1.0);
  EXPECT_DOUBLE_EQ(criteria[2].threshold, 340.0);  // Flex-PLI
}

TEST(Criteria, ShippedScenarioSummaryHasThem) {
  auto m = loadScenarioFile("kajzer_shear_20kmh", {"simulation.end_time=\"20 ms\""});
  Simulation sim(*m);
  sim.recorder().keepHistory(criteriaChannels({"right.", "left."}));
  sim.run();
  auto criteria = evaluateCriteria(sim.recorder(), {"right.", "left."});
  std::vector<std::string> names;
  for (const auto& c : criteria) names.push_back(c.name);
  for (const char* n :
       {"right.tibia.upper.tibia_index_revised", "right.tibia.lower.tibia_index_mertz",
        "right.femur.upper.axial_compression", "right.femur.kth_risk_ais2"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& c : criteria) EXPECT_FALSE(c.source.empty()) << c.name;
}

TEST(Criteria, LigamentElongationIsMeasuredFromTheStart) {
  // A quiet standing knee: the elongation channels stay near zero, unlike the strain (the Lenhart
  // bundles start pre-strained).
  auto m = loadScenarioFile("pedestrian_below_knee_passive",
                            {"impactors[0].speed=\"0 m/s\"", "simulation.end_time=\"10 ms\""});
  Simulation sim(*m);
  sim.run();
  int e = sim.recorder().find("right.MCL.max_elongation");
  ASSERT_GE(e, 0);
  EXPECT_LT(std::abs(sim.recorder().peak(e).maxValue), 1e-3);
  EXPECT_GT(sim.recorder().peak(sim.recorder().find("right.MCL.max_strain")).maxValue, 0.03);
}
