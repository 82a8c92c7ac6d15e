// The plot panels take their columns, units and groups from the telemetry column table
// (engine/TelemetrySchema.hpp): the labels, dashed references, unwrapping and the hinge stop of
// every column are those the panels had when they kept their own copy of the names (the table
// below is that copy, as it was), and every group is a schema group's columns in file order.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/Telemetry.hpp"
#include "figures/PlotPanels.hpp"

namespace slungsim {
namespace {

struct Expected {
  const char* column;
  const char* ylabel;
  const char* ref;
  bool unwrap;
  bool hinge_stop;
};

// figures/PlotPanels.cpp's knownColumns() before the schema (git 1c06d33).
const std::vector<Expected> kBefore = {
    {"x", "x [m]", "x_ref", false, false},
    {"y", "y [m]", "y_ref", false, false},
    {"z", "z [m]", "z_ref", false, false},
    {"vx", "v_x [m/s]", "vx_ref", false, false},
    {"vy", "v_y [m/s]", "vy_ref", false, false},
    {"vz", "v_z [m/s]", "vz_ref", false, false},
    {"roll", "φ [rad]", "", true, false},
    {"pitch", "θ [rad]", "", true, false},
    {"yaw", "ψ [rad]", "", true, false},
    {"p", "p [rad/s]", "", false, false},
    {"q", "q [rad/s]", "", false, false},
    {"r", "r [rad/s]", "", false, false},
    {"alpha", "α [rad]", "", true, true},
    {"alpha_dot", "dα/dt [rad/s]", "", false, false},
    {"beta", "β [rad]", "", true, false},
    {"beta_dot", "dβ/dt [rad/s]", "", false, false},
    {"hinge_alpha", "hinge α [rad]", "", true, true},
    {"thrust", "u [N]", "", false, false},
    {"tau_roll", "τ_φ [N·m]", "", false, false},
    {"tau_pitch", "τ_θ [N·m]", "", false, false},
    {"tau_yaw", "τ_ψ [N·m]", "", false, false},
    {"f1", "f1 [N]", "", false, false},
    {"f2", "f2 [N]", "", false, false},
    {"f3", "f3 [N]", "", false, false},
    {"f4", "f4 [N]", "", false, false},
    {"x_ref", "x_ref [m]", "", false, false},
    {"y_ref", "y_ref [m]", "", false, false},
    {"z_ref", "z_ref [m]", "", false, false},
    {"vx_ref", "v_x,ref [m/s]", "", false, false},
    {"vy_ref", "v_y,ref [m/s]", "", false, false},
    {"vz_ref", "v_z,ref [m/s]", "", false, false},
    {"mass_x", "mass x [m]", "", false, false},
    {"mass_y", "mass y [m]", "", false, false},
    {"mass_z", "mass z [m]", "", false, false},
    {"wind_x", "wind x [m/s]", "", false, false},
    {"wind_y", "wind y [m/s]", "", false, false},
    {"wind_z", "wind z [m/s]", "", false, false},
    {"wind_mass_x", "wind at mass x [m/s]", "", false, false},
    {"wind_mass_y", "wind at mass y [m/s]", "", false, false},
    {"wind_mass_z", "wind at mass z [m/s]", "", false, false},
    {"drag_vehicle_x", "drag vehicle x [N]", "", false, false},
    {"drag_vehicle_y", "drag vehicle y [N]", "", false, false},
    {"drag_vehicle_z", "drag vehicle z [N]", "", false, false},
    {"drag_mass_x", "drag mass x [N]", "", false, false},
    {"drag_mass_y", "drag mass y [N]", "", false, false},
    {"drag_mass_z", "drag mass z [N]", "", false, false},
};

TEST(PlotPanelsSchema, EveryColumnKeepsItsLabelReferenceAndUnwrapping) {
  ASSERT_EQ(kBefore.size() + 1, telemetryColumns().size());  // all but t
  for (const Expected& e : kBefore) {
    const FigurePanel p = panelForColumn(e.column);
    EXPECT_EQ(p.column, e.column);
    EXPECT_EQ(p.ylabel, e.ylabel) << e.column;
    EXPECT_EQ(p.ref_column, e.ref) << e.column;
    EXPECT_EQ(p.unwrap, e.unwrap) << e.column;
    EXPECT_EQ(p.limit, e.hinge_stop ? M_PI / 4 : 0.0) << e.column;
  }
  // Columns outside the fixed panels: labelled with their name.
  for (const char* other : {"t", "tension", "link1_x", "not_a_column"}) {
    const FigurePanel p = panelForColumn(other);
    EXPECT_EQ(p.ylabel, other);
    EXPECT_EQ(p.ref_column, "");
  }
}

TEST(PlotPanelsSchema, GroupsAreTheSchemasGroupsInFileOrder) {
  auto columnsOf = [](const std::string& group) {
    for (const PanelGroup& g : panelGroups()) {
      if (g.name == group) return g.columns;
    }
    return std::vector<std::string>{};
  };
  EXPECT_EQ(columnsOf("swing"), (std::vector<std::string>{"alpha", "beta"}));
  EXPECT_EQ(columnsOf("wind"), (std::vector<std::string>{"wind_x", "wind_y", "wind_z"}));
  EXPECT_EQ(columnsOf("drag"),
            (std::vector<std::string>{"drag_vehicle_x", "drag_vehicle_y", "drag_vehicle_z",
                                      "drag_mass_x", "drag_mass_y", "drag_mass_z"}));
  EXPECT_EQ(columnsOf("paper"), (std::vector<std::string>{"z", "x", "pitch", "alpha", "thrust"}));
  for (const PanelGroup& g : panelGroups()) {
    ASSERT_FALSE(g.columns.empty()) << g.name;
    for (const std::string& c : g.columns) {
      ASSERT_NE(findTelemetryColumn(c), nullptr) << g.name << ": " << c;
    }
    if (g.name == "paper") continue;
    // Every column of the group's schema group, in file order.
    const TelemetryGroup group = findTelemetryColumn(g.columns.front())->group;
    std::vector<std::string> expected;
    for (const TelemetryColumn& c : telemetryColumns()) {
      if (c.group == group) expected.push_back(c.name);
    }
    EXPECT_EQ(g.columns, expected) << g.name;
  }
}

}  // namespace
}  // namespace slungsim
