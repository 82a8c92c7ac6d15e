// The framing geometry (render/CameraFraming.hpp) against closed forms, the look-ahead queue, and
// the fixed camera on a flight that drifts 61 m from its reference (outdoor-sawtooth's case):
// the vehicle stays in frame and big enough, where the old fixed camera framed the whole
// 120 m and drew it as a speck.

#include "render/CameraRig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "RenderTestUtil.hpp"
#include "render/CameraFraming.hpp"

namespace slungsim {
namespace {

constexpr int kW = 640, kH = 360;

FramingLens lens(bool ortho = false) {
  FramingLens l;
  l.width_px = kW;
  l.height_px = kH;
  l.fov_deg = 60.0;
  l.orthographic = ortho;
  return l;
}

Camera cameraFor(const CameraPose& pose, const FramingLens& l) {
  if (l.orthographic) {
    return Camera::orthographic(pose.eye_W, pose.target_W, Eigen::Vector3d::UnitZ(),
                                pose.ortho_height_m, l.width_px, l.height_px);
  }
  return Camera::perspective(pose.eye_W, pose.target_W, Eigen::Vector3d::UnitZ(), pose.fov_deg,
                             l.width_px, l.height_px);
}

TEST(CameraFramingTest, TheSpheresSilhouetteLandsOnTheFramingCircle) {
  // GIVEN a sphere and a view direction; WHEN posed; THEN the tangent point T = c + r (cos(theta)
  // u + sin(theta) f) (f towards the eye, u the camera's up; (T - c).(T - eye) = r^2 - r D
  // sin(theta) = 0) projects exactly kFrameRadiusFraction * H from the image centre, and the
  // sphere's centre onto the centre. Tolerance 1e-6 px: rounding of a few matrix products.
  const Ball sphere{{3.0, -2.0, 5.0}, 1.7};
  for (const bool ortho : {false, true}) {
    const FramingLens l = lens(ortho);
    const Eigen::Vector3d from = Eigen::Vector3d(-0.35, -1.0, 0.35).normalized();
    const CameraPose pose = poseForSphere(sphere, from, l);
    const Camera cam = cameraFor(pose, l);
    const Eigen::Vector3d right = (-from).cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(-from);
    const double D = (pose.eye_W - sphere.centre_W).norm();
    const double sin_t = ortho ? 0.0 : sphere.radius_m / D;
    const Eigen::Vector3d T =
        sphere.centre_W + sphere.radius_m * (std::sqrt(1 - sin_t * sin_t) * up + sin_t * from);
    const auto c_px = cam.project_px(sphere.centre_W), t_px = cam.project_px(T);
    ASSERT_TRUE(c_px && t_px);
    EXPECT_NEAR(c_px->x(), 0.5 * kW, 1e-6);
    EXPECT_NEAR(c_px->y(), 0.5 * kH, 1e-6);
    EXPECT_NEAR((*t_px - *c_px).norm(), kFrameRadiusFraction * kH, 1e-6) << ortho;
  }
}

TEST(CameraFramingTest, AtTheLargestRadiusAVehicleAtTheSpheresBackIsExactlyTheMinimumSize) {
  // The far point of the sphere along the view axis is at depth D + r; there a vehicle of radius
  // r_v is 2 r_v / (metres per pixel) = kMinVehicleFraction * H across. Tolerance 1e-9 px.
  const double r_v = 0.232;
  for (const bool ortho : {false, true}) {
    const FramingLens l = lens(ortho);
    const Ball sphere{{0.0, 0.0, 4.0}, maxFramedRadius_m(r_v, l)};
    const Eigen::Vector3d from(0.0, -1.0, 0.0);
    const Camera cam = cameraFor(poseForSphere(sphere, from, l), l);
    const Eigen::Vector3d back = sphere.centre_W - sphere.radius_m * from;
    EXPECT_NEAR(2.0 * r_v / cam.metresPerPixel(back), kMinVehicleFraction * kH, 1e-9) << ortho;
  }
  // At 720p and 60 deg, the paper's 0.16 m arms: the largest framed radius is 2.03 m, enough for
  // a 3 m chain below the vehicle (a 1.63 m sphere).
  FramingLens hd;
  EXPECT_NEAR(maxFramedRadius_m(kVehicleRadiusArms * 0.16, hd), 2.03, 0.01);
}

TEST(CameraFramingTest, BoundingAndMergedSpheresHoldTheirBalls) {
  const std::vector<Ball> two = {{{0, 0, 0}, 0.5}, {{0, 0, -3}, 0.1}};
  const Ball s = boundingSphere(two);
  // Two balls: the box of their extents spans z in [-3.1, 0.5]: centre -1.3, radius 1.8 (exact).
  EXPECT_NEAR(s.centre_W.z(), -1.3, 1e-12);
  EXPECT_NEAR(s.radius_m, 1.8, 1e-12);
  const Ball m = mergeSpheres({{0, 0, 0}, 1.0}, {{4, 0, 0}, 2.0});
  EXPECT_NEAR(m.radius_m, 3.5, 1e-12);  // (4 + 1 + 2) / 2
  EXPECT_NEAR(m.centre_W.x(), 2.5, 1e-12);
  EXPECT_EQ(mergeSpheres({{0, 0, 0}, 5.0}, {{1, 0, 0}, 1.0}).radius_m, 5.0);  // inside: itself
}

TEST(CameraFramingTest, ConstrainedSphereHoldsThisFramesBodiesWithinTheRadiusLimits) {
  const Ball must{{10.0, 0.0, 0.0}, 0.5};
  // A target far away and too big: clamped to the maximum, then moved to hold `must`.
  const Ball c = constrainSphere({{0.0, 0.0, 0.0}, 50.0}, must, 0.8, 2.0);
  EXPECT_NEAR(c.radius_m, 2.0, 1e-12);
  EXPECT_LE((must.centre_W - c.centre_W).norm() + must.radius_m, c.radius_m + 1e-12);
  // A small target is grown to the minimum.
  EXPECT_NEAR(constrainSphere({{10, 0, 0}, 0.1}, must, 0.8, 2.0).radius_m, 0.8, 1e-12);
  // Bodies that alone exceed the maximum are framed anyway (never out of frame).
  const Ball big = constrainSphere({{0, 0, 0}, 1.0}, {{0, 0, 0}, 3.0}, 0.8, 2.0);
  EXPECT_NEAR(big.radius_m, 3.0, 1e-12);
}

TEST(LookAheadQueueTest, AFrameWaitsForTheFramesOfTheNextLookAheadSeconds) {
  LookAheadQueue q(0.6);
  for (int k = 0; k < 15; ++k) {  // 0 .. 0.56 s at 25 fps: frame 0's window not yet complete
    q.push(test::flightSample(k, 25.0));
    ASSERT_FALSE(q.ready()) << k;
  }
  q.push(test::flightSample(15, 25.0));  // t = 0.6 s
  ASSERT_TRUE(q.ready());
  EXPECT_EQ(q.front().t_s, 0.0);
  EXPECT_EQ(q.ahead().size(), 15u);  // 0.04 .. 0.6 s
  q.pop();
  EXPECT_FALSE(q.ready());
  q.push(test::flightSample(15, 25.0));  // not after the last: ignored
  q.close();
  int left = 0;
  for (; q.ready(); q.pop()) ++left;
  EXPECT_EQ(left, 15);
  EXPECT_TRUE(q.empty());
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
  s.vehicles.front().reference.p_W = Eigen::Vector3d(3.0 + 59.0 * t / 45.0, 0.0, 5.0);
  return s;
}

bool inFrame(const Camera& cam, const Eigen::Vector3d& p, double margin_px) {
  const auto px = cam.project_px(p);
  return px && px->x() >= margin_px && px->x() <= kW - margin_px && px->y() >= margin_px &&
         px->y() <= kH - margin_px;
}

TEST(CameraRigTest, FixedCameraKeepsADriftingVehicleInFrameAndAtLeastTheMinimumSize) {
  RenderConfig cfg;
  cfg.width_px = kW;
  cfg.height_px = kH;
  cfg.camera = "fixed";
  const SceneInfo scene = sawtoothLikeScene();
  CameraRig rig(cfg, scene);
  LookAheadQueue q;
  double smallest_px = 1e9;
  auto check = [&] {
    for (; q.ready(); q.pop()) {
      const SimSample& s = q.front();
      const Camera cam = rig.update(s, q.ahead());
      ASSERT_TRUE(inFrame(cam, s.body.vehicles.front().p_W, 2.0))
          << "vehicle out of frame at t = " << s.t_s;
      ASSERT_TRUE(inFrame(cam, s.body.p_mass_W, 2.0)) << "mass out of frame at t = " << s.t_s;
      const double px = 2.0 * vehicleRadius_m(scene) / cam.metresPerPixel(s.body.vehicles[0].p_W);
      smallest_px = std::min(smallest_px, px);
    }
  };
  for (int k = 0; k <= 450; ++k) {
    q.push(driftingSample(k));
    check();
  }
  q.close();
  check();
  EXPECT_GE(smallest_px, kMinVehicleFraction * kH);
}

}  // namespace
}  // namespace slungsim
