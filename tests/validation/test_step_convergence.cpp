// Convergence in the time step of the outputs a user reads (issue 22): each case runs at its
// shipped step h and at h/2, h/4, h/8, its outputs read over its evaluation window (the default:
// up to 10 ms after the first ligament rupture, ADR 0021). For every output the test checks
//  - that it converges: the change from h/4 to h/8 is at most half the change from h to h/2 (the
//    elements are first order or better, docs/convergence.md), give or take a floor of the
//    output's resolution (a ligament peak found at one step or the next, an onset time at step
//    resolution);
//  - that the shipped step is within 5 % (or the floor) of the converged value, the Richardson
//    extrapolation of the last three steps where they converge monotonically with an observed
//    order of at least 0.5, else the h/8 value.
// The same table, for every shipped case, comes from tools/convergence_table.py
// (docs/convergence.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/Math.h"
#include "injury/CfcFilter.h"
#include "injury/Criteria.h"
#include "injury/StepRefinement.h"
#include "injury/Summary.h"
#include "support/ScenarioRun.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

namespace {

struct Output {
  double value = 0.0;
  double floor = 0.0;  // resolution, in the output's SI unit
};
using Outputs = std::map<std::string, Output>;

// A peak found at one step or the next, an onset at step resolution: what a difference below
// which the step cannot resolve looks like, per unit.
double resolution(const std::string& unit) {
  if (unit == "N") return 10.0;
  if (unit == "N*m") return 2.0;
  if (unit == "rad") return 0.1 * kDeg;
  if (unit == "m") return 0.1e-3;
  if (unit == "s") return 0.05e-3;
  return 0.005;  // dimensionless: the Tibia Index, risks
}

// A femur section's moment at the peak |axial force| (Li 2021) is only as well defined as the
// peak's time: over the samples whose |axial force| is within the force resolution (10 N) of the
// peak, any could be the peak at another step, so the moment's range over them is the output's
// resolution. In Kajzer shear the compression peak is that flat while the moment swings from 38
// to 75 N*m within 0.5 ms (session 9). Both CFC 600, as the criterion reads them.
class MomentAtPeakAxialResolution {
 public:
  explicit MomentAtPeakAxialResolution(const ScenarioRun& run) : rec_(run.sim().recorder()) {
    const auto& t = rec_.historyTimes();
    if (t.size() < 2) return;
    rate_ = static_cast<double>(t.size() - 1) / (t.back() - t.front());
    const double end = run.sim().window().end();
    const auto axial = filtered("right.femur.upper.axial_force");
    double peak = 0.0;
    for (size_t i = 0; i < t.size() && t[i] <= end; ++i) peak = std::max(peak, std::abs(axial[i]));
    for (size_t i = 0; i < t.size() && t[i] <= end; ++i)
      if (std::abs(axial[i]) >= peak - resolution("N")) nearPeak_.push_back(i);
  }
  // The range of the section's moment over the samples that could be the axial peak.
  double operator()(const std::string& section) const {
    if (nearPeak_.empty()) return 0.0;
    const auto moment = filtered(section + ".bending_moment");
    double lo = 1e300, hi = -1e300;
    for (size_t i : nearPeak_) lo = std::min(lo, moment[i]), hi = std::max(hi, moment[i]);
    return hi - lo;
  }

 private:
  std::vector<double> filtered(const std::string& name) const {
    return cfcFilter(rec_.history(rec_.find(name)), rate_, 600.0);
  }
  const ChannelRecorder& rec_;
  double rate_ = 0.0;
  std::vector<size_t> nearPeak_;  // the axial force filtered once per run, not once per section
};

// What a user reads (injury/StepRefinement.h, as `legsim run --convergence` compares them), from
// the run's summary over its window.
Outputs readOutputs(const ScenarioRun& run) {
  Outputs out;
  const auto criteria = evaluateRunCriteria(run.sim().recorder(), {"right."});
  const MomentAtPeakAxialResolution atPeakAxial(run);
  for (const auto& [name, o] : userOutputs(summaryJson(run.sim(), RunStatus{}, criteria))) {
    out[name] = {o.value, resolution(o.unit)};
    const std::string suffix = ".bending_moment_at_peak_axial";
    if (name.ends_with(suffix) && name.find("section_") != std::string::npos)
      out[name].floor =
          std::max(out[name].floor, atPeakAxial(name.substr(0, name.size() - suffix.size())));
  }
  return out;
}

struct Case {
  const char* scenario;
  double step;       // shipped step, s
  double end = 0.0;  // a shorter end time for a costly case, s (0: the scenario's own)
};

void expectConverged(const Case& c) {
  ASSERT_NEAR(ScenarioRun(c.scenario).model().timeStep, c.step, 1e-12) << "shipped step changed";
  std::vector<Outputs> runs;
  for (int k = 0; k < 4; ++k) {
    char step[64], end[64];
    std::snprintf(step, sizeof step, "simulation.time_step=\"%.9g ms\"", 1e3 * c.step / (1 << k));
    std::snprintf(end, sizeof end, "simulation.end_time=\"%.9g ms\"", 1e3 * c.end);
    std::vector<std::string> overrides = {step};
    if (c.end > 0.0) overrides.push_back(end);
    ScenarioRun run(c.scenario, overrides);
    run.sim().recorder().keepHistory(criteriaChannels({"right."}));
    run.run();
    runs.push_back(readOutputs(run));
  }
  ASSERT_EQ(runs[0].size(), runs[3].size()) << "an output appears at one step only";
  for (auto& [name, o3] : runs[3])  // a resolution seen at any step holds for all
    for (int k = 0; k < 3; ++k) o3.floor = std::max(o3.floor, runs[k][name].floor);
  ASSERT_TRUE(runs[3].count("right.tibia.upper.tibia_index_revised"));
  for (const auto& [name, o3] : runs[3]) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(runs[0].count(name) && runs[1].count(name) && runs[2].count(name));
    const double v0 = runs[0][name].value, v1 = runs[1][name].value, v2 = runs[2][name].value,
                 v3 = o3.value, floor = o3.floor;
    const double d1 = v1 - v0, d3 = v3 - v2, d2 = v2 - v1;
    double converged = v3;
    // Richardson only from an observed order of 0.5 (tools/step_study.py MIN_RATIO): below it the
    // values are not asymptotic and the estimate runs away.
    if (d2 != 0.0 && d3 != 0.0 && d2 * d3 > 0.0 && std::abs(d3) * std::sqrt(2.0) <= std::abs(d2)) {
      const double r = d2 / d3;
      converged = v3 + d3 / (r - 1.0);
    }
    std::printf("    %-40s %12.6g %12.6g %12.6g %12.6g  -> %12.6g (%+.2f %%), floor %g\n",
                name.c_str(), v0, v1, v2, v3, converged, 100.0 * (v0 - converged) / converged,
                floor);
    EXPECT_LE(std::abs(d3), 0.5 * std::abs(d1) + floor)
        << "steps h..h/8: " << v0 << " " << v1 << " " << v2 << " " << v3;
    EXPECT_LE(std::abs(v0 - converged), 0.05 * std::abs(converged) + floor)
        << "shipped step " << v0 << " against converged " << converged;
  }
}

// The default scenario over its whole 150 ms run, read over its window (0-22.6 ms: the MCL ruptures
// at 12.6 ms; after it the failed knee folds, and its later peaks are not read).
TEST(StepConvergence, DefaultScenarioPedestrianBelowKnee) {
  expectConverged({"pedestrian_below_knee_passive", 1e-4});
}

TEST(StepConvergence, KajzerShear20kmh) { expectConverged({"kajzer_shear_20kmh", 1e-4}); }

TEST(StepConvergence, KajzerBending20kmh) { expectConverged({"kajzer_bending_20kmh", 1e-4}); }

// Not here: pedestrian_at_ankle_passive, whose lower tibia breaks at 5.9 ms (ADR 0022). Since ADR
// 0025 the fracture's own aftermath converges (tests/regression/test_rigid_fracture.cpp: the
// impactor's peak within 1 % from h to h/2; +0.6 % against the converged value, the lower Tibia
// Index +1.8 %), but two peaks come at the window's end (15.9 ms), still rising in the knee that
// the broken leg folds: PCL 183 / 195 / 219 / 228 N and lower femur bending 40.5 / 36.0 / 35.7
// / 35.7 N*m from h to h/8 (session 9). docs/convergence.md shows the case.

// The 40 muscles in S1 (reflexes on) at their 25 us step.
TEST(StepConvergence, PedestrianBelowKneeS1) {
  expectConverged({"pedestrian_below_knee_s1", 25e-6});
}

// The tibia shaft as an FE mesh, run to 12 ms of its 30 ms for the cost (the impactor force peaks
// at 6 ms, the ACL fails from 4.6 ms); the FE substeps are set by the mesh, the rigid step by the
// scenario.
TEST(StepConvergence, KajzerShear20kmhTibiaFe) {
  expectConverged({"kajzer_shear_20kmh_fe", 1e-4, 0.012});
}

}  // namespace
