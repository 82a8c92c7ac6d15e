// TeamControllerRegistry: the built-in team laws by name, their gain domains, and the errors for
// unknown names, gains and bad plants.

#include "controllers/TeamControllerRegistry.hpp"

#include <gtest/gtest.h>

#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TeamControllerRegistry, HasTheCooperativeLawAndADecentralizedTeamPerSingleVehicleLaw) {
  const TeamControllerRegistry& r = TeamControllerRegistry::builtIn();
  ASSERT_NE(r.find("cooperative-geometric"), nullptr);
  for (const ControllerEntry& law : ControllerRegistry::builtIn().entries()) {
    const TeamControllerEntry* entry = r.find("decentralized:" + law.name);
    ASSERT_NE(entry, nullptr) << law.name;
    EXPECT_EQ(entry->gains.size(), law.gains.size());
    EXPECT_EQ(r.make(entry->name, "", {}, test::trianglePlate())->name(), entry->name);
  }
  EXPECT_EQ(r.make("cooperative-geometric", "swing-feedback", {}, test::trianglePlate())->name(),
            "cooperative-geometric");
}

TEST(TeamControllerRegistry, EveryDefaultAndPresetLiesInsideItsGainsDomain) {
  for (const TeamControllerEntry& entry : TeamControllerRegistry::builtIn().entries()) {
    for (const GainSpec& gain : entry.gains) {
      EXPECT_TRUE(gain.domain.accepts(gain.default_value)) << entry.name << "." << gain.name;
      EXPECT_FALSE(gain.domain.accepts(NAN)) << entry.name << "." << gain.name;
    }
    for (const auto& [preset, unused] : entry.presets) {
      EXPECT_NO_THROW((void)entry.resolveGains(preset, {})) << entry.name << " " << preset;
    }
  }
}

TEST(TeamControllerRegistry, UnknownNamesGainsAndBadValuesAndPlantsAreNamed) {
  const TeamControllerRegistry& r = TeamControllerRegistry::builtIn();
  const TeamPlantModel plant = test::trianglePlate();
  const std::string unknown = messageOf([&] { (void)r.make("decentralized:pid", "", {}, plant); });
  EXPECT_NE(unknown.find("unknown team controller 'decentralized:pid'; known team controllers: "
                         "cooperative-geometric, decentralized:sliding-mode"),
            std::string::npos)
      << unknown;
  EXPECT_EQ(messageOf([&] {
              (void)r.make("cooperative-geometric", "", {{"kp", 1.0}}, plant);
            })
                .rfind("controller 'cooperative-geometric' has no gain 'kp' (scenario); known "
                       "gains: kp_pos_1_s2, ",
                       0),
            0u);
  EXPECT_EQ(messageOf([&] {
              (void)r.make("cooperative-geometric", "", {{"splay_angle_rad", 2.0}}, plant);
            }),
            "controller 'cooperative-geometric' gain 'splay_angle_rad' (scenario): expected a "
            "number in [0, 1.5708), got 2");
  TeamPlantModel bad = plant;
  bad.hinge_offset_m.push_back(0.0);
  EXPECT_EQ(messageOf([&] { (void)r.make("decentralized:lqr", "", {}, bad); }),
            "team plant: attachment_P_m, line_length_m and hinge_offset_m need one entry per "
            "vehicle (3), got 3, 3, 4");
  bad = plant;
  bad.payload_inertia_P_kgm2(0, 1) = 1.0;
  EXPECT_EQ(messageOf([&] { (void)r.make("cooperative-geometric", "", {}, bad); }),
            "team plant: payload_inertia_P_kgm2 must be symmetric positive definite");
}

}  // namespace
}  // namespace slungsim
