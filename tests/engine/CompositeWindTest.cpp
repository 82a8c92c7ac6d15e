#include "engine/CompositeWind.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/ConstantWind.hpp"
#include "engine/DiscreteGust.hpp"

namespace slungsim {
namespace {

class CountingWind final : public WindField {
 public:
  Eigen::Vector3d velocity_W(double, const Eigen::Vector3d& p_W) const override { return p_W; }
  void advanceTo(double) override { ++calls; }
  std::string_view name() const override { return "counting"; }
  int calls = 0;
};

TEST(CompositeWindTest, GivenMeanGustAndPositionDependentPart_WhenSampled_ThenReturnsTheSum) {
  auto counting = std::make_shared<CountingWind>();
  CompositeWind wind({std::make_shared<ConstantWind>(Eigen::Vector3d(-5.0, 0.0, 0.0)),
                      std::make_shared<DiscreteGust>(GustShape::RampHold, 1.0, 2.0,
                                                     Eigen::Vector3d(0.0, 3.0, 0.0)),
                      counting});
  const Eigen::Vector3d p(0.5, 0.25, 2.0);
  // before the gust: mean + p
  EXPECT_TRUE(wind.velocity_W(0.5, p).isApprox(Eigen::Vector3d(-4.5, 0.25, 2.0), 1e-14));
  // mid-ramp: gust contributes V_m/2
  EXPECT_TRUE(wind.velocity_W(2.0, p).isApprox(Eigen::Vector3d(-4.5, 1.75, 2.0), 1e-14));
  // after: full gust
  EXPECT_TRUE(wind.velocity_W(10.0, p).isApprox(Eigen::Vector3d(-4.5, 3.25, 2.0), 1e-14));
}

TEST(CompositeWindTest, WhenAdvanced_ThenEveryPartIsAdvancedOnce) {
  auto a = std::make_shared<CountingWind>();
  auto b = std::make_shared<CountingWind>();
  CompositeWind wind;
  wind.add(a);
  wind.add(b);
  wind.advanceTo(0.001);
  EXPECT_EQ(a->calls, 1);
  EXPECT_EQ(b->calls, 1);
}

TEST(CompositeWindTest, GivenNoParts_ThenStillAir_AndNullPartThrows) {
  CompositeWind wind;
  EXPECT_EQ(wind.velocity_W(1.0, Eigen::Vector3d::Ones()), Eigen::Vector3d::Zero());
  EXPECT_THROW(wind.add(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
