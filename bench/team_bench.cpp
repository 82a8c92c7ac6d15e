// Physics ticks per second of a team (engine/TeamModel.hpp) of 1, 2, 3, 4 and 6 vehicles
// carrying one payload on taut lines, every line's limit active each tick (the worst case of the
// lines' solve), against a baseline of the same run: the single vehicle's raw direct step of
// the paper's rod (VehicleModel::applyRotorForces + step). The team's vehicles hover, each at its
// weight plus its share of the payload's, above attachments on a circle of 0.3 m (one vehicle: at
// the CoM) of a 0.25 kg payload, on 0.5 m lines. A table of ns/tick, ticks/s and the ratio to the
// baseline (medians over
// --benchmark_repetitions) is printed at the end (README, "Performance"), with the full loop
// (engine/TeamSimulation.hpp: the cooperative-geometric law at 250 Hz, mixers, motor lag, the
// contact and divergence checks, the metrics; no telemetry) and its ratio to the physics step.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "controllers/TeamControllerRegistry.hpp"
#include "engine/TeamModel.hpp"
#include "engine/TeamSimulation.hpp"
#include "engine/VehicleModel.hpp"
#include "worlds/References.hpp"

namespace {

using namespace slungsim;

constexpr double kG = 9.81, kDt = 1e-3;

TeamBodyParams ring(int vehicles) {
  TeamBodyParams p;
  p.payload.mass_kg = 0.25;
  p.payload.inertia_P_kgm2 = Eigen::Vector3d(6.01e-4, 5.89e-4, 1.076e-2);
  for (int i = 0; i < vehicles; ++i) {
    p.vehicles.push_back(VehicleParams{});
    TeamLine l;
    l.vehicle = static_cast<std::size_t>(i);
    const double a = 2 * M_PI * i / vehicles;
    // one vehicle holds the payload above its CoM (off it, nothing would keep the plate level)
    const double r = vehicles == 1 ? 0.0 : 0.3;
    l.point_P_m = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
    l.line.length_m = 0.5;
    p.lines.push_back(l);
  }
  return p;
}

void BM_TeamStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  TeamModel team(ring(n), kG, kDt);
  const TeamBodyParams& p = team.params();
  const double per_rotor_N = (p.vehicles[0].mass_kg + p.payload.mass_kg / n) * kG / kRotorCount;
  RotorValues hover{};
  hover.fill(per_rotor_N);
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) team.applyRotorForces(static_cast<std::size_t>(i), hover);
    team.step();
    benchmark::DoNotOptimize(team.lineTensions_N().data());
  }
  state.SetItemsProcessed(state.iterations());
  if (!team.finite()) state.SkipWithError("the team diverged");
}
BENCHMARK(BM_TeamStep)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(6);

/// The full loop of the same team: the cooperative-geometric law at 250 Hz holding the payload
/// still at hover, the mixers, the motor lag, the contact and divergence checks, the metrics.
void BM_TeamLoop(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  TeamSetup setup;
  setup.bodies = ring(n);
  setup.sim.duration_s = 1e6;
  const TeamPlantModel plant = teamPlantModel(setup);
  TeamSimulation sim(setup,
                     TeamControllerRegistry::builtIn().make("cooperative-geometric", "", {}, plant),
                     std::make_shared<SetpointReference>(Eigen::Vector3d::Zero(), 0.0));
  for (auto _ : state) {
    if (!sim.step()) {
      state.SkipWithError(sim.result().message.c_str());
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TeamLoop)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(6);

void BM_RawRodStep(benchmark::State& state) {
  VehicleModel model(VehicleParams{}, PayloadParams{}, kG, kDt);
  model.setInitialState(InitialState{});
  RotorValues hover{};
  hover.fill(0.7 * kG / kRotorCount);
  for (auto _ : state) {
    model.applyRotorForces(hover);
    model.step();
    benchmark::DoNotOptimize(model.baseMotion().p_W.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RawRodStep);

/// Prints ns/tick, ticks/s and the ratio to the raw rod step (medians when repeated).
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type == Run::RT_Iteration || median) {
        ns_[run.run_name.str()] = run.GetAdjustedRealTime();  // the last (the median) wins
      }
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double raw = ns_["BM_RawRodStep"];
    std::printf("\nteam physics step (ns/tick, ticks/s, x the single rod's raw step %.0f ns)\n",
                raw);
    std::printf("vehicles  physics ns  k ticks/s  x rod | full loop ns  k ticks/s  raw/full\n");
    for (int n : {1, 2, 3, 4, 6}) {
      const double ns = ns_["BM_TeamStep/" + std::to_string(n)];
      const double loop = ns_["BM_TeamLoop/" + std::to_string(n)];
      std::printf("%8d  %10.0f  %9.0f  %5.2f | %12.0f  %9.0f  %8.2f\n", n, ns, 1e6 / ns, ns / raw,
                  loop, 1e6 / loop, ns / loop);
    }
  }

 private:
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
