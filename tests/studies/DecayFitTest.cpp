#include "studies/DecayFit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slungsim {
namespace {

struct Signal {
  std::vector<double> t_s, x;
};

/// offset + A e^{-sigma t} cos(w t + phi) + a deterministic ripple, sampled at rate_hz.
Signal dampedSinusoid(double sigma_1_s, double w_rad_s, double amplitude, double offset,
                      double duration_s, double rate_hz = 100.0, double phase_rad = 0.3,
                      double ripple = 0.0) {
  Signal s;
  const int n = static_cast<int>(duration_s * rate_hz);
  for (int i = 0; i <= n; ++i) {
    const double t = i / rate_hz;
    s.t_s.push_back(t);
    s.x.push_back(offset +
                  amplitude * std::exp(-sigma_1_s * t) * std::cos(w_rad_s * t + phase_rad) +
                  ripple * std::sin(97.0 * t));
  }
  return s;
}

TEST(DecayFit, RecoversTheDecayRateOfALightlyDampedSwing) {
  // GIVEN alpha = 0.3 e^{-0.2 t} cos(7.5 t + 0.3) + 0.05 rad, 100 Hz, 20 s
  const Signal s = dampedSinusoid(0.2, 7.5, 0.3, 0.05, 20.0);
  // WHEN the decay is fitted
  const DecayEstimate e = DecayFit::fit(s.t_s, s.x);
  // THEN both estimators give sigma = 0.2 1/s within 2%, the period 2 pi / 7.5 within 1%
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.decay_rate_1_s, 0.2, 0.02 * 0.2);
  EXPECT_NEAR(e.log_decrement_rate_1_s, 0.2, 0.02 * 0.2);
  EXPECT_NEAR(e.damped_period_s, 2.0 * std::numbers::pi / 7.5, 0.01 * 2.0 * std::numbers::pi / 7.5);
  EXPECT_GE(e.amplitudes_used, 20);
  EXPECT_NEAR(e.peak_abs_rad, 0.05 + 0.3 * std::cos(0.3), 0.01);
}

TEST(DecayFit, RecoversTheAlphaFeedbackDecayRateFromFewPeaks) {
  // GIVEN the paper's predicted swing with alpha feedback: sigma = 2.5 1/s, w_d = 6.6 rad/s,
  //       from 0.3 rad with a small ripple (2e-5 rad), 100 Hz
  const Signal s = dampedSinusoid(2.5, 6.6, 0.3, -0.02, 5.0, 100.0, 0.0, 2e-5);
  // WHEN the decay is fitted (default floor 2 mrad)
  const DecayEstimate e = DecayFit::fit(s.t_s, s.x);
  // THEN sigma = 2.5 1/s within 2% from the handful of amplitudes above the floor
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.decay_rate_1_s, 2.5, 0.02 * 2.5);
  EXPECT_NEAR(e.log_decrement_rate_1_s, 2.5, 0.02 * 2.5);
  EXPECT_GE(e.amplitudes_used, 3);
  EXPECT_LE(e.amplitudes_used, 8);
}

TEST(DecayFit, OnlyUsesTheWindowAfterTheStartTime) {
  // GIVEN a signal that swings undamped (sigma 0) before t = 10 s and decays at 1 1/s after
  Signal s;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 100.0;
    const double a = t < 10.0 ? 0.2 : 0.2 * std::exp(-1.0 * (t - 10.0));
    s.t_s.push_back(t);
    s.x.push_back(a * std::sin(7.0 * (t - 10.0) + 1.0));
  }
  // WHEN fitted from t = 10 s
  DecayFitOptions options;
  options.start_s = 10.0;
  const DecayEstimate e = DecayFit::fit(s.t_s, s.x, options);
  // THEN the rate is that of the later part, within 2%
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.decay_rate_1_s, 1.0, 0.02);
}

TEST(DecayFit, AGrowingSwingHasANegativeRate) {
  // GIVEN a swing growing as e^{+0.3 t}
  const Signal s = dampedSinusoid(-0.3, 7.0, 0.01, 0.0, 8.0);
  // WHEN fitted THEN the rate is -0.3 1/s within 2%
  const DecayEstimate e = DecayFit::fit(s.t_s, s.x);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.decay_rate_1_s, -0.3, 0.02 * 0.3);
}

TEST(DecayFit, TooFewTurningPointsGiveNoEstimate) {
  // GIVEN a swing that is below the noise floor after its first half-cycle (sigma = 30 1/s)
  const Signal s = dampedSinusoid(30.0, 7.0, 0.3, 0.0, 3.0);
  // WHEN fitted THEN the estimate is flagged invalid and its rates are NaN
  const DecayEstimate e = DecayFit::fit(s.t_s, s.x);
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(std::isnan(e.decay_rate_1_s));
  EXPECT_TRUE(std::isnan(e.log_decrement_rate_1_s));
  // AND a constant signal has no turning points at all
  const Signal flat = dampedSinusoid(0.0, 7.0, 0.0, 0.1, 3.0);
  const DecayEstimate f = DecayFit::fit(flat.t_s, flat.x);
  EXPECT_FALSE(f.valid);
  EXPECT_TRUE(f.extremum_times_s.empty());
}

TEST(DecayFit, RejectsMismatchedOrUnorderedInput) {
  EXPECT_THROW(DecayFit::fit({0.0, 1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(DecayFit::fit({0.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
