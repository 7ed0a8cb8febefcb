#include "sweep/SweepSpec.h"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "core/Sha256.h"
#include "input/Embedded.h"
#include "input/InputFile.h"
#include "input/Scenario.h"
#include "input/TomlReader.h"
#include "sweep/SampleRanges.h"
#include "sweep/SweepReader.h"

namespace legsim {
namespace {

constexpr size_t kMaxCases = 10'000'000;  // a guard against a mistyped grid, not a physical limit

void readGrid(const SweepReader& r, const toml::table& grid, SweepSpec& s) {
  if (grid.empty())
    r.fail(&grid, "grid",
           "expected at least one key = [values], e.g. \"impactors[0].speed\" = "
           "[\"20 km/h\", \"40 km/h\"]");
  std::vector<std::vector<std::string>> values;
  size_t total = 1;
  for (const auto& [key, node] : inFileOrder(grid)) {
    const toml::node& v = *node;
    std::string path = "grid.\"" + key + "\"";
    checkKey(r, v, key);
    const auto& arr =
        nonEmptyArray(r, v, path, "an array of values, e.g. [\"20 km/h\", \"40 km/h\"]");
    s.keys.push_back(key);
    values.emplace_back();
    for (const auto& e : arr) values.back().push_back(valueText(r, e, path));
    total *= arr.size();
    if (total > kMaxCases)
      r.fail(&v, path, "the grid has more than " + std::to_string(kMaxCases) + " cases");
  }
  // Full factorial, the last key (in the file's order) varying fastest.
  for (size_t c = 0; c < total; ++c) {
    SweepCase sc;
    sc.index = static_cast<int>(c);
    sc.values.resize(values.size());
    size_t rest = c;
    for (size_t k = values.size(); k-- > 0;) {
      sc.values[k] = values[k][rest % values[k].size()];
      rest /= values[k].size();
    }
    s.cases.push_back(sc);
  }
}

void readList(const SweepReader& r, const toml::array& list, SweepSpec& s) {
  if (list.empty() || !list.is_array_of_tables())
    r.fail(&list, "cases", "expected an array of tables [[cases]], each with scenario keys");
  std::set<std::string> names;
  for (const auto& e : list)
    for (const auto& [key, v] : inFileOrder(*e.as_table()))
      if (key != "name" && std::find(s.keys.begin(), s.keys.end(), key) == s.keys.end()) {
        checkKey(r, *v, key);
        s.keys.push_back(key);
      }
  int index = 0;
  for (const auto& e : list) {
    const toml::table& t = *e.as_table();
    std::string path = "cases[" + std::to_string(index) + "]";
    SweepCase sc;
    sc.index = index++;
    sc.values.assign(s.keys.size(), "");
    if (const toml::node* n = t.get("name")) {
      if (!n->is_string() || n->as_string()->get().empty() ||
          n->as_string()->get().find_first_of("\n\r") != std::string::npos)
        r.fail(n, path + ".name", "expected a non-empty string on one line, got " + describe(*n));
      sc.name = n->as_string()->get();
      if (!names.insert(sc.name).second)
        r.fail(n, path + ".name", "\"" + sc.name + "\" names another case too");
    }
    for (size_t k = 0; k < s.keys.size(); ++k)
      if (const toml::node* n = t.get(s.keys[k]))
        sc.values[k] = valueText(r, *n, path + ".\"" + s.keys[k] + "\"");
    s.cases.push_back(sc);
  }
}

// The base scenario: a file (relative to the sweep file's folder) or a built-in name.
void readBase(const SweepReader& r, const toml::node& n, SweepSpec& s) {
  if (!n.is_string())
    r.fail(&n, "sweep.base", "expected a built-in scenario name or a path, got " + describe(n));
  s.base = n.as_string()->get();
  std::filesystem::path p = s.base;
  if (p.is_relative()) p = std::filesystem::path(r.file()).parent_path() / p;
  if (!std::filesystem::is_directory(p)) try {
      if (auto text = readInputFile(p.string(), "scenario file")) {
        s.baseFile = p.string(), s.baseText = *text;
        return;
      }
    } catch (const InputError& e) {
      r.fail(&n, "sweep.base", e.what());
    }
  for (const auto& b : builtinScenarios())
    if (b.name == s.base) {
      s.baseFile = b.path, s.baseText = embeddedFile(b.path);
      return;
    }
  r.fail(&n, "sweep.base",
         "expected a built-in scenario name (see `legsim list`) or a scenario file, got \"" +
             s.base + "\" (no such file: " + p.string() + ")");
}

void readSweepTable(const SweepReader& r, const toml::table& root, SweepSpec& s) {
  const toml::node* sweep = root.get("sweep");
  if (!sweep || !sweep->is_table())
    r.fail(sweep ? sweep : &root, "sweep",
           "missing table [sweep] with name and base (see docs/sweeps.md)");
  const toml::table& t = *sweep->as_table();
  r.onlyKeys(t, "sweep", {"name", "base"});
  const toml::node* name = t.get("name");
  if (!name || !name->is_string())
    r.fail(name ? name : sweep, "sweep.name",
           "expected the sweep's name as a string, got " +
               (name ? describe(*name) : std::string("nothing")));
  s.name = name->as_string()->get();
  if (!t.get("base")) r.fail(sweep, "sweep.base", "missing key: expected a scenario name or path");
  readBase(r, *t.get("base"), s);
}

}  // namespace

std::vector<std::string> SweepSpec::overrides(const SweepCase& c) const {
  std::vector<std::string> out = fixed;
  for (size_t k = 0; k < keys.size(); ++k)
    if (!c.values[k].empty()) out.push_back(keys[k] + "=" + c.values[k]);
  return out;
}

std::string plainValue(const std::string& text) {
  if (text.size() < 2 || text.front() != '"') return text;
  std::string out;
  for (size_t i = 1; i + 1 < text.size(); ++i) {
    if (text[i] == '\\' && i + 2 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

SweepSpec parseSweep(const std::string& text, const std::string& file,
                     const std::vector<std::string>& extraFixed) {
  SweepReader r(file);
  toml::table root = parseTomlText(text, file);
  r.onlyKeys(root, "", {"sweep", "fixed", "grid", "cases", "latin_hypercube"});
  SweepSpec s;
  s.file = file;
  s.fileSha256 = sha256Hex(text);
  readSweepTable(r, root, s);
  if (const toml::node* fixed = root.get("fixed")) {
    if (!fixed->is_table())
      r.fail(fixed, "fixed", "expected a table of \"key\" = value, got " + describe(*fixed));
    for (const auto& [key, v] : inFileOrder(*fixed->as_table())) {
      checkKey(r, *v, key);
      s.fixed.push_back(key + "=" + valueText(r, *v, "fixed.\"" + key + "\""));
    }
  }
  s.fixed.insert(s.fixed.end(), extraFixed.begin(), extraFixed.end());
  int methods = 0;
  for (const char* m : {"grid", "cases", "latin_hypercube"}) methods += root.contains(m);
  if (methods != 1)
    throw InputError(file +
                     ": expected exactly one of [grid], [[cases]] or [latin_hypercube], got " +
                     std::to_string(methods));
  if (const toml::node* g = root.get("grid")) {
    if (!g->is_table()) r.fail(g, "grid", "expected a table [grid], got " + describe(*g));
    s.method = "grid";
    readGrid(r, *g->as_table(), s);
  } else if (const toml::node* c = root.get("cases")) {
    if (!c->is_array()) r.fail(c, "cases", "expected [[cases]] tables, got " + describe(*c));
    s.method = "list";
    readList(r, *c->as_array(), s);
  } else {
    const toml::node* l = root.get("latin_hypercube");
    if (!l->is_table())
      r.fail(l, "latin_hypercube", "expected a table [latin_hypercube], got " + describe(*l));
    s.method = "latin_hypercube";
    readSample(r, *l->as_table(), s);
  }
  return s;
}

SweepSpec loadSweep(const std::string& path, const std::vector<std::string>& extraFixed) {
  const auto text = readInputFile(path, "sweep file");
  if (!text) throw InputError(path + ": cannot read the sweep file: no such file");
  return parseSweep(*text, path, extraFixed);
}

}  // namespace legsim
