#pragma once
// The fuzz target of issue 16 item 3 (docs/fuzzing.md): one scenario text through the whole input
// surface - the TOML reader, the checks, the model build - and, when it loads, a short run. Shared
// by the libFuzzer driver (LibFuzzerMain.cpp) and the seeded mutation driver (FuzzScenarios.cpp).
#include <string>

namespace legsim::fuzz {

// The legitimate ends of an input: refused by name (InputError), stopped by the divergence check
// (DivergenceError, exit 3 in the CLI), or run.
enum class Outcome { Refused, Diverged, Ran };

// Loads `text` as a scenario and runs it for at most kRunTime of simulated time and kMaxSteps
// steps. Returns the outcome; any other exception escapes to the driver as a finding, and a crash,
// abort or sanitizer report is one by itself.
Outcome runScenarioText(const std::string& text);

const char* outcomeName(Outcome o);

}  // namespace legsim::fuzz
