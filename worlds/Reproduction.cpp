#include "worlds/Reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/Telemetry.hpp"
#include "figures/GnuplotFigure.hpp"
#include "worlds/ReproductionClaims.hpp"
#include "worlds/ReproductionReport.hpp"
#include "worlds/ReproductionSupport.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using namespace reproduction;

Scenario scenarioFor(const ReproductionCase& c, const std::string& path,
                     const ReproductionOptions& options) {
  Scenario sc = ScenarioLoader::loadFile(path, options.overrides);
  if (!c.controller.empty()) {
    const ControllerEntry* entry = ControllerRegistry::builtIn().find(c.controller);
    if (!entry) throw std::invalid_argument("reproduction case " + c.id + ": unknown controller");
    GainValues kept;
    for (const GainSpec& spec : entry->gains) {
      const auto it = sc.controller.gains.find(spec.name);
      if (it != sc.controller.gains.end()) kept[spec.name] = it->second;
    }
    sc.controller = ControllerChoice{c.controller, c.preset, kept};
  }
  auto& sim = sc.setup.sim;
  if (sim.duration_s > options.max_duration_s) {
    const double hz = sim.rates.physics_rate_hz;
    sim.duration_s = std::floor(options.max_duration_s * hz) / hz;
  }
  return sc;
}

CaseOutcome outcomeOf(const ReproductionCase& c, const Scenario& sc, const RunOutput& out,
                      const std::string& run_dir) {
  CaseOutcome o;
  o.spec = c;
  o.ran = true;
  o.run_dir = run_dir;
  o.controller =
      out.controller_name + (sc.controller.preset.empty() ? "" : " [" + sc.controller.preset + "]");
  o.status = std::string(toString(out.result.status));
  o.message = out.result.message;
  o.t_end_s = out.result.t_end_s;
  o.metrics = out.metrics;
  o.gains = ControllerRegistry::builtIn()
                .find(sc.controller.name)
                ->resolveGains(sc.controller.preset, sc.controller.gains);
  const auto& samples = out.telemetry.samples();
  const double t_last = samples.empty() ? 0.0 : samples.back().t_s;
  for (const SimSample& s : samples) {
    if (s.t_s >= t_last - kEnvelopeWindow_s) {
      o.alpha_final_envelope_rad = std::max(o.alpha_final_envelope_rad, std::abs(s.alpha_rad));
    }
    o.hinge_peak_rad = std::max(o.hinge_peak_rad, std::abs(s.hinge_alpha_rad));
  }
  const double total_mass_kg = sc.setup.vehicle.mass_kg + sc.setup.payload.mass_kg;
  double aero_sum = 0.0;
  for (const SimSample& s : samples) {
    aero_sum += (s.aero.drag_vehicle_W + s.aero.drag_mass_W + s.aero.drag_rod_W).norm();
  }
  if (!samples.empty()) aero_sum /= static_cast<double>(samples.size());
  o.mean_aero_accel_m_s2 = aero_sum / total_mass_kg;
  if (!out.metrics.stops.empty()) {
    const double stop_s = out.metrics.stops.front().stop_time_s;
    double last_paper = NAN, last_almost = NAN;
    for (const SimSample& s : samples) {
      if (s.t_s < stop_s) continue;
      if (std::abs(s.alpha_rad) >= kPaperSwing_rad) last_paper = s.t_s;
      if (std::abs(s.alpha_rad) >= kAlmostZero_rad) last_almost = s.t_s;
    }
    const bool settled = !samples.empty() && std::abs(samples.back().alpha_rad) < kAlmostZero_rad;
    o.paper_level_to_almost_zero_s =
        std::isnan(last_paper) ? NAN : (settled ? last_almost - last_paper : INFINITY);
  }
  if (!samples.empty()) {
    o.final_position_error_m =
        (samples.back().body.p_vehicle_W - samples.back().reference.p_W).norm();
  }
  const auto& p = sc.setup.payload;
  o.alpha_limit_rad = p.alpha_limit_enabled ? p.alpha_limit_rad : 0.0;
  o.rod_length_m = p.rod_length_m;
  const double M = sc.setup.vehicle.mass_kg, m = p.mass_kg, g = sc.setup.sim.gravity_m_s2;
  o.swing_period_s = 2.0 * M_PI / std::sqrt((g / p.rod_length_m) * (M + m) / M);
  return o;
}

}  // namespace

std::string_view toString(Verdict v) {
  switch (v) {
    case Verdict::Agrees:
      return "agrees";
    case Verdict::Partly:
      return "partly";
    case Verdict::Disagrees:
      return "disagrees";
    case Verdict::NotMeasured:
      return "not measured";
    case Verdict::Info:
      return "for comparison";
  }
  return "?";
}

const ClaimOutcome* ReproductionResult::claim(const std::string& id) const {
  for (const ClaimOutcome& c : claims) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

const CaseOutcome* ReproductionResult::caseById(const std::string& id) const {
  for (const CaseOutcome& c : cases) {
    if (c.spec.id == id) return &c;
  }
  return nullptr;
}

std::vector<ReproductionCase> Reproduction::paperCases() {
  return {
      {"hover-sm", "Fig. 2", "hover", "", "", "sliding-mode (default gains)"},
      {"hover-sm-literal", "Fig. 2", "hover-paper-literal", "", "", "sliding-mode [paper-literal]"},
      {"forward-sm", "Fig. 3", "forward", "", "", "sliding-mode (default gains)"},
      {"abrupt-stop-sm", "Fig. 4b", "abrupt-stop", "", "", "sliding-mode, α feedback"},
      {"abrupt-stop-no-feedback", "Fig. 4c", "abrupt-stop-no-feedback", "", "",
       "sliding-mode, no α feedback"},
      {"abrupt-stop-sm-literal", "Fig. 4b", "abrupt-stop", "sliding-mode", "paper-literal",
       "sliding-mode [paper-literal], α feedback"},
      {"sawtooth-c37", "Fig. 5", "abrupt-stop", "comparison-37", "", "comparison-37"},
      {"sawtooth-c37-literal", "Fig. 5", "abrupt-stop", "comparison-37", "paper-literal",
       "comparison-37 [paper-literal]"},
      {"abrupt-stop-pid", "baseline", "abrupt-stop", "pid-cascade", "", "pid-cascade"},
      {"abrupt-stop-lqr", "baseline", "abrupt-stop", "lqr", "", "lqr"},
      {"abrupt-stop-lqr-no-alpha", "baseline", "abrupt-stop", "lqr-no-alpha", "", "lqr-no-alpha"},
      {"hover-c37", "baseline", "hover", "comparison-37", "", "comparison-37"},
      {"hover-pid", "baseline", "hover", "pid-cascade", "", "pid-cascade"},
      {"hover-lqr", "baseline", "hover", "lqr", "", "lqr"},
      {"hover-lqr-no-alpha", "baseline", "hover", "lqr-no-alpha", "", "lqr-no-alpha"},
      {"outdoor-sm", "Table 2", "outdoor-sawtooth", "", "", "sliding-mode, α feedback, wind", true},
      {"outdoor-no-feedback", "Table 2", "outdoor-sawtooth-no-feedback", "", "",
       "sliding-mode, no α feedback, wind", true},
  };
}

namespace {

struct FigureSpec {
  std::string file, title;
  std::vector<std::string> cases;
};

const std::vector<FigureSpec>& figureSpecs() {
  static const std::vector<FigureSpec> specs = {
      {"fig2-hover.png", "Fig. 2 - hover from (3, 0) to (2, 5)", {"hover-sm", "hover-sm-literal"}},
      {"fig3-forward.png", "Fig. 3 - forward navigation", {"forward-sm"}},
      {"fig4-abrupt-stop.png",
       "Fig. 4b/4c - sawtooth velocity then abrupt stop, with and without alpha feedback",
       {"abrupt-stop-sm", "abrupt-stop-no-feedback", "abrupt-stop-sm-literal"}},
      {"fig5-comparison-37.png",
       "Fig. 5 - controller [37] under the sawtooth",
       {"sawtooth-c37", "sawtooth-c37-literal", "abrupt-stop-sm"}},
      {"baselines-abrupt-stop.png",
       "Baselines on the abrupt stop",
       {"abrupt-stop-sm", "abrupt-stop-pid", "abrupt-stop-lqr", "abrupt-stop-lqr-no-alpha"}},
      {"baselines-hover.png",
       "Baselines in hover (Fig. 2 start)",
       {"hover-sm", "hover-c37", "hover-pid", "hover-lqr", "hover-lqr-no-alpha"}},
      {"table2-outdoor.png",
       "Table 2 outdoor case - sawtooth in wind and gusts",
       {"outdoor-sm", "outdoor-no-feedback"}},
  };
  return specs;
}

/// The paper-style figures of the cases that ran, with their abrupt stops marked.
void drawFigures(ReproductionResult& result, const fs::path& out,
                 const std::function<void(const std::string&)>& say) {
  fs::create_directories(out / "figures");
  for (const FigureSpec& f : figureSpecs()) {
    GnuplotFigure figure(f.title);
    for (const std::string& id : f.cases) {
      const CaseOutcome* c = result.caseById(id);
      if (!c || !c->ran) continue;
      std::vector<double> stops;
      for (const StopResponse& st : c->metrics.stops) stops.push_back(st.stop_time_s);
      figure.addRun(c->run_dir + "/telemetry.csv", c->spec.label, stops);
    }
    if (figure.runs().empty()) continue;
    const std::string file = (out / "figures" / f.file).string();
    figure.write(file);
    result.figures.push_back(file);
    say("drew " + file);
  }
}

}  // namespace

ReproductionResult Reproduction::run(const ReproductionOptions& opt) {
  if (opt.out_dir.empty()) throw std::invalid_argument("reproduce: out_dir is empty");
  if (!(opt.max_duration_s > 0)) {
    throw std::invalid_argument("reproduce: max_duration_s must be > 0");
  }
  const std::string worlds = opt.worlds_dir.empty() ? SLUNGSIM_WORLDS_DIR : opt.worlds_dir;
  auto say = [&](const std::string& line) {
    if (opt.progress) opt.progress(line);
  };
  const fs::path out(opt.out_dir);
  fs::create_directories(out / "runs");

  ReproductionResult result;
  for (const ReproductionCase& c : paperCases()) {
    if (!opt.only_cases.empty() &&
        std::find(opt.only_cases.begin(), opt.only_cases.end(), c.id) == opt.only_cases.end()) {
      continue;
    }
    if (opt.stop_requested && opt.stop_requested->load()) {
      result.interrupted = true;
      break;
    }
    const std::string path = (fs::path(worlds) / (c.world + ".yaml")).string();
    if (!fs::exists(path)) {
      if (!c.optional) throw std::invalid_argument("reproduce: world file missing: " + path);
      CaseOutcome skipped;
      skipped.spec = c;
      skipped.skip_reason = "worlds/" + c.world + ".yaml is not present";
      say("skip " + c.id + " (" + skipped.skip_reason + ")");
      result.cases.push_back(skipped);
      continue;
    }
    const Scenario sc = scenarioFor(c, path, opt);
    const std::string run_dir = (out / "runs" / c.id).string();
    RunOptions ro;
    ro.out_dir = run_dir;
    ro.stop_requested = opt.stop_requested;
    const RunOutput run = runScenario(sc, ro);
    result.cases.push_back(outcomeOf(c, sc, run, run_dir));
    say("ran " + c.id + ": " + result.cases.back().status + ", " + sec(run.result.t_end_s) +
        " in " + sec(run.result.wall_time_s));
    if (run.result.status == RunStatus::Interrupted) {
      result.interrupted = true;
      break;
    }
  }

  if (opt.draw_figures) drawFigures(result, out, say);

  result.claims = buildClaims(result);
  result.report_path = (out / "report.md").string();
  result.report_markdown = reportMarkdown(result, opt);
  writeFileAtomically(result.report_path, result.report_markdown);
  say("wrote " + result.report_path);
  return result;
}

}  // namespace slungsim
