#include "input/Provenance.h"

#include <nlohmann/json.hpp>

#include "core/Version.h"

namespace legsim {

nlohmann::json provenanceJson(const ScenarioSource& source) {
  return {{"legsim_version", legsimVersion()},
          {"build_type", legsimBuildType()},
          {"scenario_file", source.file},
          {"scenario_sha256", source.sha256},
          {"overrides", source.overrides}};
}

nlohmann::json valuesUsedJson(const ScenarioSource& source) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : source.valuesUsed) out[key] = value;
  return out;
}

std::string provenanceLog(const ScenarioSource& source) {
  std::string log = std::string("legsim ") + legsimVersion() + " (" + legsimBuildType() +
                    ")\nscenario file " + source.file + ", sha256 " + source.sha256 + "\n";
  for (const auto& o : source.overrides) log += "override " + o + "\n";
  for (const auto& [key, value] : source.valuesUsed)
    log += "value used " + key + " = " + value + "\n";
  return log;
}

}  // namespace legsim
