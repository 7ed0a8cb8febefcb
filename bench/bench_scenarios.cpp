// Whole-scenario timings (Google Benchmark): wall time per case and per simulated second of the
// passive standing-pedestrian case. Run: build/bench/legsim_bench (Release, one core).
#include <benchmark/benchmark.h>

#include "core/Simulation.h"
#include "input/Scenario.h"

namespace {

void runCase(benchmark::State& state, const char* scenario) {
  auto model = legsim::loadScenarioFile(scenario);
  for (auto _ : state) {
    legsim::Simulation sim(*model);
    sim.run();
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

void BM_ModelBuild(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(legsim::loadScenarioFile("pedestrian_below_knee_passive"));
}
BENCHMARK(BM_ModelBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
