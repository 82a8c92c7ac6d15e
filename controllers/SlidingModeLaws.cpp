#include "controllers/SlidingModeLaws.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/ControllerUtil.hpp"

namespace slungsim {

double paperVerticalThrust(const PlantModel& plant, const VerticalSlidingModeGains& gains,
                           const Observation& o, const Reference& ref, const EulerZYX& attitude) {
  const double e_z_m = o.p_W.z() - ref.p_W.z();
  const double e_z_rate_m_s = o.v_W.z() - ref.v_W.z();
  const double m_tot = plant.totalMass_kg();
  const double s_z = e_z_rate_m_s + gains.lambda_z_1_s * e_z_m;
  const double rate_gain = gains.rate_scaled_by_mass ? m_tot : 1.0;
  const double r1 = -rate_gain * e_z_rate_m_s - gains.k_z_N * std::atan(s_z);
  const double tilt_cos = tiltCompensationCos(attitude, gains.max_tilt_rad);  // valid |tilt|<pi/4
  const double thrust_max = plant.max_thrust_N;
  return std::clamp((m_tot * (plant.gravity_m_s2 + ref.a_W.z()) + r1) / tilt_cos, 0.0, thrust_max);
}

double slidingModeAcceleration(double e_m, double e_rate_m_s, double a_ref_m_s2, double k_m_s2,
                               double lambda_1_s) {
  const double s = e_rate_m_s + lambda_1_s * e_m;
  return -k_m_s2 * std::atan(s) + a_ref_m_s2 - e_rate_m_s;
}

double PositionIntegral::step(double e_m, double dt_s, double k_i_1_s3, double limit_m_s2,
                              double last_accel_m_s2, double max_accel_m_s2) {
  if (k_i_1_s3 == 0.0) return 0.0;
  // The step pushes the term -k_i I toward -k_i e: skip it while the last demand was already
  // clamped in that direction (it could not be flown; integrating would only wind up).
  const double push = -k_i_1_s3 * e_m;
  const bool clamped_that_way = (push > 0.0 && last_accel_m_s2 > max_accel_m_s2) ||
                                (push < 0.0 && last_accel_m_s2 < -max_accel_m_s2);
  if (!clamped_that_way) {
    const double bound_m_s = limit_m_s2 / std::abs(k_i_1_s3);
    integral_m_s = std::clamp(integral_m_s + e_m * dt_s, -bound_m_s, bound_m_s);
  }
  return -k_i_1_s3 * integral_m_s;
}

double desiredPitchFromAcceleration(double a_forward_m_s2, double g_m_s2, double max_tilt_rad) {
  return std::clamp(std::atan(a_forward_m_s2 / g_m_s2), -max_tilt_rad, max_tilt_rad);
}

double desiredRollFromAcceleration(double a_left_m_s2, double pitch_rad, double g_m_s2,
                                   double max_tilt_rad) {
  return std::clamp(-std::atan(a_left_m_s2 * std::cos(pitch_rad) / g_m_s2), -max_tilt_rad,
                    max_tilt_rad);
}

double slidingModeAttitudeTorque(double angle_rad, double angle_rate_rad_s, double angle_d_rad,
                                 double k_tau_Nm, double lambda_1_s) {
  return -k_tau_Nm * std::atan(angle_rate_rad_s + lambda_1_s * (angle_rad - angle_d_rad));
}

}  // namespace slungsim
