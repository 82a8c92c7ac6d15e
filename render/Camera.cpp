#include "render/Camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {
void checkCommon(int width_px, int height_px, double near_m, double far_m) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("Camera: width_px and height_px must be > 0");
  }
  if (!(near_m > 0.0) || !(far_m > near_m)) {
    throw std::invalid_argument("Camera: need 0 < near_m < far_m, got near_m=" +
                                std::to_string(near_m) + " far_m=" + std::to_string(far_m));
  }
}
}  // namespace

void Camera::lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                    const Eigen::Vector3d& up_W) {
  Eigen::Vector3d f = target_W - eye_W;
  if (!(f.norm() > 1e-9) || !f.allFinite()) {
    throw std::invalid_argument("Camera: eye_W and target_W must differ and be finite");
  }
  f.normalize();
  Eigen::Vector3d s = f.cross(up_W);
  if (s.norm() < 1e-6) s = f.cross(Eigen::Vector3d::UnitX());  // looking along up
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  view_.setIdentity();
  view_.block<1, 3>(0, 0) = s.transpose();
  view_.block<1, 3>(1, 0) = u.transpose();
  view_.block<1, 3>(2, 0) = -f.transpose();
  view_(0, 3) = -s.dot(eye_W);
  view_(1, 3) = -u.dot(eye_W);
  view_(2, 3) = f.dot(eye_W);
  eye_W_ = eye_W;
}

Camera Camera::perspective(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                           const Eigen::Vector3d& up_W, double fov_deg, int width_px, int height_px,
                           double near_m, double far_m) {
  checkCommon(width_px, height_px, near_m, far_m);
  if (!(fov_deg > 1.0 && fov_deg < 170.0)) {
    throw std::invalid_argument("Camera: fov_deg must be in (1, 170), got " +
                                std::to_string(fov_deg));
  }
  Camera c;
  c.lookAt(eye_W, target_W, up_W);
  c.width_px_ = width_px;
  c.height_px_ = height_px;
  c.tan_half_fov_ = std::tan(0.5 * fov_deg * std::numbers::pi / 180.0);
  const double aspect = static_cast<double>(width_px) / height_px;
  const double f = 1.0 / c.tan_half_fov_;
  c.projection_.setZero();
  c.projection_(0, 0) = f / aspect;
  c.projection_(1, 1) = f;
  c.projection_(2, 2) = (far_m + near_m) / (near_m - far_m);
  c.projection_(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  c.projection_(3, 2) = -1.0;
  return c;
}

Camera Camera::orthographic(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                            const Eigen::Vector3d& up_W, double view_height_m, int width_px,
                            int height_px, double near_m, double far_m) {
  checkCommon(width_px, height_px, near_m, far_m);
  if (!(view_height_m > 0.0)) {
    throw std::invalid_argument("Camera: view_height_m must be > 0");
  }
  Camera c;
  c.lookAt(eye_W, target_W, up_W);
  c.orthographic_ = true;
  c.width_px_ = width_px;
  c.height_px_ = height_px;
  c.view_height_m_ = view_height_m;
  const double aspect = static_cast<double>(width_px) / height_px;
  const double top = 0.5 * view_height_m, right = top * aspect;
  c.projection_.setIdentity();
  c.projection_(0, 0) = 1.0 / right;
  c.projection_(1, 1) = 1.0 / top;
  c.projection_(2, 2) = -2.0 / (far_m - near_m);
  c.projection_(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return c;
}

std::optional<Eigen::Vector2d> Camera::project_px(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector4d clip = projection_ * (view_ * p_W.homogeneous());
  if (!(clip.w() > 1e-9)) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width_px_, 0.5 * (1.0 - ndc.y()) * height_px_);
}

double Camera::metresPerPixel(const Eigen::Vector3d& p_W) const {
  if (orthographic_) return view_height_m_ / height_px_;
  const double depth = std::max(-(view_ * p_W.homogeneous()).z(), 1e-3);
  return 2.0 * depth * tan_half_fov_ / height_px_;
}

}  // namespace slungsim
