#include "engine/ConstantWind.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/AeroParams.hpp"

namespace slungsim {

ConstantWind ConstantWind::fromSpeedAndAzimuth(double speed_m_s, double from_azimuth_deg) {
  if (!std::isfinite(speed_m_s) || speed_m_s < 0.0) {
    throw std::invalid_argument("wind.mean.speed_m_s must be >= 0");
  }
  if (!std::isfinite(from_azimuth_deg)) {
    throw std::invalid_argument("wind.mean.from_azimuth_deg must be finite");
  }
  MeanWindParams params;
  params.speed_m_s = speed_m_s;
  params.from_azimuth_deg = from_azimuth_deg;
  return ConstantWind(params.resolvedVelocity_W_m_s());
}

}  // namespace slungsim
