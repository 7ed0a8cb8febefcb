// Regression on the Kajzer 20 km/h shear case: the channels that the test reports (impactor force,
// knee shear displacement and bending angle, ACL and MCL forces, tibial shear force) at every
// millisecond of the first 20 ms, against tests/regression/data/kajzer_shear_20kmh.csv.
// A change of the model that moves any of them beyond its tolerance fails here; if the change is
// intended, regenerate the reference with LEGSIM_UPDATE_REGRESSION=1 and say why in the commit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "input/CsvTable.h"
#include "support/ScenarioRun.h"

using legsim::Simulation;
using legsim::testing::ScenarioRun;

namespace {

struct Tolerance {
  const char* channel;
  double absolute;  // in the channel's SI unit
};

// Tolerances: about 2 % of each channel's peak, or the resolution a test rig reports (0.2 mm,
// 0.2 deg); the run is deterministic, so these only absorb compiler and libm differences.
constexpr Tolerance kChannels[] = {
    {"impactor.force", 70.0},                      // N (peak 3.5 kN)
    {"right.knee.shear_displacement", 0.2e-3},     // m
    {"right.knee.bending_angle", 0.2 * 0.017453},  // rad
    {"right.ACL.force", 50.0},                     // N (peak 2.4 kN)
    {"right.MCL.force", 20.0},                     // N (peak 0.9 kN)
    {"right.tibia.upper.shear_ml", 30.0},          // N
};
constexpr double kEvery = 1e-3, kUntil = 20e-3;
const std::string kReference =
    std::string(LEGSIM_SOURCE_DIR) + "/tests/regression/data/kajzer_shear_20kmh.csv";

std::vector<std::vector<double>> simulate() {
  ScenarioRun run("kajzer_shear_20kmh");
  std::vector<int> index;
  for (const auto& c : kChannels) index.push_back(run.channel(c.channel));
  std::vector<std::vector<double>> rows;
  double next = kEvery;
  run.run(kUntil + 1e-9, [&](const Simulation& s) {
    if (s.time() < next - 1e-9) return;
    std::vector<double> row{s.time()};
    for (int i : index) row.push_back(s.recorder().currentValues()[i]);
    rows.push_back(row);
    next += kEvery;
  });
  return rows;
}

TEST(Regression, KajzerShear20kmhChannels) {
  auto rows = simulate();
  if (const char* u = std::getenv("LEGSIM_UPDATE_REGRESSION"); u && std::string(u) == "1") {
    std::ofstream out(kReference);
    out << "# Regression reference of tests/regression/test_kajzer_shear_20kmh.cpp, SI units.\n"
        << "time";
    for (const auto& c : kChannels) out << "," << c.channel;
    out << "\n";
    out.precision(10);
    for (const auto& r : rows) {
      for (size_t j = 0; j < r.size(); ++j) out << (j ? "," : "") << r[j];
      out << "\n";
    }
    GTEST_SKIP() << "reference rewritten: " << kReference;
  }
  std::ifstream in(kReference);
  ASSERT_TRUE(in) << kReference;
  std::stringstream text;
  text << in.rdbuf();
  legsim::CsvTable table(text.str(), kReference);
  std::vector<std::vector<double>> ref;
  for (size_t r = 0; r < table.rows(); ++r) {
    std::vector<double> row{table.number(r, "time")};
    for (const auto& c : kChannels) row.push_back(table.number(r, c.channel));
    ref.push_back(row);
  }
  ASSERT_EQ(ref.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_NEAR(rows[i][0], ref[i][0], 1e-9);
    for (size_t j = 0; j < std::size(kChannels); ++j)
      EXPECT_NEAR(rows[i][j + 1], ref[i][j + 1], kChannels[j].absolute)
          << kChannels[j].channel << " at t = " << rows[i][0] << " s";
  }
}

}  // namespace
