#include "engine/AeroParams.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + " " + what);
}

void requireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) fail(field, "must be finite");
}

void requireFinite(const std::string& field, const Eigen::Vector3d& value) {
  if (!value.allFinite()) fail(field, "must be finite");
}

void requireNonNegative(const std::string& field, double value) {
  requireFinite(field, value);
  if (value < 0.0) fail(field, "must be >= 0");
}

void requirePositive(const std::string& field, double value) {
  requireFinite(field, value);
  if (!(value > 0.0)) fail(field, "must be > 0");
}

void requireNonNegative(const std::string& field, const Eigen::Vector3d& value) {
  requireFinite(field, value);
  if ((value.array() < 0.0).any()) fail(field, "must have every component >= 0");
}

}  // namespace

Eigen::Vector3d MeanWindParams::resolvedVelocity_W_m_s() const {
  const double az_rad = from_azimuth_deg * std::numbers::pi / 180.0;
  // Blowing FROM (cos a, sin a, 0) means moving toward -(cos a, sin a, 0).
  return velocity_W_m_s + speed_m_s * Eigen::Vector3d(-std::cos(az_rad), -std::sin(az_rad), 0.0);
}

std::string_view toString(GustShape shape) {
  switch (shape) {
    case GustShape::RampHold:
      return "ramp_hold";
    case GustShape::ReturnToZero:
      return "return_to_zero";
  }
  return "?";
}

std::optional<GustShape> gustShapeFromString(std::string_view text) {
  if (text == "ramp_hold") return GustShape::RampHold;
  if (text == "return_to_zero") return GustShape::ReturnToZero;
  return std::nullopt;
}

std::string_view toString(ShearKind kind) {
  const std::string_view name = nameOf(kShearKindNames, kind);
  return name.empty() ? "?" : name;
}

std::optional<ShearKind> shearKindFromString(std::string_view text) {
  return valueNamed(kShearKindNames, text);
}

double GustParams::resolvedDuration_s() const {
  return duration_s > 0.0 ? duration_s : length_m / reference_airspeed_m_s;
}

void WindParams::validate() const {
  requireFinite("wind.mean.velocity_W_m_s", mean.velocity_W_m_s);
  requireNonNegative("wind.mean.speed_m_s", mean.speed_m_s);
  requireFinite("wind.mean.from_azimuth_deg", mean.from_azimuth_deg);
  if (mean.speed_m_s > 0.0 && !mean.velocity_W_m_s.isZero(0.0)) {
    fail("wind.mean.speed_m_s",
         "and wind.mean.velocity_W_m_s are exclusive: give the vector or speed and azimuth");
  }

  for (std::size_t i = 0; i < gusts.size(); ++i) {
    const GustParams& g = gusts[i];
    const std::string prefix = "wind.gusts[" + std::to_string(i) + "].";
    requireNonNegative(prefix + "onset_s", g.onset_s);
    requireNonNegative(prefix + "duration_s", g.duration_s);
    requireNonNegative(prefix + "length_m", g.length_m);
    requireFinite(prefix + "amplitude_W_m_s", g.amplitude_W_m_s);
    if (g.duration_s > 0.0 && g.length_m > 0.0) {
      fail(prefix + "duration_s", "and " + prefix + "length_m are exclusive: give one");
    }
    if (g.length_m > 0.0) {
      requirePositive(prefix + "reference_airspeed_m_s", g.reference_airspeed_m_s);
    } else if (!(g.duration_s > 0.0)) {
      fail(prefix + "duration_s", "must be > 0 (or give " + prefix + "length_m > 0)");
    }
  }

  const DrydenParams& d = turbulence;
  requireNonNegative("wind.turbulence.wind20ft_m_s", d.wind20ft_m_s);
  requireNonNegative("wind.turbulence.altitude_m", d.altitude_m);
  requireNonNegative("wind.turbulence.sigma_m_s", d.sigma_m_s);
  requireNonNegative("wind.turbulence.scale_length_m", d.scale_length_m);
  requireNonNegative("wind.turbulence.airspeed_m_s", d.airspeed_m_s);
  requirePositive("wind.turbulence.min_airspeed_m_s", d.min_airspeed_m_s);
  if (!d.scale_length_m.isZero(0.0) && !(d.scale_length_m.array() > 0.0).all()) {
    fail("wind.turbulence.scale_length_m", "must be all zero (MIL formulas) or all > 0");
  }
  if (d.wind20ft_m_s > 0.0 && (d.sigma_m_s.array() > 0.0).any()) {
    fail("wind.turbulence.wind20ft_m_s",
         "and wind.turbulence.sigma_m_s are exclusive: give W20 or explicit intensities");
  }

  switch (shear.kind) {
    case ShearKind::None:
      break;
    case ShearKind::PowerLaw:
      requireNonNegative("wind.shear.exponent", shear.exponent);
      requirePositive("wind.shear.reference_height_m", shear.reference_height_m);
      break;
    case ShearKind::Logarithmic:
      requirePositive("wind.shear.reference_height_m", shear.reference_height_m);
      requirePositive("wind.shear.roughness_length_m", shear.roughness_length_m);
      if (!(shear.roughness_length_m < shear.reference_height_m)) {
        fail("wind.shear.roughness_length_m", "must be < wind.shear.reference_height_m");
      }
      break;
  }
}

void DragParams::validate() const {
  requirePositive("drag.air_density_kg_m3", air_density_kg_m3);
  requireNonNegative("drag.vehicle_cd_area_B_m2", vehicle_cd_area_B_m2);
  requireNonNegative("drag.mass_cd", mass_cd);
  requireNonNegative("drag.mass_diameter_m", mass_diameter_m);
  requireNonNegative("drag.rod_cd", rod_cd);
  requireNonNegative("drag.rod_diameter_m", rod_diameter_m);
  requireNonNegative("drag.rotor_drag_coefficients_B_N_s_m", rotor_drag_coefficients_B_N_s_m);
}

}  // namespace slungsim
