#include "engine/Telemetry.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

using Reader = double (*)(const SimSample& sample, int index);

// How each base column (engine/TelemetrySchema.hpp, same order) is read from a sample. The
// vehicle block's readers take the vehicle index (SimSample::vehicles, BodyKinematics::vehicles).
constexpr std::array<Reader, kBaseTelemetryColumns.size()> kBaseReaders = {
    [](const SimSample& s, int) { return s.t_s; },
    [](const SimSample& s, int k) { return s.body.vehicles[k].p_W.x(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].p_W.y(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].p_W.z(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].v_W.x(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].v_W.y(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].v_W.z(); },
    [](const SimSample& s, int k) { return s.vehicles[k].roll_rad; },
    [](const SimSample& s, int k) { return s.vehicles[k].pitch_rad; },
    [](const SimSample& s, int k) { return s.vehicles[k].yaw_rad; },
    [](const SimSample& s, int k) { return s.body.vehicles[k].w_B.x(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].w_B.y(); },
    [](const SimSample& s, int k) { return s.body.vehicles[k].w_B.z(); },
    [](const SimSample& s, int k) { return s.vehicles[k].alpha_rad; },
    [](const SimSample& s, int k) { return s.vehicles[k].alpha_rate_rad_s; },
    [](const SimSample& s, int k) { return s.vehicles[k].beta_rad; },
    [](const SimSample& s, int k) { return s.vehicles[k].beta_rate_rad_s; },
    [](const SimSample& s, int k) { return s.vehicles[k].hinge_alpha_rad; },
    [](const SimSample& s, int k) { return s.vehicles[k].command.thrust_N; },
    [](const SimSample& s, int k) { return s.vehicles[k].command.torque_B_Nm.x(); },
    [](const SimSample& s, int k) { return s.vehicles[k].command.torque_B_Nm.y(); },
    [](const SimSample& s, int k) { return s.vehicles[k].command.torque_B_Nm.z(); },
    [](const SimSample& s, int k) { return s.vehicles[k].rotor_thrust_N[0]; },
    [](const SimSample& s, int k) { return s.vehicles[k].rotor_thrust_N[1]; },
    [](const SimSample& s, int k) { return s.vehicles[k].rotor_thrust_N[2]; },
    [](const SimSample& s, int k) { return s.vehicles[k].rotor_thrust_N[3]; },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.p_W.x(); },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.p_W.y(); },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.p_W.z(); },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.v_W.x(); },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.v_W.y(); },
    [](const SimSample& s, int k) { return s.vehicles[k].reference.v_W.z(); },
    [](const SimSample& s, int) { return s.body.p_mass_W.x(); },
    [](const SimSample& s, int) { return s.body.p_mass_W.y(); },
    [](const SimSample& s, int) { return s.body.p_mass_W.z(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].wind_W.x(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].wind_W.y(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].wind_W.z(); },
    [](const SimSample& s, int) { return s.aero.wind_mass_W.x(); },
    [](const SimSample& s, int) { return s.aero.wind_mass_W.y(); },
    [](const SimSample& s, int) { return s.aero.wind_mass_W.z(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].drag_W.x(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].drag_W.y(); },
    [](const SimSample& s, int k) { return s.aero.vehicles[k].drag_W.z(); },
    [](const SimSample& s, int) { return s.aero.drag_mass_W.x(); },
    [](const SimSample& s, int) { return s.aero.drag_mass_W.y(); },
    [](const SimSample& s, int) { return s.aero.drag_mass_W.z(); },
};

static_assert(std::all_of(kBaseReaders.begin(), kBaseReaders.end(),
                          [](Reader r) { return r != nullptr; }),
              "one reader per column of kBaseTelemetryColumns");

constexpr std::array<Reader, kCableTelemetryColumns.size()> kCableReaders = {
    [](const SimSample& s, int) { return s.vehicles.front().line_tension_N; },
    [](const SimSample& s, int) { return s.body.links[0].length_m; },
};

constexpr std::array<Reader, 3> kLinkReaders = {
    [](const SimSample& s, int k) { return s.body.links[k].p_end_W.x(); },
    [](const SimSample& s, int k) { return s.body.links[k].p_end_W.y(); },
    [](const SimSample& s, int k) { return s.body.links[k].p_end_W.z(); },
};

TelemetryColumn columnOf(const TelemetryColumnSpec& spec, std::string name, Reader reader,
                         int index) {
  return {std::move(name), std::string(spec.unit), std::string(spec.meaning), reader, index,
          spec.group};
}

/// The base columns with the vehicle block expanded for `vehicle_count` vehicles.
std::vector<TelemetryColumn> baseColumns(int vehicle_count) {
  std::vector<TelemetryColumn> columns;
  for (std::size_t i = 0; i < kBaseTelemetryColumns.size(); ++i) {
    const TelemetryColumnSpec& spec = kBaseTelemetryColumns[i];
    if (!spec.per_vehicle) {
      columns.push_back(columnOf(spec, std::string(spec.name), kBaseReaders[i], 0));
      continue;
    }
    for (int v = 0; v < vehicle_count; ++v) {
      columns.push_back(
          columnOf(spec, vehicleColumnName(spec.name, v, vehicle_count), kBaseReaders[i], v));
    }
  }
  return columns;
}

const std::vector<TelemetryColumn>& table() {
  static const std::vector<TelemetryColumn> columns = baseColumns(1);
  return columns;
}

}  // namespace

const TelemetryColumnSpec* findTelemetryColumn(std::string_view name) {
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) {
    if (c.name == name) return &c;
  }
  for (const TelemetryColumnSpec& c : kCableTelemetryColumns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string linkColumnName(int link, int axis) {
  return std::string(kLinkColumnPrefix) + std::to_string(link) +
         std::string(kLinkColumnAxes.at(static_cast<std::size_t>(axis)));
}

int linkColumnIndex(std::string_view name) {
  const std::size_t prefix = kLinkColumnPrefix.size();
  if (name.size() < prefix + 3 || name.substr(0, prefix) != kLinkColumnPrefix) return 0;
  const std::string_view tail = name.substr(name.size() - 2);
  if (std::find(kLinkColumnAxes.begin(), kLinkColumnAxes.end(), tail) == kLinkColumnAxes.end()) {
    return 0;
  }
  int i = 0;
  const char* first = name.data() + prefix;
  const char* last = name.data() + name.size() - 2;
  const auto [ptr, ec] = std::from_chars(first, last, i);
  return ec == std::errc() && ptr == last && *first != '0' ? i : 0;
}

std::string vehicleColumnName(std::string_view name, int vehicle, int vehicle_count) {
  if (vehicle_count == 1) return std::string(name);
  return "vehicle" + std::to_string(vehicle + 1) + "_" + std::string(name);
}

const std::vector<TelemetryColumn>& telemetryColumns() {
  return table();
}

std::vector<TelemetryColumn> telemetryColumns(const PayloadParams& payload, int vehicle_count) {
  if (vehicle_count < 1) {
    throw std::invalid_argument("telemetryColumns: vehicle_count must be >= 1, got " +
                                std::to_string(vehicle_count));
  }
  std::vector<TelemetryColumn> columns = baseColumns(vehicle_count);
  if (payload.kind == PayloadKind::Chain) {
    const std::string meaning = " (top to bottom; the last is the load), world";
    for (int i = 0; i < payloadLinkCount(payload); ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        columns.push_back({linkColumnName(i + 1, axis), std::string(kLinkColumnUnit),
                           axis == 0 ? "lower end of link " + std::to_string(i + 1) + meaning : "",
                           kLinkReaders[static_cast<std::size_t>(axis)], i, TelemetryGroup::Links});
      }
    }
  }
  if (payload.kind == PayloadKind::Cable) {
    for (std::size_t i = 0; i < kCableTelemetryColumns.size(); ++i) {
      const TelemetryColumnSpec& spec = kCableTelemetryColumns[i];
      columns.push_back(columnOf(spec, std::string(spec.name), kCableReaders[i], 0));
    }
  }
  return columns;
}

const std::vector<std::string>& Telemetry::columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const TelemetryColumn& c : table()) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

void appendNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
  } else if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
  } else if (value == 0.0) {
    out += '0';  // also folds -0 so files do not differ by a sign of zero
  } else {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
  }
}

std::string formatNumber(double value) {
  std::string text;
  appendNumber(text, value);
  return text;
}

void appendCsvHeader(std::string& out, const std::vector<TelemetryColumn>& columns) {
  for (size_t i = 0; i < columns.size(); ++i) {
    out += columns[i].name;
    out += i + 1 < columns.size() ? ',' : '\n';
  }
}

void appendCsvRow(std::string& out, const SimSample& s,
                  const std::vector<TelemetryColumn>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    appendNumber(out, columns[i].value(s));  // straight into the row: no string per number
    out += i + 1 < columns.size() ? ',' : '\n';
  }
}

std::string Telemetry::csv() const {
  std::string out;
  out.reserve(samples_.size() * 400 + 512);
  appendCsvHeader(out, columns_);
  for (const SimSample& s : samples_) appendCsvRow(out, s, columns_);
  return out;
}

void Telemetry::writeCsv(const std::string& path) const {
  writeFileAtomically(path, csv());
}

}  // namespace slungsim
