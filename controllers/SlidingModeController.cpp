#include "controllers/SlidingModeController.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/Attitude.hpp"
#include "controllers/ControllerRegistry.hpp"

namespace slungsim {
namespace {

bool allFinite(const Observation& o) {
  return o.p_W.allFinite() && o.v_W.allFinite() && o.q_WB.coeffs().allFinite() &&
         o.w_B.allFinite() && std::isfinite(o.alpha_rad) && std::isfinite(o.alpha_rate_rad_s) &&
         std::isfinite(o.beta_rad) && std::isfinite(o.beta_rate_rad_s);
}

bool allFinite(const Reference& r) {
  return r.p_W.allFinite() && r.v_W.allFinite() && r.a_W.allFinite() && std::isfinite(r.yaw_rad);
}

}  // namespace

SlidingModeController::SlidingModeController(const PlantModel& plant, const SlidingModeGains& gains)
    : plant_(plant), gains_(gains) {
  if (!(plant.totalMass_kg() > 0.0)) throw std::invalid_argument("plant mass must be > 0");
  if (!(plant.control_period_s > 0.0)) throw std::invalid_argument("control period must be > 0");
  if (!(gains.max_tilt_rad > 0.0 && gains.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
}

void SlidingModeController::reset() {
  alpha_integral_rad_s_ = 0.0;
  beta_integral_rad_s_ = 0.0;
  last_theta_d_rad_ = last_phi_d_rad_ = last_x_d_m_ = 0.0;
}

Command SlidingModeController::update(const Observation& o, const Reference& ref) {
  const double g = plant_.gravity_m_s2;
  const double m_tot = plant_.totalMass_kg();
  if (!allFinite(o) || !allFinite(ref)) {
    // Fail safe: level hover thrust, no torque, and leave the integrators untouched.
    Command hold;
    hold.thrust_N = m_tot * g;
    return hold;
  }
  const SlidingModeGains& k = gains_;
  const double dt = plant_.control_period_s;
  const EulerZYX euler = eulerZYX(o.q_WB);
  const double phi = euler.roll_rad, theta = euler.pitch_rad, psi = euler.yaw_rad;
  // Euler-angle rates from body rates (ZYX).
  const double p = o.w_B.x(), q = o.w_B.y(), r = o.w_B.z();
  const double phi_dot = p + (q * std::sin(phi) + r * std::cos(phi)) * std::tan(theta);
  const double theta_dot = q * std::cos(phi) - r * std::sin(phi);
  const double psi_dot = (q * std::sin(phi) + r * std::cos(phi)) / std::cos(theta);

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
  const double s_x = e_dot.x() + k.lambda_x_1_s * e.x();
  const double s_y = e_dot.y() + k.lambda_y_1_s * e.y();
  const double theta1_W = -k.k_x_m_s2 * std::atan(s_x) + a_d.x() - e_dot.x();
  const double phi1_W = -k.k_y_m_s2 * std::atan(s_y) + a_d.y() - e_dot.y();
  const double c_psi = std::cos(psi), s_psi = std::sin(psi);
  const double a_forward = c_psi * theta1_W + s_psi * phi1_W;
  const double a_left = -s_psi * theta1_W + c_psi * phi1_W;
  const double theta_d = std::clamp(std::atan(a_forward / g), -k.max_tilt_rad, k.max_tilt_rad);
  // Thrust direction (cos(phi) sin(theta), -sin(phi), cos(phi) cos(theta)): a_left/g =
  // -tan(phi)/cos(theta).
  const double phi_d =
      std::clamp(-std::atan(a_left * std::cos(theta_d) / g), -k.max_tilt_rad, k.max_tilt_rad);
  last_theta_d_rad_ = theta_d;
  last_phi_d_rad_ = phi_d;

  Command cmd;
  cmd.torque_B_Nm.y() = -k.k_tau_Nm * std::atan(theta_dot + k.lambda_theta_1_s * (theta - theta_d));
  cmd.torque_B_Nm.x() = -k.k_tau_roll_Nm * std::atan(phi_dot + k.lambda_phi_1_s * (phi - phi_d));
  cmd.torque_B_Nm.z() = -k.kp_yaw_Nm_rad * wrapPi(psi - ref.yaw_rad) - k.kd_yaw_Nm_s_rad * psi_dot;

  // Vertical law (paper Sec. 2.3).
  const double ez = o.p_W.z() - ref.p_W.z();
  const double ez_dot = o.v_W.z() - ref.v_W.z();
  const double s_z = ez_dot + k.lambda_z_1_s * ez;
  const double rate_gain = k.vertical_rate_scaled_by_mass ? m_tot : 1.0;
  const double r1 = -rate_gain * ez_dot - k.k_z_N * std::atan(s_z);
  const double tilt_cos =
      std::max(std::cos(theta) * std::cos(phi), std::cos(k.max_tilt_rad));  // valid |tilt|<pi/4
  const double thrust_max = 4.0 * plant_.max_rotor_thrust_N;
  cmd.thrust_N = std::clamp((m_tot * (g + ref.a_W.z()) + r1) / tilt_cos, 0.0, thrust_max);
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
  registry.add(std::move(entry));
}

}  // namespace slungsim
