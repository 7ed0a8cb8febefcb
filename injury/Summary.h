#pragma once
// summary.json (schema in docs/summary-format.md) and the short injury table printed at the end of
// `legsim run`.
#include <string>

#include "core/Simulation.h"
#include "injury/Criteria.h"

namespace legsim {

struct RunStatus {
  bool completed = true;  // false when the run diverged or failed
  std::string message;    // why it stopped early
  double wallSeconds = 0.0;
};

// Writes summary.json; throws std::runtime_error when the file cannot be written.
// `criteria` come from evaluateCriteria on the run's recorder, evaluated once for both outputs.
void writeSummary(const Simulation& sim, const RunStatus& status,
                  const std::vector<Criterion>& criteria, const std::string& path);
// The headline measures, ligament failures, main criteria and energy balance as a short table.
std::string summaryTable(const Simulation& sim, const RunStatus& status,
                         const std::vector<Criterion>& criteria);

}  // namespace legsim
