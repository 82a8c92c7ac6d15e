// Every shipped world loads, validates and runs to completion (gym-pybullet-drones style).

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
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

}  // namespace
}  // namespace slungsim
