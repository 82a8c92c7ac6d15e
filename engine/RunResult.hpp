#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace slungsim {

/// A failed run is data, not a crash.
/// ControllerError: the control law threw (e.g. an exception in a Python controller, or a value
/// that is not a command); the message says what, the telemetry up to then is kept.
/// Crashed: a body met the ground or another body faster than its limit (engine/Impacts.hpp);
/// the message names the bodies, the speed and the limit.
enum class RunStatus { Completed, Diverged, RodLimitHit, Interrupted, ControllerError, Crashed };

std::string_view toString(RunStatus status);
/// The inverse of toString; throws std::invalid_argument for any other text.
RunStatus runStatusFromString(std::string_view text);

struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;  ///< human-readable reason when not Completed
  double t_end_s = 0.0;
  std::int64_t ticks = 0;
  double wall_time_s = 0.0;
  /// Control updates at which the controller fell back to its fail-safe (Command::fail_safe),
  /// and the simulated time of the first one (NaN when there was none).
  std::int64_t controller_failsafe_count = 0;
  double first_failsafe_time_s = std::numeric_limits<double>::quiet_NaN();
  /// With the ground enabled: how often the vehicle touched down (first contact after none),
  /// when first, and the fastest touchdown speed along the ground normal (NaN: never).
  std::int64_t touchdown_count = 0;
  double first_touchdown_time_s = std::numeric_limits<double>::quiet_NaN();
  double max_touchdown_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  /// The same for the payload's links on the ground (the load's, and a chain's link ends; a
  /// link's first contact after none), and for the vehicle and the load meeting (their contact
  /// spheres coming to overlap), with their closing speed (engine/Impacts.hpp).
  std::int64_t load_touchdown_count = 0;
  double max_load_touchdown_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  std::int64_t vehicle_load_contact_count = 0;
  double max_vehicle_load_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  /// Kind cable, over every physics step: the largest tension and when, how often the line came
  /// taut after being slack (a snatch), and when it first was taut (NaN: never).
  double max_line_tension_N = 0.0;
  double max_line_tension_time_s = std::numeric_limits<double>::quiet_NaN();
  std::int64_t line_snatch_count = 0;
  double first_taut_time_s = std::numeric_limits<double>::quiet_NaN();
  double realTimeFactor() const { return wall_time_s > 0 ? t_end_s / wall_time_s : 0.0; }
};

}  // namespace slungsim
