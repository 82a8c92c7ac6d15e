#include "figures/TelemetryColumns.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/TelemetryReader.hpp"
#include "engine/TelemetrySchema.hpp"

namespace slungsim {

int columnNumber(const std::vector<std::string>& header, const std::string& name,
                 const std::string& source) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    std::string known;  // a checked header: the column table's names
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw std::invalid_argument("telemetry file " + source + " has no column '" + echoText(name) +
                                "' (columns: " + known + ")");
  }
  return static_cast<int>(it - header.begin()) + 1;
}

std::vector<std::string> TelemetryColumns::header(const std::string& csv_path) {
  return TelemetryReader(csv_path, runFactsBeside(csv_path)).header();
}

TelemetryColumns TelemetryColumns::read(const std::string& csv_path,
                                        const std::vector<std::string>& names) {
  TelemetryReader reader(csv_path, runFactsBeside(csv_path));
  const std::vector<std::string>& head = reader.header();
  const std::size_t t_index = static_cast<std::size_t>(
      columnNumber(head, std::string(telemetryColumnName("t")), csv_path) - 1);
  std::vector<std::pair<std::size_t, std::vector<double>*>> wanted;
  TelemetryColumns out;
  for (const std::string& n : names) {
    const auto index = static_cast<std::size_t>(columnNumber(head, n, csv_path) - 1);
    if (out.columns_.count(n) == 0) wanted.emplace_back(index, &out.columns_[n]);
  }
  std::vector<double> row;
  while (reader.next(row)) {  // to the end: the reader checks every row and the summary
    if (!reader.rowFinite()) {
      if (out.non_finite_rows_++ == 0) out.non_finite_from_s_ = row[t_index];
      continue;
    }
    out.t_s_.push_back(row[t_index]);
    for (auto& [index, values] : wanted) values->push_back(row[index]);
  }
  return out;
}

double TelemetryColumns::maxAbs(const std::string& name) const {
  double m = 0.0;
  for (double v : column(name)) m = std::max(m, std::abs(v));
  return m;
}

double TelemetryColumns::maxExcursion(const std::string& name) const {
  const std::vector<double>& c = column(name);
  double m = 0.0;
  for (double v : c) m = std::max(m, std::abs(v - c.front()));
  return m;
}

std::vector<double> unwrapAngles(const std::vector<double>& angles_rad) {
  constexpr double kTwoPi = 6.283185307179586;
  std::vector<double> out(angles_rad);
  double offset = 0.0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    const double jump = angles_rad[i] - angles_rad[i - 1];
    if (std::isfinite(jump)) offset -= kTwoPi * std::round(jump / kTwoPi);
    out[i] = angles_rad[i] + offset;
  }
  return out;
}

}  // namespace slungsim
