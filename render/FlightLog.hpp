#pragma once
// A finished run read back for rendering (`slungsim render --from DIR`): DIR/summary.json (names,
// log rate, duration and its "scene" block: geometry, rotor constants) and DIR/telemetry.csv,
// whose rows become SimSamples again: pose from x,y,z and the ZYX angles roll,pitch,yaw; the
// hinge from the pose and the hinge offset; the mass from mass_x..z; rotor speeds from f1..f4
// (spin * sqrt(f / k)); wind at the vehicle; the reference; a chain's links from link<i>_x..z
// and a cable's tension (scene.payload_kind; a summary without it is a rod's). Everything is
// checked when the log is opened — one streaming pass over every row through the one telemetry
// reader (engine/TelemetryReader.hpp: the column table, every cell, time strictly increasing,
// the rows reaching the summary's simulated_time_s) — so a bad file is reported before anything
// is rendered or written; the rows are then streamed again for rendering (memory does not grow
// with the length of the run). A diverged run's final rows that hold NaN/Inf are left out: the
// samples are the finite rows before them.

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/SimSample.hpp"
#include "engine/TelemetryReader.hpp"
#include "render/SceneBlock.hpp"  // FlightLogError
#include "render/SceneInfo.hpp"

namespace slungsim {

class FlightLog {
 public:
  /// Opens and checks DIR. Throws FlightLogError.
  explicit FlightLog(const std::string& run_dir);

  /// Names, geometry, the reference path (sampled as the live renderer samples it: 20 per
  /// second of the requested duration, interpolated between rows) and the flight's extent.
  const SceneInfo& scene() const { return scene_; }
  double logRate_hz() const { return log_rate_hz_; }
  /// The rows the samples come from: all of them, or a diverged run's rows before its NaN/Inf.
  std::int64_t rows() const { return rows_; }
  /// The diverged run's final rows holding NaN/Inf, left out (0 for any other run), and the
  /// time of the first of them.
  std::int64_t nonFiniteRows() const { return non_finite_rows_; }
  double nonFiniteFrom_s() const { return non_finite_from_s_; }
  const std::string& dir() const { return dir_; }
  const std::string& status() const { return status_; }

  /// Streams the rows as samples: f(row index, sample); f returns false to stop early.
  void forEachSample(const std::function<bool(std::int64_t, const SimSample&)>& f) const;

 private:
  void readSummary();
  void scanTelemetry();

  std::string dir_, summary_path_, telemetry_path_;
  SceneInfo scene_;
  double log_rate_hz_ = 0.0, duration_s_ = 0.0;
  double thrust_coefficient_N_s2_ = 0.0;
  std::array<int, 4> spin_{};
  std::string status_;
  std::optional<TelemetryRunFacts> facts_;
  std::int64_t rows_ = 0, non_finite_rows_ = 0;
  double non_finite_from_s_ = 0.0;
};

}  // namespace slungsim
