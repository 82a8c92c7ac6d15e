// Ticks per second of the full loop (physics + controller + telemetry at 100 Hz) against raw
// Bullet stepping of the same multibody, measured in the same run; the ratio and the real-time
// factor at 1 kHz are printed at the end (README, "Performance").

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <map>

#include "controllers/SlidingModeController.hpp"
#include "engine/Simulation.hpp"
#include "engine/Telemetry.hpp"
#include "engine/VehicleModel.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

using namespace slungsim;

Scenario abruptStop() {
  return ScenarioLoader::loadFile(std::string(SLUNGSIM_WORLDS_DIR) + "/abrupt-stop.yaml");
}

void RawBulletStep(benchmark::State& state) {
  const Scenario sc = abruptStop();
  VehicleModel model(sc.setup.vehicles[0].params, sc.setup.payload, sc.setup.sim.gravity_m_s2,
                     1e-3);
  model.setInitialState(sc.setup.vehicles[0].initial);
  const double hover = (0.7 * 9.81) / 4;
  for (auto _ : state) {
    model.applyRotorForces({hover, hover, hover, hover});
    model.step();
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(RawBulletStep)->MinTime(1.0);

/// What one stored SimSample costs: the struct and the blocks it holds on the heap (one vehicle,
/// one rod link).
double bytesPerStoredSample() {
  SimSample s;
  return static_cast<double>(sizeof(SimSample) + s.vehicles.capacity() * sizeof(VehicleSample) +
                             s.body.vehicles.capacity() * sizeof(VehicleKinematics) +
                             s.body.links.capacity() * sizeof(LinkKinematics) +
                             s.aero.vehicles.capacity() * sizeof(VehicleAero));
}

void FullLoop(benchmark::State& state) {
  // The abrupt-stop world (30 s, sliding-mode, 250 Hz control, 100 Hz telemetry), repeated.
  const Scenario sc = abruptStop();
  std::int64_t ticks = 0;
  for (auto _ : state) {
    const RunOutput out = runScenario(sc);
    ticks += out.result.ticks;
    benchmark::DoNotOptimize(out.metrics.alpha_peak_rad);
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["bytes_per_logged_sample"] = bytesPerStoredSample();
}
BENCHMARK(FullLoop)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void TelemetryCsv(benchmark::State& state) {
  const RunOutput out = runScenario(abruptStop());
  for (auto _ : state) benchmark::DoNotOptimize(out.telemetry.csv());
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * out.telemetry.samples().size()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(TelemetryCsv)->Unit(benchmark::kMillisecond);

/// Remembers each benchmark's ticks_per_s so main() can print the ratio.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ticks_per_s;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      auto it = r.counters.find("ticks_per_s");
      // Single runs, or the mean of --benchmark_repetitions.
      const bool use = r.run_type == Run::RT_Iteration ? !r.repetitions || r.repetitions == 1
                                                       : r.aggregate_name == "mean";
      if (it != r.counters.end() && use) ticks_per_s[r.run_name.function_name] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double raw = reporter.ticks_per_s["RawBulletStep"];
  const double full = reporter.ticks_per_s["FullLoop"];
  if (raw > 0 && full > 0) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(
        "\nraw Bullet stepping: %.0f ticks/s\nfull loop:           %.0f ticks/s\n"
        "full loop / raw Bullet = %.2f\nreal-time factor at 1 kHz physics = %.0fx\n"
        "peak RSS %.1f MiB\n",
        raw, full, full / raw, full / 1000.0, usage.ru_maxrss / 1024.0);
  }
  benchmark::Shutdown();
  return 0;
}
