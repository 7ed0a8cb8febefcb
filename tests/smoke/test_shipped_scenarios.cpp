// Every shipped scenario runs to its end time without diverging, keeps its energy balance, and
// produces its headline channels; the CLI writes its three outputs and fails with a message and a
// non-zero code on bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "input/ComponentTest.h"
#include "support/ScenarioRun.h"

using namespace legsim;
using legsim::testing::ScenarioRun;

namespace {

std::vector<std::string> shippedNames() {
  std::vector<std::string> names;
  for (const auto& s : builtinScenarios()) names.push_back(s.name);
  return names;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

// Long cases run a shorter window here (their validation tests run them whole).
std::vector<std::string> smokeOverrides(const std::string& name) {
  if (name == "gait_swing_mo2018") return {"simulation.end_time=\"60 ms\""};
  // High-fidelity (FE) cases: the first 3 ms of the impact (tests/unit/test_shaft_substructure.cpp
  // checks the coupling at length).
  if (name.size() > 3 && name.substr(name.size() - 3) == "_fe")
    return {"simulation.end_time=\"3 ms\""};
  // Frontal crashes (issue 7): the settling and the first 1 ms of the pulse, which starts at 50 ms
  // with the four FE shafts (about 1.5 s of CPU each); tests/smoke/test_frontal_matrix.cpp runs
  // the rigid model 20 ms into the pulse.
  if (name.rfind("frontal_", 0) == 0) return {"simulation.end_time=\"51 ms\""};
  return {};
}

// A component test (input/ComponentTest.h) runs its first 0.5 mm of impactor travel here, after a
// 0.1 ms ramp: the impactor has struck (measured unfiltered peaks: fibula quasi-static 0.25 kN,
// tibia quasi-static 1.5 kN, femur dynamic 1.7 kN) and the bone is whole. The validation tests run
// them to fracture.
void expectComponentTestStrikes(const std::string& name) {
  const ComponentTest test = loadComponentTest(
      name, {"component_test.max_deflection=\"0.5 mm\"", "component_test.ramp_time=\"0.1 ms\""});
  const ThreePointBendingResult r = runThreePointBending(test.spec);
  EXPECT_GT(r.peakForce, 100.0);
  EXPECT_FALSE(r.fractured);
  EXPECT_FALSE(r.time.empty());
}

TEST_P(ShippedScenario, RunsToTheEndWithItsEnergyBalanced) {
  if (isComponentTest(GetParam())) return expectComponentTestStrikes(GetParam());
  ScenarioRun run(GetParam(), smokeOverrides(GetParam()));
  ASSERT_NO_THROW(run.run());
  EXPECT_NEAR(run.sim().time(), run.model().endTime, 0.5 * run.model().timeStep);
  // Measured: at most 0.9 % of the energy scale (Kajzer 40 km/h cases); 2 % leaves room for
  // platform round-off in contact switching while still catching an element that creates energy.
  EXPECT_LT(std::abs(run.sim().energy().error()), 0.02 * run.sim().energyScale());
  // The impactor or the vehicle's bumper struck: its force rose above 500 N (the gentlest case
  // peaks at 1.3 kN). Cases with neither (the gait swing) check their headlines only.
  for (const char* striker : {"impactor.force", "vehicle.bumper.force"})
    if (run.sim().recorder().find(striker) >= 0) {
      EXPECT_GT(run.peak(striker).maxValue, 500.0) << striker;
    }
  for (const auto& h : run.model().headlines) EXPECT_GE(run.sim().recorder().find(h.channel), 0);
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario, ::testing::ValuesIn(shippedNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(ShippedScenarios, IncludeTheIssueCases) {
  auto names = shippedNames();
  for (const char* n : {"kajzer_shear_20kmh",
                        "kajzer_shear_40kmh",
                        "kajzer_bending_20kmh",
                        "kajzer_bending_40kmh",
                        "pedestrian_below_knee_passive",
                        "pedestrian_at_ankle_passive",
                        "kerrigan_knee_bending",
                        "kerrigan_knee_shear",
                        "gait_swing_mo2018",
                        "pedestrian_gait_phase_passive",
                        "vehicle_family_car_40kmh",
                        "vehicle_roadster_40kmh",
                        "vehicle_mpv_40kmh",
                        "vehicle_suv_40kmh",
                        "kajzer_shear_20kmh_fe",
                        "pedestrian_below_knee_passive_fe",
                        "kajzer_shear_20kmh_knee_fe",
                        "frontal_A0_fwrb_50kmh_passive",
                        "frontal_A1_fwrb_50kmh_braking",
                        "frontal_B0_odb_64kmh_passive",
                        "frontal_B1_odb_64kmh_braking",
                        "frontal_C0_small_overlap_64kmh_passive",
                        "frontal_C1_small_overlap_64kmh_braking"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

int runCli(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(LEGSIM_BINARY) + " " + args).c_str()));
}

TEST(Cli, RunWritesChannelsSummaryAndLog) {
  auto dir = std::filesystem::temp_directory_path() / "legsim_cli_smoke";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(runCli("run kajzer_bending_20kmh --quiet --set 'simulation.end_time=\"10 ms\"' --out " +
                   dir.string() + " > /dev/null"),
            0);
  for (const char* f : {"channels.csv", "summary.json", "run.log", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The report holds every criterion of the summary and plots, and needs no network.
  std::ifstream js(dir / "summary.json"), html(dir / "report.html");
  auto summary = nlohmann::json::parse(js);
  std::string report((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(summary["criteria"].empty());
  for (const auto& c : summary["criteria"])
    EXPECT_NE(report.find(c["name"].get<std::string>()), std::string::npos) << c["name"];
  EXPECT_NE(report.find("<svg"), std::string::npos);
  EXPECT_EQ(report.find("http"), std::string::npos);
  std::ifstream csv(dir / "channels.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time [s],", 0), 0u) << header;
  EXPECT_NE(header.find("impactor.force [N]"), std::string::npos);
}

TEST(Cli, BadInputGivesExitCodeTwo) {
  EXPECT_EQ(
      runCli("run kajzer_bending_20kmh --set simulation.no_such_key=1 --out /tmp/x 2>/dev/null"),
      2);
  EXPECT_EQ(runCli("run no_such_scenario 2>/dev/null"), 2);
}

}  // namespace

namespace {
TEST(Cli, DivergingRunStopsWithCodeThreeAndKeepsItsOutputs) {
  // A 1 ms step is ten times too coarse for the knee contacts: the energy balance catches it.
  auto dir = std::filesystem::temp_directory_path() / "legsim_cli_diverge";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(runCli("run kajzer_shear_20kmh --quiet --set 'simulation.time_step=\"1 ms\"' "
                   "--set 'simulation.output_interval=\"1 ms\"' --out " +
                   dir.string() + " > /dev/null 2>&1"),
            3);
  std::ifstream csv(dir / "channels.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GE(rows, 3);  // the header and the rows written before the divergence
  std::ifstream summary(dir / "summary.json");
  std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"completed\": false"), std::string::npos);
  EXPECT_NE(text.find("diverged"), std::string::npos);
  // The message says where the energy is (issue 16 item 4), not only "try a smaller time step".
  EXPECT_NE(text.find("Most kinetic energy: body "), std::string::npos) << text;
  EXPECT_NE(text.find("largest dissipation power: right."), std::string::npos) << text;
  EXPECT_NE(text.find("largest stored energy: right."), std::string::npos) << text;
}
}  // namespace

namespace {
TEST(Cli, HighFidelityRunWritesAVtkSeries) {
  auto dir = std::filesystem::temp_directory_path() / "legsim_cli_vtk";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(
      runCli("run kajzer_shear_20kmh_fe --quiet --set 'simulation.end_time=\"2.5 ms\"' --out " +
             dir.string() + " > /dev/null"),
      0);
  // A frame at switch-in (t = 0.1 ms: contact at 0.14 ms, lead 1 ms) and one per millisecond.
  std::ifstream pvd(dir / "vtk" / "right.tibia_shaft.fe.pvd");
  std::string index((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  int frames = 0;
  for (size_t p = index.find("<DataSet"); p != std::string::npos; p = index.find("<DataSet", p + 1))
    ++frames;
  EXPECT_EQ(frames, 3);
  std::ifstream vtu(dir / "vtk" / "right.tibia_shaft.fe_2.vtu");
  std::string frame((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  for (const char* field : {"displacement", "velocity", "von_mises", "plastic_strain", "eroded"})
    EXPECT_NE(frame.find("Name=\"" + std::string(field) + "\""), std::string::npos) << field;
  // summary.json reports the bone region: peak von Mises stress (the impact has begun) and its
  // fractures (none yet).
  std::ifstream js(dir / "summary.json");
  auto bone = nlohmann::json::parse(js)["bone"];
  ASSERT_EQ(bone.size(), 1u);
  EXPECT_EQ(bone[0]["region"], "right.tibia_shaft.fe");
  EXPECT_GT(bone[0]["peak_von_mises_Pa"].get<double>(), 1e6);
  EXPECT_TRUE(bone[0]["fractures"].empty());
}

TEST(Cli, ComponentTestWritesChannelsSummaryAndVtk) {
  auto dir = std::filesystem::temp_directory_path() / "legsim_cli_component";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(runCli("run fibula_three_point_bending_dynamic --set "
                   "'component_test.max_deflection=\"0.5 mm\"' --set "
                   "'component_test.ramp_time=\"0.1 ms\"' --set "
                   "'component_test.vtk_interval=\"0.1 ms\"' --out " +
                   dir.string() + " > /dev/null"),
            0);
  for (const char* f : {"channels.csv", "summary.json", "run.log", "fibula.pvd", "fibula_0.vtu"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream js(dir / "summary.json");
  auto summary = nlohmann::json::parse(js);
  EXPECT_GT(summary["peak_force_N"].get<double>(), 0.0);
  EXPECT_FALSE(summary["fractured"].get<bool>());
  std::ifstream csv(dir / "channels.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time [s],impactor.deflection [m],impactor.force [N]", 0), 0u) << header;
  EXPECT_EQ(runCli("run fibula_three_point_bending_dynamic --set component_test.bone=ulna --out " +
                   dir.string() + " 2>/dev/null"),
            2);
}
}  // namespace
