#include "engine/Telemetry.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace slungsim {

namespace {

// The one table of telemetry columns: the CSV header, the CSV rows and every other reader
// (Python's telemetry(), plots) come from it, in this order.
const std::vector<TelemetryColumn>& table() {
  static const std::vector<TelemetryColumn> columns = {
      {"t", "s", "time", [](const SimSample& s, int) { return s.t_s; }},
      {"x", "m", "vehicle CoM position, world",
       [](const SimSample& s, int) { return s.body.vehicles.front().p_W.x(); }},
      {"y", "m", "", [](const SimSample& s, int) { return s.body.vehicles.front().p_W.y(); }},
      {"z", "m", "", [](const SimSample& s, int) { return s.body.vehicles.front().p_W.z(); }},
      {"vx", "m/s", "vehicle CoM velocity, world",
       [](const SimSample& s, int) { return s.body.vehicles.front().v_W.x(); }},
      {"vy", "m/s", "", [](const SimSample& s, int) { return s.body.vehicles.front().v_W.y(); }},
      {"vz", "m/s", "", [](const SimSample& s, int) { return s.body.vehicles.front().v_W.z(); }},
      {"roll", "rad", "ZYX Euler angles",
       [](const SimSample& s, int) { return s.vehicles.front().roll_rad; }},
      {"pitch", "rad", "", [](const SimSample& s, int) { return s.vehicles.front().pitch_rad; }},
      {"yaw", "rad", "", [](const SimSample& s, int) { return s.vehicles.front().yaw_rad; }},
      {"p", "rad/s", "body rates",
       [](const SimSample& s, int) { return s.body.vehicles.front().w_B.x(); }},
      {"q", "rad/s", "", [](const SimSample& s, int) { return s.body.vehicles.front().w_B.y(); }},
      {"r", "rad/s", "", [](const SimSample& s, int) { return s.body.vehicles.front().w_B.z(); }},
      {"alpha", "rad", "rod angle from the down-vertical in world x-z, + toward +x",
       [](const SimSample& s, int) { return s.vehicles.front().alpha_rad; }},
      {"alpha_dot", "rad/s", "",
       [](const SimSample& s, int) { return s.vehicles.front().alpha_rate_rad_s; }},
      {"beta", "rad", "rod angle from the down-vertical in world y-z, + toward +y",
       [](const SimSample& s, int) { return s.vehicles.front().beta_rad; }},
      {"beta_dot", "rad/s", "",
       [](const SimSample& s, int) { return s.vehicles.front().beta_rate_rad_s; }},
      {"hinge_alpha", "rad", "hinge joint angle relative to the body",
       [](const SimSample& s, int) { return s.vehicles.front().hinge_alpha_rad; }},
      {"thrust", "N", "held command (after input noise)",
       [](const SimSample& s, int) { return s.vehicles.front().command.thrust_N; }},
      {"tau_roll", "N m", "",
       [](const SimSample& s, int) { return s.vehicles.front().command.torque_B_Nm.x(); }},
      {"tau_pitch", "N m", "",
       [](const SimSample& s, int) { return s.vehicles.front().command.torque_B_Nm.y(); }},
      {"tau_yaw", "N m", "",
       [](const SimSample& s, int) { return s.vehicles.front().command.torque_B_Nm.z(); }},
      {"f1", "N", "actual rotor forces (after limits and motor lag)",
       [](const SimSample& s, int) { return s.vehicles.front().rotor_thrust_N[0]; }},
      {"f2", "N", "", [](const SimSample& s, int) { return s.vehicles.front().rotor_thrust_N[1]; }},
      {"f3", "N", "", [](const SimSample& s, int) { return s.vehicles.front().rotor_thrust_N[2]; }},
      {"f4", "N", "", [](const SimSample& s, int) { return s.vehicles.front().rotor_thrust_N[3]; }},
      {"x_ref", "m", "reference position",
       [](const SimSample& s, int) { return s.vehicles.front().reference.p_W.x(); }},
      {"y_ref", "m", "",
       [](const SimSample& s, int) { return s.vehicles.front().reference.p_W.y(); }},
      {"z_ref", "m", "",
       [](const SimSample& s, int) { return s.vehicles.front().reference.p_W.z(); }},
      {"vx_ref", "m/s", "reference velocity",
       [](const SimSample& s, int) { return s.vehicles.front().reference.v_W.x(); }},
      {"vy_ref", "m/s", "",
       [](const SimSample& s, int) { return s.vehicles.front().reference.v_W.y(); }},
      {"vz_ref", "m/s", "",
       [](const SimSample& s, int) { return s.vehicles.front().reference.v_W.z(); }},
      {"mass_x", "m", "slung-mass position",
       [](const SimSample& s, int) { return s.body.p_mass_W.x(); }},
      {"mass_y", "m", "", [](const SimSample& s, int) { return s.body.p_mass_W.y(); }},
      {"mass_z", "m", "", [](const SimSample& s, int) { return s.body.p_mass_W.z(); }},
      {"wind_x", "m/s", "air velocity at the vehicle",
       [](const SimSample& s, int) { return s.aero.vehicles.front().wind_W.x(); }},
      {"wind_y", "m/s", "",
       [](const SimSample& s, int) { return s.aero.vehicles.front().wind_W.y(); }},
      {"wind_z", "m/s", "",
       [](const SimSample& s, int) { return s.aero.vehicles.front().wind_W.z(); }},
      {"wind_mass_x", "m/s", "air velocity at the mass",
       [](const SimSample& s, int) { return s.aero.wind_mass_W.x(); }},
      {"wind_mass_y", "m/s", "", [](const SimSample& s, int) { return s.aero.wind_mass_W.y(); }},
      {"wind_mass_z", "m/s", "", [](const SimSample& s, int) { return s.aero.wind_mass_W.z(); }},
      {"drag_vehicle_x", "N", "aerodynamic force on the vehicle",
       [](const SimSample& s, int) { return s.aero.vehicles.front().drag_W.x(); }},
      {"drag_vehicle_y", "N", "",
       [](const SimSample& s, int) { return s.aero.vehicles.front().drag_W.y(); }},
      {"drag_vehicle_z", "N", "",
       [](const SimSample& s, int) { return s.aero.vehicles.front().drag_W.z(); }},
      {"drag_mass_x", "N", "aerodynamic force on the mass",
       [](const SimSample& s, int) { return s.aero.drag_mass_W.x(); }},
      {"drag_mass_y", "N", "", [](const SimSample& s, int) { return s.aero.drag_mass_W.y(); }},
      {"drag_mass_z", "N", "", [](const SimSample& s, int) { return s.aero.drag_mass_W.z(); }},
  };
  return columns;
}

}  // namespace

const std::vector<TelemetryColumn>& telemetryColumns() {
  return table();
}

std::vector<TelemetryColumn> telemetryColumns(const PayloadParams& payload) {
  std::vector<TelemetryColumn> columns = table();
  if (payload.kind == PayloadKind::Chain) {
    for (int i = 0; i < payloadLinkCount(payload); ++i) {
      const std::string link = "link" + std::to_string(i + 1);
      columns.push_back({link + "_x", "m",
                         "lower end of link " + std::to_string(i + 1) +
                             " (top to bottom; the last is the load), world",
                         [](const SimSample& s, int k) { return s.body.links[k].p_end_W.x(); }, i});
      columns.push_back({link + "_y", "m", "",
                         [](const SimSample& s, int k) { return s.body.links[k].p_end_W.y(); }, i});
      columns.push_back({link + "_z", "m", "",
                         [](const SimSample& s, int k) { return s.body.links[k].p_end_W.z(); }, i});
    }
  }
  if (payload.kind == PayloadKind::Cable) {
    columns.push_back({"tension", "N", "the cable's pull at the attachment (0 when slack)",
                       [](const SimSample& s, int) { return s.vehicles.front().line_tension_N; }});
    columns.push_back({"cable_distance", "m", "attachment to load (the length when taut)",
                       [](const SimSample& s, int) { return s.body.links[0].length_m; }});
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

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";  // also folds -0 so files do not differ by a sign of zero
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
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
    out += formatNumber(columns[i].value(s));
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
