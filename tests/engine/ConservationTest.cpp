// Conservation laws of the multibody with gravity off and rotors off: total linear momentum is
// conserved exactly by the dynamics (no external force); energy is conserved up to the
// integrator's error (semi-implicit Euler: bounded, no drift).

#include <gtest/gtest.h>

#include <cstdio>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

SimulationSetup tumblingSetup(bool beta_enabled) {
  SimulationSetup s;
  s.sim.gravity_m_s2 = 0.0;
  s.sim.duration_s = 5.0;
  s.payload.alpha_limit_enabled = false;
  s.payload.beta_enabled = beta_enabled;
  s.payload.hinge_offset_m = 0.05;  // off-CoM hinge couples rod and body rotation
  s.payload.bob_radius_m = 0.02;
  s.vehicles[0].initial.p_W_m = {0, 0, 0};
  s.vehicles[0].initial.v_W_m_s = {1.0, 0.5, -0.3};
  s.vehicles[0].initial.w_B_rad_s = {0.3, -0.5, 0.2};
  s.vehicles[0].initial.pitch_rad = 0.05;
  s.vehicles[0].initial.alpha_rad = 0.3;
  s.vehicles[0].initial.alpha_rate_rad_s = 2.0;
  s.vehicles[0].initial.beta_rad = beta_enabled ? -0.2 : 0.0;
  s.vehicles[0].initial.beta_rate_rad_s = beta_enabled ? 1.0 : 0.0;
  return s;
}

class Conservation : public ::testing::TestWithParam<bool> {};

struct ConservationErrors {
  double momentum_rel = 0.0;        ///< max |P(t) - P(0)| / |P(0)|
  double energy_rel = 0.0;          ///< max |E(t) - E(0)| / E(0)
  double momentum_drift_rel = 0.0;  ///< |mean P over the last second - P(0)| / |P(0)|
};

ConservationErrors measure(bool beta_enabled, double physics_hz) {
  SimulationSetup setup = tumblingSetup(beta_enabled);
  setup.sim.rates.physics_rate_hz = physics_hz;
  auto controller = std::make_unique<ConstantController>(plantModelFor(setup),
                                                         ConstantGains{0.0, 0.0, {0, 0, 0}});
  Simulation sim(setup, std::move(controller), std::make_shared<testing::HoldStill>());
  const Eigen::Vector3d p0 = sim.vehicle().linearMomentum_W();
  const double e0 = sim.vehicle().mechanicalEnergy_J();
  ConservationErrors err;
  Eigen::Vector3d last_second_sum = Eigen::Vector3d::Zero();
  int last_second_count = 0;
  while (sim.step()) {
    const Eigen::Vector3d p = sim.vehicle().linearMomentum_W();
    err.momentum_rel = std::max(err.momentum_rel, (p - p0).norm() / p0.norm());
    err.energy_rel =
        std::max(err.energy_rel, std::abs(sim.vehicle().mechanicalEnergy_J() - e0) / e0);
    if (sim.time_s() > setup.sim.duration_s - 1.0) {
      last_second_sum += p;
      ++last_second_count;
    }
  }
  err.momentum_drift_rel = (last_second_sum / last_second_count - p0).norm() / p0.norm();
  return err;
}

TEST_P(Conservation, LinearMomentumIsConservedWithoutGravityAndThrust) {
  // GIVEN a tumbling vehicle with a swinging payload (off-CoM hinge), no gravity, rotors off
  // WHEN it is integrated for 5 s at 1 kHz and at 4 kHz
  const ConservationErrors at_1khz = measure(GetParam(), 1000.0);
  const ConservationErrors at_4khz = measure(GetParam(), 4000.0);
  // THEN the momentum never leaves 0.1 % of its initial value. Bullet integrates generalized
  // coordinates with semi-implicit Euler, which conserves the Cartesian momentum only up to an
  // O(dt) oscillating error, so we also require that error to shrink ~linearly with dt (a
  // modelling error, e.g. a wrong force or a missing inertia, would not shrink) ...
  EXPECT_LT(at_1khz.momentum_rel, 1e-3);
  EXPECT_LT(at_4khz.momentum_rel, 0.4 * at_1khz.momentum_rel);
  // ... with no drift: the last second's mean momentum stays within 3e-4 of the start (the
  // size of the O(dt) error itself; it does not grow with time)
  EXPECT_LT(at_1khz.momentum_drift_rel, 3e-4);
  // ... and energy: semi-implicit Euler keeps it within a bounded O(dt) error (no secular
  // drift). Its constant, from the 4 kHz runs: C = 2.6e-5 / 0.25 ms = 0.11 /s (alpha) and
  // 2.2e-5 / 0.25 ms = 0.087 /s (alpha+beta), predicting C dt = 1.1e-4 and 8.7e-5 at 1 kHz
  // (measured 1.06e-4 and 8.7e-5, the README's 0.011 %). Bound: 3e-4, ~3x the prediction; and
  // the error must fall with dt as the first order says (a dissipative or energy-injecting
  // force would leave an error that does not shrink).
  EXPECT_LT(at_1khz.energy_rel, 3e-4);
  EXPECT_LT(at_4khz.energy_rel, 0.4 * at_1khz.energy_rel);
  std::printf(
      "momentum error %.3g (1 kHz) %.3g (4 kHz), drift %.3g, energy %.3g (1 kHz) %.3g (4 kHz)\n",
      at_1khz.momentum_rel, at_4khz.momentum_rel, at_1khz.momentum_drift_rel, at_1khz.energy_rel,
      at_4khz.energy_rel);
}

INSTANTIATE_TEST_SUITE_P(AlphaOnlyAndAlphaBeta, Conservation, ::testing::Values(false, true));

TEST(Conservation, MomentumEqualsTheSumOverBodiesComputedFromPositions) {
  // GIVEN the same tumbling system, WHEN it is stepped, THEN the momentum reported by the model
  // equals the finite-difference momentum of vehicle and mass positions (independent check of
  // the reported point velocities), point mass case.
  SimulationSetup setup = tumblingSetup(false);
  setup.payload.bob_radius_m = 0.0;
  auto controller = std::make_unique<ConstantController>(plantModelFor(setup),
                                                         ConstantGains{0.0, 0.0, {0, 0, 0}});
  Simulation sim(setup, std::move(controller), std::make_shared<testing::HoldStill>());
  for (int i = 0; i < 500; ++i) sim.step();
  const BodyKinematics k0 = sim.vehicle().kinematics();
  sim.step();
  const BodyKinematics k1 = sim.vehicle().kinematics();
  const double dt = 1e-3;
  const Eigen::Vector3d fd = 0.6 * (k1.vehicles.front().p_W - k0.vehicles.front().p_W) / dt +
                             0.1 * (k1.p_mass_W - k0.p_mass_W) / dt;
  // Semi-implicit Euler: positions advance with the new velocities, so compare with them.
  EXPECT_LT((fd - sim.vehicle().linearMomentum_W()).norm(), 1e-3 * fd.norm());
}

}  // namespace
}  // namespace slungsim
