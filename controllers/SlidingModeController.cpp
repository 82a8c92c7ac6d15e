#include "controllers/SlidingModeController.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/ControllerUtil.hpp"
#include "controllers/SlidingModeLaws.hpp"

namespace slungsim {

SlidingModeController::SlidingModeController(const PlantModel& plant, const SlidingModeGains& gains)
    : plant_(plant), gains_(gains) {
  if (!(plant.totalMass_kg() > 0.0)) throw std::invalid_argument("plant mass must be > 0");
  if (!(plant.control_period_s > 0.0)) throw std::invalid_argument("control period must be > 0");
  if (!(gains.max_tilt_rad > 0.0 && gains.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
  if (!(gains.k_i_x_1_s3 >= 0.0 && gains.k_i_y_1_s3 >= 0.0)) {
    throw std::invalid_argument("controller.gains.k_i_x_1_s3 and k_i_y_1_s3 must be >= 0");
  }
  if (!(gains.integral_limit_m_s2 > 0.0)) {
    throw std::invalid_argument("controller.gains.integral_limit_m_s2 must be > 0");
  }
}

void SlidingModeController::reset() {
  alpha_integral_rad_s_ = 0.0;
  beta_integral_rad_s_ = 0.0;
  integral_x_ = integral_y_ = PositionIntegral{};
  last_accel_W_.setZero();
  last_integral_accel_W_.setZero();
  last_theta_d_rad_ = last_phi_d_rad_ = last_x_d_m_ = 0.0;
}

Command SlidingModeController::update(const Observation& o, const Reference& ref) {
  // Fail safe: level hover thrust, no torque, and leave the integrators untouched. (The time
  // stamp is not used by this law and is not checked.)
  if (!isFiniteMeasurement(o) || !isFinite(ref)) return hoverFailSafe(plant_);
  const SlidingModeGains& k = gains_;
  const double g = plant_.gravity_m_s2;
  const double dt = plant_.control_period_s;
  const EulerZYX euler = eulerZYX(o.q_WB);
  const EulerRatesZYX rates = eulerRatesZYX(euler, o.w_B);
  const double phi = euler.roll_rad, theta = euler.pitch_rad, psi = euler.yaw_rad;

  // alpha / beta feedback absorbed into the desired trajectory (paper Sec. 2.4).
  alpha_integral_rad_s_ += o.alpha_rad * dt;
  beta_integral_rad_s_ += o.beta_rad * dt;
  Eigen::Vector3d p_d = ref.p_W, v_d = ref.v_W, a_d = ref.a_W;
  p_d.x() += k.k_alpha_m_s_rad * alpha_integral_rad_s_;
  v_d.x() += k.k_alpha_m_s_rad * o.alpha_rad;
  a_d.x() += k.k_alpha_m_s_rad * o.alpha_rate_rad_s;
  p_d.y() += k.k_beta_m_s_rad * beta_integral_rad_s_;
  v_d.y() += k.k_beta_m_s_rad * o.beta_rad;
  a_d.y() += k.k_beta_m_s_rad * o.beta_rate_rad_s;
  last_x_d_m_ = p_d.x();

  // Horizontal laws produce desired accelerations in the world frame, then in the heading frame.
  const Eigen::Vector3d e = o.p_W - p_d;
  const Eigen::Vector3d e_dot = o.v_W - v_d;
  double theta1_W = slidingModeAcceleration(e.x(), e_dot.x(), a_d.x(), k.k_x_m_s2, k.lambda_x_1_s);
  double phi1_W = slidingModeAcceleration(e.y(), e_dot.y(), a_d.y(), k.k_y_m_s2, k.lambda_y_1_s);
  // Integral action (off at k_i = 0: nothing is added, so the paper's law is bit-identical).
  const double max_accel_m_s2 = g * std::tan(k.max_tilt_rad);
  if (k.k_i_x_1_s3 != 0.0) {
    last_integral_accel_W_.x() = integral_x_.step(e.x(), dt, k.k_i_x_1_s3, k.integral_limit_m_s2,
                                                  last_accel_W_.x(), max_accel_m_s2);
    theta1_W += last_integral_accel_W_.x();
  }
  if (k.k_i_y_1_s3 != 0.0) {
    last_integral_accel_W_.y() = integral_y_.step(e.y(), dt, k.k_i_y_1_s3, k.integral_limit_m_s2,
                                                  last_accel_W_.y(), max_accel_m_s2);
    phi1_W += last_integral_accel_W_.y();
  }
  last_accel_W_ = {theta1_W, phi1_W};
  const HeadingXY a_H = toHeadingFrame(theta1_W, phi1_W, std::cos(psi), std::sin(psi));
  const double theta_d = desiredPitchFromAcceleration(a_H.forward, g, k.max_tilt_rad);
  const double phi_d = desiredRollFromAcceleration(a_H.left, theta_d, g, k.max_tilt_rad);
  last_theta_d_rad_ = theta_d;
  last_phi_d_rad_ = phi_d;

  Command cmd;
  cmd.torque_B_Nm.y() = slidingModeAttitudeTorque(theta, rates.pitch_rate_rad_s, theta_d,
                                                  k.k_tau_Nm, k.lambda_theta_1_s);
  cmd.torque_B_Nm.x() = slidingModeAttitudeTorque(phi, rates.roll_rate_rad_s, phi_d,
                                                  k.k_tau_roll_Nm, k.lambda_phi_1_s);
  cmd.torque_B_Nm.z() =
      yawHoldTorque(psi, rates.yaw_rate_rad_s, ref.yaw_rad, k.kp_yaw_Nm_rad, k.kd_yaw_Nm_s_rad);

  // Vertical law (paper Sec. 2.3).
  cmd.thrust_N = paperVerticalThrust(plant_, verticalSlidingModeGains(k), o, ref, euler);
  return cmd;
}

void registerSlidingModeController(ControllerRegistry& registry) {
  const SlidingModeGains d;
  ControllerEntry entry;
  entry.name = "sliding-mode";
  entry.description =
      "Salazar et al. 2024 sliding-mode laws (atan for sign) with alpha fed back into the "
      "trajectory";
  entry.gains = {
      {"k_z_N", d.k_z_N, "vertical gain (Table 1)"},
      {"lambda_z_1_s", d.lambda_z_1_s, "vertical surface slope"},
      {"vertical_rate_scaled_by_mass", 0.0, "1: r1 uses (M+m) zdot (dimensionally consistent)"},
      {"k_x_m_s2", d.k_x_m_s2, "longitudinal gain (Table 1)"},
      {"lambda_x_1_s", d.lambda_x_1_s, "longitudinal surface slope"},
      {"k_tau_Nm", d.k_tau_Nm, "pitch torque gain (Table 1)"},
      {"lambda_theta_1_s", d.lambda_theta_1_s, "pitch surface slope (paper: 1)"},
      {"k_alpha_m_s_rad", d.k_alpha_m_s_rad, "alpha feedback gain (0 = without feedback)"},
      {"k_i_x_1_s3", d.k_i_x_1_s3,
       "integral gain on x - x_d (not in the paper; 0 = the paper's law)"},
      {"k_i_y_1_s3", d.k_i_y_1_s3, "integral gain on y - y_d (not in the paper)"},
      {"integral_limit_m_s2", d.integral_limit_m_s2, "anti-windup bound on |k_i * integral|"},
      {"k_y_m_s2", d.k_y_m_s2, "lateral gain"},
      {"lambda_y_1_s", d.lambda_y_1_s, "lateral surface slope"},
      {"k_tau_roll_Nm", d.k_tau_roll_Nm, "roll torque gain"},
      {"lambda_phi_1_s", d.lambda_phi_1_s, "roll surface slope"},
      {"k_beta_m_s_rad", d.k_beta_m_s_rad, "beta feedback gain"},
      {"kp_yaw_Nm_rad", d.kp_yaw_Nm_rad, "yaw hold proportional gain"},
      {"kd_yaw_Nm_s_rad", d.kd_yaw_Nm_s_rad, "yaw hold rate gain"},
      {"max_tilt_rad", d.max_tilt_rad, "desired tilt clamp"},
  };
  entry.presets["paper-literal"] = {
      {"lambda_theta_1_s", 1.0}, {"lambda_phi_1_s", 1.0}, {"lambda_x_1_s", 1.0},
      {"lambda_y_1_s", 1.0},     {"lambda_z_1_s", 1.0},
  };
  entry.presets["no-alpha-feedback"] = {{"k_alpha_m_s_rad", 0.0}, {"k_beta_m_s_rad", 0.0}};
  // The paper's law plus integral action on the horizontal position (README, Controllers):
  // k_i = 0.2 1/s^3 puts the linearised x loop s^3 + (k_x + 1) s^2 + k_x lambda_x s + k_i at its
  // best slowest pole (-0.28 +- 0.27j 1/s for the Table 1 k_x = 0.89, lambda_x = 1).
  entry.presets["position-integral"] = {{"k_i_x_1_s3", 0.2}, {"k_i_y_1_s3", 0.2}};
  entry.make = [](const PlantModel& plant, const GainValues& v) -> std::unique_ptr<Controller> {
    SlidingModeGains g;
    g.k_z_N = v.at("k_z_N");
    g.lambda_z_1_s = v.at("lambda_z_1_s");
    g.vertical_rate_scaled_by_mass = v.at("vertical_rate_scaled_by_mass") != 0.0;
    g.k_x_m_s2 = v.at("k_x_m_s2");
    g.lambda_x_1_s = v.at("lambda_x_1_s");
    g.k_tau_Nm = v.at("k_tau_Nm");
    g.lambda_theta_1_s = v.at("lambda_theta_1_s");
    g.k_alpha_m_s_rad = v.at("k_alpha_m_s_rad");
    g.k_i_x_1_s3 = v.at("k_i_x_1_s3");
    g.k_i_y_1_s3 = v.at("k_i_y_1_s3");
    g.integral_limit_m_s2 = v.at("integral_limit_m_s2");
    g.k_y_m_s2 = v.at("k_y_m_s2");
    g.lambda_y_1_s = v.at("lambda_y_1_s");
    g.k_tau_roll_Nm = v.at("k_tau_roll_Nm");
    g.lambda_phi_1_s = v.at("lambda_phi_1_s");
    g.k_beta_m_s_rad = v.at("k_beta_m_s_rad");
    g.kp_yaw_Nm_rad = v.at("kp_yaw_Nm_rad");
    g.kd_yaw_Nm_s_rad = v.at("kd_yaw_Nm_s_rad");
    g.max_tilt_rad = v.at("max_tilt_rad");
    return std::make_unique<SlidingModeController>(plant, g);
  };
  entry.restrict({"max_tilt_rad"}, NumberRule::open(0.0, M_PI / 2));
  entry.restrict({"vertical_rate_scaled_by_mass"}, NumberRule::zeroOrOne());
  entry.restrict({"k_i_x_1_s3", "k_i_y_1_s3"}, NumberRule::nonNegative());
  entry.restrict({"integral_limit_m_s2"}, NumberRule::positive());
  registry.add(std::move(entry));
}

}  // namespace slungsim
