// The sweep runner: rows identical for 1 and 2 threads, a failing case is a row and the sweep goes
// on, resume after a kill (a torn last row, missing cases) runs exactly the missing cases, shards
// merge into the whole sweep, and the results file reads back what was written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/Error.h"
#include "core/Simulation.h"
#include "injury/Criteria.h"
#include "input/Scenario.h"
#include "support/SweepFiles.h"
#include "sweep/Merge.h"
#include "sweep/ResultsFile.h"
#include "sweep/SweepRunner.h"

using namespace legsim;
using legsim::testing::freshDir;
using legsim::testing::readFile;
using legsim::testing::shortSweep;

namespace {

// Four cases of 5 ms each.
SweepSpec fourCases() {
  return parseSweep(shortSweep(R"([grid]
"impactors[0].speed" = ["20 km/h", "40 km/h"]
"impactors.0.aim_point" = ["0 -45 0 mm", "0 -100 0 mm"]
)"),
                    "four.toml");
}

SweepTally run(const SweepSpec& s, const std::filesystem::path& dir, int jobs, bool resume = false,
               Shard shard = {}) {
  SweepOptions o;
  o.outDir = dir.string();
  o.jobs = jobs;
  o.resume = resume;
  o.shard = shard;
  o.quiet = true;
  return runSweep(s, o);
}

// A number as the results file writes it (12 significant digits).
std::string csvNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return text;
}

// The rows without their last column (wall time).
std::vector<std::vector<std::string>> rowsWithoutWallTime(const std::filesystem::path& dir) {
  auto t = readResults((dir / "results.csv").string());
  for (auto& r : t.rows) r.pop_back();
  return t.rows;
}

}  // namespace

TEST(SweepResults, CsvLinesRoundTrip) {
  std::vector<std::string> fields = {"3", "", "0 -45 0 mm", "a, \"quoted\" message", "1.5"};
  std::vector<std::string> back;
  ASSERT_TRUE(parseCsvLine(csvLine(fields), back));
  EXPECT_EQ(back, fields);
  EXPECT_FALSE(parseCsvLine("3,\"torn mess", back));
}

TEST(SweepRunner, RowsAreTheSameForOneAndTwoThreads) {
  SweepSpec s = fourCases();
  auto one = freshDir("sweep_jobs1"), two = freshDir("sweep_jobs2");
  SweepTally t1 = run(s, one, 1), t2 = run(s, two, 2);
  EXPECT_EQ(t1.ran, 4);
  EXPECT_EQ(t2.ran, 4);
  EXPECT_EQ(t2.failedRows, 0);
  auto rows = rowsWithoutWallTime(one);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows, rowsWithoutWallTime(two));  // every digit, every column but the wall time
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rows[i][0], std::to_string(i));  // sorted by case id
  EXPECT_EQ(rows[3][2], "40 km/h");
  EXPECT_EQ(rows[3][3], "0 -100 0 mm");
  EXPECT_EQ(rows[3][4], "completed");
  // The faster impactor loads the leg more (impactor force column filled in).
  auto header = readResults((one / "results.csv").string()).header;
  auto col = std::find(header.begin(), header.end(), "impactor.force_peak [N]") - header.begin();
  EXPECT_GT(std::stod(rows[2][col]), std::stod(rows[0][col]));
  EXPECT_EQ(readFile(one / "cases.csv"), readFile(two / "cases.csv"));
}

TEST(SweepRunner, AFailingCaseIsARowAndTheSweepGoesOn) {
  SweepSpec s = parseSweep(shortSweep(R"(
[[cases]]
name = "bad_value"
"impactors[0].speed" = "fast"
[[cases]]
name = "diverges"
"simulation.energy_tolerance" = 1e-9
[[cases]]
name = "fine"
"impactors[0].speed" = "30 km/h"
)"),
                           "fail.toml");
  auto dir = freshDir("sweep_fail");
  SweepTally t = run(s, dir, 2);
  EXPECT_EQ(t.ran, 3);
  EXPECT_EQ(t.failedRows, 2);
  EXPECT_TRUE(t.complete);
  auto table = readResults((dir / "results.csv").string());
  ASSERT_EQ(table.rows.size(), 3u);
  const auto &bad = table.rows[0], &diverged = table.rows[1], &fine = table.rows[2];
  EXPECT_EQ(bad[1], "bad_value");
  EXPECT_EQ(bad[4], "error");
  EXPECT_NE(bad[5].find("impactors[0].speed: expected a speed"), std::string::npos) << bad[5];
  EXPECT_EQ(diverged[4], "diverged");
  EXPECT_NE(diverged[5].find("run diverged at t ="), std::string::npos) << diverged[5];
  EXPECT_EQ(fine[4], "completed");
  EXPECT_EQ(fine[5], "");
}

TEST(SweepRunner, ResumeAfterAKillRunsExactlyTheMissingCases) {
  SweepSpec s = fourCases();
  auto whole = freshDir("sweep_whole"), killed = freshDir("sweep_killed");
  run(s, whole, 1);
  // A kill: case 2 never written, case 3 torn in the middle of its row (rows in completion
  // order: 3 before 2 as two threads may leave them).
  std::string text = readFile(whole / "results.csv");
  std::vector<std::string> lines;
  for (size_t p = 0, e; (e = text.find('\n', p)) != std::string::npos; p = e + 1)
    lines.push_back(text.substr(p, e - p + 1));
  ASSERT_EQ(lines.size(), 5u);  // header and four rows
  legsim::testing::writeFile(killed / "results.csv",
                             lines[0] + lines[2] + lines[1] + lines[4].substr(0, 40));
  legsim::testing::writeFile(killed / "cases.csv", readFile(whole / "cases.csv"));
  SweepTally t = run(s, killed, 2, true);
  EXPECT_EQ(t.skipped, 2);
  EXPECT_EQ(t.ran, 2);  // cases 2 and 3, not 0 or 1 again
  EXPECT_TRUE(t.complete);
  EXPECT_EQ(rowsWithoutWallTime(killed), rowsWithoutWallTime(whole));
  // A second resume has nothing to do; a fresh run into the folder is refused.
  EXPECT_EQ(run(s, killed, 2, true).ran, 0);
  EXPECT_THROW(run(s, killed, 1), InputError);
}

TEST(SweepRunner, ResumeOfAnotherSweepIsRefused) {
  auto dir = freshDir("sweep_other");
  run(fourCases(), dir, 1);
  SweepSpec other =
      parseSweep(shortSweep("[grid]\n\"impactors[0].speed\" = [\"25 km/h\"]\n"), "other.toml");
  try {
    run(other, dir, 1, true);
    FAIL() << "resumed another sweep";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.csv: the cases of the sweep being resumed differ"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepRunner, ShardsMergeIntoTheWholeSweep) {
  SweepSpec s = fourCases();
  auto whole = freshDir("sweep_merge_whole"), a = freshDir("sweep_shard0"),
       b = freshDir("sweep_shard1"), merged = freshDir("sweep_merged");
  run(s, whole, 2);
  SweepTally ta = run(s, a, 1, false, parseShard("0/2"));
  EXPECT_EQ(ta.shardCases, 2);
  EXPECT_EQ(rowsWithoutWallTime(a)[1][0], "2");  // cases with id % 2 == 0
  MergeTally partial = mergeResults({a.string()}, merged.string());
  EXPECT_EQ(partial.missing, (std::vector<int>{1, 3}));
  run(s, b, 1, false, parseShard("1/2"));
  MergeTally m = mergeResults({b.string(), a.string(), a.string()}, merged.string());
  EXPECT_EQ(m.rows, 4);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(rowsWithoutWallTime(merged), rowsWithoutWallTime(whole));
  EXPECT_THROW(run(s, a, 1, true, parseShard("1/2")), InputError);  // not the shard that ran there
  EXPECT_THROW(parseShard("2/2"), InputError);
  EXPECT_THROW(parseShard("1"), InputError);
}

TEST(SweepRunner, ARowHoldsTheCriteriaAndPeaksOfTheSameRun) {
  SweepSpec s =
      parseSweep(shortSweep("[grid]\n\"impactors[0].speed\" = [\"40 km/h\"]\n"), "one.toml");
  CaseRow row = runCase(s, s.cases[0]);
  auto header = resultsHeader(s);
  ASSERT_EQ(row.fields.size(), header.size());
  auto cell = [&](const std::string& column) {
    auto it = std::find(header.begin(), header.end(), column);
    EXPECT_NE(it, header.end()) << column;
    return row.fields[it - header.begin()];
  };
  // The same case run directly, as `legsim run` does.
  auto model = loadScenario(s.baseText, s.baseFile, s.overrides(s.cases[0]));
  Simulation sim(*model);
  sim.recorder().keepHistory(criteriaChannels({"right.", "left."}));
  sim.run();
  int checked = 0;
  for (const auto& c : evaluateCriteria(sim.recorder(), {"right.", "left."})) {
    std::string column = c.name + " [" + c.unit + "]";
    if (std::find(header.begin(), header.end(), column) == header.end()) continue;  // AIS3 risk
    EXPECT_NEAR(std::stod(cell(column)), c.value, 1e-9 * std::abs(c.value)) << column;
    ++checked;
  }
  EXPECT_EQ(checked, 16);  // every criterion column of the right leg
  // A bone without an FE window has no eroded-element count (empty, not zero).
  EXPECT_EQ(cell("right.femur_shaft.fe.eroded_elements [1]"), "");
  EXPECT_EQ(cell("right.tibia_shaft.fe.eroded_elements [1]"), "");
  const ChannelRecorder& rec = sim.recorder();
  EXPECT_EQ(std::stod(cell("right.MCL.force_peak [N]")),
            std::stod(csvNumber(rec.peak(rec.find("right.MCL.force")).maxValue)));
  EXPECT_EQ(std::stod(cell("impactor.force_peak [N]")),
            std::stod(csvNumber(rec.peak(rec.find("impactor.force")).maxValue)));
  EXPECT_EQ(cell("left.tibia.upper.tibia_index_revised [1]"), "");  // no left leg in the model
  EXPECT_EQ(cell("simulated_time [s]"), "0.005");
}

// `legsim sweep --convergence` (issue 22 item 3): every case rerun at half its step, the outputs
// compared. The default scenario converges over its impact window (nothing past 5 %); read over
// the whole run its outputs move by up to 1.4 % (session 9), so at a 0.1 % tolerance some are
// flagged and named.
TEST(SweepRunner, StepCheckColumnsFlagTheOutputsThatMoved) {
  SweepSpec s = parseSweep(R"([sweep]
name = "check"
base = "pedestrian_below_knee_passive"
[grid]
"criteria.window" = ["impact", "run"]
)",
                           "check.toml");
  s.stepCheckTolerance = 0.05;
  auto header = resultsHeader(s);
  ASSERT_EQ(header.size(), resultsHeader(parseSweep(shortSweep("[grid]\n\"impactors[0].speed\" = "
                                                               "[\"40 km/h\"]\n"),
                                                    "one.toml"))
                                   .size() +
                               4);
  auto column = [&](const std::string& name) {
    auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return it - header.begin();
  };
  CaseRow impact = runCase(s, s.cases[0]);
  s.stepCheckTolerance = 0.001;
  CaseRow run = runCase(s, s.cases[1]);
  ASSERT_EQ(impact.fields.size(), header.size());
  EXPECT_GT(std::stoi(impact.fields[column("step_check.compared [1]")]), 40);
  EXPECT_EQ(impact.fields[column("step_check.flagged [1]")], "0");
  EXPECT_LE(std::stod(impact.fields[column("step_check.largest_change [1]")]), 0.05);
  EXPECT_EQ(impact.fields[column("step_check.moved")], "");
  EXPECT_GE(std::stoi(run.fields[column("step_check.flagged [1]")]), 1);
  const std::string moved = run.fields[column("step_check.moved")];
  EXPECT_EQ(std::count(moved.begin(), moved.end(), ';') + 1,
            std::stoi(run.fields[column("step_check.flagged [1]")]))
      << moved;
  EXPECT_NE(moved.find("right."), std::string::npos) << moved;
  // The impact window closed 10 ms after the first rupture; the whole run's is the run's end.
  EXPECT_LT(std::stod(impact.fields[column("evaluation_window.end [s]")]), 0.05);
  EXPECT_NEAR(std::stod(run.fields[column("evaluation_window.end [s]")]), 0.15, 1e-9);
}
