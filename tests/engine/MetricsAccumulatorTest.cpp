// The streaming metrics against a direct implementation of their definitions (Metrics.hpp):
// every window is searched over the whole sample vector, as a reader would compute them by hand.
#include "engine/MetricsAccumulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace slungsim {
namespace {

/// The swing signals the metrics are defined on.
using Signal = double (*)(const SimSample&);
double absAlpha(const SimSample& x) {
  return std::abs(x.vehicles.front().alpha_rad);
}
double absBeta(const SimSample& x) {
  return std::abs(x.vehicles.front().beta_rad);
}
double swingMagnitude(const SimSample& x) {
  return std::sqrt(x.vehicles.front().alpha_rad * x.vehicles.front().alpha_rad +
                   x.vehicles.front().beta_rad * x.vehicles.front().beta_rad);
}

double peakIn(const std::vector<SimSample>& s, double from, double to, double* when,
              Signal signal = absAlpha) {
  double peak = 0.0;
  for (const SimSample& x : s) {
    if (x.t_s >= from && x.t_s <= to && signal(x) > peak) {
      peak = signal(x);
      if (when) *when = x.t_s;
    }
  }
  return peak;
}

/// The envelope after a peak at `when`: the window's peak, or nothing when the samples end before
/// the window does (a value that never happened).
std::optional<double> envelopeAfter(const std::vector<SimSample>& s, double when,
                                    const MetricsOptions& o, Signal signal = absAlpha) {
  const double from = when + o.after_peak_delay_s, to = from + o.after_peak_window_s;
  if (s.empty() || s.back().t_s < to - 1e-9) return std::nullopt;
  return peakIn(s, from, to, nullptr, signal);
}

double settleIn(const std::vector<SimSample>& s, double from, double to, const MetricsOptions& o,
                Signal signal = absAlpha) {
  double last_above = -1.0, last_t = 0.0;
  bool any = false;
  for (const SimSample& x : s) {
    if (x.t_s < from || x.t_s > to) continue;
    any = true;
    last_t = x.t_s;
    if (signal(x) >= o.settle_threshold_rad) last_above = x.t_s;
  }
  if (!any) return Metrics::kNever;
  if (last_above < 0) return 0.0;
  return last_t - last_above < o.settle_dwell_s ? Metrics::kNever : last_above - from;
}

/// A decaying swing excited anew at each stop, with noise: many turning points and windows.
std::vector<SimSample> swingWithStops(const std::vector<double>& stops, double duration_s,
                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.004);
  std::vector<SimSample> out;
  for (int k = 0; k * 0.01 <= duration_s + 1e-9; ++k) {
    SimSample s;
    s.t_s = 0.01 * k;
    double a = 0.3 * std::exp(-0.5 * s.t_s) * std::cos(6.0 * s.t_s);
    for (double stop : stops) {
      if (s.t_s >= stop)
        a += 0.5 * std::exp(-1.2 * (s.t_s - stop)) * std::sin(6.5 * (s.t_s - stop));
    }
    s.vehicles.front().alpha_rad = a + noise(rng);
    // A lateral swing of its own (decaying slower, another frequency), excited by the stops too.
    double b = 0.2 * std::exp(-0.3 * s.t_s) * std::sin(5.0 * s.t_s);
    for (double stop : stops) {
      if (s.t_s >= stop)
        b += 0.15 * std::exp(-0.8 * (s.t_s - stop)) * std::cos(5.5 * (s.t_s - stop));
    }
    s.vehicles.front().beta_rad = b + noise(rng);
    s.body.vehicles.front().p_W = {std::sin(s.t_s), 0.1 * s.t_s + 0.3 * std::sin(0.7 * s.t_s),
                                   5.0 + noise(rng)};
    s.vehicles.front().reference.p_W = {0.0, 0.1 * s.t_s, 5.0};
    s.vehicles.front().command.thrust_N = 1.5 + noise(rng);
    s.vehicles.front().command.torque_B_Nm = {noise(rng), noise(rng), 0.0};
    s.vehicles.front().rotor_thrust_N = {0.4, 0.4, k % 7 == 0 ? 0.0 : 0.4, 0.4};
    out.push_back(s);
  }
  return out;
}

TEST(MetricsAccumulator, EqualsTheDefinitionsBitForBitAtEveryPrefix) {
  const MetricsOptions o;
  const std::vector<double> stops = {2.0, 4.5, 5.2, 9.0, 14.0, 30.0};  // one after the end
  const std::vector<SimSample> all = swingWithStops(stops, 16.0, 7);
  MetricsAccumulator acc(stops, 4.0, o);
  std::vector<SimSample> prefix;
  for (size_t i = 0; i < all.size(); ++i) {
    acc.add(all[i]);
    prefix.push_back(all[i]);
    if (i % 97 != 0 && i + 1 != all.size()) continue;
    const Metrics m = acc.result();
    double peak_t = 0.0;
    const double peak = peakIn(prefix, -1e9, 1e9, &peak_t);
    ASSERT_EQ(m.alpha_peak_rad, peak) << i;
    ASSERT_EQ(m.alpha_peak_time_s, peak_t) << i;
    ASSERT_EQ(m.alpha_after_peak_rad, envelopeAfter(prefix, peak_t, o)) << i;
    ASSERT_EQ(m.alpha_settling_time_s, settleIn(prefix, prefix.front().t_s, prefix.back().t_s, o));
    size_t expected_stops = 0;
    for (size_t k = 0; k < stops.size() && stops[k] <= prefix.back().t_s; ++k) {
      ++expected_stops;
      const double end =
          std::min(stops[k] + o.stop_window_s, k + 1 < stops.size() ? stops[k + 1] - 1e-9 : 1e300);
      double when = stops[k];
      const double p = peakIn(prefix, stops[k], end, &when);
      ASSERT_LT(k, m.stops.size());
      EXPECT_EQ(m.stops[k].peak_alpha_rad, p) << "stop " << k << " at sample " << i;
      EXPECT_EQ(m.stops[k].peak_time_s, when);
      EXPECT_EQ(m.stops[k].alpha_after_peak_rad, envelopeAfter(prefix, when, o))
          << "stop " << k << " at sample " << i;
      EXPECT_EQ(m.stops[k].settling_time_s, settleIn(prefix, stops[k], end, o));
    }
    ASSERT_EQ(m.stops.size(), expected_stops);
    double sum = 0.0, thrust = 0.0, saturated = 0.0;
    for (size_t j = 0; j < prefix.size(); ++j) {
      sum += prefix[j].vehicles.front().alpha_rad * prefix[j].vehicles.front().alpha_rad;
      if (j + 1 < prefix.size()) {
        const double dt = prefix[j + 1].t_s - prefix[j].t_s;
        thrust += prefix[j].vehicles.front().command.thrust_N *
                  prefix[j].vehicles.front().command.thrust_N * dt;
        if (j % 7 == 0) saturated += dt;
      }
    }
    EXPECT_EQ(m.alpha_rms_rad, std::sqrt(sum / static_cast<double>(prefix.size())));
    EXPECT_EQ(m.thrust_effort_N2s, thrust);
    EXPECT_EQ(m.thrust_saturation_time_s, saturated);
  }
}

/// The overall and per-stop responses of `signal` in `m`, against the definitions.
void expectSwingMetrics(const std::vector<SimSample>& prefix, const MetricsOptions& o,
                        Signal signal, double peak, double peak_time,
                        std::optional<double> after_peak, double settling, double rms,
                        const char* what) {
  double when = 0.0;
  EXPECT_EQ(peak, peakIn(prefix, -1e9, 1e9, &when, signal)) << what;
  EXPECT_EQ(peak_time, when) << what;
  EXPECT_EQ(after_peak, envelopeAfter(prefix, when, o, signal)) << what;
  EXPECT_EQ(settling, settleIn(prefix, prefix.front().t_s, prefix.back().t_s, o, signal)) << what;
  double sum = 0.0;
  for (const SimSample& x : prefix) sum += signal(x) * signal(x);
  EXPECT_DOUBLE_EQ(rms, std::sqrt(sum / static_cast<double>(prefix.size()))) << what;
}

TEST(MetricsAccumulator, BetaSwingMagnitudeAndLateralErrorEqualTheirDefinitionsAtEveryPrefix) {
  const MetricsOptions o;
  const std::vector<double> stops = {2.0, 4.5, 5.2, 9.0, 14.0, 30.0};
  const std::vector<SimSample> all = swingWithStops(stops, 16.0, 11);
  MetricsAccumulator acc(stops, 4.0, o);
  std::vector<SimSample> prefix;
  for (size_t i = 0; i < all.size(); ++i) {
    acc.add(all[i]);
    prefix.push_back(all[i]);
    if (i % 89 != 0 && i + 1 != all.size()) continue;
    const Metrics m = acc.result();
    expectSwingMetrics(prefix, o, absBeta, m.beta_peak_rad, m.beta_peak_time_s,
                       m.beta_after_peak_rad, m.beta_settling_time_s, m.beta_rms_rad, "beta");
    expectSwingMetrics(prefix, o, swingMagnitude, m.swing_peak_rad, m.swing_peak_time_s,
                       m.swing_after_peak_rad, m.swing_settling_time_s, m.swing_rms_rad, "swing");
    for (size_t k = 0; k < m.stops.size(); ++k) {
      const double end =
          std::min(stops[k] + o.stop_window_s, k + 1 < stops.size() ? stops[k + 1] - 1e-9 : 1e300);
      double when = stops[k];
      EXPECT_EQ(m.stops[k].peak_swing_rad, peakIn(prefix, stops[k], end, &when, swingMagnitude))
          << "stop " << k << " at sample " << i;
      EXPECT_EQ(m.stops[k].swing_peak_time_s, when);
      EXPECT_EQ(m.stops[k].swing_after_peak_rad, envelopeAfter(prefix, when, o, swingMagnitude));
      EXPECT_EQ(m.stops[k].swing_settling_time_s,
                settleIn(prefix, stops[k], end, o, swingMagnitude));
    }
    double sum = 0.0, max = 0.0;
    for (const SimSample& x : prefix) {
      const double ey =
          std::abs(x.body.vehicles.front().p_W.y() - x.vehicles.front().reference.p_W.y());
      sum += ey * ey;
      max = std::max(max, ey);
    }
    EXPECT_DOUBLE_EQ(m.lateral_error_rms_m, std::sqrt(sum / static_cast<double>(prefix.size())));
    EXPECT_EQ(m.lateral_error_max_m, max);
    EXPECT_EQ(m.final_lateral_error_m, std::abs(prefix.back().body.vehicles.front().p_W.y() -
                                                prefix.back().vehicles.front().reference.p_W.y()));
  }
}

TEST(MetricsAccumulator, InPlanarFlightTheSwingMagnitudeIsAlpha) {
  // GIVEN beta = 0 throughout
  const std::vector<double> stops = {2.0, 4.5, 9.0};
  std::vector<SimSample> all = swingWithStops(stops, 12.0, 3);
  for (SimSample& s : all) s.vehicles.front().beta_rad = 0.0;
  const Metrics m = computeMetrics(all, stops, 4.0);
  // THEN every swing metric equals alpha's, bit for bit, and beta's are zero
  EXPECT_EQ(m.swing_peak_rad, m.alpha_peak_rad);
  EXPECT_EQ(m.swing_rms_rad, m.alpha_rms_rad);
  EXPECT_EQ(m.swing_settling_time_s, m.alpha_settling_time_s);
  EXPECT_EQ(m.beta_peak_rad, 0.0);
  EXPECT_EQ(m.beta_settling_time_s, 0.0);
  ASSERT_EQ(m.stops.size(), stops.size());
  for (const StopResponse& s : m.stops) {
    EXPECT_EQ(s.peak_swing_rad, s.peak_alpha_rad);
    EXPECT_EQ(s.swing_after_peak_rad, s.alpha_after_peak_rad);
    EXPECT_EQ(s.swing_settling_time_s, s.settling_time_s);
  }
}

TEST(MetricsAccumulator, AnEnvelopeAfterThePeakThatTheRunEndsBeforeIsAbsentNotZero) {
  // GIVEN a swing that peaks at 15.47 s after a stop at 15 s (the abrupt stop's shape), logged at
  // 100 Hz, and runs that end before, inside and after the window 1.0-1.5 s after that peak
  const std::vector<double> stops = {15.0};
  auto swing = [](double t_s) {
    return t_s < 15.0 ? 0.0 : 0.9 * std::exp(-0.2 * (t_s - 15.0)) * std::sin(3.34 * (t_s - 15.0));
  };
  for (const double end_s : {16.0, 16.9, 16.97, 17.5}) {
    std::vector<SimSample> samples;
    for (int k = 0; 0.01 * k <= end_s + 1e-12; ++k) {
      SimSample x;
      x.t_s = 0.01 * k;
      x.vehicles.front().alpha_rad = swing(x.t_s);
      samples.push_back(x);
    }
    const Metrics m = computeMetrics(samples, stops, 4.0);
    ASSERT_EQ(m.stops.size(), 1u);
    const double window_end_s = m.alpha_peak_time_s + 1.5;
    // THEN the envelope exists exactly when the samples reach the window's end, and then it is
    // the window's largest |alpha| (> 0: the swing decays by e^-0.3 over 1.5 s, it does not end)
    if (end_s + 1e-9 < window_end_s) {
      EXPECT_FALSE(m.alpha_after_peak_rad.has_value()) << end_s;
      EXPECT_FALSE(m.swing_after_peak_rad.has_value()) << end_s;
      EXPECT_FALSE(m.stops[0].alpha_after_peak_rad.has_value()) << end_s;
      EXPECT_FALSE(m.stops[0].swing_after_peak_rad.has_value()) << end_s;
    } else {
      ASSERT_TRUE(m.alpha_after_peak_rad.has_value()) << end_s;
      EXPECT_GT(*m.alpha_after_peak_rad, 0.9 * std::exp(-0.2 * 2.0) * 0.5) << end_s;
      EXPECT_EQ(m.stops[0].alpha_after_peak_rad, m.alpha_after_peak_rad) << end_s;
    }
  }
}

TEST(MetricsAccumulator, NoSamplesGivesDefaultMetrics) {
  const Metrics m = MetricsAccumulator({1.0}, 4.0).result();
  EXPECT_EQ(m.alpha_peak_rad, 0.0);
  EXPECT_TRUE(m.stops.empty());
}

}  // namespace
}  // namespace slungsim
