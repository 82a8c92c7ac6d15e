#pragma once
// A metric of a sweep against a swept key, drawn by gnuplot from a results table:
// - lines: for each x value the mean over the rows sharing it (seeds, replicates) as a line with
//   points and the min-max over those rows as a shaded band, one line per --hue value with a
//   legend entry "KEY = value"; numeric x in numeric order, on a log axis when every x is > 0
//   and they span more than two decades (or when asked); other x values as categories;
// - a heat map: the mean metric over two keys, one cell per pair, each cell labelled with its
//   mean; cells without a usable run are left blank.
// Rows that are not `completed` or lack the metric are left out; note() says how many.
// Output type, exit-status and completeness checks and the atomic write are GnuplotRunner's.

#include <string>

#include "figures/ResultsTable.hpp"
#include "figures/SweepAggregate.hpp"

namespace slungsim {

class SweepFigure {
 public:
  /// Aggregates at once, so every input error (see aggregateLines()) is thrown here, before
  /// anything is written.
  SweepFigure(const ResultsTable& table, SweepPlotSpec spec);

  void setTitle(std::string title) { title_ = std::move(title); }
  /// Pixel size for PNG (SVG the same numbers; PDF at 100 px/inch); at least 100x100.
  void setSize(int width_px, int height_px);
  /// The program to run (default: $SLUNGSIM_GNUPLOT or "gnuplot").
  void setGnuplotExecutable(std::string executable) { gnuplot_ = std::move(executable); }

  bool isHeatmap() const { return !spec_.heatmap_key.empty(); }
  const SweepLines& lines() const { return lines_; }  ///< empty for a heat map
  const SweepGrid& grid() const { return grid_; }     ///< empty for lines
  /// Which rows were left out, e.g. "2 runs left out: 2 not completed (diverged 2)"; empty if
  /// none.
  std::string note() const;

  /// The gnuplot script drawing into `gnuplot_output_path` (terminal from `figure_path`).
  std::string script(const std::string& figure_path, const std::string& gnuplot_output_path) const;
  /// Draws the figure atomically; throws as gnuplot::draw().
  void write(const std::string& figure_path) const;

  /// An axis label from a column name, with the unit its suffix names:
  /// "payload.rod_length_m" -> "payload.rod_length_m [m]".
  static std::string axisLabel(const std::string& column);

 private:
  std::string linesBody() const;
  std::string heatmapBody() const;
  std::string subtitle() const;

  std::string source_;
  SweepPlotSpec spec_;
  SweepLines lines_;
  SweepGrid grid_;
  std::string title_;
  int width_px_ = 1000;
  int height_px_ = 650;
  std::string gnuplot_;
};

}  // namespace slungsim
