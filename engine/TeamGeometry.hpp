#pragma once
// Contacts between a team's bodies (issue 19, item 5): two vehicles (spheres of their
// collision_radius_m about the CoM), two lines (cylinders of line_radius_m about their segments)
// or a vehicle and another vehicle's line touching is a crash. Checked geometrically on the
// kinematics: the team's multibody has no colliders (engine/TeamModel.hpp).

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>

#include "engine/TeamModel.hpp"
#include "engine/TeamParams.hpp"

namespace slungsim {

/// The distance between the segments [p0, p1] and [q0, q1] (either may be a point).
double segmentDistance_m(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

enum class TeamContactKind { VehicleVehicle, LineLine, VehicleLine };

/// Bodies `a` and `b` touch: vehicles by index (VehicleVehicle), lines by index (LineLine), or
/// vehicle `a` and line `b` (VehicleLine).
struct TeamContact {
  TeamContactKind kind = TeamContactKind::VehicleVehicle;
  std::size_t a = 0, b = 0;
  double gap_m = 0.0;  ///< surface distance (<= 0: touching)
  /// "vehicles 0 and 1 touched", "lines 0 and 2 touched", "vehicle 1 touched line 2"
  std::string describe() const;
};

struct TeamClearance {
  /// The smallest surface distance between any two vehicles (infinity for one vehicle) [m].
  double min_vehicle_gap_m = 0.0;
  /// The first touching pair found, if any: vehicles first, then a vehicle and a line, then lines.
  std::optional<TeamContact> contact;
};

/// Lines whose payload attachments are closer than 2 line_radius_m meet there by design (a point
/// mass held by several lines): such a pair is checked over the halves at the vehicles only.
TeamClearance teamClearance(const TeamKinematics& k, const TeamBodyParams& params,
                            double line_radius_m);

}  // namespace slungsim
