// The ground (GroundParams): a static plane with contact through Bullet's multibody constraint
// solver. A dropped vehicle comes to rest on its contact sphere; a touchdown above the limit ends
// the run with Crashed and says how fast; restitution e gives a rebound ratio of e; a load
// resting on the ground carries its weight and lifts off when the vehicle climbs. Closed forms:
// free fall v = sqrt(2 g h), resting height = plane + radius, weight impulse m g dt.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "engine/Simulation.hpp"
#include "engine/SimulationTestSupport.hpp"
#include "engine/Telemetry.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

constexpr double kG = 9.81;

/// Open loop: thrust(t) along z_B (split equally by the mixer), no torque.
class ThrustSchedule final : public Controller {
 public:
  explicit ThrustSchedule(std::function<double(double)> thrust) : thrust_(std::move(thrust)) {}
  Command update(const Observation& o, const Reference&) override {
    Command c;
    c.thrust_N = thrust_(o.t_s);
    return c;
  }
  void reset() override {}
  std::string_view name() const override { return "thrust-schedule"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<ThrustSchedule>(*this);
  }

 private:
  std::function<double(double)> thrust_;
};

/// Ground at 1 m, the vehicle's sphere (0.05 m) `gap_m` above it, at rest, level, the rod held
/// almost horizontal (alpha = 1.5 rad, stop off) so that in free fall the vehicle lands first.
SimulationSetup dropSetup(double gap_m, double restitution) {
  SimulationSetup s;
  s.sim.ground.enabled = true;
  s.sim.ground.height_m = 1.0;
  s.sim.ground.restitution = restitution;
  s.vehicles[0].initial.p_W_m = {0, 0, 1.0 + s.vehicles[0].params.collision_radius_m + gap_m};
  s.vehicles[0].initial.pitch_rad = 0.0;
  s.vehicles[0].initial.alpha_rad = 1.5;
  s.payload.alpha_limit_enabled = false;
  s.sim.duration_s = 3.0;
  return s;
}

struct GroundRun {
  RunResult result;
  std::vector<SimSample> samples;
  std::vector<GroundContact> contacts;  ///< after each tick
};

GroundRun run(const SimulationSetup& setup, std::function<double(double)> thrust) {
  Simulation sim(setup, std::make_unique<ThrustSchedule>(std::move(thrust)),
                 std::make_shared<testing::HoldStill>());
  GroundRun r;
  sim.addObserver(1, [&](const SimSample& s) { r.samples.push_back(s); });
  while (sim.step()) r.contacts.push_back(sim.vehicle().groundContact());
  r.result = sim.result();
  return r;
}

double off(double) {
  return 0.0;
}

/// Speed of the first rebound: the highest upward velocity after the first touchdown, before the
/// vehicle falls again.
double reboundSpeed(const GroundRun& r) {
  double up = 0.0;
  bool landed = false;
  for (std::size_t i = 0; i + 1 < r.samples.size(); ++i) {
    landed = landed || r.contacts[i].vehicle_touching;
    if (!landed) continue;
    const double vz = r.samples[i + 1].body.vehicles.front().v_W.z();
    if (vz < 0 && up > 0) break;
    up = std::max(up, vz);
  }
  return up;
}

TEST(Ground, ADroppedVehicleComesToRestOnItsContactSphereAndStays) {
  // GIVEN the rotors off and the vehicle's sphere (r = 0.05 m) 0.15 m above a ground at 1 m
  SimulationSetup s = dropSetup(0.15, 0.0);
  s.sim.duration_s = 4.0;
  const GroundRun r = run(s, off);
  ASSERT_EQ(r.result.status, RunStatus::Completed) << r.result.message;
  // THEN over the last second its CoM stays at ground + radius = 1.05 m within 0.1 mm, at rest
  // vertically (the sphere may still roll: it has no rolling resistance)
  const double rest_z = 1.0 + s.vehicles[0].params.collision_radius_m;
  double worst = 0.0, fastest = 0.0;
  for (const SimSample& x : r.samples) {
    if (x.t_s < 3.0) continue;
    worst = std::max(worst, std::abs(x.body.vehicles.front().p_W.z() - rest_z));
    fastest = std::max(fastest, std::abs(x.body.vehicles.front().v_W.z()));
  }
  EXPECT_LT(worst, 1e-4);
  // At rest |v_z| is round-off: the step's g dt = 9.8e-3 m/s is taken out again to ~eps of it,
  // and a position resolved to ulp(1.05 m) = 2.2e-16 m moves at most ulp / dt = 2.2e-13 m/s when
  // corrected over a step. Measured 7e-14; bound 5 ulp / dt.
  const double ulp_per_step =
      (std::nextafter(rest_z, 2.0) - rest_z) / s.sim.rates.physicsPeriod_s();
  EXPECT_LT(fastest, 5 * ulp_per_step);
  std::printf("measured: |z - 1.05| <= %.3g m, |v_z| <= %.3g m/s over [3, 4] s\n", worst, fastest);
  // and the load lies on the ground as well: its 1 cm sphere at the plane
  EXPECT_NEAR(r.samples.back().body.p_mass_W.z(), 1.0 + 0.01, 1e-4);
  EXPECT_TRUE(r.contacts.back().vehicle_touching);
  EXPECT_TRUE(r.contacts.back().payload_touching);
  EXPECT_GE(r.result.touchdown_count, 1);  // contact onsets, the hops after the first included
}

TEST(Ground, TouchingDownFasterThanTheLimitCrashesAndSaysHowFast) {
  // GIVEN a free fall of 0.5 m: v = sqrt(2 g h) = 3.13 m/s > the default 2 m/s limit
  const SimulationSetup s = dropSetup(0.5, 0.0);
  const GroundRun r = run(s, off);
  const double v = std::sqrt(2 * kG * 0.5);
  // THEN the run ends at the touchdown with Crashed, the speed within one step's g dt
  ASSERT_EQ(r.result.status, RunStatus::Crashed);
  EXPECT_NEAR(r.result.max_touchdown_speed_m_s, v, kG * s.sim.rates.physicsPeriod_s());
  EXPECT_NEAR(r.result.t_end_s, std::sqrt(2 * 0.5 / kG), 2e-3);
  EXPECT_NE(r.result.message.find("touched down at 3.1"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("limits.max_touchdown_speed_m_s = 2"), std::string::npos);
  EXPECT_EQ(toString(r.result.status), "crashed");
  EXPECT_EQ(runStatusFromString("crashed"), RunStatus::Crashed);
}

TEST(Ground, TouchingDownBelowTheLimitDoesNot) {
  // GIVEN 0.1 m: 1.40 m/s < 2 m/s; and the 0.5 m fall with the limit raised to 3.5 m/s
  const GroundRun slow = run(dropSetup(0.1, 0.0), off);
  EXPECT_EQ(slow.result.status, RunStatus::Completed) << slow.result.message;
  EXPECT_NEAR(slow.result.max_touchdown_speed_m_s, std::sqrt(2 * kG * 0.1), kG * 1e-3);
  SimulationSetup raised = dropSetup(0.5, 0.0);
  raised.sim.limits.max_touchdown_speed_m_s = 3.5;
  raised.sim.limits.max_load_touchdown_speed_m_s = 3.5;  // the load lands next to it as fast
  const GroundRun fast = run(raised, off);
  EXPECT_EQ(fast.result.status, RunStatus::Completed) << fast.result.message;
  EXPECT_GE(fast.result.touchdown_count, 1);  // (the load's landing makes it hop)
  EXPECT_NEAR(fast.result.max_touchdown_speed_m_s, std::sqrt(2 * kG * 0.5), kG * 1e-3);
}

TEST(Ground, RestitutionGivesThatReboundSpeedRatio) {
  for (double gap : {0.1, 0.4}) {
    for (double e : {0.0, 0.5, 0.8}) {
      // GIVEN a touchdown below the limit with restitution e
      SimulationSetup s = dropSetup(gap, e);
      s.sim.limits.max_touchdown_speed_m_s = 10.0;
      s.sim.limits.max_load_touchdown_speed_m_s = 10.0;  // the load lands next to it as fast
      const GroundRun r = run(s, off);
      ASSERT_EQ(r.result.status, RunStatus::Completed) << r.result.message;
      // THEN the first rebound leaves at e times the touchdown speed, within 0.02 (the removal
      // of the impact step's penetration adds ERP 0.01 x v; one step of gravity g dt)
      const double ratio = reboundSpeed(r) / r.result.max_touchdown_speed_m_s;
      EXPECT_NEAR(ratio, e, 0.02) << "gap " << gap << " m, e " << e;
      std::printf("measured: touchdown %.4f m/s, e %.1f, rebound ratio %.4f\n",
                  r.result.max_touchdown_speed_m_s, e, ratio);
    }
  }
}

/// The vehicle holding its own weight M g, the load resting on the ground below it (rod vertical),
/// then from t = 0.5 s a climb at 1.3 (M + m) g.
SimulationSetup restingLoadSetup() {
  SimulationSetup s;
  s.sim.ground.enabled = true;
  s.sim.ground.height_m = 0.0;
  s.vehicles[0].initial.p_W_m = {0, 0, 0.01 + s.payload.rod_length_m};  // bob sphere on the plane
  s.vehicles[0].initial.pitch_rad = 0.0;
  s.vehicles[0].initial.alpha_rad = 0.0;
  s.sim.duration_s = 1.5;
  return s;
}

double climbAfterHalfASecond(double t) {
  const SimulationSetup s;
  return (t < 0.5 ? s.vehicles[0].params.mass_kg
                  : 1.3 * (s.vehicles[0].params.mass_kg + s.payload.mass_kg)) *
         kG;
}

TEST(Ground, ALoadRestingOnTheGroundCarriesItsWeightAndLiftsOffWhenTheVehicleClimbs) {
  const SimulationSetup s = restingLoadSetup();
  const GroundRun r = run(s, climbAfterHalfASecond);
  ASSERT_EQ(r.result.status, RunStatus::Completed) << r.result.message;
  // (its one contact onset is the rest it starts in, at no speed: lifted, it does not land)
  EXPECT_EQ(r.result.load_touchdown_count, 1);
  EXPECT_EQ(r.result.max_load_touchdown_speed_m_s, 0.0);
  const double dt = s.sim.rates.physicsPeriod_s();
  // WHILE the vehicle holds only its own weight, the ground carries the load's: m g dt per step
  const GroundContact& resting = r.contacts[400];
  EXPECT_TRUE(resting.payload_touching);
  EXPECT_FALSE(resting.vehicle_touching);
  EXPECT_NEAR(resting.payload_impulse_Ns, s.payload.mass_kg * kG * dt,
              1e-3 * s.payload.mass_kg * kG * dt);
  EXPECT_NEAR(r.samples[400].body.p_mass_W.z(), 0.01, 1e-5);
  // WHEN it climbs, THEN the load leaves the ground, hanging the rod length below the hinge
  EXPECT_FALSE(r.contacts.back().payload_touching);
  const BodyKinematics& end = r.samples.back().body;
  EXPECT_GT(end.p_mass_W.z(), 0.01 + 0.2);
  EXPECT_NEAR((end.p_mass_W - end.vehicles.front().p_attachment_W).norm(), s.payload.rod_length_m,
              1e-9);
  EXPECT_NEAR(end.vehicles.front().p_attachment_W.z() - end.p_mass_W.z(), s.payload.rod_length_m,
              1e-4);  // hangs straight
}

using Rows = std::vector<std::vector<double>>;

/// Every telemetry value of every tick from the current tick to `until_tick`.
Rows stepRows(Simulation& sim, std::int64_t until_tick) {
  Rows rows;
  while (sim.tick() < until_tick && sim.step()) {
    std::vector<double> row;
    for (const TelemetryColumn& c : telemetryColumns()) row.push_back(c.value(sim.sample()));
    rows.push_back(std::move(row));
  }
  return rows;
}

bool bitIdentical(const Rows& a, const Rows& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(a[i].data(), b[i].data(), a[i].size() * sizeof(double)) != 0) return false;
  }
  return true;
}

double largestDifference(const Rows& a, const Rows& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    for (std::size_t j = 0; j < a[i].size(); ++j)
      worst = std::max(worst, std::abs(a[i][j] - b[i][j]));
  }
  return worst;
}

std::unique_ptr<Simulation> restingLoadSimulation(const SimulationSetup& s) {
  return std::make_unique<Simulation>(s, std::make_unique<ThrustSchedule>(climbAfterHalfASecond),
                                      std::make_shared<testing::HoldStill>());
}

TEST(GroundSimState, WithTheLoadRestingARestoreContinuesAsAFreshSimulationWould) {
  // GIVEN a snapshot at 0.3 s with the load resting on the ground (contact caches warm)
  const SimulationSetup s = restingLoadSetup();
  auto original = restingLoadSimulation(s);
  stepRows(*original, 300);
  ASSERT_TRUE(original->vehicle().groundContact().payload_touching);
  const SimState snapshot = original->state();
  const Rows uninterrupted = stepRows(*original, 1200);
  const RunResult uninterrupted_result = original->result();
  // WHEN restored into a fresh Simulation, and when the original is rewound to it
  auto fresh = restingLoadSimulation(s);
  fresh->setState(snapshot);
  const Rows restored = stepRows(*fresh, 1200);
  // (the load resting at the snapshot is no new touchdown: the contacts are part of the state)
  EXPECT_EQ(fresh->result().load_touchdown_count, uninterrupted_result.load_touchdown_count);
  EXPECT_EQ(uninterrupted_result.load_touchdown_count, 1);
  original->setState(snapshot);
  const Rows rewound = stepRows(*original, 1200);
  // THEN both continue bit-for-bit alike (setState empties the contact caches, so where the
  // state came from does not matter), through the lift-off at 0.5 s
  ASSERT_EQ(restored.size(), 900u);
  EXPECT_TRUE(bitIdentical(restored, rewound));
  // and they stay within 1e-9 of the uninterrupted run, whose contact caches were warm: Bullet's
  // persistent manifolds are not part of SimState (the README's "SimState and contacts")
  const double difference = largestDifference(uninterrupted, restored);
  std::printf("measured: largest telemetry difference restored vs uninterrupted %.3g (%s)\n",
              difference,
              bitIdentical(uninterrupted, restored) ? "bit-identical" : "not bit-identical");
  EXPECT_LT(difference, 1e-9);
}

TEST(GroundSimState, AwayFromTheGroundARestoreIsBitExact) {
  // GIVEN the ground enabled 10 m below a vehicle that never reaches it
  SimulationSetup s = restingLoadSetup();
  s.sim.ground.height_m = -10.0;
  auto original = restingLoadSimulation(s);
  stepRows(*original, 333);
  const SimState snapshot = original->state();
  const Rows uninterrupted = stepRows(*original, 1200);
  auto fresh = restingLoadSimulation(s);
  fresh->setState(snapshot);
  // THEN the continuation equals the uninterrupted run bit for bit
  EXPECT_TRUE(bitIdentical(uninterrupted, stepRows(*fresh, 1200)));
}

TEST(GroundSimState, ABouncingRollingVehicleRestoresBitExact) {
  // GIVEN a vehicle dropped with sideways speed onto the ground (restitution 0.3, friction 0.8):
  //       snapshots in flight, in the bounces, and rolling with the load on the ground
  SimulationSetup s = dropSetup(0.15, 0.3);
  s.vehicles[0].initial.v_W_m_s = {0.7, 0.2, 0};
  auto make = [&] {
    return std::make_unique<Simulation>(s, std::make_unique<ThrustSchedule>(off),
                                        std::make_shared<testing::HoldStill>());
  };
  for (int snapshot_tick : {180, 400, 1500}) {
    auto original = make();
    stepRows(*original, snapshot_tick);
    const SimState snapshot = original->state();
    const Rows uninterrupted = stepRows(*original, 3000);
    auto fresh = make();
    fresh->setState(snapshot);
    // THEN a fresh Simulation restored to it continues bit for bit as the original did
    EXPECT_TRUE(bitIdentical(uninterrupted, stepRows(*fresh, 3000))) << "tick " << snapshot_tick;
  }
}

}  // namespace
}  // namespace slungsim
