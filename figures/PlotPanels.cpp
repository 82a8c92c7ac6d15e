#include "figures/PlotPanels.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "text/Suggestions.hpp"

namespace slungsim {
namespace {

constexpr double kHingeStop_rad = M_PI / 4;  // the paper's mechanical bound
constexpr const char* kHingeStopLabel = "hinge stop ±π/4 (relative to the body)";

struct KnownColumn {
  const char* ylabel;
  const char* ref;
  bool angle;
  bool hinge_stop;
};

const std::map<std::string, KnownColumn>& knownColumns() {
  static const std::map<std::string, KnownColumn> known = {
      {"x", {"x [m]", "x_ref", false, false}},
      {"y", {"y [m]", "y_ref", false, false}},
      {"z", {"z [m]", "z_ref", false, false}},
      {"vx", {"v_x [m/s]", "vx_ref", false, false}},
      {"vy", {"v_y [m/s]", "vy_ref", false, false}},
      {"vz", {"v_z [m/s]", "vz_ref", false, false}},
      {"roll", {"φ [rad]", "", true, false}},
      {"pitch", {"θ [rad]", "", true, false}},
      {"yaw", {"ψ [rad]", "", true, false}},
      {"p", {"p [rad/s]", "", false, false}},
      {"q", {"q [rad/s]", "", false, false}},
      {"r", {"r [rad/s]", "", false, false}},
      {"alpha", {"α [rad]", "", true, true}},
      {"alpha_dot", {"dα/dt [rad/s]", "", false, false}},
      {"beta", {"β [rad]", "", true, false}},
      {"beta_dot", {"dβ/dt [rad/s]", "", false, false}},
      {"hinge_alpha", {"hinge α [rad]", "", true, true}},
      {"thrust", {"u [N]", "", false, false}},
      {"tau_roll", {"τ_φ [N·m]", "", false, false}},
      {"tau_pitch", {"τ_θ [N·m]", "", false, false}},
      {"tau_yaw", {"τ_ψ [N·m]", "", false, false}},
      {"f1", {"f1 [N]", "", false, false}},
      {"f2", {"f2 [N]", "", false, false}},
      {"f3", {"f3 [N]", "", false, false}},
      {"f4", {"f4 [N]", "", false, false}},
      {"x_ref", {"x_ref [m]", "", false, false}},
      {"y_ref", {"y_ref [m]", "", false, false}},
      {"z_ref", {"z_ref [m]", "", false, false}},
      {"vx_ref", {"v_x,ref [m/s]", "", false, false}},
      {"vy_ref", {"v_y,ref [m/s]", "", false, false}},
      {"vz_ref", {"v_z,ref [m/s]", "", false, false}},
      {"mass_x", {"mass x [m]", "", false, false}},
      {"mass_y", {"mass y [m]", "", false, false}},
      {"mass_z", {"mass z [m]", "", false, false}},
      {"wind_x", {"wind x [m/s]", "", false, false}},
      {"wind_y", {"wind y [m/s]", "", false, false}},
      {"wind_z", {"wind z [m/s]", "", false, false}},
      {"wind_mass_x", {"wind at mass x [m/s]", "", false, false}},
      {"wind_mass_y", {"wind at mass y [m/s]", "", false, false}},
      {"wind_mass_z", {"wind at mass z [m/s]", "", false, false}},
      {"drag_vehicle_x", {"drag vehicle x [N]", "", false, false}},
      {"drag_vehicle_y", {"drag vehicle y [N]", "", false, false}},
      {"drag_vehicle_z", {"drag vehicle z [N]", "", false, false}},
      {"drag_mass_x", {"drag mass x [N]", "", false, false}},
      {"drag_mass_y", {"drag mass y [N]", "", false, false}},
      {"drag_mass_z", {"drag mass z [N]", "", false, false}},
  };
  return known;
}

bool contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

/// The paper's symbols for two columns (its panels are z, x, theta, alpha, u).
const std::map<std::string, std::string>& columnAliases() {
  static const std::map<std::string, std::string> aliases = {{"theta", "pitch"}, {"u", "thrust"}};
  return aliases;
}

}  // namespace

const std::vector<PanelGroup>& panelGroups() {
  static const std::vector<PanelGroup> groups = {
      {"position", "x, y, z (references dashed)", {"x", "y", "z"}},
      {"velocity", "vx, vy, vz (references dashed)", {"vx", "vy", "vz"}},
      {"attitude", "roll, pitch, yaw", {"roll", "pitch", "yaw"}},
      {"rates", "body rates p, q, r", {"p", "q", "r"}},
      {"swing", "alpha and beta (hinge stop on alpha)", {"alpha", "beta"}},
      {"wind", "air velocity at the vehicle", {"wind_x", "wind_y", "wind_z"}},
      {"drag",
       "aerodynamic force on the vehicle and on the mass",
       {"drag_vehicle_x", "drag_vehicle_y", "drag_vehicle_z", "drag_mass_x", "drag_mass_y",
        "drag_mass_z"}},
      {"rotors", "rotor forces f1..f4", {"f1", "f2", "f3", "f4"}},
      {"command", "thrust and torques", {"thrust", "tau_roll", "tau_pitch", "tau_yaw"}},
      {"reference",
       "reference position and velocity",
       {"x_ref", "y_ref", "z_ref", "vx_ref", "vy_ref", "vz_ref"}},
      {"paper",
       "z, x, theta, alpha, u (the paper's figures)",
       {"z", "x", "pitch", "alpha", "thrust"}},
  };
  return groups;
}

std::vector<FigurePanel> GnuplotFigure::paperPanels() {
  std::vector<FigurePanel> panels;
  for (const char* c : {"z", "x", "pitch", "alpha", "thrust"}) panels.push_back(panelForColumn(c));
  return panels;
}

FigurePanel panelForColumn(const std::string& column) {
  const auto it = knownColumns().find(column);
  if (it == knownColumns().end()) return {column, column, ""};
  const KnownColumn& k = it->second;
  FigurePanel p{column, k.ylabel, k.ref};
  p.unwrap = k.angle;
  if (k.hinge_stop) {
    p.limit = kHingeStop_rad;
    p.limit_label = kHingeStopLabel;
  }
  return p;
}

std::vector<FigurePanel> selectPanels(const std::vector<std::string>& names,
                                      const std::vector<std::string>& header) {
  std::vector<std::string> columns;
  auto add = [&](const std::string& c) {
    if (!contains(columns, c)) columns.push_back(c);
  };
  for (const std::string& given : names) {
    const auto alias = columnAliases().find(given);
    const std::string& name = alias != columnAliases().end() ? alias->second : given;
    const auto group = std::find_if(panelGroups().begin(), panelGroups().end(),
                                    [&](const PanelGroup& g) { return g.name == name; });
    if (group != panelGroups().end()) {
      for (const std::string& c : group->columns) add(c);
    } else if (contains(header, name)) {
      add(name);
    } else {
      std::vector<std::string> candidates;
      for (const PanelGroup& g : panelGroups()) candidates.push_back(g.name);
      const std::vector<std::string> groups = candidates;
      for (const auto& a : columnAliases()) candidates.push_back(a.first);
      candidates.insert(candidates.end(), header.begin(), header.end());
      std::string message = "--panels '" + name + "': no such panel group or telemetry column";
      throw std::invalid_argument(
          message + didYouMean(name, candidates) + " (groups: " + joinNames(groups) +
          "; theta and u for pitch and thrust; or any column of telemetry.csv: " +
          joinNames(header) + ")");
    }
  }
  if (columns.empty()) throw std::invalid_argument("--panels: the list is empty");
  std::vector<FigurePanel> panels;
  for (const std::string& c : columns) panels.push_back(panelForColumn(c));
  return panels;
}

std::vector<std::string> featureColumns(const std::vector<std::string>& header) {
  std::vector<std::string> out;
  for (const char* c : {"beta", "y", "y_ref", "wind_x", "wind_y", "wind_z"}) {
    if (contains(header, c)) out.push_back(c);
  }
  return out;
}

std::vector<FigurePanel> defaultPanels(const std::vector<TelemetryColumns>& runs) {
  // Below these the lateral motion is numerical crumbs of a planar flight, not worth a panel.
  constexpr double kStill_rad = 0.01, kStill_m = 0.05, kCalm_m_s = 1e-9;
  bool three_d = false;
  std::vector<std::string> wind;
  for (const TelemetryColumns& r : runs) {
    three_d = three_d || (r.has("beta") && r.maxAbs("beta") > kStill_rad) ||
              (r.has("y") && r.maxExcursion("y") > kStill_m) ||
              (r.has("y_ref") && r.maxExcursion("y_ref") > kStill_m);
    for (const char* c : {"wind_x", "wind_y", "wind_z"}) {
      if (r.has(c) && r.maxAbs(c) > kCalm_m_s && !contains(wind, c)) wind.push_back(c);
    }
  }
  std::vector<std::string> columns = {"z", "x"};
  if (three_d) columns.push_back("y");
  columns.insert(columns.end(), {"pitch", "alpha"});
  if (three_d) columns.push_back("beta");
  columns.push_back("thrust");
  for (const char* c : {"wind_x", "wind_y", "wind_z"}) {
    if (contains(wind, c)) columns.push_back(c);
  }
  std::vector<FigurePanel> panels;
  for (const std::string& c : columns) panels.push_back(panelForColumn(c));
  return panels;
}

std::vector<std::string> withoutCommonPrefix(const std::vector<std::string>& labels,
                                             std::string* common) {
  if (common) common->clear();
  if (labels.size() < 2 || std::all_of(labels.begin(), labels.end(),
                                       [&](const std::string& l) { return l == labels[0]; })) {
    return labels;  // nothing tells them apart: keep them whole
  }
  const std::string& first = labels.front();
  std::size_t n = first.size();
  for (const std::string& l : labels) {
    n = std::min(n, l.size());
    n = static_cast<std::size_t>(std::mismatch(first.begin(), first.begin() + n, l.begin()).first -
                                 first.begin());
  }
  // Cut just after a word separator, leaving every label something of its own.
  const std::string separators = " /";
  auto cutsWell = [&](std::size_t at) {
    if (separators.find(first[at - 1]) == std::string::npos) return false;
    return std::all_of(labels.begin(), labels.end(), [&](const std::string& l) {
      return l.find_first_not_of(separators, at) != std::string::npos;
    });
  };
  while (n > 0 && !cutsWell(n)) --n;
  if (n == 0) return labels;
  std::vector<std::string> out;
  for (const std::string& l : labels) out.push_back(l.substr(l.find_first_not_of(separators, n)));
  if (common) {
    *common = first.substr(0, n);
    while (!common->empty() && separators.find(common->back()) != std::string::npos) {
      common->pop_back();
    }
  }
  return out;
}

}  // namespace slungsim
