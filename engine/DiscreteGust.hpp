#pragma once
// MIL-F-8785C discrete 1-cosine gust, uniform in space, as a function of time since onset
// tau = t - onset_s, with ramp time d (onset to peak):
//   RampHold:     V = V_m/2 (1 - cos(pi tau/d)) for 0 <= tau <= d, V_m after;
//   ReturnToZero: V = V_m/2 (1 - cos(pi tau/d)) for 0 <= tau <= 2d, 0 after;
// V = 0 before onset. V_m is the amplitude vector (world).

#include "engine/AeroParams.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class DiscreteGust final : public WindField {
 public:
  /// Throws std::invalid_argument if duration_s <= 0, onset_s < 0 or anything is not finite.
  DiscreteGust(GustShape shape, double onset_s, double duration_s,
               const Eigen::Vector3d& amplitude_W_m_s);
  /// From parameters (duration_s or length_m / reference_airspeed_m_s; validated).
  explicit DiscreteGust(const GustParams& params);

  Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const override;
  std::string_view name() const override { return "discrete_gust"; }

  /// The scalar profile in [0, 1] at time t_s.
  double profile(double t_s) const;
  double duration_s() const { return duration_s_; }

 private:
  GustShape shape_;
  double onset_s_;
  double duration_s_;
  Eigen::Vector3d amplitude_W_m_s_;
};

}  // namespace slungsim
