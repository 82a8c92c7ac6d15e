#pragma once
// `slungsim reproduce`: runs the paper's scenarios (Figs. 2, 3, 4b, 4c, 5 and, when the worlds
// exist, the Table 2 outdoor case) with the paper's controller, its paper-literal preset and the
// baselines; draws the figures with gnuplot and writes a Markdown report that puts each claim of
// the paper next to the numbers measured in these runs.
//
// Layout of DIR: runs/<case>/{telemetry.csv,summary.json}, figures/*.png, report.md (atomic).
// Every number in the report comes from the runs of this call; nothing is copied from elsewhere.

#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "controllers/ControllerRegistry.hpp"
#include "engine/Metrics.hpp"

namespace slungsim {

struct ReproductionOptions {
  std::string out_dir;  ///< required
  /// Caps every case's simulated duration (`--max-duration`); inf = the worlds' own durations.
  /// Every claim reads its runs to their end (the swing envelope and the position error at the
  /// end, the settling after a stop), so a claim that reads a cut run is "not judged".
  double max_duration_s = std::numeric_limits<double>::infinity();
  /// Cases run at once (threads); the results, files and report do not depend on it.
  int jobs = 1;
  /// "key.path=value" overrides applied to every case. controller.gains.* keys are kept only
  /// for the cases whose controller has that gain (a case that switches the controller drops
  /// the others).
  std::vector<std::string> overrides;
  std::string worlds_dir;               ///< empty: the shipped worlds
  std::vector<std::string> only_cases;  ///< case ids to run; empty: all
  bool draw_figures = true;
  const std::atomic<bool>* stop_requested = nullptr;
  std::function<void(const std::string&)> progress;  ///< one line per step (may be empty)
};

/// One run of the reproduction: a shipped world, optionally with the controller switched.
struct ReproductionCase {
  std::string id;          ///< folder name under runs/, e.g. "abrupt-stop-sm"
  std::string paper_ref;   ///< "Fig. 4b", "baseline", ...
  std::string world;       ///< world file name without .yaml
  std::string controller;  ///< empty: the world's own controller
  std::string preset;      ///< used only when `controller` is set
  std::string label;       ///< legend text
  bool optional = false;   ///< skipped (and reported so) if the world file is missing
};

struct CaseOutcome {
  ReproductionCase spec;
  bool ran = false;
  std::string skip_reason;
  std::string run_dir;
  std::string controller;  ///< as run (name, and preset in brackets)
  std::string status;      ///< RunStatus text
  std::string message;
  double t_end_s = 0.0;
  double world_duration_s = 0.0;  ///< the world's own duration
  bool horizon_cut = false;       ///< run shorter than its world (max_duration_s)
  Metrics metrics;
  double alpha_final_envelope_rad = 0.0;  ///< max |alpha| over the last 2 s of the run
  double hinge_peak_rad = 0.0;            ///< max |hinge angle| (against the rod stop)
  double alpha_limit_rad = 0.0;           ///< the stop, if enabled (0: none)
  double final_position_error_m = 0.0;    ///< |p - p_ref| at the end
  double swing_period_s = 0.0;            ///< recoiling-base small swing period of the setup
  double rod_length_m = 0.0;
  double mean_aero_accel_m_s2 = 0.0;  ///< mean |aero force on vehicle + mass| / (M + m)
  /// After the first abrupt stop: time from the last |alpha| >= 0.4 rad (the paper's level) to
  /// the last |alpha| >= the almost-zero threshold; NaN if the swing never reached 0.4 rad,
  /// inf if it never settled.
  double paper_level_to_almost_zero_s = 0.0;
  GainValues gains;  ///< the controller's effective gains (defaults, preset, explicit)
};

/// NotJudged: measured, but on a run cut shorter than its world, which the verdict would misread.
enum class Verdict { Agrees, Partly, Disagrees, NotMeasured, NotJudged, Info };
std::string_view toString(Verdict verdict);

struct ClaimOutcome {
  std::string id;          ///< stable key for tests, e.g. "fig4b-feedback"
  std::string paper_ref;   ///< "Fig. 4b", "Abstract, Sec. 5", ...
  std::string paper_says;  ///< the paper's words
  std::string measured;    ///< the measured numbers, as text
  Verdict verdict = Verdict::NotMeasured;
  std::string why;
  std::map<std::string, double> numbers;  ///< the measured numbers by name
};

struct ReproductionResult {
  std::vector<CaseOutcome> cases;
  std::vector<ClaimOutcome> claims;
  std::vector<std::string> figures;  ///< paths written
  std::string report_path;
  std::string report_markdown;
  bool interrupted = false;

  const ClaimOutcome* claim(const std::string& id) const;
  const CaseOutcome* caseById(const std::string& id) const;
};

class Reproduction {
 public:
  /// `slungsim reproduce --quick` (CI): the same runs, so the same verdicts, this many at a time.
  static constexpr int kQuickJobs = 2;
  /// Every case, in run order.
  static std::vector<ReproductionCase> paperCases();
  /// Runs the cases and writes DIR. Throws std::invalid_argument (bad options, bad overrides:
  /// ScenarioError is one) and std::runtime_error (I/O, gnuplot missing or failing).
  static ReproductionResult run(const ReproductionOptions& options);
  /// The claims table of a report (header and rows), for the README excerpt.
  static std::string claimsTable(const ReproductionResult& result);
};

}  // namespace slungsim
