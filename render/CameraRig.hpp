#pragma once
// Turns the sample sequence into a Camera for each frame. Modes:
//   chase      behind and to the right of the vehicle, following its yaw; position and yaw
//              smoothed with first-order filters over simulated time (deterministic: depends
//              only on the samples given)
//   side       the paper's planar view: looks along +y at the x–z plane, x to the right, z up,
//              following the vehicle (smoothed)
//   side-ortho the same with an orthographic projection (RenderConfig::ortho_height_m)
//   fixed      a world camera framing the whole flight: the reference path, the start, the
//              flight's extent when known in advance (replay: SceneInfo::has_flight_extent), and
//              every position seen so far — live, the extent is not known, so when the vehicle
//              or the mass leaves the framed box the box grows (with a margin, so rarely) and the
//              framing follows smoothly; the vehicle is never lost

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
  void initFixed(const SimSample& s);
  /// Grows the fixed camera's box to hold `p_W` (with a margin) and advances its framing.
  void updateFixed(const SimSample& s, double dt_s);
  Camera fixedCamera() const;

  CameraMode mode_;
  int width_px_, height_px_;
  double fov_deg_, ortho_height_m_;
  double rod_length_m_;
  std::vector<Eigen::Vector3d> reference_path_W_;
  bool has_flight_extent_ = false;
  Eigen::Vector3d flight_lo_W_ = Eigen::Vector3d::Zero(), flight_hi_W_ = Eigen::Vector3d::Zero();
  bool initialised_ = false;
  double last_t_s_ = 0.0;
  Eigen::Vector3d target_W_ = Eigen::Vector3d::Zero();
  double yaw_rad_ = 0.0;
  Eigen::Vector3d box_lo_W_ = Eigen::Vector3d::Zero(), box_hi_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d framed_lo_W_ = Eigen::Vector3d::Zero(), framed_hi_W_ = Eigen::Vector3d::Zero();
};

}  // namespace slungsim
