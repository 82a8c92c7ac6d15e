#pragma once
// Time-series figures of telemetry.csv files, drawn by gnuplot.
//
// The figure is a multiplot of panels stacked over a shared time axis (by default the paper's
// Figs. 2-5 layout: z, x, theta, alpha, u against t, references dashed). Several runs can be
// overlaid; each gets its own colour and a legend entry; more than kMaxRunsPerColumn runs become
// small multiples (one column of panels per group of runs). Columns are looked up by name in
// each CSV's header and read here (so a missing column is reported before gnuplot runs), angles
// are unwrapped, an optional time window is cut, and the data go to gnuplot inline. Abrupt stops
// given with a run are drawn as dotted vertical markers in every panel; a panel with a limit
// (the hinge stop) draws +-limit once its data come within half of it. The terminal follows the
// output's extension (.png pngcairo, .svg svg, .pdf pdfcairo). gnuplot draws into FILE.tmp*,
// which is renamed to FILE only after gnuplot succeeded: a half-written figure never exists
// under the final name.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace slungsim {

/// One panel: a telemetry column against t, optionally with a dashed reference column.
struct FigurePanel {
  std::string column;            ///< CSV column plotted solid, e.g. "alpha"
  std::string ylabel;            ///< axis label, e.g. "α [rad]"
  std::string ref_column;        ///< CSV column plotted dashed (empty: none), e.g. "z_ref"
  double scale = 1.0;            ///< value multiplier (unit conversion for display)
  bool unwrap = false;           ///< an angle: drawn continuous through +-pi
  double limit = 0.0;            ///< > 0: +-limit drawn (when the data reach half of it), e.g. pi/4
  std::string limit_label = "";  ///< text at the limit lines, e.g. "hinge stop ±π/4"
};

/// One overlaid run.
struct FigureRun {
  std::string csv_path;              ///< telemetry.csv
  std::string label;                 ///< legend text
  std::vector<double> stop_times_s;  ///< abrupt stops of its reference (vertical markers)
};

class GnuplotFigure {
 public:
  /// Runs per column of panels; more become small multiples side by side.
  static constexpr std::size_t kMaxRunsPerColumn = 5;

  /// The paper's panels: z (z_ref dashed), x (x_ref dashed), pitch θ, slung angle α, thrust u
  /// (PlotPanels.cpp: the same panels as `slungsim plot --panels z,x,pitch,alpha,thrust`).
  static std::vector<FigurePanel> paperPanels();

  explicit GnuplotFigure(std::string title = "", std::vector<FigurePanel> panels = paperPanels());

  void addRun(const std::string& csv_path, const std::string& label,
              std::vector<double> stop_times_s = {});
  /// Pixel size for PNG (SVG uses the same numbers as its size; PDF converts at 100 px/inch).
  /// Default: 1000 px wide per column of panels (650 with small multiples), 150 + 220 px per
  /// panel.
  void setSize(int width_px, int height_px);
  /// Only samples with from_s <= t <= to_s; either side may be open (-inf, +inf); throws
  /// std::invalid_argument for NaN or unless from_s < to_s.
  void setTimeWindow(double from_s, double to_s);
  /// The program to run (default: $SLUNGSIM_GNUPLOT or "gnuplot", looked up on PATH).
  void setGnuplotExecutable(std::string executable);

  const std::vector<FigureRun>& runs() const { return runs_; }
  const std::vector<FigurePanel>& panels() const { return panels_; }

  /// The gnuplot script that draws into `gnuplot_output_path` with the terminal chosen from
  /// `figure_path`'s extension. Throws std::invalid_argument for no runs, an unknown extension,
  /// an unreadable CSV, a missing column (naming the file, the column and the columns there) or
  /// a run without samples in the time window.
  std::string script(const std::string& figure_path, const std::string& gnuplot_output_path) const;

  /// Draws the figure to `figure_path` (atomically, see above). Throws std::invalid_argument for
  /// bad inputs (see script()) and std::runtime_error if gnuplot is missing or fails (with
  /// gnuplot's own error text).
  void write(const std::string& figure_path) const;

  /// The gnuplot terminal for a figure path: "pngcairo", "svg" or "pdfcairo"; throws
  /// std::invalid_argument for any other extension.
  static std::string terminalFor(const std::string& figure_path);

 private:
  struct RunData;
  std::vector<RunData> loadRuns() const;
  std::string panelScript(std::size_t panel, const std::vector<RunData>& data, std::size_t first,
                          std::size_t last) const;

  std::string title_;
  std::vector<FigurePanel> panels_;
  std::vector<FigureRun> runs_;
  int width_px_ = 0, height_px_ = 0;  ///< 0: from the layout
  double from_s_ = -std::numeric_limits<double>::infinity();
  double to_s_ = std::numeric_limits<double>::infinity();
  std::string gnuplot_;
};

}  // namespace slungsim
