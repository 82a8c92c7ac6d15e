#include "render/CameraRig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kPositionTimeConstant_s = 0.35;
constexpr double kYawTimeConstant_s = 1.0;
constexpr double kChaseDistance_m = 1.1;
constexpr double kChaseElevation_rad = 20.0 * kPi / 180.0;
constexpr double kChaseAzimuth_rad = 230.0 * kPi / 180.0;  // from the nose: behind and right
constexpr double kSideDistance_m = 2.2;
constexpr double kFixedTimeConstant_s = 0.5;  // framing follows a grown box this fast
constexpr double kFixedMinRadius_m = 1.5;     // frames at least a 3 m sphere
constexpr double kFixedGrowMargin = 0.15;     // a grown box gets 15 % of its diagonal extra
const Eigen::Vector3d kFixedViewDir = Eigen::Vector3d(-0.35, -1.0, 0.35).normalized();

double wrapPi(double a) {
  return std::remainder(a, 2.0 * kPi);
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
      width_px_(config.width_px),
      height_px_(config.height_px),
      fov_deg_(config.fov_deg),
      ortho_height_m_(config.ortho_height_m),
      rod_length_m_(scene.rod_length_m),
      reference_path_W_(scene.reference_path_W),
      has_flight_extent_(scene.has_flight_extent),
      flight_lo_W_(scene.flight_lo_W),
      flight_hi_W_(scene.flight_hi_W) {
  if (!(fov_deg_ > 1.0 && fov_deg_ < 170.0)) {
    throw std::invalid_argument("render fov_deg must be in (1, 170), got " +
                                std::to_string(fov_deg_));
  }
  if (!(ortho_height_m_ > 0.0)) {
    throw std::invalid_argument("render ortho_height_m must be > 0");
  }
}

Camera CameraRig::makeCamera(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) const {
  if (mode_ == CameraMode::SideOrtho) {
    return Camera::orthographic(eye_W, target_W, Eigen::Vector3d::UnitZ(), ortho_height_m_,
                                width_px_, height_px_, 0.05, 1000.0);
  }
  return Camera::perspective(eye_W, target_W, Eigen::Vector3d::UnitZ(), fov_deg_, width_px_,
                             height_px_, 0.05, 1000.0);
}

Camera CameraRig::update(const SimSample& s) {
  const Eigen::Vector3d p = s.body.vehicles.front().p_W;
  const Eigen::Matrix3d R = s.vehicles.front().q_WB.toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  // Aim a little below the vehicle so the rod and the mass stay in the middle of the picture.
  const Eigen::Vector3d aim = p - Eigen::Vector3d(0, 0, 0.5 * rod_length_m_);
  if (!initialised_) {
    initialised_ = true;
    target_W_ = aim;
    yaw_rad_ = yaw;
    initFixed(s);
  } else {
    const double dt = std::max(s.t_s - last_t_s_, 0.0);
    updateFixed(s, dt);
    const double a_p = 1.0 - std::exp(-dt / kPositionTimeConstant_s);
    const double a_y = 1.0 - std::exp(-dt / kYawTimeConstant_s);
    // Velocity lead: a first-order filter on (p + v tau) follows a constant velocity with no
    // lag, so a fast vehicle (8 m/s in the abrupt stop) stays in frame; the smoothing still
    // takes out jerks.
    const Eigen::Vector3d lead_aim = aim + kPositionTimeConstant_s * s.body.vehicles.front().v_W;
    target_W_ += a_p * (lead_aim - target_W_);
    yaw_rad_ = wrapPi(yaw_rad_ + a_y * wrapPi(yaw - yaw_rad_));
  }
  last_t_s_ = s.t_s;

  switch (mode_) {
    case CameraMode::Chase: {
      const double az = yaw_rad_ + kChaseAzimuth_rad;
      const Eigen::Vector3d offset(std::cos(az) * std::cos(kChaseElevation_rad),
                                   std::sin(az) * std::cos(kChaseElevation_rad),
                                   std::sin(kChaseElevation_rad));
      const double dist = kChaseDistance_m + 3.0 * rod_length_m_;
      return makeCamera(target_W_ + dist * offset, target_W_);
    }
    case CameraMode::Side:
    case CameraMode::SideOrtho: {
      const Eigen::Vector3d eye = target_W_ - Eigen::Vector3d(0, kSideDistance_m, 0);
      return makeCamera(eye, target_W_);
    }
    case CameraMode::Fixed:
      return fixedCamera();
  }
  return fixedCamera();
}

void CameraRig::initFixed(const SimSample& s) {
  Eigen::Vector3d lo = s.body.vehicles.front().p_W, hi = lo;
  if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Zero();
  auto include = [&](const Eigen::Vector3d& q) {
    if (!q.allFinite()) return;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto& q : reference_path_W_) include(q);
  include(s.body.p_mass_W);
  if (has_flight_extent_) {
    include(flight_lo_W_);
    include(flight_hi_W_);
  }
  lo.z() = std::min(lo.z() - rod_length_m_, 0.0);
  box_lo_W_ = framed_lo_W_ = lo;
  box_hi_W_ = framed_hi_W_ = hi;
}

void CameraRig::updateFixed(const SimSample& s, double dt_s) {
  for (const Eigen::Vector3d& q : {s.body.vehicles.front().p_W, s.body.p_mass_W}) {
    if (!q.allFinite()) continue;
    const bool inside =
        (q.array() >= box_lo_W_.array()).all() && (q.array() <= box_hi_W_.array()).all();
    if (inside) continue;
    const double margin = kFixedGrowMargin * (box_hi_W_ - box_lo_W_).norm() + 0.5;
    box_lo_W_ = box_lo_W_.cwiseMin(q - Eigen::Vector3d::Constant(margin));
    box_hi_W_ = box_hi_W_.cwiseMax(q + Eigen::Vector3d::Constant(margin));
    box_lo_W_.z() = std::min(box_lo_W_.z(), 0.0);
  }
  const double a = 1.0 - std::exp(-dt_s / kFixedTimeConstant_s);
  framed_lo_W_ += a * (box_lo_W_ - framed_lo_W_);
  framed_hi_W_ += a * (box_hi_W_ - framed_hi_W_);
}

Camera CameraRig::fixedCamera() const {
  // Looking at the box's centre from kFixedViewDir, back off until all 8 corners (+ 8 %) are
  // inside both fields of view: a corner at depth dist + z_f needs |x_r| <= tan(h/2) (dist + z_f).
  const Eigen::Vector3d centre = 0.5 * (framed_lo_W_ + framed_hi_W_);
  const Eigen::Vector3d fwd = -kFixedViewDir;
  const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(fwd);
  const double tan_v = std::tan(0.5 * fov_deg_ * kPi / 180.0);
  const double tan_h = tan_v * width_px_ / std::max(height_px_, 1);
  double dist = kFixedMinRadius_m / std::sin(0.5 * fov_deg_ * kPi / 180.0);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? framed_hi_W_.x() : framed_lo_W_.x(),
                            (i & 2) ? framed_hi_W_.y() : framed_lo_W_.y(),
                            (i & 4) ? framed_hi_W_.z() : framed_lo_W_.z());
    const Eigen::Vector3d d = c - centre;
    const double z_f = d.dot(fwd);
    dist = std::max({dist, 1.08 * std::abs(d.dot(right)) / tan_h - z_f,
                     1.08 * std::abs(d.dot(up)) / tan_v - z_f, 0.5 - z_f});
  }
  return makeCamera(centre + dist * kFixedViewDir, centre);
}

}  // namespace slungsim
