#include "input/CsvTable.h"

#include <cmath>
#include <sstream>

#include "core/Error.h"

namespace legsim {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
}  // namespace

CsvTable::CsvTable(const std::string& text, std::string file) : file_(std::move(file)) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto cells = split(line);
    if (header_.empty()) {
      header_ = cells;
      continue;
    }
    if (cells.size() != header_.size())
      throw InputError(file_ + ":" + std::to_string(n) + ": expected " +
                       std::to_string(header_.size()) + " columns, found " +
                       std::to_string(cells.size()));
    rows_.push_back(std::move(cells));
    lines_.push_back(n);
  }
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

size_t CsvTable::index(const std::string& column) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw InputError(file_ + ": no column '" + column + "'");
}

const std::string& CsvTable::text(size_t row, const std::string& column) const {
  return rows_.at(row)[index(column)];
}

double CsvTable::number(size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  try {
    size_t used = 0;
    double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v)) return v;  // stod reads "nan" and "inf"
  } catch (const std::exception&) {
  }
  fail(row, column, "expected a finite number, found '" + s + "'");
}

void CsvTable::fail(size_t row, const std::string& column, const std::string& what) const {
  throw InputError(file_ + ":" + std::to_string(lines_.at(row)) + ": column " + column + ": " +
                   what);
}

}  // namespace legsim
