// The paper's scenarios in the full Bullet simulation, against MODEL.md's expectations.

#include <gtest/gtest.h>

#include <cmath>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

std::string world(const std::string& name) {
  return std::string(SLUNGSIM_SOURCE_DIR) + "/worlds/" + name + ".yaml";
}

double envelope(const std::vector<SimSample>& s, double from_s, double to_s) {
  double peak = 0;
  for (const SimSample& x : s) {
    if (x.t_s >= from_s && x.t_s <= to_s)
      peak = std::max(peak, std::abs(x.vehicles.front().alpha_rad));
  }
  return peak;
}

TEST(PaperScenario, HoverConvergesToTheSetpointWithinOneCentimetreBy20s) {
  // GIVEN the paper's Fig. 2 world (start (3, 0), theta 0.1, alpha 0.1; target (2, 5)), run 25 s
  const Scenario sc = ScenarioLoader::loadFile(world("hover"), {"duration_s=25"});
  const RunOutput out = runScenario(sc);
  ASSERT_EQ(out.result.status, RunStatus::Completed);
  // THEN from 20 s on: |p - (2, 0, 5)| < 1 cm, |theta| and |alpha| < 1 mrad
  int checked = 0;
  for (const SimSample& s : out.telemetry.samples()) {
    if (s.t_s < 20.0) continue;
    ++checked;
    EXPECT_LT((s.body.vehicles.front().p_W - Eigen::Vector3d(2, 0, 5)).norm(), 0.01)
        << "t " << s.t_s;
    EXPECT_LT(std::abs(s.vehicles.front().pitch_rad), 1e-3) << "t " << s.t_s;
    EXPECT_LT(std::abs(s.vehicles.front().alpha_rad), 1e-3) << "t " << s.t_s;
  }
  EXPECT_GT(checked, 400);
}

TEST(PaperScenario, LateralAndYawLoopsBringThe3dVehicleBackToStraightFlight) {
  // GIVEN the hover world started 1 m to the left, rolled 0.1 rad and yawed 0.3 rad
  const Scenario sc = ScenarioLoader::loadFile(
      world("hover"), {"initial.position_m=[3,1,0]", "initial.roll_rad=0.1", "initial.yaw_rad=0.3",
                       "duration_s=25"});
  const RunOutput out = runScenario(sc);
  ASSERT_EQ(out.result.status, RunStatus::Completed);
  // THEN after 25 s y is back within 1 cm, roll and yaw within 1 mrad (the paper flies x-z only;
  // the lateral sliding-mode law and the yaw PD keep the 3-D vehicle in that plane)
  const SimSample& end = out.telemetry.samples().back();
  EXPECT_LT(std::abs(end.body.vehicles.front().p_W.y()), 0.01);
  EXPECT_LT(std::abs(end.vehicles.front().roll_rad), 1e-3);
  EXPECT_LT(std::abs(end.vehicles.front().yaw_rad), 1e-3);
  EXPECT_LT((end.body.vehicles.front().p_W - Eigen::Vector3d(2, 0, 5)).norm(), 0.01);
}

Scenario swingInHover(double k_alpha) {
  return ScenarioLoader::loadFile(
      world("hover"),
      {"initial.position_m=[2,0,5]", "initial.pitch_rad=0", "initial.alpha_rad=0.3", "duration_s=4",
       "controller.gains.k_alpha_m_s_rad=" + std::to_string(k_alpha)});
}

TEST(PaperScenario, AlphaFeedbackDampsTheSwingWithinOneAndAHalfSeconds) {
  // GIVEN hover at (2, 5) with alpha(0) = 0.3 rad, k_alpha = 1
  const RunOutput out = runScenario(swingInHover(1.0));
  ASSERT_EQ(out.result.status, RunStatus::Completed);
  // THEN the |alpha| envelope is below 0.03 rad from 1.5 s on (MODEL.md: decay rate
  // k_alpha / (2 l) = 2.5 1/s, exp(-2.5 * 1.5) * 0.3 = 0.007)
  EXPECT_LT(envelope(out.telemetry.samples(), 1.5, 4.0), 0.03);
}

TEST(PaperScenario, WithoutAlphaFeedbackTheSwingPersists) {
  // GIVEN the same swing with k_alpha = 0
  const RunOutput out = runScenario(swingInHover(0.0));
  ASSERT_EQ(out.result.status, RunStatus::Completed);
  // THEN after 3 s the envelope is still above half its start (0.15 rad)
  EXPECT_GT(envelope(out.telemetry.samples(), 3.0, 4.0), 0.15);
}

TEST(PaperScenario, AbruptStopSwingsLessAndSettlesWithFeedbackThanWithout) {
  // GIVEN Fig. 4b and 4c (sawtooth 0 -> 8 m/s in 5 s, then an abrupt stop at t = 15 s)
  const RunOutput with = runScenario(ScenarioLoader::loadFile(world("abrupt-stop")));
  const RunOutput without = runScenario(ScenarioLoader::loadFile(world("abrupt-stop-no-feedback")));
  ASSERT_EQ(with.metrics.stops.size(), 1u);
  ASSERT_EQ(without.metrics.stops.size(), 1u);
  // THEN with feedback the swing settles (|alpha| < 0.05 rad) within the 15 s after the stop,
  // without feedback it does not, and it peaks higher
  EXPECT_LT(with.metrics.stops[0].settling_time_s, 10.0);
  EXPECT_TRUE(std::isinf(without.metrics.stops[0].settling_time_s));
  EXPECT_GT(without.metrics.stops[0].peak_alpha_rad, with.metrics.stops[0].peak_alpha_rad);
}

TEST(PaperScenario, SameScenarioAndSeedGiveByteIdenticalTelemetry) {
  // GIVEN noise on the inputs (the paper's variance 0.1) and on the sensors
  const std::vector<std::string> noisy = {"input_noise.thrust_variance_N2=0.1",
                                          "sensors.alpha_noise_rad=0.01", "duration_s=20"};
  const std::string a =
      runScenario(ScenarioLoader::loadFile(world("abrupt-stop"), noisy)).telemetry.csv();
  const std::string b =
      runScenario(ScenarioLoader::loadFile(world("abrupt-stop"), noisy)).telemetry.csv();
  EXPECT_EQ(a, b);
  // ... and a different seed gives different telemetry (the noise is really there)
  std::vector<std::string> other = noisy;
  other.push_back("seed=2");
  const std::string c =
      runScenario(ScenarioLoader::loadFile(world("abrupt-stop"), other)).telemetry.csv();
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace slungsim
