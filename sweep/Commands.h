#pragma once
// The `legsim sweep` and `legsim merge` commands (docs/sweeps.md). Exit codes: 0 every case
// completed; 3 the sweep finished but some rows are errors or divergences; 4 (merge) cases are
// missing. Input errors are thrown as InputError (exit code 2 in main).
#include <string>
#include <vector>

#include "sweep/SweepRunner.h"

namespace legsim {

// stepCheckTolerance > 0: every case is rerun at half its step (SweepSpec::stepCheckTolerance).
int sweepCommand(const std::string& sweepFile, const std::vector<std::string>& overrides,
                 const SweepOptions& options, bool mpi, double stepCheckTolerance = 0.0);
int mergeCommand(const std::vector<std::string>& dirs, const std::string& outDir);

}  // namespace legsim
