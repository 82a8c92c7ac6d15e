#include "figures/GnuplotFigure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/TelemetrySchema.hpp"
#include "figures/GnuplotRunner.hpp"
#include "figures/TelemetryColumns.hpp"

namespace slungsim {
namespace {

using gnuplot::quoted;

constexpr const char* kMarkerColour = "#707070";
constexpr const char* kLimitColour = "#b03030";
/// Every run's reference is drawn dashed in this one colour, its key entry too (a reference in
/// a run's colour read as that run; in the key it took the first run's colour).
constexpr const char* kReferenceColour = "#000000";

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

/// One run's data as drawn: in the time window, scaled, angles unwrapped.
struct GnuplotFigure::RunData {
  std::vector<double> t;
  std::vector<std::vector<double>> value, ref;  ///< per panel; ref empty without a reference
  std::vector<double> stops_s;                  ///< stops inside the window
};

GnuplotFigure::GnuplotFigure(std::string title, std::vector<FigurePanel> panels)
    : title_(std::move(title)), panels_(std::move(panels)) {
  if (panels_.empty()) throw std::invalid_argument("a figure needs at least one panel");
  gnuplot_ = gnuplot::defaultExecutable();
}

void GnuplotFigure::addRun(const std::string& csv_path, const std::string& label,
                           std::vector<double> stop_times_s) {
  runs_.push_back({csv_path, label, std::move(stop_times_s)});
}

void GnuplotFigure::setSize(int width_px, int height_px) {
  if (width_px < 100 || height_px < 100) {
    throw std::invalid_argument("figure size must be at least 100x100 px");
  }
  width_px_ = width_px;
  height_px_ = height_px;
}

void GnuplotFigure::setTimeWindow(double from_s, double to_s) {
  // An open side is an infinity (`plot --to 2` alone); NaN (no order) and an empty window fail.
  if (!(from_s < to_s)) {
    throw std::invalid_argument("time window: expected finite --from < --to, got " +
                                number(from_s) + " and " + number(to_s));
  }
  from_s_ = from_s;
  to_s_ = to_s;
}

void GnuplotFigure::setGnuplotExecutable(std::string executable) {
  gnuplot_ = std::move(executable);
}

std::string GnuplotFigure::terminalFor(const std::string& figure_path) {
  return gnuplot::terminalFor(figure_path);
}

std::vector<GnuplotFigure::RunData> GnuplotFigure::loadRuns() const {
  std::vector<RunData> out;
  for (const FigureRun& run : runs_) {
    std::vector<std::string> names;
    for (const FigurePanel& p : panels_) {
      names.push_back(p.column);
      if (!p.ref_column.empty()) names.push_back(p.ref_column);
    }
    const TelemetryColumns columns = TelemetryColumns::read(run.csv_path, names);
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < columns.rows(); ++i) {
      if (columns.t()[i] >= from_s_ && columns.t()[i] <= to_s_) rows.push_back(i);
    }
    if (rows.empty()) {
      throw std::invalid_argument("telemetry file " + run.csv_path + " has no samples in [" +
                                  number(from_s_) + ", " + number(to_s_) + "] s");
    }
    const std::string t_column(telemetryColumnName("t"));
    auto pick = [&](const std::string& name, double scale, bool unwrap) {
      const std::vector<double>& raw = name == t_column ? columns.t() : columns.column(name);
      const std::vector<double> all = unwrap ? unwrapAngles(raw) : raw;
      std::vector<double> v;
      for (std::size_t i : rows) v.push_back(all[i] * scale);
      return v;
    };
    RunData d;
    d.t = pick(t_column, 1.0, false);
    for (const FigurePanel& p : panels_) {
      d.value.push_back(pick(p.column, p.scale, p.unwrap));
      d.ref.push_back(p.ref_column.empty() ? std::vector<double>()
                                           : pick(p.ref_column, p.scale, p.unwrap));
    }
    for (double s : run.stop_times_s) {
      if (s >= d.t.front() && s <= d.t.back()) d.stops_s.push_back(s);
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::string GnuplotFigure::panelScript(std::size_t i, const std::vector<RunData>& data,
                                       std::size_t first, std::size_t last) const {
  const FigurePanel& p = panels_[i];
  std::ostringstream s;
  s << "unset arrow\nunset label\nset ylabel " << quoted(p.ylabel) << "\n"
    << (i + 1 == panels_.size() ? "set xlabel 't [s]'\n" : "unset xlabel\n")
    // The key below the last panel: above the first one gnuplot sets it right under the
    // multiplot title, and a key of several runs ran into it.
    << (i + 1 == panels_.size() ? "set key outside bottom center horizontal height 1.5\n"
                                : "unset key\n");
  std::set<double> stops;
  double peak = 0.0;
  for (std::size_t r = first; r < last; ++r) {
    stops.insert(data[r].stops_s.begin(), data[r].stops_s.end());
    for (double v : data[r].value[i]) peak = std::max(peak, std::isfinite(v) ? std::abs(v) : 0.0);
  }
  for (double t : stops) {
    s << "set arrow from " << number(t) << ", graph 0 to " << number(t)
      << ", graph 1 nohead dt 3 lw 1.2 lc rgb '" << kMarkerColour << "' back\n";
    if (i == 0) {
      s << "set label 'stop' at " << number(t) << ", graph 0 offset character 0.4, character 0.7"
        << " tc rgb '" << kMarkerColour << "'\n";
    }
  }
  const bool limit = p.limit > 0.0 && peak >= 0.5 * p.limit;
  if (limit && !p.limit_label.empty()) {
    s << "set label " << quoted(p.limit_label) << " at graph 0.01, first " << number(p.limit)
      << " offset character 0, character 0.6 tc rgb '" << kLimitColour << "'\n";
  }
  s << "plot ";
  bool any_reference = false;  // in any panel: the key (on the last panel) names the dashes
  for (std::size_t r = first; r < last; ++r) {
    for (const auto& ref : data[r].ref) any_reference = any_reference || !ref.empty();
  }
  for (std::size_t r = first; r < last; ++r) {
    const std::string colour = gnuplot::paletteColour(r - first);
    if (r != first) s << ", \\\n     ";
    s << "$run" << r << " using 1:" << 2 + 2 * i << " with lines lw 1.6 lc rgb '" << colour
      << "' title " << quoted(runs_[r].label);
    if (data[r].ref[i].empty()) continue;
    s << ", \\\n     $run" << r << " using 1:" << 3 + 2 * i << " with lines dt 2 lw 1.3 lc rgb '"
      << kReferenceColour << "' notitle";
  }
  if (any_reference && i + 1 == panels_.size()) {
    s << ", \\\n     NaN with lines dt 2 lw 1.3 lc rgb '" << kReferenceColour
      << "' title 'reference (dashed)'";
  }
  if (limit) {
    for (double sign : {1.0, -1.0}) {
      s << ", \\\n     " << number(sign * p.limit) << " with lines dt 4 lw 1.2 lc rgb '"
        << kLimitColour << "' notitle";
    }
  }
  s << "\n";
  return s.str();
}

std::string GnuplotFigure::script(const std::string& figure_path,
                                  const std::string& gnuplot_output_path) const {
  if (runs_.empty()) throw std::invalid_argument("a figure needs at least one run");
  const std::string terminal = terminalFor(figure_path);
  const std::vector<RunData> data = loadRuns();  // every input error before anything is drawn

  const std::size_t groups = (runs_.size() + kMaxRunsPerColumn - 1) / kMaxRunsPerColumn;
  const std::size_t per_group = (runs_.size() + groups - 1) / groups;
  const int width = width_px_ > 0 ? width_px_ : static_cast<int>(groups == 1 ? 1000 : 650 * groups);
  const int height = height_px_ > 0 ? height_px_ : static_cast<int>(150 + 220 * panels_.size());
  double t0 = data.front().t.front(), t1 = data.front().t.back();
  for (const RunData& d : data) t0 = std::min(t0, d.t.front()), t1 = std::max(t1, d.t.back());
  if (!(t1 > t0)) t1 = t0 + 1.0;

  std::ostringstream s;
  s << "set encoding utf8\n" << gnuplot::terminalLine(terminal, width, height);
  s << "set output " << quoted(gnuplot_output_path) << "\n";
  for (std::size_t r = 0; r < data.size(); ++r) {
    s << "$run" << r << " << EOD\n";
    for (std::size_t k = 0; k < data[r].t.size(); ++k) {
      s << number(data[r].t[k]);
      for (std::size_t i = 0; i < panels_.size(); ++i) {
        s << " " << number(data[r].value[i][k]) << " "
          << (data[r].ref[i].empty() ? "NaN" : number(data[r].ref[i][k]));
      }
      s << "\n";
    }
    s << "EOD\n";
  }
  s << "set grid lc rgb '#d0d0d0'\nset lmargin 10\nset rmargin 3\n"
    << "set xrange [" << number(t0) << ":" << number(t1) << "]\n"
    << "set multiplot layout " << panels_.size() << "," << groups << " columnsfirst";
  if (!title_.empty()) s << " title " << quoted(title_);
  s << "\n";
  for (std::size_t g = 0; g < groups; ++g) {
    const std::size_t first = g * per_group, last = std::min(runs_.size(), first + per_group);
    for (std::size_t i = 0; i < panels_.size(); ++i) s << panelScript(i, data, first, last);
  }
  s << "unset multiplot\nset output\n";
  return s.str();
}

void GnuplotFigure::write(const std::string& figure_path) const {
  gnuplot::draw(gnuplot_, figure_path,
                [&](const std::string& tmp_output) { return script(figure_path, tmp_output); });
}

}  // namespace slungsim
