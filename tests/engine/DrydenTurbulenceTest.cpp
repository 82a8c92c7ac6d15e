#include "engine/DrydenTurbulence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/AeroFields.hpp"
#include "engine/RandomStreams.hpp"

namespace slungsim {
namespace {

// (u, v, w): sigma [m/s], L [m]; V = 10 m/s -> T = L/V = 0.5, 0.4, 0.3 s.
const Eigen::Vector3d kSigma(1.5, 1.0, 0.5);
const Eigen::Vector3d kScale(5.0, 4.0, 3.0);
constexpr double kAirspeed = 10.0;
// Lag where (1 - x/2) e^{-x} = 1/e (Dryden v, w autocorrelation), in units of T.
constexpr double kSecondOrderOneOverELag = 0.6251774718163765;

DrydenTurbulence makeTurbulence(std::uint64_t seed) {
  return DrydenTurbulence(kSigma, kScale, kAirspeed, 1.0, Eigen::Matrix3d::Identity(),
                          RandomStreams(seed).stream("turbulence"));
}

std::vector<Eigen::Vector3d> sample(DrydenTurbulence& turbulence, double dt_s, int n) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  for (int k = 1; k <= n; ++k) {
    turbulence.advanceTo(k * dt_s);
    out.push_back(turbulence.velocity_T_m_s());
  }
  return out;
}

double stddev(const std::vector<Eigen::Vector3d>& x, int axis) {
  double mean = 0.0, sq = 0.0;
  for (const auto& v : x) mean += v[axis];
  mean /= x.size();
  for (const auto& v : x) sq += (v[axis] - mean) * (v[axis] - mean);
  return std::sqrt(sq / (x.size() - 1));
}

double autocorrelation(const std::vector<Eigen::Vector3d>& x, int axis, int lag) {
  double mean = 0.0;
  for (const auto& v : x) mean += v[axis];
  mean /= x.size();
  double c0 = 0.0, c = 0.0;
  const std::size_t n = x.size() - lag;
  for (std::size_t i = 0; i < n; ++i) {
    c0 += (x[i][axis] - mean) * (x[i][axis] - mean);
    c += (x[i][axis] - mean) * (x[i + lag][axis] - mean);
  }
  return c / c0;
}

/// First lag (linearly interpolated, in s) where the autocorrelation falls below 1/e.
double oneOverELag_s(const std::vector<Eigen::Vector3d>& x, int axis, double dt_s) {
  const double target = std::exp(-1.0);
  double previous = 1.0;
  for (int lag = 1; lag < 1000; ++lag) {
    const double r = autocorrelation(x, axis, lag);
    if (r < target) return dt_s * (lag - 1 + (previous - target) / (previous - r));
    previous = r;
  }
  return -1.0;
}

TEST(DrydenTurbulenceTest, GivenExplicitSigmaAndL_WhenSampledLong_ThenStdWithin10Percent) {
  // GIVEN sigma = (1.5, 1, 0.5) m/s, 2000 s at 100 Hz (>= 4000 correlation times)
  auto turbulence = makeTurbulence(7);
  const auto x = sample(turbulence, 0.01, 200000);
  // THEN each axis's standard deviation is within 10% of sigma
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(stddev(x, axis), kSigma[axis], 0.10 * kSigma[axis]) << "axis " << axis;
  }
}

TEST(DrydenTurbulenceTest, GivenExplicitL_WhenSampledLong_ThenCorrelationTimesWithin20Percent) {
  auto turbulence = makeTurbulence(11);
  const double dt_s = 0.01;
  const auto x = sample(turbulence, dt_s, 200000);
  // u: first-order, R(tau) = e^{-tau/T}: the 1/e lag is T_u = L_u / V = 0.5 s
  const double t_u = kScale.x() / kAirspeed;
  EXPECT_NEAR(oneOverELag_s(x, 0, dt_s), t_u, 0.20 * t_u);
  // v, w: R(tau) = (1 - tau/2T) e^{-tau/T}: the 1/e lag is 0.625 T
  for (int axis = 1; axis < 3; ++axis) {
    const double lag = kSecondOrderOneOverELag * kScale[axis] / kAirspeed;
    EXPECT_NEAR(oneOverELag_s(x, axis, dt_s), lag, 0.20 * lag) << "axis " << axis;
  }
}

TEST(DrydenTurbulenceTest, GivenCoarseStep_ThenExactDiscretisationKeepsClosedFormAutocorrelation) {
  // GIVEN a step of 0.25 s (half of T_u, comparable to T_v, T_w: a non-exact scheme would be far
  // off)
  auto turbulence = makeTurbulence(3);
  const double dt_s = 0.25;
  const auto x = sample(turbulence, dt_s, 100000);
  // THEN the lag-1 autocorrelation equals the closed form (+-0.03) and sigma holds (10%)
  EXPECT_NEAR(autocorrelation(x, 0, 1), std::exp(-dt_s / 0.5), 0.03);
  for (int axis = 1; axis < 3; ++axis) {
    const double xi = dt_s / (kScale[axis] / kAirspeed);
    EXPECT_NEAR(autocorrelation(x, axis, 1), (1.0 - 0.5 * xi) * std::exp(-xi), 0.03);
    EXPECT_NEAR(stddev(x, axis), kSigma[axis], 0.10 * kSigma[axis]);
  }
}

TEST(DrydenTurbulenceTest, GivenSameSeed_ThenBitIdenticalSamples_AndOtherSeedDiffers) {
  auto a = makeTurbulence(42);
  auto b = makeTurbulence(42);
  auto c = makeTurbulence(43);
  const auto xa = sample(a, 0.001, 2000);
  const auto xb = sample(b, 0.001, 2000);
  const auto xc = sample(c, 0.001, 2000);
  for (std::size_t i = 0; i < xa.size(); ++i) {
    ASSERT_EQ(xa[i], xb[i]) << "sample " << i;  // exact, not approximate
  }
  EXPECT_NE(xa.back(), xc.back());
}

TEST(DrydenTurbulenceTest, GivenOtherConsumerDrawsFirst_ThenTurbulenceSamplesUnchanged) {
  AeroParams params;
  params.wind.turbulence.wind20ft_m_s = 5.0;
  const RandomStreams streams(99);
  AeroFields first = makeAeroFields(params, streams);
  // WHEN another consumer ("input_noise") draws from the same scenario seed in between
  auto noise = streams.stream("input_noise");
  std::normal_distribution<double> gauss(0.0, 1.0);
  double sink = 0.0;
  for (int i = 0; i < 1000; ++i) sink += gauss(noise);
  AeroFields second = makeAeroFields(params, streams);
  // THEN the turbulence sequences are identical
  for (int k = 1; k <= 500; ++k) {
    first.advanceTo(k * 0.001);
    second.advanceTo(k * 0.001);
    ASSERT_EQ(first.wind->velocity_W(0.0, Eigen::Vector3d::Zero()),
              second.wind->velocity_W(0.0, Eigen::Vector3d::Zero()))
        << "tick " << k;
  }
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(DrydenTurbulenceTest, GivenMilLowAltitude_ThenScaleLengthsAndSigmasMatchHandbookFormulas) {
  // h = 100 ft (30.48 m): L_w = 100 ft, L_u = L_v = 100/(0.2593)^1.2 ft = 153.98 m;
  // W20 = 10 m/s: sigma_w = 1 m/s, sigma_u = sigma_v = 1/(0.2593)^0.4 = 1.71585 m/s.
  const Eigen::Vector3d l = DrydenTurbulence::milLowAltitudeScaleLengths_m(30.48);
  EXPECT_NEAR(l.x(), 153.9756132790826, 1e-9);
  EXPECT_NEAR(l.y(), 153.9756132790826, 1e-9);
  EXPECT_NEAR(l.z(), 30.48, 1e-12);
  const Eigen::Vector3d s = DrydenTurbulence::milLowAltitudeSigmas_m_s(30.48, 10.0);
  EXPECT_NEAR(s.x(), 1.7158487129711717, 1e-12);
  EXPECT_NEAR(s.y(), 1.7158487129711717, 1e-12);
  EXPECT_NEAR(s.z(), 1.0, 1e-15);
  // h = 1 m is clamped to 10 ft: L_w = 3.048 m, L_u = 23.0548 m
  const Eigen::Vector3d low = DrydenTurbulence::milLowAltitudeScaleLengths_m(1.0);
  EXPECT_NEAR(low.z(), 3.048, 1e-12);
  EXPECT_NEAR(low.x(), 23.05480061160221, 1e-9);
}

TEST(DrydenTurbulenceTest, GivenHoverInCalmAir_ThenAirspeedIsFlooredAndAxesAreWorld) {
  DrydenParams params;
  params.wind20ft_m_s = 5.0;
  params.min_airspeed_m_s = 1.0;
  DrydenTurbulence turbulence(params, Eigen::Vector3d::Zero(),
                              RandomStreams(1).stream("turbulence"));
  EXPECT_EQ(turbulence.airspeed_m_s(), 1.0);
  EXPECT_TRUE(turbulence.R_WT().isIdentity(1e-15));
  turbulence.setAirspeed_m_s(0.2);
  EXPECT_EQ(turbulence.airspeed_m_s(), 1.0);
  turbulence.setAirspeed_m_s(7.0);
  EXPECT_EQ(turbulence.airspeed_m_s(), 7.0);
}

TEST(DrydenTurbulenceTest, GivenMeanWind_ThenUAxisAlongWindAndAirspeedIsWindSpeed) {
  DrydenParams params;
  params.wind20ft_m_s = 5.0;
  const Eigen::Vector3d mean(0.0, -4.0, 0.0);  // from +y
  DrydenTurbulence turbulence(params, mean, RandomStreams(1).stream("turbulence"));
  EXPECT_DOUBLE_EQ(turbulence.airspeed_m_s(), 4.0);
  EXPECT_TRUE(turbulence.R_WT().col(0).isApprox(Eigen::Vector3d(0.0, -1.0, 0.0), 1e-15));
  EXPECT_TRUE(turbulence.R_WT().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_NEAR(turbulence.R_WT().determinant(), 1.0, 1e-15);
  // the same frozen value at vehicle, rod and mass
  turbulence.advanceTo(0.01);
  EXPECT_EQ(turbulence.velocity_W(0.01, Eigen::Vector3d(0, 0, 5)),
            turbulence.velocity_W(0.01, Eigen::Vector3d(0.1, 0, 4.8)));
}

TEST(DrydenTurbulenceTest, GivenTimeGoingBackwards_ThenThrows) {
  auto turbulence = makeTurbulence(1);
  turbulence.advanceTo(1.0);
  EXPECT_THROW(turbulence.advanceTo(0.5), std::invalid_argument);
  EXPECT_NO_THROW(turbulence.advanceTo(1.0));  // same tick twice is a no-op
}

TEST(DrydenTurbulenceTest, GivenInvalidScaleLength_ThenThrowsNamingTheField) {
  try {
    DrydenTurbulence t(kSigma, Eigen::Vector3d(1.0, 0.0, 1.0), 5.0, 1.0,
                       Eigen::Matrix3d::Identity(), std::mt19937_64(1));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.turbulence.scale_length_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace slungsim
