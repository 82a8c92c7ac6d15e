// Unit tests of the PX4-style cascade (controllers/PidCascadeController.*).

#include "controllers/PidCascadeController.hpp"

#include <gtest/gtest.h>

#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

TEST(PidCascadeControllerTest, BehindTargetPitchesForward) {
  // GIVEN a level vehicle at rest 1 m behind its target
  PidCascadeController c(nominalPlant(), PidCascadeGains{});
  // WHEN updated
  const Command cmd = c.update(levelAt(1.0, 5.0), setpoint(2.0, 5.0));
  // THEN the desired pitch and the pitch torque are positive; roll and yaw torques are zero
  EXPECT_GT(c.lastDesiredPitch_rad(), 0.0);
  EXPECT_GT(cmd.torque_B_Nm.y(), 0.0);
  EXPECT_NEAR(cmd.torque_B_Nm.x(), 0.0, 1e-12);
  EXPECT_NEAR(cmd.torque_B_Nm.z(), 0.0, 1e-12);
}

TEST(PidCascadeControllerTest, BelowTargetThrustsAboveHover) {
  const PlantModel plant = nominalPlant();
  PidCascadeController c(plant, PidCascadeGains{});
  EXPECT_GT(c.update(levelAt(2.0, 4.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
  c.reset();
  EXPECT_LT(c.update(levelAt(2.0, 6.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
}

TEST(PidCascadeControllerTest, HugeErrorsRespectThrustAndTiltLimits) {
  // GIVEN huge errors for 2 s of updates in both directions
  const PlantModel plant = nominalPlant();
  for (const double sign : {-1.0, 1.0}) {
    PidCascadeController c(plant, PidCascadeGains{});
    Observation o = levelAt(sign * 1e6, -sign * 1e6);
    o.p_W.y() = -sign * 1e6;
    o.v_W = {sign * 1e3, sign * 1e3, -sign * 1e3};
    for (int i = 0; i < 500; ++i) {
      const Command cmd = c.update(o, setpoint(0.0, 0.0));
      // THEN thrust in [0, 4 f_max], desired tilt <= max_tilt_rad, torques bounded
      ASSERT_GE(cmd.thrust_N, 0.0);
      ASSERT_LE(cmd.thrust_N, 4.0 * plant.max_rotor_thrust_N);
      ASSERT_LE(c.lastDesiredTilt_rad(), c.gains().max_tilt_rad + 1e-9);
      ASSERT_LE(cmd.torque_B_Nm.cwiseAbs().maxCoeff(),
                plant.max_rotor_thrust_N * plant.arm_length_m + 1e-12);
    }
    // AND the integrators stayed within their clamps (anti-windup)
    EXPECT_LE(c.velocityIntegral_m_s2().cwiseAbs().maxCoeff(),
              c.gains().max_vel_integral_m_s2 + 1e-12);
    EXPECT_LE(c.rateIntegral_Nm().cwiseAbs().maxCoeff(), c.gains().max_rate_integral_Nm + 1e-12);
  }
}

TEST(PidCascadeControllerTest, IntegratorFreezesWhileTiltSaturated) {
  // GIVEN a vehicle 100 m behind its target: the horizontal demand saturates the tilt
  PidCascadeController c(nominalPlant(), PidCascadeGains{});
  for (int i = 0; i < 250; ++i) c.update(levelAt(-98.0, 5.0), setpoint(2.0, 5.0));
  // THEN the x integrator did not wind up (conditional integration), although the error is huge
  EXPECT_NEAR(c.velocityIntegral_m_s2().x(), 0.0, 1e-12);
  EXPECT_NEAR(c.lastDesiredTilt_rad(), c.gains().max_tilt_rad, 1e-9);
}

TEST(PidCascadeControllerTest, NaNInputGivesHoverAndLeavesStateUntouched) {
  const PlantModel plant = nominalPlant();
  PidCascadeController with_nan(plant, PidCascadeGains{}), clean(plant, PidCascadeGains{});
  const Observation o = levelAt(1.5, 4.5);
  for (int i = 0; i < 10; ++i) {
    with_nan.update(o, setpoint(2.0, 5.0));
    clean.update(o, setpoint(2.0, 5.0));
  }
  // WHEN a NaN observation arrives, THEN hover thrust and zero torque
  const Command fs = with_nan.update(withNaN(o), setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(fs.thrust_N, hoverThrust_N(plant));
  EXPECT_EQ(fs.torque_B_Nm, Eigen::Vector3d::Zero());
  EXPECT_TRUE(fs.fail_safe);  // one fail-safe event, reported to the run
  // AND integrators and derivative memory are not poisoned
  const Command a = with_nan.update(o, setpoint(2.0, 5.0));
  const Command b = clean.update(o, setpoint(2.0, 5.0));
  EXPECT_TRUE(with_nan.velocityIntegral_m_s2().allFinite());
  EXPECT_FALSE(a.fail_safe);
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST(PidCascadeControllerTest, ResetClearsIntegrators) {
  const PlantModel plant = nominalPlant();
  PidCascadeController used(plant, PidCascadeGains{}), fresh(plant, PidCascadeGains{});
  Observation o = levelAt(1.5, 4.5);
  o.w_B = {0.1, -0.2, 0.05};
  for (int i = 0; i < 250; ++i) used.update(o, setpoint(2.0, 5.0));
  ASSERT_GT(used.velocityIntegral_m_s2().norm(), 1e-3);  // the state really changed
  used.reset();
  const Command a = used.update(o, setpoint(2.0, 5.0));
  const Command b = fresh.update(o, setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST(PidCascadeControllerTest, HoldsYaw) {
  // GIVEN the vehicle yawed +0.3 rad from the reference heading, THEN a negative yaw torque
  PidCascadeController c(nominalPlant(), PidCascadeGains{});
  Observation o = levelAt(2.0, 5.0);
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(c.update(o, setpoint(2.0, 5.0)).torque_B_Nm.z(), 0.0);
}

TEST(PidCascadeControllerTest, RejectsInvalidGains) {
  PidCascadeGains g;
  g.max_tilt_rad = 0.0;
  EXPECT_THROW(PidCascadeController(nominalPlant(), g), std::invalid_argument);
  g = PidCascadeGains{};
  g.kp_rate_rp_Nm_s_rad = -1.0;
  EXPECT_THROW(PidCascadeController(nominalPlant(), g), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim::test
