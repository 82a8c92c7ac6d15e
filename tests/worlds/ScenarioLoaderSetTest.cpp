// --set overrides: validated and named in errors, switching the controller or the reference kind,
// indexing lists.

#include "worlds/ScenarioLoader.hpp"

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <string>

namespace slungsim {
namespace {

using testing::errorOf;

TEST(ScenarioLoader, SetOverridesAreValidatedAndNamedInErrors) {
  const Scenario sc = ScenarioLoader::loadString(
      "payload:\n  mass_kg: 0.1\n", "t", {"payload.mass_kg=0.25", "initial.position_m=[1,2,3]"});
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.25);
  EXPECT_EQ(sc.setup.vehicles[0].initial.p_W_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(errorOf("name: t\n", {"payload.mass_kg=-1"}),
            "--set payload.mass_kg=-1: key 'payload.mass_kg': expected a number in (0, 1e+06], got "
            "\"-1\"");
  EXPECT_EQ(errorOf("name: t\n", {"payload.mas_kg=1"}),
            "--set payload.mas_kg=1: key 'payload.mas_kg': unknown key (see worlds/README.md for "
            "the schema); did you mean 'mass_kg'?");
  EXPECT_EQ(errorOf("name: t\n", {"payload.mass_kg"}),
            "--set payload.mass_kg: expected key.path=value");
}

TEST(ScenarioLoader, SwitchingTheControllerWithSetDropsTheFilesGainsButKeepsSetGains) {
  // GIVEN a file with sliding-mode gains and a preset
  const std::string yaml =
      "controller:\n  name: sliding-mode\n  preset: paper-literal\n  gains: {k_z_N: 0.5}\n";
  // WHEN --set switches the law, THEN the file's sliding-mode gains and preset are dropped
  const Scenario sc = ScenarioLoader::loadString(yaml, "t", {"controller.name=pid-cascade"});
  EXPECT_EQ(sc.controller.name, "pid-cascade");
  EXPECT_TRUE(sc.controller.preset.empty());
  EXPECT_TRUE(sc.controller.gains.empty());
  // ... gains given with --set apply to the new law and are validated against it
  const Scenario lqr = ScenarioLoader::loadString(
      yaml, "t", {"controller.name=lqr", "controller.gains.q_ex_1_m2=2"});
  EXPECT_EQ(lqr.controller.gains.at("q_ex_1_m2"), 2.0);
  EXPECT_EQ(errorOf(yaml, {"controller.name=lqr", "controller.gains.k_z_N=2"}),
            "--set controller.gains.k_z_N=2: key 'controller.gains.k_z_N': unknown key (see "
            "worlds/README.md for the schema)");
  // ... while without a switch the file's gains must fit its law
  EXPECT_EQ(ScenarioLoader::loadString(yaml, "t").controller.gains.at("k_z_N"), 0.5);
}

TEST(ScenarioLoader, SetIndexesExistingListsAndNamesMissingOnes) {
  const std::string yaml = "wind:\n  gusts:\n    - {onset_s: 1, duration_s: 2}\n";
  // An element of an existing list can be overridden ...
  EXPECT_EQ(ScenarioLoader::loadString(yaml, "t", {"wind.gusts.0.onset_s=4"})
                .setup.aero.wind.gusts.at(0)
                .onset_s,
            4.0);
  // ... an index past its end, or into a list the file does not have, is a clear error
  EXPECT_EQ(errorOf(yaml, {"wind.gusts.3.onset_s=4"}),
            "--set wind.gusts.3.onset_s=4: key 'wind.gusts.3.onset_s': list index 3 out of range "
            "('wind.gusts' has 1 elements)");
  EXPECT_EQ(errorOf("name: t\n", {"wind.gusts.0.onset_s=4"}),
            "--set wind.gusts.0.onset_s=4: key 'wind.gusts.0.onset_s': 'wind.gusts' is not a list "
            "here; set the whole list, e.g. --set wind.gusts=[{...}]");
}

TEST(ScenarioLoader, ReferenceKindCanBeSwitchedWithSet) {
  const std::string yaml = "reference:\n  kind: sawtooth-velocity\n  v_max_m_s: 4\n  ramp_s: 2\n";
  const Scenario sc = ScenarioLoader::loadString(yaml, "t", {"reference.kind=setpoint"});
  EXPECT_EQ(sc.reference.kind, ReferenceSpec::Kind::Setpoint);
  EXPECT_EQ(
      errorOf(yaml, {"reference.ramp_s=0"}),
      "--set reference.ramp_s=0: key 'reference.ramp_s': expected a number in (0, 1e+06], got "
      "\"0\"");
}

}  // namespace
}  // namespace slungsim
