#include "engine/RotorFaults.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slungsim {
namespace {

/// Index of the fault in effect on each rotor at t_s (-1: none).
std::array<int, kRotorCount> faultsInEffect(const std::vector<RotorFault>& faults, double t_s) {
  std::array<int, kRotorCount> in_effect;
  in_effect.fill(-1);
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const RotorFault& f = faults[i];
    if (!(f.at_s <= t_s)) continue;
    int& current = in_effect[static_cast<std::size_t>(f.rotor - 1)];
    if (current < 0 || faults[static_cast<std::size_t>(current)].at_s < f.at_s) {
      current = static_cast<int>(i);
    }
  }
  return in_effect;
}

}  // namespace

void validateRotorFaults(const std::vector<RotorFault>& faults) {
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const RotorFault& f = faults[i];
    const std::string field = "VehicleParams::faults[" + std::to_string(i) + "].";
    if (f.rotor < 1 || f.rotor > kRotorCount) {
      throw std::invalid_argument(field + "rotor must be in 1.." + std::to_string(kRotorCount) +
                                  ", got " + std::to_string(f.rotor));
    }
    if (!std::isfinite(f.at_s) || f.at_s < 0) {
      throw std::invalid_argument(field + "at_s must be finite and >= 0");
    }
    if (!(f.thrust_fraction >= 0 && f.thrust_fraction <= 1)) {
      throw std::invalid_argument(field + "thrust_fraction must be in [0, 1]");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (faults[j].rotor == f.rotor && faults[j].at_s == f.at_s) {
        throw std::invalid_argument(field + "at_s: faults[" + std::to_string(j) +
                                    "] already fails rotor " + std::to_string(f.rotor) +
                                    " at the same time");
      }
    }
  }
}

RotorValues deliveredRotorForces_N(const RotorValues& motor_N,
                                   const std::vector<RotorFault>& faults, double t_s) {
  if (faults.empty()) return motor_N;
  const std::array<int, kRotorCount> in_effect = faultsInEffect(faults, t_s);
  RotorValues delivered = motor_N;
  for (int r = 0; r < kRotorCount; ++r) {
    if (in_effect[r] >= 0) {
      delivered[r] *= faults[static_cast<std::size_t>(in_effect[r])].thrust_fraction;
    }
  }
  return delivered;
}

std::string rotorFaultsInEffectText(const std::vector<RotorFault>& faults, double t_s) {
  std::ostringstream text;
  const std::array<int, kRotorCount> in_effect = faultsInEffect(faults, t_s);
  for (int r = 0; r < kRotorCount; ++r) {
    if (in_effect[r] < 0) continue;
    const RotorFault& f = faults[static_cast<std::size_t>(in_effect[r])];
    if (text.tellp() > 0) text << "; ";
    text << "rotor " << f.rotor << " at thrust fraction " << f.thrust_fraction
         << " since t = " << f.at_s << " s";
  }
  return text.str();
}

}  // namespace slungsim
