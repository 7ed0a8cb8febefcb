#include "sweep/SweepOutput.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "sweep/SweepProvenance.h"

namespace legsim {

Shard parseShard(const std::string& text) {
  Shard s;
  size_t slash = text.find('/'), used1 = 0, used2 = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    s.index = std::stoi(text.substr(0, slash), &used1);
    s.count = std::stoi(text.substr(slash + 1), &used2);
  } catch (const std::exception&) {
    used1 = 0;
  }
  if (used1 != slash || used2 != text.size() - slash - 1 || used1 == 0 || s.count < 1 ||
      s.index < 0 || s.index >= s.count)
    throw InputError("--shard " + text + ": expected i/N with 0 <= i < N, e.g. --shard 0/4");
  return s;
}

std::string casePlan(const SweepSpec& spec) {
  std::string text = csvLine({"case", "name", "overrides"}) + "\n";
  for (const auto& c : spec.cases) {
    std::string all;
    for (const auto& o : spec.overrides(c)) all += (all.empty() ? "" : " ; ") + o;
    text += csvLine({std::to_string(c.index), c.name, all}) + "\n";
  }
  return text;
}

SweepOutput::SweepOutput(const SweepSpec& spec, const std::string& dir, bool resume, Shard shard)
    : spec_(spec), dir_(dir), shard_(shard) {
  std::string plan = casePlan(spec), planPath = dir + "/cases.csv";
  if (std::filesystem::exists(resultsPath()) && !resume)
    throw InputError(resultsPath() +
                     ": exists already: finish that sweep with --resume, or give another --out");
  std::filesystem::create_directories(dir);
  if (std::ifstream in(planPath); in && resume) {
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() != plan)
      throw InputError(planPath + ": the cases of the sweep being resumed differ from those of " +
                       spec.file + " (another sweep file, seed or --set): give another --out");
  } else {
    std::string tmp = planPath + ".tmp";
    std::ofstream(tmp, std::ios::binary | std::ios::trunc) << plan;
    std::filesystem::rename(tmp, planPath);
  }
  results_ = std::make_unique<ResultsFile>(resultsPath(), resultsHeader(spec));
  std::set<int> planned;
  for (const auto& c : spec.cases) planned.insert(c.index);
  for (int id : results_->done())
    if (!planned.count(id))
      throw InputError(resultsPath() + ": holds a row for case " + std::to_string(id) +
                       ", which is not in the plan (" + planPath + ", " +
                       std::to_string(spec.cases.size()) +
                       " cases): expected rows of planned cases only; give another --out");
  for (int id : results_->done())
    if (!shard_.holds(id))
      throw InputError(resultsPath() + ": holds case " + std::to_string(id) +
                       ", which is not in --shard " + std::to_string(shard_.index) + "/" +
                       std::to_string(shard_.count) + ": resume with the --shard that started it");
  for (size_t i = 0; i < spec.cases.size(); ++i) {
    if (!shard_.holds(spec.cases[i].index)) continue;
    ++shardSize_;
    if (!results_->done().count(spec.cases[i].index)) todo_.push_back(static_cast<int>(i));
  }
  recordSweepProvenance(spec, dir, resume);  // once the folder is known to be this sweep's
}

bool SweepOutput::finish() {
  ResultsTable t = readResults(resultsPath());
  auto ids = caseIds(t);
  size_t status = 2 + spec_.keys.size();  // resultsHeader: case, name, the keys, status
  failedRows_ = 0;
  for (const auto& r : t.rows) failedRows_ += r[status] != "completed";
  for (const auto& c : spec_.cases)
    if (shard_.holds(c.index) && !ids.count(c.index)) return false;
  results_.reset();
  writeSortedResults(std::move(t), resultsPath());
  return true;
}

}  // namespace legsim
