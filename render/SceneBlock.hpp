#pragma once
// The one way a SceneInfo is built: from the "scene" block of a summary.json
// (worlds/SceneSummary.hpp writes it). `render --from DIR` reads it from DIR/summary.json; a live
// render (render/scenario/ScenarioScene.hpp) builds the same block from its Scenario in memory and
// reads it here, so what a live run and its replay draw comes from the same fields. The reference
// path is the caller's: the live renderer samples the reference, a replay the telemetry's rows.

#include <array>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "render/SceneInfo.hpp"

namespace slungsim {

/// A run folder that cannot be replayed: missing folder or file, a JSON error, a missing key or
/// column, a bad number, a truncated row, rows that disagree with the summary. The message names
/// the file (and line and column).
class FlightLogError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A summary's scene with what a replay also needs to spin the rotors.
struct SceneBlock {
  SceneInfo scene;  ///< everything but reference_path_W and the flight extent
  double thrust_coefficient_N_s2 = 0.0;
  std::array<int, 4> spin{};  ///< rotor spin directions (+1 / -1)
};

/// summary[name], or a FlightLogError naming `file` and the key `path` + `name`.
const nlohmann::ordered_json& summaryKey(const nlohmann::ordered_json& j, const std::string& path,
                                         const std::string& name, const std::string& file);
/// summary[name] as a finite number, or a FlightLogError naming the file and the key.
double summaryNumber(const nlohmann::ordered_json& j, const std::string& path,
                     const std::string& name, const std::string& file);

/// Reads "scenario" and the "scene" block (and the legacy "ground" block) of `summary`; `file`
/// names it in messages. Throws FlightLogError naming the file and the key.
SceneBlock sceneFromSummary(const nlohmann::ordered_json& summary, const std::string& file);

}  // namespace slungsim
