#include "figures/PlotPanels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string_view>

#include "engine/TelemetrySchema.hpp"
#include "text/Suggestions.hpp"

namespace slungsim {
namespace {

constexpr double kHingeStop_rad = M_PI / 4;  // the paper's mechanical bound
constexpr const char* kHingeStopLabel = "hinge stop ±π/4 (relative to the body)";

/// A column name, checked against the schema at compile time (engine/TelemetrySchema.hpp).
consteval std::string_view col(std::string_view name) {
  return telemetryColumnName(name);
}

/// The symbols the panels label columns with (the unit comes from the schema); a column without
/// one is labelled with its name.
const std::map<std::string_view, std::string_view>& symbols() {
  static const std::map<std::string_view, std::string_view> known = {
      {col("vx"), "v_x"},
      {col("vy"), "v_y"},
      {col("vz"), "v_z"},
      {col("roll"), "φ"},
      {col("pitch"), "θ"},
      {col("yaw"), "ψ"},
      {col("alpha"), "α"},
      {col("alpha_dot"), "dα/dt"},
      {col("beta"), "β"},
      {col("beta_dot"), "dβ/dt"},
      {col("hinge_alpha"), "hinge α"},
      {col("thrust"), "u"},
      {col("tau_roll"), "τ_φ"},
      {col("tau_pitch"), "τ_θ"},
      {col("tau_yaw"), "τ_ψ"},
      {col("vx_ref"), "v_x,ref"},
      {col("vy_ref"), "v_y,ref"},
      {col("vz_ref"), "v_z,ref"},
      {col("mass_x"), "mass x"},
      {col("mass_y"), "mass y"},
      {col("mass_z"), "mass z"},
      {col("wind_x"), "wind x"},
      {col("wind_y"), "wind y"},
      {col("wind_z"), "wind z"},
      {col("wind_mass_x"), "wind at mass x"},
      {col("wind_mass_y"), "wind at mass y"},
      {col("wind_mass_z"), "wind at mass z"},
      {col("drag_vehicle_x"), "drag vehicle x"},
      {col("drag_vehicle_y"), "drag vehicle y"},
      {col("drag_vehicle_z"), "drag vehicle z"},
      {col("drag_mass_x"), "drag mass x"},
      {col("drag_mass_y"), "drag mass y"},
      {col("drag_mass_z"), "drag mass z"},
  };
  return known;
}

/// The unit as a label writes it.
std::string labelUnit(std::string_view unit) {
  return unit == "N m" ? "N·m" : std::string(unit);
}

/// The columns of one schema group, in file order (the one-vehicle names).
std::vector<std::string> groupColumns(TelemetryGroup group) {
  std::vector<std::string> out;
  for (const TelemetryColumnSpec& c : kBaseTelemetryColumns) {
    if (c.group == group) out.emplace_back(c.name);
  }
  return out;
}

/// The paper's panels, in its order.
constexpr std::array<std::string_view, 5> kPaperColumns = {col("z"), col("x"), col("pitch"),
                                                           col("alpha"), col("thrust")};
/// The wind at the vehicle, whose non-zero components get a default panel.
constexpr std::array<std::string_view, 3> kWindColumns = {col("wind_x"), col("wind_y"),
                                                          col("wind_z")};

bool contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

/// The paper's symbols for two columns (its panels are z, x, theta, alpha, u).
const std::map<std::string, std::string>& columnAliases() {
  static const std::map<std::string, std::string> aliases = {{"theta", std::string(col("pitch"))},
                                                             {"u", std::string(col("thrust"))}};
  return aliases;
}

}  // namespace

const std::vector<PanelGroup>& panelGroups() {
  using G = TelemetryGroup;
  static const std::vector<PanelGroup> groups = [] {
    // Each group but "paper" is a schema group: its columns come from the column table.
    std::vector<PanelGroup> out = {
        {"position", "x, y, z (references dashed)", groupColumns(G::Position)},
        {"velocity", "vx, vy, vz (references dashed)", groupColumns(G::Velocity)},
        {"attitude", "roll, pitch, yaw", groupColumns(G::Attitude)},
        {"rates", "body rates p, q, r", groupColumns(G::Rates)},
        {"swing", "alpha and beta (hinge stop on alpha)", groupColumns(G::Swing)},
        {"wind", "air velocity at the vehicle", groupColumns(G::Wind)},
        {"drag", "aerodynamic force on the vehicle and on the mass", groupColumns(G::Drag)},
        {"rotors", "rotor forces f1..f4", groupColumns(G::Rotors)},
        {"command", "thrust and torques", groupColumns(G::Command)},
        {"reference", "reference position and velocity", groupColumns(G::Reference)},
        {"paper", "z, x, theta, alpha, u (the paper's figures)", {}},
    };
    for (std::string_view c : kPaperColumns) out.back().columns.emplace_back(c);
    return out;
  }();
  return groups;
}

std::vector<FigurePanel> GnuplotFigure::paperPanels() {
  std::vector<FigurePanel> panels;
  for (std::string_view c : kPaperColumns) panels.push_back(panelForColumn(std::string(c)));
  return panels;
}

FigurePanel panelForColumn(const std::string& column) {
  const TelemetryColumnSpec* spec = findTelemetryColumn(column);
  if (!spec || spec->group == TelemetryGroup::Time || spec->group == TelemetryGroup::Cable) {
    return {column, column, ""};
  }
  const auto symbol = symbols().find(column);
  const std::string shown = symbol != symbols().end() ? std::string(symbol->second) : column;
  // The dashed reference of a column is its "_ref" column, where the schema has one.
  const std::string ref = column + "_ref";
  const TelemetryColumnSpec* ref_spec = findTelemetryColumn(ref);
  const bool has_ref = ref_spec && ref_spec->group == TelemetryGroup::Reference;
  FigurePanel p{column, shown + " [" + labelUnit(spec->unit) + "]", has_ref ? ref : ""};
  p.unwrap = spec->group == TelemetryGroup::Attitude || spec->group == TelemetryGroup::Swing ||
             spec->group == TelemetryGroup::Hinge;
  if (column == col("alpha") || column == col("hinge_alpha")) {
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
  for (std::string_view c :
       {col("beta"), col("y"), col("y_ref"), col("wind_x"), col("wind_y"), col("wind_z")}) {
    if (contains(header, std::string(c))) out.emplace_back(c);
  }
  return out;
}

std::vector<FigurePanel> defaultPanels(const std::vector<TelemetryColumns>& runs) {
  // Below these the lateral motion is numerical crumbs of a planar flight, not worth a panel.
  constexpr double kStill_rad = 0.01, kStill_m = 0.05, kCalm_m_s = 1e-9;
  const std::string beta(col("beta")), y(col("y")), y_ref(col("y_ref"));
  bool three_d = false;
  std::vector<std::string> wind;
  for (const TelemetryColumns& r : runs) {
    three_d = three_d || (r.has(beta) && r.maxAbs(beta) > kStill_rad) ||
              (r.has(y) && r.maxExcursion(y) > kStill_m) ||
              (r.has(y_ref) && r.maxExcursion(y_ref) > kStill_m);
    for (std::string_view v : kWindColumns) {
      const std::string c(v);
      if (r.has(c) && r.maxAbs(c) > kCalm_m_s && !contains(wind, c)) wind.push_back(c);
    }
  }
  // The paper's panels, with y after x and beta after alpha in 3-D, then the wind.
  std::vector<std::string> columns;
  for (std::string_view c : kPaperColumns) {
    if (c == col("thrust") && three_d) columns.push_back(beta);
    if (c == col("pitch") && three_d) columns.push_back(y);
    columns.emplace_back(c);
  }
  for (std::string_view v : kWindColumns) {
    if (contains(wind, std::string(v))) columns.emplace_back(v);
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
