// libFuzzer target for the scenario loader, the --set parser and the experiment loader
// (scripts/fuzz.sh runs it). All three read their text through worlds/YamlText.hpp.
//
// Input: a first line "#experiment" makes the rest an experiment file, read as `slungsim sweep`
// reads one (ExperimentLoader::loadString; the run list is not expanded: an experiment may ask
// for up to 10^7 runs by design). Otherwise, leading lines that start with "--set " are
// overrides (the rest of the line is the "key.path=value" string, as the CLI passes it);
// everything after them is the YAML document. Each such input goes through what `slungsim
// validate` does: ScenarioLoader::loadString, then the engine's own checks (buildSimulation).
// ScenarioError and std::invalid_argument are the expected rejections of bad input; anything else
// (another exception type, a crash, a sanitizer report, a leak, a timeout, an out-of-memory) is a
// finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "studies/Experiment.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

struct FuzzInput {
  bool experiment = false;
  std::vector<std::string> overrides;
  std::string yaml;
};

FuzzInput split(std::string_view text) {
  static constexpr std::string_view kSet = "--set ";
  static constexpr std::string_view kExperiment = "#experiment\n";
  FuzzInput input;
  if (text.substr(0, kExperiment.size()) == kExperiment) {
    input.experiment = true;
    input.yaml = std::string(text.substr(kExperiment.size()));
    return input;
  }
  while (text.substr(0, kSet.size()) == kSet) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    input.overrides.emplace_back(line.substr(kSet.size()));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
  }
  input.yaml = std::string(text);
  return input;
}

[[noreturn]] void finding(const char* kind, const char* what) {
  std::fprintf(stderr, "ScenarioFuzzer: unexpected %s: %s\n", kind, what);
  std::abort();  // libFuzzer reports it as a crash and writes the reproducer
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const FuzzInput input = split({reinterpret_cast<const char*>(data), size});
  try {
    if (input.experiment) {
      (void)slungsim::ExperimentLoader::loadString(input.yaml, "fuzz-experiment.yaml");
      return 0;
    }
    const slungsim::Scenario scenario =
        slungsim::ScenarioLoader::loadString(input.yaml, "fuzz.yaml", input.overrides);
    (void)slungsim::buildSimulation(scenario);  // the engine's own checks, as `validate` does
  } catch (const slungsim::ScenarioError&) {
    // bad input, rejected with a position: expected
  } catch (const std::invalid_argument&) {
    // a parameter the engine rejects: expected
  } catch (const std::exception& e) {
    finding("exception", e.what());
  } catch (...) {
    finding("exception", "not derived from std::exception");
  }
  return 0;
}
