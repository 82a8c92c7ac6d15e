#pragma once
// Turns the sample sequence into a Camera for each frame. Modes:
//   chase      behind and to the right of the vehicle, following its yaw; position and yaw
//              smoothed with first-order filters over simulated time (deterministic: depends
//              only on the samples given)
//   side       the paper's planar view: looks along +y at the x–z plane, x to the right, z up,
//              following the vehicle (smoothed)
//   side-ortho the same with an orthographic projection (RenderConfig::ortho_height_m)
//   fixed      a world camera framing the reference path and the start position

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/Camera.hpp"
#include "render/RenderConfig.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

enum class CameraMode { Chase, Side, SideOrtho, Fixed };

/// "chase" | "side" | "side-ortho" | "fixed"; throws std::invalid_argument naming the options.
CameraMode parseCameraMode(const std::string& name);
const char* cameraModeName(CameraMode mode);

class CameraRig {
 public:
  CameraRig(const RenderConfig& config, const SceneInfo& scene);
  /// Advances the smoothing filters to sample.t_s and returns the camera for this frame.
  Camera update(const SimSample& sample);
  CameraMode mode() const { return mode_; }

 private:
  Camera makeCamera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) const;

  CameraMode mode_;
  int width_px_, height_px_;
  double fov_deg_, ortho_height_m_;
  double rod_length_m_;
  std::vector<Eigen::Vector3d> reference_path_W_;
  bool initialised_ = false;
  double last_t_s_ = 0.0;
  Eigen::Vector3d target_W_ = Eigen::Vector3d::Zero();
  double yaw_rad_ = 0.0;
  Eigen::Vector3d fixed_eye_W_ = Eigen::Vector3d::Zero(), fixed_target_W_ = Eigen::Vector3d::Zero();
};

}  // namespace slungsim
