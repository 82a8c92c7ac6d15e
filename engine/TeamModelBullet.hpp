#pragma once
// Private to engine/TeamModel*.cpp (with engine/VehicleModel*.cpp the only files that see
// Bullet): the Bullet objects behind TeamModel's pimpl, the conversions and the branch's link
// numbering (engine/TeamModel.hpp).

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/MultibodyCoordinates.hpp"
#include "engine/TeamModel.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "slungsim needs Bullet in double precision");

namespace slungsim {
namespace team_bullet {

using multibody::toBt;
using multibody::toEigen;
/// A spherical joint's position (x, y, z, w) as a rotation matrix.
inline Eigen::Matrix3d rotationOf(const btScalar* xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).toRotationMatrix();
}
inline int directionLink(std::size_t line) {
  return 3 * static_cast<int>(line);
}
inline int lineEndLink(std::size_t line) {
  return 3 * static_cast<int>(line) + 1;
}
inline int vehicleLink(std::size_t line) {
  return 3 * static_cast<int>(line) + 2;
}
constexpr double kTautTolerance = 1e-9;  // relative to the length

}  // namespace team_bullet

struct TeamModel::Bullet {
  std::unique_ptr<btMultiBody> body;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  btVector3 gravity;
  std::vector<double> tension_N;  ///< per line, over the last step
  // the line limits' scratch: per row, the unit impulse's response of every velocity, and the
  // rows' coordinates, bounds and states (sized once: no allocation per step)
  std::vector<btScalar> unit, response;
  std::vector<int> dof, at;
  std::vector<double> lo, hi;
  std::vector<std::size_t> active;
};

}  // namespace slungsim
