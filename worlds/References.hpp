#pragma once
// Reference trajectories: setpoint, constant velocity, sawtooth velocity (the paper's abrupt
// velocity change: v rises linearly from 0 to v_max over ramp_s, then drops to 0 at once). Timed
// waypoints joined by the minimum-jerk spline are worlds/WaypointReference.hpp.

#include <vector>

#include "controllers/Controller.hpp"

namespace slungsim {

/// Holds a fixed position and yaw.
class SetpointReference final : public ReferenceTrajectory {
 public:
  SetpointReference(const Eigen::Vector3d& p_W_m, double yaw_rad);
  Reference at(double t_s) const override;

 private:
  Reference reference_;
};

/// p(t) = start + v t; starts at t = start_s (holding before), optionally stops after duration_s.
class ConstantVelocityReference final : public ReferenceTrajectory {
 public:
  ConstantVelocityReference(const Eigen::Vector3d& start_W_m, const Eigen::Vector3d& v_W_m_s,
                            double start_s, double duration_s, double yaw_rad);
  Reference at(double t_s) const override;
  std::vector<double> abruptChangeTimes_s(double until_s, double min_spacing_s) const override;

 private:
  Eigen::Vector3d start_W_m_, v_W_m_s_;
  double start_s_, duration_s_, yaw_rad_;
};

/// Sawtooth velocity along a unit direction: after start_s, each cycle ramps the speed from 0 to
/// v_max over ramp_s, drops to 0 at once, then holds for hold_s; `cycles` times, then hovers.
/// Every member function is O(1) in `cycles` (or bounded by the horizon it is given).
class SawtoothVelocityReference final : public ReferenceTrajectory {
 public:
  SawtoothVelocityReference(const Eigen::Vector3d& start_W_m, const Eigen::Vector3d& direction_W,
                            double v_max_m_s, double ramp_s, double hold_s, int cycles,
                            double start_s, double yaw_rad);
  Reference at(double t_s) const override;
  std::vector<double> abruptChangeTimes_s(double until_s, double min_spacing_s) const override;

 private:
  Eigen::Vector3d start_W_m_, direction_W_;
  double v_max_m_s_, ramp_s_, hold_s_;
  int cycles_;
  double start_s_, yaw_rad_;
};

}  // namespace slungsim
