#pragma once
// The drag-effect study (issue 3): how much does drag on the slung mass damp the swing, compared
// with the paper's alpha feedback? For every (payload C_d*A, wind speed, alpha-feedback gain) the
// base scenario is run once with --set style overrides, as one sweep (studies/SweepRunner.hpp,
// the runs in DIR/sweep); that run holds both excitations (worlds/drag-study.yaml):
//   "initial_swing": the swing from alpha(0), over [0, reference start) (the hover before the
//   ramp); "abrupt_stop":   the swing after the reference's first abrupt stop, to the end of the
//   run.
// Each excitation is one case (one CSV row) with the decay rate of alpha fitted by DecayFit.
// C_d*A maps to the sphere diameter at the base scenario's drag.mass_cd: D = sqrt(4 CdA / (pi
// C_d)).

#include <atomic>
#include <string>
#include <vector>

#include "engine/RunResult.hpp"
#include "studies/DecayFit.hpp"
#include "studies/Experiment.hpp"

namespace slungsim {

struct DragStudyOptions {
  std::string scenario_path;           ///< base scenario; empty = worlds/drag-study.yaml
  std::vector<std::string> overrides;  ///< user --set key=value, applied before the grid's
  std::vector<double> cd_area_m2 = {0.0, 5e-4, 1e-3, 2e-3, 5e-3};  ///< payload C_d*A [m^2]
  std::vector<double> wind_speeds_m_s = {0.0, 5.0, 10.0};          ///< mean wind [m/s]
  std::vector<double> gains_m_s_rad = {0.0, 1.0};                  ///< k_alpha
  std::string out_dir;  ///< empty = none; else DIR/drag_study.csv + .md, renamed in together
  int threads = 2;      ///< worker threads; results do not depend on it
  /// Also DIR/drag_study_<excitation>.png (decay rate vs C_d*A, the linear drag estimate
  /// dashed) and its data, DIR/drag_study_<excitation>.dat.
  bool figures = true;
  const std::atomic<bool>* stop_requested = nullptr;
  DecayFitOptions fit;  ///< start_s / end_s are set per excitation
  /// The abrupt-stop fit starts this long after the stop: until the vehicle has finished braking
  /// and overshooting, its motion drives the swing and the peaks are not a free decay.
  double stop_fit_delay_s = 2.0;
};

struct DragStudyCase {
  std::string excitation;  ///< "initial_swing" or "abrupt_stop"
  double cd_area_m2 = 0.0;
  double mass_cd = 0.0;
  double mass_diameter_m = 0.0;
  double wind_speed_m_s = 0.0;
  double k_alpha_m_s_rad = 0.0;
  double window_start_s = 0.0, window_end_s = 0.0;
  DecayEstimate fit;  ///< decay rate, log-decrement cross-check, peak |alpha| in the window
  RunStatus status = RunStatus::Completed;
};

struct DragStudyResult {
  std::vector<DragStudyCase> cases;  ///< grid order: CdA, then wind, then gain, then excitation
  std::string csv;
  std::string markdown;
  bool interrupted = false;
};

class DragStudy {
 public:
  /// Throws ScenarioError / std::invalid_argument for a bad scenario, override or grid value.
  static DragStudyResult run(const DragStudyOptions& options);
  /// The study's runs as an experiment (the default options give
  /// studies/experiments/drag-study.yaml): C_d*A as the sphere diameter at `mass_cd`, then wind
  /// speed, then gain, every run keeping its telemetry.
  static Experiment experiment(const DragStudyOptions& options, double mass_cd);
  /// The CSV columns, in file order.
  static const std::vector<std::string>& columns();
  static std::string defaultScenarioPath();
};

}  // namespace slungsim
