#pragma once
// A sweep file (TOML, docs/sweeps.md) expanded into its cases: a base scenario, overrides fixed for
// every case, and one of a full-factorial grid, an explicit list of cases, or a seeded
// Latin-hypercube sample over key ranges. Each case is a list of scenario overrides.
#include <string>
#include <vector>

namespace legsim {

struct SweepCase {
  int index = 0;     // the case id: 0, 1, ... in expansion order
  std::string name;  // a [[cases]] name ("" for grid and sample cases)
  // One value per SweepSpec::keys entry as TOML text ("\"20 km/h\"", "1.5"); "" when a [[cases]]
  // entry leaves the key at the base scenario's value.
  std::vector<std::string> values;
};

struct SweepSpec {
  std::string file;        // the sweep file, for messages
  std::string fileSha256;  // of its text, for sweep.json (sweep/SweepProvenance.h)
  std::string name;        // [sweep] name
  std::string base;        // [sweep] base as written
  std::string baseFile;    // the base scenario's path (a file, or scenarios/<name>.toml built in)
  std::string baseText;    // its text, read once and shared by every case
  std::string method;      // "grid", "list" or "latin_hypercube"
  std::vector<std::string> fixed;  // "key=value" overrides applied to every case, first
  std::vector<std::string> keys;   // the varied keys, in column order
  std::vector<SweepCase> cases;
  // > 0 (`legsim sweep --convergence`): each case is rerun at half its step and its outputs
  // compared (injury/StepRefinement.h); results.csv gets the step_check columns. A fraction.
  double stepCheckTolerance = 0.0;

  // The overrides of one case: the fixed ones, then the case's own values.
  std::vector<std::string> overrides(const SweepCase& c) const;
};

// Parses sweep text; `file` names it in messages and its folder resolves a relative base path.
// `extraFixed` ("key=value", e.g. from `legsim sweep --set`) are added after [fixed]. Throws
// InputError naming the file, the key and the expected form.
SweepSpec parseSweep(const std::string& text, const std::string& file,
                     const std::vector<std::string>& extraFixed = {});
SweepSpec loadSweep(const std::string& path, const std::vector<std::string>& extraFixed = {});

// The text of a TOML value for a CSV cell: a string without its quotes, other values as written.
std::string plainValue(const std::string& tomlText);

}  // namespace legsim
