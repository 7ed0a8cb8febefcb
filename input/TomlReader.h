#pragma once
// Checked access to a TOML table: every value is read with its expected type and unit, every key
// that is read is marked, and finish() reports the first key that nobody read (unknown keys are
// errors). Every message names the file, the line, the dotted key and what was expected.
#include <toml++/toml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/Math.h"
#include "core/Units.h"

namespace legsim {

// Parses TOML text; a syntax error becomes an InputError "<file>:<line>: <what>".
toml::table parseTomlText(const std::string& text, const std::string& file);

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  bool isTable(const std::string& key) const;  // present and a table
  // Every number read is finite (NaN, inf and values that overflow in SI are refused here, so that
  // no range check downstream can miss them).
  // Quantities with units: "6.25 kg". Vectors: "0 -45 100 mm" (three numbers, then the unit).
  double quantity(const std::string& key, const Dimension& d) const;
  double quantity(const std::string& key, const Dimension& d, double fallback) const;
  Vec3 vector(const std::string& key, const Dimension& d) const;
  Vec3 vector(const std::string& key, const Dimension& d, const Vec3& fallback) const;
  // A direction: three numbers without a unit, of any length but zero, returned as a unit vector.
  // Normalised without overflow: "0 -1e308 0" is the unit y (its plain norm is inf; the zero
  // vector it gave made ODE abort in dxNormalize3, found by the fuzzer, docs/fuzzing.md).
  Vec3 direction(const std::string& key) const;
  Vec3 direction(const std::string& key, const Vec3& fallback) const;
  // A list of quantities with one unit: "0 10 20 40 mm".
  std::vector<double> list(const std::string& key, const Dimension& d) const;
  double number(const std::string& key, double fallback) const;  // dimensionless
  double number(const std::string& key) const;
  int integer(const std::string& key, int fallback) const;
  // An integer in [min, max]: a count that allocates or loops has an upper bound.
  int integer(const std::string& key, int fallback, int min, int max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& fallback) const;
  std::string choice(const std::string& key, const std::vector<std::string>& options) const;

  TomlReader table(const std::string& key) const;  // required sub-table
  std::optional<TomlReader> optionalTable(const std::string& key) const;
  std::vector<TomlReader> arrayOfTables(const std::string& key) const;  // [[key]], may be empty
  std::vector<std::string> keys() const;                                // keys of this table

  // Throws InputError for a value that is read but wrong: "<file>:<line>: <key>: <message>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // Throws InputError for the first key of this table (recursively) that was never read.
  void finish() const;
  const std::string& file() const { return file_; }
  std::string dotted(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

 private:
  const toml::node* node(const std::string& key) const;
  std::string requireString(const std::string& key, const std::string& expected) const;
  const toml::table* table_;
  std::string file_, path_;
  // Shared between copies of a reader, so a key read through any copy counts as read.
  std::shared_ptr<std::set<std::string>> used_ = std::make_shared<std::set<std::string>>();
  std::shared_ptr<std::vector<TomlReader>> children_ = std::make_shared<std::vector<TomlReader>>();
};

}  // namespace legsim
