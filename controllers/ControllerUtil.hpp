#pragma once
// Small helpers for the baseline controllers (comparison-37, pid-cascade, lqr): input checks and
// ZYX Euler-angle rates. Kept separate from SlidingModeController, whose copies are file-local.

#include <cmath>

#include "controllers/Attitude.hpp"
#include "controllers/Controller.hpp"

namespace slungsim {

inline bool isFinite(const Observation& o) {
  return o.p_W.allFinite() && o.v_W.allFinite() && o.q_WB.coeffs().allFinite() &&
         o.w_B.allFinite() && std::isfinite(o.alpha_rad) && std::isfinite(o.alpha_rate_rad_s) &&
         std::isfinite(o.beta_rad) && std::isfinite(o.beta_rate_rad_s) && std::isfinite(o.t_s);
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

/// The fail-safe command used on non-finite input: level hover thrust, no torque.
inline Command hoverFailSafe(const PlantModel& plant) {
  Command c;
  c.thrust_N = plant.totalMass_kg() * plant.gravity_m_s2;
  return c;
}

}  // namespace slungsim
