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
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/Telemetry.hpp"
#include "studies/DragStudyReport.hpp"
#include "studies/SweepRunner.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

using drag_study::kAbruptStop;
using drag_study::kInitialSwing;

constexpr double kPi = 3.14159265358979323846;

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

/// Where the study's sweep runs: DIR/sweep, or without a DIR a new empty folder of this call's
/// own under the temporary folder (mkdtemp: two studies at once, or a folder left by a process
/// whose pid came back, never share it), removed again when the study ends.
class SweepFolder {
 public:
  explicit SweepFolder(const std::string& out_dir) {
    if (!out_dir.empty()) {
      path_ = std::filesystem::path(out_dir) / "sweep";
      return;
    }
    std::string name =
        (std::filesystem::temp_directory_path() / "slungsim-drag-study-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder " + name + ": " +
                               std::strerror(errno));
    }
    path_ = name;
    scratch_ = true;
  }
  ~SweepFolder() {
    std::error_code ec;
    if (scratch_) std::filesystem::remove_all(path_, ec);
  }
  SweepFolder(const SweepFolder&) = delete;
  SweepFolder& operator=(const SweepFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool scratch_ = false;
};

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

void checkOptions(const DragStudyOptions& options) {
  requireFiniteNonNegative(options.cd_area_m2, "drag study C_d*A values");
  requireFiniteNonNegative(options.wind_speeds_m_s, "drag study wind speeds");
  requireFiniteNonNegative(options.gains_m_s_rad, "drag study gains");
  if (options.threads < 1) throw std::invalid_argument("drag study threads must be >= 1");
}

/// The base scenario's drag coefficient of the mass, which maps C_d*A to a diameter.
double massCdOf(const Scenario& base, const DragStudyOptions& options) {
  const double mass_cd = base.setup.aero.drag.mass_cd;
  const bool any_drag = std::any_of(options.cd_area_m2.begin(), options.cd_area_m2.end(),
                                    [](double v) { return v > 0.0; });
  if (any_drag && !(mass_cd > 0.0)) {
    throw std::invalid_argument("drag study: drag.mass_cd of the base scenario must be > 0");
  }
  return mass_cd;
}

/// The grid points in the sweep's order: C_d*A, then wind speed, then gain (fastest).
std::vector<GridPoint> gridOf(const DragStudyOptions& options) {
  std::vector<GridPoint> grid;
  for (double cda : options.cd_area_m2) {
    for (double v : options.wind_speeds_m_s) {
      for (double k : options.gains_m_s_rad) grid.push_back({cda, v, k});
    }
  }
  return grid;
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
  checkOptions(options);
  const std::string path = options.scenario_path.empty()
                               ? defaultScenarioPath()
                               : ScenarioLoader::resolve(options.scenario_path);
  // Loading the base once validates the file and the user's overrides before any run.
  const Scenario base = ScenarioLoader::loadFile(path, options.overrides);
  const double mass_cd = massCdOf(base, options);
  const std::vector<GridPoint> grid = gridOf(options);
  // The runs are a sweep (studies/SweepRunner.hpp) in DIR/sweep: one run per grid point, in the
  // grid's order, each keeping its telemetry for the fit. Without a DIR, a temporary folder.
  const Experiment e = experiment(options, mass_cd);
  const std::vector<SweepRun> runs = expandRuns(e);
  validateRuns(e, runs);
  const SweepFolder sweep_dir(options.out_dir);
  SweepOptions sweep;
  sweep.out_dir = sweep_dir.path().string();
  sweep.jobs = options.threads;
  sweep.stop_requested = options.stop_requested;
  (void)runSweep(e, runs, sweep);

  DragStudyResult out;
  for (const PointResult& r :
       analyseSweep(e, runs, sweep_dir.path(), path, grid, mass_cd, options)) {
    out.interrupted = out.interrupted || r.interrupted;
    for (const DragStudyCase& c : r.cases) out.cases.push_back(c);
  }
  const double mass_kg = base.setup.payload.mass_kg;
  const double rho_kg_m3 = base.setup.aero.drag.air_density_kg_m3;
  out.csv = drag_study::csvText(out.cases);
  out.markdown = drag_study::markdownText(options, path, out.cases, mass_kg, rho_kg_m3);
  if (!options.out_dir.empty()) drag_study::writeOutputs(options, out, mass_kg, rho_kg_m3);
  return out;
}

}  // namespace slungsim
