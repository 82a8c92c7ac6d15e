// The Bullet multibody against an independent planar reference: MODEL.md's Lagrangian (eqs.
// 2a-2d) integrated with RK4 (tests/support/PlanarSlungModel.hpp, written without any engine
// code), both flying the same closed-loop manoeuvre under the same controller at 250 Hz.
// Bullet integrates with semi-implicit Euler at 1 kHz, so agreement is limited by that O(dt)
// error: the tolerances below are stated against it.

#include <gtest/gtest.h>

#include <cstdio>

#include "SimulationTestSupport.hpp"
#include "controllers/SlidingModeController.hpp"
#include "support/PlanarSlungModel.hpp"
#include "worlds/References.hpp"

namespace slungsim {
namespace {

struct Deviation {
  double x_m = 0, z_m = 0, theta_rad = 0, alpha_rad = 0;
};

Deviation compare(const SimulationSetup& setup, const SlidingModeGains& gains,
                  std::shared_ptr<const ReferenceTrajectory> reference) {
  const PlantModel plant = plantModelFor(setup);
  // Bullet run, logged every 10 ms.
  Simulation sim(setup, std::make_unique<SlidingModeController>(plant, gains), reference);
  std::vector<SimSample> bullet;
  const int log_ticks = static_cast<int>(setup.sim.rates.physics_rate_hz / 100.0);
  sim.addObserver(log_ticks, [&](const SimSample& s) { bullet.push_back(s); });
  EXPECT_EQ(sim.run().status, RunStatus::Completed);
  // Planar RK4 run of the same manoeuvre.
  test::PlanarParams p;
  p.vehicle_mass_kg = setup.vehicles[0].params.mass_kg;
  p.payload_mass_kg = setup.payload.mass_kg;
  p.rod_length_m = setup.payload.rod_length_m;
  p.pitch_inertia_kgm2 = setup.vehicles[0].params.inertia_B_kgm2.y();
  p.gravity_m_s2 = setup.sim.gravity_m_s2;
  test::PlanarState s0;
  s0.x_m = setup.vehicles[0].initial.p_W_m.x();
  s0.z_m = setup.vehicles[0].initial.p_W_m.z();
  s0.theta_rad = setup.vehicles[0].initial.pitch_rad;
  s0.alpha_rad = setup.vehicles[0].initial.alpha_rad;
  SlidingModeController planar_controller(plant, gains);
  const test::PlanarRun planar = test::simulatePlanar(
      planar_controller, *reference, p, s0, 1.0 / setup.sim.rates.physics_rate_hz,
      setup.sim.rates.control_period_ticks, setup.sim.duration_s, 0.01);
  EXPECT_EQ(planar.samples.size(), bullet.size());
  Deviation d;
  for (size_t i = 0; i < std::min(planar.samples.size(), bullet.size()); ++i) {
    EXPECT_NEAR(planar.samples[i].t_s, bullet[i].t_s, 1e-9);
    const test::PlanarState& r = planar.samples[i].state;
    d.x_m = std::max(d.x_m, std::abs(r.x_m - bullet[i].body.vehicles.front().p_W.x()));
    d.z_m = std::max(d.z_m, std::abs(r.z_m - bullet[i].body.vehicles.front().p_W.z()));
    d.theta_rad =
        std::max(d.theta_rad, std::abs(r.theta_rad - bullet[i].vehicles.front().pitch_rad));
    d.alpha_rad =
        std::max(d.alpha_rad, std::abs(r.alpha_rad - bullet[i].vehicles.front().alpha_rad));
  }
  std::printf(
      "max |Bullet - RK4| over %.0f s: x %.2e m, z %.2e m, theta %.2e rad, alpha %.2e rad\n",
      setup.sim.duration_s, d.x_m, d.z_m, d.theta_rad, d.alpha_rad);
  return d;
}

SimulationSetup planarSetup(double physics_hz) {
  SimulationSetup s;
  s.sim.duration_s = 10.0;
  s.sim.rates.physics_rate_hz = physics_hz;
  s.sim.rates.control_period_ticks = static_cast<int>(physics_hz / 250.0);
  s.vehicles[0].params.rotors.max_thrust_N = 100.0;  // no upper rotor limit: the reference has none
  s.payload.alpha_limit_enabled = false;             // nor a joint stop
  s.vehicles[0].initial.p_W_m = {2.5, 0.0, 4.5};
  s.vehicles[0].initial.pitch_rad = 0.05;
  s.vehicles[0].initial.alpha_rad = 0.15;
  return s;
}

SlidingModeGains unsaturatedGains() {
  // k_tau = 0.3 keeps |tau| <= 0.3 pi/2 = 0.47 N m below the 0.55 N m that keeps every rotor
  // force positive at hover, so the mixer never saturates (the reference model has no mixer).
  SlidingModeGains g;
  g.k_tau_Nm = 0.3;
  return g;
}

TEST(PlanarCrossCheck, BulletMatchesTheRk4LagrangianOnAClosedLoopManoeuvre) {
  // GIVEN a 2 m/s sawtooth dash and stop from an offset start with a swinging load
  auto reference = std::make_shared<SawtoothVelocityReference>(
      Eigen::Vector3d(2, 0, 5), Eigen::Vector3d(1, 0, 0), 2.0, 2.0, 4.0, 1, 2.0, 0.0);
  // WHEN Bullet (1 kHz) and the RK4 reference (1 kHz) fly it for 10 s
  const Deviation d = compare(planarSetup(1000.0), unsaturatedGains(), reference);
  // THEN x, z, theta, alpha agree within the semi-implicit Euler error at 1 kHz (measured on
  // this manoeuvre: x 7.4e-4 m, z 8.9e-5 m, theta 5.8e-3 rad, alpha 1.4e-3 rad). The pitch
  // difference is largest: the attitude loop (lambda_theta = 20) is the stiffest mode, about
  // 30 rad/s, and the O(dt) error scales with it.
  EXPECT_LT(d.x_m, 1.5e-3);
  EXPECT_LT(d.z_m, 1e-3);
  EXPECT_LT(d.theta_rad, 8e-3);
  EXPECT_LT(d.alpha_rad, 2e-3);
}

TEST(PlanarCrossCheck, TheDifferenceIsIntegrationErrorItShrinksWithTheStep) {
  // At 4 kHz the Bullet/RK4 difference must shrink roughly 4x (first-order integrator); a
  // modelling difference (a wrong sign, mass or lever arm) would not shrink.
  auto reference = std::make_shared<SawtoothVelocityReference>(
      Eigen::Vector3d(2, 0, 5), Eigen::Vector3d(1, 0, 0), 2.0, 2.0, 4.0, 1, 2.0, 0.0);
  const Deviation at_1khz = compare(planarSetup(1000.0), unsaturatedGains(), reference);
  const Deviation at_4khz = compare(planarSetup(4000.0), unsaturatedGains(), reference);
  // (measured: 3.9x to 4.0x on every coordinate)
  EXPECT_LT(at_4khz.x_m, 0.35 * at_1khz.x_m);
  EXPECT_LT(at_4khz.z_m, 0.35 * at_1khz.z_m);
  EXPECT_LT(at_4khz.theta_rad, 0.35 * at_1khz.theta_rad);
  EXPECT_LT(at_4khz.alpha_rad, 0.35 * at_1khz.alpha_rad);
}

}  // namespace
}  // namespace slungsim
