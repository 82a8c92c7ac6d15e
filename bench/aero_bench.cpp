// Ticks per second of the outdoor world with every aerodynamic field on (mean wind with shear,
// three 1-cosine gusts, Dryden turbulence, body/rotor/mass/rod drag) vs all off, same run
// otherwise (issue 3). Counter "ticks_per_s" = simulated physics ticks per wall-clock second.

#include <benchmark/benchmark.h>

#include <string>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

using slungsim::Scenario;

Scenario outdoor(bool fields_on) {
  Scenario sc = slungsim::ScenarioLoader::loadFile(
      std::string(SLUNGSIM_WORLDS_DIR) + "/outdoor-sawtooth.yaml", {"duration_s=20"});
  if (!fields_on) sc.setup.aero = slungsim::AeroParams{};
  return sc;
}

void runTicks(benchmark::State& state, bool fields_on) {
  const Scenario sc = outdoor(fields_on);
  std::int64_t ticks = 0;
  for (auto _ : state) {
    auto sim = slungsim::buildSimulation(sc);
    const slungsim::RunResult r = sim->run();
    benchmark::DoNotOptimize(r.t_end_s);
    ticks += r.ticks;
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}

void BM_OutdoorAllFieldsOn(benchmark::State& state) {
  runTicks(state, true);
}
void BM_OutdoorAllFieldsOff(benchmark::State& state) {
  runTicks(state, false);
}

BENCHMARK(BM_OutdoorAllFieldsOn)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OutdoorAllFieldsOff)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
