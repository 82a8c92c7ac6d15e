#pragma once
// Telemetry files for the figure tests, with every column of the engine's table (the readers
// accept nothing less): the columns a test cares about from a function of t, the rest 0.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "engine/Telemetry.hpp"

namespace slungsim::test {

/// Writes `csv` with rows t = k / rate_hz, k = 0..rows-1 (a quotient: whole seconds come out
/// exact): value(column, t) for every column but t
/// (numbers in the engine's round-trip form). `reversed` writes the columns in reverse order
/// (only a lookup by name finds them); `drop` leaves one column out.
inline void writeTelemetry(const std::filesystem::path& csv, int rows, double rate_hz,
                           const std::function<double(const std::string&, double)>& value,
                           bool reversed = false, const std::string& drop = "") {
  std::vector<std::string> names = Telemetry::columns();
  names.erase(std::remove(names.begin(), names.end(), drop), names.end());
  if (reversed) std::reverse(names.begin(), names.end());
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) text += ',';
    text += names[i];
  }
  text += '\n';
  for (int k = 0; k < rows; ++k) {
    const double t = k / rate_hz;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i) text += ',';
      text += formatNumber(names[i] == "t" ? t : value(names[i], t));
    }
    text += '\n';
  }
  std::filesystem::create_directories(csv.parent_path());
  std::ofstream(csv, std::ios::binary) << text;
}

}  // namespace slungsim::test
