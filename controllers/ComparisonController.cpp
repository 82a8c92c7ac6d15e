#include "controllers/ComparisonController.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/ControllerUtil.hpp"
#include "controllers/SlidingModeLaws.hpp"

namespace slungsim {

ComparisonController::ComparisonController(const PlantModel& plant, const ComparisonGains& gains)
    : plant_(plant), gains_(gains) {
  if (!(plant.totalMass_kg() > 0.0)) throw std::invalid_argument("plant mass must be > 0");
  if (!(plant.inertia_B_kgm2.minCoeff() > 0.0)) {
    throw std::invalid_argument("plant.inertia_B_kgm2 must be > 0");
  }
  if (!(gains.lambda_a_1_s > 0.0)) {
    throw std::invalid_argument("controller.gains.lambda_a_1_s must be > 0");
  }
  if (!(gains.k_a_1_s > 0.0)) throw std::invalid_argument("controller.gains.k_a_1_s must be > 0");
  if (!(gains.max_tilt_rad > 0.0 && gains.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
}

Command ComparisonController::update(const Observation& o, const Reference& ref) {
  if (!isFinite(o) || !isFinite(ref)) return hoverFailSafe(plant_);
  const ComparisonGains& k = gains_;
  const double g = plant_.gravity_m_s2;
  const EulerZYX euler = eulerZYX(o.q_WB);
  const EulerRatesZYX rates = eulerRatesZYX(euler, o.w_B);
  const double phi = euler.roll_rad, theta = euler.pitch_rad, psi = euler.yaw_rad;

  // Errors in the heading frame (forward, left).
  const Eigen::Vector3d e_W = o.p_W - ref.p_W;
  const Eigen::Vector3d e_dot_W = o.v_W - ref.v_W;
  const double c_psi = std::cos(psi), s_psi = std::sin(psi);
  const HeadingXY e_H = toHeadingFrame(e_W.x(), e_W.y(), c_psi, s_psi);
  const HeadingXY e_dot_H = toHeadingFrame(e_dot_W.x(), e_dot_W.y(), c_psi, s_psi);
  const HeadingXY a_ref_H = toHeadingFrame(ref.a_W.x(), ref.a_W.y(), c_psi, s_psi);
  const double e_x = e_H.forward, e_x_dot = e_dot_H.forward;

  Command cmd;
  const Eigen::Vector3d& torque_max_Nm = plant_.max_torque_B_Nm;  // the layout's, per axis
  // Longitudinal / pitch: the [37] law.
  const double rate_term = rates.pitch_rate_rad_s + k.velocity_weight_rad_s_m * e_x_dot;
  const double gamma_a = rate_term + k.lambda_a_1_s * (theta + k.position_weight_rad_m * e_x);
  last_gamma_a_rad_s_ = gamma_a;
  const double v_aux =
      -k.k_a_1_s * std::sqrt(std::abs(gamma_a)) * (gamma_a > 0 ? 1.0 : (gamma_a < 0 ? -1.0 : 0.0)) -
      k.k_a_1_s * gamma_a;
  const double law = -k.lambda_a_1_s * rate_term + v_aux;
  const double tau_pitch = k.inertia_scaled ? plant_.inertia_B_kgm2.y() * law : law;
  cmd.torque_B_Nm.y() = std::clamp(tau_pitch, -torque_max_Nm.y(), torque_max_Nm.y());

  // Lateral: the sliding-mode laws of SlidingModeLaws.hpp (as SlidingModeController, without
  // beta feedback; the roll projection uses the measured pitch).
  const double a_left =
      slidingModeAcceleration(e_H.left, e_dot_H.left, a_ref_H.left, k.k_y_m_s2, k.lambda_y_1_s);
  const double phi_d = desiredRollFromAcceleration(a_left, theta, g, k.max_tilt_rad);
  cmd.torque_B_Nm.x() = std::clamp(slidingModeAttitudeTorque(phi, rates.roll_rate_rad_s, phi_d,
                                                             k.k_tau_roll_Nm, k.lambda_phi_1_s),
                                   -torque_max_Nm.x(), torque_max_Nm.x());
  cmd.torque_B_Nm.z() =
      yawHoldTorque(psi, rates.yaw_rate_rad_s, ref.yaw_rad, k.kp_yaw_Nm_rad, k.kd_yaw_Nm_s_rad);

  // Vertical law (paper Sec. 2.3), shared with the sliding-mode controller.
  cmd.thrust_N = paperVerticalThrust(plant_, verticalSlidingModeGains(k), o, ref, euler);
  return cmd;
}

void registerComparisonController(ControllerRegistry& registry) {
  const ComparisonGains d;
  ControllerEntry entry;
  entry.name = "comparison-37";
  entry.description =
      "Salazar et al. 2024 Sec. 3.4 comparison law (their ref. [37]): sliding surface on "
      "theta + e_x, no alpha feedback; paper vertical law";
  entry.gains = {
      {"lambda_a_1_s", d.lambda_a_1_s, "[37] surface slope lambda_a"},
      {"k_a_1_s", d.k_a_1_s, "[37] reaching gain k_a (sqrt and linear terms)"},
      {"position_weight_rad_m", d.position_weight_rad_m,
       "c_p: weight of e_x in the surface (paper-literal 1)"},
      {"velocity_weight_rad_s_m", d.velocity_weight_rad_s_m,
       "c_v: weight of e_xdot in the surface (paper-literal 1; Hurwitz needs c_v > c_p)"},
      {"inertia_scaled", 1.0, "1: tau = J_y * law; 0: law taken as N m"},
      {"k_z_N", d.k_z_N, "vertical gain (Table 1)"},
      {"lambda_z_1_s", d.lambda_z_1_s, "vertical surface slope"},
      {"vertical_rate_scaled_by_mass", 0.0, "1: r1 uses (M+m) zdot"},
      {"k_y_m_s2", d.k_y_m_s2, "lateral gain"},
      {"lambda_y_1_s", d.lambda_y_1_s, "lateral surface slope"},
      {"k_tau_roll_Nm", d.k_tau_roll_Nm, "roll torque gain"},
      {"lambda_phi_1_s", d.lambda_phi_1_s, "roll surface slope"},
      {"kp_yaw_Nm_rad", d.kp_yaw_Nm_rad, "yaw hold proportional gain"},
      {"kd_yaw_Nm_s_rad", d.kd_yaw_Nm_s_rad, "yaw hold rate gain"},
      {"max_tilt_rad", d.max_tilt_rad, "desired-roll clamp / thrust tilt compensation limit"},
  };
  entry.presets["paper-literal"] = {{"position_weight_rad_m", 1.0},
                                    {"velocity_weight_rad_s_m", 1.0}};
  entry.make = [](const PlantModel& plant, const GainValues& v) -> std::unique_ptr<Controller> {
    ComparisonGains g;
    g.lambda_a_1_s = v.at("lambda_a_1_s");
    g.k_a_1_s = v.at("k_a_1_s");
    g.position_weight_rad_m = v.at("position_weight_rad_m");
    g.velocity_weight_rad_s_m = v.at("velocity_weight_rad_s_m");
    g.inertia_scaled = v.at("inertia_scaled") != 0.0;
    g.k_z_N = v.at("k_z_N");
    g.lambda_z_1_s = v.at("lambda_z_1_s");
    g.vertical_rate_scaled_by_mass = v.at("vertical_rate_scaled_by_mass") != 0.0;
    g.k_y_m_s2 = v.at("k_y_m_s2");
    g.lambda_y_1_s = v.at("lambda_y_1_s");
    g.k_tau_roll_Nm = v.at("k_tau_roll_Nm");
    g.lambda_phi_1_s = v.at("lambda_phi_1_s");
    g.kp_yaw_Nm_rad = v.at("kp_yaw_Nm_rad");
    g.kd_yaw_Nm_s_rad = v.at("kd_yaw_Nm_s_rad");
    g.max_tilt_rad = v.at("max_tilt_rad");
    return std::make_unique<ComparisonController>(plant, g);
  };
  entry.restrict({"lambda_a_1_s", "k_a_1_s"}, NumberRule::positive());
  entry.restrict({"max_tilt_rad"}, NumberRule::open(0.0, M_PI / 2));
  entry.restrict({"inertia_scaled", "vertical_rate_scaled_by_mass"}, NumberRule::zeroOrOne());
  registry.add(std::move(entry));
}

}  // namespace slungsim
