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
  if (!(k.max_velocity_error_m_s > 0.0)) {
    throw std::invalid_argument("controller.gains.max_velocity_error_m_s must be > 0");
  }
  if (!(k.max_attitude_error_rad > 0.0)) {
    throw std::invalid_argument("controller.gains.max_attitude_error_rad must be > 0");
  }
  if (!(k.max_alpha_rad > 0.0)) {
    throw std::invalid_argument("controller.gains.max_alpha_rad must be > 0");
  }
  if (!(k.max_alpha_rate_rad_s > 0.0)) {
    throw std::invalid_argument("controller.gains.max_alpha_rate_rad_s must be > 0");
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

namespace {

/// Rod angles (alpha, beta) and rates measured in the world x-z / y-z planes, re-expressed in
/// the heading frame (rotated by -psi about z; the heading frame turns at psi_dot). With the
/// unnormalised rod direction d = (tan alpha, tan beta, -1), a rotation about z keeps d_z = -1,
/// so the heading-frame angles are atan of the rotated components.
struct HeadingRodAngles {
  double alpha_rad, alpha_rate_rad_s, beta_rad, beta_rate_rad_s;
};

HeadingRodAngles headingRodAngles(const Observation& o, double psi, double psi_rate) {
  const double c = std::cos(psi), s = std::sin(psi);
  const double ta = std::tan(o.alpha_rad), tb = std::tan(o.beta_rad);
  const double ta_dot = o.alpha_rate_rad_s * (1.0 + ta * ta);
  const double tb_dot = o.beta_rate_rad_s * (1.0 + tb * tb);
  const double hx = c * ta + s * tb, hy = -s * ta + c * tb;
  // d/dt (R_z(-psi) d) = R_z(-psi) d_dot - psi_dot e_z x (R_z(-psi) d)
  const double hx_dot = c * ta_dot + s * tb_dot + psi_rate * hy;
  const double hy_dot = -s * ta_dot + c * tb_dot - psi_rate * hx;
  return {std::atan(hx), hx_dot / (1.0 + hx * hx), std::atan(hy), hy_dot / (1.0 + hy * hy)};
}

/// Attitude-cascade form of one row of the LQR torque law, u = -K x. The torque row is split
/// into its attitude part (angle, rate) and the rest; the rest defines the attitude at which the
/// torque would vanish at zero rate, theta_d = -(K_rest x_rest) / K_theta. In the linear region
/// this is the same law; outside it theta_d is bounded to +-max_tilt and the attitude error to
/// +-max_attitude_error, so the linear law never asks for more than it was designed about.
double cascadedTorque(const Eigen::RowVectorXd& k_row, const Eigen::VectorXd& x, int i_angle,
                      int i_rate, double max_tilt, double max_attitude_error) {
  double rest = 0.0;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    if (j != i_angle && j != i_rate) rest += k_row(j) * x(j);
  }
  const double k_angle = k_row(i_angle);
  const double angle_d = std::clamp(-rest / k_angle, -max_tilt, max_tilt);
  const double error = std::clamp(x(i_angle) - angle_d, -max_attitude_error, max_attitude_error);
  return -k_angle * error - k_row(i_rate) * x(i_rate);
}

}  // namespace

Command LqrController::update(const Observation& o, const Reference& ref) {
  if (!isFinite(o) || !isFinite(ref)) return hoverFailSafe(plant_);
  const LqrGains& k = gains_;
  const EulerZYX euler = eulerZYX(o.q_WB);
  const EulerRatesZYX rates = eulerRatesZYX(euler, o.w_B);
  const double phi = euler.roll_rad, theta = euler.pitch_rad, psi = euler.yaw_rad;
  const double c_psi = std::cos(psi), s_psi = std::sin(psi);
  const Eigen::Vector3d e_W = o.p_W - ref.p_W;
  const Eigen::Vector3d e_dot_W = o.v_W - ref.v_W;
  const double lim = k.max_position_error_m, vlim = k.max_velocity_error_m_s;
  const HeadingXY e_H = toHeadingFrame(e_W.x(), e_W.y(), c_psi, s_psi);
  const HeadingXY e_dot_H = toHeadingFrame(e_dot_W.x(), e_dot_W.y(), c_psi, s_psi);
  const double e_x = std::clamp(e_H.forward, -lim, lim);
  const double e_y = std::clamp(e_H.left, -lim, lim);
  const double e_z = std::clamp(e_W.z(), -lim, lim);
  const double e_x_dot = std::clamp(e_dot_H.forward, -vlim, vlim);
  const double e_y_dot = std::clamp(e_dot_H.left, -vlim, vlim);
  const double e_z_dot = std::clamp(e_dot_W.z(), -vlim, vlim);
  const HeadingRodAngles rod = headingRodAngles(o, psi, rates.yaw_rate_rad_s);
  const double alim = k.max_alpha_rad, arlim = k.max_alpha_rate_rad_s;
  const double alpha = std::clamp(rod.alpha_rad, -alim, alim);
  const double alpha_rate = std::clamp(rod.alpha_rate_rad_s, -arlim, arlim);
  const double beta = std::clamp(rod.beta_rad, -alim, alim);
  const double beta_rate = std::clamp(rod.beta_rate_rad_s, -arlim, arlim);

  Eigen::VectorXd x_long(K_pitch_.cols()), x_lat(K_roll_.cols());
  const int i_angle = 2;
  int i_rate = 0;
  if (k.use_alpha) {
    x_long << e_x, e_z, theta, alpha, e_x_dot, e_z_dot, rates.pitch_rate_rad_s, alpha_rate;
    x_lat << e_y, 0.0, -phi, beta, e_y_dot, 0.0, -rates.roll_rate_rad_s, beta_rate;
    i_rate = 6;
  } else {
    x_long << e_x, e_z, theta, e_x_dot, e_z_dot, rates.pitch_rate_rad_s;
    x_lat << e_y, 0.0, -phi, e_y_dot, 0.0, -rates.roll_rate_rad_s;
    i_rate = 5;
  }
  const double du = -K_pitch_.row(0).dot(x_long);
  const double tau_pitch = cascadedTorque(K_pitch_.row(1), x_long, i_angle, i_rate, k.max_tilt_rad,
                                          k.max_attitude_error_rad);
  const double tau_roll_like = cascadedTorque(K_roll_.row(1), x_lat, i_angle, i_rate,
                                              k.max_tilt_rad, k.max_attitude_error_rad);

  Command cmd;
  const Eigen::Vector3d& torque_max_Nm = plant_.max_torque_B_Nm;  // the layout's, per axis
  cmd.torque_B_Nm.y() = std::clamp(tau_pitch, -torque_max_Nm.y(), torque_max_Nm.y());
  cmd.torque_B_Nm.x() = std::clamp(-tau_roll_like, -torque_max_Nm.x(), torque_max_Nm.x());
  cmd.torque_B_Nm.z() =
      yawHoldTorque(psi, rates.yaw_rate_rad_s, ref.yaw_rad, k.kp_yaw_Nm_rad, k.kd_yaw_Nm_s_rad);
  const double m_tot = plant_.totalMass_kg();
  const double tilt_cos = tiltCompensationCos(euler, k.max_tilt_rad);
  // Attitude priority: the mixer keeps the collective and scales roll/pitch when a rotor
  // saturates, so leave each rotor pair the room its differential torque needs
  // (for the "+" layout f = u/4 + |tau|/(2 d) <= f_max, i.e. u <= 4 f_max - 2 |tau| / d; for any
  // layout the same with its collective limit and each axis' torque arm); a saturated collective
  // would otherwise remove all attitude authority.
  const Eigen::Vector3d& arm_m = plant_.torque_arm_B_m;
  const double force_need_N = std::max(std::abs(cmd.torque_B_Nm.x()) / arm_m.x(),
                                       std::abs(cmd.torque_B_Nm.y()) / arm_m.y());
  const double u_max = std::max(0.0, plant_.max_thrust_N - 2.0 * force_need_N);
  const double u = (m_tot * (plant_.gravity_m_s2 + ref.a_W.z()) + du) / tilt_cos;
  cmd.thrust_N = std::clamp(u, 0.0, u_max);
  return cmd;
}

namespace {

/// The gain table of "lqr" (use_alpha) or "lqr-no-alpha", with the defaults of `d`.
std::vector<GainSpec> lqrGainTable(const LqrGains& d, bool use_alpha) {
  std::vector<GainSpec> gains = {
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
      {"max_velocity_error_m_s", d.max_velocity_error_m_s, "velocity error clamp"},
      {"max_tilt_rad", d.max_tilt_rad,
       "limit of the attitude the LQR drives toward (and of the thrust tilt compensation)"},
      {"max_attitude_error_rad", d.max_attitude_error_rad,
       "clamp on the attitude error of the torque law"},
  };
  if (use_alpha) {
    gains.push_back({"q_alpha_1_rad2", d.q_alpha_1_rad2, "Q weight on alpha (beta)"});
    gains.push_back(
        {"q_alpha_rate_s2_rad2", d.q_alpha_rate_s2_rad2, "Q weight on alpha (beta) rate"});
    gains.push_back({"max_alpha_rad", d.max_alpha_rad, "clamp on the alpha (beta) the LQR sees"});
    gains.push_back({"max_alpha_rate_rad_s", d.max_alpha_rate_rad_s,
                     "clamp on the alpha (beta) rate the LQR sees"});
  }
  return gains;
}

/// The gains a scenario gave (every key of the table is in `v`).
LqrGains lqrGainsFrom(const GainValues& v, bool use_alpha) {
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
  g.max_velocity_error_m_s = v.at("max_velocity_error_m_s");
  g.max_tilt_rad = v.at("max_tilt_rad");
  g.max_attitude_error_rad = v.at("max_attitude_error_rad");
  if (use_alpha) {
    g.q_alpha_1_rad2 = v.at("q_alpha_1_rad2");
    g.q_alpha_rate_s2_rad2 = v.at("q_alpha_rate_s2_rad2");
    g.max_alpha_rad = v.at("max_alpha_rad");
    g.max_alpha_rate_rad_s = v.at("max_alpha_rate_rad_s");
  }
  return g;
}

/// Q weights >= 0; R weights and clamps > 0; the tilt limit in (0, pi/2).
void restrictLqrGains(ControllerEntry& entry, bool use_alpha) {
  entry.restrict({"q_ex_1_m2", "q_ez_1_m2", "q_theta_1_rad2", "q_vx_s2_m2", "q_vz_s2_m2",
                  "q_theta_rate_s2_rad2"},
                 NumberRule::nonNegative());
  entry.restrict({"r_thrust_1_N2", "r_torque_1_N2m2", "max_position_error_m",
                  "max_velocity_error_m_s", "max_attitude_error_rad"},
                 NumberRule::positive());
  entry.restrict({"max_tilt_rad"}, NumberRule::open(0.0, M_PI / 2));
  if (use_alpha) {
    entry.restrict({"q_alpha_1_rad2", "q_alpha_rate_s2_rad2"}, NumberRule::nonNegative());
    entry.restrict({"max_alpha_rad", "max_alpha_rate_rad_s"}, NumberRule::positive());
  }
}

}  // namespace

void registerLqrController(ControllerRegistry& registry) {
  for (const bool use_alpha : {true, false}) {
    LqrGains d;
    d.use_alpha = use_alpha;
    ControllerEntry entry;
    entry.name = use_alpha ? "lqr" : "lqr-no-alpha";
    entry.payload_model_note =
        "the LQR keeps its rigid-rod design model: a chain or cable is designed for as a rod "
        "from the attachment to the load carrying the whole payload mass (its alpha is the "
        "direction at the attachment); a slack cable or a bending chain is outside that model";
    entry.description =
        use_alpha ? "discrete LQR (DARE, ZOH at the control period) on the linearised planar "
                    "slung-load model, alpha fed back"
                  : "discrete LQR on the vehicle with the payload lumped at the CoM (alpha "
                    "ignored)";
    entry.gains = lqrGainTable(d, use_alpha);
    entry.make = [use_alpha](const PlantModel& plant,
                             const GainValues& v) -> std::unique_ptr<Controller> {
      return std::make_unique<LqrController>(plant, lqrGainsFrom(v, use_alpha));
    };
    restrictLqrGains(entry, use_alpha);
    registry.add(std::move(entry));
  }
}

}  // namespace slungsim
