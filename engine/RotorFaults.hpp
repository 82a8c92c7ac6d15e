#pragma once
// Rotor faults (VehicleParams::faults): a rotor that fails at a given time, fully or to a share of
// its thrust. A fault acts on the plant only: from the first physics tick k whose time t_k = k dt
// (the time telemetry logs) is >= at_s, the rotor delivers thrust_fraction of the force its motor
// makes, and the same share of its reaction torque (both are proportional to the rotor force,
// engine/VehicleModel.hpp applyRotorForces). The controller is not told: the mixer keeps
// commanding the rotor, PlantModel is unchanged, telemetry's commanded forces stay the mixer's
// while its delivered forces (f1..f4) and rotor speeds are the faulted ones. A fault depends on
// the time alone, so it holds no state: SimState needs nothing to restore across it.

#include <string>
#include <vector>

#include "engine/Rotors.hpp"

namespace slungsim {

struct RotorFault {
  int rotor = 1;                 ///< 1..kRotorCount: the layout's numbering (telemetry f1..f4)
  double at_s = 0.0;             ///< when it takes effect [s], >= 0
  double thrust_fraction = 0.0;  ///< share of the motor's force still delivered, [0, 1]; 0 = dead
};

/// Throws std::invalid_argument naming the field (`VehicleParams::faults[i].rotor`, ...) for a
/// rotor outside 1..kRotorCount, an at_s that is negative or not finite, a thrust_fraction
/// outside [0, 1], or two faults of one rotor at the same at_s.
void validateRotorFaults(const std::vector<RotorFault>& faults);

/// `motor_N` (the motors' forces) as the rotors deliver them at t_s: a rotor with a fault in
/// effect is scaled by the thrust_fraction of its fault with the latest at_s <= t_s (a later
/// fault of the same rotor replaces an earlier one: a rotor can degrade in steps, or recover);
/// the others are returned unchanged, bit for bit.
RotorValues deliveredRotorForces_N(const RotorValues& motor_N,
                                   const std::vector<RotorFault>& faults, double t_s);

/// "rotor 2 at thrust fraction 0.5 since t = 3 s; ..." for the faults in effect at t_s (empty when
/// none is): appended to the message of a run that a fault may have ended.
std::string rotorFaultsInEffectText(const std::vector<RotorFault>& faults, double t_s);

}  // namespace slungsim
