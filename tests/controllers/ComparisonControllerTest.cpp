// Unit tests of the Section 3.4 / [37] comparison law (controllers/ComparisonController.*).

#include "controllers/ComparisonController.hpp"

#include <gtest/gtest.h>

#include "controllers/ControllerRegistry.hpp"
#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

TEST(ComparisonControllerTest, BehindTargetGetsPositivePitchTorque) {
  // GIVEN a level vehicle at rest 1 m behind its target (e_x = x - x_d < 0)
  ComparisonController c(nominalPlant(), ComparisonGains{});
  // WHEN updated
  const Command cmd = c.update(levelAt(1.0, 5.0), setpoint(2.0, 5.0));
  // THEN gamma_a < 0 and the torque pitches it forward (positive), toward the target
  EXPECT_LT(c.lastSurface_rad_s(), 0.0);
  EXPECT_GT(cmd.torque_B_Nm.y(), 0.0);
  // AND ahead of the target the torque is negative
  EXPECT_LT(c.update(levelAt(3.0, 5.0), setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0);
}

TEST(ComparisonControllerTest, PitchedForwardAtTargetGetsNegativeTorque) {
  // GIVEN the vehicle at its target but pitched +0.1 rad
  ComparisonController c(nominalPlant(), ComparisonGains{});
  Observation o = levelAt(2.0, 5.0);
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  // WHEN updated, THEN the torque levels it (negative)
  EXPECT_LT(c.update(o, setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0);
}

TEST(ComparisonControllerTest, BelowTargetThrustsAboveHover) {
  const PlantModel plant = nominalPlant();
  ComparisonController c(plant, ComparisonGains{});
  // GIVEN a level vehicle 1 m below / above its target, THEN thrust above / below hover
  EXPECT_GT(c.update(levelAt(2.0, 4.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
  EXPECT_LT(c.update(levelAt(2.0, 6.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
}

TEST(ComparisonControllerTest, HugeErrorsStaySaturated) {
  // GIVEN huge errors; THEN thrust in [0, 4 f_max] and |torque| <= f_max d on every axis
  const PlantModel plant = nominalPlant();
  ComparisonController c(plant, ComparisonGains{});
  for (const double sign : {-1.0, 1.0}) {
    Observation o = levelAt(sign * 1e6, -sign * 1e6);
    o.p_W.y() = sign * 1e6;
    o.v_W = {sign * 1e3, sign * 1e3, -sign * 1e3};
    o.w_B = {sign * 1e3, -sign * 1e3, 0.0};
    const Command cmd = c.update(o, setpoint(0.0, 0.0));
    EXPECT_GE(cmd.thrust_N, 0.0);
    EXPECT_LE(cmd.thrust_N, 4.0 * plant.max_rotor_thrust_N);
    const double tau_max = plant.max_rotor_thrust_N * plant.arm_length_m;
    EXPECT_LE(std::abs(cmd.torque_B_Nm.x()), tau_max + 1e-12);
    EXPECT_LE(std::abs(cmd.torque_B_Nm.y()), tau_max + 1e-12);
    EXPECT_TRUE(cmd.torque_B_Nm.allFinite());
  }
}

TEST(ComparisonControllerTest, NaNInputGivesHover) {
  // GIVEN a NaN observation, THEN hover thrust and zero torque (the law is static otherwise)
  const PlantModel plant = nominalPlant();
  ComparisonController c(plant, ComparisonGains{});
  const Command cmd = c.update(withNaN(levelAt(1.0, 4.0)), setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(cmd.thrust_N, hoverThrust_N(plant));
  EXPECT_EQ(cmd.torque_B_Nm, Eigen::Vector3d::Zero());
  EXPECT_TRUE(cmd.fail_safe);  // one fail-safe event, reported to the run
  Reference bad = setpoint(2.0, 5.0);
  bad.v_W.z() = NAN;
  EXPECT_DOUBLE_EQ(c.update(levelAt(1.0, 4.0), bad).thrust_N, hoverThrust_N(plant));
  EXPECT_TRUE(c.update(levelAt(1.0, 4.0), bad).fail_safe);
  EXPECT_FALSE(c.update(levelAt(1.0, 4.0), setpoint(2.0, 5.0)).fail_safe);
}

TEST(ComparisonControllerTest, ResetGivesFreshOutput) {
  const PlantModel plant = nominalPlant();
  ComparisonController used(plant, ComparisonGains{}), fresh(plant, ComparisonGains{});
  Observation o = levelAt(1.0, 4.0);
  o.alpha_rad = 0.2;
  for (int i = 0; i < 100; ++i) used.update(o, setpoint(2.0, 5.0));
  used.reset();
  EXPECT_DOUBLE_EQ(used.lastSurface_rad_s(), 0.0);
  const Command a = used.update(o, setpoint(2.0, 5.0));
  const Command b = fresh.update(o, setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST(ComparisonControllerTest, IgnoresAlpha) {
  // GIVEN two observations differing only in alpha, THEN the same command (no alpha feedback)
  ComparisonController c(nominalPlant(), ComparisonGains{});
  Observation o = levelAt(1.0, 4.0);
  const Command a = c.update(o, setpoint(2.0, 5.0));
  o.alpha_rad = 0.3;
  o.alpha_rate_rad_s = -1.0;
  const Command b = c.update(o, setpoint(2.0, 5.0));
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST(ComparisonControllerTest, DefaultSurfaceIsHurwitz) {
  // GIVEN the surface polynomial s^3 + lambda_a s^2 + g c_v s + lambda_a g c_p (small-angle,
  //       lumped vehicle), THEN the defaults satisfy Routh (a2 a1 > a0) with 10 % margin
  //       (the literal c_p = c_v = 1 sits exactly on the boundary: poles at +-j sqrt(g))
  const ComparisonGains d;
  const double g = 9.81;
  const double a2 = d.lambda_a_1_s, a1 = g * d.velocity_weight_rad_s_m,
               a0 = d.lambda_a_1_s * g * d.position_weight_rad_m;
  EXPECT_GT(a2 * a1 - a0, 0.1 * a0);
}

TEST(ComparisonControllerTest, PaperLiteralWeightsDoNotSettle) {
  // GIVEN the "paper-literal" preset (c_p = c_v = 1) from the paper's hover start
  auto c = ControllerRegistry::builtIn().make("comparison-37", "paper-literal", {}, nominalPlant());
  SetpointTrajectory ref(2.0, 5.0);
  // WHEN flown for 10 s on the planar model
  const PlanarRun run = runPlanar(*c, ref, paperHoverStart(), 10.0);
  // THEN the position has not settled: |e_x| still exceeds 0.3 m in [8, 10] s (documents why the
  //      default weights differ from the literal reading)
  const double ex =
      run.maxOf(8.0, 10.0, [](const PlanarSample& s) { return std::abs(s.state.x_m - 2.0); });
  EXPECT_TRUE(run.diverged || ex > 0.3);
}

TEST(ComparisonControllerTest, RejectsInvalidGains) {
  ComparisonGains g;
  g.k_a_1_s = 0.0;
  EXPECT_THROW(ComparisonController(nominalPlant(), g), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim::test
