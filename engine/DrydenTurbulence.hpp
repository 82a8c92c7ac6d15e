#pragma once
// Dryden turbulence (MIL-F-8785C, reproduced in MIL-HDBK-1797), low-altitude model, as forming
// filters driven by white noise and discretised exactly for any step (engine/AERO.md):
//   u:    H_u(s) = sigma_u sqrt(2 L_u/(pi V)) / (1 + T_u s),                 T_u = L_u / V
//   v, w: H(s)   = sigma sqrt(L/(pi V)) (1 + sqrt(3) T s) / (1 + T s)^2,     T = L / V
// i.e. R_u(tau) = sigma_u^2 exp(-tau/T_u) and R_v(tau) = sigma_v^2 (1 - tau/(2 T_v)) exp(-tau/T_v).
// The state starts from its stationary distribution at t0_s and moves only in advanceTo(t_s)
// (once per tick); velocity_W returns the current value at every point (frozen field at the
// vehicle: the 0.2 m rod is tiny next to L >= 3 m). Axes T = (u, v, w): u along the horizontal
// mean wind (world +x if calm), w = world +z, v = w x u; R_WT maps them to world.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>

#include "engine/AeroParams.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class DrydenTurbulence final : public WindField {
 public:
  /// sigma_m_s: (u, v, w) RMS [m/s], >= 0; scale_length_m: (L_u, L_v, L_w) [m], > 0;
  /// airspeed_m_s: V in L/V, floored at min_airspeed_m_s (> 0). Throws std::invalid_argument.
  DrydenTurbulence(const Eigen::Vector3d& sigma_m_s, const Eigen::Vector3d& scale_length_m,
                   double airspeed_m_s, double min_airspeed_m_s, const Eigen::Matrix3d& R_WT,
                   std::mt19937_64 rng, double t0_s = 0.0);
  /// From parameters: explicit sigma / L or the MIL low-altitude formulas; the axes and (if
  /// params.airspeed_m_s == 0) V come from the mean wind. Throws std::invalid_argument.
  DrydenTurbulence(const DrydenParams& params, const Eigen::Vector3d& mean_wind_W_m_s,
                   std::mt19937_64 rng, double t0_s = 0.0);

  Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const override;
  void advanceTo(double t_s) override;  ///< throws std::invalid_argument if t_s decreases
  std::string_view name() const override { return "dryden_turbulence"; }

  /// Sets V for L/V (e.g. the vehicle's live airspeed); floored at min_airspeed_m_s.
  void setAirspeed_m_s(double airspeed_m_s);
  double airspeed_m_s() const { return airspeed_m_s_; }  ///< effective (floored) V [m/s]
  const Eigen::Vector3d& sigma_m_s() const { return sigma_m_s_; }
  const Eigen::Vector3d& scaleLength_m() const { return scale_length_m_; }
  const Eigen::Matrix3d& R_WT() const { return R_WT_; }
  Eigen::Vector3d velocity_T_m_s() const;  ///< current (u, v, w) [m/s]
  double time_s() const { return t_s_; }

  /// Everything that moves: the random stream, the filter states, time and airspeed
  /// (engine/SimState.hpp). The discretisation cache is a function of these and the parameters.
  struct State {
    std::mt19937_64 rng;
    double spare_normal = 0.0;
    bool has_spare = false;
    double t_s = 0.0;
    double airspeed_m_s = 1.0;
    double z_u = 0.0;
    std::array<Eigen::Vector2d, 2> z_vw{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  };
  State state() const {
    return {rng_, spare_normal_, has_spare_, t_s_, airspeed_m_s_, z_u_, z_vw_};
  }
  void setState(const State& s) {
    rng_ = s.rng;
    spare_normal_ = s.spare_normal;
    has_spare_ = s.has_spare;
    t_s_ = s.t_s;
    airspeed_m_s_ = s.airspeed_m_s;
    z_u_ = s.z_u;
    z_vw_ = s.z_vw;
  }

  /// MIL-F-8785C / MIL-HDBK-1797 low altitude, h in ft clamped to [10, 1000]:
  /// L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2  -> (L_u, L_v, L_w) [m].
  static Eigen::Vector3d milLowAltitudeScaleLengths_m(double altitude_m);
  /// sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4 -> (u, v, w) [m/s].
  static Eigen::Vector3d milLowAltitudeSigmas_m_s(double altitude_m, double wind20ft_m_s);
  /// Turbulence axes for a mean wind (columns u, v, w in world).
  static Eigen::Matrix3d turbulenceAxes_W(const Eigen::Vector3d& mean_wind_W_m_s);

 private:
  double normal();  ///< standard normal (Box–Muller on the raw 64-bit stream: portable)
  void updateCoefficients(double dt_s);

  Eigen::Vector3d sigma_m_s_;
  Eigen::Vector3d scale_length_m_;
  double min_airspeed_m_s_;
  double airspeed_m_s_ = 1.0;
  Eigen::Matrix3d R_WT_;
  std::mt19937_64 rng_;
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
  double t_s_;

  // Normalised (unit-variance) filter states: u first order; v, w two states each.
  double z_u_ = 0.0;
  std::array<Eigen::Vector2d, 2> z_vw_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};

  // Exact discretisation for the cached step and airspeed.
  double cached_dt_s_ = -1.0;
  double cached_airspeed_m_s_ = -1.0;
  double phi_u_ = 0.0, noise_u_ = 0.0;
  std::array<Eigen::Matrix2d, 2> phi_vw_{};
  std::array<Eigen::Matrix2d, 2> chol_vw_{};
};

}  // namespace slungsim
