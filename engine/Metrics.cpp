#include "engine/Metrics.hpp"

#include "engine/MetricsAccumulator.hpp"

namespace slungsim {

Metrics computeMetrics(const std::vector<SimSample>& samples,
                       const std::vector<double>& stop_times_s, double max_rotor_thrust_N,
                       const MetricsOptions& options) {
  MetricsAccumulator accumulator(stop_times_s, max_rotor_thrust_N, options);
  for (const SimSample& s : samples) accumulator.add(s);
  return accumulator.result();
}

}  // namespace slungsim
