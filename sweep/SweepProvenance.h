#pragma once
// A sweep's provenance, sweep.json in its output folder (docs/sweeps.md): the legsim that ran it,
// the sweep file and base scenario with their SHA-256, and every override applied to all cases
// ([fixed], then --set). Apart from results.csv, so that its columns, which --resume compares,
// stay those of the sweep; each resume is appended, and one by another legsim version is warned
// about on stderr.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "sweep/SweepSpec.h"

namespace legsim {

// sweep.json's object for this run of the sweep (schema legsim.sweep/1), without `resumed`.
nlohmann::json sweepProvenance(const SweepSpec& spec);

// A new sweep writes dir/sweep.json. A resume appends {legsim_version, sweep_sha256} to its
// `resumed` list and warns on stderr when the version or the sweep file's hash differs from the
// first run's (naming both), or when the folder has no sweep.json (a sweep from before it).
void recordSweepProvenance(const SweepSpec& spec, const std::string& dir, bool resume);

}  // namespace legsim
