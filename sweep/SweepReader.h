#pragma once
// Checked reading of sweep files (SweepSpec.h): every message names the file, the line, the key and
// the expected form, as the scenario reader does.
#include <toml++/toml.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "input/TomlText.h"  // quoted, formatFloat

namespace legsim {

class SweepReader {
 public:
  explicit SweepReader(std::string file) : file_(std::move(file)) {}
  // Throws InputError "<file>:<line of at>: <key>: <message>".
  [[noreturn]] void fail(const toml::node* at, const std::string& key,
                         const std::string& message) const;
  // Every key of the table must be one of `known`.
  void onlyKeys(const toml::table& t, const std::string& path,
                const std::set<std::string>& known) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The entries of a table in the order the file lists them (toml++ keeps tables sorted by key).
std::vector<std::pair<std::string, const toml::node*>> inFileOrder(const toml::table& t);
std::string describe(const toml::node& n);  // for "got ..." in messages
// A scalar TOML value as override text; arrays and tables are not scenario values.
std::string valueText(const SweepReader& r, const toml::node& n, const std::string& key);
// Keys of a sweep table are scenario keys: dotted, written in quotes ("impactors[0].speed").
void checkKey(const SweepReader& r, const toml::node& at, const std::string& key);
const toml::array& nonEmptyArray(const SweepReader& r, const toml::node& n, const std::string& key,
                                 const std::string& expected);

}  // namespace legsim
