#pragma once
// The drag study's figure: the swing decay rate sigma against the payload's C_d*A, one line per
// (mean wind speed V, alpha-feedback gain k_alpha), and dashed beside each windy line the linear
// estimate of the drag damping, rho C_d A V / (2 m), added to that line's drag-free rate
// (sigma at C_d*A = 0; the estimate alone where that rate is missing). The data go to a
// whitespace-separated file (one block per line, described in its comments) that the gnuplot
// script reads, so what is drawn can be checked and re-plotted. A log y axis when the rates
// span more than a decade (the alpha feedback's ~4.5 1/s next to drag's ~0.2 1/s).

#include <string>
#include <vector>

namespace slungsim {

struct DecaySeries {
  double wind_speed_m_s = 0.0;
  double k_alpha_m_s_rad = 0.0;
  std::vector<double> cd_area_m2;      ///< ascending
  std::vector<double> decay_rate_1_s;  ///< NaN where the fit had too few peaks
};

class DragDecayFigure {
 public:
  /// `air_density_kg_m3` and `mass_kg` (the slung mass) enter the estimate; both > 0.
  DragDecayFigure(std::string title, double air_density_kg_m3, double mass_kg);

  /// Throws std::invalid_argument if the two lists differ in length or are empty.
  void addSeries(DecaySeries series);
  void setGnuplotExecutable(std::string executable) { gnuplot_ = std::move(executable); }

  /// rho C_d A V / (2 m) [1/s].
  double estimate_1_s(double cd_area_m2, double wind_speed_m_s) const;
  /// Whether any series has a finite rate (else there is nothing to draw).
  bool hasData() const;

  /// The data file: per series a block "cd_area_m2 decay_rate_1_s estimate_1_s dashed_1_s",
  /// blocks separated by two blank lines (gnuplot's `index`), NaN where there is no value.
  std::string dataText() const;
  /// The script drawing into `gnuplot_output_path` from the data file at `data_path`.
  std::string script(const std::string& figure_path, const std::string& gnuplot_output_path,
                     const std::string& data_path) const;
  /// Draws the figure atomically from the data file already written at `data_path`.
  void write(const std::string& figure_path, const std::string& data_path) const;

 private:
  std::string title_;
  double rho_kg_m3_, mass_kg_;
  std::vector<DecaySeries> series_;
  std::string gnuplot_;
};

}  // namespace slungsim
