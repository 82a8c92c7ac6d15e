#include "figures/DragDecayFigure.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "figures/GnuplotRunner.hpp"

namespace slungsim {
namespace {

using gnuplot::quoted;

std::string number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;  // shortest exact text
  return std::string(buf, end);
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string labelOf(const DecaySeries& s) {
  return "V = " + shortNumber(s.wind_speed_m_s) + " m/s, k_α = " + shortNumber(s.k_alpha_m_s_rad);
}

/// sigma at C_d*A = 0 of a series (its drag-free rate), NaN if it has none.
double dragFree(const DecaySeries& s) {
  for (std::size_t i = 0; i < s.cd_area_m2.size(); ++i) {
    if (s.cd_area_m2[i] == 0.0) return s.decay_rate_1_s[i];
  }
  return NAN;
}

bool anyFinite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

DragDecayFigure::DragDecayFigure(std::string title, double air_density_kg_m3, double mass_kg)
    : title_(std::move(title)), rho_kg_m3_(air_density_kg_m3), mass_kg_(mass_kg) {
  if (!(air_density_kg_m3 > 0.0) || !(mass_kg > 0.0)) {
    throw std::invalid_argument("drag figure: air density and mass must be > 0");
  }
  gnuplot_ = gnuplot::defaultExecutable();
}

void DragDecayFigure::addSeries(DecaySeries series) {
  if (series.cd_area_m2.empty() || series.cd_area_m2.size() != series.decay_rate_1_s.size()) {
    throw std::invalid_argument("drag figure: a series needs one rate per C_d*A value");
  }
  series_.push_back(std::move(series));
}

double DragDecayFigure::estimate_1_s(double cd_area_m2, double wind_speed_m_s) const {
  return rho_kg_m3_ * cd_area_m2 * wind_speed_m_s / (2.0 * mass_kg_);
}

bool DragDecayFigure::hasData() const {
  return std::any_of(series_.begin(), series_.end(),
                     [](const DecaySeries& s) { return anyFinite(s.decay_rate_1_s); });
}

std::string DragDecayFigure::dataText() const {
  std::ostringstream s;
  s << "# " << title_ << "\n# estimate_1_s = rho C_d A V / (2 m), rho = " << number(rho_kg_m3_)
    << " kg/m^3, m = " << number(mass_kg_)
    << " kg; dashed_1_s = the series' rate at C_d*A = 0 plus the estimate (the estimate alone "
       "where that rate is missing)\n";
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const DecaySeries& d = series_[k];
    if (k > 0) s << "\n\n";
    const double base = dragFree(d);
    s << "# index " << k << ": wind_speed_m_s " << number(d.wind_speed_m_s) << " k_alpha_m_s_rad "
      << number(d.k_alpha_m_s_rad) << "\n# cd_area_m2 decay_rate_1_s estimate_1_s dashed_1_s\n";
    for (std::size_t i = 0; i < d.cd_area_m2.size(); ++i) {
      const double e = estimate_1_s(d.cd_area_m2[i], d.wind_speed_m_s);
      s << number(d.cd_area_m2[i]) << " " << number(d.decay_rate_1_s[i]) << " " << number(e) << " "
        << number((std::isfinite(base) ? base : 0.0) + e) << "\n";
    }
  }
  return s.str();
}

std::string DragDecayFigure::script(const std::string& figure_path,
                                    const std::string& gnuplot_output_path,
                                    const std::string& data_path) const {
  const std::string terminal = gnuplot::terminalFor(figure_path);
  double lo = INFINITY, hi = 0.0;
  for (const DecaySeries& d : series_) {
    for (double v : d.decay_rate_1_s) {
      if (std::isfinite(v) && v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  std::ostringstream s;
  s << "set encoding utf8\n"
    << gnuplot::terminalLine(terminal, 1000, 700) << "set output " << quoted(gnuplot_output_path)
    << "\nset title " << quoted(title_) << "\nset xlabel 'payload C_d·A [m²]'\n"
    << "set ylabel 'swing decay rate σ [1/s]'\nset grid lc rgb '#d8d8d8'\n"
    << "set key below center horizontal Left reverse width 2 spacing 1.3\n"
    << "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\nset bmargin "
    << 5 + 1.4 * static_cast<double>((series_.size() + 3) / 2) << "\n";
  if (hi > 10.0 * lo) s << "set logscale y\nset format y '%g'\nset autoscale yfix\n";
  s << "plot ";
  bool first = true, any_dashed = false;
  for (std::size_t k = 0; k < series_.size(); ++k) {
    const DecaySeries& d = series_[k];
    if (!anyFinite(d.decay_rate_1_s)) continue;
    const std::string colour = gnuplot::paletteColour(k);
    s << (first ? "" : ", \\\n     ") << quoted(data_path) << " index " << k
      << " using 1:2 with linespoints lw 2 pt 7 ps 1.1 lc rgb '" << colour << "' title "
      << quoted(labelOf(d));
    first = false;
    if (d.wind_speed_m_s > 0.0) {
      s << ", \\\n     " << quoted(data_path) << " index " << k
        << " using 1:4 with lines dt 2 lw 1.5 lc rgb '" << colour << "' notitle";
      any_dashed = true;
    }
  }
  if (any_dashed) {
    s << ", \\\n     keyentry with lines dt 2 lw 1.5 lc rgb '#606060' title "
      << quoted("dashed: drag-free rate + ρ C_d A V / (2 m)");
  }
  s << "\nset output\n";
  return s.str();
}

void DragDecayFigure::write(const std::string& figure_path, const std::string& data_path) const {
  if (!hasData()) throw std::invalid_argument("drag figure: no decay rate to draw");
  gnuplot::draw(gnuplot_, figure_path, [&](const std::string& tmp_output) {
    return script(figure_path, tmp_output, data_path);
  });
}

}  // namespace slungsim
