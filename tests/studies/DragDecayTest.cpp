// Payload drag as a swing damper, through the full Simulation and DecayFit (issue 3).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "studies/DecayFit.hpp"
#include "studies/DragStudy.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

/// Decay rate of the initial swing (alpha(0) = 0.3 rad, hover) of the drag-study world.
DecayEstimate initialSwingDecay(const std::vector<std::string>& overrides) {
  const Scenario sc = ScenarioLoader::loadFile(DragStudy::defaultScenarioPath(), overrides);
  const RunOutput out = runScenario(sc);
  EXPECT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  std::vector<double> t_s, alpha;
  for (const SimSample& s : out.telemetry.samples()) {
    if (!t_s.empty() && !(s.t_s > t_s.back())) continue;
    t_s.push_back(s.t_s);
    alpha.push_back(s.vehicles.front().alpha_rad);
  }
  return DecayFit::fit(t_s, alpha);
}

TEST(DragDecay, PayloadDragGivesALargerSwingDecayRateThanNoDrag) {
  // GIVEN the hover swing from alpha(0) = 0.3 rad in a 10 m/s headwind, without alpha feedback
  //       (so the controller adds little damping), once without payload drag and once with a
  //       116 mm sphere (C_d*A = 0.47 * pi D^2 / 4 = 5e-3 m^2)
  const double wind_m_s = 10.0, cd = 0.47, diameter_m = 0.116;
  const std::vector<std::string> common = {"duration_s=8", "controller.gains.k_alpha_m_s_rad=0",
                                           "wind.mean.speed_m_s=10", "drag.mass_cd=0.47"};
  std::vector<std::string> off = common, on = common;
  off.push_back("drag.mass_diameter_m=0");
  on.push_back("drag.mass_diameter_m=0.116");
  // WHEN the decay rates are fitted
  const DecayEstimate without = initialSwingDecay(off);
  const DecayEstimate with = initialSwingDecay(on);
  // THEN with drag the swing decays faster, by at least half the linearised estimate
  //      rho C_dA V / (2 m) of a mass on a fixed hinge (0.31 1/s here)
  ASSERT_TRUE(without.valid);
  ASSERT_TRUE(with.valid);
  const double cd_area_m2 = cd * std::numbers::pi * diameter_m * diameter_m / 4.0;
  const double linear_estimate_1_s = 1.225 * cd_area_m2 * wind_m_s / (2.0 * 0.1);
  EXPECT_GT(with.decay_rate_1_s - without.decay_rate_1_s, 0.5 * linear_estimate_1_s)
      << "without " << without.decay_rate_1_s << " with " << with.decay_rate_1_s;
  // AND the log-decrement cross-check agrees with the fit to 20%
  EXPECT_NEAR(with.log_decrement_rate_1_s, with.decay_rate_1_s,
              0.2 * std::abs(with.decay_rate_1_s));
}

}  // namespace
}  // namespace slungsim
