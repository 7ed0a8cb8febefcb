#pragma once
// Scenario files (TOML, units stated in the file; docs/scenario-format.md) -> a Model ready to run.
#include <string>
#include <vector>

#include "core/Model.h"
#include "input/TomlReader.h"

namespace legsim {

// Parses the scenario text (file names the source in messages), applies "key=value" overrides
// (dotted keys, TOML values), validates everything and builds the Model. Throws InputError.
std::unique_ptr<Model> loadScenario(const std::string& text, const std::string& file,
                                    const std::vector<std::string>& overrides = {});

// Reads a scenario from a path on disk, or a built-in one by its name ("kajzer_shear_20kmh").
std::unique_ptr<Model> loadScenarioFile(const std::string& pathOrName,
                                        const std::vector<std::string>& overrides = {});

// The TOML of a scenario (a path on disk or a built-in name) with the overrides applied; `file`
// receives the name to use in messages, `source` (when given) its provenance. For readers of
// other scenario kinds (input/ComponentTest.h).
toml::table scenarioTable(const std::string& pathOrName, const std::vector<std::string>& overrides,
                          std::string& file, ScenarioSource* source = nullptr);

// Built-in scenarios: name and the first line of their header comment.
struct ScenarioInfo {
  std::string name, summary, path;
};
std::vector<ScenarioInfo> builtinScenarios();
constexpr const char* kDefaultScenario = "pedestrian_below_knee_passive";

}  // namespace legsim
