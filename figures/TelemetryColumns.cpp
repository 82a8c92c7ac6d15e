#include "figures/TelemetryColumns.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace slungsim {
namespace {

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parseField(const std::string& text, const std::string& where) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') {
    throw std::invalid_argument(where + ": expected a number, got \"" + text + "\"");
  }
  return v;
}

}  // namespace

int columnNumber(const std::vector<std::string>& header, const std::string& name,
                 const std::string& source) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    std::string known;
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw std::invalid_argument("telemetry file " + source + " has no column '" + name +
                                "' (columns: " + known + ")");
  }
  return static_cast<int>(it - header.begin()) + 1;
}

std::vector<std::string> TelemetryColumns::header(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument("cannot read telemetry file " + csv_path);
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    throw std::invalid_argument("telemetry file " + csv_path + " is empty (no header row)");
  }
  if (line.back() == '\r') line.pop_back();
  return splitCommas(line);
}

TelemetryColumns TelemetryColumns::read(const std::string& csv_path,
                                        const std::vector<std::string>& names) {
  const std::vector<std::string> head = header(csv_path);
  const std::size_t t_index = static_cast<std::size_t>(columnNumber(head, "t", csv_path) - 1);
  std::vector<std::pair<std::size_t, std::vector<double>*>> wanted;
  TelemetryColumns out;
  for (const std::string& n : names) {
    const auto index = static_cast<std::size_t>(columnNumber(head, n, csv_path) - 1);
    if (out.columns_.count(n) == 0) wanted.emplace_back(index, &out.columns_[n]);
  }
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // the header
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCommas(line);
    const std::string where = csv_path + ":" + std::to_string(line_no);
    if (fields.size() < head.size()) {
      throw std::invalid_argument(where + ": " + std::to_string(fields.size()) +
                                  " fields, the header has " + std::to_string(head.size()));
    }
    out.t_s_.push_back(parseField(fields[t_index], where));
    for (auto& [index, values] : wanted) values->push_back(parseField(fields[index], where));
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
