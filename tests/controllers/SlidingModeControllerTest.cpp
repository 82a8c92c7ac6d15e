// Unit tests of the paper's sliding-mode controller (controllers/SlidingModeController.*).

#include "controllers/SlidingModeController.hpp"

#include <gtest/gtest.h>

#include "controllers/ControllerRegistry.hpp"
#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

TEST(SlidingModeControllerTest, BehindTargetPitchesForward) {
  // GIVEN a level vehicle at rest 1 m behind its target (x < x_d)
  SlidingModeController c(nominalPlant(), SlidingModeGains{});
  // WHEN updated
  const Command cmd = c.update(levelAt(1.0, 5.0), setpoint(2.0, 5.0));
  // THEN the desired pitch is positive (toward +x) and so is the pitch torque
  EXPECT_GT(c.lastDesiredPitch_rad(), 0.0);
  EXPECT_GT(cmd.torque_B_Nm.y(), 0.0);
}

TEST(SlidingModeControllerTest, BelowTargetThrustsAboveHover) {
  // GIVEN a level vehicle at rest 1 m below its target
  const PlantModel plant = nominalPlant();
  SlidingModeController c(plant, SlidingModeGains{});
  // WHEN updated, THEN the thrust exceeds (M+m) g; above the target it is below
  EXPECT_GT(c.update(levelAt(2.0, 4.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
  c.reset();
  EXPECT_LT(c.update(levelAt(2.0, 6.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
}

TEST(SlidingModeControllerTest, HugeErrorsStaySaturated) {
  // GIVEN huge position and velocity errors in every direction
  const PlantModel plant = nominalPlant();
  for (const double sign : {-1.0, 1.0}) {
    SlidingModeController c(plant, SlidingModeGains{});
    Observation o = levelAt(sign * 1e6, -sign * 1e6);
    o.v_W = {sign * 1e3, -sign * 1e3, sign * 1e3};
    o.p_W.y() = sign * 1e6;
    // WHEN updated
    const Command cmd = c.update(o, setpoint(0.0, 0.0));
    // THEN thrust in [0, 4 f_max] and the desired tilt within max_tilt_rad
    EXPECT_GE(cmd.thrust_N, 0.0);
    EXPECT_LE(cmd.thrust_N, 4.0 * plant.max_rotor_thrust_N);
    EXPECT_LE(std::abs(c.lastDesiredPitch_rad()), c.gains().max_tilt_rad + 1e-12);
    EXPECT_LE(std::abs(c.lastDesiredRoll_rad()), c.gains().max_tilt_rad + 1e-12);
    EXPECT_TRUE(cmd.torque_B_Nm.allFinite());
  }
}

TEST(SlidingModeControllerTest, NaNInputGivesHoverAndDoesNotPoisonTheIntegral) {
  // GIVEN two controllers; one sees a NaN observation between two valid ones
  const PlantModel plant = nominalPlant();
  SlidingModeController with_nan(plant, SlidingModeGains{}), clean(plant, SlidingModeGains{});
  Observation o = levelAt(1.5, 4.0);
  o.alpha_rad = 0.2;  // feeds the alpha integral
  with_nan.update(o, setpoint(2.0, 5.0));
  clean.update(o, setpoint(2.0, 5.0));
  // WHEN the NaN arrives
  const Command fail_safe = with_nan.update(withNaN(o), setpoint(2.0, 5.0));
  // THEN the documented fail-safe: hover thrust (M+m) g, zero torque
  EXPECT_DOUBLE_EQ(fail_safe.thrust_N, hoverThrust_N(plant));
  EXPECT_EQ(fail_safe.torque_B_Nm, Eigen::Vector3d::Zero());
  // AND it says so (one fail-safe event for the run to count); valid updates do not
  EXPECT_TRUE(fail_safe.fail_safe);
  // AND the next valid update matches the controller that never saw it (state untouched)
  const Command a = with_nan.update(o, setpoint(2.0, 5.0));
  const Command b = clean.update(o, setpoint(2.0, 5.0));
  EXPECT_FALSE(a.fail_safe);
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
  EXPECT_DOUBLE_EQ(with_nan.lastDesiredX_m(), clean.lastDesiredX_m());
}

TEST(SlidingModeControllerTest, ResetClearsTheAlphaIntegral) {
  // GIVEN a controller that has integrated alpha for 1 s
  const PlantModel plant = nominalPlant();
  SlidingModeController used(plant, SlidingModeGains{});
  Observation o = levelAt(1.5, 4.0);
  o.alpha_rad = 0.3;
  for (int i = 0; i < 250; ++i) used.update(o, setpoint(2.0, 5.0));
  ASSERT_GT(std::abs(used.lastDesiredX_m() - 2.0), 0.05);  // the state really changed
  // WHEN reset and updated once
  used.reset();
  SlidingModeController fresh(plant, SlidingModeGains{});
  const Command a = used.update(o, setpoint(2.0, 5.0));
  const Command b = fresh.update(o, setpoint(2.0, 5.0));
  // THEN its output equals a fresh controller's
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST(SlidingModeControllerTest, RejectsInvalidTiltLimit) {
  SlidingModeGains g;
  g.max_tilt_rad = 2.0;
  EXPECT_THROW(SlidingModeController(nominalPlant(), g), std::invalid_argument);
}

// Hover at the target with the rod swung to alpha(0) = 0.3 rad; lambda_theta = 20 (default).
PlanarRun swingDecay(double k_alpha) {
  SlidingModeGains g;
  g.lambda_theta_1_s = 20.0;
  g.k_alpha_m_s_rad = k_alpha;
  SlidingModeController c(nominalPlant(), g);
  SetpointTrajectory ref(2.0, 5.0);
  PlanarState s;
  s.x_m = 2.0;
  s.z_m = 5.0;
  s.alpha_rad = 0.3;
  return runPlanar(c, ref, s, 4.0);
}

TEST(SlidingModeControllerTest, AlphaFeedbackDampsTheSwing) {
  // GIVEN hover with alpha(0) = 0.3 rad, k_alpha = 1, lambda_theta = 20
  // WHEN flown on the planar model (RK4 1 kHz, control 250 Hz)
  const PlanarRun run = swingDecay(1.0);
  // THEN the |alpha| envelope is below 0.03 rad from 1.5 s on (MODEL.md: about 0.02 at 1 s;
  //      the predicted decay rate k_alpha/(2 l) = 2.5 1/s gives 0.3 e^-3.75 = 0.007 at 1.5 s)
  ASSERT_FALSE(run.diverged);
  EXPECT_LT(run.maxAbsAlpha(1.5, 4.0), 0.03);
}

TEST(SlidingModeControllerTest, WithoutAlphaFeedbackTheSwingPersists) {
  // GIVEN the same start with k_alpha = 0 ("without alpha feedback")
  const PlanarRun run = swingDecay(0.0);
  // THEN the swing is still above 0.15 rad after 3 s (MODEL.md: about 0.19 rad);
  //      the window [3, 4] s spans more than one 0.77 s period
  ASSERT_FALSE(run.diverged);
  EXPECT_GT(run.maxAbsAlpha(3.0, 4.0), 0.15);
}

TEST(SlidingModeControllerTest, RegistryBuildsPresets) {
  // GIVEN the registry, WHEN the paper-literal preset is built, THEN lambda_theta = 1
  auto c = ControllerRegistry::builtIn().make("sliding-mode", "paper-literal", {}, nominalPlant());
  auto* smc = dynamic_cast<SlidingModeController*>(c.get());
  ASSERT_NE(smc, nullptr);
  EXPECT_DOUBLE_EQ(smc->gains().lambda_theta_1_s, 1.0);
}

}  // namespace
}  // namespace slungsim::test
