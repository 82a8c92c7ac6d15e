// One builder of SceneInfo: a live render's scene (sceneInfoFor, render/scenario/) and the
// replay's of the run it wrote (FlightLog, `render --from`) come from the same summary "scene"
// block through sceneFromSummary, so every field but the reference path (sampled from the
// reference live, from the telemetry rows in a replay) and the replay's flight extent agrees
// exactly, for a rod, an x-frame, a cable with a ground and a chain.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include "render/FlightLog.hpp"
#include "render/scenario/ScenarioScene.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

void expectSameScene(const SceneInfo& live, const SceneInfo& replay, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(live.scenario_name, replay.scenario_name);
  EXPECT_EQ(live.controller_name, replay.controller_name);
  EXPECT_EQ(live.rod_length_m, replay.rod_length_m);
  EXPECT_EQ(live.arm_length_m, replay.arm_length_m);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(live.rotor_positions_B_m[i], replay.rotor_positions_B_m[i]);
  EXPECT_EQ(live.hinge_offset_m, replay.hinge_offset_m);
  EXPECT_EQ(live.mass_radius_m, replay.mass_radius_m);
  EXPECT_EQ(live.reference_yaw_rad, replay.reference_yaw_rad);
  EXPECT_EQ(live.payload_kind, replay.payload_kind);
  EXPECT_EQ(live.payload_links, replay.payload_links);
  EXPECT_EQ(live.cable_length_m, replay.cable_length_m);
  EXPECT_EQ(live.ground_enabled, replay.ground_enabled);
  EXPECT_EQ(live.ground_height_m, replay.ground_height_m);
  EXPECT_EQ(live.vehicle_contact_radius_m, replay.vehicle_contact_radius_m);
  EXPECT_EQ(live.load_contact_radius_m, replay.load_contact_radius_m);
  EXPECT_FALSE(live.has_flight_extent);
  EXPECT_TRUE(replay.has_flight_extent);
}

TEST(SceneInfoFor, ALiveSceneIsTheSceneItsReplayReads) {
  const fs::path dir =
      fs::temp_directory_path() / ("slungsim-scene-info-" + std::to_string(::getpid()));
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"hover", {}},
      {"x-frame-hover", {}},
      {"slack-cable-liftoff", {}},
      {"hover", {"payload.kind=chain", "payload.links=3", "payload.link_mass_kg=0.01"}},
  };
  for (const auto& [world, overrides] : cases) {
    std::vector<std::string> set = overrides;
    set.push_back("duration_s=0.1");
    const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve(world), set);
    RunOptions o;
    o.out_dir = dir.string();
    o.keep_samples = false;
    runScenario(sc, o);
    const SceneInfo live = sceneInfoFor(sc);
    const FlightLog log(dir.string());
    expectSameScene(live, log.scene(), world + (overrides.empty() ? "" : " (chain)"));
    EXPECT_GT(live.reference_path_W.size(), 2u);
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace slungsim
