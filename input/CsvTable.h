#pragma once
// A comma-separated table with a header row and '#' comment lines (the data files in data/), with
// checked access: every error names the file, the line and the column.
#include <string>
#include <vector>

namespace legsim {

class CsvTable {
 public:
  // Parses text; `file` names the source in messages. Throws InputError on a ragged row.
  CsvTable(const std::string& text, std::string file);
  size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return header_; }
  bool hasColumn(const std::string& name) const;
  const std::string& text(size_t row, const std::string& column) const;
  double number(size_t row, const std::string& column) const;
  [[noreturn]] void fail(size_t row, const std::string& column, const std::string& what) const;

 private:
  size_t index(const std::string& column) const;
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;  // source line of each row
};

}  // namespace legsim
