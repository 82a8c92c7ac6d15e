#include "engine/Telemetry.hpp"

#include <charconv>
#include <cmath>

namespace slungsim {

const std::vector<std::string>& Telemetry::columns() {
  static const std::vector<std::string> names = {"t",
                                                 "x",
                                                 "y",
                                                 "z",
                                                 "vx",
                                                 "vy",
                                                 "vz",
                                                 "roll",
                                                 "pitch",
                                                 "yaw",
                                                 "p",
                                                 "q",
                                                 "r",
                                                 "alpha",
                                                 "alpha_dot",
                                                 "beta",
                                                 "beta_dot",
                                                 "hinge_alpha",
                                                 "thrust",
                                                 "tau_roll",
                                                 "tau_pitch",
                                                 "tau_yaw",
                                                 "f1",
                                                 "f2",
                                                 "f3",
                                                 "f4",
                                                 "x_ref",
                                                 "y_ref",
                                                 "z_ref",
                                                 "vx_ref",
                                                 "vy_ref",
                                                 "vz_ref",
                                                 "mass_x",
                                                 "mass_y",
                                                 "mass_z",
                                                 "wind_x",
                                                 "wind_y",
                                                 "wind_z",
                                                 "wind_mass_x",
                                                 "wind_mass_y",
                                                 "wind_mass_z",
                                                 "drag_vehicle_x",
                                                 "drag_vehicle_y",
                                                 "drag_vehicle_z",
                                                 "drag_mass_x",
                                                 "drag_mass_y",
                                                 "drag_mass_z"};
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

void appendCsvHeader(std::string& out) {
  const auto& names = Telemetry::columns();
  for (size_t i = 0; i < names.size(); ++i) {
    out += names[i];
    out += i + 1 < names.size() ? ',' : '\n';
  }
}

void appendCsvRow(std::string& out, const SimSample& s) {
  const BodyKinematics& b = s.body;
  const double row[] = {s.t_s,
                        b.p_vehicle_W.x(),
                        b.p_vehicle_W.y(),
                        b.p_vehicle_W.z(),
                        b.v_vehicle_W.x(),
                        b.v_vehicle_W.y(),
                        b.v_vehicle_W.z(),
                        s.roll_rad,
                        s.pitch_rad,
                        s.yaw_rad,
                        b.w_B.x(),
                        b.w_B.y(),
                        b.w_B.z(),
                        s.alpha_rad,
                        s.alpha_rate_rad_s,
                        s.beta_rad,
                        s.beta_rate_rad_s,
                        s.hinge_alpha_rad,
                        s.command.thrust_N,
                        s.command.torque_B_Nm.x(),
                        s.command.torque_B_Nm.y(),
                        s.command.torque_B_Nm.z(),
                        s.rotor_thrust_N[0],
                        s.rotor_thrust_N[1],
                        s.rotor_thrust_N[2],
                        s.rotor_thrust_N[3],
                        s.reference.p_W.x(),
                        s.reference.p_W.y(),
                        s.reference.p_W.z(),
                        s.reference.v_W.x(),
                        s.reference.v_W.y(),
                        s.reference.v_W.z(),
                        b.p_mass_W.x(),
                        b.p_mass_W.y(),
                        b.p_mass_W.z(),
                        s.aero.wind_vehicle_W.x(),
                        s.aero.wind_vehicle_W.y(),
                        s.aero.wind_vehicle_W.z(),
                        s.aero.wind_mass_W.x(),
                        s.aero.wind_mass_W.y(),
                        s.aero.wind_mass_W.z(),
                        s.aero.drag_vehicle_W.x(),
                        s.aero.drag_vehicle_W.y(),
                        s.aero.drag_vehicle_W.z(),
                        s.aero.drag_mass_W.x(),
                        s.aero.drag_mass_W.y(),
                        s.aero.drag_mass_W.z()};
  static_assert(sizeof(row) / sizeof(row[0]) == 47);
  for (size_t i = 0; i < std::size(row); ++i) {
    out += formatNumber(row[i]);
    out += i + 1 < std::size(row) ? ',' : '\n';
  }
}

std::string Telemetry::csv() const {
  std::string out;
  out.reserve(samples_.size() * 400 + 512);
  appendCsvHeader(out);
  for (const SimSample& s : samples_) appendCsvRow(out, s);
  return out;
}

void Telemetry::writeCsv(const std::string& path) const {
  writeFileAtomically(path, csv());
}

}  // namespace slungsim
