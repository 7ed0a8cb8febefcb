#include "ScenarioFuzzTarget.h"

#include <algorithm>

#include "core/Error.h"
#include "core/Simulation.h"
#include "core/Substructure.h"
#include "input/Scenario.h"

namespace legsim::fuzz {

namespace {

// The run is capped here, not with an end_time override, so that a mutated end_time, time_step or
// output_interval still meets the checks of loadScenario. 2 ms [U: the first contact of most
// shipped scenarios; enough for every element, contact and muscle to be evaluated] and 100 steps
// (a mutated time step of a nanosecond must not turn one input into a hang). With FE
// substructures one step: the shipped ones switch in at the start or not within 2 ms, and a step
// with the FE subcycles costs up to 60 ms in Release and over 10 s under ASan (a tibia shaft).
constexpr double kRunTime = 2e-3;  // s
constexpr long kMaxSteps = 100;
constexpr long kMaxStepsWithFe = 1;

bool hasSubstructures(const Model& model) {
  return std::any_of(model.elements.begin(), model.elements.end(), [](const auto& e) {
    return dynamic_cast<const Substructure*>(e.get()) != nullptr;
  });
}

void runShort(const Model& model) {
  Simulation sim(model);
  const double end = std::min(model.endTime, kRunTime);
  const long maxSteps = hasSubstructures(model) ? kMaxStepsWithFe : kMaxSteps;
  while (sim.time() < end - 0.5 * model.timeStep && sim.steps() < maxSteps) sim.step();
}

}  // namespace

Outcome runScenarioText(const std::string& text) {
  try {
    const auto model = loadScenario(text, "fuzz.toml");
    runShort(*model);
  } catch (const InputError&) {
    return Outcome::Refused;
  } catch (const DivergenceError&) {
    return Outcome::Diverged;
  }
  return Outcome::Ran;
}

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Refused:
      return "refused";
    case Outcome::Diverged:
      return "diverged";
    case Outcome::Ran:
      return "ran";
  }
  return "?";
}

}  // namespace legsim::fuzz
