#pragma once
// Small helpers shared by controllers: ZYX Euler angles from a quaternion (roll about x, pitch
// about y, yaw about z; R = Rz(yaw) Ry(pitch) Rx(roll)).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace slungsim {

struct EulerZYX {
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

inline EulerZYX eulerZYX(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  EulerZYX e;
  e.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  e.roll_rad = std::atan2(R(2, 1), R(2, 2));
  e.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  return e;
}

inline double wrapPi(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * M_PI);
}

}  // namespace slungsim
