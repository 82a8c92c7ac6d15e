// Rotor forces act at the rotor positions: body accelerations from torques equal tau / I.

#include "engine/VehicleModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

TEST(VehicleModel, PitchTorqueGivesAngularAccelerationTauOverIyy) {
  // GIVEN hover thrust plus a pitch torque, hinge at the CoM (the free hinge passes no torque)
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.1;
  const double tau = 0.01, Iyy = setup.vehicles[0].params.inertia_B_kgm2.y();
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0, 0.0, {0, tau, 0}});
  // THEN theta after n steps is the semi-implicit Euler sum tau/Iyy dt^2 n(n+1)/2 (the exact
  // t^2/2 plus the O(dt) term of the integrator), within 1e-4 relative
  const double n = 100, dt = 1e-3;
  const double expected = tau / Iyy * dt * dt * n * (n + 1) / 2;
  EXPECT_NEAR(run.samples.back().vehicles.front().pitch_rad, expected, 1e-4 * expected);
  EXPECT_GT(run.samples.back().vehicles.front().pitch_rad, 0.0);  // positive torque, positive pitch
}

TEST(VehicleModel, YawTorqueFromRotorReactionGivesTauOverIzz) {
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.1;
  const double tau = 0.005, Izz = setup.vehicles[0].params.inertia_B_kgm2.z();
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0, 0.0, {0, 0, tau}});
  const double n = 100, dt = 1e-3;
  const double expected = tau / Izz * dt * dt * n * (n + 1) / 2;
  EXPECT_NEAR(run.samples.back().vehicles.front().yaw_rad, expected, 1e-4 * expected);
}

TEST(VehicleModel, PositivePitchAcceleratesForward) {
  // GIVEN a constant pitch of 0.1 rad held by the initial state and hover thrust / cos(theta)
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.vehicles[0].initial.pitch_rad = 0.1;
  setup.vehicles[0].initial.alpha_rad = 0.1;
  setup.sim.duration_s = 0.05;
  const auto run = testing::runOpenLoop(setup, ConstantGains{1.0 / std::cos(0.1), 0.0, {0, 0, 0}});
  // THEN the vehicle accelerates toward +x (MODEL.md: R_y(theta) e_z = (sin theta, 0, cos theta))
  EXPECT_GT(run.samples.back().body.vehicles.front().v_W.x(), 0.0);
}

TEST(VehicleModel, HoverThrustHoldsAltitudeExactly) {
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 2.0;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_NEAR(run.samples.back().body.vehicles.front().p_W.z(), 10.0, 1e-9);
}

TEST(VehicleModel, BulletIsDoublePrecision) {
  // The float64 Bullet build keeps 1e-12 m position increments at 1 km from the origin (in
  // single precision the ulp at 1000 m is 6e-5 m and the vehicle would not move at all).
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.vehicles[0].initial.p_W_m = {1000.0, 0, 10};
  setup.vehicles[0].initial.v_W_m_s = {1e-9, 0, 0};
  setup.sim.duration_s = 1.0;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_NEAR(run.samples.back().body.vehicles.front().p_W.x() - 1000.0, 1e-9, 1e-10);
}

SimSample firstSample(const SimulationSetup& setup) {
  SimulationSetup one_tick = setup;
  one_tick.sim.duration_s = 0.001;
  return testing::runOpenLoop(one_tick, {}).samples.front();
}

SimulationSetup rodRequest(bool beta_enabled) {
  SimulationSetup setup = testing::freeSwingSetup(0.22);
  setup.payload.beta_enabled = beta_enabled;
  setup.vehicles[0].initial.alpha_rate_rad_s = 0.5;
  setup.vehicles[0].initial.w_B_rad_s = {0.2, -0.3, 0.4};
  return setup;
}

struct Attitude {
  double roll_rad, pitch_rad, yaw_rad;
};
const Attitude kAttitudes[] = {
    {0.3, 0.0, 0.0}, {0.0, 0.0, 0.7}, {0.3, 0.1, 0.5}, {-0.4, -0.2, -2.0}, {0.2, 0.15, 3.0}};

TEST(VehicleModel, RequestedWorldRodAnglesAndRatesAreRealisedAtAnyAttitudeWithTheBetaJoint) {
  // GIVEN alpha0 = 0.22, alpha_dot0 = 0.5, beta0 = -0.1, beta_dot0 = 0.3 with the beta joint,
  // a body rate, and a vehicle rolled / yawed (this used to start at the x-z projection)
  for (const Attitude& a : kAttitudes) {
    SimulationSetup setup = rodRequest(true);
    setup.vehicles[0].initial.beta_rad = -0.1;
    setup.vehicles[0].initial.beta_rate_rad_s = 0.3;
    setup.vehicles[0].initial.roll_rad = a.roll_rad;
    setup.vehicles[0].initial.pitch_rad = a.pitch_rad;
    setup.vehicles[0].initial.yaw_rad = a.yaw_rad;
    // THEN the first sample has exactly the requested world-frame angles and rates
    const SimSample s = firstSample(setup);
    SCOPED_TRACE(::testing::Message() << a.roll_rad << " " << a.pitch_rad << " " << a.yaw_rad);
    EXPECT_NEAR(s.vehicles.front().alpha_rad, 0.22, 1e-12);
    EXPECT_NEAR(s.vehicles.front().alpha_rate_rad_s, 0.5, 1e-12);
    EXPECT_NEAR(s.vehicles.front().beta_rad, -0.1, 1e-12);
    EXPECT_NEAR(s.vehicles.front().beta_rate_rad_s, 0.3, 1e-12);
    EXPECT_NEAR(s.vehicles.front().roll_rad, a.roll_rad, 1e-12);
    EXPECT_NEAR(s.vehicles.front().yaw_rad, a.yaw_rad, 1e-12);
  }
}

TEST(VehicleModel, RequestedAlphaAndRateAreRealisedAtAnyAttitudeWithoutTheBetaJoint) {
  // GIVEN the request alpha0 = 0.22, alpha_dot0 = 0.5 on the single (alpha) hinge, rolled
  // or yawed (it started at 0.176 / 0.345 with beta = 0.129)
  for (const Attitude& a : kAttitudes) {
    SimulationSetup setup = rodRequest(false);
    // (yawed by -2 rad the hinge needs 1.05 rad, beyond the pi/4 stop: rejected, tested below)
    setup.payload.alpha_limit_enabled = false;
    setup.vehicles[0].initial.roll_rad = a.roll_rad;
    setup.vehicles[0].initial.pitch_rad = a.pitch_rad;
    setup.vehicles[0].initial.yaw_rad = a.yaw_rad;
    // THEN the first sample has exactly that world-frame alpha and alpha_dot (beta is not a
    // coordinate of this model: it follows from the attitude)
    const SimSample s = firstSample(setup);
    SCOPED_TRACE(::testing::Message() << a.roll_rad << " " << a.pitch_rad << " " << a.yaw_rad);
    EXPECT_NEAR(s.vehicles.front().alpha_rad, 0.22, 1e-12);
    EXPECT_NEAR(s.vehicles.front().alpha_rate_rad_s, 0.5, 1e-12);
  }
  // AND level, the rod hangs in world x-z: beta is exactly the requested 0
  const SimSample level = firstSample(rodRequest(false));
  EXPECT_EQ(level.vehicles.front().beta_rad, 0.0);
  EXPECT_NEAR(level.vehicles.front().alpha_rad, 0.22, 1e-12);
}

void expectRejected(const SimulationSetup& setup, const std::vector<std::string>& names) {
  try {
    firstSample(setup);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    for (const std::string& name : names) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << name << ": " << e.what();
    }
  }
}

TEST(VehicleModel, RodStatesThatCannotBeRealisedAreRejectedNamingTheFields) {
  // GIVEN beta (or its rate) without the beta joint: rejected, not ignored
  SimulationSetup beta = rodRequest(false);
  beta.vehicles[0].initial.beta_rad = 0.1;
  expectRejected(beta, {"initial.beta_rad", "payload.beta_enabled"});
  SimulationSetup beta_rate = rodRequest(false);
  beta_rate.vehicles[0].initial.beta_rate_rad_s = 0.1;
  expectRejected(beta_rate, {"initial.beta_rate_rad_s", "payload.beta_enabled"});
  // GIVEN yawed by 90 deg without the beta joint, the rod swings in world y-z: alpha is always 0
  SimulationSetup yawed = rodRequest(false);
  yawed.vehicles[0].initial.yaw_rad = M_PI / 2;
  expectRejected(yawed, {"initial.alpha_rad", "initial.yaw_rad"});
  yawed.vehicles[0].initial.alpha_rad =
      0.0;  // alpha 0 is realisable; its rate is then the body's alone
  expectRejected(yawed, {"initial.alpha_rate_rad_s"});
  yawed.vehicles[0].initial.alpha_rate_rad_s = 0.0;
  yawed.vehicles[0].initial.w_B_rad_s.setZero();
  EXPECT_NEAR(firstSample(yawed).vehicles.front().alpha_rad, 0.0, 1e-12);
  // GIVEN a hinge angle beyond the mechanical stop (pitch 0.5 + alpha 0.5 = 1 rad > pi/4)
  SimulationSetup stop = rodRequest(false);
  stop.vehicles[0].initial.pitch_rad = 0.5;
  stop.vehicles[0].initial.alpha_rad = 0.5;
  expectRejected(stop, {"initial.alpha_rad", "payload.alpha_limit.angle_rad"});
  stop.payload.alpha_limit_enabled = false;  // without the stop it is realised
  EXPECT_NEAR(firstSample(stop).vehicles.front().alpha_rad, 0.5, 1e-12);
  // GIVEN non-finite requests
  SimulationSetup nan = rodRequest(true);
  nan.vehicles[0].initial.alpha_rad = std::nan("");
  expectRejected(nan, {"initial.alpha_rad"});
  nan = rodRequest(true);
  nan.vehicles[0].initial.beta_rate_rad_s = INFINITY;
  expectRejected(nan, {"initial.beta_rate_rad_s"});
  nan = rodRequest(true);
  nan.vehicles[0].initial.roll_rad = INFINITY;
  expectRejected(nan, {"initial state: roll_rad"});  // a field of InitialState, not a key
}

}  // namespace
}  // namespace slungsim
