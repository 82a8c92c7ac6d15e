#pragma once
// Paper-style time-series figures of telemetry.csv files, drawn by gnuplot.
//
// The figure is a multiplot of panels stacked over a shared time axis (by default the paper's
// Figs. 2-5 layout: z, x, theta, alpha, u against t, references dashed). Several runs can be
// overlaid; each gets its own colour and a legend entry. Columns are looked up by name in each
// CSV's header, so a missing column is reported before gnuplot runs. The terminal follows the
// output's extension (.png pngcairo, .svg svg, .pdf pdfcairo). gnuplot draws into FILE.tmp*,
// which is renamed to FILE only after gnuplot succeeded: a half-written figure never exists
// under the final name.

#include <string>
#include <vector>

namespace slungsim {

/// One panel: a telemetry column against t, optionally with a dashed reference column.
struct FigurePanel {
  std::string column;      ///< CSV column plotted solid, e.g. "alpha"
  std::string ylabel;      ///< axis label, e.g. "α [rad]"
  std::string ref_column;  ///< CSV column plotted dashed (empty: none), e.g. "z_ref"
  double scale = 1.0;      ///< value multiplier (unit conversion for display)
};

/// One overlaid run.
struct FigureRun {
  std::string csv_path;  ///< telemetry.csv
  std::string label;     ///< legend text
};

class GnuplotFigure {
 public:
  /// The paper's panels: z (z_ref dashed), x (x_ref dashed), pitch θ, slung angle α, thrust u.
  static std::vector<FigurePanel> paperPanels();

  explicit GnuplotFigure(std::string title = "", std::vector<FigurePanel> panels = paperPanels());

  void addRun(const std::string& csv_path, const std::string& label);
  /// Pixel size for PNG (SVG uses the same numbers as its size; PDF converts at 100 px/inch).
  void setSize(int width_px, int height_px);
  /// The program to run (default: $SLUNGSIM_GNUPLOT or "gnuplot", looked up on PATH).
  void setGnuplotExecutable(std::string executable);

  const std::vector<FigureRun>& runs() const { return runs_; }

  /// The gnuplot script that draws into `gnuplot_output_path` with the terminal chosen from
  /// `figure_path`'s extension. Throws std::invalid_argument for no runs, an unknown extension,
  /// an unreadable CSV or a missing column (naming the file, the column and the columns there).
  std::string script(const std::string& figure_path, const std::string& gnuplot_output_path) const;

  /// Draws the figure to `figure_path` (atomically, see above). Throws std::invalid_argument for
  /// bad inputs (see script()) and std::runtime_error if gnuplot is missing or fails (with
  /// gnuplot's own error text).
  void write(const std::string& figure_path) const;

  /// The gnuplot terminal for a figure path: "pngcairo", "svg" or "pdfcairo"; throws
  /// std::invalid_argument for any other extension.
  static std::string terminalFor(const std::string& figure_path);

 private:
  std::string title_;
  std::vector<FigurePanel> panels_;
  std::vector<FigureRun> runs_;
  int width_px_ = 1000;
  int height_px_ = 1250;
  std::string gnuplot_;
};

}  // namespace slungsim
