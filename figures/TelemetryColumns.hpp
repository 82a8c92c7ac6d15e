#pragma once
// Columns of a telemetry.csv, read by name into memory (only the ones asked for), and the
// angle unwrapping the figures apply to rod and attitude angles. The file goes through the one
// checked reader (engine/TelemetryReader.hpp: the column table, every cell, time, and the
// summary.json beside it if there is one); numbers are read back to the doubles that were
// written (the CSV holds the shortest round-trip text). The rows kept are the finite ones: of a
// diverged run, those before its NaN/Inf tail.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace slungsim {

class TelemetryColumns {
 public:
  /// The checked header row of `csv_path`; throws TelemetryFileError (a std::invalid_argument).
  static std::vector<std::string> header(const std::string& csv_path);

  /// Reads `names` (and "t") from `csv_path`, checking the whole file. Throws
  /// std::invalid_argument naming the file and the column (with the columns there) for a column
  /// not in the file, and TelemetryFileError (file:line:col) for anything wrong in it.
  static TelemetryColumns read(const std::string& csv_path, const std::vector<std::string>& names);

  std::size_t rows() const { return t_s_.size(); }
  /// Rows of a diverged run's NaN/Inf tail, left out (0 for any other run), and the time of the
  /// first of them.
  std::size_t nonFiniteRows() const { return non_finite_rows_; }
  double nonFiniteFrom_s() const { return non_finite_from_s_; }
  const std::vector<double>& t() const { return t_s_; }
  /// A column read by read(); throws std::out_of_range for one that was not asked for.
  const std::vector<double>& column(const std::string& name) const { return columns_.at(name); }
  bool has(const std::string& name) const { return columns_.count(name) != 0; }
  /// Largest |value| of a column (0 for no rows).
  double maxAbs(const std::string& name) const;
  /// Largest |value - first value| of a column (0 for no rows).
  double maxExcursion(const std::string& name) const;

 private:
  std::vector<double> t_s_;
  std::size_t non_finite_rows_ = 0;
  double non_finite_from_s_ = 0.0;
  std::map<std::string, std::vector<double>> columns_;
};

/// 1-based column number of `name` in `header`; throws std::invalid_argument naming `source`,
/// the column and the columns there.
int columnNumber(const std::vector<std::string>& header, const std::string& name,
                 const std::string& source);

/// `angles_rad` made continuous: each jump of more than pi between neighbours is taken as a
/// wrap through +-pi and removed by a multiple of 2 pi (a mass going over the top keeps
/// counting instead of jumping from +pi to -pi).
std::vector<double> unwrapAngles(const std::vector<double>& angles_rad);

}  // namespace slungsim
