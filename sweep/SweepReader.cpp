#include "sweep/SweepReader.h"

#include <algorithm>
#include <sstream>

#include "core/Error.h"

namespace legsim {

void SweepReader::fail(const toml::node* at, const std::string& key,
                       const std::string& message) const {
  std::string line = at && at->source().begin ? ":" + std::to_string(at->source().begin.line) : "";
  throw InputError(file_ + line + ": " + key + ": " + message);
}

void SweepReader::onlyKeys(const toml::table& t, const std::string& path,
                           const std::set<std::string>& known) const {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str()))) {
      std::string all;
      for (const auto& n : known) all += (all.empty() ? "" : ", ") + n;
      fail(&v, path + (path.empty() ? "" : ".") + std::string(k.str()),
           "unknown key; expected one of: " + all + " (see docs/sweeps.md)");
    }
}

std::vector<std::pair<std::string, const toml::node*>> inFileOrder(const toml::table& t) {
  std::vector<std::pair<std::string, const toml::node*>> out;
  for (const auto& [k, v] : t) out.emplace_back(std::string(k.str()), &v);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const auto &pa = a.second->source().begin, &pb = b.second->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return out;
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  if (n.is_table())
    os << "a table";
  else if (n.is_array())
    os << "an array";
  else
    n.visit([&os](const auto& v) {
      if constexpr (toml::is_string<decltype(v)>)
        os << '"' << v.get() << '"';
      else if constexpr (!toml::is_table<decltype(v)> && !toml::is_array<decltype(v)>)
        os << v;
    });
  return os.str();
}

std::string valueText(const SweepReader& r, const toml::node& n, const std::string& key) {
  if (auto s = n.as_string()) {
    // One line per case in cases.csv and results.csv (ResultsFile.h).
    if (s->get().find_first_of("\n\r") != std::string::npos)
      r.fail(&n, key, "expected a value on one line, got a line break");
    return quoted(s->get());
  }
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) return formatFloat(f->get());
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  r.fail(&n, key,
         "expected a scenario value (a string such as \"20 km/h\", a number or a boolean), got " +
             describe(n));
}

void checkKey(const SweepReader& r, const toml::node& at, const std::string& key) {
  if (key.empty() || key.find('=') != std::string::npos || key.front() == '.' || key.back() == '.')
    r.fail(&at, key, "expected a dotted scenario key in quotes, e.g. \"impactors[0].speed\"");
}

const toml::array& nonEmptyArray(const SweepReader& r, const toml::node& n, const std::string& key,
                                 const std::string& expected) {
  if (!n.is_array() || n.as_array()->empty())
    r.fail(&n, key, "expected " + expected + ", got " + describe(n));
  return *n.as_array();
}

}  // namespace legsim
