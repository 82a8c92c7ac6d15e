// The fixed camera frames the whole flight: outdoor-sawtooth's vehicle drifts downwind to
// x = -58 m while its reference goes to +62 m, and the fixed camera used to frame only the
// reference and the start, losing the vehicle.

#include "render/CameraRig.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"

namespace slungsim {
namespace {

constexpr int kW = 640, kH = 360;

RenderConfig fixedConfig() {
  RenderConfig cfg;
  cfg.width_px = kW;
  cfg.height_px = kH;
  cfg.camera = "fixed";
  return cfg;
}

/// A reference from x = 3 to 62 m at z = 5 m; the vehicle flies the other way, 3 -> -58 m.
SceneInfo sawtoothLikeScene() {
  SceneInfo scene = test::makeScene();
  scene.reference_path_W.clear();
  for (int i = 0; i <= 100; ++i) scene.reference_path_W.emplace_back(3.0 + 0.59 * i, 0.0, 5.0);
  return scene;
}

SimSample driftingSample(int k) {  // 45 s at 10 samples per second
  const double t = 0.1 * k;
  SimSample s = test::makeSample(t, {3.0 - 61.0 * t / 45.0, 0.3 * std::sin(t), 5.0}, 0.2);
  s.body.vehicles.front().v_W = Eigen::Vector3d(-61.0 / 45.0, 0.0, 0.0);
  return s;
}

bool inFrame(const Camera& cam, const Eigen::Vector3d& p, double margin_px) {
  const auto px = cam.project_px(p);
  return px && px->x() >= margin_px && px->x() <= kW - margin_px && px->y() >= margin_px &&
         px->y() <= kH - margin_px;
}

TEST(CameraRigTest, FixedCameraKeepsAVehicleThatLeavesTheReferenceInFrame) {
  CameraRig rig(fixedConfig(), sawtoothLikeScene());
  for (int k = 0; k <= 450; ++k) {
    const SimSample s = driftingSample(k);
    const Camera cam = rig.update(s);
    ASSERT_TRUE(inFrame(cam, s.body.vehicles.front().p_W, 2.0))
        << "vehicle out of frame at t = " << s.t_s;
    ASSERT_TRUE(inFrame(cam, s.body.p_mass_W, 2.0)) << "mass out of frame at t = " << s.t_s;
    // The start and the whole reference stay in view too.
    ASSERT_TRUE(inFrame(cam, {3.0, 0.0, 5.0}, 0.0)) << s.t_s;
    ASSERT_TRUE(inFrame(cam, {62.0, 0.0, 5.0}, 0.0)) << s.t_s;
  }
}

TEST(CameraRigTest, FixedCameraWithTheFlightExtentKnownFramesItAllAndNeverMoves) {
  SceneInfo scene = sawtoothLikeScene();
  scene.has_flight_extent = true;  // as a replay knows it from the telemetry
  scene.flight_lo_W = Eigen::Vector3d(-58.0, -0.3, 4.8);
  scene.flight_hi_W = Eigen::Vector3d(3.0, 0.3, 5.0);
  CameraRig rig(fixedConfig(), scene);
  const Camera first = rig.update(driftingSample(0));
  for (int k = 1; k <= 450; ++k) {
    const SimSample s = driftingSample(k);
    const Camera cam = rig.update(s);
    ASSERT_EQ(cam.view(), first.view()) << "moved at t = " << s.t_s;
    ASSERT_TRUE(inFrame(cam, s.body.vehicles.front().p_W, 2.0)) << s.t_s;
  }
  // It is not framing needlessly wide: the flight spans at least half the frame's width.
  const auto a = first.project_px({-58.0, 0.0, 5.0}), b = first.project_px({62.0, 0.0, 5.0});
  ASSERT_TRUE(a && b);
  EXPECT_GT(std::abs(b->x() - a->x()), 0.5 * kW);
}

}  // namespace
}  // namespace slungsim
