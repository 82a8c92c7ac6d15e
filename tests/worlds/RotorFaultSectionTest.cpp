// `vehicle.faults` (and the same list in a `vehicles:` element): what it loads to, the errors
// with their positions, and the resolved scenario.yaml that carries it (a fixed point of loading).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/LoaderErrors.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"
#include "worlds/ScenarioSchema.hpp"

namespace slungsim {
namespace {

using testing::contains;
using testing::errorOf;

TEST(RotorFaultSection, LoadsEachFaultInOrderWithItsDefaults) {
  const Scenario sc = ScenarioLoader::loadString(
      "vehicle:\n  faults:\n    - {rotor: 2, at_s: 3, thrust_fraction: 0.25}\n"
      "    - {rotor: 4, at_s: 1.5}\n",
      "t.yaml");
  const std::vector<RotorFault>& f = sc.setup.vehicles[0].params.faults;
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].rotor, 2);
  EXPECT_EQ(f[0].at_s, 3.0);
  EXPECT_EQ(f[0].thrust_fraction, 0.25);
  EXPECT_EQ(f[1].rotor, 4);
  EXPECT_EQ(f[1].at_s, 1.5);
  EXPECT_EQ(f[1].thrust_fraction, 0.0);  // default: fully failed
  // None by default.
  EXPECT_TRUE(
      ScenarioLoader::loadString("name: t\n", "t.yaml").setup.vehicles[0].params.faults.empty());
}

TEST(RotorFaultSection, TheListFormHoldsThemPerVehicle) {
  const Scenario sc = ScenarioLoader::loadString(
      "vehicles:\n  - mass_kg: 0.6\n    faults: [{rotor: 1, at_s: 2, thrust_fraction: 0.5}]\n",
      "t.yaml");
  ASSERT_EQ(sc.setup.vehicles[0].params.faults.size(), 1u);
  EXPECT_EQ(sc.setup.vehicles[0].params.faults[0].thrust_fraction, 0.5);
  // ... and a bad key there is named with the element's path.
  EXPECT_TRUE(contains(errorOf("vehicles:\n  - faults: [{rotor: 0, at_s: 2}]\n"),
                       "test.yaml:2:22: key 'vehicles.0.faults.0.rotor': expected a whole number "
                       "in [1, 4], got \"0\""))
      << errorOf("vehicles:\n  - faults: [{rotor: 0, at_s: 2}]\n");
}

TEST(RotorFaultSection, BadFaultsAreErrorsAtTheirKey) {
  const auto at = [](const std::string& faults) {
    return errorOf("vehicle:\n  faults: " + faults + "\n");
  };
  EXPECT_EQ(at("[{rotor: 5, at_s: 1}]"),
            "test.yaml:2:20: key 'vehicle.faults.0.rotor': expected a whole number in [1, 4], "
            "got \"5\"");
  EXPECT_TRUE(contains(at("[{rotor: 1.5, at_s: 1}]"),
                       "key 'vehicle.faults.0.rotor': expected a whole number"))
      << at("[{rotor: 1.5, at_s: 1}]");
  EXPECT_EQ(at("[{rotor: 1, at_s: -1}]"),
            "test.yaml:2:29: key 'vehicle.faults.0.at_s': expected a number in [0, 1e+07], got "
            "\"-1\"");
  EXPECT_TRUE(
      contains(at("[{rotor: 1, at_s: .inf}]"), "key 'vehicle.faults.0.at_s': expected a number"))
      << at("[{rotor: 1, at_s: .inf}]");
  EXPECT_EQ(at("[{rotor: 1, at_s: 1, thrust_fraction: 1.5}]"),
            "test.yaml:2:49: key 'vehicle.faults.0.thrust_fraction': expected a number in [0, 1], "
            "got \"1.5\"");
  // Required keys, at the element.
  EXPECT_EQ(at("[{at_s: 1}]"),
            "test.yaml:2:12: key 'vehicle.faults.0': expected key 'rotor' (1 to 4, the layout's "
            "numbering)");
  EXPECT_EQ(
      at("[{rotor: 3}]"),
      "test.yaml:2:12: key 'vehicle.faults.0': expected key 'at_s' (when the rotor fails, s)");
  // An unknown key is an error at it; the list must be a list of mappings.
  EXPECT_TRUE(contains(at("[{rotor: 3, at_s: 1, fraction: 0.5}]"),
                       "test.yaml:2:32: key 'vehicle.faults.0.fraction': unknown key"))
      << at("[{rotor: 3, at_s: 1, fraction: 0.5}]");
  EXPECT_TRUE(
      contains(at("{rotor: 3, at_s: 1}"), "key 'vehicle.faults': expected a list of mappings"))
      << at("{rotor: 3, at_s: 1}");
  // Two faults of one rotor at one time: which applies would be ambiguous.
  EXPECT_EQ(at("[{rotor: 2, at_s: 1}, {rotor: 2, at_s: 1, thrust_fraction: 0.5}]"),
            "test.yaml:2:50: key 'vehicle.faults.1.at_s': rotor 2 already fails at 1 s "
            "(faults[0]); give each of its faults its own time");
  // --set reaches them like any list.
  EXPECT_EQ(errorOf("vehicle: {faults: [{rotor: 2, at_s: 1}]}\n", {"vehicle.faults.0.rotor=7"}),
            "--set vehicle.faults.0.rotor=7: key 'vehicle.faults.0.rotor': expected a whole "
            "number in [1, 4], got \"7\"");
}

TEST(RotorFaultSection, TheResolvedScenarioRecordsTheFaultsAndLoadsBackToThem) {
  // GIVEN a scenario with two faults, THEN scenario.yaml (summary.json's scenario_sha256 is its
  // hash) holds them, and loading it gives the same faults and the same text again.
  const Scenario first = ScenarioLoader::loadString(
      "vehicle:\n  faults:\n    - {rotor: 3, at_s: 2.5, thrust_fraction: 0.3}\n"
      "    - {rotor: 3, at_s: 4}\n",
      "t.yaml");
  const std::string resolved = resolvedScenarioYaml(first);
  EXPECT_TRUE(contains(resolved,
                       "  faults:\n    - rotor: 3\n      at_s: 2.5\n      "
                       "thrust_fraction: 0.3\n    - rotor: 3\n      at_s: 4\n      "
                       "thrust_fraction: 0\n"))
      << resolved;
  const Scenario again = ScenarioLoader::loadString(resolved, "scenario.yaml");
  EXPECT_EQ(resolvedScenarioYaml(again), resolved);
  ASSERT_EQ(again.setup.vehicles[0].params.faults.size(), 2u);
  EXPECT_EQ(again.setup.vehicles[0].params.faults[0].thrust_fraction, 0.3);
  // ... while a scenario without faults writes no `faults` key (shipped worlds' files unchanged).
  EXPECT_FALSE(
      contains(resolvedScenarioYaml(ScenarioLoader::loadString("name: t\n", "t.yaml")), "faults:"));
}

TEST(RotorFaultSection, TheSummaryListsTheFaultsAndWhetherTheyTookEffect) {
  // GIVEN a 1 s hover (1000 ticks: the last one starts at t = 0.999 s) with a fault at 0.5 s,
  //       one at 0.999 s (the last tick's time) and one at 0.9995 s (after it, never reached)
  const std::string dir = ::testing::TempDir() + "rotor-faults-" + std::to_string(::getpid());
  const Scenario sc = ScenarioLoader::loadFile(
      ScenarioLoader::resolve("hover"),
      {"duration_s=1",
       "vehicle.faults=[{rotor: 3, at_s: 0.5, thrust_fraction: 0.75}, {rotor: 1, at_s: 0.999}, "
       "{rotor: 2, at_s: 0.9995}]"});
  RunOptions options;
  options.out_dir = dir;
  runScenario(sc, options);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json faults = nlohmann::json::parse(in).at("rotor_faults");
  // THEN summary.json's rotor_faults has each, as given, with took_effect
  ASSERT_EQ(faults.size(), 3u) << faults.dump();
  EXPECT_EQ(faults[0], nlohmann::json({{"vehicle", 0},
                                       {"rotor", 3},
                                       {"at_s", 0.5},
                                       {"thrust_fraction", 0.75},
                                       {"took_effect", true}}));
  EXPECT_EQ(faults[1].at("took_effect"), true);
  EXPECT_EQ(faults[2].at("took_effect"), false);
  // ... and the run folder's scenario.yaml runs again with them.
  const Scenario again = ScenarioLoader::loadFile(dir + "/scenario.yaml");
  EXPECT_EQ(again.setup.vehicles[0].params.faults.size(), 3u);
  // A run without faults has no rotor_faults key (its summary is as before faults existed).
  options.out_dir = dir + "/plain";
  runScenario(ScenarioLoader::loadFile(ScenarioLoader::resolve("hover"), {"duration_s=0.1"}),
              options);
  std::ifstream plain(dir + "/plain/summary.json");
  EXPECT_FALSE(nlohmann::json::parse(plain).contains("rotor_faults"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slungsim
