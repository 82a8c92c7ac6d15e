// Every shipped world loads, validates and runs to completion (gym-pybullet-drones style).

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsAndRunsToCompletion) {
  const Scenario sc = ScenarioLoader::loadFile(GetParam());
  EXPECT_FALSE(sc.description.empty()) << "every world says what it is";
  const RunOutput out = runScenario(sc);
  EXPECT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  EXPECT_NEAR(out.result.t_end_s, sc.setup.sim.duration_s, 1e-9);
  EXPECT_FALSE(out.telemetry.samples().empty());
  // No shipped world is an actuator limit cycle (RunReportTest shows the warning firing). The
  // outdoor sawtooth was one while the rod's stop rebounded (Bullet's joint limit: rotors 3 and 4
  // at zero thrust at every swing from 35 s); with the inelastic stop it is not.
  EXPECT_TRUE(out.metrics.chattering_rotors.empty())
      << "rehits in a row: " << out.metrics.rotor_longest_rehit_run[2] << ", "
      << out.metrics.rotor_longest_rehit_run[3];
}

std::string worldName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllWorlds, ShippedWorld,
                         ::testing::ValuesIn(ScenarioLoader::shippedWorlds()), worldName);

TEST(ShippedWorlds, ThePapersScenariosAreShipped) {
  std::set<std::string> names;
  for (const auto& path : ScenarioLoader::shippedWorlds()) {
    names.insert(std::filesystem::path(path).stem().string());
  }
  for (const char* required : {"hover", "forward", "abrupt-stop", "abrupt-stop-no-feedback"}) {
    EXPECT_TRUE(names.contains(required)) << required;
  }
}

TEST(ShippedWorlds, TheCrosswindHoversLateralSwingAndDriftAreInItsSummary) {
  // GIVEN the crosswind world (wind along y, the beta hinge free)
  const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve("crosswind-hover"));
  const RunOutput out = runScenario(sc);
  // WHEN its summary is written
  const auto j = nlohmann::json::parse(summaryJson(sc, out));
  const auto& m = j.at("metrics");
  // THEN the beta peak and the lateral error are the largest |beta| and |y - y_ref| logged
  double beta_peak = 0.0, lateral_max = 0.0;
  for (const SimSample& s : out.telemetry.samples()) {
    beta_peak = std::max(beta_peak, std::abs(s.vehicles.front().beta_rad));
    lateral_max = std::max(lateral_max, std::abs(s.body.vehicles.front().p_W.y() -
                                                 s.vehicles.front().reference.p_W.y()));
  }
  EXPECT_EQ(m.at("beta_peak_rad").get<double>(), beta_peak);
  EXPECT_EQ(m.at("lateral_error_max_m").get<double>(), lateral_max);
  EXPECT_GT(beta_peak, 0.1) << "the crosswind swings the mass sideways";
  EXPECT_GT(lateral_max, 10.0) << "the vehicle drifts downwind in y";
  EXPECT_GE(m.at("swing_peak_rad").get<double>(), beta_peak);
  for (const char* key :
       {"beta_peak_time_s", "beta_rms_rad", "beta_settling_time_s", "beta_1s_after_peak_rad",
        "swing_peak_time_s", "swing_rms_rad", "swing_settling_time_s", "swing_1s_after_peak_rad",
        "lateral_error_rms_m", "final_lateral_error_m"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
}

}  // namespace
}  // namespace slungsim
