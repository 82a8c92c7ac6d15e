#include "controllers/CooperativeGeometricTeam.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/ControllerUtil.hpp"
#include "controllers/TeamControllerRegistry.hpp"
#include "controllers/WrenchDistribution.hpp"

namespace slungsim {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

/// Below this |mu| [N] a line's desired direction is plumb (no direction to take from mu).
constexpr double kMinLineForce_N = 1e-9;

void requireNonNegative(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("controller.gains.") + field +
                                " must be finite and >= 0");
  }
}

std::vector<Eigen::Vector3d> armsOf(const TeamPlantModel& plant, const Eigen::Matrix3d& R_WP) {
  std::vector<Eigen::Vector3d> r;
  r.reserve(plant.size());
  for (const Eigen::Vector3d& a : plant.attachment_P_m) r.push_back(R_WP * a);
  return r;
}

Eigen::Vector3d horizontal(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), 0.0};
}

/// The line's desired direction (vehicle -> payload, down) from its force on the payload.
Eigen::Vector3d desiredLineDirection(const Eigen::Vector3d& mu_W_N) {
  const double n = mu_W_N.norm();
  return n > kMinLineForce_N ? Eigen::Vector3d(-mu_W_N / n) : Eigen::Vector3d(-kUp);
}

/// The thrust vector with its tilt limited to max_tilt (vertical part kept, at least 10 % of the
/// vehicle's weight; horizontal part shortened), as PidCascadeController's limitedThrust.
Eigen::Vector3d tiltLimited(Eigen::Vector3d f, double min_vertical_N, double max_tilt_rad) {
  f.z() = std::max(f.z(), min_vertical_N);
  const double f_xy = f.head<2>().norm();
  const double f_xy_max = f.z() * std::tan(max_tilt_rad);
  if (f_xy > f_xy_max) f.head<2>() *= f_xy_max / f_xy;
  return f;
}

}  // namespace

Eigen::Vector3d splayDirection_W(std::span<const Eigen::Vector3d> r_W, std::size_t i,
                                 const Eigen::Matrix3d& R_WP) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& r : r_W) mean += r;
  mean /= static_cast<double>(r_W.size());
  const Eigen::Vector3d out = horizontal(r_W[i] - mean);
  if (out.norm() >= 1e-3) return out.normalized();
  const double yaw = std::atan2(R_WP(1, 0), R_WP(0, 0));
  const double angle = yaw + 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(r_W.size());
  return {std::cos(angle), std::sin(angle), 0.0};
}

CooperativeGeometricTeam::CooperativeGeometricTeam(const TeamPlantModel& plant,
                                                   const CooperativeGeometricGains& gains)
    : plant_(plant), gains_(gains) {
  checkTeamPlant(plant);
  const CooperativeGeometricGains& k = gains;
  requireNonNegative(k.kp_pos_1_s2, "kp_pos_1_s2");
  requireNonNegative(k.kd_vel_1_s, "kd_vel_1_s");
  requireNonNegative(k.kp_att_payload_1_s2, "kp_att_payload_1_s2");
  requireNonNegative(k.kd_rate_payload_1_s, "kd_rate_payload_1_s");
  requireNonNegative(k.kp_line_1_s2, "kp_line_1_s2");
  requireNonNegative(k.kd_line_1_s, "kd_line_1_s");
  requireNonNegative(k.kp_att_1_s2, "kp_att_1_s2");
  requireNonNegative(k.kd_rate_1_s, "kd_rate_1_s");
  if (!(k.splay_angle_rad >= 0.0 && k.splay_angle_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.splay_angle_rad must be in [0, pi/2)");
  }
  if (!std::isfinite(k.swing_feedback_m_s_rad)) {
    throw std::invalid_argument("controller.gains.swing_feedback_m_s_rad must be finite");
  }
  if (!(k.max_tilt_rad > 0.0 && k.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
  reset();
}

void CooperativeGeometricTeam::reset() {
  swing_integral_rad_s_.setZero();
  last_F_W_N_.setZero();
  last_M_W_Nm_.setZero();
  last_w_dot_P_.setZero();
  last_swing_rad_.setZero();
  last_mu_W_N_.assign(plant_.size(), Eigen::Vector3d::Zero());
  last_f_W_N_.assign(plant_.size(), Eigen::Vector3d::Zero());
}

std::vector<Eigen::Vector3d> CooperativeGeometricTeam::lineForces_W_N(
    const Eigen::Matrix3d& R_WP, const Eigen::Vector3d& F_W_N,
    const Eigen::Vector3d& M_W_Nm) const {
  const std::vector<Eigen::Vector3d> r = armsOf(plant_, R_WP);
  std::vector<Eigen::Vector3d> mu = distributeWrench(r, F_W_N, M_W_Nm);
  if (gains_.splay_angle_rad == 0.0) return mu;
  // Internal force: push each line's force outward by tan(splay) times its vertical part, then
  // keep only what adds no wrench (for a symmetric team nothing is removed and every line leans
  // out by exactly the splay angle).
  const double tan_splay = std::tan(gains_.splay_angle_rad);
  std::vector<Eigen::Vector3d> nu(mu.size());
  for (std::size_t i = 0; i < mu.size(); ++i) {
    nu[i] = tan_splay * std::max(0.0, mu[i].z()) * splayDirection_W(r, i, R_WP);
  }
  const std::vector<Eigen::Vector3d> internal = internalPart(r, nu);
  for (std::size_t i = 0; i < mu.size(); ++i) mu[i] += internal[i];
  return mu;
}

Reference CooperativeGeometricTeam::swingShiftedReference(const TeamPayloadState& payload,
                                                          const Eigen::Matrix3d& R_WP,
                                                          const Reference& ref) {
  // sigma: the mean horizontal deviation of the lines from their static directions d0_i.
  const double n = static_cast<double>(plant_.size());
  const std::vector<Eigen::Vector3d> mu0 = lineForces_W_N(
      R_WP, plant_.payload_mass_kg * plant_.gravity_m_s2 * kUp, Eigen::Vector3d::Zero());
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero(), sigma_rate = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < plant_.size(); ++i) {
    sigma += horizontal(payload.line_dir_W[i].normalized() - desiredLineDirection(mu0[i])) / n;
    sigma_rate += horizontal(payload.line_dir_rate_W[i]) / n;
  }
  last_swing_rad_ = sigma;
  swing_integral_rad_s_ += sigma * plant_.control_period_s;
  const double k_s = gains_.swing_feedback_m_s_rad;
  if (k_s == 0.0) return ref;  // without feedback the reference is untouched, bit for bit
  Reference shifted = ref;
  shifted.p_W += k_s * swing_integral_rad_s_;
  shifted.v_W += k_s * sigma;
  shifted.a_W += k_s * sigma_rate;
  return shifted;
}

void CooperativeGeometricTeam::payloadWrench(const TeamPayloadState& payload,
                                             const Eigen::Matrix3d& R_WP, const Reference& d) {
  const CooperativeGeometricGains& k = gains_;
  const double m0 = plant_.payload_mass_kg;
  const Eigen::Vector3d e_p = payload.p_W - d.p_W;
  const Eigen::Vector3d e_v = payload.v_W - d.v_W;
  last_F_W_N_ = m0 * (d.a_W + plant_.gravity_m_s2 * kUp - k.kp_pos_1_s2 * e_p - k.kd_vel_1_s * e_v);
  const Eigen::Matrix3d R_d = Eigen::AngleAxisd(d.yaw_rad, kUp).toRotationMatrix();
  const Eigen::Vector3d e_R = attitudeError(R_d, R_WP);
  const Eigen::Matrix3d& J = plant_.payload_inertia_P_kgm2;
  const Eigen::Vector3d& w = payload.w_P;
  // The angular acceleration asked for (payload frame); M is what makes it.
  last_w_dot_P_ = -k.kp_att_payload_1_s2 * e_R - k.kd_rate_payload_1_s * w;
  last_M_W_Nm_ = R_WP * (J * last_w_dot_P_ + w.cross(J * w));
}

Command CooperativeGeometricTeam::vehicleCommand(std::size_t i, const Observation& o,
                                                 const TeamPayloadState& payload,
                                                 const Eigen::Vector3d& a_att_W,
                                                 double yaw_ref_rad) {
  const CooperativeGeometricGains& k = gains_;
  const PlantModel& v = plant_.vehicles[i];
  const double m = v.vehicle_mass_kg, L = plant_.line_length_m[i], g = plant_.gravity_m_s2;
  const Eigen::Vector3d d = payload.line_dir_W[i].normalized();
  const Eigen::Vector3d& d_rate = payload.line_dir_rate_W[i];
  const Eigen::Vector3d& mu = last_mu_W_N_[i];
  // The line carries only its part along d; the part across d is made by moving the vehicle.
  const double tension_N = std::max(0.0, -mu.dot(d));
  const Eigen::Vector3d e_d = d.cross(d.cross(desiredLineDirection(mu)));
  const Eigen::Vector3d f_raw = tension_N * (-d) + m * (a_att_W + g * kUp) +
                                m * L * (k.kp_line_1_s2 * e_d + k.kd_line_1_s * d_rate) +
                                m * L * d_rate.squaredNorm() * d;
  const Eigen::Vector3d f = tiltLimited(f_raw, 0.1 * m * g, k.max_tilt_rad);
  last_f_W_N_[i] = f;

  const Eigen::Matrix3d R = o.q_WB.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_d = attitudeFromThrustDirection(f, yaw_ref_rad);
  const Eigen::Vector3d e_R = attitudeError(R_d, R);
  const Eigen::Vector3d J = v.inertia_B_kgm2;
  const Eigen::Vector3d& w = o.w_B;
  const Eigen::Vector3d tau =
      J.cwiseProduct(-k.kp_att_1_s2 * e_R - k.kd_rate_1_s * w) + w.cross(J.cwiseProduct(w));
  Command cmd;
  cmd.torque_B_Nm = tau.cwiseMax(-v.max_torque_B_Nm).cwiseMin(v.max_torque_B_Nm);
  cmd.thrust_N = std::clamp(f.dot(R.col(2)), 0.0, v.max_thrust_N);
  return cmd;
}

void CooperativeGeometricTeam::update(std::span<const Observation> vehicles,
                                      const TeamPayloadState& payload, const Reference& ref,
                                      std::span<Command> commands) {
  checkTeamSizes(plant_, vehicles.size(), commands.size(), name());
  const std::size_t n = plant_.size();
  checkPayloadSizes(payload, n, name());
  if (!isFinite(payload, n) || !isFinite(ref)) {
    // Fail safe: every vehicle at its hover thrust, state untouched.
    for (std::size_t i = 0; i < n; ++i) commands[i] = hoverFailSafe(plant_.vehicles[i]);
    return;
  }
  const Eigen::Matrix3d R_WP = payload.q_WP.normalized().toRotationMatrix();
  const Reference desired = swingShiftedReference(payload, R_WP, ref);
  payloadWrench(payload, R_WP, desired);
  last_mu_W_N_ = lineForces_W_N(R_WP, last_F_W_N_, last_M_W_Nm_);
  // Each vehicle moves with its attachment's acceleration asked for: the CoM's plus the
  // rotation's (without the latter the payload's rotation would have to drag the vehicles
  // along: the attitude loop would see the vehicles' inertia about the CoM, ~100 times the
  // plate's).
  const Eigen::Vector3d a_c_W = last_F_W_N_ / plant_.payload_mass_kg - plant_.gravity_m_s2 * kUp;
  const Eigen::Vector3d& w = payload.w_P;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isFiniteMeasurement(vehicles[i])) {
      commands[i] = hoverFailSafe(plant_.vehicles[i]);
      continue;
    }
    const Eigen::Vector3d& a = plant_.attachment_P_m[i];
    const Eigen::Vector3d a_att_W = a_c_W + R_WP * (last_w_dot_P_.cross(a) + w.cross(w.cross(a)));
    commands[i] = vehicleCommand(i, vehicles[i], payload, a_att_W, ref.yaw_rad);
  }
}

}  // namespace slungsim

namespace slungsim {

void registerCooperativeGeometricTeam(TeamControllerRegistry& registry) {
  const CooperativeGeometricGains d;
  TeamControllerEntry entry;
  entry.name = "cooperative-geometric";
  entry.description =
      "Lee, Sreenath & Kumar 2013 style team law: payload wrench from position and attitude "
      "errors, line tensions by the minimum-norm distribution plus a splay internal force, "
      "line-direction PD, geometric attitude PD";
  entry.gains = {
      {"kp_pos_1_s2", d.kp_pos_1_s2, "payload position gain (acceleration per metre)",
       NumberRule::nonNegative()},
      {"kd_vel_1_s", d.kd_vel_1_s, "payload velocity gain", NumberRule::nonNegative()},
      {"kp_att_payload_1_s2", d.kp_att_payload_1_s2, "payload attitude gain (times J)",
       NumberRule::nonNegative()},
      {"kd_rate_payload_1_s", d.kd_rate_payload_1_s, "payload rate gain (times J)",
       NumberRule::nonNegative()},
      {"kp_line_1_s2", d.kp_line_1_s2, "line direction gain (times m_i L_i)",
       NumberRule::nonNegative()},
      {"kd_line_1_s", d.kd_line_1_s, "line direction rate gain (times m_i L_i)",
       NumberRule::nonNegative()},
      {"kp_att_1_s2", d.kp_att_1_s2, "vehicle attitude gain (times J_B)",
       NumberRule::nonNegative()},
      {"kd_rate_1_s", d.kd_rate_1_s, "vehicle rate gain (times J_B)", NumberRule::nonNegative()},
      {"splay_angle_rad", d.splay_angle_rad,
       "lines lean outward by this at rest (internal force; 0 = plumb)",
       NumberRule{0.0, M_PI / 2, false, true}},
      {"swing_feedback_m_s_rad", d.swing_feedback_m_s_rad,
       "swing feedback gain k_s (0 = without swing feedback)", NumberRule::any()},
      {"max_tilt_rad", d.max_tilt_rad, "tilt limit of each vehicle's thrust vector",
       NumberRule::open(0.0, M_PI / 2)},
  };
  entry.presets["swing-feedback"] = {{"swing_feedback_m_s_rad", 0.5}};
  entry.make = [](const TeamPlantModel& plant,
                  const GainValues& v) -> std::unique_ptr<TeamController> {
    CooperativeGeometricGains g;
    g.kp_pos_1_s2 = v.at("kp_pos_1_s2");
    g.kd_vel_1_s = v.at("kd_vel_1_s");
    g.kp_att_payload_1_s2 = v.at("kp_att_payload_1_s2");
    g.kd_rate_payload_1_s = v.at("kd_rate_payload_1_s");
    g.kp_line_1_s2 = v.at("kp_line_1_s2");
    g.kd_line_1_s = v.at("kd_line_1_s");
    g.kp_att_1_s2 = v.at("kp_att_1_s2");
    g.kd_rate_1_s = v.at("kd_rate_1_s");
    g.splay_angle_rad = v.at("splay_angle_rad");
    g.swing_feedback_m_s_rad = v.at("swing_feedback_m_s_rad");
    g.max_tilt_rad = v.at("max_tilt_rad");
    return std::make_unique<CooperativeGeometricTeam>(plant, g);
  };
  registry.add(std::move(entry));
}

}  // namespace slungsim
