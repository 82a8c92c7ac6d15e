#pragma once
// Helpers for engine tests: a Simulation with the open-loop constant controller, sampling every
// tick into a vector.

#include <memory>
#include <vector>

#include "controllers/ConstantController.hpp"
#include "engine/Simulation.hpp"

namespace slungsim::testing {

class HoldStill final : public ReferenceTrajectory {
 public:
  Reference at(double) const override { return {}; }
};

struct RecordedRun {
  RunResult result;
  std::vector<SimSample> samples;
};

inline SimulationSetup freeSwingSetup(double alpha0_rad) {
  SimulationSetup s;
  s.vehicles[0].initial.p_W_m = {0, 0, 10};
  s.vehicles[0].initial.pitch_rad = 0.0;
  s.vehicles[0].initial.alpha_rad = alpha0_rad;
  s.vehicles[0].params.rotors.max_thrust_N = 100.0;  // never saturate in open-loop experiments
  return s;
}

inline RecordedRun runOpenLoop(const SimulationSetup& setup, const ConstantGains& gains,
                               int sample_period_ticks = 1) {
  auto controller = std::make_unique<ConstantController>(plantModelFor(setup), gains);
  Simulation sim(setup, std::move(controller), std::make_shared<HoldStill>());
  RecordedRun run;
  sim.addObserver(sample_period_ticks, [&](const SimSample& s) { run.samples.push_back(s); });
  run.result = sim.run();
  return run;
}

}  // namespace slungsim::testing
