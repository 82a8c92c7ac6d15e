// The mechanical bound |alpha| < pi/4 on the hinge is a joint-limit constraint.

#include <gtest/gtest.h>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

double maxHingeAngle(const std::vector<SimSample>& samples) {
  double peak = 0;
  for (const SimSample& s : samples)
    peak = std::max(peak, std::abs(s.vehicles.front().hinge_alpha_rad));
  return peak;
}

SimulationSetup fastSwing() {
  // From alpha = 0.5 rad with 6 rad/s the free swing would pass pi/4 by more than 0.1 rad.
  SimulationSetup s = testing::freeSwingSetup(0.5);
  s.vehicles[0].initial.alpha_rate_rad_s = 6.0;
  s.sim.duration_s = 2.0;
  return s;
}

TEST(JointLimit, StopsTheRodAtPiOverFour) {
  // GIVEN a swing energetic enough to pass pi/4, limit on (default)
  const auto run = testing::runOpenLoop(fastSwing(), {});
  ASSERT_EQ(run.result.status, RunStatus::Completed);
  // THEN the hinge angle stays within pi/4 plus the constraint's slop (< 0.02 rad)
  EXPECT_LT(maxHingeAngle(run.samples), M_PI / 4 + 0.02);
  EXPECT_GT(maxHingeAngle(run.samples), M_PI / 4 - 0.02);  // ... and it did reach the stop
}

TEST(JointLimit, CanBeSwitchedOff) {
  SimulationSetup setup = fastSwing();
  setup.payload.alpha_limit_enabled = false;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_GT(maxHingeAngle(run.samples), M_PI / 4 + 0.1);
}

TEST(JointLimit, FatalLimitEndsTheRunWithRodLimitHit) {
  SimulationSetup setup = fastSwing();
  setup.payload.alpha_limit_fatal = true;
  const auto run = testing::runOpenLoop(setup, {});
  EXPECT_EQ(run.result.status, RunStatus::RodLimitHit);
  EXPECT_LT(run.result.t_end_s, 1.0);
  EXPECT_FALSE(run.samples.empty());  // telemetry up to the hit is kept
}

}  // namespace
}  // namespace slungsim
