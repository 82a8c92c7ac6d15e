// Each bad input gives its documented message (file:line:col, key path, what was expected).
// The --set overrides are in ScenarioLoaderSetTest.cpp, the numeric ranges in
// ScenarioLoaderNumbersTest.cpp.

#include "worlds/ScenarioLoader.hpp"

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <string>

namespace slungsim {
namespace {

using testing::errorOf;

TEST(ScenarioLoader, DefaultsAreThePapersTable1) {
  const Scenario sc = ScenarioLoader::loadString("name: t\n", "test.yaml");
  EXPECT_EQ(sc.setup.vehicles[0].params.mass_kg, 0.6);
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.1);
  EXPECT_EQ(sc.setup.payload.rod_length_m, 0.2);
  EXPECT_EQ(sc.setup.vehicles[0].params.rotors.arm_length_m, 0.16);
  EXPECT_EQ(sc.setup.vehicles[0].initial.p_W_m, Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(sc.setup.vehicles[0].initial.pitch_rad, 0.1);
  EXPECT_EQ(sc.setup.vehicles[0].initial.alpha_rad, 0.1);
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
  EXPECT_EQ(
      errorOf("vehicle:\n  mass_kg: heavy\n"),
      "test.yaml:2:12: key 'vehicle.mass_kg': expected a number in (0, 1e+06], got \"heavy\"");
  EXPECT_EQ(errorOf("initial:\n  position_m: [1, 2]\n"),
            "test.yaml:2:15: key 'initial.position_m': expected a list of 3 numbers [x, y, z], "
            "each a number in [-1e+06, 1e+06], got a list");
}

TEST(ScenarioLoader, NegativeMassAndZeroRodLengthAreRejected) {
  EXPECT_EQ(errorOf("payload:\n  mass_kg: -0.1\n"),
            "test.yaml:2:12: key 'payload.mass_kg': expected a number in (0, 1e+06], got \"-0.1\"");
  EXPECT_EQ(errorOf("payload:\n  rod_length_m: 0\n"),
            "test.yaml:2:17: key 'payload.rod_length_m': expected a number in (0, 1e+06], got "
            "\"0\"");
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

TEST(ScenarioLoader, InitialRodBeyondTheStopIsRejected) {
  const std::string e = errorOf("initial: {alpha_rad: 0.7, pitch_rad: 0.2}\n");
  EXPECT_EQ(e,
            "test.yaml:1:22: key 'initial.alpha_rad': expected |initial.alpha_rad + "
            "initial.pitch_rad| < payload.alpha_limit.angle_rad (0.785398 rad; the rod would start "
            "beyond its stop), got 0.7 + 0.2 = 0.9 rad");
}

TEST(ScenarioLoader, WindErrorsBlameTheKeyThatIsWrong) {
  EXPECT_EQ(errorOf("name: t\n", {"wind.mean.from_azimuth_deg=1e308"}),
            "--set wind.mean.from_azimuth_deg=1e308: key 'wind.mean.from_azimuth_deg': expected a "
            "number in [-360, 360], got \"1e308\"");
  EXPECT_EQ(errorOf("name: t\n", {"wind.mean.speed_m_s=1e308"}),
            "--set wind.mean.speed_m_s=1e308: key 'wind.mean.speed_m_s': expected a number in [0, "
            "1000], got \"1e308\"");
  EXPECT_EQ(errorOf("wind:\n  turbulence: {scale_length_m: [0, 10, 10]}\n"),
            "test.yaml:2:32: key 'wind.turbulence.scale_length_m': expected all three zero "
            "(MIL-HDBK-1797 lengths) or all > 0");
}

TEST(ScenarioLoader, InitialAngleBeyondTheStopBlamesTheSetAndStatesTheLimit) {
  EXPECT_EQ(errorOf("initial:\n  alpha_rad: 0.1\n", {"initial.alpha_rad=1.0"}),
            "--set initial.alpha_rad=1.0: key 'initial.alpha_rad': expected |initial.alpha_rad + "
            "initial.pitch_rad| < payload.alpha_limit.angle_rad (0.785398 rad; the rod would start "
            "beyond its stop), got 1 + 0.1 = 1.1 rad");
  EXPECT_NE(errorOf("payload: {alpha_limit: {angle_rad: 0.1}}\n")
                .find("test.yaml:1:36: key 'payload.alpha_limit.angle_rad': expected"),
            std::string::npos);
}

// Item 10: a locked beta hinge cannot start deflected; the input used to be ignored.
TEST(ScenarioLoader, LockedBetaHingeRejectsAnInitialBeta) {
  EXPECT_EQ(errorOf("initial: {beta_rad: 0.1}\n"),
            "test.yaml:1:21: key 'initial.beta_rad': expected 0 while payload.beta_enabled is "
            "false (the beta hinge is locked), got \"0.1\"");
  EXPECT_NE(errorOf("name: t\n", {"initial.beta_rate_rad_s=0.5"})
                .find("--set initial.beta_rate_rad_s=0.5: key 'initial.beta_rate_rad_s': expected "
                      "0 while payload.beta_enabled is false"),
            std::string::npos);
  const Scenario sc = ScenarioLoader::loadString(
      "payload: {beta_enabled: true}\ninitial: {beta_rad: 0.1, beta_rate_rad_s: 0.5}\n", "t");
  EXPECT_EQ(sc.setup.vehicles[0].initial.beta_rad, 0.1);
}

TEST(ScenarioLoader, MisspeltNamesGetSuggestions) {
  EXPECT_NE(errorOf("controller: {name: slidingmode}\n").find("; did you mean 'sliding-mode'?"),
            std::string::npos);
  EXPECT_NE(errorOf("paylod: {mass_kg: 1}\n")
                .find("key 'paylod': unknown key (see "
                      "worlds/README.md for the schema); did you mean "
                      "'payload'?"),
            std::string::npos);
  try {
    ScenarioLoader::resolve("hovr");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("hovr: no such file, and no shipped world of that name; did you mean "
                         "'hover'? (shipped worlds: abrupt-stop-no-feedback, abrupt-stop,",
                         0),
              0u)
        << what;
  }
}

TEST(ScenarioLoader, ScenarioPathMustBeUtf8) {
  try {
    ScenarioLoader::loadFile("/tmp/bad\xff.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp/bad\\xff.yaml: the scenario path is not valid UTF-8");
  }
}

}  // namespace
}  // namespace slungsim
