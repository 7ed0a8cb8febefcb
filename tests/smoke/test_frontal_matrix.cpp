// The frontal-crash matrix sweep (scenarios/sweeps/frontal_matrix.toml, issue 7 item 6) runs the
// six shipped A0-C1 scenarios: each case, applied to the A0 base, gives the same simulation as the
// shipped file of its name. Checked on the rigid model (the FE windows disabled in both) over the
// first 20 ms of the pulse, channel by channel.
#include <gtest/gtest.h>

#include <filesystem>

#include "input/Scenario.h"
#include "support/ScenarioRun.h"
#include "sweep/SweepSpec.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

namespace {

std::vector<std::string> rigidAndShort(std::vector<std::string> overrides) {
  for (int i = 0; i < 6; ++i)  // femurs, tibias, knee ligaments
    overrides.push_back("substructures[" + std::to_string(i) + "].enabled=false");
  overrides.push_back("simulation.end_time=\"70 ms\"");
  return overrides;
}

std::string shippedFileOf(const std::string& caseName) {
  for (const auto& s : builtinScenarios())
    if (s.name.rfind("frontal_" + caseName + "_", 0) == 0) return s.name;
  return "";
}

}  // namespace

TEST(FrontalMatrix, EachCaseIsTheShippedScenarioOfItsName) {
  const SweepSpec spec =
      loadSweep(std::string(LEGSIM_SOURCE_DIR) + "/scenarios/sweeps/frontal_matrix.toml");
  ASSERT_EQ(spec.cases.size(), 6u);
  for (const SweepCase& c : spec.cases) {
    const std::string shipped = shippedFileOf(c.name);
    ASSERT_FALSE(shipped.empty()) << c.name;
    ScenarioRun fromSweep(spec.baseFile, rigidAndShort(spec.overrides(c)));
    ScenarioRun fromFile(shipped, rigidAndShort({}));
    fromSweep.run();
    fromFile.run();
    const ChannelRecorder& a = fromSweep.sim().recorder();
    const ChannelRecorder& b = fromFile.sim().recorder();
    ASSERT_EQ(a.size(), b.size()) << c.name;
    for (int i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.spec(i).name, b.spec(i).name) << c.name;
      EXPECT_EQ(a.peak(i).maxValue, b.peak(i).maxValue) << c.name << " " << a.spec(i).name;
      EXPECT_EQ(a.peak(i).minValue, b.peak(i).minValue) << c.name << " " << a.spec(i).name;
    }
  }
}
