#pragma once
// The InputError message of loading a scenario text (as "test.toml") with overrides; "" when it
// loads. For the bad-input tests.
#include <string>
#include <vector>

#include "core/Error.h"
#include "input/Scenario.h"

namespace legsim::testing {

inline std::string scenarioErrorOf(const std::string& text,
                                   const std::vector<std::string>& sets = {}) {
  try {
    loadScenario(text, "test.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace legsim::testing
