#pragma once
// Where a Model came from, for the provenance of its outputs (summary.json `provenance` and
// `scenario.values_used`, run.log, report.html; docs/summary-format.md).
#include <string>
#include <utility>
#include <vector>

namespace legsim {

struct ScenarioSource {
  std::string file;                    // the path read, or "builtin:<name>" for a built-in scenario
  std::string sha256;                  // of the scenario text as read, before any override (hex)
  std::vector<std::string> overrides;  // "key=value" as given (--set, a sweep's [fixed] and case)
  // Each overridden key (as a path, "impactors[0].speed") with the value the model read there as
  // TOML text, in the order first overridden; a key set twice shows its last value.
  std::vector<std::pair<std::string, std::string>> valuesUsed;
};

}  // namespace legsim
