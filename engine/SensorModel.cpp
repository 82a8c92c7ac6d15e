#include "engine/SensorModel.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

std::string str(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void SensorParams::validateLatency(int latency_control_periods) {
  if (latency_control_periods < 0 || latency_control_periods > kMaxLatencyControlPeriods) {
    throw std::invalid_argument("SensorParams::latency_control_periods must be in [0, " +
                                std::to_string(kMaxLatencyControlPeriods) + "], got " +
                                std::to_string(latency_control_periods));
  }
}

void SensorParams::validate(int control_period_ticks) const {
  auto sigma = [](double v, const char* name) {
    if (!(v >= 0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("SensorParams::") + name +
                                  " must be finite and >= 0, got " + str(v));
    }
  };
  auto bias = [](double v, const char* name) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string("SensorParams::") + name + " must be finite, got " +
                                  str(v));
    }
  };
  sigma(alpha_noise_rad, "alpha_noise_rad");
  bias(alpha_bias_rad, "alpha_bias_rad");
  sigma(alpha_rate_noise_rad_s, "alpha_rate_noise_rad_s");
  bias(alpha_rate_bias_rad_s, "alpha_rate_bias_rad_s");
  sigma(position_noise_m, "position_noise_m");
  sigma(velocity_noise_m_s, "velocity_noise_m_s");
  sigma(attitude_noise_rad, "attitude_noise_rad");
  sigma(body_rate_noise_rad_s, "body_rate_noise_rad_s");
  validateLatency(latency_control_periods);
  if (jitter_max_ticks < 0 || jitter_max_ticks >= control_period_ticks) {
    throw std::invalid_argument(
        "SensorParams::jitter_max_ticks must be >= 0 and smaller than the control period (" +
        std::to_string(control_period_ticks) + " ticks), got " + std::to_string(jitter_max_ticks));
  }
}

SensorModel::SensorModel(const SensorParams& params, std::mt19937_64 noise_stream)
    : params_(params), rng_(std::move(noise_stream)) {
  SensorParams::validateLatency(params.latency_control_periods);
}

void SensorModel::reset() {
  pipeline_.clear();
}

void SensorModel::addNoise(Observation& o) {
  if (!params_.anyNoise()) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  auto gaussian3 = [&](double sigma) {
    // Always draw, so that changing one sigma does not shift the other channels' samples.
    const Eigen::Vector3d n(unit(rng_), unit(rng_), unit(rng_));
    return Eigen::Vector3d(sigma * n);
  };
  o.p_W += gaussian3(params_.position_noise_m);
  o.v_W += gaussian3(params_.velocity_noise_m_s);
  const Eigen::Vector3d tilt = gaussian3(params_.attitude_noise_rad);
  if (tilt.norm() > 0) {
    o.q_WB = (o.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())))
                 .normalized();
  }
  o.w_B += gaussian3(params_.body_rate_noise_rad_s);
  const double na = unit(rng_), nb = unit(rng_), nad = unit(rng_), nbd = unit(rng_);
  o.alpha_rad += params_.alpha_bias_rad + params_.alpha_noise_rad * na;
  o.beta_rad += params_.alpha_bias_rad + params_.alpha_noise_rad * nb;
  o.alpha_rate_rad_s += params_.alpha_rate_bias_rad_s + params_.alpha_rate_noise_rad_s * nad;
  o.beta_rate_rad_s += params_.alpha_rate_bias_rad_s + params_.alpha_rate_noise_rad_s * nbd;
}

const Observation& SensorModel::measure(const Observation& truth) {
  // latency is in [0, kMaxLatencyControlPeriods] (checked at construction): no overflow, and the
  // pipeline keeps at least the measurement just pushed.
  const std::size_t keep = static_cast<std::size_t>(params_.latency_control_periods) + 1;
  if (keep == 1 && pipeline_.size() == 1) {
    // No latency: the one measurement is rewritten in place (copy-assignment keeps the vectors'
    // capacity; dropping and pushing it would free and allocate a deque node every control tick,
    // an Observation being larger than libstdc++'s node).
    pipeline_.front() = truth;
  } else if (pipeline_.size() >= keep) {
    // Full: the oldest measurement is dropped, and its vectors' storage takes the new one.
    Observation recycled = std::move(pipeline_.front());
    pipeline_.pop_front();
    recycled = truth;  // copy-assignment: the vectors keep their capacity
    pipeline_.push_back(std::move(recycled));
  } else {
    pipeline_.push_back(truth);
  }
  addNoise(pipeline_.back());
  while (pipeline_.size() > keep) pipeline_.pop_front();
  // Until the pipeline has filled, the oldest available measurement is used.
  return pipeline_.front();
}

}  // namespace slungsim
