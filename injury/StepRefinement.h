#pragma once
// The outputs a user reads from a run's summary, and the step-refinement check of
// `legsim run --convergence` (issue 22 item 3): a run and the same at half the time step, each
// output compared, those that moved by more than a tolerance flagged (terminal, run.log,
// <out>/convergence.json). tests/validation/test_step_convergence.cpp reads the same outputs.
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace legsim {

struct UserOutput {
  double value = 0.0;
  std::string unit;  // SI, as summary.json gives it
};

// From a summary (injury/Summary.h, summaryJson): every criterion, each headline channel's
// signed extreme, the peak of every ACL, PCL, MCL and LCL force, and the first ligament failure
// time ("first ligament failure", s) when a fibre failed.
std::map<std::string, UserOutput> userOutputs(const nlohmann::json& summary);

// One output of a run at step h against the same at h/2. An output present in one run only is
// flagged (its missing value is NaN).
struct OutputChange {
  std::string name, unit;
  double valueH = 0.0, valueHalf = 0.0;
  double change = 0.0;  // (h - h/2) / the larger magnitude of the two
  bool flag = false;    // |change| > tolerance, or present in one run only
};
std::vector<OutputChange> compareOutputs(const std::map<std::string, UserOutput>& h,
                                         const std::map<std::string, UserOutput>& half,
                                         double tolerance);

struct StepCheckResult {
  int compared = 0;  // outputs present in both runs
  int flagged = 0;   // of which moved by more than the tolerance, or present in one run only
};

// Compares <outDir>/summary.json with <halfDir>/summary.json; writes <outDir>/convergence.json
// and returns the counts; `table` gets the text table. Throws std::runtime_error naming the file
// when a summary cannot be read or the report cannot be written.
StepCheckResult compareStepRuns(const std::string& outDir, const std::string& halfDir,
                                double tolerance, std::string& table);

}  // namespace legsim
