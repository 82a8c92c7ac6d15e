// The claims' verdict rules on hand-made case outcomes (no simulation): the words follow the rule
// the report states.

#include "studies/ReproductionClaims.hpp"

#include <gtest/gtest.h>

#include <string>

namespace slungsim {
namespace {

/// The Fig. 4c case after its stop: the post-stop peak (1.421 rad in the shipped world), the end
/// envelope `end_to_peak` x that, and the final position error given.
ReproductionResult noFeedbackRun(double end_to_peak, double final_error_m,
                                 double peak_rad = 1.421) {
  CaseOutcome c;
  c.spec.id = "abrupt-stop-no-feedback";
  c.ran = true;
  c.status = "completed";
  c.controller = "sliding-mode";
  c.gains = {{"k_alpha_m_s_rad", 0.0}};
  StopResponse s;
  s.stop_time_s = 15.0;
  s.peak_alpha_rad = peak_rad;
  s.peak_time_s = 15.4;
  s.alpha_after_peak_rad = 0.548;
  s.settling_time_s = Metrics::kNever;
  c.metrics.stops = {s};
  c.alpha_final_envelope_rad = end_to_peak * s.peak_alpha_rad;
  c.final_position_error_m = final_error_m;
  c.world_duration_s = c.t_end_s = 30.0;
  ReproductionResult r;
  r.cases = {c};
  return r;
}

const ClaimOutcome& fig4c(const std::vector<ClaimOutcome>& claims) {
  for (const ClaimOutcome& c : claims) {
    if (c.id == "fig4c-no-feedback") return c;
  }
  throw std::logic_error("no fig4c claim");
}

TEST(ReproductionClaims, GivenTheSwingBelowThePeakThenFig4cNeverSaysItGrows) {
  // GIVEN the end envelope at 0.74 x the post-stop peak (below the report's 1.0 x "grows"), once
  // with the vehicle 6 m off its reference at the end (lost) and once holding it
  const std::vector<ClaimOutcome> lost = buildClaims(noFeedbackRun(0.74, 6.0));
  const std::vector<ClaimOutcome> held = buildClaims(noFeedbackRun(0.74, 0.01));
  // THEN neither says the swing grows: lost, it says the vehicle was lost; held, it persists
  EXPECT_EQ(fig4c(lost).verdict, Verdict::Agrees);
  EXPECT_EQ(fig4c(lost).why.find("grows"), std::string::npos) << fig4c(lost).why;
  EXPECT_NE(fig4c(lost).why.find("lost control (final position error 6.0 m"), std::string::npos)
      << fig4c(lost).why;
  EXPECT_EQ(fig4c(held).verdict, Verdict::Partly);
  EXPECT_EQ(fig4c(held).why.find("grows"), std::string::npos) << fig4c(held).why;
}

TEST(ReproductionClaims, GivenTheSwingAtOrAboveThePeakThenFig4cSaysItGrowsWithTheRatio) {
  // GIVEN the end envelope at 1.2 x a 0.8 rad peak (0.96 rad: the mass not over the top, which
  // would count as lost), the vehicle holding its reference
  const ClaimOutcome c = fig4c(buildClaims(noFeedbackRun(1.2, 0.01, 0.8)));
  // THEN it grows, by the stated rule, with the measured ratio
  EXPECT_EQ(c.verdict, Verdict::Agrees);
  EXPECT_NE(c.why.find("grows after the stop: its envelope at the end is 1.20 × the post-stop "
                       "peak (grows: at least 1.0 ×)"),
            std::string::npos)
      << c.why;
}

TEST(ReproductionClaims, GivenACutRunThenItsClaimIsNotJudgedButKeepsItsNumbers) {
  // GIVEN the same case cut to 18 s of its world's 30 s
  ReproductionResult r = noFeedbackRun(0.74, 6.0);
  r.cases[0].t_end_s = 18.0;
  r.cases[0].horizon_cut = true;
  // THEN its claim is not judged, says why, and still reports what was measured
  const ClaimOutcome c = fig4c(buildClaims(r));
  EXPECT_EQ(c.verdict, Verdict::NotJudged);
  EXPECT_EQ(toString(c.verdict), "not judged (run cut)");
  EXPECT_NE(c.why.find("abrupt-stop-no-feedback ran 18.00 s of its 30.00 s"), std::string::npos)
      << c.why;
  EXPECT_DOUBLE_EQ(c.numbers.at("end_to_peak_ratio"), 0.74);
}

}  // namespace
}  // namespace slungsim
