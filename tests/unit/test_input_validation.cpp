// Issue 16: every number read from input or --set is finite and within its range, sizes and files
// are bounded, outputs stay under --out, --resume keeps only the plan's rows, and a state that goes
// non-finite stops the run with a DivergenceError naming the element or body before it reaches
// ODE. Each refusal names the file, the key and the expected form.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/Error.h"
#include "core/Simulation.h"
#include "injury/IsoMme.h"
#include "input/Embedded.h"
#include "input/InputFile.h"
#include "input/Scenario.h"
#include "muscles/HillMuscle.h"
#include "support/ScenarioErrors.h"
#include "support/SweepFiles.h"
#include "sweep/ResultsFile.h"
#include "sweep/SweepRunner.h"
#include "sweep/SweepSpec.h"

using namespace legsim;
using legsim::testing::freshDir;
using legsim::testing::readFile;
using legsim::testing::writeFile;

namespace {

std::string scenario(const char* name) { return embeddedFile(std::string("scenarios/") + name); }
std::string base() { return scenario("pedestrian_below_knee_passive.toml"); }
std::string fe() { return scenario("pedestrian_below_knee_passive_fe.toml"); }

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  return legsim::testing::scenarioErrorOf(text, sets);
}

// The message names the file, the dotted key and the expected form.
void expectRefused(const std::string& e, const std::string& key, const std::string& expected) {
  EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
  EXPECT_NE(e.find(key + ": "), std::string::npos) << e;
  EXPECT_NE(e.find(expected), std::string::npos) << e;
}

// The scenario text with the first line that starts with `key =` replaced by `key = value`.
std::string withLine(std::string text, const std::string& key, const std::string& value) {
  size_t at = text.find("\n" + key + " =");
  EXPECT_NE(at, std::string::npos) << key;
  size_t end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, key + " = " + value);
}

}  // namespace

// The examples: NaN and inf in quantities, through --set and in the file (with its line).
TEST(InputValidation, NonFiniteQuantitiesAreRefusedByTheReader) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"impactors[0].mass", "\"nan kg\""},          {"posture.right.knee_flexion", "\"inf deg\""},
      {"simulation.end_time", "\"nan ms\""},        {"impactors[0].pad.damping", "\"nan N*s/m\""},
      {"impactors[0].radius", "\"1e308 km\""},  // finite as written, infinite in SI
      {"impactors[0].aim_point", "\"0 nan 0 mm\""}, {"impactors[0].direction", "\"0 0 -inf\""},
  };
  for (const auto& [key, value] : cases)
    expectRefused(errorOf(base(), {key + "=" + value}), key, "not a finite number: expected");
  std::string e = errorOf(withLine(base(), "end_time", "\"nan ms\""));
  EXPECT_NE(e.find("test.toml:12: simulation.end_time: not a finite number: expected a time"),
            std::string::npos)
      << e;
}

// A direction of any finite length is a direction: "0 0 1e308" has a plain norm of inf, and the
// zero vector it normalised to made ODE abort (a fuzz finding, tests/fuzz/regressions). A
// direction too short to have one is refused.
TEST(InputValidation, DirectionsAreNormalisedWithoutOverflow) {
  EXPECT_EQ(errorOf(base(), {"impactors[0].direction=\"0 0 1e308\""}), "");
  expectRefused(errorOf(base(), {"impactors[0].direction=\"0 0 1e-12\""}), "impactors[0].direction",
                "must not be zero");
}

// Gravity is bounded: a finite but huge field overflowed inside ODE's step, where no check of
// legsim sees it, and ODE aborted (a fuzz finding, tests/fuzz/regressions).
TEST(InputValidation, GravityIsBounded) {
  expectRefused(errorOf(base(), {"simulation.gravity=\"0 -9.81 1e308 m/s^2\""}),
                "simulation.gravity", "expected at most 100 m/s^2");
  EXPECT_EQ(errorOf(base(), {"simulation.gravity=\"0 0 0 m/s^2\""}), "");
}

// An impactor's mass and size have lower bounds as well: 1e-308 kg overflowed ODE's step and
// 1e-308 mm gave an inertia of zero (fuzz findings, tests/fuzz/regressions).
TEST(InputValidation, ImpactorMassAndSizeHaveLowerBounds) {
  expectRefused(errorOf(base(), {"impactors[0].mass=\"1e-308 kg\""}), "impactors[0].mass",
                "at least 0.1 kg");
  expectRefused(errorOf(base(), {"impactors[0].radius=\"1e-308 mm\""}), "impactors[0].radius",
                "must be in [1 mm, 10 m]");
  expectRefused(errorOf(base(), {"impactors[0].length=\"1e300 mm\""}), "impactors[0].length",
                "must be in [0, 10 m]");
  // The pedal's and the body's masses too: 1e-308 kg overflowed ODE's step, 1e308 kg the
  // segment densities.
  expectRefused(errorOf(scenario("seated_driver_sled_rest.toml"), {"pedal.mass=\"1e-308 kg\""}),
                "pedal.mass", "between 0.1 kg and 100 kg");
  // A fixture's point: 1e305 m away, the hinge overflowed inside ODE.
  expectRefused(errorOf(scenario("emergency_braking_still_vehicle.toml"),
                        {"fixtures[1].point=\"-1e308 0 0 mm\""}),
                "fixtures[1].point", "within 10 m");
  expectRefused(errorOf(base(), {"model.body_mass=\"1e308 kg\""}), "model.body_mass",
                "between 20 kg and 250 kg");
}

TEST(InputValidation, NonFiniteBareNumbersAreRefused) {
  for (const char* v : {"nan", "inf", "-inf"}) {
    expectRefused(errorOf(base(), {std::string("simulation.energy_tolerance=") + v}),
                  "simulation.energy_tolerance", "expected a finite number");
    expectRefused(errorOf(base(), {std::string("model.flesh_scale=") + v}), "model.flesh_scale",
                  "expected a finite number");
  }
}

TEST(InputValidation, RangesHaveUpperBounds) {
  expectRefused(errorOf(base(), {"simulation.energy_tolerance=1e6"}), "simulation.energy_tolerance",
                "at most 10");
  expectRefused(errorOf(base(), {"simulation.end_time=\"2 h\""}), "simulation.end_time",
                "(0, 10 s]");
  expectRefused(
      errorOf(base(), {"simulation.time_step=\"0.01 us\"", "simulation.output_interval=\"1 ms\"",
                       "simulation.field_output_interval=\"1 ms\""}),
      "simulation.time_step", "at most 10 million steps");
  expectRefused(errorOf(base(), {"impactors[0].mass=\"1e9 kg\""}), "impactors[0].mass",
                "at most 10 t");
}

// "1e10 km/h" tunnels; so does a fast impactor at a coarse step.
TEST(InputValidation, ImpactSpeedIsBoundedByTheTravelPerStep) {
  expectRefused(errorOf(base(), {"impactors[0].speed=\"1e10 km/h\""}), "impactors[0].speed",
                "at most 100 m/s");
  std::string e = errorOf(base(), {"impactors[0].speed=\"90 m/s\""});
  EXPECT_EQ(e, "");  // 9 mm per step at 0.1 ms
  expectRefused(
      errorOf(base(), {"impactors[0].speed=\"90 m/s\"", "simulation.time_step=\"0.2 ms\""}),
      "impactors[0].speed", "18.000000 mm per step (speed x time_step); at most 10 mm");
}

TEST(InputValidation, CountsThatAllocateAreBounded) {
  expectRefused(errorOf(fe(), {"substructures[0].wall_layers=1000000"}),
                "substructures[0].wall_layers", "expected an integer from 3 to 8");
  expectRefused(errorOf(fe(), {"substructures[0].wall_layers=10000000000"}),
                "substructures[0].wall_layers", "expected an integer that fits 32 bits");
}

TEST(InputValidation, TwoSubstructuresOnOneBoneAreRefused) {
  std::string e = errorOf(fe(), {"substructures[1].region=\"right.femur\""});
  expectRefused(e, "substructures[1].region", "one substructure per bone");
  EXPECT_NE(e.find("is also the region of substructures[0].region"), std::string::npos) << e;
}

TEST(InputValidation, AnImpactorPathThatMissesTheLegIsRefused) {
  std::string e = errorOf(base(), {"impactors[0].aim_point=\"0 10 0 m\""});
  expectRefused(e, "impactors[0].aim_point", "the impactor's path misses the leg by");
  EXPECT_NE(e.find("expected an aim point on the leg"), std::string::npos) << e;
  EXPECT_EQ(errorOf(base(), {"impactors[0].aim_point=\"0 -100 0 mm\""}), "");  // still on it
}

TEST(InputValidation, WindowsAndProfilesThatMissTheRunAreRefused) {
  expectRefused(errorOf(fe(), {"substructures[0].start=\"1 s\""}), "substructures[0].start",
                "expected a time in [0, end_time)");
  expectRefused(
      errorOf(fe(), {"substructures[0].lead_time=\"0 ms\"", "simulation.end_time=\"0.1 ms\"",
                     "simulation.output_interval=\"0.1 ms\"",
                     "simulation.field_output_interval=\"0.1 ms\""}),
      "substructures[0].start", "comes after simulation.end_time");
  const std::string gait = scenario("gait_swing_mo2018.toml");
  expectRefused(errorOf(gait, {"muscles.profiles[0].time=\"300 310 320 330 340 350 360 370 380 "
                               "390 400 410 420 430 440 450 460 470 480 490 500 510 520 530 540 "
                               "550 560 570 580 590 ms\""}),
                "muscles.profiles[0].time", "expected a first time in [0, end_time)");
  expectRefused(errorOf(gait, {"muscles.profiles[0].time=\"nan 10 20 30 40 50 60 70 80 90 100 "
                               "110 120 130 140 150 160 170 180 190 200 210 220 230 240 250 260 "
                               "270 280 290 ms\""}),
                "muscles.profiles[0].time", "not a finite number: expected a time");
}

// Under ASan this read before the table for a NaN time (issue 16).
TEST(InputValidation, ExcitationProfileAtANanTimeStaysInTheTable) {
  ExcitationProfile p;
  p.time = {0.0, 0.01, 0.02};
  p.excitation = {0.1, 0.5, 0.9};
  EXPECT_EQ(p.at(std::nan("")), 0.1);
  EXPECT_NEAR(p.at(0.015), 0.7, 1e-12);
}

TEST(InputValidation, InputFilesAreRegularAndBounded) {
  try {
    loadScenarioFile("/dev/zero");
    FAIL() << "read /dev/zero";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos)
        << e.what();
  }
  auto dir = freshDir("input_size");
  const auto big = dir / "big.toml";
  writeFile(big, "");
  std::filesystem::resize_file(big, kMaxInputFileBytes + 1);  // sparse: no disk used
  try {
    loadScenarioFile(big.string());
    FAIL() << "read a file over the size limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.toml: 16777217 bytes; expected a text file of at "
                                         "most 16 MiB"),
              std::string::npos)
        << e.what();
  }
}

TEST(InputValidation, OutputNamesStayUnderTheOutputFolder) {
  auto dir = freshDir("mme_names");
  for (const char* bad : {"../../x", "/tmp/x", "..", "a/b", ""}) {
    try {
      writeIsoMme("no_such_channels.csv", dir.string(), bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--test \"") + bad +
                                           "\": expected a plain file name"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

namespace {

SweepSpec twoCases() {
  return parseSweep(
      legsim::testing::shortSweep("[grid]\n\"impactors[0].speed\" = [\"20 km/h\", \"40 km/h\"]\n"),
      "two.toml");
}

void runSweepInto(const SweepSpec& s, const std::filesystem::path& dir, bool resume) {
  SweepOptions o;
  o.outDir = dir.string();
  o.jobs = 1;
  o.resume = resume;
  o.quiet = true;
  runSweep(s, o);
}

// The InputError of resuming the sweep in `dir` after results.csv was rewritten by `edit`.
std::string resumeErrorAfter(const std::string& name,
                             const std::function<std::string(const std::string&)>& edit) {
  auto dir = freshDir(name);
  const SweepSpec s = twoCases();
  runSweepInto(s, dir, false);
  writeFile(dir / "results.csv", edit(readFile(dir / "results.csv")));
  try {
    runSweepInto(s, dir, true);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputValidation, ResumeRefusesDuplicatedRowsAndCasesNotInThePlan) {
  std::string e = resumeErrorAfter("resume_duplicate", [](const std::string& text) {
    size_t row = text.find('\n') + 1;  // the first row after the header
    return text + text.substr(row, text.find('\n', row) - row + 1);
  });
  EXPECT_NE(e.find("results.csv:4: case 0: a second row for this case (the first is on line 2)"),
            std::string::npos)
      << e;
  e = resumeErrorAfter("resume_unplanned", [](const std::string& text) {
    size_t row = text.find('\n') + 1;
    return text.substr(0, row) + "7" + text.substr(text.find(',', row));  // case 0 becomes 7
  });
  EXPECT_NE(e.find("results.csv: holds a row for case 7, which is not in the plan"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("cases.csv, 2 cases"), std::string::npos) << e;
}

namespace {

// A force element that turns NaN at a given time: a diverged law, as a stand-in for any element.
class NanForceAfter : public ForceElement {
 public:
  NanForceAfter(int body, double t) : ForceElement("test.nan_spring"), body_(body), t_(t) {}
  EnergyReport apply(RigidSystem& sys, double*, const StepContext& ctx) const override {
    const double f = ctx.t >= t_ ? std::nan("") : 1.0;
    sys.addForceAtPoint(body_, Vec3(f, 0, 0), sys.pointWorld(body_, Vec3::Zero()));
    return {};
  }

 private:
  int body_;
  double t_;
};

std::unique_ptr<Model> oneBody() {
  auto m = std::make_unique<Model>();
  m->name = "one body";
  m->endTime = 0.01;
  m->timeStep = 1e-4;
  m->outputInterval = 1e-3;
  BodySpec b;
  b.name = "block";
  b.inertia.mass = 1.0;
  b.inertia.I_Com = Mat3::Identity() * 1e-3;
  m->bodies.push_back(b);
  return m;
}

}  // namespace

// Before ODE sees it (its dNormalize4 would abort): the run stops, naming the element and time.
TEST(InputValidation, ANanForceStopsTheRunNamingTheElement) {
  auto m = oneBody();
  m->elements.push_back(std::make_unique<NanForceAfter>(0, 5e-3));
  Simulation sim(*m);
  try {
    sim.run();
    FAIL() << "ran through a NaN force";
  } catch (const DivergenceError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("element test.nan_spring put a NaN, infinite or larger than 1e12 N"),
              std::string::npos)
        << w;
    EXPECT_NE(w.find("on body block"), std::string::npos) << w;
    EXPECT_NEAR(e.time(), 5e-3, 1e-9);
  }
}

TEST(InputValidation, ANanInitialPoseIsADivergenceAtTheStartNamingTheBody) {
  auto m = oneBody();
  m->bodies[0].p_WB.y() = std::nan("");
  try {
    Simulation sim(*m);
    FAIL() << "built a NaN pose";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("body block: its pose became NaN or infinite in the "
                                         "initial state"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.time(), 0.0);
  }
}
