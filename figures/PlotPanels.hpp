#pragma once
// The panels `slungsim plot` can draw: one per telemetry column (known columns with their
// symbol, unit and dashed reference), named groups of them, the default choice from what the
// runs contain, and legend labels without the prefix every run shares.

#include <string>
#include <vector>

#include "figures/GnuplotFigure.hpp"
#include "figures/TelemetryColumns.hpp"

namespace slungsim {

/// A named set of panels (`--panels position,swing`).
struct PanelGroup {
  std::string name;
  std::string doc;
  std::vector<std::string> columns;
};

/// position, velocity, attitude, rates, swing, wind, drag, rotors, command, reference, paper.
const std::vector<PanelGroup>& panelGroups();

/// The panel of one telemetry column: a known column gets its symbol and unit, its dashed
/// reference (x, y, z, vx, vy, vz), angle unwrapping (attitude and rod angles) and the hinge
/// stop (alpha, hinge_alpha); any other column a panel labelled with its name.
FigurePanel panelForColumn(const std::string& column);

/// The panels for `names` (group names, column names of `header`, or the paper's symbols
/// theta and u for pitch and thrust; in order, each column once). Throws std::invalid_argument for
/// an unknown name, with the closest group or column.
std::vector<FigurePanel> selectPanels(const std::vector<std::string>& names,
                                      const std::vector<std::string>& header);

/// The columns defaultPanels() looks at (those of them in `header`).
std::vector<std::string> featureColumns(const std::vector<std::string>& header);

/// The paper's panels (z, x, theta, alpha, u), plus y and beta when any run moves in 3-D (|beta|
/// above 0.01 rad, or y or y_ref moving more than 5 cm), plus each wind component that is
/// non-zero in any run. `runs` must
/// hold featureColumns() of their header.
std::vector<FigurePanel> defaultPanels(const std::vector<TelemetryColumns>& runs);

/// The labels without the prefix they all share, cut just after a space or '/' so that every
/// label keeps a word of its own; `common` (if given) receives that prefix without its trailing
/// separators. With fewer than two labels, or no such cut, the labels are returned unchanged.
std::vector<std::string> withoutCommonPrefix(const std::vector<std::string>& labels,
                                             std::string* common = nullptr);

}  // namespace slungsim
