#pragma once
// Telemetry: an in-memory recorder of logged SimSamples and the CSV row format. A run that must
// keep bounded memory streams rows through TelemetryCsvWriter instead of keeping them.
// Columns (SI units, radians, MODEL.md conventions) are defined once in engine/TelemetrySchema.hpp
// (listed in the README); numbers are written in the shortest form that reads back to the same
// double, so a file is bit-for-bit reproducible.

#include <string>
#include <vector>

#include "engine/OutputFiles.hpp"
#include "engine/Params.hpp"
#include "engine/SimSample.hpp"
#include "engine/TelemetrySchema.hpp"

namespace slungsim {

/// One telemetry column of a run: its name in the CSV header, unit, one-line meaning (empty for
/// the later components of a vector) and group, as the schema states them
/// (engine/TelemetrySchema.hpp), and how to read it from a sample (`index`: which link for the
/// generated per-link columns, which vehicle for the vehicle block).
struct TelemetryColumn {
  std::string name;
  std::string unit;
  std::string meaning;
  double (*reader)(const SimSample& sample, int index);
  int index = 0;
  TelemetryGroup group = TelemetryGroup::Time;
  double value(const SimSample& sample) const { return reader(sample, index); }
};

/// The columns every run has, in file order: the rod's 47 (the paper's worlds log these only).
const std::vector<TelemetryColumn>& telemetryColumns();
/// The columns of a run with this payload, in file order (the CSV and Python's telemetry() both
/// use them): the 47 (the vehicle block expanded per vehicle, vehicleColumnName), then, for a
/// chain, each link's lower end link<i>_x/_y/_z (i = 1..N, the last is the load), and, for a
/// cable, its tension and the attachment-to-load distance. `vehicle_count` (>= 1, else
/// std::invalid_argument) is the length of SimSample::vehicles the rows will be read from.
std::vector<TelemetryColumn> telemetryColumns(const PayloadParams& payload, int vehicle_count = 1);

class Telemetry {
 public:
  explicit Telemetry(std::vector<TelemetryColumn> columns = telemetryColumns())
      : columns_(std::move(columns)) {}
  void record(const SimSample& sample) { samples_.push_back(sample); }
  const std::vector<SimSample>& samples() const { return samples_; }
  void reserve(std::size_t n) { samples_.reserve(n); }

  /// The base column names, in file order (telemetryColumns()).
  static const std::vector<std::string>& columns();
  /// The CSV text (header + one row per sample).
  std::string csv() const;
  /// Writes `path` atomically (temporary file in the same folder, then rename): a reader never
  /// sees a truncated file under the final name. Throws std::runtime_error on I/O failure.
  void writeCsv(const std::string& path) const;

 private:
  std::vector<TelemetryColumn> columns_;
  std::vector<SimSample> samples_;
};

/// The CSV header line (with its newline).
void appendCsvHeader(std::string& out,
                     const std::vector<TelemetryColumn>& columns = telemetryColumns());
/// One CSV row for `sample` (with its newline), in `columns` order.
void appendCsvRow(std::string& out, const SimSample& sample,
                  const std::vector<TelemetryColumn>& columns = telemetryColumns());
/// Shortest round-trip decimal text of a double ("nan"/"inf" for non-finite values).
std::string formatNumber(double value);
/// The same text appended to `out` (no string of its own: the CSV rows are built this way).
void appendNumber(std::string& out, double value);

}  // namespace slungsim
