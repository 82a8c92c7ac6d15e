#pragma once
// PX4-style cascade (baseline, no alpha feedback):
//   position P -> velocity setpoint (clamped) -> velocity PID -> desired acceleration
//   -> thrust vector F = m_tot (a_des + g e_z) with a tilt limit -> desired attitude (yaw hold)
//   -> attitude P on the rotation error -> body-rate setpoint (clamped) -> body-rate PID ->
//   torques.
// Anti-windup: both integrators are clamped and integrate conditionally (the velocity integrator
// freezes while the thrust vector is tilt- or thrust-saturated and the error would deepen it; the
// rate integrator freezes while the torque is clamped in the same direction).
// Fail-safe on non-finite input: hover thrust, zero torque, state untouched.

#include "controllers/Controller.hpp"

namespace slungsim {

struct PidCascadeGains {
  double kp_pos_xy_1_s = 1.0;
  double kp_pos_z_1_s = 1.0;
  double max_vel_xy_m_s = 3.0;
  double max_vel_z_m_s = 2.0;
  double kp_vel_xy_1_s = 2.0;
  double ki_vel_xy_1_s2 = 0.4;
  double kd_vel_xy = 0.0;  ///< dimensionless (acceleration per velocity-error rate)
  double kp_vel_z_1_s = 3.0;
  double ki_vel_z_1_s2 = 1.0;
  double kd_vel_z = 0.0;               ///< dimensionless
  double max_vel_integral_m_s2 = 2.0;  ///< clamp on each integrator's acceleration contribution
  double max_tilt_rad = 0.5;
  double kp_att_rp_1_s = 8.0;   ///< roll/pitch attitude P
  double kp_att_yaw_1_s = 2.0;  ///< yaw attitude P
  double max_rate_rp_rad_s = 4.0;
  double max_rate_yaw_rad_s = 2.0;
  double kp_rate_rp_Nm_s_rad = 0.3;  ///< roll/pitch rate P (about J * 40 rad/s)
  double ki_rate_rp_Nm_rad = 0.1;
  double kd_rate_rp_Nm_s2_rad = 0.0;  ///< on measured rate
  double kp_rate_yaw_Nm_s_rad = 0.1;
  double ki_rate_yaw_Nm_rad = 0.02;
  double max_rate_integral_Nm = 0.05;  ///< clamp on each rate integrator's torque contribution
};

class PidCascadeController final : public Controller {
 public:
  PidCascadeController(const PlantModel& plant, const PidCascadeGains& gains);
  Command update(const Observation& observation, const Reference& reference) override;
  void reset() override;
  std::string_view name() const override { return "pid-cascade"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<PidCascadeController>(*this);
  }

  const PidCascadeGains& gains() const { return gains_; }
  /// Tilt of the desired thrust direction at the last update (diagnostics, tests).
  double lastDesiredTilt_rad() const { return last_tilt_rad_; }
  /// Desired pitch (rotation about y of the desired body z axis) at the last update.
  double lastDesiredPitch_rad() const { return last_pitch_d_rad_; }
  const Eigen::Vector3d& velocityIntegral_m_s2() const { return vel_integral_m_s2_; }
  const Eigen::Vector3d& rateIntegral_Nm() const { return rate_integral_Nm_; }

 private:
  PlantModel plant_;
  PidCascadeGains gains_;
  // State (cleared by reset()).
  Eigen::Vector3d vel_integral_m_s2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_integral_Nm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_vel_error_m_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_w_B_rad_s_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
  double last_tilt_rad_ = 0.0, last_pitch_d_rad_ = 0.0;
};

}  // namespace slungsim
