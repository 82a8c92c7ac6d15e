#pragma once
// Everything the scene renderer draws for one frame: the sample plus the recorder's own history
// (trail, integrated blade angles).

#include <Eigen/Core>
#include <array>
#include <span>

#include "engine/SimSample.hpp"

namespace slungsim {

struct SceneFrame {
  SimSample sample;
  std::span<const Eigen::Vector3d> trail_W;  ///< past vehicle positions, oldest first [m]
  std::array<double, 4> rotor_angle_rad{};   ///< drawn blade angle of each rotor about z_B
  bool xz_backdrop = false;  ///< draw a gridded x–z wall behind the vehicle (side views)
  bool ghost = false;        ///< draw a translucent vehicle at the reference position
};

}  // namespace slungsim
