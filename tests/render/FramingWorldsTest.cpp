// Every camera keeps every body of every shipped world in frame, with the vehicle big enough
// (issue 20 item 1). Each world is flown for its whole duration (as tests/worlds/ShippedWorlds
// does: a few seconds for all of them), its frames at 25 fps go through the look-ahead queue and
// the rig exactly as FlightRecorder sends them (no GL needed), and for every frame:
//   - every body point (each vehicle's CoM and its drawn extent, the payload's drawn points, the
//     load) projects inside the image, and inside the framing circle of radius
//     kFrameRadiusFraction * H about the centre (which keeps them off the HUD's corner panels);
//   - the vehicle's drawn diameter 2 * 1.45 arm lengths is at least kMinVehicleFraction * H =
//     0.06 * 720 = 43.2 px at 720p. Why 43 px: at that size the body, the four arms and the rotor
//     discs (~12 px each) are distinguishable; the examples were 15-30 px specks.
// Tolerance 1e-6 px on the circle: the framing puts the sphere's image exactly on it
// (tangent cone), so a point on the sphere lands there up to rounding (~1e-12 relative).

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <iostream>

#include "render/CameraFraming.hpp"
#include "render/CameraRig.hpp"
#include "render/PayloadShape.hpp"
#include "render/scenario/ScenarioScene.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

constexpr int kW = 1280, kH = 720;
constexpr double kMinVehicle_px = kMinVehicleFraction * kH;  // 43.2 px

struct Worst {
  double vehicle_px = 1e9;         // smallest vehicle diameter seen
  double circle_excess_px = -1e9;  // largest distance outside the framing circle
  double t_s = 0.0;
};

/// Points the test requires in frame for one sample: each vehicle's centre and the six ends of
/// its drawn extent along the world axes, the payload's drawn points and the load.
std::vector<Eigen::Vector3d> bodyPoints(const SimSample& s, const SceneInfo& scene) {
  std::vector<Eigen::Vector3d> out;
  const double r_v = vehicleRadius_m(scene);
  for (const VehicleKinematics& v : s.body.vehicles) {
    out.push_back(v.p_W);
    for (int a = 0; a < 3; ++a) {
      out.push_back(v.p_W + r_v * Eigen::Vector3d::Unit(a));
      out.push_back(v.p_W - r_v * Eigen::Vector3d::Unit(a));
    }
  }
  for (const Eigen::Vector3d& p : payloadPolyline(s, scene)) out.push_back(p);
  out.push_back(s.body.p_mass_W);
  return out;
}

void checkFrame(const Camera& cam, const SimSample& s, const SceneInfo& scene,
                const std::string& what, Worst& worst) {
  const Eigen::Vector2d centre(0.5 * kW, 0.5 * kH);
  const double rho = kFrameRadiusFraction * kH;
  for (const Eigen::Vector3d& p : bodyPoints(s, scene)) {
    ASSERT_TRUE(p.allFinite()) << what;
    const auto px = cam.project_px(p);
    ASSERT_TRUE(px.has_value()) << what << ": behind the camera at t = " << s.t_s;
    ASSERT_TRUE(px->x() >= 0 && px->x() <= kW && px->y() >= 0 && px->y() <= kH)
        << what << ": (" << px->transpose() << ") outside the image at t = " << s.t_s;
    const double excess = (*px - centre).norm() - rho;
    ASSERT_LE(excess, 1e-6) << what << ": outside the framing circle at t = " << s.t_s;
    worst.circle_excess_px = std::max(worst.circle_excess_px, excess);
  }
  const Eigen::Vector3d& pv = s.body.vehicles.front().p_W;
  const double vehicle_px = 2.0 * vehicleRadius_m(scene) / cam.metresPerPixel(pv);
  ASSERT_GE(vehicle_px, kMinVehicle_px) << what << ": vehicle too small at t = " << s.t_s;
  if (vehicle_px < worst.vehicle_px) {
    worst.vehicle_px = vehicle_px;
    worst.t_s = s.t_s;
  }
}

class FramedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(FramedWorld, EveryCameraKeepsEveryBodyInFrameWithTheVehicleAtLeast43px) {
  const Scenario sc = ScenarioLoader::loadFile(GetParam());
  const SceneInfo scene = sceneInfoFor(sc);
  std::vector<SimSample> frames;
  RunOptions options;
  options.keep_samples = false;
  const int period = static_cast<int>(std::lround(sc.setup.sim.rates.physics_rate_hz / 25.0));
  options.observers.push_back({period, [&](const SimSample& s) {
                                 if (frames.empty() || s.t_s > frames.back().t_s) {
                                   frames.push_back(s);
                                 }
                               }});
  const RunOutput out = runScenario(sc, options);
  ASSERT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  for (const std::string camera : {"chase", "side", "side-ortho", "fixed"}) {
    RenderConfig cfg;
    cfg.width_px = kW;
    cfg.height_px = kH;
    cfg.camera = camera;
    CameraRig rig(cfg, scene);
    LookAheadQueue queue;
    Worst worst;
    int checked = 0;
    auto drain = [&] {
      for (; queue.ready(); queue.pop(), ++checked) {
        const Camera cam = rig.update(queue.front(), queue.ahead());
        checkFrame(cam, queue.front(), scene, sc.name + " " + camera, worst);
        if (::testing::Test::HasFatalFailure()) return;
      }
    };
    for (const SimSample& s : frames) {
      queue.push(s);
      drain();
      if (HasFatalFailure()) return;
    }
    queue.close();
    drain();
    if (HasFatalFailure()) return;
    EXPECT_EQ(checked, static_cast<int>(frames.size())) << camera;
    std::cout << sc.name << " " << camera << ": smallest vehicle " << worst.vehicle_px
              << " px (t = " << worst.t_s << " s), " << frames.size() << " frames\n";
  }
}

std::string worldName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllWorlds, FramedWorld,
                         ::testing::ValuesIn(ScenarioLoader::shippedWorlds()), worldName);

}  // namespace
}  // namespace slungsim
