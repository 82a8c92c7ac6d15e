#include "engine/ConstantWind.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace slungsim {
namespace {

TEST(ConstantWindTest, GivenVector_WhenSampledAnywhereAnytime_ThenReturnsTheVector) {
  // GIVEN a constant wind vector
  const ConstantWind wind(Eigen::Vector3d(1.0, -2.0, 0.5));
  // WHEN sampled at different times and points
  // THEN it is the same vector (exact)
  EXPECT_EQ(wind.velocity_W(0.0, Eigen::Vector3d::Zero()), Eigen::Vector3d(1.0, -2.0, 0.5));
  EXPECT_EQ(wind.velocity_W(12.3, Eigen::Vector3d(5.0, 1.0, 9.0)), Eigen::Vector3d(1.0, -2.0, 0.5));
}

TEST(ConstantWindTest, GivenWindFromAzimuthZero_ThenItBlowsTowardMinusX) {
  // GIVEN 10 m/s from azimuth 0° (from +x)  THEN the air moves toward -x
  const auto wind = ConstantWind::fromSpeedAndAzimuth(10.0, 0.0);
  EXPECT_TRUE(wind.meanVelocity_W_m_s().isApprox(Eigen::Vector3d(-10.0, 0.0, 0.0), 1e-12));
}

TEST(ConstantWindTest, GivenWindFromAzimuth90_ThenItBlowsTowardMinusY) {
  const auto wind = ConstantWind::fromSpeedAndAzimuth(4.0, 90.0);
  EXPECT_NEAR(wind.meanVelocity_W_m_s().x(), 0.0, 1e-12);
  EXPECT_NEAR(wind.meanVelocity_W_m_s().y(), -4.0, 1e-12);
  EXPECT_EQ(wind.meanVelocity_W_m_s().z(), 0.0);
}

TEST(ConstantWindTest, GivenWindFromAzimuth180_ThenItIsATailwindAlongPlusX) {
  const auto wind = ConstantWind::fromSpeedAndAzimuth(3.0, 180.0);
  EXPECT_TRUE(wind.meanVelocity_W_m_s().isApprox(Eigen::Vector3d(3.0, 0.0, 0.0), 1e-12));
}

TEST(ConstantWindTest, GivenNegativeSpeed_ThenThrowsNamingTheField) {
  try {
    (void)ConstantWind::fromSpeedAndAzimuth(-1.0, 0.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.mean.speed_m_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace slungsim
