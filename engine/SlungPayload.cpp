#include "engine/SlungPayload.hpp"

#include <cmath>
#include <stdexcept>

namespace slungsim {

void SlungPayload::validate(const PayloadParams& p) {
  if (!(p.mass_kg > 0)) throw std::invalid_argument("payload.mass_kg must be > 0");
  if (!(p.rod_length_m > 0)) throw std::invalid_argument("payload.rod_length_m must be > 0");
  if (!(p.rod_mass_kg >= 0)) throw std::invalid_argument("payload.rod_mass_kg must be >= 0");
  if (!(p.bob_radius_m >= 0)) throw std::invalid_argument("payload.bob_radius_m must be >= 0");
  if (!(p.hinge_offset_m >= 0)) throw std::invalid_argument("payload.hinge_offset_m must be >= 0");
  if (!(p.alpha_limit_rad > 0 && p.alpha_limit_rad <= M_PI)) {
    throw std::invalid_argument("payload.alpha_limit.angle_rad must be in (0, pi]");
  }
  if (!(p.bearing_friction_Nm_s >= 0)) {
    throw std::invalid_argument("payload.bearing_friction_Nm_s must be >= 0");
  }
}

PayloadMassProperties SlungPayload::massProperties(const PayloadParams& p) {
  validate(p);
  const double m = p.mass_kg, mr = p.rod_mass_kg, l = p.rod_length_m;
  PayloadMassProperties props;
  props.link_mass_kg = m + mr;
  props.com_distance_m = (m * l + mr * 0.5 * l) / (m + mr);
  const double lc = props.com_distance_m;
  const double bob = 0.4 * m * p.bob_radius_m * p.bob_radius_m;
  props.inertia_perp_kgm2 =
      bob + m * (l - lc) * (l - lc) + mr * l * l / 12.0 + mr * (0.5 * l - lc) * (0.5 * l - lc);
  props.inertia_axial_kgm2 = bob;
  return props;
}

}  // namespace slungsim
