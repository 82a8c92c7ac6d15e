#include "figures/GnuplotFigure.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "figures/GnuplotRunner.hpp"

namespace slungsim {
namespace {

using gnuplot::quoted;

std::vector<std::string> csvHeader(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument("cannot read telemetry file " + csv_path);
  std::string line;
  if (!std::getline(in, line)) {
    throw std::invalid_argument("telemetry file " + csv_path + " is empty (no header row)");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> names;
  std::stringstream ss(line);
  std::string name;
  while (std::getline(ss, name, ',')) names.push_back(name);
  return names;
}

/// 1-based column number of `name` in `header`; throws naming the file and the known columns.
int columnNumber(const std::vector<std::string>& header, const std::string& name,
                 const std::string& csv_path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    std::string known;
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw std::invalid_argument("telemetry file " + csv_path + " has no column '" + name +
                                "' (columns: " + known + ")");
  }
  return static_cast<int>(it - header.begin()) + 1;
}

std::string usingClause(int t_col, int y_col, double scale) {
  std::ostringstream u;
  u << "using " << t_col << ":";
  if (scale == 1.0) {
    u << y_col;
  } else {
    u << "(column(" << y_col << ")*" << scale << ")";
  }
  return u.str();
}

}  // namespace

std::vector<FigurePanel> GnuplotFigure::paperPanels() {
  return {{"z", "z [m]", "z_ref"},
          {"x", "x [m]", "x_ref"},
          {"pitch", "θ [rad]", ""},
          {"alpha", "α [rad]", ""},
          {"thrust", "u [N]", ""}};
}

GnuplotFigure::GnuplotFigure(std::string title, std::vector<FigurePanel> panels)
    : title_(std::move(title)), panels_(std::move(panels)) {
  if (panels_.empty()) throw std::invalid_argument("a figure needs at least one panel");
  gnuplot_ = gnuplot::defaultExecutable();
}

void GnuplotFigure::addRun(const std::string& csv_path, const std::string& label) {
  runs_.push_back({csv_path, label});
}

void GnuplotFigure::setSize(int width_px, int height_px) {
  if (width_px < 100 || height_px < 100) {
    throw std::invalid_argument("figure size must be at least 100x100 px");
  }
  width_px_ = width_px;
  height_px_ = height_px;
}

void GnuplotFigure::setGnuplotExecutable(std::string executable) {
  gnuplot_ = std::move(executable);
}

std::string GnuplotFigure::terminalFor(const std::string& figure_path) {
  return gnuplot::terminalFor(figure_path);
}

std::string GnuplotFigure::script(const std::string& figure_path,
                                  const std::string& gnuplot_output_path) const {
  if (runs_.empty()) throw std::invalid_argument("a figure needs at least one run");
  const std::string terminal = terminalFor(figure_path);

  // Resolve every column before writing anything.
  struct Columns {
    int t;
    std::vector<int> value, ref;  // ref: 0 = none
  };
  std::vector<Columns> cols;
  for (const FigureRun& run : runs_) {
    const std::vector<std::string> header = csvHeader(run.csv_path);
    Columns c{columnNumber(header, "t", run.csv_path), {}, {}};
    for (const FigurePanel& p : panels_) {
      c.value.push_back(columnNumber(header, p.column, run.csv_path));
      c.ref.push_back(p.ref_column.empty() ? 0 : columnNumber(header, p.ref_column, run.csv_path));
    }
    cols.push_back(std::move(c));
  }

  std::ostringstream s;
  s << "set encoding utf8\n";
  s << gnuplot::terminalLine(terminal, width_px_, height_px_);
  s << "set output " << quoted(gnuplot_output_path) << "\n"
    << "set datafile separator ','\n"
    << "set grid lc rgb '#d0d0d0'\n"
    << "set lmargin 10\nset rmargin 3\n"
    << "set multiplot layout " << panels_.size() << ",1";
  if (!title_.empty()) s << " title " << quoted(title_);
  s << "\n";
  const bool single = runs_.size() == 1;
  bool reference_titled = false;
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const FigurePanel& p = panels_[i];
    s << "set ylabel " << quoted(p.ylabel) << "\n";
    s << (i + 1 == panels_.size() ? "set xlabel 't [s]'\n" : "unset xlabel\n");
    if (i == 0) {
      s << "set key outside top center horizontal\n";
    } else {
      s << "unset key\n";
    }
    s << "plot ";
    bool first_item = true;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const std::string colour = gnuplot::paletteColour(r);
      const std::string file = quoted(runs_[r].csv_path);
      if (!first_item) s << ", \\\n     ";
      first_item = false;
      s << file << " " << usingClause(cols[r].t, cols[r].value[i], p.scale)
        << " skip 1 with lines lw 1.6 lc rgb '" << colour << "' title " << quoted(runs_[r].label);
      if (cols[r].ref[i] != 0) {
        s << ", \\\n     " << file << " " << usingClause(cols[r].t, cols[r].ref[i], p.scale)
          << " skip 1 with lines dt 2 lw 1.3 lc rgb '" << (single ? "#000000" : colour) << "' ";
        if (!reference_titled && i == 0) {
          s << "title 'reference (dashed)'";
          reference_titled = true;
        } else {
          s << "notitle";
        }
      }
    }
    s << "\n";
  }
  s << "unset multiplot\nset output\n";
  return s.str();
}

void GnuplotFigure::write(const std::string& figure_path) const {
  gnuplot::draw(gnuplot_, figure_path,
                [&](const std::string& tmp_output) { return script(figure_path, tmp_output); });
}

}  // namespace slungsim
