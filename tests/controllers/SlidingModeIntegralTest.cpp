// Integral action on the sliding-mode law's horizontal position error (k_i_x_1_s3, k_i_y_1_s3,
// integral_limit_m_s2; controllers/SlidingModeLaws.hpp PositionIntegral): closed forms for the
// term, the steady-state error under a constant disturbance with and without it, and the
// anti-windup rules.

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/SlidingModeController.hpp"
#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

SlidingModeGains withIntegral(double k_i_1_s3, double limit_m_s2 = 9.81) {
  SlidingModeGains k;
  k.k_i_x_1_s3 = k.k_i_y_1_s3 = k_i_1_s3;
  k.integral_limit_m_s2 = limit_m_s2;
  return k;
}

TEST(SlidingModeIntegralTest,
     GivenAHeldErrorWhenUpdatedThenTheTermIsMinusKiTimesTheErrorsIntegral) {
  // GIVEN k_i = 0.2 1/s^3 and a level vehicle at rest, held 0.5 m behind its target
  const PlantModel plant = nominalPlant();
  const SlidingModeGains k = withIntegral(0.2);
  SlidingModeController c(plant, k);
  const double e_m = -0.5;
  // WHEN updated for 1 s (250 control periods)
  const int n = 250;
  for (int i = 0; i < n; ++i) c.update(levelAt(2.0 + e_m, 5.0), setpoint(2.0, 5.0));
  // THEN the term is -k_i * (n e dt) and the desired pitch is atan(theta1 / g) with
  // theta1 = -k_x atan(lambda_x e) + that term (no velocity error, no feed-forward). Tolerance:
  // n additions of e dt round to a relative 1e-16 each, so 250 of them stay below 1e-13.
  const double term = -k.k_i_x_1_s3 * (n * e_m * plant.control_period_s);
  EXPECT_NEAR(c.lastIntegralAccelX_m_s2(), term, 1e-13);
  EXPECT_NEAR(c.lastIntegralAccelX_m_s2(), 0.1, 1e-13);
  const double theta1 = -k.k_x_m_s2 * std::atan(k.lambda_x_1_s * e_m) + term;
  EXPECT_NEAR(c.lastDesiredPitch_rad(), std::atan(theta1 / plant.gravity_m_s2), 1e-13);
  // AND the lateral axis, with no error, has none
  EXPECT_EQ(c.lastIntegralAccelY_m_s2(), 0.0);
}

/// Steady-state x error of the controller flying a point mass with ideal attitude,
/// x'' = g tan(theta_d) + d, held (ZOH) over each control period, from rest at the target.
struct SteadyState {
  double error_m, velocity_m_s, integral_accel_m_s2;
};
SteadyState flyAgainstConstantDisturbance(const SlidingModeGains& k, double d_m_s2,
                                          double duration_s) {
  const PlantModel plant = nominalPlant();
  SlidingModeController c(plant, k);
  const double dt = plant.control_period_s, g = plant.gravity_m_s2;
  double x = 2.0, v = 0.0;
  const int n = static_cast<int>(std::lround(duration_s / dt));
  for (int i = 0; i < n; ++i) {
    Observation o = levelAt(x, 5.0);
    o.v_W.x() = v;
    c.update(o, setpoint(2.0, 5.0));
    const double a = g * std::tan(c.lastDesiredPitch_rad()) + d_m_s2;  // exact over the period
    x += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
  }
  return {x - 2.0, v, c.lastIntegralAccelX_m_s2()};
}

TEST(SlidingModeIntegralTest, GivenAConstantDisturbanceThenTheIntegratorRemovesTheSteadyError) {
  // GIVEN a constant disturbance d = -1 m/s^2 along x (a steady headwind's drag per unit mass),
  // within what the paper's bounded reaching term can hold (|d| < k_x pi/2 = 1.40 m/s^2)
  const double d = -1.0;
  const SlidingModeGains paper;  // k_i = 0: the published law
  // WHEN the published law flies against it for 150 s
  const SteadyState p = flyAgainstConstantDisturbance(paper, d, 150.0);
  // THEN it settles where -k_x atan(lambda_x e) = -d: e = tan(d / k_x) / lambda_x = -2.085 m.
  // Linearised there the slow pole is -k_x/(1 + (lambda e)^2) lambda = -0.167 1/s, so after 150 s
  // the transient is ~2 m * exp(-25) ~ 3e-11 m; the fixed point of the sampled loop is exact.
  const double closed_form_m = std::tan(d / paper.k_x_m_s2) / paper.lambda_x_1_s;
  EXPECT_NEAR(closed_form_m, -2.0850, 1e-4);
  EXPECT_NEAR(p.error_m, closed_form_m, 1e-8);
  EXPECT_NEAR(p.velocity_m_s, 0.0, 1e-8);
  // AND with integral action (k_i = 0.2) the error goes to zero and the term carries -d.
  // Linearised at e = 0: s^3 + (k_x + 1) s^2 + k_x lambda_x s + k_i, slowest poles
  // -0.28 +- 0.27j 1/s, so after 150 s the transient is below 1e-15 of its size.
  const SteadyState i = flyAgainstConstantDisturbance(withIntegral(0.2), d, 150.0);
  EXPECT_NEAR(i.error_m, 0.0, 1e-8);
  EXPECT_NEAR(i.velocity_m_s, 0.0, 1e-8);
  EXPECT_NEAR(i.integral_accel_m_s2, -d, 1e-8);
}

TEST(SlidingModeIntegralTest, GivenADisturbanceBeyondTheReachingTermThenOnlyTheIntegratorHolds) {
  // GIVEN d = -3 m/s^2: beyond k_x pi/2 = 1.40 m/s^2, so the published law has no fixed point
  // (the README's outdoor drift), but within the integral bound (9.81 m/s^2)
  const double d = -3.0;
  const SteadyState p = flyAgainstConstantDisturbance(SlidingModeGains{}, d, 60.0);
  const SteadyState i = flyAgainstConstantDisturbance(withIntegral(0.2), d, 150.0);
  // THEN the published law drifts downwind at the speed where -k_x atan(.) - e_dot balances d:
  // e_dot -> d + k_x pi/2 = -1.60 m/s (atan saturated), while the integrator holds the target
  EXPECT_NEAR(p.velocity_m_s, d + SlidingModeGains{}.k_x_m_s2 * M_PI / 2, 0.05);
  EXPECT_LT(p.error_m, -50.0);
  EXPECT_NEAR(i.error_m, 0.0, 1e-6);
  EXPECT_NEAR(i.integral_accel_m_s2, -d, 1e-6);
}

TEST(SlidingModeIntegralTest, GivenALongSaturationThenTheTermStaysAtItsBoundAndUnwindsAtOnce) {
  // GIVEN k_i = 0.2 and a bound of 1 m/s^2; the vehicle held 10 m behind for 100 s
  const PlantModel plant = nominalPlant();
  SlidingModeController c(plant, withIntegral(0.2, 1.0));
  for (int i = 0; i < 25000; ++i) c.update(levelAt(-8.0, 5.0), setpoint(2.0, 5.0));
  // THEN the term sits at the bound (the unbounded sum would ask for 200 m/s^2)
  EXPECT_DOUBLE_EQ(c.lastIntegralAccelX_m_s2(), 1.0);
  // WHEN the error reverses (10 m ahead) THEN the first update already moves the term down by
  // k_i e dt = 0.2 * 10 * 0.004 = 0.008 m/s^2: it unwinds from the bound, not from 200
  c.update(levelAt(12.0, 5.0), setpoint(2.0, 5.0));
  EXPECT_NEAR(c.lastIntegralAccelX_m_s2(), 1.0 - 0.008, 1e-12);
}

TEST(SlidingModeIntegralTest, GivenTheTiltClampReachedThenTheIntegratorStopsPushing) {
  // GIVEN a bound far above what the tilt clamp allows (g tan(pi/4) = 9.81 m/s^2)
  const PlantModel plant = nominalPlant();
  const SlidingModeGains k = withIntegral(0.2, 1000.0);
  SlidingModeController c(plant, k);
  // WHEN held 10 m behind for 100 s
  for (int i = 0; i < 25000; ++i) c.update(levelAt(-8.0, 5.0), setpoint(2.0, 5.0));
  // THEN integration stopped once the demand passed the clamp: the demand is then at most one
  // step (k_i e dt = 0.008 m/s^2) beyond g tan(max_tilt), and the pitch is at the clamp
  const double base = -k.k_x_m_s2 * std::atan(-10.0);  // 1.31 m/s^2 from the reaching term
  const double max_accel = plant.gravity_m_s2 * std::tan(k.max_tilt_rad);
  const double demand = base + c.lastIntegralAccelX_m_s2();
  EXPECT_GT(demand, max_accel);
  EXPECT_LE(demand, max_accel + 0.008 + 1e-12);
  EXPECT_DOUBLE_EQ(c.lastDesiredPitch_rad(), k.max_tilt_rad);
}

TEST(SlidingModeIntegralTest, TheRegisteredDefaultIsThePapersLawAndThePresetTurnsItOn) {
  const ControllerEntry* sm = ControllerRegistry::builtIn().find("sliding-mode");
  ASSERT_NE(sm, nullptr);
  const GainValues defaults = sm->resolveGains("", {});
  EXPECT_EQ(defaults.at("k_i_x_1_s3"), 0.0);
  EXPECT_EQ(defaults.at("k_i_y_1_s3"), 0.0);
  const GainValues preset = sm->resolveGains("position-integral", {});
  EXPECT_EQ(preset.at("k_i_x_1_s3"), 0.2);
  EXPECT_EQ(preset.at("k_i_y_1_s3"), 0.2);
  EXPECT_THROW(sm->resolveGains("", {{"k_i_x_1_s3", -0.1}}), std::invalid_argument);
  EXPECT_THROW(sm->resolveGains("", {{"integral_limit_m_s2", 0.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim::test
