// Ticks per second of the full loop (physics + sliding-mode control at 250 Hz + telemetry at
// 100 Hz, the abrupt-stop world) by payload: the paper's rod (baseline), a chain of a 3 m line
// (0.03 kg line mass, 0.1 kg load) in 1, 2, 5, 10 and 20 links, and the inextensible cable of
// the same length and load. Each has a second baseline measured in the same run: raw stepping of
// the same multibody (VehicleModel::applyRotorForces + step, no controller, no telemetry), so the
// loop's overhead per link count is visible. items_per_second = ticks/s; a table of full loop,
// raw and their ratio (medians over --benchmark_repetitions) is printed at the end (README,
// "Performance"). The target: a 10-link chain >= 200 k ticks/s of the full loop.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/VehicleModel.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

using namespace slungsim;

constexpr int kRodLinks = 0;     // the benchmark argument of the rod
constexpr int kCableLinks = -1;  // ... and of the cable

std::string payloadName(int links) {
  if (links == kRodLinks) return "rod";
  if (links == kCableLinks) return "cable";
  return "chain" + std::to_string(links);
}

std::string payloadYaml(int links) {
  if (links == kRodLinks) return "";  // the world's own payload block
  if (links == kCableLinks) return "payload: {kind: cable, length_m: 3.0, mass_kg: 0.1}\n";
  return "payload: {kind: chain, links: " + std::to_string(links) +
         ", length_m: 3.0, line_mass_kg: 0.03, mass_kg: 0.1}\n";
}

/// The abrupt-stop world (30 s, sliding-mode, 250 Hz control, 100 Hz telemetry) with its payload
/// block replaced, read by the loader as a YAML world would be.
Scenario abruptStop(int links) {
  const std::string path = std::string(SLUNGSIM_WORLDS_DIR) + "/abrupt-stop.yaml";
  if (links == kRodLinks) return ScenarioLoader::loadFile(path);
  std::ifstream in(path);
  std::ostringstream yaml;
  std::string line;
  bool in_payload = false;
  while (std::getline(in, line)) {
    if (line.rfind("payload:", 0) == 0) {
      in_payload = true;
      yaml << payloadYaml(links);
      continue;
    }
    if (in_payload && (line.empty() || line[0] == ' ' || line[0] == '#')) continue;
    in_payload = false;  // the rod's initial alpha_rad is the line's initial direction
    yaml << line << "\n";
  }
  return ScenarioLoader::loadString(yaml.str(), "abrupt-stop (" + payloadName(links) + ")");
}

void setLabel(benchmark::State& state, int links) {
  state.SetLabel(payloadName(links));
}

/// Raw stepping of the world's multibody under constant hover thrust; the state is put back to
/// the initial one every 30 s of simulated time (as a run of the world would start again), so a
/// long measurement does not drift into a state no run reaches.
void RawStep(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const Scenario sc = abruptStop(links);
  const SimulationSetup& s = sc.setup;
  VehicleModel model(s.vehicles[0].params, s.payload, s.sim.gravity_m_s2,
                     1.0 / s.sim.rates.physics_rate_hz, s.sim.ground);
  model.setInitialState(s.vehicles[0].initial);
  const MultibodyState initial = model.state();
  const double hover =
      (s.vehicles[0].params.mass_kg + payloadMass_kg(s.payload)) * s.sim.gravity_m_s2 / 4.0;
  const std::int64_t run_ticks = std::llround(s.sim.duration_s * s.sim.rates.physics_rate_hz);
  std::int64_t ticks = 0;
  for (auto _ : state) {
    model.applyRotorForces({hover, hover, hover, hover});
    model.step();
    if (++ticks % run_ticks == 0) model.setState(initial);
  }
  benchmark::DoNotOptimize(model.kinematics().p_mass_W);
  state.SetItemsProcessed(ticks);
  setLabel(state, links);
}

/// The whole run of the world, repeated: build, 30 s of the loop, telemetry and metrics.
void FullLoop(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const Scenario sc = abruptStop(links);
  std::int64_t ticks = 0;
  for (auto _ : state) {
    const RunOutput out = runScenario(sc);
    if (out.result.status != RunStatus::Completed) {
      state.SkipWithError(("run ended early: " + out.result.message).c_str());
      break;
    }
    ticks += out.result.ticks;
    benchmark::DoNotOptimize(out.metrics.alpha_peak_rad);
  }
  state.SetItemsProcessed(ticks);
  setLabel(state, links);
}

void payloads(benchmark::internal::Benchmark* b) {
  for (int links : {kRodLinks, 1, 2, 5, 10, 20, kCableLinks}) b->Arg(links);
}
BENCHMARK(FullLoop)->Apply(payloads)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(RawStep)->Apply(payloads)->MinTime(1.0);

/// Collects items_per_second per benchmark (every repetition) for the table at the end.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  /// (function, argument) -> ticks/s of each repetition, e.g. ("FullLoop", "10").
  std::map<std::pair<std::string, std::string>, std::vector<double>> rates;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      auto it = r.counters.find("items_per_second");
      if (it != r.counters.end())
        rates[{r.run_name.function_name, r.run_name.args}].push_back(it->second.value);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  double median(const std::string& function, int links) const {
    auto it = rates.find({function, std::to_string(links)});
    if (it == rates.end() || it->second.empty()) return 0.0;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf(
      "\n| payload | full loop [k ticks/s] | raw stepping [k ticks/s] | full / raw | "
      "full / rod full |\n|---|---|---|---|---|\n");
  const double rod_full = reporter.median("FullLoop", kRodLinks);
  for (int links : {kRodLinks, 1, 2, 5, 10, 20, kCableLinks}) {
    const double full = reporter.median("FullLoop", links);
    const double raw = reporter.median("RawStep", links);
    if (full <= 0 && raw <= 0) continue;
    std::printf("| %s | %.1f | %.1f | %.3f | %.3f |\n", payloadName(links).c_str(), full / 1e3,
                raw / 1e3, raw > 0 ? full / raw : 0.0, rod_full > 0 ? full / rod_full : 0.0);
  }
  std::printf("(medians of %zu repetition(s))\n",
              reporter.rates.empty() ? std::size_t{0} : reporter.rates.begin()->second.size());
  benchmark::Shutdown();
  return 0;
}
