// The explicit SimState (docs/ARCHITECTURE.md, "State is explicit"): a snapshot taken at any tick
// and restored into a fresh Simulation of the same setup (or into the same one, rewound) continues
// bit-for-bit, with every random stream, the sensor pipeline, the jittered command, the
// turbulence and a stateful controller in play. Also: a controller that throws ends the run with
// ControllerError and the telemetry up to then.

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/Simulation.hpp"
#include "engine/Telemetry.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

/// The abrupt stop with everything that has state switched on.
Scenario everythingOn(const std::string& controller) {
  return ScenarioLoader::loadFile(
      ScenarioLoader::resolve("abrupt-stop"),
      {"controller.name=" + controller, "duration_s=6", "input_noise.thrust_variance_N2=0.1",
       "input_noise.torque_variance_Nm2=1e-4", "sensors.alpha_noise_rad=0.01",
       "sensors.position_noise_m=0.02", "sensors.attitude_noise_rad=0.002",
       "sensors.latency_control_periods=2", "sensors.jitter_max_ticks=3",
       "wind.turbulence.wind20ft_m_s=6", "wind.mean.velocity_m_s=[3,1,0]", "drag.mass_cd=0.47",
       "drag.mass_diameter_m=0.05"});
}

using Rows = std::vector<std::vector<double>>;

/// Records every telemetry value of every tick of one Simulation.
class Recorder {
 public:
  explicit Recorder(Simulation& sim) : sim_(sim) {
    sim.addObserver(1, [this](const SimSample& s) {
      std::vector<double> row;
      for (const TelemetryColumn& c : telemetryColumns()) row.push_back(c.value(s));
      rows_.push_back(std::move(row));
    });
  }
  /// The rows of the ticks stepped until `until_tick`.
  Rows stepTo(std::int64_t until_tick) {
    rows_.clear();
    while (sim_.tick() < until_tick && sim_.step()) {
    }
    return rows_;
  }

 private:
  Simulation& sim_;
  Rows rows_;
};

bool bitIdentical(const Rows& a, const Rows& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size() ||
        std::memcmp(a[i].data(), b[i].data(), a[i].size() * sizeof(double)) != 0) {
      return false;
    }
  }
  return true;
}

class SimStateContinuation : public ::testing::TestWithParam<std::string> {};

TEST_P(SimStateContinuation, RestoredIntoAFreshSimulationContinuesBitForBit) {
  // GIVEN a run with noise, latency, jitter, turbulence and drag, snapshotted at a tick that is
  //       neither a control nor a log tick (1237), i.e. with a jittered command possibly pending
  const Scenario sc = everythingOn(GetParam());
  auto original = buildSimulation(sc);
  Recorder original_rows(*original);
  original_rows.stepTo(1237);
  const SimState snapshot = original->state();
  // WHEN the original goes on to tick 4000, and a fresh Simulation of the same setup restored to
  //      the snapshot does the same
  const Rows expected = original_rows.stepTo(4000);
  auto restored = buildSimulation(sc);
  Recorder restored_rows(*restored);
  restored->setState(snapshot);
  EXPECT_EQ(restored->tick(), 1237);
  const Rows actual = restored_rows.stepTo(4000);
  // THEN every telemetry value of every tick is bit-identical
  ASSERT_EQ(expected.size(), 2763u);
  EXPECT_TRUE(bitIdentical(expected, actual));
}

TEST_P(SimStateContinuation, RewindingTheSameSimulationReplaysTheSameFuture) {
  const Scenario sc = everythingOn(GetParam());
  auto sim = buildSimulation(sc);
  Recorder rows(*sim);
  rows.stepTo(2000);
  const SimState at2000 = sim->state();
  // a copy of the snapshot is as good as the snapshot (plain, copyable data)
  const SimState copy = at2000;
  const Rows first = rows.stepTo(3500);
  sim->setState(copy);
  const Rows again = rows.stepTo(3500);
  ASSERT_EQ(first.size(), 1500u);
  EXPECT_TRUE(bitIdentical(first, again));
}

INSTANTIATE_TEST_SUITE_P(StatefulAndStaticLaws, SimStateContinuation,
                         ::testing::Values("sliding-mode", "pid-cascade", "lqr"));

TEST_P(SimStateContinuation, AnInitialStateReseededEqualsASimulationBuiltWithThatSeed) {
  // GIVEN the state of a run (seed 1) taken before its first tick, its streams reseeded to 7
  Scenario sc = everythingOn(GetParam());
  sc.setup.sim.seed = 1;
  auto sim = buildSimulation(sc);
  Recorder rows(*sim);
  SimState initial = sim->state();
  sim->seedInitialState(7, initial);
  // WHEN the run goes on to tick 1237 (every stream, filter and the pipeline advanced) and is then
  //      restored to that state, against a Simulation built with seed 7
  rows.stepTo(1237);
  sim->setState(initial);
  const Rows reseeded = rows.stepTo(3000);
  sc.setup.sim.seed = 7;
  auto fresh = buildSimulation(sc);
  Recorder fresh_rows(*fresh);
  const Rows expected = fresh_rows.stepTo(3000);
  // THEN every telemetry value of every tick is bit-identical, and seed 1's run is another
  ASSERT_EQ(expected.size(), 3000u);
  EXPECT_TRUE(bitIdentical(expected, reseeded));
  sc.setup.sim.seed = 1;
  auto seed1 = buildSimulation(sc);
  Recorder seed1_rows(*seed1);
  EXPECT_FALSE(bitIdentical(expected, seed1_rows.stepTo(3000)));
}

TEST(SimState, WithoutTheControllerSnapshotTheContinuationDiffers) {
  // A control check that the test above can fail: the sliding-mode law integrates alpha, so
  // restoring everything except the controller's integrator gives a different future.
  const Scenario sc = everythingOn("sliding-mode");
  auto a = buildSimulation(sc);
  Recorder a_rows(*a);
  a_rows.stepTo(1500);
  SimState snapshot = a->state();
  const Rows expected = a_rows.stepTo(2500);
  snapshot.vehicles[0].controller = nullptr;  // keep the fresh controller (integrator at zero)
  auto b = buildSimulation(sc);
  Recorder b_rows(*b);
  b->setState(snapshot);
  const Rows actual = b_rows.stepTo(2500);
  ASSERT_EQ(actual.size(), expected.size());
  EXPECT_FALSE(bitIdentical(expected, actual));
}

TEST(SimState, AStateFromAnotherPayloadIsRejected) {
  const Scenario planar = everythingOn("sliding-mode");
  Scenario gimbal = planar;
  gimbal.setup.payload.beta_enabled = true;  // two joints instead of one
  auto source = buildSimulation(gimbal);
  auto target = buildSimulation(planar);
  EXPECT_THROW(target->setState(source->state()), std::invalid_argument);
  Scenario calm = planar;
  calm.setup.aero = AeroParams{};  // no turbulence: its state cannot go anywhere
  EXPECT_THROW(buildSimulation(calm)->setState(target->state()), std::invalid_argument);
}

class ThrowingController final : public Controller {
 public:
  explicit ThrowingController(double throw_at_s) : throw_at_s_(throw_at_s) {}
  Command update(const Observation& o, const Reference&) override {
    if (o.t_s >= throw_at_s_) throw std::runtime_error("law blew up");
    Command c;
    c.thrust_N = 0.7 * 9.81;
    return c;
  }
  void reset() override {}
  std::string_view name() const override { return "throwing"; }

 private:
  double throw_at_s_;
};

TEST(SimState, AControllerThatThrowsEndsTheRunWithControllerErrorAndKeepsTheSamples) {
  SimulationSetup setup;
  setup.sim.duration_s = 2.0;
  struct Still final : ReferenceTrajectory {
    Reference at(double) const override { return {}; }
  };
  Simulation sim(setup, std::make_unique<ThrowingController>(0.5), std::make_shared<Still>());
  std::vector<double> times;
  sim.addObserver(10, [&](const SimSample& s) { times.push_back(s.t_s); });
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::ControllerError);
  EXPECT_NE(r.message.find("law blew up"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("t = 0.5"), std::string::npos) << r.message;
  EXPECT_DOUBLE_EQ(r.t_end_s, 0.5);
  // samples every 10 ticks up to 0.49 s, then the final sample at 0.5 s
  ASSERT_EQ(times.size(), 51u);
  EXPECT_DOUBLE_EQ(times.back(), 0.5);
  EXPECT_FALSE(sim.step());
}

}  // namespace
}  // namespace slungsim
