#include "studies/DragStudy.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/OutputFiles.hpp"
#include "engine/Telemetry.hpp"
#include "figures/DragDecayFigure.hpp"
#include "studies/SweepRunner.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kInitialSwing = "initial_swing";
constexpr const char* kAbruptStop = "abrupt_stop";

struct GridPoint {
  double cd_area_m2, wind_speed_m_s, k_alpha_m_s_rad;
};

struct PointResult {
  std::vector<DragStudyCase> cases;
  bool interrupted = false;
};

std::string fmt(double v) {
  return formatNumber(v);
}

/// The sphere diameter that gives `cd_area_m2` at drag coefficient `mass_cd`.
double diameterFor(double cd_area_m2, double mass_cd) {
  return cd_area_m2 > 0.0 ? std::sqrt(4.0 * cd_area_m2 / (kPi * mass_cd)) : 0.0;
}

void requireFiniteNonNegative(const std::vector<double>& values, const char* what) {
  if (values.empty()) throw std::invalid_argument(std::string(what) + ": the list is empty");
  for (double v : values) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string(what) + ": expected finite values >= 0, got " +
                                  fmt(v));
    }
  }
}

/// alpha(t) of a finished run, from its telemetry.csv (numbers read back to the same doubles).
struct Series {
  std::vector<double> t_s, alpha_rad;
};

Series readAlpha(const std::filesystem::path& csv_path) {
  std::ifstream in(csv_path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + csv_path.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv_path.string() + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t_col = column("t"), a_col = column("alpha");
  Series out;
  while (std::getline(in, line)) {
    double t = 0.0, a = 0.0;
    std::size_t col = 0, at = 0;
    while (at <= line.size() && col <= std::max(t_col, a_col)) {
      const std::size_t end = std::min(line.find(',', at), line.size());
      if (col == t_col) t = std::strtod(line.c_str() + at, nullptr);
      if (col == a_col) a = std::strtod(line.c_str() + at, nullptr);
      at = end + 1;
      ++col;
    }
    if (!out.t_s.empty() && !(t > out.t_s.back())) continue;  // the final sample may repeat
    out.t_s.push_back(t);
    out.alpha_rad.push_back(a);
  }
  return out;
}

PointResult analysePoint(const Scenario& sc, const Series& series, RunStatus status, double t_end_s,
                         double mass_cd, const GridPoint& p, const DragStudyOptions& options) {
  const double diameter_m = diameterFor(p.cd_area_m2, mass_cd);
  const std::vector<double>& t_s = series.t_s;
  const std::vector<double>& alpha = series.alpha_rad;
  const auto reference = makeReference(sc.reference);
  const std::vector<double> stops = reference->abruptChangeTimes_s(
      sc.setup.sim.duration_s, 1.0 / sc.setup.sim.rates.logRate_hz());
  const double swing_end_s = sc.reference.kind == ReferenceSpec::Kind::Setpoint
                                 ? t_end_s
                                 : std::min(t_end_s, sc.reference.start_s);

  PointResult result;
  result.interrupted = status == RunStatus::Interrupted;
  auto addCase = [&](const char* excitation, double start_s, double end_s) {
    DragStudyCase c;
    c.excitation = excitation;
    c.cd_area_m2 = p.cd_area_m2;
    c.mass_cd = mass_cd;
    c.mass_diameter_m = diameter_m;
    c.wind_speed_m_s = p.wind_speed_m_s;
    c.k_alpha_m_s_rad = p.k_alpha_m_s_rad;
    c.window_start_s = start_s;
    c.window_end_s = end_s;
    DecayFitOptions fit = options.fit;
    fit.start_s = start_s;
    fit.end_s = end_s;
    // The initial swing is released from rest at t = 0: that sample is its first turning point.
    fit.start_is_extremum = std::string(excitation) == kInitialSwing && start_s == 0.0 &&
                            sc.setup.vehicles[0].initial.alpha_rate_rad_s == 0.0;
    // After the stop the rod typically comes off its pi/4 stop: the first half-cycle is not a
    // free decay, so require one more peak there (two half-cycles) before quoting a rate.
    if (std::string(excitation) == kAbruptStop) {
      fit.min_amplitudes = std::max(fit.min_amplitudes, 3);
    }
    c.fit = DecayFit::fit(t_s, alpha, fit);
    c.status = status;
    result.cases.push_back(std::move(c));
  };
  addCase(kInitialSwing, 0.0, swing_end_s);
  if (!stops.empty()) {
    const double end_s = stops.size() > 1 ? std::min(stops[1], t_end_s) : t_end_s;
    addCase(kAbruptStop, std::min(stops.front() + options.stop_fit_delay_s, end_s), end_s);
  }
  return result;
}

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

std::string cell(double v, int precision) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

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
    os << "## " << excitation << "\n\n| C_d*A [m^2] (D [mm]) |";
    for (double v : options.wind_speeds_m_s) {
      for (double k : options.gains_m_s_rad) os << " V=" << fmt(v) << ", k=" << fmt(k) << " |";
    }
    os << "\n|---|";
    for (std::size_t i = 0; i < options.wind_speeds_m_s.size() * options.gains_m_s_rad.size();
         ++i) {
      os << "---|";
    }
    os << "\n";
    for (double cda : options.cd_area_m2) {
      const DragStudyCase* first = nullptr;
      std::ostringstream row;
      for (double v : options.wind_speeds_m_s) {
        for (double k : options.gains_m_s_rad) {
          for (const DragStudyCase* c : it->second) {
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
    double peak = 0.0;
    for (const DragStudyCase* c : it->second) peak = std::max(peak, c->fit.peak_abs_rad);
    os << "\nLargest |alpha| in these windows: " << cell(peak, 3) << " rad.\n\n";
  }
  int failed = 0;
  for (const DragStudyCase& c : cases) failed += c.status != RunStatus::Completed ? 1 : 0;
  os << "Cases: " << cases.size() << " (" << failed << " not completed).\n";
  return os.str();
}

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

/// DIR/drag_study.csv and .md, and with figures each excitation's .dat (renamed in together),
/// then the figures drawn from them.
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

/// A new empty folder of this call's own under the temporary folder (mkdtemp: two studies at
/// once, or a folder left by a process whose pid came back, never share it).
std::filesystem::path scratchFolder() {
  std::string name =
      (std::filesystem::temp_directory_path() / "slungsim-drag-study-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary folder " + name + ": " +
                             std::strerror(errno));
  }
  return name;
}

/// Each grid point's cases, fitted from its run's telemetry in the sweep folder; a run that did
/// not complete (interrupted) gives none.
std::vector<PointResult> analyseSweep(const Experiment& e, const std::vector<SweepRun>& runs,
                                      const std::filesystem::path& sweep_dir,
                                      const std::string& path, const std::vector<GridPoint>& grid,
                                      double mass_cd, const DragStudyOptions& options) {
  const std::string hash = experimentHash(e, runs);
  std::vector<PointResult> results(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const SweepRun& run = runs[i];
    if (!runIsComplete(sweep_dir.string(), run, hash)) {
      results[i].interrupted = true;
      continue;
    }
    const std::filesystem::path dir = sweep_dir / "runs" / run.id;
    const auto summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    const Scenario sc = ScenarioLoader::loadFile(path, run.overrides);
    results[i] =
        analysePoint(sc, readAlpha(dir / "telemetry.csv"),
                     runStatusFromString(summary.at("status").get<std::string>()),
                     summary.at("simulated_time_s").get<double>(), mass_cd, grid[i], options);
  }
  return results;
}

}  // namespace

const std::vector<std::string>& DragStudy::columns() {
  static const std::vector<std::string> cols = {
      "excitation",      "cd_area_m2",      "mass_cd",        "mass_diameter_m",
      "wind_speed_m_s",  "k_alpha_m_s_rad", "decay_rate_1_s", "decay_rate_logdec_1_s",
      "damped_period_s", "amplitudes_used", "peak_alpha_rad", "window_start_s",
      "window_end_s",    "status"};
  return cols;
}

std::string DragStudy::defaultScenarioPath() {
  return std::string(SLUNGSIM_WORLDS_DIR) + "/drag-study.yaml";
}

Experiment DragStudy::experiment(const DragStudyOptions& options, double mass_cd) {
  Experiment e;
  e.name = "drag-study";
  e.source_path = "slungsim study drag";
  e.base = options.scenario_path.empty() ? "drag-study" : options.scenario_path;
  e.base_path = options.scenario_path.empty() ? defaultScenarioPath()
                                              : ScenarioLoader::resolve(options.scenario_path);
  e.fixed_set = options.overrides;
  SweptKey diameter{"drag.mass_diameter_m", {}}, wind{"wind.mean.speed_m_s", {}},
      gain{"controller.gains.k_alpha_m_s_rad", {}};
  for (double cda : options.cd_area_m2) diameter.values.push_back(fmt(diameterFor(cda, mass_cd)));
  for (double v : options.wind_speeds_m_s) wind.values.push_back(fmt(v));
  for (double k : options.gains_m_s_rad) gain.values.push_back(fmt(k));
  e.grid = {diameter, wind, gain};
  e.keep_telemetry = true;
  return e;
}

DragStudyResult DragStudy::run(const DragStudyOptions& options) {
  requireFiniteNonNegative(options.cd_area_m2, "drag study C_d*A values");
  requireFiniteNonNegative(options.wind_speeds_m_s, "drag study wind speeds");
  requireFiniteNonNegative(options.gains_m_s_rad, "drag study gains");
  if (options.threads < 1) throw std::invalid_argument("drag study threads must be >= 1");
  const std::string path = options.scenario_path.empty()
                               ? defaultScenarioPath()
                               : ScenarioLoader::resolve(options.scenario_path);
  // Loading the base once validates the file and the user's overrides before any run.
  const Scenario base = ScenarioLoader::loadFile(path, options.overrides);
  const double mass_cd = base.setup.aero.drag.mass_cd;
  const bool any_drag = std::any_of(options.cd_area_m2.begin(), options.cd_area_m2.end(),
                                    [](double v) { return v > 0.0; });
  if (any_drag && !(mass_cd > 0.0)) {
    throw std::invalid_argument("drag study: drag.mass_cd of the base scenario must be > 0");
  }

  std::vector<GridPoint> grid;
  for (double cda : options.cd_area_m2) {
    for (double v : options.wind_speeds_m_s) {
      for (double k : options.gains_m_s_rad) grid.push_back({cda, v, k});
    }
  }
  // The runs are a sweep (studies/SweepRunner.hpp) in DIR/sweep: one run per grid point, in the
  // grid's order, each keeping its telemetry for the fit. Without a DIR, a temporary folder.
  const Experiment e = experiment(options, mass_cd);
  const std::vector<SweepRun> runs = expandRuns(e);
  validateRuns(e, runs);
  const bool scratch = options.out_dir.empty();
  const std::filesystem::path sweep_dir =
      scratch ? scratchFolder() : std::filesystem::path(options.out_dir) / "sweep";
  struct RemoveScratch {
    std::filesystem::path dir;
    ~RemoveScratch() {
      std::error_code ec;
      if (!dir.empty()) std::filesystem::remove_all(dir, ec);
    }
  } remove_scratch{scratch ? sweep_dir : std::filesystem::path()};
  SweepOptions sweep;
  sweep.out_dir = sweep_dir.string();
  sweep.jobs = options.threads;
  sweep.stop_requested = options.stop_requested;
  (void)runSweep(e, runs, sweep);

  const std::vector<PointResult> results =
      analyseSweep(e, runs, sweep_dir, path, grid, mass_cd, options);

  DragStudyResult out;
  for (const PointResult& r : results) {
    out.interrupted = out.interrupted || r.interrupted;
    for (const DragStudyCase& c : r.cases) out.cases.push_back(c);
  }
  out.csv = csvText(out.cases);
  out.markdown = markdownText(options, path, out.cases, base.setup.payload.mass_kg,
                              base.setup.aero.drag.air_density_kg_m3);
  if (!options.out_dir.empty()) {
    writeOutputs(options, out, base.setup.payload.mass_kg, base.setup.aero.drag.air_density_kg_m3);
  }
  return out;
}

}  // namespace slungsim
