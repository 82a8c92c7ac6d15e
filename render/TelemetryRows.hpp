#pragma once
// Streams the rows of a telemetry.csv (engine/Telemetry.hpp's format: one header of column names,
// then rows of plain numbers, "nan"/"inf" allowed, each line ending in '\n'). Every row must have
// as many fields as the header and end with a line break: a last line without one is a truncated
// file. Errors throw FlightLogError naming file:line and the column.

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace slungsim {

class TelemetryRows {
 public:
  /// Opens `path` and reads its header. Throws FlightLogError if it is missing or empty.
  explicit TelemetryRows(const std::string& path);

  /// Index of column `name`; throws FlightLogError naming the file, the column and `why`.
  std::size_t require(const std::string& name, const std::string& why) const;
  std::optional<std::size_t> find(const std::string& name) const;

  /// The next row's numbers into `values` (resized to the header's width); false at the end.
  bool next(std::vector<double>& values);
  /// 1-based line of the row last returned.
  std::int64_t line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<std::string> header_;
  std::string text_;
  std::int64_t line_ = 1;
};

}  // namespace slungsim
