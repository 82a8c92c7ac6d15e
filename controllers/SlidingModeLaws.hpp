#pragma once
// The sliding-mode laws of Salazar et al. 2024 (Sections 2.3-2.4; restated in
// docs/MODEL.md), with sign() replaced by atan(), as free functions shared by the
// sliding-mode controller (all axes) and the comparison-37 controller (vertical and lateral axes).
//
//   Vertical (paper 2.3):     S_z = e_zdot + lambda_z e_z,  r1 = -c e_zdot - k_z atan(S_z),
//                             u = (m_tot (g + az_ref) + r1) / (cos(theta) cos(phi)).
//   Horizontal (paper 2.4):   S_x = e_xdot + lambda_x e_x,
//                             theta1 = -k_x atan(S_x) + xddot_d - e_xdot, theta_d = atan(theta1/g).
//   Attitude:                 tau = -k_tau atan(thetadot + lambda_theta (theta - theta_d)).
//   Integral (not in paper):  theta1 -= k_i I, I = sum of e dt (anti-windup: PositionIntegral).
// The lateral (y, roll) axis uses the same structure (not in the paper, which flies in x-z only).

#include "controllers/Attitude.hpp"
#include "controllers/Controller.hpp"

namespace slungsim {

/// Gains of the paper's vertical law (Sec. 2.3).
struct VerticalSlidingModeGains {
  double k_z_N = 0.0;                ///< reaching gain k_z (Table 1: 0.44)
  double lambda_z_1_s = 0.0;         ///< surface slope lambda_z
  bool rate_scaled_by_mass = false;  ///< c = m_tot instead of the published c = 1
  double max_tilt_rad = 0.0;         ///< the tilt compensation 1/(cos theta cos phi) is capped here
};

/// The vertical-law fields of a controller's gains (SlidingModeGains, ComparisonGains: both carry
/// k_z_N, lambda_z_1_s, vertical_rate_scaled_by_mass and max_tilt_rad).
template <class ControllerGains>
VerticalSlidingModeGains verticalSlidingModeGains(const ControllerGains& k) {
  return {.k_z_N = k.k_z_N,
          .lambda_z_1_s = k.lambda_z_1_s,
          .rate_scaled_by_mass = k.vertical_rate_scaled_by_mass,
          .max_tilt_rad = k.max_tilt_rad};
}

/// The paper's vertical law: collective thrust from the altitude error e_z = z - z_ref, its rate
/// and the vertical feed-forward acceleration az_ref, divided by cos(theta) cos(phi) (held at
/// cos(max_tilt) or above: the law is valid for |tilt| < pi/4) and clamped to [0, 4 f_max].
double paperVerticalThrust(const PlantModel& plant, const VerticalSlidingModeGains& gains,
                           const Observation& observation, const Reference& reference,
                           const EulerZYX& attitude);

/// Position -> acceleration half of the horizontal law (paper 2.4) on one axis:
/// theta1 = -k atan(e_dot + lambda e) + a_ref - e_dot, with e = position - desired position.
double slidingModeAcceleration(double e_m, double e_rate_m_s, double a_ref_m_s2, double k_m_s2,
                               double lambda_1_s);

/// Desired pitch from the forward acceleration: theta_d = atan(a_forward / g), clamped to
/// +-max_tilt.
double desiredPitchFromAcceleration(double a_forward_m_s2, double g_m_s2, double max_tilt_rad);

/// Desired roll from the leftward acceleration. Thrust direction (cos(phi) sin(theta), -sin(phi),
/// cos(phi) cos(theta)): a_left/g = -tan(phi)/cos(theta), so phi_d = -atan(a_left cos(theta) / g),
/// clamped to +-max_tilt. `pitch_rad` is the pitch used for the projection.
double desiredRollFromAcceleration(double a_left_m_s2, double pitch_rad, double g_m_s2,
                                   double max_tilt_rad);

/// Integral action on one horizontal axis's position error (not in the paper, which has none:
/// docs/MODEL.md; the variant a reader adds to hold a steady wind). The term -k_i I, I = sum of
/// e dt, is added to the axis' desired acceleration theta1. Anti-windup, two ways:
///  - the term is bounded: |k_i I| <= limit (I is clamped to +-limit / k_i), so after a long
///    saturation it unwinds from the bound, not from an arbitrarily large sum;
///  - conditional integration: no step is added while the previous desired acceleration was
///    beyond the tilt clamp (g tan(max_tilt)) in the direction the step would push further.
/// With k_i = 0 the term is exactly 0 and the law is the paper's.
struct PositionIntegral {
  double integral_m_s = 0.0;  ///< I [m s]

  /// Adds e dt to I (subject to the anti-windup rules above) and returns the term -k_i I [m/s^2].
  /// `last_accel_m_s2`: the axis' desired acceleration at the previous update;
  /// `max_accel_m_s2`: the acceleration the tilt clamp allows (g tan(max_tilt)).
  double step(double e_m, double dt_s, double k_i_1_s3, double limit_m_s2, double last_accel_m_s2,
              double max_accel_m_s2);
};

/// Tilt -> torque half: tau = -k_tau atan(angle_rate + lambda (angle - angle_d)).
double slidingModeAttitudeTorque(double angle_rad, double angle_rate_rad_s, double angle_d_rad,
                                 double k_tau_Nm, double lambda_1_s);

}  // namespace slungsim
