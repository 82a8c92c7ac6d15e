#include "engine/SlungPayload.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {

void SlungPayload::validate(const PayloadParams& p) {
  if (!(p.mass_kg > 0)) throw std::invalid_argument("PayloadParams::mass_kg must be > 0");
  if (!(p.rod_length_m > 0)) throw std::invalid_argument("PayloadParams::rod_length_m must be > 0");
  if (!(p.rod_mass_kg >= 0)) throw std::invalid_argument("PayloadParams::rod_mass_kg must be >= 0");
  if (!(p.bob_radius_m >= 0))
    throw std::invalid_argument("PayloadParams::bob_radius_m must be >= 0");
  if (!(p.hinge_offset_m >= 0))
    throw std::invalid_argument("PayloadParams::hinge_offset_m must be >= 0");
  if (!(p.alpha_limit_rad > 0 && p.alpha_limit_rad <= M_PI)) {
    throw std::invalid_argument("PayloadParams::alpha_limit_rad must be in (0, pi]");
  }
  if (!(p.bearing_friction_Nm_s >= 0)) {
    throw std::invalid_argument("PayloadParams::bearing_friction_Nm_s must be >= 0");
  }
  if (p.kind == PayloadKind::Chain) {
    if (p.chain.empty() || static_cast<int>(p.chain.size()) > kMaxChainLinks) {
      throw std::invalid_argument("PayloadParams::chain: a chain needs 1.." +
                                  std::to_string(kMaxChainLinks) + " links, got " +
                                  std::to_string(p.chain.size()));
    }
    for (std::size_t i = 0; i < p.chain.size(); ++i) {
      const ChainLink& l = p.chain[i];
      const std::string at = "PayloadParams::chain[" + std::to_string(i) + "]";
      if (!(l.length_m > 0) || !std::isfinite(l.length_m)) {
        throw std::invalid_argument(at + ".length_m must be > 0");
      }
      if (!(l.end_mass_kg >= 0) || !(l.line_mass_kg >= 0)) {
        throw std::invalid_argument(at + ": masses must be >= 0");
      }
      const bool last = i + 1 == p.chain.size();
      if (!last && !(l.end_mass_kg + l.line_mass_kg > 0)) {
        throw std::invalid_argument(at +
                                    " has no mass (only the last link may: it carries the "
                                    "load)");
      }
    }
  }
  if (p.kind == PayloadKind::Cable) {
    const CableParams& c = p.cable;
    if (!(c.length_m > 0) || !std::isfinite(c.length_m)) {
      throw std::invalid_argument("CableParams::length_m must be > 0");
    }
    if (!(c.stiffness_EA_N >= 0) || !std::isfinite(c.stiffness_EA_N)) {
      throw std::invalid_argument("CableParams::stiffness_EA_N must be >= 0");
    }
    if (!(c.damping_ratio >= 0) || !std::isfinite(c.damping_ratio)) {
      throw std::invalid_argument("CableParams::damping_ratio must be >= 0");
    }
  }
}

PayloadMassProperties SlungPayload::link(double m, double mr, double l, double bob_radius_m) {
  PayloadMassProperties props;
  props.link_mass_kg = m + mr;
  props.com_distance_m = (m * l + mr * 0.5 * l) / (m + mr);
  const double lc = props.com_distance_m;
  const double bob = 0.4 * m * bob_radius_m * bob_radius_m;
  props.inertia_perp_kgm2 =
      bob + m * (l - lc) * (l - lc) + mr * l * l / 12.0 + mr * (0.5 * l - lc) * (0.5 * l - lc);
  props.inertia_axial_kgm2 = bob;
  props.length_m = l;
  return props;
}

PayloadMassProperties SlungPayload::massProperties(const PayloadParams& p) {
  validate(p);
  return link(p.mass_kg, p.rod_mass_kg, p.rod_length_m, p.bob_radius_m);
}

std::vector<PayloadMassProperties> SlungPayload::linkMassProperties(const PayloadParams& p) {
  validate(p);
  switch (p.kind) {
    case PayloadKind::Rod:
      return {massProperties(p)};
    case PayloadKind::Cable:
      return {link(p.mass_kg, 0.0, p.cable.length_m, p.bob_radius_m)};
    case PayloadKind::Chain:
      break;
  }
  std::vector<PayloadMassProperties> links;
  for (std::size_t i = 0; i < p.chain.size(); ++i) {
    const ChainLink& l = p.chain[i];
    const bool last = i + 1 == p.chain.size();
    links.push_back(last ? link(l.end_mass_kg + p.mass_kg, l.line_mass_kg, l.length_m,
                                0.0)  // the bob's inertia is added below, about its own centre
                         : link(l.end_mass_kg, l.line_mass_kg, l.length_m, 0.0));
  }
  if (p.bob_radius_m > 0) {
    PayloadMassProperties& last = links.back();
    const double bob = 0.4 * p.mass_kg * p.bob_radius_m * p.bob_radius_m;
    last.inertia_perp_kgm2 += bob;
    last.inertia_axial_kgm2 += bob;
  }
  return links;
}

}  // namespace slungsim
