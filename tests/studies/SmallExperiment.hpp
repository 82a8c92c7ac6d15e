#pragma once
// The small experiment the sweep tests share: 12 short runs (2 rod lengths x 2 gains x 3 noise
// seeds; the input noise makes the seeds give different flights).

namespace slungsim::testing {

inline constexpr const char* kSmallExperiment = R"(name: small
base: abrupt-stop
set:
  duration_s: 5
  reference.start_s: 0
  reference.ramp_s: 2
  input_noise.thrust_variance_N2: 0.05
grid:
  payload.rod_length_m: [0.2, 0.4]
  controller.gains.k_alpha_m_s_rad: [0, 1]
seeds: 3
)";

}  // namespace slungsim::testing
