#include "engine/ShearProfile.hpp"

#include <cmath>
#include <stdexcept>

namespace slungsim {

ShearProfile::ShearProfile(std::shared_ptr<WindField> inner, const ShearParams& params)
    : inner_(std::move(inner)), params_(params) {
  if (!inner_) throw std::invalid_argument("ShearProfile: inner wind field must not be null");
  WindParams wind;
  wind.shear = params;
  wind.validate();
}

double ShearProfile::factor(double z_m) const {
  switch (params_.kind) {
    case ShearKind::None:
      return 1.0;
    case ShearKind::PowerLaw:
      return z_m > 0.0 ? std::pow(z_m / params_.reference_height_m, params_.exponent) : 0.0;
    case ShearKind::Logarithmic:
      return z_m > params_.roughness_length_m
                 ? std::log(z_m / params_.roughness_length_m) /
                       std::log(params_.reference_height_m / params_.roughness_length_m)
                 : 0.0;
  }
  return 1.0;
}

}  // namespace slungsim
