#include "controllers/PidCascadeController.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/ControllerUtil.hpp"

namespace slungsim {
namespace {

void requirePositive(double value, const char* field) {
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("controller.gains.") + field + " must be > 0");
  }
}
void requireNonNegative(double value, const char* field) {
  if (!(value >= 0.0)) {
    throw std::invalid_argument(std::string("controller.gains.") + field + " must be >= 0");
  }
}

/// Position P -> velocity setpoint: the reference's feed-forward plus a correction clamped to
/// the horizontal and vertical speed limits.
Eigen::Vector3d velocitySetpoint(const PidCascadeGains& k, const Observation& o,
                                 const Reference& ref) {
  const Eigen::Vector3d e_p = ref.p_W - o.p_W;
  Eigen::Vector3d v_corr(k.kp_pos_xy_1_s * e_p.x(), k.kp_pos_xy_1_s * e_p.y(),
                         k.kp_pos_z_1_s * e_p.z());
  const double v_xy = v_corr.head<2>().norm();
  if (v_xy > k.max_vel_xy_m_s) v_corr.head<2>() *= k.max_vel_xy_m_s / v_xy;
  v_corr.z() = std::clamp(v_corr.z(), -k.max_vel_z_m_s, k.max_vel_z_m_s);
  return ref.v_W + v_corr;
}

/// The thrust vector with its limits, and per axis which limit it hit.
struct ThrustDemand {
  Eigen::Vector3d F_W_N;
  /// +1 / -1: the demand exceeds the upper / lower limit on that axis; 0: not saturated.
  Eigen::Vector3d saturation_sign = Eigen::Vector3d::Zero();
  double thrust_N = 0.0;
};

/// Thrust vector F = m_tot (a_des + g e_z) with a tilt limit (vertical component kept,
/// horizontal part shortened), a floor on its vertical part and the total thrust limit.
ThrustDemand limitedThrust(const PidCascadeGains& k, const Eigen::Vector3d& a_des, double m_tot,
                           double g, double thrust_max) {
  ThrustDemand out;
  Eigen::Vector3d& F = out.F_W_N;
  F = m_tot * (a_des + Eigen::Vector3d(0.0, 0.0, g));
  const double f_z_min = 0.1 * m_tot * g;  // never ask for a downward or zero vertical force
  if (F.z() < f_z_min) {
    F.z() = f_z_min;
    out.saturation_sign.z() = -1.0;
  }
  if (F.z() > thrust_max * std::cos(k.max_tilt_rad)) {
    F.z() = thrust_max * std::cos(k.max_tilt_rad);
    out.saturation_sign.z() = 1.0;
  }
  const double f_xy = F.head<2>().norm();
  const double f_xy_max = F.z() * std::tan(k.max_tilt_rad);
  if (f_xy > f_xy_max) {
    F.head<2>() *= f_xy_max / f_xy;
    out.saturation_sign.x() = F.x() > 0.0 ? 1.0 : -1.0;
    out.saturation_sign.y() = F.y() > 0.0 ? 1.0 : -1.0;
  }
  out.thrust_N = std::clamp(F.norm(), 0.0, thrust_max);
  return out;
}

/// Conditional integration of the velocity error: freeze an axis while it is saturated and the
/// error would push the integrator further into the saturation; always clamp.
void integrateVelocityError(const PidCascadeGains& k, const Eigen::Vector3d& e_v,
                            const Eigen::Vector3d& saturation_sign, double dt,
                            Eigen::Vector3d& integral) {
  const Eigen::Vector3d ki_v(k.ki_vel_xy_1_s2, k.ki_vel_xy_1_s2, k.ki_vel_z_1_s2);
  for (int i = 0; i < 3; ++i) {
    const double increment = ki_v(i) * e_v(i) * dt;
    if (increment * saturation_sign(i) > 0.0) continue;
    integral(i) =
        std::clamp(integral(i) + increment, -k.max_vel_integral_m_s2, k.max_vel_integral_m_s2);
  }
}

/// Attitude P on the rotation error e_R = 1/2 vee(R_d^T R - R^T R_d) (body frame) -> body-rate
/// setpoint, clamped.
Eigen::Vector3d rateSetpoint(const PidCascadeGains& k, const Eigen::Matrix3d& R_d,
                             const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.normalized().toRotationMatrix();
  const Eigen::Vector3d e_R = attitudeError(R_d, R);
  Eigen::Vector3d w_sp(-k.kp_att_rp_1_s * e_R.x(), -k.kp_att_rp_1_s * e_R.y(),
                       -k.kp_att_yaw_1_s * e_R.z());
  w_sp.x() = std::clamp(w_sp.x(), -k.max_rate_rp_rad_s, k.max_rate_rp_rad_s);
  w_sp.y() = std::clamp(w_sp.y(), -k.max_rate_rp_rad_s, k.max_rate_rp_rad_s);
  w_sp.z() = std::clamp(w_sp.z(), -k.max_rate_yaw_rad_s, k.max_rate_yaw_rad_s);
  return w_sp;
}

/// Body-rate PID (derivative on the measurement, `w_dot`) -> torques clamped to
/// +-torque_max_Nm (the layout's, per axis); the integrator freezes on an axis while its torque is
/// clamped in the direction the increment would push it.
Eigen::Vector3d rateTorque(const PidCascadeGains& k, const Eigen::Vector3d& e_w,
                           const Eigen::Vector3d& w_dot, const Eigen::Vector3d& torque_max_Nm,
                           double dt, Eigen::Vector3d& integral) {
  const Eigen::Vector3d kp_w(k.kp_rate_rp_Nm_s_rad, k.kp_rate_rp_Nm_s_rad, k.kp_rate_yaw_Nm_s_rad);
  const Eigen::Vector3d ki_w(k.ki_rate_rp_Nm_rad, k.ki_rate_rp_Nm_rad, k.ki_rate_yaw_Nm_rad);
  const Eigen::Vector3d kd_w(k.kd_rate_rp_Nm_s2_rad, k.kd_rate_rp_Nm_s2_rad, 0.0);
  const Eigen::Vector3d torque = kp_w.cwiseProduct(e_w) + integral - kd_w.cwiseProduct(w_dot);
  Eigen::Vector3d clamped_torque;
  for (int i = 0; i < 3; ++i) {
    const double clamped = std::clamp(torque(i), -torque_max_Nm(i), torque_max_Nm(i));
    const double increment = ki_w(i) * e_w(i) * dt;
    const bool saturated = clamped != torque(i);
    if (!(saturated && increment * torque(i) > 0.0)) {
      integral(i) =
          std::clamp(integral(i) + increment, -k.max_rate_integral_Nm, k.max_rate_integral_Nm);
    }
    clamped_torque(i) = clamped;
  }
  return clamped_torque;
}

}  // namespace

PidCascadeController::PidCascadeController(const PlantModel& plant, const PidCascadeGains& gains)
    : plant_(plant), gains_(gains) {
  if (!(plant.totalMass_kg() > 0.0)) throw std::invalid_argument("plant mass must be > 0");
  if (!(plant.control_period_s > 0.0)) {
    throw std::invalid_argument("plant.control_period_s must be > 0");
  }
  const PidCascadeGains& k = gains;
  requirePositive(k.kp_pos_xy_1_s, "kp_pos_xy_1_s");
  requirePositive(k.kp_pos_z_1_s, "kp_pos_z_1_s");
  requirePositive(k.max_vel_xy_m_s, "max_vel_xy_m_s");
  requirePositive(k.max_vel_z_m_s, "max_vel_z_m_s");
  requirePositive(k.kp_vel_xy_1_s, "kp_vel_xy_1_s");
  requireNonNegative(k.ki_vel_xy_1_s2, "ki_vel_xy_1_s2");
  requireNonNegative(k.kd_vel_xy, "kd_vel_xy");
  requirePositive(k.kp_vel_z_1_s, "kp_vel_z_1_s");
  requireNonNegative(k.ki_vel_z_1_s2, "ki_vel_z_1_s2");
  requireNonNegative(k.kd_vel_z, "kd_vel_z");
  requireNonNegative(k.max_vel_integral_m_s2, "max_vel_integral_m_s2");
  if (!(k.max_tilt_rad > 0.0 && k.max_tilt_rad < M_PI / 2)) {
    throw std::invalid_argument("controller.gains.max_tilt_rad must be in (0, pi/2)");
  }
  requirePositive(k.kp_att_rp_1_s, "kp_att_rp_1_s");
  requirePositive(k.kp_att_yaw_1_s, "kp_att_yaw_1_s");
  requirePositive(k.max_rate_rp_rad_s, "max_rate_rp_rad_s");
  requirePositive(k.max_rate_yaw_rad_s, "max_rate_yaw_rad_s");
  requirePositive(k.kp_rate_rp_Nm_s_rad, "kp_rate_rp_Nm_s_rad");
  requireNonNegative(k.ki_rate_rp_Nm_rad, "ki_rate_rp_Nm_rad");
  requireNonNegative(k.kd_rate_rp_Nm_s2_rad, "kd_rate_rp_Nm_s2_rad");
  requirePositive(k.kp_rate_yaw_Nm_s_rad, "kp_rate_yaw_Nm_s_rad");
  requireNonNegative(k.ki_rate_yaw_Nm_rad, "ki_rate_yaw_Nm_rad");
  requireNonNegative(k.max_rate_integral_Nm, "max_rate_integral_Nm");
}

void PidCascadeController::reset() {
  vel_integral_m_s2_.setZero();
  rate_integral_Nm_.setZero();
  prev_vel_error_m_s_.setZero();
  prev_w_B_rad_s_.setZero();
  has_previous_ = false;
  last_tilt_rad_ = last_pitch_d_rad_ = 0.0;
}

Command PidCascadeController::update(const Observation& o, const Reference& ref) {
  if (!isFinite(o) || !isFinite(ref)) return hoverFailSafe(plant_);
  const PidCascadeGains& k = gains_;
  const double dt = plant_.control_period_s;
  const double thrust_max = plant_.max_thrust_N;

  // Velocity PID -> desired acceleration -> limited thrust vector.
  const Eigen::Vector3d e_v = velocitySetpoint(k, o, ref) - o.v_W;
  const Eigen::Vector3d kp_v(k.kp_vel_xy_1_s, k.kp_vel_xy_1_s, k.kp_vel_z_1_s);
  const Eigen::Vector3d kd_v(k.kd_vel_xy, k.kd_vel_xy, k.kd_vel_z);
  const Eigen::Vector3d e_v_rate =
      has_previous_ ? Eigen::Vector3d((e_v - prev_vel_error_m_s_) / dt) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d a_des =
      ref.a_W + kp_v.cwiseProduct(e_v) + vel_integral_m_s2_ + kd_v.cwiseProduct(e_v_rate);
  const ThrustDemand demand =
      limitedThrust(k, a_des, plant_.totalMass_kg(), plant_.gravity_m_s2, thrust_max);
  integrateVelocityError(k, e_v, demand.saturation_sign, dt, vel_integral_m_s2_);

  const Eigen::Matrix3d R_d = attitudeFromThrustDirection(demand.F_W_N, ref.yaw_rad);
  last_tilt_rad_ = std::acos(std::clamp(R_d(2, 2), -1.0, 1.0));
  last_pitch_d_rad_ = std::atan2(R_d(0, 2), R_d(2, 2));

  const Eigen::Vector3d e_w = rateSetpoint(k, R_d, o.q_WB) - o.w_B;
  const Eigen::Vector3d w_dot =
      has_previous_ ? Eigen::Vector3d((o.w_B - prev_w_B_rad_s_) / dt) : Eigen::Vector3d::Zero();
  Command cmd;
  cmd.torque_B_Nm = rateTorque(k, e_w, w_dot, plant_.max_torque_B_Nm, dt, rate_integral_Nm_);
  prev_vel_error_m_s_ = e_v;
  prev_w_B_rad_s_ = o.w_B;
  has_previous_ = true;
  cmd.thrust_N = demand.thrust_N;
  return cmd;
}

void registerPidCascadeController(ControllerRegistry& registry) {
  const PidCascadeGains d;
  ControllerEntry entry;
  entry.name = "pid-cascade";
  entry.description =
      "PX4-style cascade: position P, velocity PID, tilt-limited thrust vector, attitude P, "
      "body-rate PID (no alpha feedback)";
  entry.gains = {
      {"kp_pos_xy_1_s", d.kp_pos_xy_1_s, "horizontal position P"},
      {"kp_pos_z_1_s", d.kp_pos_z_1_s, "vertical position P"},
      {"max_vel_xy_m_s", d.max_vel_xy_m_s, "horizontal velocity correction clamp"},
      {"max_vel_z_m_s", d.max_vel_z_m_s, "vertical velocity correction clamp"},
      {"kp_vel_xy_1_s", d.kp_vel_xy_1_s, "horizontal velocity P"},
      {"ki_vel_xy_1_s2", d.ki_vel_xy_1_s2, "horizontal velocity I"},
      {"kd_vel_xy", d.kd_vel_xy, "horizontal velocity D (dimensionless)"},
      {"kp_vel_z_1_s", d.kp_vel_z_1_s, "vertical velocity P"},
      {"ki_vel_z_1_s2", d.ki_vel_z_1_s2, "vertical velocity I"},
      {"kd_vel_z", d.kd_vel_z, "vertical velocity D (dimensionless)"},
      {"max_vel_integral_m_s2", d.max_vel_integral_m_s2, "velocity integrator clamp"},
      {"max_tilt_rad", d.max_tilt_rad, "tilt limit of the thrust vector"},
      {"kp_att_rp_1_s", d.kp_att_rp_1_s, "roll/pitch attitude P"},
      {"kp_att_yaw_1_s", d.kp_att_yaw_1_s, "yaw attitude P"},
      {"max_rate_rp_rad_s", d.max_rate_rp_rad_s, "roll/pitch rate setpoint clamp"},
      {"max_rate_yaw_rad_s", d.max_rate_yaw_rad_s, "yaw rate setpoint clamp"},
      {"kp_rate_rp_Nm_s_rad", d.kp_rate_rp_Nm_s_rad, "roll/pitch rate P"},
      {"ki_rate_rp_Nm_rad", d.ki_rate_rp_Nm_rad, "roll/pitch rate I"},
      {"kd_rate_rp_Nm_s2_rad", d.kd_rate_rp_Nm_s2_rad, "roll/pitch rate D (on measurement)"},
      {"kp_rate_yaw_Nm_s_rad", d.kp_rate_yaw_Nm_s_rad, "yaw rate P"},
      {"ki_rate_yaw_Nm_rad", d.ki_rate_yaw_Nm_rad, "yaw rate I"},
      {"max_rate_integral_Nm", d.max_rate_integral_Nm, "rate integrator clamp"},
  };
  entry.make = [](const PlantModel& plant, const GainValues& v) -> std::unique_ptr<Controller> {
    PidCascadeGains g;
    g.kp_pos_xy_1_s = v.at("kp_pos_xy_1_s");
    g.kp_pos_z_1_s = v.at("kp_pos_z_1_s");
    g.max_vel_xy_m_s = v.at("max_vel_xy_m_s");
    g.max_vel_z_m_s = v.at("max_vel_z_m_s");
    g.kp_vel_xy_1_s = v.at("kp_vel_xy_1_s");
    g.ki_vel_xy_1_s2 = v.at("ki_vel_xy_1_s2");
    g.kd_vel_xy = v.at("kd_vel_xy");
    g.kp_vel_z_1_s = v.at("kp_vel_z_1_s");
    g.ki_vel_z_1_s2 = v.at("ki_vel_z_1_s2");
    g.kd_vel_z = v.at("kd_vel_z");
    g.max_vel_integral_m_s2 = v.at("max_vel_integral_m_s2");
    g.max_tilt_rad = v.at("max_tilt_rad");
    g.kp_att_rp_1_s = v.at("kp_att_rp_1_s");
    g.kp_att_yaw_1_s = v.at("kp_att_yaw_1_s");
    g.max_rate_rp_rad_s = v.at("max_rate_rp_rad_s");
    g.max_rate_yaw_rad_s = v.at("max_rate_yaw_rad_s");
    g.kp_rate_rp_Nm_s_rad = v.at("kp_rate_rp_Nm_s_rad");
    g.ki_rate_rp_Nm_rad = v.at("ki_rate_rp_Nm_rad");
    g.kd_rate_rp_Nm_s2_rad = v.at("kd_rate_rp_Nm_s2_rad");
    g.kp_rate_yaw_Nm_s_rad = v.at("kp_rate_yaw_Nm_s_rad");
    g.ki_rate_yaw_Nm_rad = v.at("ki_rate_yaw_Nm_rad");
    g.max_rate_integral_Nm = v.at("max_rate_integral_Nm");
    return std::make_unique<PidCascadeController>(plant, g);
  };
  entry.restrict(
      {"kp_pos_xy_1_s", "kp_pos_z_1_s", "max_vel_xy_m_s", "max_vel_z_m_s", "kp_vel_xy_1_s",
       "kp_vel_z_1_s", "kp_att_rp_1_s", "kp_att_yaw_1_s", "max_rate_rp_rad_s", "max_rate_yaw_rad_s",
       "kp_rate_rp_Nm_s_rad", "kp_rate_yaw_Nm_s_rad"},
      NumberRule::positive());
  entry.restrict(
      {"ki_vel_xy_1_s2", "kd_vel_xy", "ki_vel_z_1_s2", "kd_vel_z", "max_vel_integral_m_s2",
       "ki_rate_rp_Nm_rad", "kd_rate_rp_Nm_s2_rad", "ki_rate_yaw_Nm_rad", "max_rate_integral_Nm"},
      NumberRule::nonNegative());
  entry.restrict({"max_tilt_rad"}, NumberRule::open(0.0, M_PI / 2));
  registry.add(std::move(entry));
}

}  // namespace slungsim
