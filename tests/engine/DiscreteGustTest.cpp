#include "engine/DiscreteGust.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {
namespace {

const Eigen::Vector3d kAmplitude(4.0, -2.0, 1.0);

double oneMinusCos(double tau, double d) {
  return 0.5 * (1.0 - std::cos(std::numbers::pi * tau / d));
}

TEST(DiscreteGustTest, GivenRampHoldGust_WhenSampled_ThenMatchesOneMinusCosineThenHolds) {
  // GIVEN onset 2 s, ramp 1.5 s, amplitude V_m
  const DiscreteGust gust(GustShape::RampHold, 2.0, 1.5, kAmplitude);
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // THEN zero before onset
  EXPECT_EQ(gust.velocity_W(0.0, p), Eigen::Vector3d::Zero());
  EXPECT_EQ(gust.velocity_W(1.999, p), Eigen::Vector3d::Zero());
  // THEN V_m/2 (1 - cos(pi tau/d)) during the ramp (1e-12)
  EXPECT_EQ(gust.velocity_W(2.0, p), Eigen::Vector3d::Zero());
  for (double tau : {0.1, 0.5, 0.75, 1.2, 1.5}) {
    EXPECT_TRUE(gust.velocity_W(2.0 + tau, p).isApprox(oneMinusCos(tau, 1.5) * kAmplitude, 1e-12))
        << "tau " << tau;
  }
  EXPECT_TRUE(gust.velocity_W(2.75, p).isApprox(0.5 * kAmplitude, 1e-12));
  // THEN V_m after the ramp
  EXPECT_TRUE(gust.velocity_W(3.5, p).isApprox(kAmplitude, 1e-12));
  EXPECT_TRUE(gust.velocity_W(100.0, p).isApprox(kAmplitude, 1e-12));
}

TEST(DiscreteGustTest, GivenReturnToZeroGust_WhenSampled_ThenPeaksAtDAndIsZeroAfter2D) {
  const DiscreteGust gust(GustShape::ReturnToZero, 1.0, 0.5, kAmplitude);
  const Eigen::Vector3d p(3.0, 0.0, 5.0);
  EXPECT_EQ(gust.velocity_W(0.5, p), Eigen::Vector3d::Zero());
  for (double tau : {0.1, 0.25, 0.5, 0.6, 0.8, 0.95}) {
    EXPECT_TRUE(gust.velocity_W(1.0 + tau, p).isApprox(oneMinusCos(tau, 0.5) * kAmplitude, 1e-12))
        << "tau " << tau;
  }
  EXPECT_TRUE(gust.velocity_W(1.5, p).isApprox(kAmplitude, 1e-12));  // peak at tau = d
  EXPECT_EQ(gust.velocity_W(2.01, p), Eigen::Vector3d::Zero());      // after 2d
  EXPECT_EQ(gust.velocity_W(50.0, p), Eigen::Vector3d::Zero());
}

TEST(DiscreteGustTest, GivenLengthAndReferenceAirspeed_ThenRampTimeIsLengthOverSpeed) {
  GustParams params;
  params.length_m = 30.0;
  params.reference_airspeed_m_s = 8.0;
  params.amplitude_W_m_s = Eigen::Vector3d(20.0, 0.0, 0.0);
  const DiscreteGust gust(params);
  EXPECT_DOUBLE_EQ(gust.duration_s(), 3.75);
  EXPECT_NEAR(gust.velocity_W(3.75, Eigen::Vector3d::Zero()).x(), 20.0, 1e-12);
  EXPECT_NEAR(gust.velocity_W(1.875, Eigen::Vector3d::Zero()).x(), 10.0, 1e-12);
}

TEST(DiscreteGustTest, GivenZeroDuration_ThenThrows) {
  EXPECT_THROW(DiscreteGust(GustShape::RampHold, 0.0, 0.0, kAmplitude), std::invalid_argument);
  GustParams params;  // neither duration_s nor length_m
  try {
    DiscreteGust gust(params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.gusts[0].duration_s must be > 0"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace slungsim
