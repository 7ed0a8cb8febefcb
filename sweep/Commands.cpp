#include "sweep/Commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/Error.h"
#include "input/Scenario.h"
#include "sweep/Merge.h"
#ifdef LEGSIM_MPI
#include "sweep/MpiSweep.h"
#endif

namespace legsim {
namespace {

// The base scenario with the fixed overrides must load: an error there is the sweep's, not a
// case's.
void checkBase(const SweepSpec& spec) {
  try {
    loadScenario(spec.baseText, spec.baseFile, spec.fixed);
  } catch (const InputError& e) {
    throw InputError(spec.file + ": sweep.base with [fixed] and --set: " + e.what());
  }
}

int report(const SweepSpec& spec, const SweepTally& t, const std::string& outDir) {
  std::fprintf(stderr,
               "sweep %s: %d case(s) in this shard, %d run now, %d already done; %d row(s) not "
               "completed; results in %s/results.csv\n",
               spec.name.c_str(), t.shardCases, t.ran, t.skipped, t.failedRows, outDir.c_str());
  return t.failedRows > 0 ? 3 : 0;
}

}  // namespace

int sweepCommand(const std::string& sweepFile, const std::vector<std::string>& overrides,
                 const SweepOptions& options, bool mpi, double stepCheckTolerance) {
  SweepSpec spec = loadSweep(sweepFile, overrides);
  spec.stepCheckTolerance = stepCheckTolerance;
  checkBase(spec);
#ifdef LEGSIM_MPI
  if (mpi) {
    SweepTally t;
    if (!runSweepMpi(spec, options, t)) return 0;  // not rank 0: rank 0 reports
    return report(spec, t, options.outDir);
  }
#else
  if (mpi) throw InputError("--mpi: this legsim was built without MPI (cmake -DLEGSIM_MPI=ON)");
#endif
  return report(spec, runSweep(spec, options), options.outDir);
}

int mergeCommand(const std::vector<std::string>& dirs, const std::string& outDir) {
  // Writing into one of the inputs would overwrite the rows being merged.
  namespace fs = std::filesystem;
  const fs::path out = fs::weakly_canonical(outDir);
  for (const auto& d : dirs)
    if (fs::weakly_canonical(d) == out)
      throw InputError("merge: --out " + outDir + " is one of the inputs (" + d +
                       "); merge into another directory");
  MergeTally t = mergeResults(dirs, outDir);
  std::fprintf(stderr, "merge: %d row(s) of %d case(s) in %s/results.csv", t.rows, t.cases,
               outDir.c_str());
  if (t.missing.empty()) {
    std::fprintf(stderr, "\n");
    return 0;
  }
  std::string ids;
  for (size_t i = 0; i < t.missing.size() && i < 20; ++i)
    ids += (i ? ", " : "") + std::to_string(t.missing[i]);
  std::fprintf(stderr, "; %zu case(s) missing: %s%s\n", t.missing.size(), ids.c_str(),
               t.missing.size() > 20 ? ", ..." : "");
  return 4;
}

}  // namespace legsim
