#include "worlds/Reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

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
  return sc;
}

/// At most max_duration_s (rounded down to a physics tick).
void cutHorizon(Scenario& sc, double max_duration_s) {
  auto& sim = sc.setup.sim;
  if (sim.duration_s > max_duration_s) {
    const double hz = sim.rates.physics_rate_hz;
    sim.duration_s = std::floor(max_duration_s * hz) / hz;
  }
}

CaseOutcome outcomeOf(const ReproductionCase& c, const Scenario& sc, double world_duration_s,
                      const RunOutput& out, const std::string& run_dir) {
  CaseOutcome o;
  o.spec = c;
  o.world_duration_s = world_duration_s;
  o.horizon_cut = sc.setup.sim.duration_s < world_duration_s;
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
      o.alpha_final_envelope_rad =
          std::max(o.alpha_final_envelope_rad, std::abs(s.vehicles.front().alpha_rad));
    }
    o.hinge_peak_rad = std::max(o.hinge_peak_rad, std::abs(s.vehicles.front().hinge_alpha_rad));
  }
  const double total_mass_kg = sc.setup.vehicles[0].params.mass_kg + sc.setup.payload.mass_kg;
  double aero_sum = 0.0;
  for (const SimSample& s : samples) {
    aero_sum += (s.aero.vehicles.front().drag_W + s.aero.drag_mass_W + s.aero.drag_rod_W).norm();
  }
  if (!samples.empty()) aero_sum /= static_cast<double>(samples.size());
  o.mean_aero_accel_m_s2 = aero_sum / total_mass_kg;
  if (!out.metrics.stops.empty()) {
    const double stop_s = out.metrics.stops.front().stop_time_s;
    double last_paper = NAN, last_almost = NAN;
    for (const SimSample& s : samples) {
      if (s.t_s < stop_s) continue;
      if (std::abs(s.vehicles.front().alpha_rad) >= kPaperSwing_rad) last_paper = s.t_s;
      if (std::abs(s.vehicles.front().alpha_rad) >= kAlmostZero_rad) last_almost = s.t_s;
    }
    const bool settled =
        !samples.empty() && std::abs(samples.back().vehicles.front().alpha_rad) < kAlmostZero_rad;
    o.paper_level_to_almost_zero_s =
        std::isnan(last_paper) ? NAN : (settled ? last_almost - last_paper : INFINITY);
  }
  if (!samples.empty()) {
    o.final_position_error_m =
        (samples.back().body.vehicles.front().p_W - samples.back().vehicles.front().reference.p_W)
            .norm();
  }
  const auto& p = sc.setup.payload;
  o.alpha_limit_rad = p.alpha_limit_enabled ? p.alpha_limit_rad : 0.0;
  o.rod_length_m = p.rod_length_m;
  const double M = sc.setup.vehicles[0].params.mass_kg, m = p.mass_kg,
               g = sc.setup.sim.gravity_m_s2;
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
    case Verdict::NotJudged:
      return "not judged (run cut)";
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
      {"outdoor-sm-integral", "Table 2 (variant)", "outdoor-sawtooth", "sliding-mode",
       "position-integral", "sliding-mode + integral on position, α feedback, wind", true},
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
       {"outdoor-sm", "outdoor-no-feedback", "outdoor-sm-integral"}},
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

/// One case to run: its spec, and its scenario (or why it is skipped).
struct PlannedCase {
  ReproductionCase spec;
  std::string skip_reason;
  Scenario scenario;
  double world_duration_s = 0.0;
};

/// The selected cases in run order, loaded (a bad override or world throws here, before any run).
std::vector<PlannedCase> planCases(const ReproductionOptions& opt, const std::string& worlds) {
  std::vector<PlannedCase> plan;
  for (const ReproductionCase& c : Reproduction::paperCases()) {
    if (!opt.only_cases.empty() &&
        std::find(opt.only_cases.begin(), opt.only_cases.end(), c.id) == opt.only_cases.end()) {
      continue;
    }
    PlannedCase p{c, "", {}, 0.0};
    const std::string path = (fs::path(worlds) / (c.world + ".yaml")).string();
    if (!fs::exists(path)) {
      if (!c.optional) throw std::invalid_argument("reproduce: world file missing: " + path);
      p.skip_reason = "worlds/" + c.world + ".yaml is not present";
    } else {
      p.scenario = scenarioFor(c, path, opt);
      p.world_duration_s = p.scenario.setup.sim.duration_s;
      cutHorizon(p.scenario, opt.max_duration_s);
    }
    plan.push_back(std::move(p));
  }
  return plan;
}

}  // namespace

ReproductionResult Reproduction::run(const ReproductionOptions& opt) {
  if (opt.out_dir.empty()) throw std::invalid_argument("reproduce: out_dir is empty");
  if (!(opt.max_duration_s > 0)) {
    throw std::invalid_argument("reproduce: max_duration_s must be > 0");
  }
  if (opt.jobs < 1) throw std::invalid_argument("reproduce: jobs must be >= 1");
  const std::string worlds = opt.worlds_dir.empty() ? SLUNGSIM_WORLDS_DIR : opt.worlds_dir;
  std::mutex say_mutex;
  auto say = [&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(say_mutex);
    if (opt.progress) opt.progress(line);
  };
  const fs::path out(opt.out_dir);
  fs::create_directories(out / "runs");

  // Run the cases, `jobs` at a time; each slot is filled by exactly one worker.
  const std::vector<PlannedCase> plan = planCases(opt, worlds);
  std::vector<std::optional<CaseOutcome>> slots(plan.size());
  std::vector<std::exception_ptr> errors(plan.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < plan.size(); i = next++) {
      const PlannedCase& p = plan[i];
      if (opt.stop_requested && opt.stop_requested->load()) return;
      try {
        if (!p.skip_reason.empty()) {
          CaseOutcome skipped;
          skipped.spec = p.spec;
          skipped.skip_reason = p.skip_reason;
          say("skip " + p.spec.id + " (" + p.skip_reason + ")");
          slots[i] = std::move(skipped);
          continue;
        }
        const std::string run_dir = (out / "runs" / p.spec.id).string();
        RunOptions ro;
        ro.out_dir = run_dir;
        ro.stop_requested = opt.stop_requested;
        const RunOutput run = runScenario(p.scenario, ro);
        slots[i] = outcomeOf(p.spec, p.scenario, p.world_duration_s, run, run_dir);
        say("ran " + p.spec.id + ": " + slots[i]->status + ", " + sec(run.result.t_end_s) + " in " +
            sec(run.result.wall_time_s));
      } catch (...) {
        errors[i] = std::current_exception();
        next = plan.size();  // start no further case
      }
    }
  };
  if (opt.jobs == 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (int j = 0; j < std::min<int>(opt.jobs, static_cast<int>(plan.size())); ++j) {
      workers.emplace_back(work);
    }
    for (std::thread& w : workers) w.join();
  }
  // In run order, as a sequential run would report: the first error, or up to the first
  // interrupted (or never started) case.
  ReproductionResult result;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    if (!slots[i]) {
      result.interrupted = true;
      break;
    }
    result.cases.push_back(std::move(*slots[i]));
    if (result.cases.back().status == toString(RunStatus::Interrupted)) {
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
