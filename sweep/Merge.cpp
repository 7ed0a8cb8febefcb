#include "sweep/Merge.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/Error.h"
#include "sweep/ResultsFile.h"

namespace legsim {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read (is it a sweep output folder?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Rows are the same case result when all but the last field (wall time) agree.
bool sameResult(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return std::equal(a.begin(), a.end() - 1, b.begin(), b.end() - 1);
}

}  // namespace

MergeTally mergeResults(const std::vector<std::string>& dirs, const std::string& outDir) {
  namespace fs = std::filesystem;
  if (dirs.empty()) throw InputError("merge: expected at least one sweep output folder");
  const std::string plan = readText(dirs.front() + "/cases.csv");
  ResultsTable merged;
  std::map<int, std::vector<std::string>> rows;
  for (const auto& dir : dirs) {
    if (readText(dir + "/cases.csv") != plan)
      throw InputError(dir + "/cases.csv: not the cases of " + dirs.front() +
                       "/cases.csv: merge the shards of one sweep only");
    ResultsTable t = readResults(dir + "/results.csv");
    if (merged.header.empty()) merged.header = t.header;
    if (t.header != merged.header)
      throw InputError(dir + "/results.csv: its columns differ from those of " + dirs.front() +
                       "/results.csv");
    for (auto& r : t.rows) {
      int id = std::stoi(r[0]);
      auto [it, added] = rows.emplace(id, r);
      if (!added && !sameResult(it->second, r))
        throw InputError(dir + "/results.csv: case " + r[0] +
                         ": a different result from the one in another folder");
    }
  }
  MergeTally tally;
  std::istringstream planLines(plan);
  std::vector<std::string> fields;
  std::string line;
  std::getline(planLines, line);  // header
  while (std::getline(planLines, line) && parseCsvLine(line, fields)) {
    ++tally.cases;
    if (!rows.count(std::stoi(fields[0]))) tally.missing.push_back(std::stoi(fields[0]));
  }
  for (auto& [id, r] : rows) merged.rows.push_back(std::move(r));
  tally.rows = static_cast<int>(merged.rows.size());
  std::filesystem::create_directories(outDir);
  std::ofstream(outDir + "/cases.csv", std::ios::binary | std::ios::trunc) << plan;
  // The first shard's provenance stands for the merged folder (each shard ran the same plan).
  if (const fs::path first = fs::path(dirs.front()) / "sweep.json"; fs::exists(first))
    fs::copy_file(first, fs::path(outDir) / "sweep.json", fs::copy_options::overwrite_existing);
  writeSortedResults(std::move(merged), outDir + "/results.csv");
  return tally;
}

}  // namespace legsim
