// Rotor forces act at the rotor positions: body accelerations from torques equal tau / I.

#include "engine/VehicleModel.hpp"

#include <gtest/gtest.h>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

TEST(VehicleModel, PitchTorqueGivesAngularAccelerationTauOverIyy) {
  // GIVEN hover thrust plus a pitch torque, hinge at the CoM (the free hinge passes no torque)
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.1;
  const double tau = 0.01, Iyy = setup.vehicle.inertia_B_kgm2.y();
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0, 0.0, {0, tau, 0}});
  // THEN theta after n steps is the semi-implicit Euler sum tau/Iyy dt^2 n(n+1)/2 (the exact
  // t^2/2 plus the O(dt) term of the integrator), within 1e-4 relative
  const double n = 100, dt = 1e-3;
  const double expected = tau / Iyy * dt * dt * n * (n + 1) / 2;
  EXPECT_NEAR(run.samples.back().pitch_rad, expected, 1e-4 * expected);
  EXPECT_GT(run.samples.back().pitch_rad, 0.0);  // positive torque, positive pitch
}

TEST(VehicleModel, YawTorqueFromRotorReactionGivesTauOverIzz) {
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.1;
  const double tau = 0.005, Izz = setup.vehicle.inertia_B_kgm2.z();
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0, 0.0, {0, 0, tau}});
  const double n = 100, dt = 1e-3;
  const double expected = tau / Izz * dt * dt * n * (n + 1) / 2;
  EXPECT_NEAR(run.samples.back().yaw_rad, expected, 1e-4 * expected);
}

TEST(VehicleModel, PositivePitchAcceleratesForward) {
  // GIVEN a constant pitch of 0.1 rad held by the initial state and hover thrust / cos(theta)
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.initial.pitch_rad = 0.1;
  setup.initial.alpha_rad = 0.1;
  setup.sim.duration_s = 0.05;
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0 / std::cos(0.1), 0.0, {0, 0, 0}});
  // THEN the vehicle accelerates toward +x (MODEL.md: R_y(theta) e_z = (sin theta, 0, cos theta))
  EXPECT_GT(run.samples.back().body.v_vehicle_W.x(), 0.0);
}

TEST(VehicleModel, HoverThrustHoldsAltitudeExactly) {
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 2.0;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_NEAR(run.samples.back().body.p_vehicle_W.z(), 10.0, 1e-9);
}

TEST(VehicleModel, BulletIsDoublePrecision) {
  // The float64 Bullet build keeps 1e-12 m position increments at 1 km from the origin (in
  // single precision the ulp at 1000 m is 6e-5 m and the vehicle would not move at all).
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.initial.p_W_m = {1000.0, 0, 10};
  setup.initial.v_W_m_s = {1e-9, 0, 0};
  setup.sim.duration_s = 1.0;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_NEAR(run.samples.back().body.p_vehicle_W.x() - 1000.0, 1e-9, 1e-10);
}

}  // namespace
}  // namespace slungsim
