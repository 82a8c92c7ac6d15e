#pragma once
// What the controller measures: the true state plus Gaussian noise and constant biases (the
// paper's external IMU on the rod for alpha/alpha_dot; GNSS/IMU-like sigmas for the vehicle),
// delayed by a whole number of control periods (latency). All off by default. Each source draws
// from its own named stream ("sensor_noise"), so adding it does not change other samples.

#include <deque>
#include <random>

#include "controllers/Controller.hpp"

namespace slungsim {

/// Largest accepted latency_control_periods (4 s at the default 250 Hz control rate). The
/// scenario schema (worlds/ScenarioRunKeys.cpp) takes its bound from here.
inline constexpr int kMaxLatencyControlPeriods = 1000;

struct SensorParams {
  double alpha_noise_rad = 0.0;         ///< sigma on alpha and beta
  double alpha_bias_rad = 0.0;          ///< constant bias on alpha and beta
  double alpha_rate_noise_rad_s = 0.0;  ///< sigma on alpha_dot and beta_dot
  double alpha_rate_bias_rad_s = 0.0;
  double position_noise_m = 0.0;       ///< sigma per axis (GNSS-like)
  double velocity_noise_m_s = 0.0;     ///< sigma per axis
  double attitude_noise_rad = 0.0;     ///< sigma of a small rotation about each body axis
  double body_rate_noise_rad_s = 0.0;  ///< sigma per axis (gyro-like)
  int latency_control_periods = 0;  ///< controller sees the measurement of k periods ago [0, 1000]
  int jitter_max_ticks = 0;         ///< command takes effect 0..J physics ticks late (uniform)
  bool anyNoise() const {
    return alpha_noise_rad > 0 || alpha_bias_rad != 0 || alpha_rate_noise_rad_s > 0 ||
           alpha_rate_bias_rad_s != 0 || position_noise_m > 0 || velocity_noise_m_s > 0 ||
           attitude_noise_rad > 0 || body_rate_noise_rad_s > 0;
  }
  /// Throws std::invalid_argument naming the field (`SensorParams::<name>`), its allowed range and
  /// the value: sigmas finite and >= 0, biases finite, latency in [0, kMaxLatencyControlPeriods],
  /// jitter in [0, control_period_ticks).
  void validate(int control_period_ticks) const;
  /// The latency part of validate(), which the SensorModel checks on its own.
  static void validateLatency(int latency_control_periods);
};

class SensorModel {
 public:
  /// Throws std::invalid_argument for a latency outside [0, kMaxLatencyControlPeriods].
  SensorModel(const SensorParams& params, std::mt19937_64 noise_stream);
  /// The measurement the controller gets at this control tick, given the true observation;
  /// valid until the next measure(), reset() or setState(). Once the pipeline is full, the new
  /// measurement reuses the storage of the one it drops (no allocation of its vectors).
  const Observation& measure(const Observation& truth);
  void reset();

  /// The noise stream and the latency pipeline (engine/SimState.hpp).
  struct State {
    std::mt19937_64 rng;
    std::deque<Observation> pipeline;
  };
  State state() const { return {rng_, pipeline_}; }
  void setState(const State& state) {
    rng_ = state.rng;
    pipeline_ = state.pipeline;
  }

 private:
  void addNoise(Observation& o);
  SensorParams params_;
  std::mt19937_64 rng_;
  std::deque<Observation> pipeline_;  ///< last latency+1 measurements
};

}  // namespace slungsim
