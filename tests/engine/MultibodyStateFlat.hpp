#pragma once
// A MultibodyState as one list of numbers (base position, rotation, velocity, angular velocity,
// then every joint position and rate), for tests that compare two models coordinate by
// coordinate (DirectStepTest, HingeStopTest).
#include <vector>

#include "engine/SimState.hpp"

namespace slungsim::testing {

inline std::vector<double> flattenState(const MultibodyState& s) {
  std::vector<double> v;
  for (int i = 0; i < 3; ++i) v.push_back(s.base_position_W_m[i]);
  for (int i = 0; i < 4; ++i) v.push_back(s.base_rotation_BW_xyzw[i]);
  for (int i = 0; i < 3; ++i) v.push_back(s.base_velocity_W_m_s[i]);
  for (int i = 0; i < 3; ++i) v.push_back(s.base_angular_velocity_W_rad_s[i]);
  v.insert(v.end(), s.joint_positions.begin(), s.joint_positions.end());
  v.insert(v.end(), s.joint_velocities.begin(), s.joint_velocities.end());
  return v;
}

}  // namespace slungsim::testing
