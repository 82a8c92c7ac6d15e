#include "controllers/LqrController.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/ControllerUtil.hpp"
#include "controllers/LqrDesign.hpp"

namespace slungsim {
namespace {

LinearModel model(const PlantModel& plant, double inertia_kgm2, bool use_alpha) {
  return use_alpha
             ? planarSlungLinearModel(plant.vehicle_mass_kg, plant.payload_mass_kg,
                                      plant.rod_length_m, inertia_kgm2, plant.gravity_m_s2)
             : planarLumpedLinearModel(plant.totalMass_kg(), inertia_kgm2, plant.gravity_m_s2);
}

}  // namespace

Eigen::MatrixXd lqrStateWeights(const LqrGains& k) {
  Eigen::VectorXd q;
  if (k.use_alpha) {
    q.resize(8);
    q << k.q_ex_1_m2, k.q_ez_1_m2, k.q_theta_1_rad2, k.q_alpha_1_rad2, k.q_vx_s2_m2, k.q_vz_s2_m2,
        k.q_theta_rate_s2_rad2, k.q_alpha_rate_s2_rad2;
  } else {
    q.resize(6);
    q << k.q_ex_1_m2, k.q_ez_1_m2, k.q_theta_1_rad2, k.q_vx_s2_m2, k.q_vz_s2_m2,
        k.q_theta_rate_s2_rad2;
  }
  return q.asDiagonal();
}

Eigen::MatrixXd lqrInputWeights(const LqrGains& k) {
  return Eigen::Vector2d(k.r_thrust_1_N2, k.r_torque_1_N2m2).asDiagonal();
}

LqrController::LqrController(const PlantModel& plant, const LqrGains& gains)
    : plant_(plant), gains_(gains) {
  const LqrGains& k = gains;
  const char* q_names[] = {
      "q_ex_1_m2",  "q_ez_1_m2",  "q_theta_1_rad2",       "q_alpha_1_rad2",
      "q_vx_s2_m2", "q_vz_s2_m2", "q_theta_rate_s2_rad2", "q_alpha_rate_s2_rad2"};
  const double q_values[] = {
      k.q_ex_1_m2,  k.q_ez_1_m2,  k.q_theta_1_rad2,       k.q_alpha_1_rad2,
      k.q_vx_s2_m2, k.q_vz_s2_m2, k.q_theta_rate_s2_rad2, k.q_alpha_rate_s2_rad2};
  for (int i = 0; i < 8; ++i) {
    if (!(q_values[i] >= 0.0) || !std::isfinite(q_values[i])) {
      throw std::invalid_argument(std::string("controller.gains.") + q_names[i] + " must be >= 0");
    }
  }
  if (!(k.r_thrust_1_N2 > 0.0))
    throw std::invalid_argument("controller.gains.r_thrust_1_N2 must be > 0");
  if (!(k.r_torque_1_N2m2 > 0.0)) {
    throw std::invalid_argument("controller.gains.r_torque_1_N2m2 must be > 0");
  }
  if (!(k.max_position_error_m > 0.0)) {
    throw std::invalid_argument("controller.gains.max_position_error_m must be > 0");
  }
  if (!(k.max_tilt_rad > 0.0 && k.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
  const Eigen::MatrixXd Q = lqrStateWeights(k), R = lqrInputWeights(k);
  K_pitch_ = designDiscreteLqr(model(plant, plant.inertia_B_kgm2.y(), k.use_alpha), Q, R,
                               plant.control_period_s)
                 .K;
  K_roll_ = designDiscreteLqr(model(plant, plant.inertia_B_kgm2.x(), k.use_alpha), Q, R,
                              plant.control_period_s)
                .K;
}

Command LqrController::update(const Observation& o, const Reference& ref) {
  if (!isFinite(o) || !isFinite(ref)) return hoverFailSafe(plant_);
  const LqrGains& k = gains_;
  const EulerZYX euler = eulerZYX(o.q_WB);
  const EulerRatesZYX rates = eulerRatesZYX(euler, o.w_B);
  const double phi = euler.roll_rad, theta = euler.pitch_rad, psi = euler.yaw_rad;
  const double c_psi = std::cos(psi), s_psi = std::sin(psi);
  const Eigen::Vector3d e_W = o.p_W - ref.p_W;
  const Eigen::Vector3d e_dot_W = o.v_W - ref.v_W;
  const double lim = k.max_position_error_m;
  const double e_x = std::clamp(c_psi * e_W.x() + s_psi * e_W.y(), -lim, lim);
  const double e_y = std::clamp(-s_psi * e_W.x() + c_psi * e_W.y(), -lim, lim);
  const double e_z = std::clamp(e_W.z(), -lim, lim);
  const double e_x_dot = c_psi * e_dot_W.x() + s_psi * e_dot_W.y();
  const double e_y_dot = -s_psi * e_dot_W.x() + c_psi * e_dot_W.y();

  Eigen::VectorXd x_long(K_pitch_.cols()), x_lat(K_roll_.cols());
  if (k.use_alpha) {
    x_long << e_x, e_z, theta, o.alpha_rad, e_x_dot, e_dot_W.z(), rates.pitch_rate_rad_s,
        o.alpha_rate_rad_s;
    x_lat << e_y, 0.0, -phi, o.beta_rad, e_y_dot, 0.0, -rates.roll_rate_rad_s, o.beta_rate_rad_s;
  } else {
    x_long << e_x, e_z, theta, e_x_dot, e_dot_W.z(), rates.pitch_rate_rad_s;
    x_lat << e_y, 0.0, -phi, e_y_dot, 0.0, -rates.roll_rate_rad_s;
  }
  const Eigen::Vector2d u_long = -K_pitch_ * x_long;
  const Eigen::Vector2d u_lat = -K_roll_ * x_lat;

  Command cmd;
  const double torque_max_Nm = plant_.max_rotor_thrust_N * plant_.arm_length_m;
  cmd.torque_B_Nm.y() = std::clamp(u_long(1), -torque_max_Nm, torque_max_Nm);
  cmd.torque_B_Nm.x() = std::clamp(-u_lat(1), -torque_max_Nm, torque_max_Nm);
  cmd.torque_B_Nm.z() =
      -k.kp_yaw_Nm_rad * wrapPi(psi - ref.yaw_rad) - k.kd_yaw_Nm_s_rad * rates.yaw_rate_rad_s;
  const double m_tot = plant_.totalMass_kg();
  const double tilt_cos = std::max(std::cos(theta) * std::cos(phi), std::cos(k.max_tilt_rad));
  cmd.thrust_N = std::clamp((m_tot * (plant_.gravity_m_s2 + ref.a_W.z()) + u_long(0)) / tilt_cos,
                            0.0, 4.0 * plant_.max_rotor_thrust_N);
  return cmd;
}

void registerLqrController(ControllerRegistry& registry) {
  for (const bool use_alpha : {true, false}) {
    LqrGains d;
    d.use_alpha = use_alpha;
    ControllerEntry entry;
    entry.name = use_alpha ? "lqr" : "lqr-no-alpha";
    entry.description =
        use_alpha ? "discrete LQR (DARE, ZOH at the control period) on the linearised planar "
                    "slung-load model, alpha fed back"
                  : "discrete LQR on the vehicle with the payload lumped at the CoM (alpha "
                    "ignored)";
    entry.gains = {
        {"q_ex_1_m2", d.q_ex_1_m2, "Q weight on position error (x, y)"},
        {"q_ez_1_m2", d.q_ez_1_m2, "Q weight on altitude error"},
        {"q_theta_1_rad2", d.q_theta_1_rad2, "Q weight on pitch (roll)"},
        {"q_vx_s2_m2", d.q_vx_s2_m2, "Q weight on horizontal velocity error"},
        {"q_vz_s2_m2", d.q_vz_s2_m2, "Q weight on vertical velocity error"},
        {"q_theta_rate_s2_rad2", d.q_theta_rate_s2_rad2, "Q weight on pitch (roll) rate"},
        {"r_thrust_1_N2", d.r_thrust_1_N2, "R weight on thrust deviation"},
        {"r_torque_1_N2m2", d.r_torque_1_N2m2, "R weight on pitch (roll) torque"},
        {"max_position_error_m", d.max_position_error_m, "position error clamp"},
        {"kp_yaw_Nm_rad", d.kp_yaw_Nm_rad, "yaw hold proportional gain"},
        {"kd_yaw_Nm_s_rad", d.kd_yaw_Nm_s_rad, "yaw hold rate gain"},
        {"max_tilt_rad", d.max_tilt_rad, "thrust tilt compensation limit"},
    };
    if (use_alpha) {
      entry.gains.push_back({"q_alpha_1_rad2", d.q_alpha_1_rad2, "Q weight on alpha (beta)"});
      entry.gains.push_back(
          {"q_alpha_rate_s2_rad2", d.q_alpha_rate_s2_rad2, "Q weight on alpha (beta) rate"});
    }
    entry.make = [use_alpha](const PlantModel& plant,
                             const GainValues& v) -> std::unique_ptr<Controller> {
      LqrGains g;
      g.use_alpha = use_alpha;
      g.q_ex_1_m2 = v.at("q_ex_1_m2");
      g.q_ez_1_m2 = v.at("q_ez_1_m2");
      g.q_theta_1_rad2 = v.at("q_theta_1_rad2");
      g.q_vx_s2_m2 = v.at("q_vx_s2_m2");
      g.q_vz_s2_m2 = v.at("q_vz_s2_m2");
      g.q_theta_rate_s2_rad2 = v.at("q_theta_rate_s2_rad2");
      g.r_thrust_1_N2 = v.at("r_thrust_1_N2");
      g.r_torque_1_N2m2 = v.at("r_torque_1_N2m2");
      g.max_position_error_m = v.at("max_position_error_m");
      g.kp_yaw_Nm_rad = v.at("kp_yaw_Nm_rad");
      g.kd_yaw_Nm_s_rad = v.at("kd_yaw_Nm_s_rad");
      g.max_tilt_rad = v.at("max_tilt_rad");
      if (use_alpha) {
        g.q_alpha_1_rad2 = v.at("q_alpha_1_rad2");
        g.q_alpha_rate_s2_rad2 = v.at("q_alpha_rate_s2_rad2");
      }
      return std::make_unique<LqrController>(plant, g);
    };
    registry.add(std::move(entry));
  }
}

}  // namespace slungsim
