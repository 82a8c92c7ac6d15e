#pragma once
// A force field is a small object applied every tick to the bodies it acts on (wind drag, rotor
// drag, ...). It sees plain kinematics, never Bullet, and returns forces at world points; the
// Simulation applies them to the right Bullet body (so an off-centre force gives its moment).

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "engine/SimSample.hpp"

namespace slungsim {

/// A force on one body of the body table (engine/SimSample.hpp BodyId: vehicleBody(i) or
/// linkBody(i)).
struct PointForce {
  BodyId body = vehicleBody(0);
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  ///< application point [m]
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< [N]
};

/// What fields produce in one tick: forces to apply and quantities to report.
struct ForceAccumulator {
  std::vector<PointForce> forces;
  AeroSample aero;
  void clear() {
    forces.clear();
    aero.clear();
  }
};

class ForceField {
 public:
  virtual ~ForceField() = default;
  /// Adds this field's forces (and its telemetry contribution) for time t_s.
  virtual void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace slungsim
