#include "engine/SensorModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "SimulationTestSupport.hpp"
#include "controllers/SlidingModeController.hpp"
#include "engine/RandomStreams.hpp"

namespace slungsim {
namespace {

Observation truthAt(int k) {
  Observation o;
  o.t_s = 0.004 * k;
  o.p_W = {1.0 * k, 2.0, 3.0};
  o.alpha_rad = 0.01 * k;
  return o;
}

TEST(SensorModel, OffByDefaultReturnsTheTruth) {
  SensorModel sensors(SensorParams{}, RandomStreams(1).stream("sensor_noise"));
  const Observation m = sensors.measure(truthAt(3));
  EXPECT_EQ(m.p_W, truthAt(3).p_W);
  EXPECT_EQ(m.alpha_rad, truthAt(3).alpha_rad);
}

TEST(SensorModel, LatencyDelaysByWholeControlPeriods) {
  // GIVEN a latency of 2 control periods
  SensorParams p;
  p.latency_control_periods = 2;
  SensorModel sensors(p, RandomStreams(1).stream("sensor_noise"));
  // THEN the k-th measurement is the truth of call k-2 (the first calls see the first sample)
  for (int k = 0; k < 10; ++k) {
    const Observation m = sensors.measure(truthAt(k));
    EXPECT_EQ(m.t_s, truthAt(std::max(0, k - 2)).t_s) << "call " << k;
  }
}

TEST(SensorModel, NoiseAndBiasHaveTheRequestedStatistics) {
  // GIVEN sigma 0.02 rad and bias 0.01 rad on alpha, sigma 0.5 m on position
  SensorParams p;
  p.alpha_noise_rad = 0.02;
  p.alpha_bias_rad = 0.01;
  p.position_noise_m = 0.5;
  SensorModel sensors(p, RandomStreams(7).stream("sensor_noise"));
  double sum = 0, sum2 = 0, sum_px2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Observation m = sensors.measure(Observation{});
    sum += m.alpha_rad;
    sum2 += m.alpha_rad * m.alpha_rad;
    sum_px2 += m.p_W.x() * m.p_W.x();
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  // THEN mean and sigma match within 4 standard errors (sigma/sqrt(n) = 1.4e-4)
  EXPECT_NEAR(mean, 0.01, 6e-4);
  EXPECT_NEAR(sigma, 0.02, 0.02 * 0.03);
  EXPECT_NEAR(std::sqrt(sum_px2 / n), 0.5, 0.5 * 0.03);
}

TEST(SensorModel, SameSeedSameSamples) {
  SensorParams p;
  p.alpha_noise_rad = 0.02;
  p.velocity_noise_m_s = 0.1;
  SensorModel a(p, RandomStreams(5).stream("sensor_noise"));
  SensorModel b(p, RandomStreams(5).stream("sensor_noise"));
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(a.measure(truthAt(k)).alpha_rad, b.measure(truthAt(k)).alpha_rad);
  }
}

TEST(SensorModel, RejectsJitterLongerThanAControlPeriod) {
  SensorParams p;
  p.jitter_max_ticks = 4;
  EXPECT_THROW(p.validate(4), std::invalid_argument);
  p.jitter_max_ticks = 3;
  EXPECT_NO_THROW(p.validate(4));
}

TEST(SensorModel, RejectsLatencyOutsideItsRangeNamingTheKeyAndTheRange) {
  // GIVEN latencies outside [0, 1000] (INT_MAX used to overflow latency + 1 and then read the
  // front of an empty pipeline), THEN both the model and validate() throw, naming the field and
  // range.
  for (const int latency : {std::numeric_limits<int>::max(), kMaxLatencyControlPeriods + 1, -1,
                            std::numeric_limits<int>::min()}) {
    SensorParams p;
    p.latency_control_periods = latency;
    try {
      SensorModel sensors(p, RandomStreams(1).stream("sensor_noise"));
      ADD_FAILURE() << "accepted latency " << latency;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("SensorParams::latency_control_periods"),
                std::string::npos);
      EXPECT_NE(std::string(e.what()).find("[0, 1000]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(latency)), std::string::npos);
    }
    EXPECT_THROW(p.validate(4), std::invalid_argument);
  }
}

TEST(SensorModel, LargestLatencyDelaysByExactlyThatManyPeriods) {
  SensorParams p;
  p.latency_control_periods = kMaxLatencyControlPeriods;
  EXPECT_NO_THROW(p.validate(4));
  SensorModel sensors(p, RandomStreams(1).stream("sensor_noise"));
  for (int k = 0; k < kMaxLatencyControlPeriods + 50; ++k) {
    const Observation m = sensors.measure(truthAt(k));
    ASSERT_EQ(m.t_s, truthAt(std::max(0, k - kMaxLatencyControlPeriods)).t_s) << "call " << k;
  }
}

TEST(SensorModel, RejectsNonFiniteSigmasAndBiases) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double SensorParams::*field :
       {&SensorParams::alpha_noise_rad, &SensorParams::alpha_bias_rad,
        &SensorParams::alpha_rate_bias_rad_s, &SensorParams::attitude_noise_rad}) {
    for (const double bad : {inf, -inf, nan}) {
      SensorParams p;
      p.*field = bad;
      EXPECT_THROW(p.validate(4), std::invalid_argument) << bad;
    }
  }
}

TEST(SensorModel, NonFiniteMeasurementsAreCountedAsControllerFailSafes) {
  // GIVEN the sliding-mode law flying 0.2 s (50 control updates at 250 Hz)
  SimulationSetup setup = testing::freeSwingSetup(0.1);
  setup.sim.duration_s = 0.2;
  auto run = [&setup]() {
    Simulation sim(
        setup, std::make_unique<SlidingModeController>(plantModelFor(setup), SlidingModeGains{}),
        std::make_shared<testing::HoldStill>());
    return sim.run();
  };
  // THEN clean measurements give no fail-safe event
  const RunResult clean = run();
  EXPECT_EQ(clean.controller_failsafe_count, 0);
  EXPECT_TRUE(std::isnan(clean.first_failsafe_time_s));
  // WHEN the attitude sensor feeds NaN (a tilt sigma of 1e308 rad overflows the rotation)
  setup.sensors.attitude_noise_rad = 1e308;
  const RunResult nan = run();
  // THEN every control update is counted as a fail-safe, the first at t = 0, and the run
  // itself completes (the fail-safe hovers)
  EXPECT_EQ(nan.status, RunStatus::Completed) << nan.message;
  EXPECT_EQ(nan.controller_failsafe_count, 50);
  EXPECT_EQ(nan.first_failsafe_time_s, 0.0);
}

TEST(SensorModel, SensorNoiseDoesNotChangeTheInputNoiseSamples) {
  // GIVEN a run with input noise, WHEN sensor noise is added, THEN the input-noise draws (seen
  // as command minus its noiseless value for the open-loop controller) are unchanged.
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.2;
  setup.sim.input_noise.thrust_variance_N2 = 0.1;
  const auto quiet = testing::runOpenLoop(setup, {}, 4);
  setup.sensors.alpha_noise_rad = 0.05;
  setup.sensors.position_noise_m = 0.1;
  const auto noisy = testing::runOpenLoop(setup, {}, 4);
  ASSERT_EQ(quiet.samples.size(), noisy.samples.size());
  for (size_t i = 0; i < quiet.samples.size(); ++i) {
    EXPECT_EQ(quiet.samples[i].vehicles.front().command.thrust_N,
              noisy.samples[i].vehicles.front().command.thrust_N);
  }
}

TEST(SensorModel, TimingJitterDelaysTheCommandByAtMostJTicks) {
  // GIVEN jitter of up to 3 ticks on a 4-tick control period, input noise makes each command
  // distinct; WHEN logged every tick, THEN every command change happens 0..3 ticks after a
  // control tick, and not always at 0.
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = 0.4;
  setup.sim.input_noise.thrust_variance_N2 = 0.1;
  setup.sensors.jitter_max_ticks = 3;
  const auto run = testing::runOpenLoop(setup, {}, 1);
  int late = 0;
  for (size_t i = 1; i < run.samples.size(); ++i) {
    if (run.samples[i].vehicles.front().command.thrust_N !=
        run.samples[i - 1].vehicles.front().command.thrust_N) {
      const int offset = static_cast<int>(run.samples[i].tick % 4);
      EXPECT_LE(offset, 3);
      if (offset > 0) ++late;
    }
  }
  EXPECT_GT(late, 10);
}

}  // namespace
}  // namespace slungsim
