#pragma once
// How the rod-and-mass is represented in the multibody: ONE rigid link on the hinge, whose mass
// is the point mass m plus the rod mass m_r (uniform, thin), whose centre of mass lies on the rod
// at l_c = (m l + m_r l/2)/(m + m_r) from the hinge, and whose inertia about that centre is the
// bob's solid-sphere inertia 2/5 m r^2 plus the parallel-axis terms of bob and rod. With
// m_r = 0 and r = 0 (the defaults) this is exactly the paper's point mass on a massless rod.

#include "engine/Params.hpp"

namespace slungsim {

struct PayloadMassProperties {
  double link_mass_kg = 0.0;        ///< m + m_r
  double com_distance_m = 0.0;      ///< hinge to link centre of mass, l_c
  double inertia_perp_kgm2 = 0.0;   ///< about the link CoM, perpendicular to the rod
  double inertia_axial_kgm2 = 0.0;  ///< about the rod axis
};

class SlungPayload {
 public:
  /// Throws std::invalid_argument naming the field if the parameters are not physical.
  static PayloadMassProperties massProperties(const PayloadParams& payload);
  static void validate(const PayloadParams& payload);
};

}  // namespace slungsim
