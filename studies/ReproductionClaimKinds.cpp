// The kinds of claim several rows of the claims table share, and why a claim could not be
// measured.

#include <cmath>
#include <string>

#include "studies/ReproductionSupport.hpp"

namespace slungsim::reproduction {

/// The sliding-mode law's bounded reaching term against a steady aerodynamic force, or the swing.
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
                              const std::string& case_id, bool moving_reference) {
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
  if (!s->alpha_after_peak_rad) {
    // The run ends before the window 1 s after the peak: nothing to judge. On a run cut by
    // --max-duration that is "not judged" (judgedOnWholeRuns names the cut), else not measured.
    if (!c->horizon_cut) {
      return notMeasured(claim, case_id + " ends before the window 1 s after the swing peak");
    }
    claim.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad}};
    claim.measured = c->controller + ", stop at " + sec(s->stop_time_s) + ": swing peak " +
                     rad(s->peak_alpha_rad) + "; |α| 1 s after the peak " +
                     rad(s->alpha_after_peak_rad);
    claim.verdict = Verdict::NotJudged;
    claim.why = "not judged: " + case_id + " ends before the window 1 s after the swing peak";
    return claim;
  }
  const double after_peak_rad = *s->alpha_after_peak_rad;
  const double k_alpha = gainOr(c->gains, "k_alpha_m_s_rad", 0.0);
  // docs/MODEL.md §5: once the vehicle tracks x_dd = k_alpha alpha_dot the swing is a damped
  // oscillator with decay rate k_alpha / (2 l); the ideal envelope 1 s after the peak follows.
  const double ideal = s->peak_alpha_rad * std::exp(-k_alpha / (2.0 * c->rod_length_m));
  claim.numbers = {{"stop_peak_alpha_rad", s->peak_alpha_rad},
                   {"alpha_1s_after_peak_rad", after_peak_rad},
                   {"settling_time_after_stop_s", s->settling_time_s},
                   {"ideal_alpha_1s_after_peak_rad", ideal},
                   {"hinge_peak_rad", c->hinge_peak_rad},
                   {"paper_level_to_almost_zero_s", c->paper_level_to_almost_zero_s}};
  const double t04 = c->paper_level_to_almost_zero_s;
  claim.measured = c->controller + ", stop at " + sec(s->stop_time_s) + ": swing peak " +
                   rad(s->peak_alpha_rad) + "; |α| 1 s after the peak " + rad(after_peak_rad) +
                   "; |α| < " + rad(kAlmostZero_rad) + " " + sec(s->settling_time_s) +
                   " after the stop" + "; from the last |α| ≥ " + rad(kPaperSwing_rad) +
                   " to |α| < " + rad(kAlmostZero_rad) + ": " +
                   (std::isnan(t04) ? std::string("swing never reached that level") : sec(t04)) +
                   (hitRodStop(*c) ? "; the rod reached its stop" : "");
  std::string model =
      " (ideal tracking, docs/MODEL.md §5: envelope × exp(−k_α/2l) = " + rad(ideal) +
      " for k_α = " + num(k_alpha, 2) + ", l = " + metres(c->rod_length_m) + ")";
  if (lostControl(*c)) {
    claim.verdict = Verdict::Disagrees;
    claim.why = lostText(*c) + "; " + lostWhy(*c);
  } else if (after_peak_rad <= kAlmostZero_rad || t04 <= 1.0) {
    claim.verdict = Verdict::Agrees;
    claim.why = "the swing is almost zero within 1 s" + model;
  } else if (after_peak_rad <= kPersistsRatio * s->peak_alpha_rad) {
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

/// The variant a reader tries next on the outdoor case: the same law with integral action on
/// position (preset position-integral), judged on the same claim, and what it explains.
void outdoorIntegralVariant(ClaimOutcome& c, const ReproductionResult& r) {
  const CaseOutcome* lit = r.caseById("outdoor-sm");
  const CaseOutcome* in = r.caseById("outdoor-sm-integral");
  const StopResponse* si = firstStop(in);
  if (!si || !lit || !lit->ran) return;
  const ClaimOutcome variant = oneSecondClaim(c, r, "outdoor-sm-integral");
  c.numbers["integral.final_position_error_m"] = in->final_position_error_m;
  c.numbers["integral.alpha_1s_after_peak_rad"] = valueOrNaN(si->alpha_after_peak_rad);
  c.numbers["integral.tracking_error_rms_m"] = in->metrics.tracking_error_rms_m;
  c.measured += "; " + in->controller + " (the same law with integral action on position, k_i = " +
                num(gainOr(in->gains, "k_i_x_1_s3", NAN), 2) + " 1/s³): final position error " +
                metres(in->final_position_error_m) + " (" + metres(lit->final_position_error_m) +
                " without), tracking RMS " + metres(in->metrics.tracking_error_rms_m) + " (" +
                metres(lit->metrics.tracking_error_rms_m) + "), swing peak after the stop " +
                rad(si->peak_alpha_rad) + ", |α| 1 s after the peak " +
                rad(si->alpha_after_peak_rad);
  const bool removes_drift = in->final_position_error_m < 0.1 * lit->final_position_error_m;
  c.why +=
      ". With integral action on position, in the same wind and gusts, the final position "
      "error is " +
      metres(in->final_position_error_m) + " against " + metres(lit->final_position_error_m) +
      " and the largest " + metres(in->metrics.tracking_error_max_m) +
      " (on the ramps into "
      "the headwind) against " +
      metres(lit->metrics.tracking_error_max_m) +
      (removes_drift ? ": the drift is the published law's missing integral action, not the α "
                       "feedback"
                     : ": integral action does not remove the drift");
  if (lostControl(*in)) {
    c.why += "; by the report's rule (final error above " + metres(kLost_m) +
             ") that run has still not held its reference at the end, so the 1 s claim is not "
             "judged on it either";
  } else {
    c.why += "; judged on that run the claim reads \"" + std::string(toString(variant.verdict)) +
             "\": " + variant.why;
  }
}

}  // namespace slungsim::reproduction
