// Whole-scenario timings (Google Benchmark): wall time per case and per simulated second of the
// passive standing-pedestrian case. Run: build/bench/legsim_bench (Release, one core).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/Error.h"
#include "core/Simulation.h"
#include "input/Scenario.h"

namespace {

void runCase(benchmark::State& state, const char* scenario,
             const std::vector<std::string>& overrides = {}) {
  auto model = legsim::loadScenarioFile(scenario, overrides);
  for (auto _ : state) {
    legsim::Simulation sim(*model);
    try {
      sim.run();
    } catch (const legsim::DivergenceError& e) {  // a timing of a run that stopped is no timing
      state.SkipWithError(e.what());
      break;
    }
    benchmark::DoNotOptimize(sim.energy().kinetic);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(model->endTime, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps"] = static_cast<double>(std::lround(model->endTime / model->timeStep));
}

void BM_PedestrianBelowKnee(benchmark::State& s) { runCase(s, "pedestrian_below_knee_passive"); }
BENCHMARK(BM_PedestrianBelowKnee)->Unit(benchmark::kMillisecond)->MinTime(2.0);
void BM_PedestrianAtAnkle(benchmark::State& s) { runCase(s, "pedestrian_at_ankle_passive"); }
BENCHMARK(BM_PedestrianAtAnkle)->Unit(benchmark::kMillisecond)->MinTime(2.0);
void BM_KajzerShear20(benchmark::State& s) { runCase(s, "kajzer_shear_20kmh"); }
BENCHMARK(BM_KajzerShear20)->Unit(benchmark::kMillisecond)->MinTime(2.0);
// Both legs, pelvis and upper body on the seat with belts (400 ms, 4000 steps).
void BM_SeatedDriverRest(benchmark::State& s) { runCase(s, "seated_driver_sled_rest"); }
BENCHMARK(BM_SeatedDriverRest)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PedestrianBelowKneeS1(benchmark::State& s) { runCase(s, "pedestrian_below_knee_s1"); }
BENCHMARK(BM_PedestrianBelowKneeS1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The braking driver's frontal crashes (issue 7): 50 ms of settling and braking, then the 120 ms
// replay of the pulse and intrusions (set B with compliant tendons, 0.1 ms). Rigid: the six FE
// windows switched off. High fidelity (issue 7 item 7, target <= 5 min per core in Release): both
// femurs and tibias as FE meshes and both knees' ligament fibres over the 120 ms, one iteration.
const std::vector<std::string> kRigidFrontal = {
    "substructures[0].enabled=false", "substructures[1].enabled=false",
    "substructures[2].enabled=false", "substructures[3].enabled=false",
    "substructures[4].enabled=false", "substructures[5].enabled=false"};
void BM_FrontalA0Rigid(benchmark::State& s) {
  runCase(s, "frontal_A0_fwrb_50kmh_passive", kRigidFrontal);
}
BENCHMARK(BM_FrontalA0Rigid)->Unit(benchmark::kMillisecond)->MinTime(2.0);
void BM_FrontalC1Rigid(benchmark::State& s) {
  runCase(s, "frontal_C1_small_overlap_64kmh_braking", kRigidFrontal);
}
BENCHMARK(BM_FrontalC1Rigid)->Unit(benchmark::kMillisecond)->MinTime(2.0);
void BM_FrontalC1Fe(benchmark::State& s) { runCase(s, "frontal_C1_small_overlap_64kmh_braking"); }
BENCHMARK(BM_FrontalC1Fe)->Unit(benchmark::kSecond)->Iterations(1);

// All 80 Hill muscles of both legs (set A): path kinematics, the Hill laws and the forces on the
// bodies, per evaluation (one per step).
void BM_MusclesBothLegsPerStep(benchmark::State& state) {
  auto model = legsim::loadScenario(R"([simulation]
name = "muscles"
end_time = "1 ms"
time_step = "0.025 ms"
[model]
legs = "both"
[muscles]
set = "soni2006_set_a"
state = "S1"
)",
                                    "bench.toml");
  auto sys = legsim::makeInitialSystem(*model);
  std::vector<const legsim::ForceElement*> muscles;
  std::vector<std::vector<double>> history;
  for (const auto& e : model->elements)
    if (e->stateSize() == 1) {
      muscles.push_back(e.get());
      history.emplace_back(e->historySize());
      e->initHistory(*sys, history.back().data());
    }
  double a = 0.3;
  for (auto _ : state) {
    for (size_t i = 0; i < muscles.size(); ++i)
      benchmark::DoNotOptimize(
          muscles[i]->apply(*sys, history[i].data(), legsim::StepContext{0.0, 2.5e-5, &a}));
  }
  state.counters["muscles"] = static_cast<double>(muscles.size());
}
BENCHMARK(BM_MusclesBothLegsPerStep)->Unit(benchmark::kMicrosecond);

void BM_ModelBuild(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(legsim::loadScenarioFile("pedestrian_below_knee_passive"));
}
BENCHMARK(BM_ModelBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
