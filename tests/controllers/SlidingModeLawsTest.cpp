// Unit tests of the shared sliding-mode laws (controllers/SlidingModeLaws.*), Salazar et al. 2024
// Sections 2.3-2.4 as restated in docs/MODEL.md.

#include "controllers/SlidingModeLaws.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

VerticalSlidingModeGains tableOneVertical() {
  return {.k_z_N = 0.44, .lambda_z_1_s = 1.0, .rate_scaled_by_mass = false, .max_tilt_rad = 0.5};
}

TEST(SlidingModeLawsTest, VerticalLawGivesHoverThrustOnTargetAndLevel) {
  // GIVEN a level vehicle at rest on its target
  const PlantModel plant = nominalPlant();
  // WHEN the vertical law is evaluated, THEN u = m_tot g exactly (r1 = 0, cos = 1)
  EXPECT_DOUBLE_EQ(paperVerticalThrust(plant, tableOneVertical(), levelAt(2.0, 5.0),
                                       setpoint(2.0, 5.0), EulerZYX{}),
                   hoverThrust_N(plant));
}

TEST(SlidingModeLawsTest, VerticalLawCompensatesTiltUpToTheLimit) {
  // GIVEN the vehicle on target but pitched by 0.3 rad, then by 1.0 rad (beyond max_tilt = 0.5)
  const PlantModel plant = nominalPlant();
  EulerZYX tilted;
  tilted.pitch_rad = 0.3;
  const double u_03 =
      paperVerticalThrust(plant, tableOneVertical(), levelAt(2.0, 5.0), setpoint(2.0, 5.0), tilted);
  tilted.pitch_rad = 1.0;
  const double u_10 =
      paperVerticalThrust(plant, tableOneVertical(), levelAt(2.0, 5.0), setpoint(2.0, 5.0), tilted);
  // THEN the thrust is m_tot g / cos(theta), with cos held at cos(max_tilt)
  EXPECT_DOUBLE_EQ(u_03, hoverThrust_N(plant) / std::cos(0.3));
  EXPECT_DOUBLE_EQ(u_10, hoverThrust_N(plant) / std::cos(0.5));
}

TEST(SlidingModeLawsTest, HorizontalLawAcceleratesTowardTheTarget) {
  // GIVEN a vehicle at rest 1 m behind its target (e = x - x_d = -1), no feed-forward
  const double a = slidingModeAcceleration(-1.0, 0.0, 0.0, 0.89, 1.0);
  // THEN theta1 = -k atan(-1) > 0 and the desired pitch is its atan over g, inside the clamp
  EXPECT_DOUBLE_EQ(a, 0.89 * std::atan(1.0));
  EXPECT_DOUBLE_EQ(desiredPitchFromAcceleration(a, 9.81, 0.7), std::atan(a / 9.81));
  EXPECT_DOUBLE_EQ(desiredPitchFromAcceleration(100.0, 9.81, 0.7), 0.7);
  // AND a leftward acceleration asks for a negative roll (thrust tilts toward +y)
  EXPECT_LT(desiredRollFromAcceleration(1.0, 0.0, 9.81, 0.7), 0.0);
}

TEST(SlidingModeLawsTest, AttitudeTorqueDrivesTheAngleToItsTarget) {
  // GIVEN zero rate and an angle below its target, THEN the torque is positive; at the target, 0
  EXPECT_GT(slidingModeAttitudeTorque(0.0, 0.0, 0.1, 1.53, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(slidingModeAttitudeTorque(0.1, 0.0, 0.1, 1.53, 20.0), 0.0);
}

}  // namespace
}  // namespace slungsim::test
