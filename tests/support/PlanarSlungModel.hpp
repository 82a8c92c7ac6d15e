#pragma once
// Independent planar reference model of the slung-mass quadrotor (docs/MODEL.md, paper
// eqs. 2a-2d), written without any project code except the plain structs of Controller.hpp.
//
// Generalised coordinates x, z, theta, alpha (hinge at the vehicle CoM). Lagrangian
//   T = 1/2 M (xd^2 + zd^2) + 1/2 m [(xd + l cos(a) ad)^2 + (zd + l sin(a) ad)^2]
//       + 1/2 J thd^2 + 1/2 I_b ad^2            (I_b: optional bob inertia, an extension)
//   V = M g z + m g (z - l cos a)
// gives
//   (M+m) xdd + m l (cos a add - sin a ad^2)       = u sin(theta) + d1
//   (M+m) zdd + m l (sin a add + cos a ad^2)       = u cos(theta) - (M+m) g + d2
//   (m l^2 + I_b) add + m l cos a xdd + m l sin a zdd = -m g l sin a
//   J thdd = tau + d3
// Signs: positive theta tilts the thrust toward +x; alpha > 0 puts the mass toward +x:
// p_m = (x + l sin a, z - l cos a).

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/Controller.hpp"

namespace slungsim::test {

struct PlanarParams {
  double vehicle_mass_kg = 0.6;        ///< M
  double payload_mass_kg = 0.1;        ///< m
  double rod_length_m = 0.2;           ///< l
  double pitch_inertia_kgm2 = 0.0075;  ///< J
  double gravity_m_s2 = 9.81;          ///< g (any value, 0 allowed)
  double bob_inertia_kgm2 = 0.0;       ///< I_b about the mass centre (extension; paper: 0)
};

struct PlanarState {
  double x_m = 0.0, z_m = 0.0, theta_rad = 0.0, alpha_rad = 0.0;
  double x_dot_m_s = 0.0, z_dot_m_s = 0.0, theta_dot_rad_s = 0.0, alpha_dot_rad_s = 0.0;

  Eigen::Matrix<double, 8, 1> vector() const {
    Eigen::Matrix<double, 8, 1> v;
    v << x_m, z_m, theta_rad, alpha_rad, x_dot_m_s, z_dot_m_s, theta_dot_rad_s, alpha_dot_rad_s;
    return v;
  }
  static PlanarState fromVector(const Eigen::Matrix<double, 8, 1>& v) {
    return {v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7)};
  }
  bool finite() const { return vector().allFinite(); }
};

struct PlanarInputs {
  double thrust_N = 0.0;   ///< u, along body z
  double torque_Nm = 0.0;  ///< tau, about +y
  double d1_N = 0.0;       ///< disturbance force along x
  double d2_N = 0.0;       ///< disturbance force along z
  double d3_Nm = 0.0;      ///< disturbance torque about y
};

inline void validate(const PlanarParams& p) {
  if (!(p.vehicle_mass_kg > 0.0)) throw std::invalid_argument("vehicle_mass_kg must be > 0");
  if (!(p.payload_mass_kg >= 0.0)) throw std::invalid_argument("payload_mass_kg must be >= 0");
  if (!(p.rod_length_m > 0.0)) throw std::invalid_argument("rod_length_m must be > 0");
  if (!(p.pitch_inertia_kgm2 > 0.0)) throw std::invalid_argument("pitch_inertia_kgm2 must be > 0");
  if (!(p.bob_inertia_kgm2 >= 0.0)) throw std::invalid_argument("bob_inertia_kgm2 must be >= 0");
  if (!std::isfinite(p.gravity_m_s2)) throw std::invalid_argument("gravity_m_s2 must be finite");
}

/// d(state)/dt. The (x, z, alpha) mass matrix is assembled and solved at every evaluation.
inline Eigen::Matrix<double, 8, 1> planarDerivative(const PlanarParams& p,
                                                    const Eigen::Matrix<double, 8, 1>& s,
                                                    const PlanarInputs& in) {
  const double M = p.vehicle_mass_kg, m = p.payload_mass_kg, l = p.rod_length_m;
  const double g = p.gravity_m_s2;
  const double theta = s(2), a = s(3), ad = s(7);
  const double ca = std::cos(a), sa = std::sin(a);
  Eigen::Matrix3d mass;
  mass << M + m, 0.0, m * l * ca,  //
      0.0, M + m, m * l * sa,      //
      m * l * ca, m * l * sa, m * l * l + p.bob_inertia_kgm2;
  Eigen::Vector3d rhs;
  rhs << in.thrust_N * std::sin(theta) + in.d1_N + m * l * sa * ad * ad,
      in.thrust_N * std::cos(theta) - (M + m) * g + in.d2_N - m * l * ca * ad * ad, -m * g * l * sa;
  // m = 0 makes the alpha row singular; the rod angle is then undefined, keep it still.
  Eigen::Vector3d acc;
  if (m > 0.0 || p.bob_inertia_kgm2 > 0.0) {
    acc = mass.partialPivLu().solve(rhs);
  } else {
    acc << rhs(0) / M, rhs(1) / M, 0.0;
  }
  Eigen::Matrix<double, 8, 1> ds;
  ds << s(4), s(5), s(6), s(7), acc(0), acc(1), (in.torque_Nm + in.d3_Nm) / p.pitch_inertia_kgm2,
      acc(2);
  return ds;
}

/// One classic fourth-order Runge-Kutta step with the inputs held over the step.
inline PlanarState rk4Step(const PlanarParams& p, const PlanarState& state, const PlanarInputs& in,
                           double dt_s) {
  const Eigen::Matrix<double, 8, 1> s = state.vector();
  const auto k1 = planarDerivative(p, s, in);
  const auto k2 = planarDerivative(p, s + 0.5 * dt_s * k1, in);
  const auto k3 = planarDerivative(p, s + 0.5 * dt_s * k2, in);
  const auto k4 = planarDerivative(p, s + dt_s * k3, in);
  return PlanarState::fromVector(s + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// Total mechanical energy T + V (zero potential at z = 0 with the rod horizontal).
inline double planarEnergy_J(const PlanarParams& p, const PlanarState& s) {
  const double M = p.vehicle_mass_kg, m = p.payload_mass_kg, l = p.rod_length_m;
  const double g = p.gravity_m_s2;
  const double ca = std::cos(s.alpha_rad), sa = std::sin(s.alpha_rad);
  const double vmx = s.x_dot_m_s + l * ca * s.alpha_dot_rad_s;
  const double vmz = s.z_dot_m_s + l * sa * s.alpha_dot_rad_s;
  const double T = 0.5 * M * (s.x_dot_m_s * s.x_dot_m_s + s.z_dot_m_s * s.z_dot_m_s) +
                   0.5 * m * (vmx * vmx + vmz * vmz) +
                   0.5 * p.pitch_inertia_kgm2 * s.theta_dot_rad_s * s.theta_dot_rad_s +
                   0.5 * p.bob_inertia_kgm2 * s.alpha_dot_rad_s * s.alpha_dot_rad_s;
  const double V = M * g * s.z_m + m * g * (s.z_m - l * ca);
  return T + V;
}

/// Horizontal momentum of vehicle + mass: (M+m) xd + m l cos(a) ad.
inline double planarMomentumX_kg_m_s(const PlanarParams& p, const PlanarState& s) {
  return (p.vehicle_mass_kg + p.payload_mass_kg) * s.x_dot_m_s +
         p.payload_mass_kg * p.rod_length_m * std::cos(s.alpha_rad) * s.alpha_dot_rad_s;
}

/// The Observation a controller sees for a planar state (y = 0, no roll, no yaw, beta = 0).
inline Observation planarObservation(const PlanarState& s, double t_s) {
  Observation o;
  o.t_s = t_s;
  o.p_W = {s.x_m, 0.0, s.z_m};
  o.v_W = {s.x_dot_m_s, 0.0, s.z_dot_m_s};
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(s.theta_rad, Eigen::Vector3d::UnitY()));
  o.w_B = {0.0, s.theta_dot_rad_s, 0.0};
  o.alpha_rad = s.alpha_rad;
  o.alpha_rate_rad_s = s.alpha_dot_rad_s;
  return o;
}

struct PlanarSample {
  double t_s = 0.0;
  PlanarState state;
  Command command;  ///< the command held during the step that starts at t_s
};

struct PlanarRun {
  std::vector<PlanarSample> samples;
  bool diverged = false;  ///< state became non-finite (run stopped there)
  PlanarState final_state;
  double t_end_s = 0.0;

  /// max |alpha| over samples with t in [t0, t1].
  double maxAbsAlpha(double t0_s, double t1_s) const {
    double peak = 0.0;
    for (const PlanarSample& s : samples) {
      if (s.t_s >= t0_s && s.t_s <= t1_s) peak = std::max(peak, std::abs(s.state.alpha_rad));
    }
    return peak;
  }
  /// max over samples in [t0, t1] of a function of the sample.
  template <class F>
  double maxOf(double t0_s, double t1_s, F f) const {
    double peak = -INFINITY;
    for (const PlanarSample& s : samples) {
      if (s.t_s >= t0_s && s.t_s <= t1_s) peak = std::max(peak, f(s));
    }
    return peak;
  }
};

/// Closed loop: RK4 at physics_dt_s; the controller runs every control_period_ticks steps and its
/// thrust and pitch torque are held (zero-order hold) until the next control tick. Samples are
/// logged every round(log_period_s / physics_dt_s) ticks, starting at t = 0.
inline PlanarRun simulatePlanar(Controller& controller, const ReferenceTrajectory& reference,
                                PlanarParams params, PlanarState initial, double physics_dt_s,
                                int control_period_ticks, double duration_s, double log_period_s) {
  validate(params);
  if (!(physics_dt_s > 0.0)) throw std::invalid_argument("physics_dt_s must be > 0");
  if (control_period_ticks < 1) throw std::invalid_argument("control_period_ticks must be >= 1");
  if (!(duration_s >= 0.0)) throw std::invalid_argument("duration_s must be >= 0");
  if (!(log_period_s > 0.0)) throw std::invalid_argument("log_period_s must be > 0");
  const long n_ticks = std::lround(duration_s / physics_dt_s);
  const long log_every = std::max(1L, std::lround(log_period_s / physics_dt_s));
  PlanarRun run;
  PlanarState state = initial;
  Command command;
  for (long tick = 0; tick <= n_ticks; ++tick) {
    const double t = static_cast<double>(tick) * physics_dt_s;
    if (tick % control_period_ticks == 0) {
      command = controller.update(planarObservation(state, t), reference.at(t));
    }
    if (tick % log_every == 0) run.samples.push_back({t, state, command});
    run.t_end_s = t;
    if (!state.finite()) {
      run.diverged = true;
      break;
    }
    if (tick == n_ticks) break;
    PlanarInputs in;
    in.thrust_N = command.thrust_N;
    in.torque_Nm = command.torque_B_Nm.y();
    state = rk4Step(params, state, in, physics_dt_s);
  }
  run.final_state = state;
  return run;
}

}  // namespace slungsim::test
