#pragma once
// Steady, uniform wind.

#include "engine/WindField.hpp"

namespace slungsim {

class ConstantWind final : public WindField {
 public:
  explicit ConstantWind(const Eigen::Vector3d& velocity_W_m_s) : velocity_W_m_s_(velocity_W_m_s) {}
  /// Horizontal wind of speed_m_s blowing FROM from_azimuth_deg (0° = from +x, 90° = from +y):
  /// velocity = -speed (cos a, sin a, 0).
  static ConstantWind fromSpeedAndAzimuth(double speed_m_s, double from_azimuth_deg);

  Eigen::Vector3d velocity_W(double, const Eigen::Vector3d&) const override {
    return velocity_W_m_s_;
  }
  std::string_view name() const override { return "constant_wind"; }
  const Eigen::Vector3d& meanVelocity_W_m_s() const { return velocity_W_m_s_; }

 private:
  Eigen::Vector3d velocity_W_m_s_;
};

}  // namespace slungsim
