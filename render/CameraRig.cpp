#include "render/CameraRig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kYawTimeConstant_s = 1.0;
constexpr double kChaseElevation_rad = 20.0 * kPi / 180.0;
constexpr double kChaseAzimuth_rad = 230.0 * kPi / 180.0;  // from the nose: behind and right
const Eigen::Vector3d kSideViewDir(0.0, -1.0, 0.0);        // the eye on -y, looking along +y
const Eigen::Vector3d kFixedViewDir = Eigen::Vector3d(-0.35, -1.0, 0.35).normalized();

double wrapPi(double a) {
  return std::remainder(a, 2.0 * kPi);
}

double yawOf(const SimSample& s) {
  const Eigen::Matrix3d R = s.vehicles.front().q_WB.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}
}  // namespace

CameraMode parseCameraMode(const std::string& name) {
  if (name == "chase") return CameraMode::Chase;
  if (name == "side") return CameraMode::Side;
  if (name == "side-ortho") return CameraMode::SideOrtho;
  if (name == "fixed") return CameraMode::Fixed;
  throw std::invalid_argument("camera '" + name +
                              "': expected one of chase, side, side-ortho, fixed");
}

const char* cameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::Chase:
      return "chase";
    case CameraMode::Side:
      return "side";
    case CameraMode::SideOrtho:
      return "side-ortho";
    case CameraMode::Fixed:
      return "fixed";
  }
  return "?";
}

CameraRig::CameraRig(const RenderConfig& config, const SceneInfo& scene)
    : mode_(parseCameraMode(config.camera)),
      scene_(scene),
      mass_radius_m_(scene.mass_radius_m > 0.0 ? scene.mass_radius_m : 0.03) {
  if (!(config.fov_deg > 1.0 && config.fov_deg < 170.0)) {
    throw std::invalid_argument("render fov_deg must be in (1, 170), got " +
                                std::to_string(config.fov_deg));
  }
  if (!(config.ortho_height_m > 0.0)) {
    throw std::invalid_argument("render ortho_height_m must be > 0");
  }
  lens_.width_px = config.width_px;
  lens_.height_px = config.height_px;
  lens_.fov_deg = config.fov_deg;
  lens_.orthographic = mode_ == CameraMode::SideOrtho;
  lens_.min_ortho_height_m = config.ortho_height_m;
}

Camera CameraRig::makeCamera(const CameraPose& pose) const {
  if (lens_.orthographic) {
    return Camera::orthographic(pose.eye_W, pose.target_W, Eigen::Vector3d::UnitZ(),
                                pose.ortho_height_m, lens_.width_px, lens_.height_px, 0.05, 1000.0);
  }
  return Camera::perspective(pose.eye_W, pose.target_W, Eigen::Vector3d::UnitZ(), pose.fov_deg,
                             lens_.width_px, lens_.height_px, 0.05, 1000.0);
}

Eigen::Vector3d CameraRig::viewDirection(const SimSample& now, double dt_s) {
  switch (mode_) {
    case CameraMode::Chase: {
      const double yaw = yawOf(now);
      if (std::isfinite(yaw)) {
        const double a = initialised_ ? 1.0 - std::exp(-dt_s / kYawTimeConstant_s) : 1.0;
        yaw_rad_ = wrapPi(yaw_rad_ + a * wrapPi(yaw - yaw_rad_));
      }
      const double az = yaw_rad_ + kChaseAzimuth_rad;
      return {std::cos(az) * std::cos(kChaseElevation_rad),
              std::sin(az) * std::cos(kChaseElevation_rad), std::sin(kChaseElevation_rad)};
    }
    case CameraMode::Side:
    case CameraMode::SideOrtho:
      return kSideViewDir;
    case CameraMode::Fixed:
      return kFixedViewDir;
  }
  return kFixedViewDir;
}

Camera CameraRig::update(const SimSample& now, std::span<const SimSample> ahead) {
  const double dt = initialised_ ? std::max(now.t_s - last_t_s_, 0.0) : 0.0;
  balls_.clear();
  appendFramedBodies(now, scene_, mass_radius_m_, balls_);
  const std::size_t now_count = balls_.size();
  const Ball must = boundingSphere(std::span<const Ball>(balls_.data(), now_count));
  for (const SimSample& s : ahead) appendFramedBodies(s, scene_, mass_radius_m_, balls_);
  Ball target = boundingSphere(balls_);
  if (mode_ == CameraMode::Fixed) {  // the reference (the ghost) as context, where it fits
    context_.clear();
    const double r_v = vehicleRadius_m(scene_);
    auto addReference = [&](const SimSample& s) {
      const Eigen::Vector3d& p = s.vehicles.front().reference.p_W;
      if (p.allFinite()) context_.push_back({p, r_v});
    };
    addReference(now);
    for (const SimSample& s : ahead) addReference(s);
    if (!context_.empty() && !balls_.empty()) {
      target = mergeSpheres(target, boundingSphere(context_));
    }
  }
  const Eigen::Vector3d from = viewDirection(now, dt);
  const double r_min = kMinFramedRadiusArms * scene_.arm_length_m;
  const double r_max = maxFramedRadius_m(vehicleRadius_m(scene_), lens_);
  if (now_count == 0) {
    // Nothing finite to frame (a diverged sample): hold the last framing.
    if (!initialised_) sphere_ = {Eigen::Vector3d::Zero(), r_min};
  } else if (!initialised_) {
    sphere_ = constrainSphere(target, must, r_min, r_max);
  } else {
    sphere_ = constrainSphere(smoothSphere(sphere_, target, dt, kSmoothing_s), must, r_min, r_max);
  }
  initialised_ = true;
  last_t_s_ = now.t_s;
  return makeCamera(poseForSphere(sphere_, from, lens_));
}

LookAheadQueue::LookAheadQueue(double look_ahead_s) : look_ahead_s_(look_ahead_s) {}

void LookAheadQueue::push(const SimSample& sample) {
  if (!frames_.empty() && !(sample.t_s > frames_.back().t_s)) return;
  frames_.push_back(sample);
}

bool LookAheadQueue::ready() const {
  if (empty()) return false;
  return closed_ || frames_.back().t_s - front().t_s >= look_ahead_s_;
}

std::span<const SimSample> LookAheadQueue::ahead() const {
  std::size_t end = head_ + 1;
  while (end < frames_.size() && frames_[end].t_s - front().t_s <= look_ahead_s_) ++end;
  return {frames_.data() + head_ + 1, end - head_ - 1};
}

void LookAheadQueue::pop() {
  ++head_;
  if (head_ > 64 && 2 * head_ > frames_.size()) {  // drop the consumed frames now and then
    frames_.erase(frames_.begin(), frames_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
}

}  // namespace slungsim
