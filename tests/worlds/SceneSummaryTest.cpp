// summary.json's "scene" block (what `render --from` draws from): the payload's kind, link
// count and length, a cable's length and, with a ground, its height and the contact radii are
// added to the keys it always had, which keep their values.

#include "worlds/SceneSummary.hpp"

#include <gtest/gtest.h>

#include "worlds/ScenarioLoader.hpp"

namespace slungsim {
namespace {

TEST(SceneSummaryTest, TheRodKeepsItsKeysAndGainsItsKind) {
  const Scenario rod = ScenarioLoader::loadString("payload: {rod_length_m: 0.3}\n", "rod.yaml");
  const auto scene = sceneSummary(rod);
  const std::vector<std::string> before = {"rod_length_m",
                                           "arm_length_m",
                                           "hinge_offset_m",
                                           "bob_radius_m",
                                           "thrust_coefficient_N_s2",
                                           "rotor_spin_directions",
                                           "rotor_positions_B_m",
                                           "reference_yaw_rad",
                                           "controller_label"};
  std::size_t i = 0;
  for (auto it = scene.begin(); i < before.size() && it != scene.end(); ++it, ++i) {
    EXPECT_EQ(it.key(), before[i]) << "the existing keys come first, in their order";
  }
  EXPECT_DOUBLE_EQ(scene.at("rod_length_m").get<double>(), 0.3);
  EXPECT_EQ(scene.at("payload_kind"), "rod");
  EXPECT_EQ(scene.at("payload_links"), 1);
  EXPECT_DOUBLE_EQ(scene.at("payload_length_m").get<double>(), 0.3);
  EXPECT_FALSE(scene.contains("cable_length_m"));
  EXPECT_FALSE(scene.contains("ground_height_m")) << "no ground, no ground keys";
}

TEST(SceneSummaryTest, ChainCableAndGroundAreDescribed) {
  const Scenario chain = ScenarioLoader::loadString(
      "payload: {kind: chain, links: 6, length_m: 3.0, line_mass_kg: 0.03, mass_kg: 0.1}\n",
      "chain.yaml");
  const auto c = sceneSummary(chain);
  EXPECT_EQ(c.at("payload_kind"), "chain");
  EXPECT_EQ(c.at("payload_links"), 6);
  EXPECT_NEAR(c.at("payload_length_m").get<double>(), 3.0, 1e-12);

  const Scenario cable = ScenarioLoader::loadString(
      "payload: {kind: cable, length_m: 1.5, mass_kg: 0.1}\n"
      "initial: {position_m: [0, 0, 3]}\n"
      "ground: {enabled: true, height_m: 0.25}\n",
      "cable.yaml");
  const auto k = sceneSummary(cable);
  EXPECT_EQ(k.at("payload_kind"), "cable");
  EXPECT_EQ(k.at("payload_links"), 1);
  EXPECT_DOUBLE_EQ(k.at("cable_length_m").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(k.at("ground_height_m").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(k.at("vehicle_contact_radius_m").get<double>(),
                   cable.setup.vehicles[0].params.collision_radius_m);
  EXPECT_DOUBLE_EQ(k.at("load_contact_radius_m").get<double>(), 0.01) << "a point load's 1 cm";
}

}  // namespace
}  // namespace slungsim
