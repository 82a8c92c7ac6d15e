#include "engine/DiscreteGust.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {

namespace {
GustParams checked(const GustParams& params) {
  WindParams wind;
  wind.gusts.push_back(params);
  wind.validate();
  return params;
}
}  // namespace

DiscreteGust::DiscreteGust(GustShape shape, double onset_s, double duration_s,
                           const Eigen::Vector3d& amplitude_W_m_s)
    : shape_(shape), onset_s_(onset_s), duration_s_(duration_s), amplitude_W_m_s_(amplitude_W_m_s) {
  if (!std::isfinite(onset_s) || onset_s < 0.0) {
    throw std::invalid_argument("gust onset_s must be >= 0");
  }
  if (!std::isfinite(duration_s) || !(duration_s > 0.0)) {
    throw std::invalid_argument("gust duration_s must be > 0");
  }
  if (!amplitude_W_m_s.allFinite()) {
    throw std::invalid_argument("gust amplitude_W_m_s must be finite");
  }
}

DiscreteGust::DiscreteGust(const GustParams& params)
    : DiscreteGust(checked(params).shape, params.onset_s, params.resolvedDuration_s(),
                   params.amplitude_W_m_s) {}

double DiscreteGust::profile(double t_s) const {
  const double tau = t_s - onset_s_;
  if (tau < 0.0) return 0.0;
  const double end = shape_ == GustShape::RampHold ? duration_s_ : 2.0 * duration_s_;
  if (tau > end) return shape_ == GustShape::RampHold ? 1.0 : 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * tau / duration_s_));
}

Eigen::Vector3d DiscreteGust::velocity_W(double t_s, const Eigen::Vector3d&) const {
  return profile(t_s) * amplitude_W_m_s_;
}

}  // namespace slungsim
