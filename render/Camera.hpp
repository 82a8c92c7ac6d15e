#pragma once
// A pinhole (perspective) or orthographic camera: view and projection matrices in GL
// conventions (right-handed eye frame looking down -z, clip depth in [-1, 1]) and the pixel a
// world point lands on. Pixel coordinates: x right, y down, origin at the top-left corner of the
// image, pixel (i, j) covers [i, i+1) x [j, j+1) (so its centre is at i + 0.5, j + 0.5).

#include <Eigen/Core>
#include <optional>

namespace slungsim {

class Camera {
 public:
  /// fov_deg is the vertical field of view. Throws std::invalid_argument on bad arguments.
  static Camera perspective(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                            const Eigen::Vector3d& up_W, double fov_deg, int width_px,
                            int height_px, double near_m = 0.05, double far_m = 1000.0);
  /// view_height_m is the visible height of the image plane.
  static Camera orthographic(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                             const Eigen::Vector3d& up_W, double view_height_m, int width_px,
                             int height_px, double near_m = 0.05, double far_m = 1000.0);

  const Eigen::Matrix4d& view() const { return view_; }              ///< world -> eye
  const Eigen::Matrix4d& projection() const { return projection_; }  ///< eye -> clip
  Eigen::Matrix4d viewProjection() const { return projection_ * view_; }
  const Eigen::Vector3d& eye_W() const { return eye_W_; }
  Eigen::Vector3d forward_W() const { return -view_.block<1, 3>(2, 0).transpose(); }
  bool isOrthographic() const { return orthographic_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

  /// The pixel p_W projects to, or nothing if it is behind the camera or outside the depth range.
  std::optional<Eigen::Vector2d> project_px(const Eigen::Vector3d& p_W) const;
  /// Size in metres of one pixel at the depth of p_W (for constant-width lines).
  double metresPerPixel(const Eigen::Vector3d& p_W) const;

 private:
  Camera() = default;
  void lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
              const Eigen::Vector3d& up_W);

  Eigen::Matrix4d view_ = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection_ = Eigen::Matrix4d::Identity();
  Eigen::Vector3d eye_W_ = Eigen::Vector3d::Zero();
  bool orthographic_ = false;
  int width_px_ = 1, height_px_ = 1;
  double tan_half_fov_ = 0.5, view_height_m_ = 1.0;
};

}  // namespace slungsim
