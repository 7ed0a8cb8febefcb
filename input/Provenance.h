#pragma once
// The provenance of a run's outputs: which legsim built them, from which scenario text and with
// which overrides (docs/summary-format.md, `provenance` and `scenario.values_used`). Shared by the
// lower-limb run (injury/Summary.h) and the component tests (input/ComponentTest.h).
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/ScenarioSource.h"

namespace legsim {

// {legsim_version, build_type, scenario_file, scenario_sha256, overrides}.
nlohmann::json provenanceJson(const ScenarioSource& source);
// {key: the value the model read, as TOML text} for every overridden key.
nlohmann::json valuesUsedJson(const ScenarioSource& source);
// The first lines of run.log: the version, the scenario file and its hash, each override with
// the value used.
std::string provenanceLog(const ScenarioSource& source);

}  // namespace legsim
