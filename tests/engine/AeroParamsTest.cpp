#include "engine/AeroParams.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {
namespace {

TEST(AeroParamsTest, GivenSpeedAndFromAzimuth_ThenVelocityPointsAwayFromTheAzimuth) {
  MeanWindParams mean;
  mean.speed_m_s = 10.0;
  mean.from_azimuth_deg = 30.0;
  const Eigen::Vector3d v = mean.resolvedVelocity_W_m_s();
  EXPECT_NEAR(v.x(), -10.0 * std::cos(std::numbers::pi / 6.0), 1e-12);
  EXPECT_NEAR(v.y(), -10.0 * std::sin(std::numbers::pi / 6.0), 1e-12);
  EXPECT_EQ(v.z(), 0.0);
}

TEST(AeroParamsTest, GivenEnumNames_ThenRoundTripAndUnknownIsNullopt) {
  for (GustShape s : {GustShape::RampHold, GustShape::ReturnToZero}) {
    EXPECT_EQ(gustShapeFromString(toString(s)), s);
  }
  for (ShearKind k : {ShearKind::None, ShearKind::PowerLaw, ShearKind::Logarithmic}) {
    EXPECT_EQ(shearKindFromString(toString(k)), k);
  }
  EXPECT_FALSE(gustShapeFromString("square").has_value());
  EXPECT_FALSE(shearKindFromString("Power_Law").has_value());
}

TEST(AeroParamsTest, GivenOnlyCoefficients_ThenDragIsNotEnabled) {
  DragParams drag;  // C_d defaults alone switch nothing on
  EXPECT_FALSE(drag.enabled());
  drag.rod_diameter_m = 0.003;
  EXPECT_TRUE(drag.rodEnabled());
  EXPECT_TRUE(drag.enabled());
}

TEST(AeroParamsTest, GivenLengthAndDuration_ThenRejectedAsExclusive) {
  WindParams wind;
  GustParams gust;
  gust.duration_s = 1.0;
  gust.length_m = 10.0;
  wind.gusts.push_back(gust);
  EXPECT_THROW(wind.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
