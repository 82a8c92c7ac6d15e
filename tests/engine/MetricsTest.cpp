#include "engine/Metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace slungsim {
namespace {

/// Samples at 100 Hz over [0, duration] with alpha(t) and constant inputs.
template <class Alpha>
std::vector<SimSample> synthetic(double duration_s, Alpha alpha, double thrust_N = 7.0,
                                 double torque_Nm = 0.0) {
  std::vector<SimSample> s;
  for (int k = 0; k * 0.01 <= duration_s + 1e-9; ++k) {
    SimSample x;
    x.t_s = k * 0.01;
    x.vehicles.front().alpha_rad = alpha(x.t_s);
    x.vehicles.front().command.thrust_N = thrust_N;
    x.vehicles.front().command.torque_B_Nm = {0, torque_Nm, 0};
    x.vehicles.front().rotor_thrust_N = {1.75, 1.75, 1.75, 1.75};
    s.push_back(x);
  }
  return s;
}

TEST(Metrics, RmsAndPeakOfASineAreTheClosedForm) {
  // GIVEN alpha = 0.2 sin(2 pi t) over a whole number of periods
  const auto s = synthetic(10.0, [](double t) { return 0.2 * std::sin(2 * M_PI * t); });
  const Metrics m = computeMetrics(s, {}, 4.0);
  // THEN RMS = A / sqrt(2) (sampling error < 1e-3 relative), peak = A at t = 0.25 + k
  EXPECT_NEAR(m.alpha_rms_rad, 0.2 / std::sqrt(2.0), 2e-4);
  EXPECT_NEAR(m.alpha_peak_rad, 0.2, 1e-12);
  EXPECT_NEAR(m.alpha_peak_time_s, 0.25, 1e-9);
  EXPECT_TRUE(std::isinf(m.alpha_settling_time_s));  // never settles below 0.05 rad
}

TEST(Metrics, SettlingTimeOfAnExponentialDecay) {
  // GIVEN alpha = 0.4 exp(-2.5 t) (the alpha-feedback decay rate of MODEL.md)
  const auto s = synthetic(5.0, [](double t) { return 0.4 * std::exp(-2.5 * t); });
  const Metrics m = computeMetrics(s, {}, 4.0);
  // THEN |alpha| < 0.05 rad after ln(0.4/0.05)/2.5 = 0.832 s (to the 10 ms sample spacing)
  EXPECT_NEAR(m.alpha_settling_time_s, std::log(0.4 / 0.05) / 2.5, 0.011);
  // ... and 1 s after the peak (t = 0) the envelope is 0.4 exp(-2.5) = 0.0328 rad
  EXPECT_NEAR(m.alpha_after_peak_rad.value(), 0.4 * std::exp(-2.5), 1e-12);
}

TEST(Metrics, ControlEffortIsTheIntegralOfTheSquaredHeldInputs) {
  const auto s = synthetic(
      4.0, [](double) { return 0.0; }, 7.0, 0.1);
  const Metrics m = computeMetrics(s, {}, 4.0);
  EXPECT_NEAR(m.thrust_effort_N2s, 49.0 * 4.0, 1e-9);
  EXPECT_NEAR(m.torque_effort_N2m2s, 0.01 * 4.0, 1e-12);
  EXPECT_EQ(m.thrust_saturation_time_s, 0.0);
}

TEST(Metrics, SaturationTimeCountsSamplesWithARotorAtItsLimit) {
  auto s = synthetic(2.0, [](double) { return 0.0; });
  for (SimSample& x : s) {
    if (x.t_s >= 0.5 && x.t_s < 1.0) x.vehicles.front().rotor_thrust_N[2] = 4.0;
  }
  EXPECT_NEAR(computeMetrics(s, {}, 4.0).thrust_saturation_time_s, 0.5, 1e-9);
}

TEST(Metrics, EachAbruptStopGetsItsOwnSwingPeakAndSettling) {
  // GIVEN two stops at 2 s and 6 s, each followed by a decaying swing of a different size
  const auto s = synthetic(10.0, [](double t) {
    if (t < 2.0) return 0.0;
    if (t < 6.0) return 0.5 * std::exp(-3.0 * (t - 2.0));
    return 0.2 * std::exp(-3.0 * (t - 6.0));
  });
  const Metrics m = computeMetrics(s, {2.0, 6.0}, 4.0);
  ASSERT_EQ(m.stops.size(), 2u);
  EXPECT_NEAR(m.stops[0].peak_alpha_rad, 0.5, 1e-12);
  EXPECT_NEAR(m.stops[1].peak_alpha_rad, 0.2, 1e-12);
  EXPECT_NEAR(m.stops[0].settling_time_s, std::log(0.5 / 0.05) / 3.0, 0.011);
  EXPECT_NEAR(m.stops[1].settling_time_s, std::log(0.2 / 0.05) / 3.0, 0.011);
  EXPECT_NEAR(m.stops[0].alpha_after_peak_rad.value(), 0.5 * std::exp(-3.0), 1e-12);
}

TEST(Metrics, TrackingErrorAndTilt) {
  auto s = synthetic(1.0, [](double) { return 0.0; });
  for (SimSample& x : s) {
    x.body.vehicles.front().p_W = {1.0, 0.0, 5.0};
    x.vehicles.front().reference.p_W = {1.0, 0.0, 4.7};
    x.body.vehicles.front().R_WB =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  const Metrics m = computeMetrics(s, {}, 4.0);
  EXPECT_NEAR(m.tracking_error_rms_m, 0.3, 1e-12);
  EXPECT_NEAR(m.final_tracking_error_m, 0.3, 1e-12);
  EXPECT_NEAR(m.max_tilt_rad, 0.3, 1e-12);
}

/// Samples at 100 Hz over [0, duration] with alpha(t) and beta(t).
template <class Alpha, class Beta>
std::vector<SimSample> synthetic3d(double duration_s, Alpha alpha, Beta beta) {
  auto s = synthetic(duration_s, alpha);
  for (SimSample& x : s) x.vehicles.front().beta_rad = beta(x.t_s);
  return s;
}

TEST(Metrics, BetaOfASineIsTheClosedFormAndAlphaStaysZero) {
  // GIVEN a purely lateral swing beta = 0.25 sin(2 pi t) over whole periods, alpha = 0
  const auto s = synthetic3d(
      10.0, [](double) { return 0.0; }, [](double t) { return 0.25 * std::sin(2 * M_PI * t); });
  const Metrics m = computeMetrics(s, {}, 4.0);
  // THEN beta's RMS = A / sqrt(2), peak = A at t = 0.25 s, it never settles; alpha's are zero;
  // the swing magnitude is |beta|
  EXPECT_NEAR(m.beta_rms_rad, 0.25 / std::sqrt(2.0), 2e-4);
  EXPECT_NEAR(m.beta_peak_rad, 0.25, 1e-12);
  EXPECT_NEAR(m.beta_peak_time_s, 0.25, 1e-9);
  EXPECT_TRUE(std::isinf(m.beta_settling_time_s));
  EXPECT_EQ(m.alpha_peak_rad, 0.0);
  EXPECT_EQ(m.alpha_settling_time_s, 0.0);
  EXPECT_NEAR(m.swing_rms_rad, 0.25 / std::sqrt(2.0), 2e-4);
  EXPECT_NEAR(m.swing_peak_rad, 0.25, 1e-12);
}

TEST(Metrics, AConicalSwingHasAConstantMagnitude) {
  // GIVEN the mass circling: alpha = A cos(w t), beta = A sin(w t)
  const double A = 0.2, w = 7.5;
  const auto s = synthetic3d(
      6.0, [&](double t) { return A * std::cos(w * t); },
      [&](double t) { return A * std::sin(w * t); });
  const Metrics m = computeMetrics(s, {}, 4.0);
  // THEN sqrt(alpha^2 + beta^2) = A at every sample: RMS A (not A / sqrt 2 as each angle's),
  // and the envelope 1 s after the peak is still A
  EXPECT_NEAR(m.swing_rms_rad, A, 1e-12);
  EXPECT_NEAR(m.swing_after_peak_rad.value(), A, 1e-12);
  EXPECT_NEAR(m.alpha_rms_rad, A / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(m.beta_rms_rad, A / std::sqrt(2.0), 2e-3);
  EXPECT_TRUE(std::isinf(m.swing_settling_time_s));
}

TEST(Metrics, PerStopSwingMagnitudeOfADecayingConicalSwing) {
  // GIVEN still until a stop at 1 s, then alpha, beta = 0.4 exp(-2.5 tau) (cos, sin)(6 tau)
  auto decay = [](double t) { return t < 1.0 ? 0.0 : 0.4 * std::exp(-2.5 * (t - 1.0)); };
  const auto s = synthetic3d(
      6.0, [&](double t) { return decay(t) * std::cos(6.0 * (t - 1.0)); },
      [&](double t) { return decay(t) * std::sin(6.0 * (t - 1.0)); });
  const Metrics m = computeMetrics(s, {1.0}, 4.0);
  ASSERT_EQ(m.stops.size(), 1u);
  const StopResponse& r = m.stops[0];
  // THEN the magnitude is the envelope 0.4 exp(-2.5 tau): peak 0.4 at the stop, 0.4 exp(-2.5)
  // one second later, below 0.05 rad after ln(8)/2.5 = 0.832 s (to the 10 ms spacing)
  EXPECT_NEAR(r.peak_swing_rad, 0.4, 1e-12);
  EXPECT_NEAR(r.swing_peak_time_s, 1.0, 1e-9);
  EXPECT_NEAR(r.swing_after_peak_rad.value(), 0.4 * std::exp(-2.5), 1e-12);
  EXPECT_NEAR(r.swing_settling_time_s, std::log(0.4 / 0.05) / 2.5, 0.011);
  // ... while |alpha| alone dips below the threshold earlier, at a zero of cos
  EXPECT_LT(r.settling_time_s, r.swing_settling_time_s);
}

TEST(Metrics, LateralErrorIsTheYDistanceToTheReference) {
  auto s = synthetic(2.0, [](double) { return 0.0; });
  for (SimSample& x : s) {
    x.body.vehicles.front().p_W = {1.0, 0.4 + x.t_s, 5.0};
    x.vehicles.front().reference.p_W = {0.2, x.t_s, 5.0};
  }
  const Metrics m = computeMetrics(s, {}, 4.0);
  EXPECT_NEAR(m.lateral_error_rms_m, 0.4, 1e-12);
  EXPECT_NEAR(m.lateral_error_max_m, 0.4, 1e-12);
  EXPECT_NEAR(m.final_lateral_error_m, 0.4, 1e-12);
  EXPECT_NEAR(m.tracking_error_rms_m, std::hypot(0.8, 0.4), 1e-12);
}

}  // namespace
}  // namespace slungsim
