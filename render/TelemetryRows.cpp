#include "render/TelemetryRows.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "render/FlightLog.hpp"

namespace slungsim {

namespace {

/// Reads one line; `terminated` says whether it ended in '\n' (not just the end of the file).
bool readLine(std::ifstream& in, std::string& line, bool& terminated) {
  line.clear();
  if (!std::getline(in, line)) return false;
  terminated = !in.eof();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

TelemetryRows::TelemetryRows(const std::string& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw FlightLogError(path +
                         ": no such file (a run folder holds telemetry.csv and summary.json)");
  }
  in_.open(path, std::ios::binary);
  bool terminated = false;
  if (!in_ || !readLine(in_, text_, terminated) || text_.empty()) {
    throw FlightLogError(path + ": empty file (no header row)");
  }
  if (!terminated) throw FlightLogError(path + ":1: truncated: the header row has no line end");
  header_ = splitFields(text_);
}

std::optional<std::size_t> TelemetryRows::find(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header_.begin());
}

std::size_t TelemetryRows::require(const std::string& name, const std::string& why) const {
  if (const auto i = find(name)) return *i;
  throw FlightLogError(path_ + ": missing column '" + name + "' (" + why + ")");
}

bool TelemetryRows::next(std::vector<double>& values) {
  bool terminated = false;
  if (!readLine(in_, text_, terminated)) return false;
  ++line_;
  const std::string where = path_ + ":" + std::to_string(line_);
  if (!terminated) {
    throw FlightLogError(where +
                         ": truncated: the last row has no line end (the file was cut "
                         "short)");
  }
  values.assign(header_.size(), 0.0);
  std::size_t field = 0, start = 0;
  while (true) {
    const std::size_t comma = std::min(text_.find(',', start), text_.size());
    if (field >= header_.size()) {
      throw FlightLogError(where + ": more fields than the header's " +
                           std::to_string(header_.size()));
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + comma;
    const auto [ptr, ec] = std::from_chars(first, last, values[field]);
    if (ec != std::errc() || ptr != last) {
      throw FlightLogError(where + ": column '" + header_[field] + "': expected a number, got '" +
                           std::string(first, last) + "'");
    }
    ++field;
    if (comma == text_.size()) break;
    start = comma + 1;
  }
  if (field != header_.size()) {
    throw FlightLogError(where + ": truncated row: " + std::to_string(field) + " of " +
                         std::to_string(header_.size()) + " fields (column '" + header_[field] +
                         "' is missing)");
  }
  return true;
}

}  // namespace slungsim
