// Each bad input gives its documented message (file:line:col, key path, what was expected).

#include "worlds/ScenarioLoader.hpp"

#include <gtest/gtest.h>

namespace slungsim {
namespace {

std::string errorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    ScenarioLoader::loadString(yaml, "test.yaml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioLoader, DefaultsAreThePapersTable1) {
  const Scenario sc = ScenarioLoader::loadString("name: t\n", "test.yaml");
  EXPECT_EQ(sc.setup.vehicle.mass_kg, 0.6);
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.1);
  EXPECT_EQ(sc.setup.payload.rod_length_m, 0.2);
  EXPECT_EQ(sc.setup.vehicle.rotors.arm_length_m, 0.16);
  EXPECT_EQ(sc.setup.initial.p_W_m, Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(sc.setup.initial.pitch_rad, 0.1);
  EXPECT_EQ(sc.setup.initial.alpha_rad, 0.1);
  EXPECT_EQ(sc.reference.position_W_m, Eigen::Vector3d(2, 0, 5));
  EXPECT_EQ(sc.setup.sim.rates.control_period_ticks, 4);
  EXPECT_EQ(sc.setup.sim.rates.log_period_ticks, 10);
}

TEST(ScenarioLoader, UnknownKeyNamesLineColumnAndPath) {
  EXPECT_EQ(errorOf("name: t\npayload:\n  mass_kg: 0.1\n  colour: red\n"),
            "test.yaml:4:3: key 'payload.colour': unknown key (see worlds/README.md for the "
            "schema)");
}

TEST(ScenarioLoader, WrongTypeSaysWhatWasExpected) {
  EXPECT_EQ(errorOf("vehicle:\n  mass_kg: heavy\n"),
            "test.yaml:2:12: key 'vehicle.mass_kg': expected a number > 0, got \"heavy\"");
  EXPECT_EQ(errorOf("initial:\n  position_m: [1, 2]\n"),
            "test.yaml:2:15: key 'initial.position_m': expected a list of 3 numbers [x, y, z], "
            "got a list");
}

TEST(ScenarioLoader, NegativeMassAndZeroRodLengthAreRejected) {
  EXPECT_EQ(errorOf("payload:\n  mass_kg: -0.1\n"),
            "test.yaml:2:12: key 'payload.mass_kg': expected a number > 0, got \"-0.1\"");
  EXPECT_EQ(errorOf("payload:\n  rod_length_m: 0\n"),
            "test.yaml:2:17: key 'payload.rod_length_m': expected a number > 0, got \"0\"");
}

TEST(ScenarioLoader, ControlPeriodMustBeAWholeNumberOfTicks) {
  EXPECT_EQ(errorOf("rates: {physics_hz: 1000, control_hz: 300}\n"),
            "test.yaml:1:39: key 'rates.control_hz': expected a rate that is physics_hz (1000 Hz) "
            "divided by a whole number of ticks, got 300 Hz (3.33333 ticks)");
  const Scenario ok =
      ScenarioLoader::loadString("rates: {physics_hz: 2000, control_hz: 500}\n", "t");
  EXPECT_EQ(ok.setup.sim.rates.control_period_ticks, 4);
}

TEST(ScenarioLoader, YamlSyntaxErrorHasAPosition) {
  const std::string e = errorOf("payload: {mass_kg: 0.1\nname: x\n");
  EXPECT_EQ(e.rfind("test.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ScenarioLoader, MissingFileIsAScenarioError) {
  try {
    ScenarioLoader::loadFile("/nonexistent/world.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/world.yaml: cannot open scenario file (no such file or not readable)");
  }
}

TEST(ScenarioLoader, UnknownControllerListsTheKnownOnes) {
  const std::string e = errorOf("controller:\n  name: magic\n");
  EXPECT_EQ(e.rfind("test.yaml:2:9: key 'controller.name': expected one of ", 0), 0u) << e;
  EXPECT_NE(e.find("sliding-mode"), std::string::npos);
}

TEST(ScenarioLoader, UnknownGainIsRejected) {
  EXPECT_EQ(errorOf("controller:\n  name: sliding-mode\n  gains: {k_q: 1}\n"),
            "test.yaml:3:11: key 'controller.gains.k_q': unknown key (see worlds/README.md for "
            "the schema)");
}

TEST(ScenarioLoader, SetOverridesAreValidatedAndNamedInErrors) {
  const Scenario sc = ScenarioLoader::loadString(
      "payload:\n  mass_kg: 0.1\n", "t", {"payload.mass_kg=0.25", "initial.position_m=[1,2,3]"});
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.25);
  EXPECT_EQ(sc.setup.initial.p_W_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(errorOf("name: t\n", {"payload.mass_kg=-1"}),
            "--set payload.mass_kg=-1: key 'payload.mass_kg': expected a number > 0, got \"-1\"");
  EXPECT_EQ(errorOf("name: t\n", {"payload.mas_kg=1"}),
            "--set payload.mas_kg=1: key 'payload.mas_kg': unknown key (see worlds/README.md for "
            "the schema)");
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
                .aero.wind.gusts.at(0)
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
  EXPECT_EQ(errorOf(yaml, {"reference.ramp_s=0"}),
            "--set reference.ramp_s=0: key 'reference.ramp_s': expected a number > 0, got \"0\"");
}

TEST(ScenarioLoader, InitialRodBeyondTheStopIsRejected) {
  const std::string e = errorOf("initial: {alpha_rad: 0.7, pitch_rad: 0.2}\n");
  EXPECT_NE(e.find("key 'initial': the initial rod angle relative to the body is beyond"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace slungsim
