// legsim: the command-line front end. `legsim run [SCENARIO]`, `legsim list`, `legsim rate`,
// `legsim export-mme`, `legsim sweep`, `legsim merge`, `legsim --help`, `legsim --version`.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "core/Error.h"
#include "core/RunProgress.h"
#include "core/Simulation.h"
#include "core/Units.h"
#include "core/Version.h"
#include "injury/Criteria.h"
#include "injury/CurveFile.h"
#include "injury/IsoMme.h"
#include "injury/ReferenceRating.h"
#include "injury/Report.h"
#include "injury/StepRefinement.h"
#include "injury/Summary.h"
#include "input/ComponentTest.h"
#include "input/Provenance.h"
#include "input/Scenario.h"
#include "substructures/FieldOutput.h"
#include "sweep/Commands.h"

namespace {

// A [component_test] scenario: one bone on its own (input/ComponentTest.h).
int runComponentTestScenario(const std::string& scenario, const std::string& outDir,
                             const std::vector<std::string>& overrides, bool quiet) {
  using namespace legsim;
  const ComponentTest test = loadComponentTest(scenario, overrides);
  const ThreePointBendingResult r = runComponentTest(test, outDir, quiet);
  std::printf("three-point bending, %s: peak force %.0f N (CFC %.0f) at %.1f mm, moment %.0f N*m, ",
              test.spec.profile.bone.c_str(), r.filteredPeakForce, test.spec.cfc,
              r.deflectionAtPeak * 1e3, r.peakMoment);
  if (r.fractured)
    std::printf("fracture at %.2f ms, %.1f mm from the load\n", r.firstErosionTime * 1e3,
                r.firstErosionOffset * 1e3);
  else
    std::printf("no fracture\n");
  std::printf("outputs in %s/ (channels.csv, summary.json, run.log%s)\n", outDir.c_str(),
              test.spec.vtkInterval > 0.0 ? ", VTK series" : "");
  return 0;
}

// What an earlier run into the same folder may have left that this run would not overwrite: a
// VTK series (an FE run) and a step check (`--convergence`). They are legsim's own, so they go.
void removeEarlierOutputs(const std::string& outDir) {
  for (const char* stale : {"vtk", "half_step", "convergence.json"})
    std::filesystem::remove_all(std::filesystem::path(outDir) / stale);
}

int runScenario(const std::string& scenario, const std::string& outDir,
                const std::vector<std::string>& overrides, bool quiet) {
  using namespace legsim;
  if (!scenario.empty() && isComponentTest(scenario))
    return runComponentTestScenario(scenario, outDir, overrides, quiet);
  auto model = loadScenarioFile(scenario.empty() ? kDefaultScenario : scenario, overrides);
  removeEarlierOutputs(outDir);
  std::filesystem::create_directories(outDir);
  std::ofstream log(outDir + "/run.log");
  log << provenanceLog(model->source);
  log << "scenario " << model->name << "\n" << model->description << "\n";
  log << "time step " << model->timeStep << " s, end time " << model->endTime << " s, bodies "
      << model->bodies.size() << ", force elements " << model->elements.size() << "\n";
  for (const auto& n : model->notes) log << "note: " << n << "\n";
  if (!model->notes.empty())
    std::cerr << "legsim: " << model->notes.size() << " model note(s) in " << outDir
              << "/run.log\n";
  Simulation sim(*model);
  sim.recorder().open(outDir + "/channels.csv");
  sim.recorder().keepHistory(criteriaChannels({"right.", "left."}));
  sim.recorder().keepHistory(referenceChannels(*model));
  RunStatus status;
  auto start = std::chrono::steady_clock::now();
  RunProgress progress(model->endTime, quiet);
  FieldOutput fields(sim, outDir);
  try {
    sim.run([&](double t) { progress.update(t); },
            [&](const Simulation& s) { fields.afterStep(s); });
  } catch (const DivergenceError& e) {
    status.completed = false;
    status.message = e.what();
  }
  progress.finish();
  status.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sim.recorder().close();
  auto criteria = evaluateRunCriteria(sim.recorder(), {"right.", "left."});
  writeSummary(sim, status, criteria, outDir + "/summary.json");
  writeReport(outDir, model->references);
  std::string table = summaryTable(sim, status, criteria);
  log << table;
  std::cout << table << "outputs in " << outDir
            << "/ (channels.csv, summary.json, report.html, run.log";
  for (const auto& f : fields.indexFiles()) std::cout << ", " << f;
  std::cout << ")\n";
  if (!status.completed) {
    std::cerr << "legsim: " << status.message << "; outputs up to then are kept in " << outDir
              << "\n";
    return 3;
  }
  return 0;
}

// `legsim run --convergence`: the run, then the same at half its step into <out>/half_step/, and
// the outputs compared (cli/StepCheck.h). Exit code: the run's; 4 when it completed but outputs
// moved by more than the tolerance.
int runWithStepCheck(const std::string& scenario, const std::string& outDir,
                     std::vector<std::string> overrides, bool quiet, double tolerance) {
  using namespace legsim;
  const std::string name = scenario.empty() ? kDefaultScenario : scenario;
  if (isComponentTest(name)) throw InputError("--convergence: " + name + " is a component test");
  const auto model = loadScenarioFile(name, overrides);
  const double h = model->timeStep;
  const int code = runScenario(scenario, outDir, overrides, quiet);
  const std::string halfDir = outDir + "/half_step";
  char step[64];
  std::snprintf(step, sizeof step, "simulation.time_step=\"%.9g ms\"", 0.5e3 * h);
  overrides.push_back(step);
  std::cout << "\nrerunning at half the step (" << 0.5e3 * h << " ms) into " << halfDir << "\n";
  const int halfCode = runScenario(scenario, halfDir, overrides, quiet);
  std::string table;
  const auto r = compareStepRuns(outDir, halfDir, tolerance, table);
  std::cout << "\n" << table << "written to " << outDir << "/convergence.json\n";
  std::ofstream(outDir + "/run.log", std::ios::app) << table;
  writeReport(outDir, model->references);  // again, with each criterion's change at h/2
  if (code != 0) return code;
  if (halfCode != 0) {
    std::cerr << "legsim: the half-step run ended with exit code " << halfCode << "\n";
    return halfCode;
  }
  return r.flagged > 0 ? 4 : 0;
}

// `legsim rate`: the ISO/TS 18571 rating of one channel against a reference curve.
int rateCommand(const std::string& channels, const std::string& channel,
                const std::string& reference, const std::string& from, const std::string& to,
                bool json) {
  using namespace legsim;
  auto time = [](const std::string& text, const char* option) {
    if (text.empty()) return std::nan("");
    try {
      return parseQuantity(text, dim::time);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string(option) + " '" + text + "': " + e.what());
    }
  };
  Iso18571Rating r =
      rateChannel(channels, channel, reference, time(from, "--from"), time(to, "--to"));
  if (json) {
    std::cout << ratingJson(r).dump(2) << "\n";
    return 0;
  }
  std::printf("ISO/TS 18571 rating of %s against %s, %.2f to %.2f ms (%d samples at 10 kHz)\n",
              channel.c_str(), reference.c_str(), r.from * 1e3, r.to * 1e3, r.samples);
  std::printf("  corridor  Z   %.4f\n  phase     E_P %.4f  (shift %+.2f ms)\n", r.corridor, r.phase,
              r.shift * 1e3);
  std::printf("  magnitude E_M %.4f  (error %.4f)\n  slope     E_S %.4f  (error %.4f)\n",
              r.magnitude, r.magnitudeError, r.slope, r.slopeError);
  std::printf("  rating    R   %.4f  %s\n", r.overall, r.grade.c_str());
  return 0;
}

// --convergence and --tolerance, shared by `run` and `sweep`.
struct StepCheckOptions {
  bool enabled = false;
  double percent = 5.0;
  double fraction() const { return enabled ? 0.01 * percent : 0.0; }
};

void addStepCheckOptions(CLI::App& command, StepCheckOptions& o, const std::string& what) {
  command.add_flag("--convergence", o.enabled, what);
  command.add_option("--tolerance", o.percent, "--convergence tolerance, % (default 5)")
      ->check(CLI::Range(0.001, 100.0));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"legsim: reduced-order multibody injury model of the human lower limb in impacts"};
  // --version: what built this legsim (core/Version.h), the same text every output records.
  app.set_version_flag("--version", std::string("legsim ") + legsim::legsimVersion());
  app.require_subcommand(1);
  std::string scenario, outDir = "out";
  std::vector<std::string> overrides;
  bool quiet = false;
  auto* run = app.add_subcommand(
      "run", "run a scenario (a TOML file or a built-in name; none: the default)");
  run->add_option("scenario", scenario, "scenario file or built-in scenario name");
  run->add_option("--out", outDir, "output directory (default: out)");
  run->add_option("--set", overrides,
                  "override a scenario key, e.g. --set impactors[0].speed=\"40 km/h\"");
  run->add_flag("--quiet", quiet, "no progress display");
  StepCheckOptions runCheck;
  addStepCheckOptions(*run, runCheck,
                      "run again at half the time step and report how each output moved "
                      "(exit code 4 when one moved by more than --tolerance)");
  auto* list = app.add_subcommand("list", "list the built-in scenarios");
  std::string channels, channel, reference, from, to;
  bool json = false;
  std::string mmeChannels, mmeOut, mmeTest = "LEGSIM";
  auto* mme = app.add_subcommand(
      "export-mme", "write a run's channels as ISO-MME channel files (docs/iso-mme.md)");
  mme->add_option("channels", mmeChannels, "channels.csv of a run")->required();
  mme->add_option("--out", mmeOut, "output directory")->required();
  mme->add_option("--test", mmeTest, "test name: the files' stem (default: LEGSIM)");
  auto* rate = app.add_subcommand(
      "rate", "ISO/TS 18571 rating of a channel against a reference curve (docs/iso18571.md)");
  rate->add_option("channels", channels, "channels.csv of a run")->required();
  rate->add_option("--channel", channel, "channel name, e.g. impactor.force")->required();
  rate->add_option("--reference", reference, "reference CSV: time and value columns with units")
      ->required();
  rate->add_option("--from", from, "start of the evaluation interval, e.g. \"2 ms\"");
  rate->add_option("--to", to, "end of the evaluation interval, e.g. \"40 ms\"");
  rate->add_flag("--json", json, "print the scores as JSON");
  std::string sweepFile, shard = "0/1";
  legsim::SweepOptions sweepOptions;
  sweepOptions.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool mpi = false;
  auto* sweep = app.add_subcommand("sweep", "run a sweep of cases (docs/sweeps.md)");
  sweep->add_option("sweep_file", sweepFile, "sweep file (TOML)")->required();
  sweep->add_option("--out", sweepOptions.outDir, "output directory (default: sweep_out)");
  sweep->add_option("--jobs", sweepOptions.jobs, "threads (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  sweep->add_flag("--resume", sweepOptions.resume, "finish the sweep already in --out");
  sweep->add_option("--shard", shard, "run only the cases with id % N == i (i/N)");
  sweep->add_option("--set", overrides, "override a scenario key for every case");
  sweep->add_flag("--mpi", mpi, "share the cases among MPI ranks (a LEGSIM_MPI build, mpirun)");
  sweep->add_flag("--quiet", quiet, "no progress display");
  StepCheckOptions sweepCheck;
  addStepCheckOptions(*sweep, sweepCheck,
                      "rerun every case at half its step and flag the outputs that moved "
                      "(results.csv step_check columns)");
  std::vector<std::string> mergeDirs;
  auto* merge = app.add_subcommand("merge", "merge the results of sweep shards into --out");
  merge->add_option("dirs", mergeDirs, "sweep output directories")->required();
  merge->add_option("--out", outDir, "output directory")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and succeeds; a usage error is an input error (exit code 2), like bad
    // scenarios.
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (list->parsed()) {
      for (const auto& s : legsim::builtinScenarios())
        std::printf("%-34s %s%s\n", s.name.c_str(), s.summary.c_str(),
                    s.name == legsim::kDefaultScenario ? " [default]" : "");
      return 0;
    }
    if (mme->parsed()) {
      int n = legsim::writeIsoMme(mmeChannels, mmeOut, mmeTest);
      std::printf("%d channels with ISO-MME codes written to %s/\n", n, mmeOut.c_str());
      return 0;
    }
    if (rate->parsed()) return rateCommand(channels, channel, reference, from, to, json);
    if (sweep->parsed()) {
      sweepOptions.shard = legsim::parseShard(shard);
      sweepOptions.quiet = quiet;
      return legsim::sweepCommand(sweepFile, overrides, sweepOptions, mpi, sweepCheck.fraction());
    }
    if (merge->parsed()) return legsim::mergeCommand(mergeDirs, outDir);
    if (runCheck.enabled)
      return runWithStepCheck(scenario, outDir, overrides, quiet, runCheck.fraction());
    return runScenario(scenario, outDir, overrides, quiet);
  } catch (const legsim::InputError& e) {
    std::cerr << "legsim: input error: " << e.what() << "\n";
    return 2;
  } catch (const legsim::DivergenceError& e) {  // at the start, before any output
    std::cerr << "legsim: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "legsim: error: " << e.what() << "\n";
    return 1;
  }
}
