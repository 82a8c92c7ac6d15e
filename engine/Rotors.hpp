#pragma once
// The rotor count of a layout. The testbed's vehicles are quadrotors: RotorParams::arms holds
// four arms, the mixer inverts the 4 x 4 effectiveness matrix exactly (engine/Mixer.hpp), and
// every per-rotor quantity is a RotorValues. Code that loops over rotors uses kRotorCount, and
// code that needs the vehicle's authority asks the layout (PlantModel's limits), never 4 * f_max.

#include <array>

namespace slungsim {

constexpr int kRotorCount = 4;
using RotorValues = std::array<double, kRotorCount>;  ///< one value per rotor, layout order

}  // namespace slungsim
