#pragma once
// LQR about hover on the linearised planar slung-load model (see LqrDesign.hpp). The gain is
// computed at construction from the PlantModel (masses, rod length, inertia, g, control period):
// discrete-time LQR of the ZOH model at the control period, DARE solved by doubling.
//  * "lqr": states (e_x, e_z, theta, alpha, e_xdot, e_zdot, thetadot, alphadot) -> (du, tau_y).
//  * "lqr-no-alpha": the payload lumped into the vehicle, states
//    (e_x, e_z, theta, e_xdot, e_zdot, thetadot); alpha is ignored.
// Lateral axis: a second design of the same model with the roll inertia, mirrored: the
// pitch-like coordinate is -phi (positive roll accelerates toward -y) and beta takes alpha's
// place; tau_x = -tau_pitch-like. Yaw: PD. Errors are taken in the heading frame.
// Large-signal handling (the gain is designed about hover; outside small errors the linear law
// is kept in the region it was designed for):
//  * position errors clamped to +-max_position_error_m, velocity errors to
//    +-max_velocity_error_m_s, alpha/beta and their rates to +-max_alpha_rad,
//    +-max_alpha_rate_rad_s (taken in the heading frame);
//  * the torque row is applied in attitude-cascade form: theta_d = -(K_rest x_rest)/K_theta
//    (identical to u = -K x in the linear region), theta_d clamped to +-max_tilt_rad and
//    (theta - theta_d) to +-max_attitude_error_rad;
//  * thrust ((M+m)(g + a_z,ref) + du) / max(cos(theta) cos(phi), cos(max_tilt_rad)), clamped to
//    [0, 4 f_max - 2 |tau|_max / d] so the rotor carrying the roll/pitch torque never saturates
//    (the mixer keeps thrust and scales roll/pitch, so a saturated collective = no attitude).
// Fail-safe on non-finite input: hover thrust, zero torque.

#include <Eigen/Dense>

#include "controllers/Controller.hpp"

namespace slungsim {

struct LqrGains {
  bool use_alpha = true;  ///< "lqr" (true) or "lqr-no-alpha" (false)
  double q_ex_1_m2 = 4.0;
  double q_ez_1_m2 = 4.0;
  double q_theta_1_rad2 = 10.0;
  double q_alpha_1_rad2 = 1.0;
  double q_vx_s2_m2 = 1.0;
  double q_vz_s2_m2 = 1.0;
  double q_theta_rate_s2_rad2 = 0.1;
  double q_alpha_rate_s2_rad2 = 0.1;
  double r_thrust_1_N2 = 1.0;
  double r_torque_1_N2m2 = 10.0;
  double max_position_error_m = 1.0;
  double kp_yaw_Nm_rad = 0.2;
  double kd_yaw_Nm_s_rad = 0.05;
  double max_velocity_error_m_s = 2.0;  ///< clamp on each velocity error component
  /// Limit of the attitude (pitch, -roll) the torque law drives toward, and of the thrust tilt
  /// compensation.
  double max_tilt_rad = 0.5;
  double max_attitude_error_rad = 0.3;  ///< clamp on (angle - desired angle) in the torque law
  double max_alpha_rad = 0.5;           ///< clamp on the alpha (beta) the LQR sees
  double max_alpha_rate_rad_s = 5.0;    ///< clamp on the alpha (beta) rate the LQR sees
};

class LqrController final : public Controller {
 public:
  LqrController(const PlantModel& plant, const LqrGains& gains);
  Command update(const Observation& observation, const Reference& reference) override;
  void reset() override {}  // static state feedback: no internal state
  std::string_view name() const override { return gains_.use_alpha ? "lqr" : "lqr-no-alpha"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<LqrController>(*this);
  }

  const LqrGains& gains() const { return gains_; }
  /// 2 x n gain of the longitudinal design (rows du, tau_y), u = -K x.
  const Eigen::MatrixXd& pitchGain() const { return K_pitch_; }
  /// 2 x n gain of the lateral (mirrored) design.
  const Eigen::MatrixXd& rollGain() const { return K_roll_; }

 private:
  PlantModel plant_;
  LqrGains gains_;
  Eigen::MatrixXd K_pitch_, K_roll_;
};

/// The Q, R of the gains for the given variant (diagonal), and the continuous model.
Eigen::MatrixXd lqrStateWeights(const LqrGains& gains);
Eigen::MatrixXd lqrInputWeights(const LqrGains& gains);

}  // namespace slungsim
