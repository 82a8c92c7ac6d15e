#include "studies/DragStudyReport.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "engine/OutputFiles.hpp"
#include "engine/Telemetry.hpp"
#include "figures/DragDecayFigure.hpp"

namespace slungsim::drag_study {
namespace {

std::string fmt(double v) {
  return formatNumber(v);
}

std::string cell(double v, int precision) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

/// The table of one excitation's decay rates: a row per C_d*A, a column per (wind speed, gain),
/// each rate with the linear drag estimate in brackets where there is drag and wind.
void markdownTable(std::ostringstream& os, const DragStudyOptions& options,
                   const std::vector<const DragStudyCase*>& cases, double mass_kg,
                   double rho_kg_m3) {
  os << "| C_d*A [m^2] (D [mm]) |";
  for (double v : options.wind_speeds_m_s) {
    for (double k : options.gains_m_s_rad) os << " V=" << fmt(v) << ", k=" << fmt(k) << " |";
  }
  os << "\n|---|";
  for (std::size_t i = 0; i < options.wind_speeds_m_s.size() * options.gains_m_s_rad.size(); ++i) {
    os << "---|";
  }
  os << "\n";
  for (double cda : options.cd_area_m2) {
    const DragStudyCase* first = nullptr;
    std::ostringstream row;
    for (double v : options.wind_speeds_m_s) {
      for (double k : options.gains_m_s_rad) {
        for (const DragStudyCase* c : cases) {
          if (c->cd_area_m2 == cda && c->wind_speed_m_s == v && c->k_alpha_m_s_rad == k) {
            if (!first) first = c;
            row << " " << cell(c->fit.decay_rate_1_s, 3);
            if (cda > 0.0 && v > 0.0) {
              row << " (" << cell(rho_kg_m3 * cda * v / (2.0 * mass_kg), 3) << ")";
            }
            row << " |";
          }
        }
      }
    }
    os << "| " << fmt(cda) << " (" << cell(first ? first->mass_diameter_m * 1000.0 : 0.0, 0)
       << ") |" << row.str() << "\n";
  }
}

}  // namespace

std::string markdownText(const DragStudyOptions& options, const std::string& path,
                         const std::vector<DragStudyCase>& cases, double mass_kg,
                         double rho_kg_m3) {
  std::ostringstream os;
  os << "# Drag-effect study\n\n"
     << "Base scenario `" << path << "`";
  if (!options.overrides.empty()) {
    os << " with";
    for (const std::string& s : options.overrides) os << " `--set " << s << "`";
  }
  os << ". Decay rate sigma [1/s] of the slung angle alpha: log-linear least-squares fit to the "
        "peaks of alpha about its equilibrium while the swing still crosses it "
        "(studies/DecayFit.hpp); `n/a` = too few peaks above the noise floor (2 needed for the "
        "initial swing, released from rest; 3 after the abrupt stop, where the rod first comes "
        "off its pi/4 stop). Columns: mean wind speed V [m/s] and "
        "alpha-feedback gain k_alpha [m/(s rad)]. In brackets: the linear estimate of the drag "
        "damping alone, rho C_dA V / (2 m), for a mass on a fixed hinge in a steady wind.\n\n";
  std::map<std::string, std::vector<const DragStudyCase*>> by_excitation;
  for (const DragStudyCase& c : cases) by_excitation[c.excitation].push_back(&c);
  for (const char* excitation : {kInitialSwing, kAbruptStop}) {
    const auto it = by_excitation.find(excitation);
    if (it == by_excitation.end()) continue;
    os << "## " << excitation << "\n\n";
    markdownTable(os, options, it->second, mass_kg, rho_kg_m3);
    double peak = 0.0;
    for (const DragStudyCase* c : it->second) peak = std::max(peak, c->fit.peak_abs_rad);
    os << "\nLargest |alpha| in these windows: " << cell(peak, 3) << " rad.\n\n";
  }
  int failed = 0;
  for (const DragStudyCase& c : cases) failed += c.status != RunStatus::Completed ? 1 : 0;
  os << "Cases: " << cases.size() << " (" << failed << " not completed).\n";
  return os.str();
}

namespace {

/// Writes each {path, contents} of `dir` to its temporary and renames them together only when
/// every one is complete (engine/OutputFiles.hpp): a full disk leaves neither a truncated file
/// nor half of the set under final names.
void writeFilesTogether(const std::string& dir,
                        const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::string, std::string>> pairs;  // (temporary, final)
  try {
    for (const auto& [path, contents] : files) {
      pairs.emplace_back(temporaryPathFor(path), path);
      writeTemporaryFile(pairs.back().first, contents);
    }
  } catch (...) {
    for (const auto& [tmp, path] : pairs) ::unlink(tmp.c_str());
    throw;
  }
  commitTogether(dir, pairs);
}

/// One figure per excitation with a decay rate to draw: decay rate against C_d*A, a line per
/// (wind speed, k_alpha) in the options' order, the linear drag estimate dashed
/// (figures/DragDecayFigure.hpp). Each comes with its data file, drag_study_<excitation>.dat.
std::vector<std::pair<std::string, DragDecayFigure>> figuresFor(
    const DragStudyOptions& options, const std::vector<DragStudyCase>& cases, double mass_kg,
    double rho_kg_m3) {
  std::vector<std::pair<std::string, DragDecayFigure>> out;
  for (const char* excitation : {kInitialSwing, kAbruptStop}) {
    std::string name = excitation;
    std::replace(name.begin(), name.end(), '_', ' ');
    DragDecayFigure figure("Swing decay rate against payload C_d·A: " + name, rho_kg_m3, mass_kg);
    for (double v : options.wind_speeds_m_s) {
      for (double k : options.gains_m_s_rad) {
        DecaySeries series{v, k, {}, {}};
        for (const DragStudyCase& c : cases) {
          if (c.excitation == excitation && c.wind_speed_m_s == v && c.k_alpha_m_s_rad == k) {
            series.cd_area_m2.push_back(c.cd_area_m2);
            series.decay_rate_1_s.push_back(c.fit.decay_rate_1_s);
          }
        }
        if (!series.cd_area_m2.empty()) figure.addSeries(std::move(series));
      }
    }
    // No figure without a decay to draw (e.g. every swing damped within one period).
    if (figure.hasData()) out.emplace_back(excitation, std::move(figure));
  }
  return out;
}

}  // namespace

std::string csvText(const std::vector<DragStudyCase>& cases) {
  std::ostringstream os;
  const auto& cols = DragStudy::columns();
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i];
  os << "\n";
  for (const DragStudyCase& c : cases) {
    os << c.excitation << "," << fmt(c.cd_area_m2) << "," << fmt(c.mass_cd) << ","
       << fmt(c.mass_diameter_m) << "," << fmt(c.wind_speed_m_s) << "," << fmt(c.k_alpha_m_s_rad)
       << "," << fmt(c.fit.decay_rate_1_s) << "," << fmt(c.fit.log_decrement_rate_1_s) << ","
       << fmt(c.fit.damped_period_s) << "," << c.fit.amplitudes_used << ","
       << fmt(c.fit.peak_abs_rad) << "," << fmt(c.window_start_s) << "," << fmt(c.window_end_s)
       << "," << toString(c.status) << "\n";
  }
  return os.str();
}

void writeOutputs(const DragStudyOptions& options, const DragStudyResult& out, double mass_kg,
                  double rho_kg_m3) {
  std::filesystem::create_directories(options.out_dir);
  std::vector<std::pair<std::string, std::string>> files = {
      {options.out_dir + "/drag_study.csv", out.csv},
      {options.out_dir + "/drag_study.md", out.markdown}};
  const auto figures = options.figures ? figuresFor(options, out.cases, mass_kg, rho_kg_m3)
                                       : std::vector<std::pair<std::string, DragDecayFigure>>();
  const std::string stem = options.out_dir + "/drag_study_";
  for (const auto& [excitation, figure] : figures) {
    files.emplace_back(stem + excitation + ".dat", figure.dataText());
  }
  writeFilesTogether(options.out_dir, files);
  for (const auto& [excitation, figure] : figures) {
    figure.write(stem + excitation + ".png", stem + excitation + ".dat");
  }
}

}  // namespace slungsim::drag_study
