// Parser errors for malformed input: each names the file, the key and what was expected.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "input/Embedded.h"
#include "input/Scenario.h"
#include "rigid/Ligament.h"
#include "support/ScenarioErrors.h"

using namespace legsim;

namespace {
std::string base() { return embeddedFile("scenarios/pedestrian_below_knee_passive.toml"); }

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  return legsim::testing::scenarioErrorOf(text, sets);
}
}  // namespace

TEST(ScenarioErrors, ShippedDefaultLoads) { EXPECT_EQ(errorOf(base()), ""); }

TEST(ScenarioErrors, MissingKey) {
  std::string text = base();
  text.replace(text.find("end_time"), 8, "#nd_time");
  std::string e = errorOf(text);
  EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("simulation.end_time"), std::string::npos) << e;
  EXPECT_NE(e.find("missing key"), std::string::npos) << e;
}

TEST(ScenarioErrors, WrongUnit) {
  std::string e = errorOf(base(), {"impactors[0].mass=\"20 m\""});
  EXPECT_NE(e.find("impactors[0].mass"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a mass"), std::string::npos) << e;
}

TEST(ScenarioErrors, NegativeMass) {
  std::string e = errorOf(base(), {"impactors[0].mass=\"-20 kg\""});
  EXPECT_NE(e.find("impactors[0].mass: must be positive"), std::string::npos) << e;
}

TEST(ScenarioErrors, UnknownBody) {
  std::string e = errorOf(base(), {"loads[0].body=\"right.femur_top\""});
  EXPECT_NE(e.find("loads[0].body: unknown body \"right.femur_top\""), std::string::npos) << e;
}

TEST(ScenarioErrors, UnknownKey) {
  std::string e = errorOf(base(), {"simulation.end_tme=\"1 s\""});
  EXPECT_NE(e.find("simulation.end_tme: unknown key"), std::string::npos) << e;
}

TEST(ScenarioErrors, TomlSyntaxNamesLine) {
  std::string e = errorOf("[simulation\nname = 1\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
}

TEST(ScenarioErrors, PadLawErrorNamesTheFaultyKey) {
  // Unloading softer than the table's steepest loading segment (12000 - 6500 N over 10 mm).
  std::string e = errorOf(base(), {"impactors[0].pad.unload_stiffness=\"100 kN/m\""});
  EXPECT_NE(e.find("impactors[0].pad.unload_stiffness: must be at least the steepest"),
            std::string::npos)
      << e;
  e = errorOf(base(), {"impactors[0].pad.deflection=\"0 10 5 30 40 50 mm\""});
  EXPECT_NE(e.find("impactors[0].pad.deflection: deflections must increase"), std::string::npos)
      << e;
}

TEST(ScenarioErrors, AimLandmarkMustExist) {
  std::string e = errorOf(base(), {"impactors[0].aim_landmark=\"right.kneecap\""});
  EXPECT_NE(e.find("impactors[0].aim_landmark: unknown landmark \"right.kneecap\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("right.tibial_plateau"), std::string::npos) << e;  // lists the known ones
}

TEST(ScenarioErrors, FixtureKeysThatTheKindDoesNotUseAreUnknown) {
  std::string text = base() +
                     "\n[[fixtures]]\nkind = \"clamp\"\nbody = \"right.femur_prox\"\n"
                     "point = \"0 0 0 mm\"\n";
  std::string e = errorOf(text);
  EXPECT_NE(e.find("fixtures[0].point: unknown key"), std::string::npos) << e;
}

TEST(ScenarioErrors, PostureOfALegThatIsNotModelled) {
  std::string e = errorOf(base(), {"posture.left.knee_flexion=\"10 deg\""});
  EXPECT_NE(e.find("the left leg is not in the model"), std::string::npos) << e;
}

TEST(ScenarioErrors, NegativeValuesThatMustBePositive) {
  EXPECT_NE(errorOf(base(), {"simulation.energy_tolerance=-1.0"}).find("must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf(base(), {"model.flesh_scale=0.0"}).find("must be positive"), std::string::npos);
  EXPECT_NE(errorOf(base(), {"ground.damping=\"-1 N*s/m\""}).find("ground.damping: must be >= 0"),
            std::string::npos);
  EXPECT_NE(errorOf(base(), {"impactors[0].gap=\"-1 mm\""}).find("impactors[0].gap: must be"),
            std::string::npos);
}

// The seated driver's tables ([model.lumbar], [seat], [[belts]]): each error names the key.
TEST(ScenarioErrors, RestraintTablesNameTheFaultyKey) {
  const std::string seated = embeddedFile("scenarios/seated_driver_sled_rest.toml");
  auto expectError = [&](const std::string& text, const std::vector<std::string>& sets,
                         const std::string& what) {
    std::string e = errorOf(text, sets);
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  expectError(seated, {"belts[0].via=\"pelvis.left_asis pelvis.navel\""},
              "belts[0].via: unknown landmark \"pelvis.navel\"");
  expectError(seated, {"belts[1].segment_names=\"B3 B4\""},
              "belts[1].segment_names: expected 3 names");
  expectError(seated, {"belts[0].pretension=\"20 N\""},
              "belts[0].retractor_force: an unlocked retractor takes up the slack");
  expectError(seated, {"belts[0].elongation=0.7"}, "belts[0].elongation: expected a strain");
  expectError(seated, {"belts[0].load_limit=\"-4 kN\""}, "belts[0].load_limit: must be a positive");
  expectError(seated, {"seat.cushion.shape=\"sphere\""}, "seat.cushion.shape");
  expectError(seated, {"seat.cushion.size=\"500 0 500 mm\""},
              "seat.cushion.size: all three edges must be positive");
  expectError(seated, {"seat.back.friction=-1"}, "seat.back.friction: must be >= 0");
  expectError(seated, {"seat.cushion.unload_stiffness=\"1 kN/m\""},
              "seat.cushion.unload_stiffness: must be at least the steepest");
  expectError(seated, {"model.upper_body=false"},
              "posture.lumbar_extension: needs the upper body in the model");
  expectError(seated, {"model.upper_body=false", "posture.lumbar_extension=\"0 deg\""},
              "seat.back.shape: the seat needs the upper_body.back surface");
  expectError(seated, {"model.lumbar=\"spring\""}, "model.lumbar");
  expectError(
      seated,
      {"model.lumbar=\"bushing\"", "model.upper_body=false", "posture.lumbar_extension=\"0 deg\""},
      "model.lumbar: a lumbar bushing needs the upper body");
  std::string table = seated;
  table.replace(table.find("lumbar = \"glue\""), 15,
                "lumbar = { kind = \"bushing\", flexion_stiffness = \"-5 N*m/deg\" }");
  expectError(table, {}, "model.lumbar.flexion_stiffness: must be positive");
}

// The rupture width of a ligament (ADR 0019): a strain in (0, 1], NaN refused; when given, every
// bundle of that ligament takes it, the others keep the default.
TEST(ScenarioErrors, RuptureStrainWidth) {
  for (const char* bad : {"0", "-0.01", "1.5", "nan"}) {
    std::string e =
        errorOf(base(), {std::string("model.ligaments.ACL.rupture_strain_width=") + bad});
    EXPECT_NE(e.find("model.ligaments.ACL.rupture_strain_width"), std::string::npos) << bad << e;
    // NaN is refused by the reader itself, before the range check.
    EXPECT_NE(e.find(std::string(bad) == "nan" ? "expected a finite number" : "(0, 1]"),
              std::string::npos)
        << e;
  }
  auto m = loadScenario(base(), "test.toml", {"model.ligaments.ACL.rupture_strain_width=0.03"});
  int seen = 0;
  for (const auto& el : m->elements)
    if (auto* lig = dynamic_cast<const Ligament*>(el.get()))
      for (const auto& f : lig->fibres()) {
        EXPECT_EQ(f.ruptureStrainWidth, lig->name() == "right.ACL" ? 0.03 : kRuptureStrainWidth)
            << lig->name();
        ++seen;
      }
  EXPECT_GT(seen, 12);
}
