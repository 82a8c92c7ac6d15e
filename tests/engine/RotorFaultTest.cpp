// Rotor faults (engine/RotorFaults.hpp, `vehicle.faults`): before the fault a run is the run
// without it, bit for bit; over the first step after it the vehicle's acceleration changes by
// exactly the lost force and moment (closed form from the layout); a dead rotor of a quad
// diverges with the signs its lever arm and spin give, and says so; a snapshot restored across
// the fault instant continues bit for bit (the fault is a function of time, no state).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/Simulation.hpp"
#include "engine/Telemetry.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

constexpr double kDt_s = 1e-3;  // the worlds' 1000 Hz

/// Hover in place under the sliding-mode law, the load on an elastic cable: the load's only link
/// to the vehicle is a spherical joint at the CoM (through a 1e-6 kg gimbal) and a free line
/// coordinate whose tension is a spring force of the state, so a force or moment added at the
/// vehicle accelerates the vehicle alone: dv = dF / (M + m_gimbal) dt, dw = I^-1 dM dt.
std::string hoverYaml(const std::string& faults,
                      const std::string& initial = "pitch_rad: 0, alpha_rad: 0") {
  return "name: fault-hover\nduration_s: 6\n"
         "rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}\n"
         "vehicle:\n  mass_kg: 0.6\n  inertia_kgm2: [0.0075, 0.0075, 0.013]\n" +
         (faults.empty() ? std::string() : "  faults: " + faults + "\n") +
         "payload: {kind: cable, length_m: 0.5, mass_kg: 0.1,\n"
         "          elastic: {stiffness_EA_N: 500, damping_ratio: 0.2}}\n"
         "initial: {position_m: [0, 0, 5], " +
         initial +
         "}\n"
         "controller: {name: sliding-mode}\n"
         "reference: {kind: setpoint, position_m: [0, 0, 5]}\n";
}

std::unique_ptr<Simulation> simulationOf(const std::string& yaml) {
  return buildSimulation(ScenarioLoader::loadString(yaml, "fault.yaml"));
}

using Row = std::vector<double>;

/// The telemetry row of the sample at the current tick (what step() would log now).
Row rowOf(const Simulation& sim) {
  const SimSample s = sim.sample();
  Row row;
  for (const TelemetryColumn& c : telemetryColumns()) row.push_back(c.value(s));
  return row;
}

bool sameBits(const Row& a, const Row& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool sameBodies(const MultibodyState& a, const MultibodyState& b) {
  return a.base_position_W_m == b.base_position_W_m &&
         a.base_rotation_BW_xyzw == b.base_rotation_BW_xyzw &&
         a.base_velocity_W_m_s == b.base_velocity_W_m_s &&
         a.base_angular_velocity_W_rad_s == b.base_angular_velocity_W_rad_s &&
         a.joint_positions == b.joint_positions && a.joint_velocities == b.joint_velocities;
}

int columnIndex(const std::string& name) {
  const std::vector<TelemetryColumn>& columns = telemetryColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

/// The hub of rotor `rotor` (1-based) of the default "+" layout (Params.hpp plusLayout: 1 at +y,
/// 2 at -y, 3 at -x, 4 at +x, arms 0.16 m), body frame, and its spin (+1 counter-clockwise).
Eigen::Vector3d plusHub_B(int rotor) {
  const double d = 0.16;
  const Eigen::Vector3d hubs[] = {{0, d, 0}, {0, -d, 0}, {-d, 0, 0}, {d, 0, 0}};
  return hubs[rotor - 1];
}
int plusSpin(int rotor) {
  return rotor <= 2 ? -1 : +1;
}

// Fault at 2.0004 s: the first tick at or after it is k = 2001 (t = 2.001 s); ticks up to 2000
// fly without it.
constexpr std::int64_t kFaultTick = 2001;
const std::string kHalfRotor4 = "[{rotor: 4, at_s: 2.0004, thrust_fraction: 0.5}]";

TEST(RotorFault, BeforeItsTimeTheRunIsTheRunWithoutItBitForBit) {
  // GIVEN the hover with and without a fault of rotor 4 at 2.0004 s
  auto plain = simulationOf(hoverYaml(""));
  auto faulty = simulationOf(hoverYaml(kHalfRotor4));
  // WHEN both step to the fault's tick, THEN every tick's telemetry row and every state agree
  for (std::int64_t k = 0; k < kFaultTick; ++k) {
    ASSERT_TRUE(sameBits(rowOf(*plain), rowOf(*faulty))) << "tick " << k;
    ASSERT_TRUE(plain->step() && faulty->step());
    ASSERT_TRUE(sameBodies(plain->state().bodies, faulty->state().bodies)) << "tick " << k + 1;
  }
  // ... and at the fault's tick the rows differ in f4 alone, which is half the motor's force.
  const Row a = rowOf(*plain), b = rowOf(*faulty);
  const int f4 = columnIndex("f4");
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (static_cast<int>(i) == f4) continue;
    EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0) << telemetryColumns()[i].name;
  }
  EXPECT_GT(a[f4], 1.0);          // hovering: about a quarter of 0.7 kg * g
  EXPECT_EQ(b[f4], 0.5 * a[f4]);  // 0.5 is a power of two: the product is exact
}

TEST(RotorFault, TheFirstStepAfterItAcceleratesTheVehicleByTheLostForceAndMoment) {
  // GIVEN both runs at the fault's tick (identical states: the previous test), with the force
  //       of rotor 4 that the fault halves, the attitude, mass and inertia
  //       (started tilted and turned, so that at 2 s the vehicle still turns back: an attitude
  //       and rates that are not the identity and zero)
  const std::string tilted = "roll_rad: 0.1, pitch_rad: -0.15, yaw_rad: 0.8, alpha_rad: 0";
  auto plain = simulationOf(hoverYaml("", tilted));
  auto faulty = simulationOf(hoverYaml(kHalfRotor4, tilted));
  while (plain->tick() < kFaultTick) ASSERT_TRUE(plain->step() && faulty->step());
  const SimSample at = plain->sample();
  const Eigen::Matrix3d R_WB = at.body.vehicles[0].R_WB;
  const double lost_N = 0.5 * at.vehicles[0].rotor_thrust_N[3];
  // The lost force acts along the rotor's thrust axis (+z_B) at its hub; its reaction torque,
  // k f along -spin z_B, goes with it (engine/VehicleModel.hpp applyRotorForces).
  const Eigen::Vector3d axis_W = R_WB.col(2);
  const Eigen::Vector3d dF_W = -lost_N * axis_W;
  const Eigen::Vector3d dM_W =
      (R_WB * plusHub_B(4)).cross(dF_W) + axis_W * (plusSpin(4) * 0.016 * lost_N);
  // The vehicle's translational inertia: its mass and the gimbal's at the attachment; across the
  // line also the rotational inertia of what turns with the line while the load stays put, as
  // I / d^2 at the line's length d: the gimbal's 1e-10 kg m^2 and the point load's floor
  // 1e-6 m L^2 (engine/VehicleModelBullet.hpp kGimbalInertia_kgm2, kAxialInertiaFloor).
  const double mass_kg = 0.6 + VehicleModel::kGimbalMass_kg;
  const Eigen::Vector3d line_W = at.body.links[0].dir_W;
  const double turning_kgm2 = 1e-10 + 1e-6 * 0.1 * 0.5 * 0.5;
  const double across_kg = mass_kg + turning_kgm2 / std::pow(at.body.links[0].length_m, 2);
  const Eigen::Matrix3d I_W =
      R_WB * Eigen::Vector3d(0.0075, 0.0075, 0.013).asDiagonal() * R_WB.transpose();
  // WHEN both take the one step
  ASSERT_TRUE(plain->step() && faulty->step());
  const MultibodyState p = plain->state().bodies, f = faulty->state().bodies;
  // THEN the velocity and the angular velocity differ by the closed form over dt (Bullet's
  // semi-implicit step is linear in the applied force, and both runs start this step in the same
  // state, so the difference is that of the added force alone). Tolerance: the round-off of the
  // articulated-body solve, a few ulps of the velocities (|v| ~ 2e-2 m/s, |w| ~ 3e-2 rad/s here)
  // against changes of 1.5e-3 m/s and 1.9e-2 rad/s: ~1e-15 relative (measured 3.7e-16 and
  // 5.6e-16). 1e-12 leaves that margin and still catches the turning inertia left out (5.1e-10)
  // or the gimbal's mass (1.7e-6), let alone a wrong lever arm, spin or fraction.
  const Eigen::Vector3d dv = f.base_velocity_W_m_s - p.base_velocity_W_m_s;
  const Eigen::Vector3d dF_along_W = line_W * line_W.dot(dF_W);
  const Eigen::Vector3d dv_expected =
      (dF_along_W / mass_kg + (dF_W - dF_along_W) / across_kg) * kDt_s;
  EXPECT_LT((dv - dv_expected).norm(), 1e-12 * dv_expected.norm())
      << "dv " << dv.transpose() << " expected " << dv_expected.transpose();
  const Eigen::Vector3d dw = f.base_angular_velocity_W_rad_s - p.base_angular_velocity_W_rad_s;
  const Eigen::Vector3d dw_expected = I_W.inverse() * dM_W * kDt_s;
  EXPECT_LT((dw - dw_expected).norm(), 1e-12 * dw_expected.norm())
      << "dw " << dw.transpose() << " expected " << dw_expected.transpose();
  // The lost moment: rotor 4 sits at +x, so losing lift there pitches the nose down (+pitch
  // about y_B) and, spinning counter-clockwise, its lost reaction turns the body +yaw.
  EXPECT_GT((R_WB.transpose() * dw_expected).y(), 0);
  EXPECT_GT((R_WB.transpose() * dw_expected).z(), 0);
}

TEST(RotorFault, ADeadRotorRollsAndYawsTheQuadAwayAndTheRunSaysWhy) {
  // GIVEN the hover with rotor 1 (at +y, clockwise) dead from 1 s: it lifts the +y side
  //       (moment about x: (d e_y x f e_z).x = +d f) and its reaction turns the body
  //       counter-clockwise (-spin k f = +k f about z); losing it gives roll and yaw rates < 0
  const Eigen::Vector3d lost_moment_B = -(plusHub_B(1).cross(Eigen::Vector3d::UnitZ()) -
                                          Eigen::Vector3d::UnitZ() * plusSpin(1) * 0.016);
  ASSERT_LT(lost_moment_B.x(), 0);
  ASSERT_LT(lost_moment_B.z(), 0);
  Scenario sc = ScenarioLoader::loadString(hoverYaml("[{rotor: 1, at_s: 1}]"), "fault.yaml",
                                           {"duration_s=60"});
  auto sim = buildSimulation(sc);
  // WHEN it flies 20 ms past the fault, THEN the body rates have those signs
  while (sim->time_s() < 1.02) ASSERT_TRUE(sim->step());
  const Eigen::Vector3d w_B = sim->sample().body.vehicles[0].w_B;
  EXPECT_LT(w_B.x(), 0) << w_B.transpose();
  EXPECT_LT(w_B.z(), 0) << w_B.transpose();
  // ... and the run ends (it cannot hold its attitude on three rotors) long before its 60 s,
  // diverged, with the fault named in its message.
  const RunResult r = sim->run();
  EXPECT_EQ(r.status, RunStatus::Diverged) << r.message;
  EXPECT_LT(r.t_end_s, 30.0) << r.message;
  EXPECT_NE(r.message.find("(rotor faults in effect: rotor 1 at thrust fraction 0 since t = 1 s)"),
            std::string::npos)
      << r.message;
}

TEST(RotorFault, ASnapshotRestoredAcrossTheFaultInstantContinuesBitForBit) {
  // GIVEN the faulty hover, snapshotted one tick before the fault's and ten after it
  auto original = simulationOf(hoverYaml(kHalfRotor4));
  while (original->tick() < kFaultTick - 1) ASSERT_TRUE(original->step());
  const SimState before = original->state();
  std::vector<Row> rows;
  while (original->tick() < kFaultTick + 10) {
    rows.push_back(rowOf(*original));
    ASSERT_TRUE(original->step());
  }
  const SimState after = original->state();
  std::vector<Row> rows_after;
  for (int i = 0; i < 500; ++i) {
    rows_after.push_back(rowOf(*original));
    ASSERT_TRUE(original->step());
  }
  // WHEN a fresh Simulation of the same scenario is restored to each and stepped as far
  // THEN every row and the final state are the original's, bit for bit
  auto fresh = simulationOf(hoverYaml(kHalfRotor4));
  fresh->setState(before);
  for (const Row& row : rows) {
    ASSERT_TRUE(sameBits(rowOf(*fresh), row)) << "tick " << fresh->tick();
    ASSERT_TRUE(fresh->step());
  }
  EXPECT_TRUE(sameBodies(fresh->state().bodies, after.bodies));
  auto later = simulationOf(hoverYaml(kHalfRotor4));
  later->setState(after);
  for (const Row& row : rows_after) {
    ASSERT_TRUE(sameBits(rowOf(*later), row)) << "tick " << later->tick();
    ASSERT_TRUE(later->step());
  }
  EXPECT_TRUE(sameBodies(later->state().bodies, original->state().bodies));
  // ... and the rows restored across it do fly the fault: the run without it is elsewhere by then.
  auto plain = simulationOf(hoverYaml(""));
  while (plain->tick() < kFaultTick + 9) ASSERT_TRUE(plain->step());
  EXPECT_FALSE(sameBits(rowOf(*plain), rows.back()));
}

TEST(RotorFault, TheEngineRejectsAFaultItCannotApply) {
  // GIVEN faults outside their domain set without the loader, THEN the Simulation names the field
  const auto errorOf = [](RotorFault fault) -> std::string {
    Scenario sc = ScenarioLoader::loadString(hoverYaml(""), "fault.yaml");
    sc.setup.vehicles[0].params.faults = {fault};
    try {
      (void)buildSimulation(sc);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOf({5, 1.0, 0.0}), "VehicleParams::faults[0].rotor must be in 1..4, got 5");
  EXPECT_EQ(errorOf({1, -1.0, 0.0}), "VehicleParams::faults[0].at_s must be finite and >= 0");
  EXPECT_EQ(errorOf({1, 1.0, 1.5}), "VehicleParams::faults[0].thrust_fraction must be in [0, 1]");
  EXPECT_EQ(errorOf({1, 1.0, std::nan("")}),
            "VehicleParams::faults[0].thrust_fraction must be in [0, 1]");
}

TEST(RotorFault, ALaterFaultOfTheSameRotorReplacesTheEarlierOne) {
  // GIVEN rotor 2 at 0.5 from 1 s and at 0.25 from 2 s, and rotor 3 unharmed
  const std::vector<RotorFault> faults = {{2, 2.0, 0.25}, {2, 1.0, 0.5}};
  const RotorValues motor_N = {1.0, 2.0, 3.0, 4.0};
  // THEN before 1 s nothing changes, from 1 s rotor 2 gives half, from 2 s a quarter
  EXPECT_EQ(deliveredRotorForces_N(motor_N, faults, 0.999), motor_N);
  EXPECT_EQ(deliveredRotorForces_N(motor_N, faults, 1.0), (RotorValues{1.0, 1.0, 3.0, 4.0}));
  EXPECT_EQ(deliveredRotorForces_N(motor_N, faults, 2.5), (RotorValues{1.0, 0.5, 3.0, 4.0}));
  EXPECT_EQ(rotorFaultsInEffectText(faults, 2.5), "rotor 2 at thrust fraction 0.25 since t = 2 s");
  EXPECT_EQ(rotorFaultsInEffectText(faults, 0.5), "");
}

}  // namespace
}  // namespace slungsim
