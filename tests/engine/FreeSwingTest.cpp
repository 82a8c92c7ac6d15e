// Free swing of the slung mass under a hovering vehicle, against the closed form of MODEL.md:
// with the hinge at the CoM and u = (M+m) g, tau = 0, the base recoils and
//   omega^2 = m_L g l_c / (I_c + m_L l_c^2 M / (M + m_L))
// which for a point mass on a massless rod (I_c = 0, l_c = l) is (g/l)(M+m)/M, not g/l.

#include <gtest/gtest.h>

#include <cmath>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

/// Period from upward zero crossings of alpha (linear interpolation between samples).
double measuredPeriod_s(const std::vector<SimSample>& s) {
  std::vector<double> crossings;
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i - 1].vehicles.front().alpha_rad < 0 && s[i].vehicles.front().alpha_rad >= 0) {
      const double f = -s[i - 1].vehicles.front().alpha_rad /
                       (s[i].vehicles.front().alpha_rad - s[i - 1].vehicles.front().alpha_rad);
      crossings.push_back(s[i - 1].t_s + f * (s[i].t_s - s[i - 1].t_s));
    }
  }
  EXPECT_GE(crossings.size(), 10u);
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

double peakAlpha(const std::vector<SimSample>& s, double from_s, double to_s) {
  double peak = 0;
  for (const SimSample& x : s) {
    if (x.t_s >= from_s && x.t_s <= to_s)
      peak = std::max(peak, std::abs(x.vehicles.front().alpha_rad));
  }
  return peak;
}

TEST(FreeSwing, PointMassPeriodMatchesRecoilClosedFormWithinPointOnePercent) {
  // GIVEN the paper's vehicle and payload, hinge at the CoM, hover thrust, no torque
  SimulationSetup setup = testing::freeSwingSetup(0.01);
  setup.sim.duration_s = 20.0;
  // WHEN it swings freely for 20 s
  const auto run = testing::runOpenLoop(setup, {});
  ASSERT_EQ(run.result.status, RunStatus::Completed) << run.result.message;
  // THEN the small-angle period is 2 pi / sqrt((g/l)(M+m)/M) within 0.1 %
  const double M = 0.6, m = 0.1, l = 0.2, g = 9.81;
  const double expected_period_s = 2 * M_PI / std::sqrt(g / l * (M + m) / M);
  EXPECT_NEAR(measuredPeriod_s(run.samples), expected_period_s, 1e-3 * expected_period_s);
  // ... and is clearly not the fixed-pivot period 2 pi sqrt(l/g) (7.4 % longer)
  EXPECT_GT(std::abs(measuredPeriod_s(run.samples) - 2 * M_PI * std::sqrt(l / g)), 0.03);
}

TEST(FreeSwing, AmplitudeDoesNotDecayOverTwentySeconds) {
  // GIVEN a free swing of 0.05 rad (with Bullet's default 0.04 damping it decays to 68 % in 20 s,
  // measured)
  SimulationSetup setup = testing::freeSwingSetup(0.05);
  setup.sim.duration_s = 20.0;
  const auto run = testing::runOpenLoop(setup, {});
  ASSERT_EQ(run.result.status, RunStatus::Completed);
  // THEN the peak |alpha| in the last two seconds equals the first two within 0.5 %
  const double early = peakAlpha(run.samples, 0.0, 2.0);
  const double late = peakAlpha(run.samples, 18.0, 20.0);
  EXPECT_NEAR(early, 0.05, 1e-4);
  EXPECT_NEAR(late / early, 1.0, 5e-3);
}

TEST(FreeSwing, BobAndRodInertiaEnterThePeriodAsTheCompoundPendulumPredicts) {
  // GIVEN a 0.03 m solid-sphere bob and a 0.02 kg rod
  SimulationSetup setup = testing::freeSwingSetup(0.01);
  setup.payload.bob_radius_m = 0.03;
  setup.payload.rod_mass_kg = 0.02;
  setup.sim.duration_s = 20.0;
  const auto run = testing::runOpenLoop(setup, {});
  ASSERT_EQ(run.result.status, RunStatus::Completed);
  // THEN the period equals the compound pendulum on a recoiling base (derived independently
  // here, about the hinge): omega^2 = (m l + m_r l/2) g / (J_h - (m l + m_r l/2)^2 / (M + m_L))
  const double M = 0.6, m = 0.1, mr = 0.02, l = 0.2, r = 0.03, g = 9.81;
  const double first_moment = m * l + mr * l / 2;
  const double J_hinge = 0.4 * m * r * r + m * l * l + mr * l * l / 3;
  const double omega2 = first_moment * g / (J_hinge - first_moment * first_moment / (M + m + mr));
  const double expected_period_s = 2 * M_PI / std::sqrt(omega2);
  EXPECT_NEAR(measuredPeriod_s(run.samples), expected_period_s, 1e-3 * expected_period_s);
}

TEST(FreeSwing, PositiveAlphaMeansTheMassIsTowardPlusX) {
  // GIVEN alpha(0) = +0.2 rad
  SimulationSetup setup = testing::freeSwingSetup(0.2);
  setup.sim.duration_s = 0.01;
  const auto run = testing::runOpenLoop(setup, {});
  // THEN the mass sits at x + l sin(alpha), z - l cos(alpha) (MODEL.md)
  const SimSample& s0 = run.samples.front();
  EXPECT_NEAR(s0.vehicles.front().alpha_rad, 0.2, 1e-12);
  EXPECT_NEAR(s0.body.p_mass_W.x() - s0.body.vehicles.front().p_W.x(), 0.2 * std::sin(0.2), 1e-12);
  EXPECT_NEAR(s0.body.p_mass_W.z() - s0.body.vehicles.front().p_W.z(), -0.2 * std::cos(0.2), 1e-12);
  // ... and gravity pulls it back: alpha decreases, the vehicle recoils toward +x
  const SimSample& s1 = run.samples.back();
  EXPECT_LT(s1.vehicles.front().alpha_rad, 0.2);
  EXPECT_GT(s1.body.vehicles.front().v_W.x(), 0.0);
}

}  // namespace
}  // namespace slungsim
