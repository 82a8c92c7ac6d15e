#pragma once
// Shared fixtures for controller unit tests: the nominal plant, probe observations and the
// paper's hover scenario on the planar reference model.

#include <cmath>
#include <limits>

#include "controllers/Controller.hpp"
#include "support/PlanarSlungModel.hpp"
#include "support/SetpointTrajectory.hpp"

namespace slungsim::test {

/// M = 0.6, m = 0.1, l = 0.2, J = (0.0075, 0.0075, 0.013), g = 9.81, f_max = 4 N, 250 Hz.
inline PlantModel nominalPlant() {
  return PlantModel{};
}

inline double hoverThrust_N(const PlantModel& p) {
  return p.totalMass_kg() * p.gravity_m_s2;
}

/// A level vehicle at rest at (x, 0, z).
inline Observation levelAt(double x_m, double z_m) {
  Observation o;
  o.p_W = {x_m, 0.0, z_m};
  return o;
}

inline Reference setpoint(double x_m, double z_m) {
  Reference r;
  r.p_W = {x_m, 0.0, z_m};
  return r;
}

/// The paper's Fig. 2 start: x = 3, z = 0, theta = 0.1, alpha = 0.1, at rest.
inline PlanarState paperHoverStart() {
  PlanarState s;
  s.x_m = 3.0;
  s.z_m = 0.0;
  s.theta_rad = 0.1;
  s.alpha_rad = 0.1;
  return s;
}

/// Planar closed loop at the project's rates: RK4 at 1 kHz, control every 4 ticks (250 Hz),
/// J = 0.0075 kg m^2, logging at 100 Hz.
inline PlanarRun runPlanar(Controller& controller, const ReferenceTrajectory& reference,
                           const PlanarState& initial, double duration_s) {
  PlanarParams params;  // M = 0.6, m = 0.1, l = 0.2, J = 0.0075, g = 9.81
  return simulatePlanar(controller, reference, params, initial, 0.001, 4, duration_s, 0.01);
}

inline Observation withNaN(Observation o) {
  o.p_W.x() = std::numeric_limits<double>::quiet_NaN();
  return o;
}

}  // namespace slungsim::test
