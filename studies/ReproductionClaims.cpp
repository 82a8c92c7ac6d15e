#include "studies/ReproductionClaims.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "studies/ReproductionSupport.hpp"

namespace slungsim {
namespace {

using namespace reproduction;

// One measuring function per claim (the claim's id, reference and words come from kClaims).

ClaimOutcome fig2Hover(ClaimOutcome c, const ReproductionResult& r) {
  return convergenceClaim(c, r, "hover-sm");
}

ClaimOutcome fig2PaperLiteral(ClaimOutcome c, const ReproductionResult& r) {
  c = convergenceClaim(c, r, "hover-sm-literal");
  const CaseOutcome* lit = r.caseById("hover-sm-literal");
  if (lit && lit->ran && c.verdict != Verdict::Agrees) {
    const double lambda_theta = gainOr(lit->gains, "lambda_theta_1_s", NAN);
    c.why += "; with λ_θ = " + num(lambda_theta, 2) +
             " the attitude surface's time constant 1/λ_θ = " + sec(1.0 / lambda_theta) +
             " is not shorter than the swing period " + sec(lit->swing_period_s) +
             ", so the α feedback acts late and feeds the swing (docs/MODEL.md §4); the default "
             "preset's faster attitude surface is what makes the paper's claim hold here";
  }
  return c;
}

ClaimOutcome fig3Forward(ClaimOutcome c, const ReproductionResult& r) {
  return convergenceClaim(c, r, "forward-sm", true);
}

ClaimOutcome fig4bFeedback(ClaimOutcome c, const ReproductionResult& r) {
  const CaseOutcome* fb = r.caseById("abrupt-stop-sm");
  const StopResponse* s = firstStop(fb);
  if (!s) {
    return notMeasured(c, missingWhy(r, "abrupt-stop-sm"));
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
    return c;
  }
}

ClaimOutcome abstractOneSecond(ClaimOutcome c, const ReproductionResult& r) {
  return oneSecondClaim(c, r, "abrupt-stop-sm");
}

ClaimOutcome fig4cNoFeedback(ClaimOutcome c, const ReproductionResult& r) {
  const CaseOutcome* nf = r.caseById("abrupt-stop-no-feedback");
  const StopResponse* s = firstStop(nf);
  if (!s) {
    return notMeasured(c, missingWhy(r, "abrupt-stop-no-feedback"));
  } else {
    const double ratio = nf->alpha_final_envelope_rad / s->peak_alpha_rad;
    const StopResponse* fb = firstStop(r.caseById("abrupt-stop-sm"));
    c.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                 {"alpha_1s_after_peak_rad", valueOrNaN(s->alpha_after_peak_rad)},
                 {"alpha_final_envelope_rad", nf->alpha_final_envelope_rad},
                 {"end_to_peak_ratio", ratio}};
    c.measured = nf->controller +
                 " with k_α = " + num(gainOr(nf->gains, "k_alpha_m_s_rad", NAN), 2) +
                 ": swing peak " + rad(s->peak_alpha_rad) + "; |α| 1 s after the peak " +
                 rad(s->alpha_after_peak_rad) +
                 (fb ? " (with feedback: " + rad(fb->alpha_after_peak_rad) + ")" : "") +
                 "; max |α| over the last " + sec(kEnvelopeWindow_s) + " " +
                 rad(nf->alpha_final_envelope_rad) + " = " + num(ratio, 2) + " × the peak";
    if (lostControl(*nf)) {
      c.verdict = Verdict::Agrees;
      c.why = "without α feedback the swing takes the vehicle over: " + lostText(*nf);
    } else if (ratio >= kGrowsRatio) {
      c.verdict = Verdict::Agrees;
      c.why = "the swing grows after the stop: its envelope at the end is " + num(ratio, 2) +
              " × the post-stop peak (grows: at least " + num(kGrowsRatio, 1) + " ×)";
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
    return c;
  }
}

ClaimOutcome fig5Comparison37(ClaimOutcome c, const ReproductionResult& r) {
  const CaseOutcome* c37 = r.caseById("sawtooth-c37");
  const StopResponse* s = firstStop(c37);
  if (!s) {
    return notMeasured(c, missingWhy(r, "sawtooth-c37"));
  } else {
    const CaseOutcome* lit = r.caseById("sawtooth-c37-literal");
    const StopResponse* sl = firstStop(lit);
    const StopResponse* sm = firstStop(r.caseById("abrupt-stop-sm"));
    c.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                 {"alpha_final_envelope_rad", c37->alpha_final_envelope_rad},
                 {"hinge_peak_rad", c37->hinge_peak_rad},
                 {"failed", c37->status == toString(RunStatus::Completed) ? 0.0 : 1.0}};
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
                       "The paper gives neither λ_a, k_a nor its observer (docs/MODEL.md §6), so "
                       "which gains fail is a choice";
    } else if (hitRodStop(*c37) || overshoots || c37->alpha_final_envelope_rad > kAlmostZero_rad) {
      c.verdict = Verdict::Partly;
      c.why =
          "the swing overshoots or persists (the [37] law has no α term), but the run "
          "does not fail; the paper gives neither λ_a, k_a nor its observer, so the gains "
          "here are a choice (docs/MODEL.md §6)";
    } else {
      c.verdict = Verdict::Disagrees;
      c.why = "with these (not published) λ_a, k_a the [37] law handles the stop";
    }
    return c;
  }
}

ClaimOutcome table2Outdoor(ClaimOutcome c, const ReproductionResult& r) {
  c = oneSecondClaim(c, r, "outdoor-sm");
  const StopResponse* nf = firstStop(r.caseById("outdoor-no-feedback"));
  if (c.verdict != Verdict::NotMeasured && nf) {
    c.numbers["no_feedback_alpha_1s_after_peak_rad"] = valueOrNaN(nf->alpha_after_peak_rad);
    c.measured += "; without α feedback: swing peak " + rad(nf->peak_alpha_rad) +
                  ", |α| 1 s after the peak " + rad(nf->alpha_after_peak_rad);
  }
  if (c.verdict != Verdict::NotMeasured) outdoorIntegralVariant(c, r);
  return c;
}

ClaimOutcome baselinesAbruptStop(ClaimOutcome c, const ReproductionResult& r) {
  std::string list, lost;
  for (const char* id :
       {"abrupt-stop-sm", "abrupt-stop-pid", "abrupt-stop-lqr", "abrupt-stop-lqr-no-alpha"}) {
    const CaseOutcome* k = r.caseById(id);
    const StopResponse* st = firstStop(k);
    if (!st) continue;
    c.numbers[std::string(id) + ".alpha_1s_after_peak_rad"] = valueOrNaN(st->alpha_after_peak_rad);
    list += (list.empty() ? "" : "; ") + k->controller + ": peak " + rad(st->peak_alpha_rad) +
            ", 1 s later " + rad(st->alpha_after_peak_rad) + ", settles " +
            sec(st->settling_time_s) + (lostControl(*k) ? ", " + lostText(*k) : "");
    if (lostControl(*k)) lost += (lost.empty() ? "" : ", ") + k->controller;
  }
  if (list.empty()) {
    return notMeasured(c, missingWhy(r, "abrupt-stop-pid"));
  } else {
    c.measured = list;
    c.why = lost.empty() ? "every baseline recovers from the stop"
                         : lost +
                               " lose the vehicle: these laws are designed about hover "
                               "and the stop's large swing and tilt leave that region";
    return c;
  }
}

ClaimOutcome hoverAllControllers(ClaimOutcome c, const ReproductionResult& r) {
  int held = 0, total = 0;
  std::string list, swinging;
  for (const char* id : {"hover-sm", "hover-c37", "hover-pid", "hover-lqr", "hover-lqr-no-alpha"}) {
    const CaseOutcome* k = r.caseById(id);
    if (!k || !k->ran) continue;
    ++total;
    const bool pos =
        k->status == toString(RunStatus::Completed) && k->final_position_error_m <= kHoldPosition_m;
    const bool still = k->alpha_final_envelope_rad <= kAlmostZero_rad;
    held += pos;
    if (!still) swinging += (swinging.empty() ? "" : ", ") + k->controller;
    c.numbers[std::string(id) + ".final_position_error_m"] = k->final_position_error_m;
    c.numbers[std::string(id) + ".alpha_final_envelope_rad"] = k->alpha_final_envelope_rad;
    list += (list.empty() ? "" : "; ") + k->controller + " " + metres(k->final_position_error_m) +
            ", " + rad(k->alpha_final_envelope_rad);
  }
  if (total == 0) {
    return notMeasured(c, "no hover case was run");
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
    return c;
  }
}

/// Every verdict reads its runs to their end (the swing envelope over the last seconds, the final
/// position error, the settling after a stop, whether control was lost), so a run cut shorter
/// than its world would be misread: a claim that reads one keeps its numbers but is not judged.
ClaimOutcome judgedOnWholeRuns(ClaimOutcome c, const ReproductionResult& r,
                               const std::vector<std::string>& cases) {
  if (c.verdict == Verdict::NotMeasured) return c;
  std::string cut;
  for (const std::string& id : cases) {
    const CaseOutcome* k = r.caseById(id);
    if (k && k->ran && k->horizon_cut) {
      cut += (cut.empty() ? "" : ", ") + id + " ran " + sec(k->t_end_s) + " of its " +
             sec(k->world_duration_s);
    }
  }
  if (cut.empty()) return c;
  c.verdict = Verdict::NotJudged;
  c.why = "not judged: " + cut +
          " (--max-duration), and the verdict reads the flight to its end (the swing and the "
          "position error at the end, the settling after the stop)";
  return c;
}

/// A claim of the paper: what it says (the report's words), and how it is measured.
struct ClaimSpec {
  const char* id;
  const char* paper_ref;
  const char* paper_says;
  Verdict initial;
  ClaimOutcome (*measure)(ClaimOutcome claim, const ReproductionResult& r);
  std::vector<std::string> cases;  ///< the cases it reads
};

// The claims, in report order.
const ClaimSpec kClaims[] = {
    {"fig2-hover",
     "Fig. 2",
     "\"The angular position of the quadcopter θ and slung-mass angular position α reduce "
     "oscillations until they converge to almost zero.\"",
     Verdict::NotMeasured,
     fig2Hover,
     {"hover-sm"}},
    {"fig2-paper-literal",
     "Fig. 2, Table 1",
     "The same hover with the laws as printed: Table 1 gains, every sliding surface of "
     "slope 1 (preset paper-literal)",
     Verdict::NotMeasured,
     fig2PaperLiteral,
     {"hover-sm-literal"}},
    {"fig3-forward",
     "Fig. 3",
     "\"In this case, the performance of the simulations are similar to the hover flight "
     "simulations.\"",
     Verdict::NotMeasured,
     fig3Forward,
     {"forward-sm"}},
    {"fig4b-feedback",
     "Fig. 4b",
     "\"Applying α angle feedback, the oscillations are reduced in a bounded small "
     "region.\"",
     Verdict::NotMeasured,
     fig4bFeedback,
     {"abrupt-stop-sm"}},
    {"abstract-1s",
     "Abstract, Sec. 5 (outdoor); simulated here on Fig. 4b",
     "\"In the case of α angle feedback the oscillations were reduced from 0.4 rads to almost "
     "0 in 1 s.\"",
     Verdict::NotMeasured,
     abstractOneSecond,
     {"abrupt-stop-sm"}},
    {"fig4c-no-feedback",
     "Fig. 4c, Sec. 3.4",
     "Without α feedback \"the oscillations increasing quickly\"",
     Verdict::NotMeasured,
     fig4cNoFeedback,
     {"abrupt-stop-no-feedback", "abrupt-stop-sm"}},
    {"fig5-comparison-37",
     "Fig. 5",
     "\"Figure 5 shows the α angle overshot and the simulation fails when the "
     "velocity reference changes abruptly with a sawtooth velocity input.\"",
     Verdict::NotMeasured,
     fig5Comparison37,
     {"sawtooth-c37", "sawtooth-c37-literal", "abrupt-stop-sm"}},
    {"table2-outdoor",
     "Table 2, Figs. 8-9",
     "Outdoors (wind 10 m/s from the East, gusts 20 m/s), with α feedback the oscillation "
     "falls \"from 0.4 rads to almost 0 in 1 s\"; without it the oscillation persists",
     Verdict::NotMeasured,
     table2Outdoor,
     {"outdoor-sm", "outdoor-no-feedback", "outdoor-sm-integral"}},
    {"baselines-abrupt-stop",
     "not in the paper",
     "PID cascade and LQR (with and without α) on the same abrupt stop",
     Verdict::Info,
     baselinesAbruptStop,
     {"abrupt-stop-sm", "abrupt-stop-pid", "abrupt-stop-lqr", "abrupt-stop-lqr-no-alpha"}},
    {"hover-all-controllers",
     "not in the paper",
     "Every controller stabilises hover from the paper's initial condition",
     Verdict::NotMeasured,
     hoverAllControllers,
     {"hover-sm", "hover-c37", "hover-pid", "hover-lqr", "hover-lqr-no-alpha"}},
};

}  // namespace

std::vector<ClaimOutcome> buildClaims(const ReproductionResult& r) {
  std::vector<ClaimOutcome> claims;
  for (const ClaimSpec& spec : kClaims) {
    claims.push_back(judgedOnWholeRuns(
        spec.measure({spec.id, spec.paper_ref, spec.paper_says, "", spec.initial, "", {}}, r), r,
        spec.cases));
  }
  return claims;
}

}  // namespace slungsim
