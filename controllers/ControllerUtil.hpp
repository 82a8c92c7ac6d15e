#pragma once
// Small helpers shared by all controllers (sliding-mode, comparison-37, pid-cascade, lqr): input
// checks, the fail-safe command, ZYX Euler-angle rates, heading-frame rotation, yaw hold and the
// thrust tilt compensation. The sliding-mode laws themselves are in SlidingModeLaws.hpp.

#include <algorithm>
#include <cmath>

#include "controllers/Attitude.hpp"
#include "controllers/Controller.hpp"

namespace slungsim {

/// Every measured quantity finite (the time stamp is not checked; see isFinite).
inline bool isFiniteMeasurement(const Observation& o) {
  return o.p_W.allFinite() && o.v_W.allFinite() && o.q_WB.coeffs().allFinite() &&
         o.w_B.allFinite() && std::isfinite(o.alpha_rad) && std::isfinite(o.alpha_rate_rad_s) &&
         std::isfinite(o.beta_rad) && std::isfinite(o.beta_rate_rad_s);
}

/// Every measured quantity and the time stamp finite.
inline bool isFinite(const Observation& o) {
  return isFiniteMeasurement(o) && std::isfinite(o.t_s);
}

inline bool isFinite(const Reference& r) {
  return r.p_W.allFinite() && r.v_W.allFinite() && r.a_W.allFinite() && std::isfinite(r.yaw_rad);
}

struct EulerRatesZYX {
  double roll_rate_rad_s = 0.0, pitch_rate_rad_s = 0.0, yaw_rate_rad_s = 0.0;
};

/// Euler-angle rates (ZYX) from body rates w_B = (p, q, r); singular at |pitch| = pi/2.
inline EulerRatesZYX eulerRatesZYX(const EulerZYX& e, const Eigen::Vector3d& w_B) {
  const double p = w_B.x(), q = w_B.y(), r = w_B.z();
  const double sphi = std::sin(e.roll_rad), cphi = std::cos(e.roll_rad);
  EulerRatesZYX rates;
  rates.roll_rate_rad_s = p + (q * sphi + r * cphi) * std::tan(e.pitch_rad);
  rates.pitch_rate_rad_s = q * cphi - r * sphi;
  rates.yaw_rate_rad_s = (q * sphi + r * cphi) / std::cos(e.pitch_rad);
  return rates;
}

/// The fail-safe command used on non-finite input: level hover thrust, no torque, marked as a
/// fail-safe event (Command::fail_safe) so that the run reports it.
inline Command hoverFailSafe(const PlantModel& plant) {
  Command c;
  c.thrust_N = plant.totalMass_kg() * plant.gravity_m_s2;
  c.fail_safe = true;
  return c;
}

/// A horizontal world-frame vector in the heading frame (rotated by -psi about z).
struct HeadingXY {
  double forward = 0.0, left = 0.0;
};

inline HeadingXY toHeadingFrame(double x_W, double y_W, double cos_psi, double sin_psi) {
  return {cos_psi * x_W + sin_psi * y_W, -sin_psi * x_W + cos_psi * y_W};
}

/// Yaw hold, PD: tau_z = -kp wrap(psi - psi_ref) - kd psidot.
inline double yawHoldTorque(double yaw_rad, double yaw_rate_rad_s, double yaw_ref_rad,
                            double kp_Nm_rad, double kd_Nm_s_rad) {
  return -kp_Nm_rad * wrapPi(yaw_rad - yaw_ref_rad) - kd_Nm_s_rad * yaw_rate_rad_s;
}

/// cos(theta) cos(phi), the factor that turns the collective into its vertical component, held
/// at cos(max_tilt) or above so the compensation stays bounded.
inline double tiltCompensationCos(const EulerZYX& e, double max_tilt_rad) {
  return std::max(std::cos(e.pitch_rad) * std::cos(e.roll_rad), std::cos(max_tilt_rad));
}

/// The vector of a skew-symmetric matrix: vee(hat(w)) = w.
inline Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return {S(2, 1), S(0, 2), S(1, 0)};
}

/// The attitude whose body z is along `thrust_W` (nonzero) with the heading of yaw_rad: x_B is the
/// projection of (cos yaw, sin yaw, 0) onto the plane normal to z_B.
inline Eigen::Matrix3d attitudeFromThrustDirection(const Eigen::Vector3d& thrust_W,
                                                   double yaw_rad) {
  const Eigen::Vector3d z_d = thrust_W.normalized();
  const Eigen::Vector3d x_c(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d y_d = z_d.cross(x_c).normalized();
  const Eigen::Vector3d x_d = y_d.cross(z_d);
  Eigen::Matrix3d R_d;
  R_d.col(0) = x_d;
  R_d.col(1) = y_d;
  R_d.col(2) = z_d;
  return R_d;
}

/// The geometric attitude error e_R = 1/2 vee(R_d^T R - R^T R_d) (body frame; Lee et al.).
inline Eigen::Vector3d attitudeError(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  return 0.5 * vee(R_d.transpose() * R - R.transpose() * R_d);
}

}  // namespace slungsim
