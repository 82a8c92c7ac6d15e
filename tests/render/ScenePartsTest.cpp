#include "render/SceneParts.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"
#include "render/CameraRig.hpp"

namespace slungsim {
namespace {

SimSample windSample(const Eigen::Vector3d& wind_W) {
  SimSample s = test::makeSample(1.0, {0.0, 0.0, 2.0}, 0.1);
  s.aero.vehicles.front().wind_W = wind_W;
  return s;
}

TEST(ScenePartsTest, WindArrowGrowsWithSpeedThenSaturates) {
  const SceneInfo scene = test::makeScene();  // arm 0.16 m
  const double full_m = kWindArrowArms * scene.arm_length_m;
  auto length = [&](double speed) {
    const WindArrow a = windArrow(windSample({-speed, 0.0, 0.0}), scene);
    EXPECT_TRUE(a.visible) << speed;
    EXPECT_NEAR(a.speed_m_s, speed, 1e-12);
    return (a.tip_W - a.tail_W).norm();
  };
  EXPECT_NEAR(length(5.0), 0.5 * full_m, 1e-12);  // proportional below the full-length speed
  EXPECT_NEAR(length(10.0), full_m, 1e-12);
  EXPECT_NEAR(length(16.0), full_m, 1e-12);  // it used to grow to 2.9 m, off-screen
  EXPECT_NEAR(length(200.0), full_m, 1e-12);
  EXPECT_FALSE(windArrow(windSample({-10.0, 0, 0}), scene).saturated);
  EXPECT_TRUE(windArrow(windSample({-16.0, 0, 0}), scene).saturated);
  const WindArrow a = windArrow(windSample({-16.0, 0, 0}), scene);
  EXPECT_LT(a.tip_W.x(), a.tail_W.x()) << "points downwind";
  EXPECT_FALSE(windArrow(windSample({0.01, 0, 0}), scene).visible);
  EXPECT_FALSE(windArrow(windSample({NAN, 0, 0}), scene).visible);
}

TEST(ScenePartsTest, SaturatedWindArrowStaysInTheChaseCamerasFrame) {
  RenderConfig cfg;
  cfg.width_px = 1280;
  cfg.height_px = 720;
  const SceneInfo scene = test::makeScene();
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                     Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0)}) {
    CameraRig rig(cfg, scene);
    const SimSample s = windSample(16.0 * dir);
    const Camera cam = rig.update(s);
    const WindArrow a = windArrow(s, scene);
    for (const Eigen::Vector3d& p : {a.tail_W, a.tip_W}) {
      const auto px = cam.project_px(p);
      ASSERT_TRUE(px) << dir.transpose();
      EXPECT_GE(px->x(), 0.0) << dir.transpose();
      EXPECT_LE(px->x(), 1280.0) << dir.transpose();
      EXPECT_GE(px->y(), 0.0) << dir.transpose();
      EXPECT_LE(px->y(), 720.0) << dir.transpose();
    }
  }
}

TEST(ScenePartsTest, GhostSitsAtTheReferenceWithItsYawAndIsTranslucent) {
  SimSample s = test::makeSample(1.0, {0.0, 0.0, 2.0}, 0.1);
  s.vehicles.front().reference.p_W = Eigen::Vector3d(4.0, -1.0, 3.0);
  s.vehicles.front().reference.yaw_rad = 0.5;
  SceneParts parts;
  addGhost(parts, s, test::makeScene());
  ASSERT_FALSE(parts.ghost_boxes.empty());
  EXPECT_EQ(parts.ghost_cylinders.size(), 4u);  // one disc per rotor
  EXPECT_TRUE(parts.boxes.empty() && parts.cylinders.empty()) << "nothing opaque";
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const MeshInstance& m : parts.ghost_cylinders) {
    mean += m.model_W.block<3, 1>(0, 3).cast<double>();
    EXPECT_LT(m.rgba.w(), 0.5f);
  }
  mean /= 4.0;
  EXPECT_NEAR((mean - (s.vehicles.front().reference.p_W + Eigen::Vector3d(0, 0, 0.03))).norm(), 0.0,
              1e-5);
  // Rotor 4 sits on body +x, turned by the yaw: at reference + d (cos 0.5, sin 0.5, 0).
  const Eigen::Vector3d r4 = parts.ghost_cylinders[3].model_W.block<3, 1>(0, 3).cast<double>();
  EXPECT_NEAR(r4.x() - 4.0, 0.16 * std::cos(0.5), 1e-5);
  EXPECT_NEAR(r4.y() + 1.0, 0.16 * std::sin(0.5), 1e-5);
}

}  // namespace
}  // namespace slungsim
