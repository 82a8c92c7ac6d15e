#include "render/Camera.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"
#include "render/CameraRig.hpp"

namespace slungsim {
namespace {

TEST(CameraTest, TargetProjectsToImageCentre) {
  const Camera c =
      Camera::perspective({-3, -4, 2}, {1, 0, 1}, Eigen::Vector3d::UnitZ(), 60.0, 320, 180);
  const auto px = c.project_px({1, 0, 1});
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 160.0, 1e-9);
  EXPECT_NEAR(px->y(), 90.0, 1e-9);
}

TEST(CameraTest, SideViewPutsXRightAndZUp) {
  const Camera c =
      Camera::orthographic({0, -5, 0}, {0, 0, 0}, Eigen::Vector3d::UnitZ(), 2.0, 200, 100);
  const auto right = c.project_px({1, 0, 0});
  const auto up = c.project_px({0, 0, 0.5});
  ASSERT_TRUE(right && up);
  EXPECT_NEAR(right->x(), 100.0 + 50.0, 1e-9);  // 1 m at 50 px/m
  EXPECT_NEAR(up->y(), 50.0 - 25.0, 1e-9);
  EXPECT_NEAR(c.metresPerPixel({3, 1, 2}), 0.02, 1e-12);
}

TEST(CameraTest, PointBehindCameraDoesNotProject) {
  const Camera c =
      Camera::perspective({0, 0, 0}, {1, 0, 0}, Eigen::Vector3d::UnitZ(), 60.0, 64, 64);
  EXPECT_FALSE(c.project_px({-1, 0, 0}));
}

TEST(CameraTest, RejectsBadArguments) {
  EXPECT_THROW(Camera::perspective({0, 0, 0}, {0, 0, 0}, Eigen::Vector3d::UnitZ(), 60, 10, 10),
               std::invalid_argument);
  EXPECT_THROW(Camera::perspective({0, 0, 0}, {1, 0, 0}, Eigen::Vector3d::UnitZ(), 0.5, 10, 10),
               std::invalid_argument);
  EXPECT_THROW(parseCameraMode("top"), std::invalid_argument);
}

TEST(CameraRigTest, ChaseSmoothingIsDeterministicAndFollows) {
  RenderConfig cfg;
  cfg.width_px = 320;
  cfg.height_px = 180;
  cfg.camera = "chase";
  const SceneInfo scene = test::makeScene();
  CameraRig a(cfg, scene), b(cfg, scene);
  Camera ca = a.update(test::flightSample(0, 30.0)), cb = ca;
  for (int k = 0; k < 60; ++k) {
    ca = a.update(test::flightSample(k, 30.0));
    cb = b.update(test::flightSample(k, 30.0));
  }
  EXPECT_EQ(ca.view(), cb.view());
  // After 2 s the vehicle stays near the image centre.
  const auto px = ca.project_px(test::flightSample(59, 30.0).body.vehicles.front().p_W);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 160.0, 40.0);
  EXPECT_NEAR(px->y(), 90.0, 60.0);
}

TEST(CameraRigTest, SideCameraLooksAlongPlusY) {
  RenderConfig cfg;
  cfg.camera = "side-ortho";
  CameraRig rig(cfg, test::makeScene());
  const Camera c = rig.update(test::flightSample(0, 30.0));
  EXPECT_TRUE(c.isOrthographic());
  EXPECT_NEAR(c.forward_W().y(), 1.0, 1e-9);
}

}  // namespace
}  // namespace slungsim
