#pragma once
// Internal to the reproduction (Reproduction.cpp, ReproductionClaims.cpp, ReproductionReport.cpp):
// the verdict thresholds stated in the report, number formatting, and small facts about a case.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "engine/RunResult.hpp"
#include "studies/Reproduction.hpp"

namespace slungsim::reproduction {

constexpr double kAlmostZero_rad = 0.05;     ///< "almost zero": the metrics' settle threshold
constexpr double kHoldPosition_m = 0.1;      ///< "reached / holds the position"
constexpr double kEnvelopeWindow_s = 2.0;    ///< "at the end": max |alpha| over the last 2 s
constexpr double kGrowsRatio = 1.0;          ///< end envelope / post-stop peak: grows
constexpr double kPersistsRatio = 0.5;       ///< ... persists (undamped) above this
constexpr double kRodStopMargin_rad = 0.01;  ///< hinge this close to the stop counts as a hit
constexpr double kLost_m = 1.0;              ///< final error beyond this: control was lost
constexpr double kPaperSwing_rad = 0.4;      ///< the paper's "from 0.4 rads" level

inline std::string num(double v, int decimals = 3) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "never" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
inline std::string rad(double v) {
  return num(v, 3) + " rad";
}
/// A value that may not have happened (the run ended before its window): "n/a" then.
inline std::string rad(const std::optional<double>& v) {
  return v ? rad(*v) : "n/a (the run ends first)";
}
/// For ClaimOutcome::numbers, where an absent value is NaN (null in the JSON).
inline double valueOrNaN(const std::optional<double>& v) {
  return v.value_or(std::nan(""));
}
inline std::string sec(double v) {
  return std::isinf(v) ? "never" : num(v, 2) + " s";
}
inline std::string metres(double v) {
  return num(v, 3) + " m";
}

inline double gainOr(const GainValues& g, const std::string& key, double fallback) {
  const auto it = g.find(key);
  return it == g.end() ? fallback : it->second;
}

inline const StopResponse* firstStop(const CaseOutcome* c) {
  if (!c || !c->ran || c->metrics.stops.empty()) return nullptr;
  return &c->metrics.stops.front();
}

/// The run ended, or the vehicle ended far from its reference, or the mass went over the top.
inline bool lostControl(const CaseOutcome& c) {
  return c.status != toString(RunStatus::Completed) || c.final_position_error_m > kLost_m ||
         c.alpha_final_envelope_rad >= M_PI / 2;
}

inline std::string lostText(const CaseOutcome& c) {
  if (c.status != toString(RunStatus::Completed))
    return c.status + " at " + num(c.t_end_s, 2) + " s";
  return "lost control (final position error " + num(c.final_position_error_m, 1) + " m, end |α| " +
         num(c.alpha_final_envelope_rad, 2) + " rad)";
}

inline bool hitRodStop(const CaseOutcome& c) {
  return c.alpha_limit_rad > 0 && c.hinge_peak_rad >= c.alpha_limit_rad - kRodStopMargin_rad;
}

/// Why a run lost control, from what the run shows (wind: the sliding-mode law's bounded
/// reaching term against the mean aerodynamic force; otherwise the swing).
std::string lostWhy(const CaseOutcome& c);
/// `c` marked not measured, for the reason given.
ClaimOutcome notMeasured(ClaimOutcome c, const std::string& why);
/// Why case `id` gives nothing to measure.
std::string missingWhy(const ReproductionResult& r, const std::string& id);
/// A hover-type claim: converges to almost zero and holds the position (or follows a moving
/// reference).
ClaimOutcome convergenceClaim(ClaimOutcome claim, const ReproductionResult& r,
                              const std::string& case_id, bool moving_reference = false);
/// "The swing falls to almost zero within 1 s of its peak", after the first abrupt stop.
ClaimOutcome oneSecondClaim(ClaimOutcome claim, const ReproductionResult& r,
                            const std::string& case_id);
/// Adds to the outdoor claim `c` the variant a reader tries next, the same law with integral
/// action on position (case outdoor-sm-integral), and what it explains; nothing if it did not run.
void outdoorIntegralVariant(ClaimOutcome& c, const ReproductionResult& r);

}  // namespace slungsim::reproduction
