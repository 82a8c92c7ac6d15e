// The schema as data (worlds/ScenarioSchema.hpp): the "did you mean" it feeds, the resolved
// scenario it writes (a fixed point of loading), and the documents generated from it
// (worlds/README.md's key tables, fuzz/scenario.dict), which must not drift from it.
#include "worlds/ScenarioSchema.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "support/LoaderErrors.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

using testing::contains;
using testing::errorOf;

std::string readSource(const std::string& relative) {
  std::ifstream in(std::string(SLUNGSIM_SOURCE_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(KeySuggestion, AKeyWithoutItsUnitSuffixIsOfferedTheKeyWithIt) {
  // GIVEN keys written without their unit suffix, WHEN loaded, THEN the error offers the key.
  EXPECT_TRUE(contains(errorOf("payload: {mass: 0.2}\n"), "did you mean 'mass_kg'?"))
      << errorOf("payload: {mass: 0.2}\n");
  EXPECT_TRUE(contains(errorOf("name: x\n", {"wind.mean.speed=3"}), "did you mean 'speed_m_s'?"))
      << errorOf("name: x\n", {"wind.mean.speed=3"});
  EXPECT_TRUE(contains(errorOf("name: x\n", {"controller.gains.k_alpha=0.5"}),
                       "did you mean 'k_alpha_m_s_rad'?"))
      << errorOf("name: x\n", {"controller.gains.k_alpha=0.5"});
  // ... and a wrong suffix: the same quantity in another unit.
  EXPECT_TRUE(contains(errorOf("vehicle: {mass_g: 600}\n"), "did you mean 'mass_kg'?"));
}

TEST(KeySuggestion, OnlyTheSelectedControllersGainsAreOffered) {
  // GIVEN lqr, whose gains are weights q_* and r_*: the sliding-mode gain k_alpha_m_s_rad is not
  // one of them, and no lqr gain is the same quantity (m/s per rad), so nothing is offered.
  const std::string e = errorOf("controller: {name: lqr, gains: {k_alpha_m_s_rad: 0.5}}\n");
  EXPECT_TRUE(contains(e, "key 'controller.gains.k_alpha_m_s_rad': unknown key")) << e;
  EXPECT_FALSE(contains(e, "did you mean")) << e;
  // ... while an lqr gain missing its suffix is offered its lqr key.
  EXPECT_TRUE(contains(errorOf("controller: {name: lqr, gains: {q_alpha: 1}}\n"),
                       "did you mean 'q_alpha_1_rad2'?"));
}

TEST(KeySuggestion, StemsAndUnitsAreTheKeysTrailingUnitWords) {
  EXPECT_EQ(keyStem("mass_kg"), "mass");
  EXPECT_EQ(keyStem("k_alpha_m_s_rad"), "k_alpha");
  EXPECT_EQ(keyStem("q_vx_s2_m2"), "q_vx");
  EXPECT_EQ(keyStem("friction"), "friction");
  EXPECT_EQ(keyUnit("speed_m_s"), "m_s");
  EXPECT_EQ(keyUnit("q_alpha_1_rad2"), "1_rad2");
  EXPECT_EQ(keyUnit("kd_vel_xy"), "");
  // A typo in the stem still finds the key of the same unit (edit distance).
  EXPECT_EQ(suggestKey("rod_lenght_m", {"rod_length_m", "rod_mass_kg"}), "rod_length_m");
  EXPECT_EQ(suggestKey("k_alpha_m_s_rad", {"q_alpha_1_rad2", "r_thrust_1_N2"}), "");
}

/// Inputs that take the loader's branches the shipped worlds do not (the writer's every form).
std::vector<std::string> branchInputs() {
  return {
      "vehicle:\n  rotors:\n    arms:\n"
      "      - {angle_deg: 10, spin: ccw, length_m: 0.2}\n"
      "      - {angle_rad: 1.7, spin: cw}\n"
      "      - {angle_deg: 190, spin: ccw, thrust_axis: [0.1, 0, 1]}\n"
      "      - {angle_deg: 280, spin: cw}\n",
      "vehicle: {rotors: {layout: x}}\n",
      "payload: {kind: chain, links: 3, length_m: 1, line_mass_kg: 0.03, link_mass_kg: 0.01}\n",
      "payload:\n  kind: chain\n  links:\n    - {length_m: 0.5, mass_kg: 0.01}\n"
      "    - {length_m: 0.3}\n",
      "payload: {kind: cable, length_m: 1, elastic: {stiffness_EA_N: 100, damping_ratio: 0.1}}\n"
      "initial: {load_distance_m: 0.5}\n",
      "wind:\n  mean: {velocity_m_s: [1, 0.1, 0]}\n"
      "  gusts: [{onset_s: 1, length_m: 10, reference_airspeed_m_s: 5}]\n"
      "  turbulence: {sigma_m_s: [1, 1, 0.5], scale_length_m: [10, 10, 5]}\n"
      "  shear: {kind: logarithmic, roughness_length_m: 0.1}\n",
      "controller: {name: sliding-mode, preset: position-integral}\nreference: {kind: "
      "constant-velocity, "
      "duration_s: 3.3}\nseed: 18446744073709551615\n",
      "rates: {physics_hz: 3000, control_hz: 300, log_hz: 30}\nsensors: {jitter_max_ticks: 9}\n",
  };
}

TEST(ResolvedScenario, LoadingItGivesTheSameScenarioBack) {
  std::vector<std::pair<std::string, std::string>> inputs;  // (name, yaml)
  for (const std::string& yaml : branchInputs()) inputs.emplace_back("branch.yaml", yaml);
  for (const std::string& path : ScenarioLoader::shippedWorlds()) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    inputs.emplace_back(path, text.str());
  }
  for (const auto& [name, yaml] : inputs) {
    const Scenario first = ScenarioLoader::loadString(yaml, name);
    const std::string resolved = resolvedScenarioYaml(first);
    Scenario again;
    ASSERT_NO_THROW(again = ScenarioLoader::loadString(resolved, "scenario.yaml")) << name << ":\n"
                                                                                   << resolved;
    // Every value the writer knows is the same (the texts are shortest round-trip numbers) ...
    EXPECT_EQ(resolvedScenarioYaml(again), resolved) << name;
    // ... including those only the engine reads, not the writer's own view of them.
    EXPECT_EQ(again.setup.payload.chain.size(), first.setup.payload.chain.size()) << name;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(again.setup.vehicles[0].params.rotors.arms[i].thrust_axis_B,
                first.setup.vehicles[0].params.rotors.arms[i].thrust_axis_B)
          << name;
      EXPECT_EQ(again.setup.vehicles[0].params.rotors.arms[i].angle_rad,
                first.setup.vehicles[0].params.rotors.arms[i].angle_rad)
          << name;
    }
  }
}

TEST(SchemaDocuments, TheReadmeKeyTablesAreTheSchemasTables) {
  // GIVEN worlds/README.md, THEN each `<!-- schema: S -->` block holds exactly the generated
  // table of section S, and every section of the schema but the gains has its block.
  const std::string readme = readSource("worlds/README.md");
  const std::regex block(R"(<!-- schema: (.*?) -->\n([\s\S]*?)<!-- /schema -->)");
  std::set<std::string> documented;
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), block);
       it != std::sregex_iterator(); ++it) {
    const std::string section = (*it)[1] == "(top level)" ? "" : std::string((*it)[1]);
    documented.insert(section);
    EXPECT_EQ(std::string((*it)[2]), schemaMarkdownTable(section))
        << "worlds/README.md's table of '" << section
        << "' differs from `slungsim schema`; replace it with:\n"
        << schemaMarkdownTable(section);
  }
  for (const std::string& section : schemaSections()) {
    if (section == "controller.gains") continue;  // `slungsim list --gains`, `slungsim schema`
    EXPECT_TRUE(documented.contains(section)) << "no table for '" << section << "'";
  }
}

TEST(SchemaDocuments, TheFuzzDictionaryHasEveryKey) {
  // GIVEN fuzz/scenario.dict, THEN each key name of the schema (gains included) is an entry
  // "name:", so the fuzzer can reach every read site.
  const std::string dict = readSource("fuzz/scenario.dict");
  std::set<std::string> names;  // every component of every path: keys, mappings, lists
  for (const KeyInfo& info : scenarioSchema()) {
    std::stringstream path(std::regex_replace(info.path, std::regex(R"(\[\])"), ""));
    for (std::string name; std::getline(path, name, '.');) names.insert(name);
  }
  for (const std::string& name : names) {
    EXPECT_TRUE(contains(dict, "\"" + name + ":\""))
        << "fuzz/scenario.dict misses \"" << name << ":\"";
  }
}

}  // namespace
}  // namespace slungsim

namespace slungsim {
namespace {

/// `yaml` with its `vehicle:`, `initial:` and `controller:` moved into a one-element `vehicles:`.
std::string asVehiclesList(const std::string& yaml) {
  YAML::Node root = YAML::Load(yaml);
  YAML::Node element =
      root["vehicle"] ? YAML::Clone(root["vehicle"]) : YAML::Node(YAML::NodeType::Map);
  for (const char* key : {"initial", "controller"}) {
    if (root[key]) element[key] = YAML::Clone(root[key]);
  }
  for (const char* key : {"vehicle", "initial", "controller"}) root.remove(key);
  root["vehicles"].push_back(element);
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

std::string telemetryOf(const Scenario& scenario, const std::string& dir) {
  RunOptions options;
  options.out_dir = dir;
  options.keep_samples = false;
  runScenario(scenario, options);
  std::ifstream in(dir + "/telemetry.csv", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(VehiclesList, OneElementIsTheVehicleWithItsInitialAndController) {
  // GIVEN abrupt-stop (its own vehicle, initial and controller gains) and a short horizon,
  // written once with `vehicle:` + top-level `initial:`/`controller:` and once as `vehicles:`,
  // THEN both load to the same resolved scenario and fly the same telemetry bytes.
  const std::string dir = ::testing::TempDir() + "vehicles-list-" + std::to_string(::getpid());
  const Scenario single =
      ScenarioLoader::loadFile(ScenarioLoader::resolve("abrupt-stop"), {"duration_s=2"});
  const std::string one_form = resolvedScenarioYaml(single);
  const std::string list_form = asVehiclesList(one_form);
  ASSERT_NE(list_form.find("vehicles:"), std::string::npos) << list_form;
  const Scenario listed = ScenarioLoader::loadString(list_form, "list.yaml");
  EXPECT_EQ(resolvedScenarioYaml(listed), one_form);
  EXPECT_EQ(telemetryOf(listed, dir + "/list"), telemetryOf(single, dir + "/single"));
  std::filesystem::remove_all(dir);
}

TEST(VehiclesList, MixingTheFormsAndSeveralVehiclesAreErrorsAtTheList) {
  // GIVEN both forms, THEN the error is at `vehicles` and names both keys.
  const std::string mixed = errorOf("vehicles:\n  - {mass_kg: 0.7}\ninitial: {pitch_rad: 0}\n");
  EXPECT_TRUE(contains(mixed, "test.yaml:2:3: key 'vehicles': give either 'vehicles'")) << mixed;
  EXPECT_TRUE(contains(mixed, "found 'initial' too")) << mixed;
  // GIVEN two vehicles, THEN the error is at the list's line and says why.
  const std::string two = errorOf("name: two\nvehicles:\n  - {mass_kg: 0.7}\n  - {mass_kg: 0.8}\n");
  EXPECT_TRUE(contains(two,
                       "test.yaml:3:3: key 'vehicles': several vehicles need a payload that "
                       "several lines can carry (not built yet)"))
      << two;
  // ... and a key of an element is checked where it is written.
  const std::string bad = errorOf("vehicles:\n  - {mass_kg: -1, initial: {pitch_rad: 0}}\n");
  EXPECT_TRUE(contains(bad,
                       "test.yaml:2:15: key 'vehicles.0.mass_kg': expected a number in "
                       "(0, 1e+06]"))
      << bad;
}

}  // namespace
}  // namespace slungsim
