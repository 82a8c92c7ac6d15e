#pragma once
// Telemetry: an in-memory recorder of logged SimSamples and the CSV row format. A run that must
// keep bounded memory streams rows through TelemetryCsvWriter instead of keeping them.
// Columns (SI units, radians, MODEL.md conventions) are listed in telemetryColumns() and in the
// README; numbers are written in the shortest form that reads back to the same double, so a
// file is bit-for-bit reproducible.

#include <string>
#include <vector>

#include "engine/OutputFiles.hpp"
#include "engine/SimSample.hpp"

namespace slungsim {

/// One telemetry column: its name in the CSV header, its unit, a one-line meaning (empty for the
/// later components of a vector) and how to read it from a sample.
struct TelemetryColumn {
  const char* name;
  const char* unit;
  const char* meaning;
  double (*value)(const SimSample& sample);
};

/// Every column, in file order (the CSV and Python's telemetry() both use this table).
const std::vector<TelemetryColumn>& telemetryColumns();

class Telemetry {
 public:
  void record(const SimSample& sample) { samples_.push_back(sample); }
  const std::vector<SimSample>& samples() const { return samples_; }
  void reserve(std::size_t n) { samples_.reserve(n); }

  /// Column names, in file order.
  static const std::vector<std::string>& columns();
  /// The CSV text (header + one row per sample).
  std::string csv() const;
  /// Writes `path` atomically (temporary file in the same folder, then rename): a reader never
  /// sees a truncated file under the final name. Throws std::runtime_error on I/O failure.
  void writeCsv(const std::string& path) const;

 private:
  std::vector<SimSample> samples_;
};

/// The CSV header line (with its newline).
void appendCsvHeader(std::string& out);
/// One CSV row for `sample` (with its newline), in columns() order.
void appendCsvRow(std::string& out, const SimSample& sample);
/// Shortest round-trip decimal text of a double ("nan"/"inf" for non-finite values).
std::string formatNumber(double value);

}  // namespace slungsim
