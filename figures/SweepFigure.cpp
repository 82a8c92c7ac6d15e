#include "figures/SweepFigure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "figures/GnuplotRunner.hpp"

namespace slungsim {
namespace {

using gnuplot::quoted;

/// Exact decimal text of a value for the data blocks.
std::string exact(double v) {
  std::ostringstream s;
  s.precision(std::numeric_limits<double>::max_digits10);
  s << v;
  return s.str();
}

/// Short text of a value for labels.
std::string shortText(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

/// `set xtics (...)` (or ytics) at every value of the axis, labelled with its cell text; only
/// for a category axis or a few numeric values (a random sweep's hundred values use auto tics).
std::string ticsAt(const SweepAxis& axis, const std::string& which) {
  if (axis.numeric && axis.labels.size() > 10) return "";
  std::string s = "set " + which + " (";
  for (std::size_t i = 0; i < axis.labels.size(); ++i) {
    s += (i ? ", " : "") + quoted(axis.labels[i]) + " " + exact(axis.values[i]);
  }
  return s + ")\n";
}

/// "n = 5 runs per point" or "n = 3-5 runs per point".
std::string perPoint(const std::vector<const SweepStats*>& stats) {
  int lo = std::numeric_limits<int>::max(), hi = 0;
  for (const SweepStats* s : stats) {
    lo = std::min(lo, s->count);
    hi = std::max(hi, s->count);
  }
  const std::string n =
      lo == hi ? std::to_string(lo) : std::to_string(lo) + "–" + std::to_string(hi);
  return "n = " + n + (hi == 1 ? " run" : " runs") + " per point";
}

/// A y tick format with enough digits to tell the ticks apart when the values differ only far
/// behind the point (seeds of a nearly deterministic run): "%.4g" ... "%.12g".
std::string tickFormat(const SweepLines& lines) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SweepSeries& s : lines.series) {
    for (const auto& p : s.points) {
      if (p) lo = std::min(lo, p->min), hi = std::max(hi, p->max);
    }
  }
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  int digits = 4;
  if (hi > lo && magnitude > 0.0) {
    digits = std::clamp(static_cast<int>(std::ceil(std::log10(magnitude / (hi - lo)))) + 2, 4, 12);
  }
  return "'%." + std::to_string(digits) + "g'";
}

}  // namespace

SweepFigure::SweepFigure(const ResultsTable& table, SweepPlotSpec spec)
    : source_(table.source), spec_(std::move(spec)), gnuplot_(gnuplot::defaultExecutable()) {
  if (!spec_.hue_key.empty() && !spec_.heatmap_key.empty()) {
    throw std::invalid_argument(
        "--hue and --heatmap do not go together: a heat map shows the "
        "mean over its two keys, give the second one as --heatmap");
  }
  for (const std::string* other : {&spec_.hue_key, &spec_.heatmap_key}) {
    if (!other->empty() && *other == spec_.x_key) {
      throw std::invalid_argument("--x and " +
                                  std::string(other == &spec_.hue_key ? "--hue" : "--heatmap") +
                                  " name the same column '" + spec_.x_key + "'");
    }
  }
  if (isHeatmap()) {
    if (spec_.force_log_x) throw std::invalid_argument("--logx does not apply to a heat map");
    grid_ = aggregateGrid(table, spec_);
  } else {
    lines_ = aggregateLines(table, spec_);
  }
}

void SweepFigure::setSize(int width_px, int height_px) {
  if (width_px < 100 || height_px < 100) {
    throw std::invalid_argument("figure size must be at least 100x100 px");
  }
  width_px_ = width_px;
  height_px_ = height_px;
}

std::string SweepFigure::note() const {
  return (isHeatmap() ? grid_.skipped : lines_.skipped).note(spec_.y_metric);
}

std::string SweepFigure::axisLabel(const std::string& column) {
  static const std::pair<const char*, const char*> kUnits[] = {{"_m_s_rad", "m/(s·rad)"},
                                                               {"_1_s", "1/s"},
                                                               {"_rad_s", "rad/s"},
                                                               {"_m_s", "m/s"},
                                                               {"_N2m2s", "N²·m²·s"},
                                                               {"_N2s", "N²·s"},
                                                               {"_Nm", "N·m"},
                                                               {"_m2", "m²"},
                                                               {"_rad", "rad"},
                                                               {"_kg", "kg"},
                                                               {"_hz", "Hz"},
                                                               {"_N", "N"},
                                                               {"_s", "s"},
                                                               {"_m", "m"}};
  for (const auto& [suffix, unit] : kUnits) {
    const std::string tail(suffix);
    if (column.size() > tail.size() && column.ends_with(tail)) return column + " [" + unit + "]";
  }
  return column;
}

std::string SweepFigure::subtitle() const {
  std::vector<const SweepStats*> stats;
  if (isHeatmap()) {
    for (const auto& c : grid_.cells) {
      if (c) stats.push_back(&*c);
    }
  } else {
    for (const SweepSeries& s : lines_.series) {
      for (const auto& p : s.points) {
        if (p) stats.push_back(&*p);
      }
    }
  }
  const std::string what = isHeatmap() ? "cell: mean" : "line: mean, band: min–max";
  return what + " over the runs sharing the point (" + perPoint(stats) + "); " +
         std::filesystem::path(source_).filename().string();
}

std::string SweepFigure::script(const std::string& figure_path,
                                const std::string& gnuplot_output_path) const {
  const std::string terminal = gnuplot::terminalFor(figure_path);
  std::string title = title_;
  if (title.empty()) {
    title = spec_.y_metric + " against " + spec_.x_key;
    if (!spec_.hue_key.empty()) title += ", by " + spec_.hue_key;
    if (isHeatmap()) title += " and " + spec_.heatmap_key;
  }
  std::ostringstream s;
  s << "set encoding utf8\n"
    << gnuplot::terminalLine(terminal, width_px_, height_px_) << "set output "
    << quoted(gnuplot_output_path) << "\n"
    << "set title " << quoted(title) << " . \"\\n\" . " << quoted(subtitle());
  if (const std::string left_out = note(); !left_out.empty()) {
    s << " . \"\\n\" . " << quoted(left_out);
  }
  s << "\nset xlabel " << quoted(axisLabel(spec_.x_key)) << "\n";
  s << (isHeatmap() ? heatmapBody() : linesBody()) << "set output\n";
  return s.str();
}

std::string SweepFigure::linesBody() const {
  std::ostringstream s;
  s << "set ylabel " << quoted(axisLabel(spec_.y_metric)) << "\n"
    << "set format y " << tickFormat(lines_)
    << "\nset xlabel offset 0, 0.4\nset bmargin "
    // room for the tick labels, the x label and the key below (two entries a row)
    << 4.5 + 1.4 * static_cast<double>((lines_.series.size() + 2) / 2) << "\n"
    << "set grid lc rgb '#d8d8d8'\nset offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n"
    << "set key below center horizontal Left reverse width 2 spacing 1.3\n";
  if (lines_.log_x) s << "set logscale x\nset format x '%g'\n";
  if (lines_.x.numeric) s << "set autoscale xfix\n";  // the data's range plus the offsets
  s << ticsAt(lines_.x, "xtics");
  if (!lines_.x.numeric) s << "set xrange [-0.5:" << lines_.x.labels.size() - 0.5 << "]\n";
  for (std::size_t h = 0; h < lines_.series.size(); ++h) {
    s << "$s" << h << " << EOD\n";
    for (std::size_t i = 0; i < lines_.x.labels.size(); ++i) {
      if (const auto& p = lines_.series[h].points[i]) {
        s << exact(lines_.x.values[i]) << " " << exact(p->mean) << " " << exact(p->min) << " "
          << exact(p->max) << " " << p->count << "\n";
      }
    }
    s << "EOD\n";
  }
  s << "plot ";
  for (std::size_t h = 0; h < lines_.series.size(); ++h) {
    const std::string colour = gnuplot::paletteColour(h);
    const std::string label =
        spec_.hue_key.empty() ? "mean" : spec_.hue_key + " = " + lines_.series[h].hue_label;
    s << (h ? ", \\\n     " : "") << "$s" << h << " using 1:3:4 with filledcurves fc rgb '"
      << colour << "' fs transparent solid 0.18 noborder notitle, \\\n     $s" << h
      << " using 1:2 with linespoints lw 2 pt 7 ps 1.1 lc rgb '" << colour << "' title "
      << quoted(label);
  }
  s << ", \\\n     keyentry with filledcurves fc rgb '#909090' fs transparent solid 0.3 "
       "noborder title 'min–max over runs'\n";
  return s.str();
}

std::string SweepFigure::heatmapBody() const {
  const std::size_t nx = grid_.x.labels.size(), ny = grid_.y.labels.size();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& c : grid_.cells) {
    if (c) lo = std::min(lo, c->mean), hi = std::max(hi, c->mean);
  }
  std::ostringstream s;
  s << "set ylabel " << quoted(axisLabel(spec_.heatmap_key)) << "\n"
    << "set cblabel " << quoted("mean " + axisLabel(spec_.y_metric)) << "\n"
    << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
    << "set xrange [-0.5:" << nx - 0.5 << "]\nset yrange [-0.5:" << ny - 0.5 << "]\n"
    << "set tics out nomirror\nunset key\n";
  SweepAxis x = grid_.x, y = grid_.y;  // cells sit at positions 0, 1, 2, ... on both axes
  for (std::size_t i = 0; i < nx; ++i) x.values[i] = static_cast<double>(i);
  for (std::size_t i = 0; i < ny; ++i) y.values[i] = static_cast<double>(i);
  x.numeric = y.numeric = false;
  s << ticsAt(x, "xtics") << ticsAt(y, "ytics") << "$grid << EOD\n";
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const auto& c = grid_.at(ix, iy);
      s << ix << " " << iy << " " << (c ? exact(c->mean) : "NaN") << "\n";
    }
  }
  s << "EOD\n$labels << EOD\n";
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const auto& c = grid_.at(ix, iy);
      if (!c) {
        s << ix << " " << iy << " \"no value\" " << 0x808080 << "\n";
        continue;
      }
      const bool dark = hi > lo && (c->mean - lo) / (hi - lo) < 0.55;  // viridis' dark half
      s << ix << " " << iy << " " << shortText(c->mean) << " " << (dark ? 0xFFFFFF : 0x000000)
        << "\n";
    }
  }
  s << "EOD\nplot $grid using 1:2:3 with image, \\\n"
    << "     $labels using 1:2:3:4 with labels tc rgb variable\n";
  return s.str();
}

void SweepFigure::write(const std::string& figure_path) const {
  gnuplot::draw(gnuplot_, figure_path,
                [&](const std::string& tmp_output) { return script(figure_path, tmp_output); });
}

}  // namespace slungsim
