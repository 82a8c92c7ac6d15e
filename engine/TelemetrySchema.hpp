#pragma once
// The one definition of telemetry.csv's columns: name, unit, group and one-line meaning, in file
// order. engine/Telemetry.cpp attaches a reader to each (the CSV and Python's telemetry()),
// engine/TelemetryReader checks headers against it, the plots (figures/) take their groups,
// units and names from it and the replay (render/FlightLog) finds its columns by it.
//
// Code outside this file names a column through telemetryColumnName("pitch"): a consteval
// lookup, so a misspelt name does not compile (tests/engine/TelemetrySchemaMisspelt.cxx is built
// by a ctest that must fail). Generated columns have their own functions: linkColumnName() for a
// chain's link<i>_x/_y/_z, vehicleColumnName() for the vehicle block.
//
// The vehicle block: 37 of the 47 base columns describe one vehicle (per_vehicle). The columns
// of a run are produced per vehicle index by vehicleColumnName(name, vehicle, vehicle_count):
// with one vehicle the bare name (today's files, byte for byte), with several "vehicle<i>_NAME"
// (i = 1..N), so a team run's header is the same table repeated per index, as link<i>_* is.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "engine/EnumNames.hpp"

namespace slungsim {

/// What a column describes; plots group panels by it.
enum class TelemetryGroup {
  Time,
  Position,
  Velocity,
  Attitude,
  Rates,
  Swing,       ///< alpha, beta
  SwingRates,  ///< alpha_dot, beta_dot
  Hinge,       ///< the hinge joint angle
  Command,
  Rotors,
  Reference,
  Load,  ///< the slung mass's position
  Wind,  ///< air velocity at the vehicle
  WindAtLoad,
  Drag,
  Links,  ///< a chain's link ends
  Cable,
};

inline constexpr EnumNames<TelemetryGroup, 17> kTelemetryGroupNames = {{
    {TelemetryGroup::Time, "time"},
    {TelemetryGroup::Position, "position"},
    {TelemetryGroup::Velocity, "velocity"},
    {TelemetryGroup::Attitude, "attitude"},
    {TelemetryGroup::Rates, "rates"},
    {TelemetryGroup::Swing, "swing"},
    {TelemetryGroup::SwingRates, "swing_rates"},
    {TelemetryGroup::Hinge, "hinge"},
    {TelemetryGroup::Command, "command"},
    {TelemetryGroup::Rotors, "rotors"},
    {TelemetryGroup::Reference, "reference"},
    {TelemetryGroup::Load, "load"},
    {TelemetryGroup::Wind, "wind"},
    {TelemetryGroup::WindAtLoad, "wind_at_load"},
    {TelemetryGroup::Drag, "drag"},
    {TelemetryGroup::Links, "links"},
    {TelemetryGroup::Cable, "cable"},
}};

/// One column as the schema states it (without its reader, see engine/Telemetry.hpp).
struct TelemetryColumnSpec {
  std::string_view name;
  std::string_view unit;
  TelemetryGroup group;
  bool per_vehicle;          ///< part of the vehicle block (vehicleColumnName)
  std::string_view meaning;  ///< empty for the later components of a vector
};

namespace telemetry_schema {
using G = TelemetryGroup;
inline constexpr bool V = true;   // per vehicle
inline constexpr bool S = false;  // shared (time, the load, the link ends, the cable)
}  // namespace telemetry_schema

/// The columns every run has, in file order (the rod's 47: the paper's worlds log these only).
inline constexpr std::array<TelemetryColumnSpec, 47> kBaseTelemetryColumns = [] {
  using namespace telemetry_schema;
  return std::array<TelemetryColumnSpec, 47>{{
      {"t", "s", G::Time, S, "time"},
      {"x", "m", G::Position, V, "vehicle CoM position, world"},
      {"y", "m", G::Position, V, ""},
      {"z", "m", G::Position, V, ""},
      {"vx", "m/s", G::Velocity, V, "vehicle CoM velocity, world"},
      {"vy", "m/s", G::Velocity, V, ""},
      {"vz", "m/s", G::Velocity, V, ""},
      {"roll", "rad", G::Attitude, V, "ZYX Euler angles"},
      {"pitch", "rad", G::Attitude, V, ""},
      {"yaw", "rad", G::Attitude, V, ""},
      {"p", "rad/s", G::Rates, V, "body rates"},
      {"q", "rad/s", G::Rates, V, ""},
      {"r", "rad/s", G::Rates, V, ""},
      {"alpha", "rad", G::Swing, V, "rod angle from the down-vertical in world x-z, + toward +x"},
      {"alpha_dot", "rad/s", G::SwingRates, V, ""},
      {"beta", "rad", G::Swing, V, "rod angle from the down-vertical in world y-z, + toward +y"},
      {"beta_dot", "rad/s", G::SwingRates, V, ""},
      {"hinge_alpha", "rad", G::Hinge, V, "hinge joint angle relative to the body"},
      {"thrust", "N", G::Command, V, "held command (after input noise)"},
      {"tau_roll", "N m", G::Command, V, ""},
      {"tau_pitch", "N m", G::Command, V, ""},
      {"tau_yaw", "N m", G::Command, V, ""},
      {"f1", "N", G::Rotors, V, "delivered rotor forces (after limits, motor lag, rotor faults)"},
      {"f2", "N", G::Rotors, V, ""},
      {"f3", "N", G::Rotors, V, ""},
      {"f4", "N", G::Rotors, V, ""},
      {"x_ref", "m", G::Reference, V, "reference position"},
      {"y_ref", "m", G::Reference, V, ""},
      {"z_ref", "m", G::Reference, V, ""},
      {"vx_ref", "m/s", G::Reference, V, "reference velocity"},
      {"vy_ref", "m/s", G::Reference, V, ""},
      {"vz_ref", "m/s", G::Reference, V, ""},
      {"mass_x", "m", G::Load, S, "slung-mass position"},
      {"mass_y", "m", G::Load, S, ""},
      {"mass_z", "m", G::Load, S, ""},
      {"wind_x", "m/s", G::Wind, V, "air velocity at the vehicle"},
      {"wind_y", "m/s", G::Wind, V, ""},
      {"wind_z", "m/s", G::Wind, V, ""},
      {"wind_mass_x", "m/s", G::WindAtLoad, S, "air velocity at the mass"},
      {"wind_mass_y", "m/s", G::WindAtLoad, S, ""},
      {"wind_mass_z", "m/s", G::WindAtLoad, S, ""},
      {"drag_vehicle_x", "N", G::Drag, V, "aerodynamic force on the vehicle"},
      {"drag_vehicle_y", "N", G::Drag, V, ""},
      {"drag_vehicle_z", "N", G::Drag, V, ""},
      {"drag_mass_x", "N", G::Drag, S, "aerodynamic force on the mass"},
      {"drag_mass_y", "N", G::Drag, S, ""},
      {"drag_mass_z", "N", G::Drag, S, ""},
  }};
}();

/// A cable run's two extra columns, after the base ones.
inline constexpr std::array<TelemetryColumnSpec, 2> kCableTelemetryColumns = {{
    {"tension", "N", TelemetryGroup::Cable, false,
     "the cable's pull at the attachment (0 when slack)"},
    {"cable_distance", "m", TelemetryGroup::Cable, false,
     "attachment to load (the length when taut)"},
}};

/// A chain link's end columns are "link<i>" + one of these (i = 1..N, the last is the load).
inline constexpr std::string_view kLinkColumnPrefix = "link";
inline constexpr std::array<std::string_view, 3> kLinkColumnAxes = {"_x", "_y", "_z"};
inline constexpr std::string_view kLinkColumnUnit = "m";

/// True if `name` is a column of the fixed tables (base or cable).
constexpr bool isTelemetryColumnName(std::string_view name) {
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) {
    if (c.name == name) return true;
  }
  for (const TelemetryColumnSpec& c : kCableTelemetryColumns) {
    if (c.name == name) return true;
  }
  return false;
}

/// A column's name, checked at compile time: telemetryColumnName("pich") does not compile.
consteval std::string_view telemetryColumnName(std::string_view name) {
  if (!isTelemetryColumnName(name)) {
    throw "not a telemetry column (engine/TelemetrySchema.hpp)";  // a compile error
  }
  return name;
}

/// The spec of a fixed column (base or cable), or nullptr.
const TelemetryColumnSpec* findTelemetryColumn(std::string_view name);

/// Chain link `link` (1-based) end column along `axis` (0, 1, 2: x, y, z): "link3_y".
std::string linkColumnName(int link, int axis);
/// The chain link index of "link<i>_x|_y|_z" (i >= 1, no leading zero), or 0 for any other name.
int linkColumnIndex(std::string_view name);

/// The name of per-vehicle column `name` for vehicle `vehicle` (0-based) of `vehicle_count`: the
/// bare name for one vehicle, else "vehicle<vehicle + 1>_" + name.
std::string vehicleColumnName(std::string_view name, int vehicle, int vehicle_count);

}  // namespace slungsim
