#pragma once
// summary.json (schema in docs/summary-format.md) and the short injury table printed at the end of
// `legsim run`.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/Simulation.h"
#include "injury/Criteria.h"

namespace legsim {

struct RunStatus {
  bool completed = true;  // false when the run diverged or failed
  std::string message;    // why it stopped early
  double wallSeconds = 0.0;
};

// The summary of a run (schema legsim.summary/1, docs/summary-format.md). `criteria` come from
// evaluateRunCriteria on the run's recorder, evaluated once for every output. Criteria, headline
// and peaks are those of the evaluation window; the whole run's stand beside them.
nlohmann::json summaryJson(const Simulation& sim, const RunStatus& status,
                           const RunCriteria& criteria);
// Writes summaryJson to `path`; throws std::runtime_error naming the file when it cannot be
// written (also when the write itself fails, a full disk).
void writeSummary(const Simulation& sim, const RunStatus& status, const RunCriteria& criteria,
                  const std::string& path);
// The evaluation window, headline measures, ligament failures, main criteria and energy balance
// as a short table.
std::string summaryTable(const Simulation& sim, const RunStatus& status,
                         const RunCriteria& criteria);

}  // namespace legsim
