#include "engine/ShearProfile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/ConstantWind.hpp"

namespace slungsim {
namespace {

class CountingWind final : public WindField {
 public:
  Eigen::Vector3d velocity_W(double, const Eigen::Vector3d&) const override {
    return Eigen::Vector3d(2.0, 1.0, 0.0);
  }
  void advanceTo(double t_s) override {
    last_t_s = t_s;
    ++calls;
  }
  std::string_view name() const override { return "counting"; }
  double last_t_s = -1.0;
  int calls = 0;
};

ShearParams powerLaw() {
  ShearParams p;
  p.kind = ShearKind::PowerLaw;
  p.exponent = 1.0 / 7.0;
  p.reference_height_m = 10.0;
  return p;
}

ShearParams logarithmic() {
  ShearParams p;
  p.kind = ShearKind::Logarithmic;
  p.reference_height_m = 10.0;
  p.roughness_length_m = 0.03;
  return p;
}

TEST(ShearProfileTest, GivenPowerLaw_WhenSampledAtHeights_ThenScalesByPowerOfHeightRatio) {
  auto mean = std::make_shared<ConstantWind>(Eigen::Vector3d(-10.0, 0.0, 0.0));
  const ShearProfile shear(mean, powerLaw());
  EXPECT_NEAR(shear.factor(10.0), 1.0, 1e-15);
  EXPECT_NEAR(shear.factor(2.5), std::pow(0.25, 1.0 / 7.0), 1e-15);
  EXPECT_NEAR(shear.factor(40.0), std::pow(4.0, 1.0 / 7.0), 1e-15);
  EXPECT_EQ(shear.factor(0.0), 0.0);
  EXPECT_EQ(shear.factor(-1.0), 0.0);
  const Eigen::Vector3d v = shear.velocity_W(0.0, Eigen::Vector3d(3.0, 0.0, 5.0));
  EXPECT_NEAR(v.x(), -10.0 * std::pow(0.5, 1.0 / 7.0), 1e-12);
  EXPECT_EQ(v.y(), 0.0);
}

TEST(ShearProfileTest, GivenLogProfile_WhenSampled_ThenEqualsLogRatio) {
  auto mean = std::make_shared<ConstantWind>(Eigen::Vector3d(0.0, 6.0, 0.0));
  const ShearProfile shear(mean, logarithmic());
  EXPECT_NEAR(shear.factor(10.0), 1.0, 1e-15);
  EXPECT_NEAR(shear.factor(2.5), std::log(2.5 / 0.03) / std::log(10.0 / 0.03), 1e-15);
  EXPECT_EQ(shear.factor(0.03), 0.0);
  EXPECT_EQ(shear.factor(0.01), 0.0);
  EXPECT_NEAR(shear.velocity_W(0.0, Eigen::Vector3d(0.0, 0.0, 5.0)).y(),
              6.0 * std::log(5.0 / 0.03) / std::log(10.0 / 0.03), 1e-12);
}

TEST(ShearProfileTest, GivenKindNone_ThenFactorIsOne) {
  auto mean = std::make_shared<ConstantWind>(Eigen::Vector3d(1.0, 0.0, 0.0));
  const ShearProfile shear(mean, ShearParams{});
  EXPECT_EQ(shear.factor(-3.0), 1.0);
  EXPECT_EQ(shear.factor(123.0), 1.0);
}

TEST(ShearProfileTest, WhenAdvanced_ThenForwardsToInnerField) {
  auto inner = std::make_shared<CountingWind>();
  ShearProfile shear(inner, powerLaw());
  shear.advanceTo(0.25);
  EXPECT_EQ(inner->calls, 1);
  EXPECT_EQ(inner->last_t_s, 0.25);
}

TEST(ShearProfileTest, GivenRoughnessAboveReference_ThenThrowsNamingTheField) {
  ShearParams p = logarithmic();
  p.roughness_length_m = 20.0;
  try {
    ShearProfile shear(std::make_shared<ConstantWind>(Eigen::Vector3d::Zero()), p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.shear.roughness_length_m"), std::string::npos);
  }
  EXPECT_THROW(ShearProfile(nullptr, powerLaw()), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
