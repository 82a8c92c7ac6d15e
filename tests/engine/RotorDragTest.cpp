#include "engine/RotorDrag.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <stdexcept>

#include "engine/ConstantWind.hpp"

namespace slungsim {
namespace {

TEST(RotorDragTest, GivenLevelVehicle_ThenForceIsMinusDiagDTimesVrel) {
  RotorDrag drag({0.1, 0.2, 0.3}, nullptr);
  BodyKinematics body;
  body.vehicles.front().v_W = Eigen::Vector3d(1.0, 1.0, 1.0);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  ASSERT_EQ(acc.forces.size(), 1u);
  EXPECT_EQ(acc.forces[0].body, vehicleBody(0));
  EXPECT_TRUE(acc.forces[0].force_W.isApprox(Eigen::Vector3d(-0.1, -0.2, -0.3), 1e-14));
  EXPECT_TRUE(acc.aero.vehicles.front().drag_W.isApprox(Eigen::Vector3d(-0.1, -0.2, -0.3), 1e-14));
}

TEST(RotorDragTest, GivenYawedVehicle_ThenBodyAxisCoefficientsRotateWithIt) {
  // yaw 90°: world x is body -y, so the y coefficient acts on world-x flow
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d f = RotorDrag::force_W_N({0.1, 0.2, 0.3}, R, {1.0, 0.0, 0.0});
  EXPECT_TRUE(f.isApprox(Eigen::Vector3d(-0.2, 0.0, 0.0), 1e-14)) << f.transpose();
}

TEST(RotorDragTest, GivenStillVehicleInWind_ThenPushedDownwind) {
  RotorDrag drag({0.1, 0.1, 0.0}, std::make_shared<ConstantWind>(Eigen::Vector3d(3.0, 0.0, 0.0)));
  ForceAccumulator acc;
  drag.accumulate(0.0, BodyKinematics{}, acc);
  EXPECT_TRUE(acc.aero.vehicles.front().drag_W.isApprox(Eigen::Vector3d(0.3, 0.0, 0.0), 1e-14));
}

TEST(RotorDragTest, GivenNegativeCoefficient_ThenThrows) {
  EXPECT_THROW(RotorDrag({0.1, -0.1, 0.0}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
