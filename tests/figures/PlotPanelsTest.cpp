// PlotPanels: groups expand to their columns, unknown names get a suggestion, the default
// panels follow what the runs contain, and legends lose the prefix every run shares.

#include "figures/PlotPanels.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "figures/TelemetryFiles.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kHeader = {"t",     "x",      "y",      "z",     "pitch",
                                          "alpha", "beta",   "thrust", "x_ref", "y_ref",
                                          "z_ref", "wind_x", "wind_y", "wind_z"};

std::vector<std::string> columnsOf(const std::vector<FigurePanel>& panels) {
  std::vector<std::string> out;
  for (const FigurePanel& p : panels) out.push_back(p.column);
  return out;
}

/// A telemetry file (every column): a swing alpha, beta = beta_amp sin, y drifting at y_rate,
/// wind_y = wind, the rest as in a hover.
TelemetryColumns run(double beta_amp, double y_rate, double wind) {
  const fs::path csv = fs::temp_directory_path() /
                       ("slungsim-panels-" + std::to_string(::getpid())) / "telemetry.csv";
  test::writeTelemetry(csv, 101, 10.0, [&](const std::string& c, double t) {
    if (c == "x" || c == "x_ref") return 2.0;
    if (c == "y") return y_rate * t;
    if (c == "z" || c == "z_ref") return 5.0;
    if (c == "alpha") return 0.1 * std::cos(7 * t);
    if (c == "beta") return beta_amp * std::sin(7 * t);
    if (c == "thrust") return 6.9;
    if (c == "wind_y") return wind;
    return 0.0;
  });
  TelemetryColumns c = TelemetryColumns::read(csv.string(), featureColumns(kHeader));
  fs::remove_all(csv.parent_path());
  return c;
}

TEST(PlotPanels, GroupsExpandToTheirColumnsAndEachColumnComesOnce) {
  const auto panels = selectPanels({"swing", "alpha", "position", "thrust"}, kHeader);
  EXPECT_EQ(columnsOf(panels),
            (std::vector<std::string>{"alpha", "beta", "x", "y", "z", "thrust"}));
  EXPECT_EQ(panels[0].limit, M_PI / 4) << "the hinge stop is drawn on alpha";
  EXPECT_TRUE(panels[0].unwrap);
  EXPECT_TRUE(panels[1].unwrap) << "beta unwrapped too";
  EXPECT_EQ(panels[1].limit, 0.0) << "no stop on the beta hinge";
  EXPECT_EQ(panels[3].ref_column, "y_ref") << "positions carry their dashed reference";
}

TEST(PlotPanels, EveryGroupNamesOnlyRealTelemetryColumns) {
  // The documented telemetry columns (README, "Telemetry")
  const std::vector<std::string> telemetry = {"t",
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
  for (const PanelGroup& g : panelGroups()) {
    for (const FigurePanel& p : selectPanels({g.name}, telemetry)) {
      EXPECT_NE(std::find(telemetry.begin(), telemetry.end(), p.column), telemetry.end())
          << g.name << ": " << p.column;
      if (!p.ref_column.empty()) {
        EXPECT_NE(std::find(telemetry.begin(), telemetry.end(), p.ref_column), telemetry.end());
      }
    }
  }
}

TEST(PlotPanels, AnUnknownNameIsAnErrorWithTheClosestGroupOrColumn) {
  try {
    selectPanels({"alpha", "wnd"}, kHeader);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--panels 'wnd': no such panel group or telemetry column; did you mean "
                        "'wind'?"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("groups: position, velocity"), std::string::npos) << what;
  }
  EXPECT_THROW(selectPanels({"bta"}, kHeader), std::invalid_argument);
  EXPECT_THROW(selectPanels({}, kHeader), std::invalid_argument);
}

TEST(PlotPanels, DefaultIsThePapersPanelsForAPlanarCalmRun) {
  const auto panels = defaultPanels({run(0.0, 0.0, 0.0)});
  EXPECT_EQ(columnsOf(panels), (std::vector<std::string>{"z", "x", "pitch", "alpha", "thrust"}));
}

TEST(PlotPanels, DefaultAddsYAndBetaForLateralMotionAndTheWindThatBlows) {
  // GIVEN one planar calm run and one with a 0.2 rad beta swing, a y drift and wind along y
  const auto panels = defaultPanels({run(0.0, 0.0, 0.0), run(0.2, 0.0, 0.0)});
  EXPECT_EQ(columnsOf(panels),
            (std::vector<std::string>{"z", "x", "y", "pitch", "alpha", "beta", "thrust"}));
  const auto drift = defaultPanels({run(0.0, 1.0, -8.0)});
  EXPECT_EQ(columnsOf(drift), (std::vector<std::string>{"z", "x", "y", "pitch", "alpha", "beta",
                                                        "thrust", "wind_y"}));
  // ... but numerical crumbs of a planar flight (1 mrad, 1 mm) add nothing
  EXPECT_EQ(defaultPanels({run(1e-3, 1e-4, 0.0)}).size(), 5u);
}

TEST(PlotPanels, LegendsLoseTheWordsEveryRunShares) {
  std::string common;
  EXPECT_EQ(
      withoutCommonPrefix({"abrupt-stop / sliding-mode", "abrupt-stop / pid-cascade"}, &common),
      (std::vector<std::string>{"sliding-mode", "pid-cascade"}));
  EXPECT_EQ(common, "abrupt-stop");
  // the cut is at a word boundary, and every label keeps a word of its own
  EXPECT_EQ(withoutCommonPrefix({"hover / sliding-mode", "hover / sliding-mode [paper-literal]"}),
            (std::vector<std::string>{"sliding-mode", "sliding-mode [paper-literal]"}));
  EXPECT_EQ(withoutCommonPrefix({"hover-pid", "hover-lqr"}),
            (std::vector<std::string>{"hover-pid", "hover-lqr"}));
  EXPECT_EQ(withoutCommonPrefix({"same / name", "same / name"}),
            (std::vector<std::string>{"same / name", "same / name"}));
  EXPECT_EQ(withoutCommonPrefix({"only / one"}), (std::vector<std::string>{"only / one"}));
  EXPECT_EQ(withoutCommonPrefix({"out/a/x", "out/a/y"}, &common),
            (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(common, "out/a");
}

}  // namespace
}  // namespace slungsim
