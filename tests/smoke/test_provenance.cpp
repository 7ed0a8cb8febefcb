// Provenance of every output (issue 16 item 7): `legsim --version`; summary.json, run.log and
// report.html name the legsim version, the scenario and its SHA-256, the overrides as given and
// the value each overridden key had in the run; a sweep's sweep.json does the same, and a resume by
// another legsim version warns with both versions.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Sha256.h"
#include "core/Version.h"
#include "input/Embedded.h"
#include "input/Scenario.h"
#include "support/Cli.h"
#include "support/SweepFiles.h"

using namespace legsim;
using namespace legsim::testing;  // legsimCli, freshDir, readFile, writeFile, shortSweep

namespace {

nlohmann::json readJson(const std::filesystem::path& path) {
  return nlohmann::json::parse(readFile(path));
}

}  // namespace

TEST(Provenance, VersionIsGitDescribeOnOneLine) {
  auto dir = freshDir("version");
  ASSERT_EQ(legsimCli("--version > " + (dir / "v.txt").string()), 0);
  const std::string version = legsimVersion();
  EXPECT_FALSE(version.empty());
  EXPECT_EQ(version.find('\n'), std::string::npos);
  EXPECT_EQ(readFile(dir / "v.txt"), "legsim " + version + "\n");
}

TEST(Provenance, SummaryShowsTheScenarioHashAndTheValuesUsed) {
  auto dir = freshDir("provenance_run");
  const std::string speed = "impactors[0].speed=\"40 km/h\"", end = "simulation.end_time=\"2 ms\"";
  ASSERT_EQ(legsimCli("run " + std::string(kDefaultScenario) + " --quiet --out " + dir.string() +
                      " --set '" + speed + "' --set '" + end + "' > /dev/null"),
            0);
  const auto s = readJson(dir / "summary.json");
  const auto& p = s["provenance"];
  EXPECT_EQ(p["legsim_version"], legsimVersion());
  EXPECT_EQ(p["build_type"], legsimBuildType());
  EXPECT_EQ(p["scenario_file"], "builtin:" + std::string(kDefaultScenario));
  EXPECT_EQ(p["scenario_sha256"],
            sha256Hex(embeddedFile("scenarios/" + std::string(kDefaultScenario) + ".toml")));
  EXPECT_EQ(p["overrides"], (nlohmann::json{speed, end}));
  EXPECT_EQ(s["scenario"]["values_used"]["impactors[0].speed"], "\"40 km/h\"");
  EXPECT_EQ(s["scenario"]["values_used"]["simulation.end_time"], "\"2 ms\"");
  const std::string report = readFile(dir / "report.html");
  EXPECT_NE(report.find("legsim " + std::string(legsimVersion())), std::string::npos);
  EXPECT_NE(report.find("Description as written"), std::string::npos);
  EXPECT_NE(report.find("impactors[0].speed = \"40 km/h\""), std::string::npos);
  const std::string log = readFile(dir / "run.log");
  EXPECT_EQ(log.rfind("legsim " + std::string(legsimVersion()), 0), 0u) << log;
  EXPECT_NE(log.find("override " + speed), std::string::npos) << log;
}

TEST(Provenance, AScenarioFileIsNamedAndHashedAsRead) {
  auto dir = freshDir("provenance_file");
  const std::string text = embeddedFile("scenarios/" + std::string(kDefaultScenario) + ".toml");
  const std::string file = writeFile(dir / "s.toml", text);
  // The dotted index form names the same key as the bracket form; the last value wins.
  auto model = loadScenarioFile(
      file, {"impactors.0.speed=\"30 km/h\"", "impactors[0].speed=\"40 km/h\"", "model.legs=both"});
  EXPECT_EQ(model->source.file, file);
  EXPECT_EQ(model->source.sha256, sha256Hex(text));
  ASSERT_EQ(model->source.valuesUsed.size(), 2u);
  EXPECT_EQ(model->source.valuesUsed[0],
            (std::pair<std::string, std::string>{"impactors[0].speed", "\"40 km/h\""}));
  EXPECT_EQ(model->source.valuesUsed[1],
            (std::pair<std::string, std::string>{"model.legs", "\"both\""}));
}

TEST(Provenance, SweepRecordsItsFilesAndOverridesAndWarnsOnAnotherVersion) {
  auto dir = freshDir("provenance_sweep");
  const std::string text = shortSweep("[grid]\n\"impactors.0.speed\" = [\"20 km/h\"]\n");
  const std::string file = writeFile(dir / "s.toml", text);
  const std::string out = (dir / "out").string(), err = (dir / "err.txt").string();
  ASSERT_EQ(legsimCli("sweep " + file + " --out " + out +
                      " --quiet --set 'impactors[0].mass=\"25 kg\"' 2> " + err),
            0)
      << readFile(err);
  const std::string header = readFile(out + "/results.csv").substr(0, 200);
  auto j = readJson(out + "/sweep.json");
  EXPECT_EQ(j["legsim_version"], legsimVersion());
  EXPECT_EQ(j["sweep_sha256"], sha256Hex(text));
  EXPECT_EQ(j["base_sha256"],
            sha256Hex(embeddedFile("scenarios/" + std::string(kDefaultScenario) + ".toml")));
  EXPECT_EQ(j["overrides"],
            (nlohmann::json{"simulation.end_time=\"5 ms\"", "impactors[0].mass=\"25 kg\""}));
  // As if an older legsim had started it: the resume warns with both versions.
  j["legsim_version"] = "v0.0-old";
  std::ofstream(out + "/sweep.json") << j.dump(2);
  ASSERT_EQ(legsimCli("sweep " + file + " --out " + out +
                      " --resume --quiet --set 'impactors[0].mass=\"25 kg\"' 2> " + err),
            0)
      << readFile(err);
  const std::string warning = readFile(err);
  EXPECT_NE(warning.find("started by legsim v0.0-old with legsim " + std::string(legsimVersion())),
            std::string::npos)
      << warning;
  j = readJson(out + "/sweep.json");
  EXPECT_EQ(j["legsim_version"], "v0.0-old");  // the first run's, with the resume appended
  ASSERT_EQ(j["resumed"].size(), 1u);
  EXPECT_EQ(j["resumed"][0]["legsim_version"], legsimVersion());
  EXPECT_EQ(readFile(out + "/results.csv").substr(0, 200), header);  // the columns stay
}
