#pragma once
// How the payload is represented in the multibody, link by link (top to bottom). A link is a
// straight segment with a point mass at its lower end and a uniform line mass along it; its mass
// is their sum, its centre of mass lies at l_c = (m_e l + m_l l/2)/(m_e + m_l) below its joint,
// and its inertia about that centre is the parallel-axis sum (plus, for the load, the bob's
// solid-sphere 2/5 m r^2). The rod is one link whose end mass is the load and whose line mass is
// the rod's: with m_r = 0 and r = 0 (the defaults) exactly the paper's point mass on a massless
// rod. A chain is N such links, the load added to the last one's end mass; a cable is one
// massless line, the load at its end.

#include <vector>

#include "engine/Params.hpp"

namespace slungsim {

struct PayloadMassProperties {
  double link_mass_kg = 0.0;        ///< m_e + m_l
  double com_distance_m = 0.0;      ///< joint to link centre of mass, l_c
  double inertia_perp_kgm2 = 0.0;   ///< about the link CoM, perpendicular to the link
  double inertia_axial_kgm2 = 0.0;  ///< about the link axis
  double length_m = 0.0;            ///< joint to lower end
};

class SlungPayload {
 public:
  /// Throws std::invalid_argument naming the field if the parameters are not physical.
  static void validate(const PayloadParams& payload);
  /// The rod's one link (kind rod), as the engine has always built it.
  static PayloadMassProperties massProperties(const PayloadParams& payload);
  /// Every link of the payload, top to bottom (rod: one; chain: N, the load in the last; cable:
  /// one line whose mass is the load's, at its end).
  static std::vector<PayloadMassProperties> linkMassProperties(const PayloadParams& payload);
  /// One link from its end mass, line mass, length and (for the load) bob radius.
  static PayloadMassProperties link(double end_mass_kg, double line_mass_kg, double length_m,
                                    double bob_radius_m);
  /// Most links a chain may have (the cost grows linearly; README, Performance).
  static constexpr int kMaxChainLinks = 200;
  /// The cable's load never comes closer to the attachment than this fraction of the length
  /// (the slider's polar coordinates are singular at the attachment).
  static constexpr double kCableMinDistanceFraction = 1e-3;
};

}  // namespace slungsim
