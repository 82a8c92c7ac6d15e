#pragma once
// The paper's controller (Salazar et al. 2024, Sections 2.3-2.4; restated in MODEL.md):
// sliding-mode laws for altitude, longitudinal position and pitch, with sign() replaced by atan(),
// and the slung angle alpha fed back into the desired trajectory:
//   x_d = x_ref + k_alpha * int(alpha), xdot_d = vx_ref + k_alpha * alpha,
//   xddot_d = ax_ref + k_alpha * alphadot.
// The lateral (y, roll) axis uses the same structure (with beta feedback), yaw a PD.
// Optional integral action on the horizontal position error (k_i_x, k_i_y; 0 by default, which is
// the paper's law exactly): theta1 -= k_i sum((x - x_d) dt), with anti-windup (PositionIntegral).

#include "controllers/Controller.hpp"
#include "controllers/SlidingModeLaws.hpp"

namespace slungsim {

struct SlidingModeGains {
  // Vertical (paper 2.3): S_z = e_zdot + lambda_z e_z, r1 = -c e_zdot - k_z atan(S_z),
  // u = (m_tot (g + az_ref) + r1) / (cos(theta) cos(phi)).
  double k_z_N = 0.44;        ///< Table 1
  double lambda_z_1_s = 2.0;  ///< surface slope; the literal 1 leaves a 0.37 1/s pole
  bool vertical_rate_scaled_by_mass = false;  ///< c = m_tot instead of the published c = 1
  // Longitudinal (paper 2.4): S_x = e_xdot + lambda_x e_x,
  // theta1 = -k_x atan(S_x) + xddot_d - e_xdot, theta_d = atan(theta1 / g).
  double k_x_m_s2 = 0.89;  ///< Table 1
  double lambda_x_1_s = 1.0;
  // Pitch: tau = -k_tau atan(thetadot + lambda_theta (theta - theta_d)).
  double k_tau_Nm = 1.53;          ///< Table 1
  double lambda_theta_1_s = 20.0;  ///< fast attitude surface (MODEL.md); paper-literal: 1
  double k_alpha_m_s_rad = 1.0;    ///< alpha feedback gain; 0 = "without alpha feedback"
  // Integral action on e = p - p_d (world x and y), not in the paper; 0 = the paper's law.
  double k_i_x_1_s3 = 0.0;
  double k_i_y_1_s3 = 0.0;
  double integral_limit_m_s2 = 9.81;  ///< anti-windup: |k_i I| <= this (g tan(pi/4))
  // Lateral, same structure (not in the paper, which flies in x-z only).
  double k_y_m_s2 = 0.89;
  double lambda_y_1_s = 1.0;
  double k_tau_roll_Nm = 1.53;
  double lambda_phi_1_s = 20.0;
  double k_beta_m_s_rad = 1.0;
  // Yaw hold, PD.
  double kp_yaw_Nm_rad = 0.2;
  double kd_yaw_Nm_s_rad = 0.05;
  double max_tilt_rad = 0.7853981633974483;  ///< desired-tilt clamp; the law needs |theta|<pi/4
};

class SlidingModeController final : public Controller {
 public:
  SlidingModeController(const PlantModel& plant, const SlidingModeGains& gains);
  Command update(const Observation& observation, const Reference& reference) override;
  void reset() override;
  std::string_view name() const override { return "sliding-mode"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<SlidingModeController>(*this);
  }

  const SlidingModeGains& gains() const { return gains_; }
  /// Desired pitch and roll computed at the last update (diagnostics, tests).
  double lastDesiredPitch_rad() const { return last_theta_d_rad_; }
  double lastDesiredRoll_rad() const { return last_phi_d_rad_; }
  /// The alpha-augmented longitudinal target x_d at the last update.
  double lastDesiredX_m() const { return last_x_d_m_; }
  /// The integral terms -k_i I (world x, y) at the last update [m/s^2]; 0 without integral action.
  double lastIntegralAccelX_m_s2() const { return last_integral_accel_W_.x(); }
  double lastIntegralAccelY_m_s2() const { return last_integral_accel_W_.y(); }

 private:
  PlantModel plant_;
  SlidingModeGains gains_;
  // State (cleared by reset()).
  double alpha_integral_rad_s_ = 0.0;
  double beta_integral_rad_s_ = 0.0;
  PositionIntegral integral_x_, integral_y_;
  Eigen::Vector2d last_accel_W_ = Eigen::Vector2d::Zero();  ///< desired (theta1, phi1), world
  Eigen::Vector2d last_integral_accel_W_ = Eigen::Vector2d::Zero();
  double last_theta_d_rad_ = 0.0, last_phi_d_rad_ = 0.0, last_x_d_m_ = 0.0;
};

}  // namespace slungsim
