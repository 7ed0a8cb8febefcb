// `legsim sweep` and `legsim merge` from the command line: exit codes, the output files, the
// refusal to overwrite, resume, a named error for a malformed sweep file; and the shipped example
// sweeps expand and their cases load.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "input/Scenario.h"
#include "support/Cli.h"
#include "support/SweepFiles.h"
#include "sweep/SweepSpec.h"

using namespace legsim;
using legsim::testing::freshDir;
using legsim::testing::legsimCli;
using legsim::testing::readFile;
using legsim::testing::shortSweep;
using legsim::testing::writeFile;

namespace {

size_t lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

}  // namespace

TEST(SweepCli, RunsResumesAndMerges) {
  auto dir = freshDir("sweep_cli");
  std::string file = writeFile(dir / "s.toml", shortSweep("[grid]\n\"impactors.0.speed\" = "
                                                          "[\"20 km/h\", \"30 km/h\"]\n"));
  std::string out = (dir / "out").string(), err = (dir / "err.txt").string();
  EXPECT_EQ(legsimCli("sweep " + file + " --out " + out + " --jobs 2 2> " + err), 0);
  EXPECT_EQ(lines(readFile(out + "/results.csv")), 3u);
  EXPECT_NE(readFile(err).find("sweep test: 2/2 cases (100 %), 0 failed"), std::string::npos)
      << readFile(err);
  EXPECT_EQ(lines(readFile(out + "/cases.csv")), 3u);
  EXPECT_EQ(legsimCli("sweep " + file + " --out " + out + " --quiet 2> " + err), 2);
  EXPECT_NE(readFile(err).find("exists already"), std::string::npos) << readFile(err);
  EXPECT_EQ(legsimCli("sweep " + file + " --out " + out + " --resume --quiet 2> /dev/null"), 0);
  std::string merged = (dir / "merged").string();
  EXPECT_EQ(legsimCli("merge " + out + " --out " + merged + " 2> /dev/null"), 0);
  EXPECT_EQ(readFile(merged + "/results.csv"), readFile(out + "/results.csv"));
  EXPECT_EQ(legsimCli("sweep " + file + " --out " + (dir / "s1").string() +
                      " --shard 1/2 --quiet 2> /dev/null"),
            0);
  EXPECT_EQ(legsimCli("merge " + (dir / "s1").string() + " --out " + merged + " 2> " + err), 4);
  EXPECT_NE(readFile(err).find("1 case(s) missing: 0"), std::string::npos) << readFile(err);
}

TEST(SweepCli, FailedCasesAndBadFiles) {
  auto dir = freshDir("sweep_cli_bad");
  std::string err = (dir / "err.txt").string();
  std::string failing = writeFile(
      dir / "f.toml", shortSweep("[grid]\n\"impactors.0.speed\" = [\"20 km/h\", \"-3 km/h\"]\n"));
  EXPECT_EQ(legsimCli("sweep " + failing + " --out " + (dir / "f").string() + " --quiet 2> " + err),
            3);
  EXPECT_NE(readFile(err).find("1 row(s) not completed"), std::string::npos) << readFile(err);
  std::string bad = writeFile(dir / "b.toml", shortSweep("[grid]\n\"impactors.0.speed\" = 3\n"));
  EXPECT_EQ(legsimCli("sweep " + bad + " --out " + (dir / "b").string() + " 2> " + err), 2);
  EXPECT_NE(readFile(err).find("b.toml:7: grid.\"impactors.0.speed\": expected an array of values"),
            std::string::npos)
      << readFile(err);
  EXPECT_FALSE(std::filesystem::exists(dir / "b"));
  // A [fixed] override the base rejects stops the sweep before any case (not one error row each).
  std::string badFixed =
      writeFile(dir / "x.toml",
                "[sweep]\nname = \"x\"\nbase = \"pedestrian_below_knee_passive\"\n[fixed]\n"
                "\"simulation.end_tim\" = \"5 ms\"\n[grid]\n\"model.flesh_scale\" = [1.0]\n");
  EXPECT_EQ(legsimCli("sweep " + badFixed + " --out " + (dir / "x").string() + " 2> " + err), 2);
  EXPECT_NE(readFile(err).find("simulation.end_tim: unknown key"), std::string::npos)
      << readFile(err);
}

TEST(SweepCli, ShippedExampleSweepsExpandAndLoad) {
  int files = 0;
  for (const auto& f :
       std::filesystem::directory_iterator(std::string(LEGSIM_SOURCE_DIR) + "/scenarios/sweeps")) {
    ++files;
    SweepSpec s = loadSweep(f.path().string());
    ASSERT_FALSE(s.cases.empty()) << f.path();
    for (const auto* c : {&s.cases.front(), &s.cases.back()})
      EXPECT_NO_THROW(loadScenario(s.baseText, s.baseFile, s.overrides(*c))) << f.path();
  }
  EXPECT_GE(files, 1);
  EXPECT_EQ(
      loadSweep(std::string(LEGSIM_SOURCE_DIR) + "/scenarios/sweeps/pedestrian_below_knee_lhs.toml")
          .cases.size(),
      1000u);
}

// `legsim run --convergence` (issue 22 item 3): the run, the same at half the step, and the
// outputs compared. Kajzer bending at 20 km/h converges (docs/convergence.md): exit 0, nothing
// flagged; so does the default scenario over its impact window (ADR 0021). Read over its whole
// 150 ms run (criteria.window = "run") its outputs move by up to 1.4 % (session 9; until ADR 0024
// the knee shear's whole-run peak moved by more than 5 %), so a 0.1 % tolerance flags some: exit 4.
TEST(RunCli, ConvergenceCheckComparesTheHalfStepRun) {
  auto dir = freshDir("run_convergence");
  const std::string out = (dir / "bending").string(), log = (dir / "log.txt").string();
  ASSERT_EQ(legsimCli("run kajzer_bending_20kmh --convergence --quiet --out " + out + " > " + log +
                      " 2>&1"),
            0)
      << readFile(log);
  const std::string report = readFile(out + "/convergence.json");
  EXPECT_NE(report.find("\"flagged\": 0"), std::string::npos) << report;
  EXPECT_NE(report.find("right.tibia.upper.tibia_index_revised"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/half_step/summary.json"));
  EXPECT_NE(readFile(out + "/run.log").find("step refinement (h against h/2"), std::string::npos);
  const std::string impact = (dir / "default").string();
  EXPECT_EQ(legsimCli("run --convergence --quiet --out " + impact + " > " + log + " 2>&1"), 0)
      << readFile(log);
  EXPECT_NE(readFile(impact + "/convergence.json").find("\"flagged\": 0"), std::string::npos);
  const std::string folded = (dir / "whole_run").string();
  EXPECT_EQ(legsimCli("run --convergence --tolerance 0.1 --quiet --set 'criteria.window=\"run\"' "
                      "--out " +
                      folded + " > " + log + " 2>&1"),
            4);
  EXPECT_NE(readFile(log).find("right.knee.shear_displacement"), std::string::npos);
  EXPECT_NE(readFile(log).find("<- moved"), std::string::npos) << readFile(log);
}

// Small faults of issue 22 item 4: a write that fails (a full disk: channels.csv on /dev/full)
// stops the run at the write, naming the file, as an error (exit 1), not an input error; `merge`
// refuses to write into one of its inputs; a rerun into a folder removes an earlier vtk/ series.
TEST(RunCli, AFailedWriteNamesTheFile) {
  auto dir = freshDir("run_full_disk");
  std::filesystem::create_symlink("/dev/full", dir / "channels.csv");
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(legsimCli("run --quiet --out " + dir.string() + " > " + log + " 2>&1"), 1);
  EXPECT_NE(readFile(log).find("channels.csv: write failed"), std::string::npos) << readFile(log);
  EXPECT_EQ(readFile(log).find("input error"), std::string::npos) << readFile(log);
}

TEST(RunCli, MergeRefusesToWriteIntoAnInput) {
  auto dir = freshDir("merge_into_input");
  std::string file = writeFile(dir / "s.toml", shortSweep("[grid]\n\"impactors.0.speed\" = "
                                                          "[\"20 km/h\"]\n"));
  const std::string out = (dir / "out").string(), err = (dir / "err.txt").string();
  ASSERT_EQ(legsimCli("sweep " + file + " --out " + out + " --quiet 2> /dev/null"), 0);
  const std::string before = readFile(out + "/results.csv");
  EXPECT_EQ(legsimCli("merge " + out + " --out " + out + "/ 2> " + err), 2);
  EXPECT_NE(readFile(err).find("is one of the inputs"), std::string::npos) << readFile(err);
  EXPECT_EQ(readFile(out + "/results.csv"), before);
}

TEST(RunCli, RerunRemovesAnEarlierVtkSeries) {
  auto dir = freshDir("rerun_vtk");
  std::filesystem::create_directories(dir / "vtk");
  writeFile(dir / "vtk" / "right.tibia_shaft.fe.pvd", "an earlier run's series\n");
  ASSERT_EQ(legsimCli("run kajzer_bending_20kmh --quiet --out " + dir.string() + " > /dev/null"),
            0);
  EXPECT_FALSE(std::filesystem::exists(dir / "vtk"));  // a rigid run writes no series
}
