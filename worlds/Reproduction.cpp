#include "worlds/Reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/Telemetry.hpp"
#include "figures/GnuplotFigure.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

// Verdict thresholds (stated in the report's method section).
constexpr double kAlmostZero_rad = 0.05;     ///< "almost zero": the metrics' settle threshold
constexpr double kHoldPosition_m = 0.1;      ///< "reached / holds the position"
constexpr double kEnvelopeWindow_s = 2.0;    ///< "at the end": max |alpha| over the last 2 s
constexpr double kGrowsRatio = 1.0;          ///< end envelope / post-stop peak: grows
constexpr double kPersistsRatio = 0.5;       ///< ... persists (undamped) above this
constexpr double kRodStopMargin_rad = 0.01;  ///< hinge this close to the stop counts as a hit
constexpr double kLost_m = 1.0;              ///< final error beyond this: control was lost
constexpr double kPaperSwing_rad = 0.4;      ///< the paper's "from 0.4 rads" level

std::string num(double v, int decimals = 3) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "never" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
std::string rad(double v) {
  return num(v, 3) + " rad";
}
std::string sec(double v) {
  return std::isinf(v) ? "never" : num(v, 2) + " s";
}
std::string metres(double v) {
  return num(v, 3) + " m";
}

double gainOr(const GainValues& g, const std::string& key, double fallback) {
  const auto it = g.find(key);
  return it == g.end() ? fallback : it->second;
}

/// Scenario for one case: the world with the overrides, the controller switched if asked.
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

const StopResponse* firstStop(const CaseOutcome* c) {
  if (!c || !c->ran || c->metrics.stops.empty()) return nullptr;
  return &c->metrics.stops.front();
}

/// The run ended, or the vehicle ended far from its reference, or the mass went over the top.
bool lostControl(const CaseOutcome& c) {
  return c.status != "completed" || c.final_position_error_m > kLost_m ||
         c.alpha_final_envelope_rad >= M_PI / 2;
}

std::string lostText(const CaseOutcome& c) {
  if (c.status != "completed") return c.status + " at " + num(c.t_end_s, 2) + " s";
  return "lost control (final position error " + num(c.final_position_error_m, 1) + " m, end |α| " +
         num(c.alpha_final_envelope_rad, 2) + " rad)";
}

bool hitRodStop(const CaseOutcome& c) {
  return c.alpha_limit_rad > 0 && c.hinge_peak_rad >= c.alpha_limit_rad - kRodStopMargin_rad;
}

/// Why a run lost control, from what the run shows (wind: the sliding-mode law's bounded
/// reaching term against a steady aerodynamic force).
std::string lostWhy(const CaseOutcome& c) {
  if (c.mean_aero_accel_m_s2 > 0.0) {
    const double k_x = gainOr(c.gains, "k_x_m_s2", NAN);
    return "the mean aerodynamic force is " + num(c.mean_aero_accel_m_s2, 2) +
           " m/s² per unit total mass, while the x law's reaching term is bounded by k_x·π/2 = " +
           num(k_x * M_PI / 2, 2) +
           " m/s²; the rest must come from the velocity-error term, so the vehicle drifts "
           "downwind instead of tracking";
  }
  return "the swing after the abrupt stop takes the vehicle over";
}

ClaimOutcome notMeasured(ClaimOutcome c, const std::string& why) {
  c.verdict = Verdict::NotMeasured;
  c.measured = "not measured";
  c.why = why;
  return c;
}

std::string missingWhy(const ReproductionResult& r, const std::string& id) {
  const CaseOutcome* c = r.caseById(id);
  if (!c) return "case " + id + " was not run (filtered out)";
  if (!c->ran) return "case " + id + " skipped: " + c->skip_reason;
  return "case " + id + " has no abrupt velocity change in its simulated horizon";
}

/// Hover-type claim: converges to almost zero and holds the position (or, for a moving
/// reference, follows it: a residual lag is then reported, not failed).
ClaimOutcome convergenceClaim(ClaimOutcome claim, const ReproductionResult& r,
                              const std::string& case_id, bool moving_reference = false) {
  const CaseOutcome* c = r.caseById(case_id);
  if (!c || !c->ran) return notMeasured(claim, missingWhy(r, case_id));
  const Metrics& m = c->metrics;
  claim.numbers = {{"alpha_peak_rad", m.alpha_peak_rad},
                   {"alpha_final_envelope_rad", c->alpha_final_envelope_rad},
                   {"alpha_settling_time_s", m.alpha_settling_time_s},
                   {"final_position_error_m", c->final_position_error_m},
                   {"tracking_error_rms_m", m.tracking_error_rms_m}};
  claim.measured = c->controller + " (" + c->status + "): |α| peak " + rad(m.alpha_peak_rad) +
                   " at " + sec(m.alpha_peak_time_s) + "; max |α| over the last " +
                   sec(kEnvelopeWindow_s) + " " + rad(c->alpha_final_envelope_rad) + "; |α| < " +
                   rad(kAlmostZero_rad) + " from " + sec(m.alpha_settling_time_s) +
                   "; final position error " + metres(c->final_position_error_m);
  const bool swing_gone = c->alpha_final_envelope_rad <= kAlmostZero_rad;
  const bool held = c->final_position_error_m <= kHoldPosition_m;
  if (lostControl(*c)) {
    claim.verdict = Verdict::Disagrees;
    claim.why = lostText(*c);
  } else if (swing_gone && held) {
    claim.verdict = Verdict::Agrees;
    claim.why = "the swing decays below the almost-zero threshold and the position is held";
  } else if (swing_gone && moving_reference) {
    claim.verdict = Verdict::Partly;
    claim.why =
        "the swing dies out as in hover, but the vehicle still trails the moving "
        "reference by the final error above at the end of the horizon";
  } else if (c->alpha_final_envelope_rad < m.alpha_peak_rad && held) {
    claim.verdict = Verdict::Partly;
    claim.why =
        "the position is held and the swing decays, but it is not yet almost zero at "
        "the end of the simulated horizon";
  } else {
    claim.verdict = Verdict::Disagrees;
    claim.why = c->alpha_final_envelope_rad >= m.alpha_peak_rad
                    ? "the swing does not decay: its envelope at the end equals its peak"
                    : "the position is not held";
  }
  return claim;
}

/// "the swing falls to almost zero within 1 s of its peak", after the first abrupt stop.
ClaimOutcome oneSecondClaim(ClaimOutcome claim, const ReproductionResult& r,
                            const std::string& case_id) {
  const CaseOutcome* c = r.caseById(case_id);
  const StopResponse* s = firstStop(c);
  if (!s) return notMeasured(claim, missingWhy(r, case_id));
  const double k_alpha = gainOr(c->gains, "k_alpha_m_s_rad", 0.0);
  // MODEL.md: once the vehicle tracks x_dd = k_alpha alpha_dot the swing is a damped oscillator
  // with decay rate k_alpha / (2 l); the ideal envelope 1 s after the peak follows.
  const double ideal = s->peak_alpha_rad * std::exp(-k_alpha / (2.0 * c->rod_length_m));
  claim.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                   {"alpha_1s_after_peak_rad", s->alpha_after_peak_rad},
                   {"settling_time_after_stop_s", s->settling_time_s},
                   {"ideal_alpha_1s_after_peak_rad", ideal},
                   {"hinge_peak_rad", c->hinge_peak_rad},
                   {"paper_level_to_almost_zero_s", c->paper_level_to_almost_zero_s}};
  const double t04 = c->paper_level_to_almost_zero_s;
  claim.measured = c->controller + ", stop at " + sec(s->stop_time_s) + ": swing peak " +
                   rad(s->peak_alpha_rad) + "; |α| 1 s after the peak " +
                   rad(s->alpha_after_peak_rad) + "; |α| < " + rad(kAlmostZero_rad) + " " +
                   sec(s->settling_time_s) + " after the stop" + "; from the last |α| ≥ " +
                   rad(kPaperSwing_rad) + " to |α| < " + rad(kAlmostZero_rad) + ": " +
                   (std::isnan(t04) ? std::string("swing never reached that level") : sec(t04)) +
                   (hitRodStop(*c) ? "; the rod reached its stop" : "");
  std::string model = " (ideal tracking, MODEL.md: envelope × exp(−k_α/2l) = " + rad(ideal) +
                      " for k_α = " + num(k_alpha, 2) + ", l = " + metres(c->rod_length_m) + ")";
  if (lostControl(*c)) {
    claim.verdict = Verdict::Disagrees;
    claim.why = lostText(*c) + "; " + lostWhy(*c);
  } else if (s->alpha_after_peak_rad <= kAlmostZero_rad || t04 <= 1.0) {
    claim.verdict = Verdict::Agrees;
    claim.why = "the swing is almost zero within 1 s" + model;
  } else if (s->alpha_after_peak_rad <= kPersistsRatio * s->peak_alpha_rad) {
    claim.verdict = Verdict::Partly;
    claim.why =
        "strongly damped within 1 s but not to almost zero; the stop here is an ideal "
        "step of the velocity reference, so the swing peak is larger than the paper's "
        "and the decay rate k_α/2l sets how much remains after 1 s" +
        model;
  } else {
    claim.verdict = Verdict::Disagrees;
    claim.why = "the swing is not damped within 1 s" + model;
  }
  return claim;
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

std::vector<ClaimOutcome> buildClaims(const ReproductionResult& r) {
  std::vector<ClaimOutcome> claims;

  claims.push_back(convergenceClaim(
      {"fig2-hover",
       "Fig. 2",
       "\"The angular position of the quadcopter θ and slung-mass angular position α reduce "
       "oscillations until they converge to almost zero.\"",
       "",
       Verdict::NotMeasured,
       "",
       {}},
      r, "hover-sm"));

  {
    ClaimOutcome c = convergenceClaim(
        {"fig2-paper-literal",
         "Fig. 2, Table 1",
         "The same hover with the laws as printed: Table 1 gains, every sliding surface of "
         "slope 1 (preset paper-literal)",
         "",
         Verdict::NotMeasured,
         "",
         {}},
        r, "hover-sm-literal");
    const CaseOutcome* lit = r.caseById("hover-sm-literal");
    if (lit && lit->ran && c.verdict != Verdict::Agrees) {
      const double lambda_theta = gainOr(lit->gains, "lambda_theta_1_s", NAN);
      c.why += "; with λ_θ = " + num(lambda_theta, 2) +
               " the attitude surface's time constant 1/λ_θ = " + sec(1.0 / lambda_theta) +
               " is not shorter than the swing period " + sec(lit->swing_period_s) +
               ", so the α feedback acts late and feeds the swing (MODEL.md); the default "
               "preset's faster attitude surface is what makes the paper's claim hold here";
    }
    claims.push_back(c);
  }

  claims.push_back(convergenceClaim(
      {"fig3-forward",
       "Fig. 3",
       "\"In this case, the performance of the simulations are similar to the hover flight "
       "simulations.\"",
       "",
       Verdict::NotMeasured,
       "",
       {}},
      r, "forward-sm", true));

  {
    ClaimOutcome c{"fig4b-feedback",
                   "Fig. 4b",
                   "\"Applying α angle feedback, the oscillations are reduced in a bounded small "
                   "region.\"",
                   "",
                   Verdict::NotMeasured,
                   "",
                   {}};
    const CaseOutcome* fb = r.caseById("abrupt-stop-sm");
    const StopResponse* s = firstStop(fb);
    if (!s) {
      claims.push_back(notMeasured(c, missingWhy(r, "abrupt-stop-sm")));
    } else {
      c.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                   {"settling_time_after_stop_s", s->settling_time_s},
                   {"alpha_final_envelope_rad", fb->alpha_final_envelope_rad},
                   {"hinge_peak_rad", fb->hinge_peak_rad}};
      c.measured = fb->controller + ": swing peak after the stop " + rad(s->peak_alpha_rad) +
                   " (hinge " + rad(fb->hinge_peak_rad) + ", stop at " + rad(fb->alpha_limit_rad) +
                   "); |α| < " + rad(kAlmostZero_rad) + " " + sec(s->settling_time_s) +
                   " after the stop; max |α| over the last " + sec(kEnvelopeWindow_s) + " " +
                   rad(fb->alpha_final_envelope_rad);
      const bool settles = std::isfinite(s->settling_time_s);
      if (settles && !hitRodStop(*fb)) {
        c.verdict = Verdict::Agrees;
        c.why = "the swing after the stop stays bounded and decays to almost zero";
      } else if (settles) {
        c.verdict = Verdict::Partly;
        c.why =
            "the swing decays to almost zero, but its first peak reaches the rod's "
            "mechanical stop: the reference's velocity step to 0 is ideal (infinite "
            "deceleration demand), so the region is bounded but not small";
      } else {
        c.verdict = Verdict::Disagrees;
        c.why = "the swing does not settle below the almost-zero threshold in the horizon";
      }
      claims.push_back(c);
    }
  }

  claims.push_back(oneSecondClaim(
      {"abstract-1s",
       "Abstract, Sec. 5 (outdoor); simulated here on Fig. 4b",
       "\"In the case of α angle feedback the oscillations were reduced from 0.4 rads to almost "
       "0 in 1 s.\"",
       "",
       Verdict::NotMeasured,
       "",
       {}},
      r, "abrupt-stop-sm"));

  {
    ClaimOutcome c{"fig4c-no-feedback",
                   "Fig. 4c, Sec. 3.4",
                   "Without α feedback \"the oscillations increasing quickly\"",
                   "",
                   Verdict::NotMeasured,
                   "",
                   {}};
    const CaseOutcome* nf = r.caseById("abrupt-stop-no-feedback");
    const StopResponse* s = firstStop(nf);
    if (!s) {
      claims.push_back(notMeasured(c, missingWhy(r, "abrupt-stop-no-feedback")));
    } else {
      const double ratio = nf->alpha_final_envelope_rad / s->peak_alpha_rad;
      const StopResponse* fb = firstStop(r.caseById("abrupt-stop-sm"));
      c.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                   {"alpha_1s_after_peak_rad", s->alpha_after_peak_rad},
                   {"alpha_final_envelope_rad", nf->alpha_final_envelope_rad},
                   {"end_to_peak_ratio", ratio}};
      c.measured = nf->controller +
                   " with k_α = " + num(gainOr(nf->gains, "k_alpha_m_s_rad", NAN), 2) +
                   ": swing peak " + rad(s->peak_alpha_rad) + "; |α| 1 s after the peak " +
                   rad(s->alpha_after_peak_rad) +
                   (fb ? " (with feedback: " + rad(fb->alpha_after_peak_rad) + ")" : "") +
                   "; max |α| over the last " + sec(kEnvelopeWindow_s) + " " +
                   rad(nf->alpha_final_envelope_rad) + " = " + num(ratio, 2) + " × the peak";
      if (ratio >= kGrowsRatio || lostControl(*nf)) {
        c.verdict = Verdict::Agrees;
        c.why = "the swing grows after the stop";
      } else if (ratio >= kPersistsRatio) {
        c.verdict = Verdict::Partly;
        c.why =
            "the oscillation persists nearly undamped but does not grow: nothing in the "
            "model (no drag, no bearing friction) removes swing energy";
      } else if (nf->alpha_final_envelope_rad > kAlmostZero_rad) {
        c.verdict = Verdict::Partly;
        c.why = std::string(
                    "the oscillation persists far longer than with feedback (it never "
                    "gets below the almost-zero threshold) but it decays instead of "
                    "growing") +
                (hitRodStop(*nf) ? "; the rod hits its stop after the abrupt stop, which "
                                   "takes energy out of the swing"
                                 : "") +
                "; the paper's growth is not reproduced";
      } else {
        c.verdict = Verdict::Disagrees;
        c.why = "the swing decays to almost zero without α feedback too";
      }
      claims.push_back(c);
    }
  }

  {
    ClaimOutcome c{"fig5-comparison-37",
                   "Fig. 5",
                   "\"Figure 5 shows the α angle overshot and the simulation fails when the "
                   "velocity reference changes abruptly with a sawtooth velocity input.\"",
                   "",
                   Verdict::NotMeasured,
                   "",
                   {}};
    const CaseOutcome* c37 = r.caseById("sawtooth-c37");
    const StopResponse* s = firstStop(c37);
    if (!s) {
      claims.push_back(notMeasured(c, missingWhy(r, "sawtooth-c37")));
    } else {
      const CaseOutcome* lit = r.caseById("sawtooth-c37-literal");
      const StopResponse* sl = firstStop(lit);
      const StopResponse* sm = firstStop(r.caseById("abrupt-stop-sm"));
      c.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                   {"alpha_final_envelope_rad", c37->alpha_final_envelope_rad},
                   {"hinge_peak_rad", c37->hinge_peak_rad},
                   {"failed", c37->status == "completed" ? 0.0 : 1.0}};
      auto describe = [&](const CaseOutcome& k, const StopResponse& st) {
        return k.controller + ": " + (lostControl(k) ? lostText(k) : k.status) + ", swing peak " +
               rad(st.peak_alpha_rad) + (hitRodStop(k) ? " (rod at its stop)" : "") +
               ", max |α| over the last " + sec(kEnvelopeWindow_s) + " " +
               rad(k.alpha_final_envelope_rad);
      };
      c.measured = describe(*c37, *s);
      if (sl) c.measured += "; " + describe(*lit, *sl);
      if (sm) c.measured += "; sliding-mode with α feedback: peak " + rad(sm->peak_alpha_rad);
      const bool failed = lostControl(*c37);
      const bool literal_failed = lit && lit->ran && lostControl(*lit);
      const bool overshoots = sm && s->peak_alpha_rad > sm->peak_alpha_rad;
      if (failed || literal_failed) {
        c.verdict = Verdict::Agrees;
        c.why = failed ? "the [37] law loses the vehicle under the abrupt stop"
                       : "with the paper-literal preset the [37] law loses the vehicle under "
                         "the abrupt stop; with the default gains it overshoots but recovers. "
                         "The paper gives neither λ_a, k_a nor its observer (MODEL.md), so "
                         "which gains fail is a choice";
      } else if (hitRodStop(*c37) || overshoots ||
                 c37->alpha_final_envelope_rad > kAlmostZero_rad) {
        c.verdict = Verdict::Partly;
        c.why =
            "the swing overshoots or persists (the [37] law has no α term), but the run "
            "does not fail; the paper gives neither λ_a, k_a nor its observer, so the gains "
            "here are a choice (MODEL.md)";
      } else {
        c.verdict = Verdict::Disagrees;
        c.why = "with these (not published) λ_a, k_a the [37] law handles the stop";
      }
      claims.push_back(c);
    }
  }

  {
    ClaimOutcome c = oneSecondClaim(
        {"table2-outdoor",
         "Table 2, Figs. 8-9",
         "Outdoors (wind 10 m/s from the East, gusts 20 m/s), with α feedback the oscillation "
         "falls \"from 0.4 rads to almost 0 in 1 s\"; without it the oscillation persists",
         "",
         Verdict::NotMeasured,
         "",
         {}},
        r, "outdoor-sm");
    const StopResponse* nf = firstStop(r.caseById("outdoor-no-feedback"));
    if (c.verdict != Verdict::NotMeasured && nf) {
      c.numbers["no_feedback_alpha_1s_after_peak_rad"] = nf->alpha_after_peak_rad;
      c.measured += "; without α feedback: swing peak " + rad(nf->peak_alpha_rad) +
                    ", |α| 1 s after the peak " + rad(nf->alpha_after_peak_rad);
    }
    claims.push_back(c);
  }

  {
    ClaimOutcome c{"baselines-abrupt-stop",
                   "not in the paper",
                   "PID cascade and LQR (with and without α) on the same abrupt stop",
                   "",
                   Verdict::Info,
                   "",
                   {}};
    std::string list, lost;
    for (const char* id :
         {"abrupt-stop-sm", "abrupt-stop-pid", "abrupt-stop-lqr", "abrupt-stop-lqr-no-alpha"}) {
      const CaseOutcome* k = r.caseById(id);
      const StopResponse* st = firstStop(k);
      if (!st) continue;
      c.numbers[std::string(id) + ".alpha_1s_after_peak_rad"] = st->alpha_after_peak_rad;
      list += (list.empty() ? "" : "; ") + k->controller + ": peak " + rad(st->peak_alpha_rad) +
              ", 1 s later " + rad(st->alpha_after_peak_rad) + ", settles " +
              sec(st->settling_time_s) + (lostControl(*k) ? ", " + lostText(*k) : "");
      if (lostControl(*k)) lost += (lost.empty() ? "" : ", ") + k->controller;
    }
    if (list.empty()) {
      claims.push_back(notMeasured(c, missingWhy(r, "abrupt-stop-pid")));
    } else {
      c.measured = list;
      c.why = lost.empty() ? "every baseline recovers from the stop"
                           : lost +
                                 " lose the vehicle: these laws are designed about hover "
                                 "and the stop's large swing and tilt leave that region";
      claims.push_back(c);
    }
  }

  {
    ClaimOutcome c{"hover-all-controllers",
                   "project check (issue 4)",
                   "Every controller stabilises hover from the paper's initial condition",
                   "",
                   Verdict::NotMeasured,
                   "",
                   {}};
    int held = 0, total = 0;
    std::string list, swinging;
    for (const char* id :
         {"hover-sm", "hover-c37", "hover-pid", "hover-lqr", "hover-lqr-no-alpha"}) {
      const CaseOutcome* k = r.caseById(id);
      if (!k || !k->ran) continue;
      ++total;
      const bool pos = k->status == "completed" && k->final_position_error_m <= kHoldPosition_m;
      const bool still = k->alpha_final_envelope_rad <= kAlmostZero_rad;
      held += pos;
      if (!still) swinging += (swinging.empty() ? "" : ", ") + k->controller;
      c.numbers[std::string(id) + ".final_position_error_m"] = k->final_position_error_m;
      c.numbers[std::string(id) + ".alpha_final_envelope_rad"] = k->alpha_final_envelope_rad;
      list += (list.empty() ? "" : "; ") + k->controller + " " + metres(k->final_position_error_m) +
              ", " + rad(k->alpha_final_envelope_rad);
    }
    if (total == 0) {
      claims.push_back(notMeasured(c, "no hover case was run"));
    } else {
      c.measured =
          "final position error, max |α| over the last " + sec(kEnvelopeWindow_s) + ": " + list;
      if (held == total && swinging.empty()) {
        c.verdict = Verdict::Agrees;
        c.why = "every controller holds (2, 5) and the swing has died out";
      } else if (held == total) {
        c.verdict = Verdict::Partly;
        c.why = "every controller holds the position, but " + swinging +
                " leave(s) the swing going at the end (no α term; nothing else removes swing "
                "energy in this model)";
      } else {
        c.verdict = Verdict::Disagrees;
        c.why = "not every controller holds the position within " + metres(kHoldPosition_m);
      }
      claims.push_back(c);
    }
  }
  return claims;
}

std::string escapeCell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') {
      out += "\\|";
    } else if (ch == '\n') {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out;
}

std::string casesTable(const ReproductionResult& r) {
  std::ostringstream s;
  s << "| case | paper | controller | status | |α| peak | swing peak after stop | |α| 1 s after "
       "that peak | settles after stop | end |α| (last 2 s) | final pos. error | tracking RMS "
       "| ∫u²dt [N²s] | ∫|τ|²dt [N²m²s] | saturated |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseOutcome& c : r.cases) {
    if (!c.ran) {
      s << "| " << c.spec.id << " | " << c.spec.paper_ref
        << " | | skipped: " << escapeCell(c.skip_reason) << " | | | | | | | | | | |\n";
      continue;
    }
    const Metrics& m = c.metrics;
    const StopResponse* st = firstStop(&c);
    s << "| [" << c.spec.id << "](runs/" << c.spec.id << "/summary.json) | " << c.spec.paper_ref
      << " | " << c.controller << " | " << c.status << " | " << rad(m.alpha_peak_rad) << " | "
      << (st ? rad(st->peak_alpha_rad) : "-") << " | " << (st ? rad(st->alpha_after_peak_rad) : "-")
      << " | " << (st ? sec(st->settling_time_s) : "-") << " | " << rad(c.alpha_final_envelope_rad)
      << " | " << metres(c.final_position_error_m) << " | " << metres(m.tracking_error_rms_m)
      << " | " << num(m.thrust_effort_N2s, 1) << " | " << num(m.torque_effort_N2m2s, 4) << " | "
      << sec(m.thrust_saturation_time_s) << " |\n";
  }
  return s.str();
}

std::string reportMarkdown(const ReproductionResult& r, const ReproductionOptions& opt) {
  std::ostringstream s;
  s << "# Reproduction of Salazar et al. 2024 (slungsim)\n\n"
    << "Generated by `slungsim reproduce`";
  if (std::isfinite(opt.max_duration_s)) {
    s << " in quick mode: every run is cut to at most " << sec(opt.max_duration_s)
      << ", so the verdicts below judge shortened runs";
  }
  s << ".";
  if (!opt.overrides.empty()) {
    s << " Overrides applied to every case:";
    for (const std::string& o : opt.overrides) s << " `--set " << o << "`";
    s << ".";
  }
  s << " Every number below was measured in the runs under [runs/](runs/) "
       "(telemetry.csv, summary.json per case).\n\n";

  // How the simulation differs from the paper, from the gains actually used.
  const CaseOutcome* hs = r.caseById("hover-sm");
  const CaseOutcome* hl = r.caseById("hover-sm-literal");
  s << "## What is simulated\n\n"
    << "The paper's planar model and laws (MODEL.md) in a full 3-D Bullet multibody: vehicle "
       "as floating base, rod and mass on a hinge with the paper's mechanical bound. ";
  if (hs && hs->ran) {
    s << "The default sliding-mode gains are the Table 1 values with surface slopes λ_θ = "
      << num(gainOr(hs->gains, "lambda_theta_1_s", NAN), 2)
      << " 1/s, λ_z = " << num(gainOr(hs->gains, "lambda_z_1_s", NAN), 2)
      << " 1/s, λ_x = " << num(gainOr(hs->gains, "lambda_x_1_s", NAN), 2)
      << " 1/s and k_α = " << num(gainOr(hs->gains, "k_alpha_m_s_rad", NAN), 2)
      << " m/(s·rad). The paper's text implies slope 1 on every surface; with that the "
         "attitude loop (time constant 1/λ_θ) is slower than the swing (period "
      << sec(hs->swing_period_s)
      << " here, with the recoiling base), so the default uses a faster attitude surface "
         "and the *paper-literal* preset";
    if (hl && hl->ran) {
      s << " (λ_θ = " << num(gainOr(hl->gains, "lambda_theta_1_s", NAN), 2) << ")";
    }
    s << " is run next to it. ";
  }
  s << "The [37] law's gains λ_a, k_a and its observer are not published; its runs use the "
       "registry's choice. No input noise, wind or drag unless a world sets them (the "
       "outdoor worlds do).\n\n";

  s << "Verdict rules: *almost zero* = |α| below " << rad(kAlmostZero_rad)
    << " (the settling threshold); *at the end* = max |α| over the last " << sec(kEnvelopeWindow_s)
    << " of the run; *holds the position* = final error below " << metres(kHoldPosition_m)
    << "; without feedback the swing *grows* if the end envelope is "
    << "at least " << num(kGrowsRatio, 1) << "× the post-stop peak, *persists* if at least "
    << num(kPersistsRatio, 1) << "×.\n\n";

  s << "## Claims\n\n" << Reproduction::claimsTable(r) << "\n";

  s << "## All runs\n\n" << casesTable(r) << "\n";

  s << "## Figures\n\n";
  if (r.figures.empty()) s << "No figures were drawn.\n\n";
  for (const std::string& f : r.figures) {
    const std::string name = fs::path(f).filename().string();
    s << "### " << name << "\n\n![" << name << "](figures/" << name << ")\n\n";
  }
  std::string skipped;
  for (const CaseOutcome& c : r.cases) {
    if (!c.ran) skipped += "- " + c.spec.id + ": " + c.skip_reason + "\n";
  }
  if (!skipped.empty()) s << "## Skipped\n\n" << skipped << "\n";
  if (r.interrupted) s << "**Interrupted**: the remaining cases were not run.\n";
  return s.str();
}

}  // namespace

std::string Reproduction::claimsTable(const ReproductionResult& r) {
  std::ostringstream s;
  s << "| # | claim | paper | the paper says | measured here | verdict | why |\n"
       "|---|---|---|---|---|---|---|\n";
  int i = 1;
  for (const ClaimOutcome& c : r.claims) {
    s << "| " << i++ << " | " << c.id << " | " << escapeCell(c.paper_ref) << " | "
      << escapeCell(c.paper_says) << " | " << escapeCell(c.measured) << " | **"
      << toString(c.verdict) << "** | " << escapeCell(c.why) << " |\n";
  }
  return s.str();
}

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

  if (opt.draw_figures) {
    fs::create_directories(out / "figures");
    for (const FigureSpec& f : figureSpecs()) {
      GnuplotFigure figure(f.title);
      for (const std::string& id : f.cases) {
        const CaseOutcome* c = result.caseById(id);
        if (c && c->ran) figure.addRun(c->run_dir + "/telemetry.csv", c->spec.label);
      }
      if (figure.runs().empty()) continue;
      const std::string file = (out / "figures" / f.file).string();
      figure.write(file);
      result.figures.push_back(file);
      say("drew " + file);
    }
  }

  result.claims = buildClaims(result);
  result.report_path = (out / "report.md").string();
  result.report_markdown = reportMarkdown(result, opt);
  writeFileAtomically(result.report_path, result.report_markdown);
  say("wrote " + result.report_path);
  return result;
}

}  // namespace slungsim
