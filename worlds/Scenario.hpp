#pragma once
// A scenario: every parameter of one run, as plain validated structs (worlds/README.md documents
// the YAML schema that fills it).

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/ControllerRegistry.hpp"
#include "engine/AeroParams.hpp"
#include "engine/EnumNames.hpp"
#include "engine/Simulation.hpp"
#include "worlds/WaypointReference.hpp"

namespace slungsim {

struct ControllerChoice {
  std::string name = "sliding-mode";
  std::string preset;  ///< empty = defaults
  GainValues gains;    ///< explicit gains (validated against the registry entry)
};

struct ReferenceSpec {
  enum class Kind { Setpoint, ConstantVelocity, SawtoothVelocity, Waypoints };
  Kind kind = Kind::Setpoint;
  Eigen::Vector3d position_W_m{2.0, 0.0, 5.0};  ///< setpoint, or start of the moving reference
  double yaw_rad = 0.0;
  // constant-velocity
  Eigen::Vector3d velocity_W_m_s{1.0, 0.0, 0.0};
  double start_s = 0.0;
  double duration_s = std::numeric_limits<double>::infinity();
  // sawtooth-velocity
  Eigen::Vector3d direction_W{1.0, 0.0, 0.0};
  double v_max_m_s = 8.0;
  double ramp_s = 5.0;
  double hold_s = 10.0;
  int cycles = 1;
  // waypoints: times strictly increasing, the first >= 0; at least one when the kind is waypoints
  std::vector<Waypoint> waypoints;  ///< an omitted yaw is filled in (the previous waypoint's)
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_path;             ///< file it was loaded from (empty if built in code)
  std::vector<std::string> overrides;  ///< the --set key=value texts applied, in order
  SimulationSetup setup;  ///< incl. setup.aero: wind and drag (off by default, as in the paper)
  ControllerChoice controller;
  ReferenceSpec reference;
};

/// The reference kinds' names (reference.kind), one table for the loader, the writer and toString.
inline constexpr EnumNames<ReferenceSpec::Kind, 4> kReferenceKindNames = {{
    {ReferenceSpec::Kind::Setpoint, "setpoint"},
    {ReferenceSpec::Kind::ConstantVelocity, "constant-velocity"},
    {ReferenceSpec::Kind::SawtoothVelocity, "sawtooth-velocity"},
    {ReferenceSpec::Kind::Waypoints, "waypoints"},
}};
std::string_view toString(ReferenceSpec::Kind kind);
std::shared_ptr<const ReferenceTrajectory> makeReference(const ReferenceSpec& spec);

}  // namespace slungsim
