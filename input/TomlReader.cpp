#include "input/TomlReader.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "core/Error.h"

namespace legsim {

toml::table parseTomlText(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(file + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
}
namespace {

std::string lineOf(const toml::node* n) {
  if (!n || !n->source().begin) return "";
  return ":" + std::to_string(n->source().begin.line);
}

std::string describeNode(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](const auto& v) {
    if constexpr (toml::is_string<decltype(v)>)
      os << '"' << v.get() << '"';
    else if constexpr (toml::is_table<decltype(v)>)
      os << "a table";
    else if constexpr (toml::is_array<decltype(v)>)
      os << "an array";
    else
      os << v;
  });
  return os.str();
}

}  // namespace

TomlReader::TomlReader(const toml::table& t, std::string file, std::string path)
    : table_(&t), file_(std::move(file)), path_(std::move(path)) {}

bool TomlReader::has(const std::string& key) const { return table_->contains(key); }

bool TomlReader::isTable(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n && n->is_table();
}

const toml::node* TomlReader::node(const std::string& key) const {
  used_->insert(key);
  return table_->get(key);
}

void TomlReader::fail(const std::string& key, const std::string& message) const {
  const toml::node* n = table_->get(key);
  throw InputError(file_ + lineOf(n ? n : table_) + ": " + dotted(key) + ": " + message);
}

std::string TomlReader::requireString(const std::string& key, const std::string& expected) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "missing key: expected " + expected);
  if (!n->is_string()) fail(key, "expected " + expected + ", got " + describeNode(*n));
  return n->as_string()->get();
}

double TomlReader::quantity(const std::string& key, const Dimension& d) const {
  std::string text =
      requireString(key, d.describe() + " as a string such as \"1.5 " +
                             (d == dim::none ? std::string("") : std::string("<unit>")) + "\"");
  try {
    return parseQuantity(text, d);
  } catch (const std::invalid_argument& e) {
    fail(key, std::string(e.what()) + ", got \"" + text + "\"");
  }
}

double TomlReader::quantity(const std::string& key, const Dimension& d, double fallback) const {
  return has(key) ? quantity(key, d) : (used_->insert(key), fallback);
}

std::vector<double> TomlReader::list(const std::string& key, const Dimension& d) const {
  std::string text = requireString(key, "numbers followed by one unit, e.g. \"0 10 20 mm\"");
  std::istringstream in(text);
  std::vector<double> values;
  std::string token, unitText;
  while (in >> token) {
    try {
      size_t used = 0;
      values.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      unitText = token;
      std::string rest;
      if (in >> rest) fail(key, "expected the unit last, got \"" + text + "\"");
      break;
    }
  }
  if (values.empty()) fail(key, "expected at least one number, got \"" + text + "\"");
  double factor = 1.0;
  if (unitText.empty()) {
    if (!(d == dim::none))
      fail(key, "missing unit: expected " + d.describe() + ", got \"" + text + "\"");
  } else {
    try {
      Unit u = parseUnit(unitText);
      if (!(u.dimension == d))
        throw std::invalid_argument("wrong unit '" + unitText + "': expected " + d.describe());
      factor = u.toSI;
    } catch (const std::invalid_argument& e) {
      fail(key, std::string(e.what()) + ", got \"" + text + "\"");
    }
  }
  for (double& v : values) {
    try {
      v = finiteQuantity(v * factor, d);
    } catch (const std::invalid_argument& e) {
      fail(key, std::string(e.what()) + ", got \"" + text + "\"");
    }
  }
  return values;
}

Vec3 TomlReader::vector(const std::string& key, const Dimension& d) const {
  std::vector<double> v = list(key, d);
  if (v.size() != 3) fail(key, "expected three components and a unit, e.g. \"0 -45 100 mm\"");
  return Vec3(v[0], v[1], v[2]);
}

Vec3 TomlReader::vector(const std::string& key, const Dimension& d, const Vec3& fallback) const {
  return has(key) ? vector(key, d) : (used_->insert(key), fallback);
}

Vec3 TomlReader::direction(const std::string& key) const {
  const Vec3 v = vector(key, dim::none);
  if (v.stableNorm() < 1e-9) fail(key, "must not be zero");
  return v.stableNormalized();
}

Vec3 TomlReader::direction(const std::string& key, const Vec3& fallback) const {
  return has(key) ? direction(key) : (used_->insert(key), fallback.normalized());
}

double TomlReader::number(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "missing key: expected a number");
  // TOML has nan and inf literals; no key of legsim means them.
  if (auto v = n->value<double>(); v && std::isfinite(*v)) return *v;
  fail(key, "expected a finite number, got " + describeNode(*n));
}

double TomlReader::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : (used_->insert(key), fallback);
}

int TomlReader::integer(const std::string& key, int fallback) const {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_integer()) fail(key, "expected an integer, got " + describeNode(*n));
  const int64_t v = n->as_integer()->get();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(key, "expected an integer that fits 32 bits, got " + describeNode(*n));
  return static_cast<int>(v);
}

int TomlReader::integer(const std::string& key, int fallback, int min, int max) const {
  const int v = integer(key, fallback);
  if (v < min || v > max)
    fail(key, "expected an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                  ", got " + std::to_string(v));
  return v;
}

bool TomlReader::boolean(const std::string& key, bool fallback) const {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false, got " + describeNode(*n));
  return n->as_boolean()->get();
}

std::string TomlReader::string(const std::string& key) const {
  return requireString(key, "a string");
}

std::string TomlReader::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : (used_->insert(key), fallback);
}

std::string TomlReader::choice(const std::string& key, const std::vector<std::string>& options,
                               const std::string& fallback) const {
  std::string all;
  for (const auto& o : options) all += (all.empty() ? "" : ", ") + ("\"" + o + "\"");
  std::string v = has(key) ? requireString(key, "one of " + all) : (used_->insert(key), fallback);
  for (const auto& o : options)
    if (v == o) return v;
  fail(key, "expected one of " + all + ", got \"" + v + "\"");
}

std::string TomlReader::choice(const std::string& key,
                               const std::vector<std::string>& options) const {
  if (!has(key)) {
    std::string all;
    for (const auto& o : options) all += (all.empty() ? "" : ", ") + ("\"" + o + "\"");
    fail(key, "missing key: expected one of " + all);
  }
  return choice(key, options, "");
}

TomlReader TomlReader::table(const std::string& key) const {
  auto t = optionalTable(key);
  if (!t) fail(key, "missing table [" + dotted(key) + "]");
  return *t;
}

std::optional<TomlReader> TomlReader::optionalTable(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "expected a table, got " + describeNode(*n));
  // Reading the same table twice shares its used-key set (as for arrays of tables below).
  for (const auto& c : *children_)
    if (c.path_ == dotted(key)) return c;
  children_->emplace_back(*n->as_table(), file_, dotted(key));
  return children_->back();
}

std::vector<TomlReader> TomlReader::arrayOfTables(const std::string& key) const {
  std::vector<TomlReader> out;
  const toml::node* n = node(key);
  if (!n) return out;
  if (!n->is_array_of_tables()) fail(key, "expected an array of tables [[" + dotted(key) + "]]");
  int i = 0;
  for (const auto& e : *n->as_array()) {
    std::string path = dotted(key) + "[" + std::to_string(i++) + "]";
    // Reading the same array twice must share the used-key sets, or finish() would report keys
    // that the other reading used.
    const TomlReader* known = nullptr;
    for (const auto& c : *children_)
      if (c.path_ == path) known = &c;
    if (!known) {
      children_->emplace_back(*e.as_table(), file_, path);
      known = &children_->back();
    }
    out.push_back(*known);
  }
  return out;
}

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, value] : *table_) k.emplace_back(key.str());
  return k;
}

void TomlReader::finish() const {
  for (const auto& [key, value] : *table_)
    if (!used_->count(std::string(key.str())))
      throw InputError(file_ + lineOf(&value) + ": " + dotted(std::string(key.str())) +
                       ": unknown key (see docs/scenario-format.md)");
  for (const auto& c : *children_) c.finish();
}

}  // namespace legsim
