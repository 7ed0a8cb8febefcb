#pragma once
// A sweep's output folder: cases.csv (the whole case plan: id, name and every override, the same
// for every shard), sweep.json (its provenance, SweepProvenance.h) and results.csv (the rows,
// ResultsFile.h). A new folder gets both; --resume
// checks that cases.csv is the plan of this sweep and carries on with the cases not yet in
// results.csv. When the shard is complete, results.csv is rewritten sorted by case id.
#include <memory>
#include <string>
#include <vector>

#include "sweep/CaseRunner.h"
#include "sweep/ResultsFile.h"
#include "sweep/SweepSpec.h"

namespace legsim {

struct Shard {
  int index = 0, count = 1;  // cases whose id % count == index
  bool holds(int caseId) const { return caseId % count == index; }
};
// Parses "i/N" (0 <= i < N). Throws InputError.
Shard parseShard(const std::string& text);

class SweepOutput {
 public:
  // Throws InputError for an existing results.csv without resume, or a resume of another sweep.
  SweepOutput(const SweepSpec& spec, const std::string& dir, bool resume, Shard shard);

  // The shard's cases that are not in results.csv yet, in case order (indices into spec.cases).
  const std::vector<int>& todo() const { return todo_; }
  int shardSize() const { return shardSize_; }
  int alreadyDone() const { return shardSize_ - static_cast<int>(todo_.size()); }
  void append(const CaseRow& row) { results_->append(row.fields); }
  // Sorts results.csv by case id when every case of the shard is in it; false when some are not.
  bool finish();
  int failedRows() const { return failedRows_; }  // rows not "completed", counted by finish()
  std::string resultsPath() const { return dir_ + "/results.csv"; }

 private:
  const SweepSpec& spec_;
  std::string dir_;
  Shard shard_;
  std::unique_ptr<ResultsFile> results_;
  std::vector<int> todo_;
  int shardSize_ = 0, failedRows_ = 0;
};

// cases.csv text: the plan (case, name, overrides joined by " ; ").
std::string casePlan(const SweepSpec& spec);

}  // namespace legsim
