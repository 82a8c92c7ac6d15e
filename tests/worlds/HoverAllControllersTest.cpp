// Every registered closed-loop controller stabilises hover from the paper's initial condition
// (Table 1: x = 3, z = 0, theta = 0.1, alpha = 0.1; hold x_d = 2, z_d = 5) in the full Bullet
// simulation: worlds/hover.yaml with the controller switched.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "controllers/ControllerRegistry.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

struct Tolerance {
  double position_m;  ///< final |p - p_d|
  double speed_m_s;   ///< final |v|
  double pitch_rad;   ///< max |theta| over the last 2 s
  double alpha_rad;   ///< max |alpha| over the last 2 s
};

/// Per controller. Laws with an alpha term damp the swing; the others leave the (undamped in
/// this model) swing of the initial condition going, so only boundedness is asked of them.
Tolerance toleranceFor(const std::string& controller) {
  if (controller == "comparison-37" || controller == "lqr-no-alpha" ||
      controller == "pid-cascade") {
    return {0.05, 0.05, 0.05, 0.25};
  }
  return {0.02, 0.02, 0.02, 0.02};  // sliding-mode, lqr: alpha feedback
}

class HoverAllControllers : public ::testing::TestWithParam<std::string> {};

TEST_P(HoverAllControllers, GivenPaperStartWhenHovering30sThenSettlesAtSetpoint) {
  // GIVEN the shipped hover world (paper Table 1 start) with the controller under test
  const std::string controller = GetParam();
  Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve("hover"), {"duration_s=30"});
  sc.controller = ControllerChoice{controller, "", {}};
  ASSERT_EQ(sc.setup.vehicles[0].initial.p_W_m, Eigen::Vector3d(3, 0, 0));
  ASSERT_EQ(sc.setup.vehicles[0].initial.alpha_rad, 0.1);
  // WHEN the full simulation runs for 30 s
  const RunOutput out = runScenario(sc);
  // THEN it completes, sits at (2, 0, 5) at rest and the swing is within the tolerance
  ASSERT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  const auto& s = out.telemetry.samples();
  ASSERT_FALSE(s.empty());
  const Tolerance tol = toleranceFor(controller);
  const SimSample& last = s.back();
  EXPECT_LT((last.body.vehicles.front().p_W - Eigen::Vector3d(2, 0, 5)).norm(), tol.position_m);
  EXPECT_LT(last.body.vehicles.front().v_W.norm(), tol.speed_m_s);
  double pitch = 0, alpha = 0;
  for (const SimSample& x : s) {
    if (x.t_s < last.t_s - 2.0) continue;
    pitch = std::max(pitch, std::abs(x.vehicles.front().pitch_rad));
    alpha = std::max(alpha, std::abs(x.vehicles.front().alpha_rad));
  }
  EXPECT_LT(pitch, tol.pitch_rad);
  EXPECT_LT(alpha, tol.alpha_rad);
}

std::vector<std::string> closedLoopControllers() {
  std::vector<std::string> names;
  for (const ControllerEntry& e : ControllerRegistry::builtIn().entries()) {
    if (e.name != "constant") names.push_back(e.name);  // open loop: nothing to stabilise
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryController, HoverAllControllers,
                         ::testing::ValuesIn(closedLoopControllers()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(HoverAllControllersRegistry, GivenRegistryThenThePapersAndBaselineControllersAreCovered) {
  const auto names = closedLoopControllers();
  for (const char* expected :
       {"sliding-mode", "comparison-37", "pid-cascade", "lqr", "lqr-no-alpha"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

}  // namespace
}  // namespace slungsim
