// slungsim run / validate / list.

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#if SLUNGSIM_WITH_RENDER
#include "VideoOptions.hpp"
#else
namespace slungsim::cli {
/// `slungsim` hands every run with a video option to slungsim-render (RenderDispatch.hpp).
struct VideoOptions {
  std::string video_path;
};
}  // namespace slungsim::cli
#endif
#include "controllers/ControllerRegistry.hpp"
#include "controllers/TeamControllerRegistry.hpp"
#include "worlds/InputText.hpp"
#include "worlds/RunReport.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim::cli {
namespace {

void printRunSummary(const Scenario& sc, const RunOutput& out, const std::string& out_dir) {
  std::cerr << runReportText(sc, out);
  if (!out_dir.empty()) {
    std::cerr << "wrote " << out_dir << "/telemetry.csv, " << out_dir << "/" << kScenarioFile
              << " and " << out_dir << "/summary.json\n";
  }
}

Scenario load(const std::string& scenario_arg, const std::vector<std::string>& sets) {
  return ScenarioLoader::loadFile(ScenarioLoader::resolve(scenario_arg), sets);
}

int commandRun(const std::string& scenario_arg, const std::vector<std::string>& sets,
               const std::string& out_dir, const VideoOptions& video) {
  const Scenario sc = load(scenario_arg, sets);
  RunOptions options;
  options.out_dir = out_dir;
  options.stop_requested = &stopRequested();
  options.keep_samples = false;  // streamed to disk: memory does not grow with the duration
#if SLUNGSIM_WITH_RENDER
  std::unique_ptr<VideoRecording> recording;  // --video: rendered in the same pass
  if (!video.video_path.empty()) {
    recording = std::make_unique<VideoRecording>(sc, video, video.video_path, "");
    options.observers.push_back(recording->observer());
  }
  const RunOutput out = runScenario(sc, options);
  if (recording) recording->finish();
#else
  (void)video;
  const RunOutput out = runScenario(sc, options);
#endif
  printRunSummary(sc, out, out_dir);
  return exitCodeFor(out.result.status);
}

int commandValidate(const std::string& scenario_arg, const std::vector<std::string>& sets) {
  const Scenario sc = load(scenario_arg, sets);
  (void)buildSimulation(sc);  // the engine's own checks too
  const auto& r = sc.setup.sim.rates;
  std::cout << sc.source_path << ": ok (" << sc.name << ", controller " << sc.controller.name
            << ", " << sc.setup.sim.duration_s << " s, physics " << r.physics_rate_hz
            << " Hz, control " << r.controlRate_hz() << " Hz = every " << r.control_period_ticks
            << " ticks, log " << r.logRate_hz() << " Hz)\n";
  return exit_code::kOk;
}

/// A gain table: every gain with its default, meaning and domain, then the presets. `Entry` is a
/// ControllerEntry or a TeamControllerEntry (the same fields).
template <class Entry>
void printGainTable(const Entry& e, const std::string& key_prefix) {
  std::cout << e.name << " - " << e.description << "\ngains (" << key_prefix << "):\n";
  for (const GainSpec& g : e.gains) {
    std::cout << "  " << g.name << " = " << g.default_value << "  - " << g.description << " ("
              << g.domain.expectation() << ")\n";
  }
  for (const auto& [preset, values] : e.presets) {
    std::cout << "preset " << preset << ":";
    for (const auto& [name, value] : values) std::cout << " " << name << "=" << value;
    std::cout << "\n";
  }
}

template <class Entry>
void printEntries(const std::vector<Entry>& entries) {
  for (const Entry& e : entries) {
    std::cout << "  " << e.name << " - " << e.description << "\n";
    for (const auto& [preset, unused] : e.presets) std::cout << "      preset: " << preset << "\n";
  }
}

int commandList(const std::string& gains_of) {
  const auto& registry = ControllerRegistry::builtIn();
  const auto& teams = TeamControllerRegistry::builtIn();
  if (!gains_of.empty()) {
    if (const ControllerEntry* e = registry.find(gains_of)) {
      printGainTable(*e, "controller.gains.<name>");
      return exit_code::kOk;
    }
    if (const TeamControllerEntry* e = teams.find(gains_of)) {
      printGainTable(*e, "a team law's gains; teams have no scenario keys yet");
      return exit_code::kOk;
    }
    std::vector<std::string> names;
    for (const ControllerEntry& entry : registry.entries()) names.push_back(entry.name);
    for (const TeamControllerEntry& entry : teams.entries()) names.push_back(entry.name);
    std::cerr << "error: --gains " << printable(gains_of) << ": unknown controller"
              << didYouMean(gains_of, names) << " (controllers: " << joinNames(names) << ")\n";
    return exit_code::kBadInput;
  }
  std::cout << "controllers (slungsim list --gains NAME shows a gain table):\n";
  printEntries(registry.entries());
  std::cout << "team laws (several vehicles, one payload: the C++ API, engine/TeamSimulation.hpp;"
               " no scenario keys yet):\n";
  printEntries(teams.entries());
  std::cout << "worlds:\n";
  for (const std::string& path : ScenarioLoader::shippedWorlds()) {
    try {
      const Scenario sc = ScenarioLoader::loadFile(path);
      std::cout << "  " << std::filesystem::path(path).stem().string() << " - " << sc.description
                << "\n";
    } catch (const std::exception& e) {
      std::cout << "  " << path << " - INVALID: " << e.what() << "\n";
    }
  }
  return exit_code::kOk;
}

}  // namespace

void addRunCommands(CLI::App& app, CommandList& commands) {
  struct Args {
    std::string scenario, out_dir = "out";
    std::vector<std::string> sets;
    VideoOptions video;
  };
  auto args = std::make_shared<Args>();
  CLI::App* run = app.add_subcommand(
      "run", "simulate a scenario; write telemetry.csv, scenario.yaml (resolved), summary.json");
  run->add_option("scenario", args->scenario, "scenario file, or the name of a shipped world")
      ->required();
  run->add_option("--set", args->sets, "override a scenario key: key.path=value (repeatable)");
  run->add_option("--out", args->out_dir, "output folder")->capture_default_str();
#if SLUNGSIM_WITH_RENDER
  addVideoOptions(*run, args->video, /*with_video=*/true);
#endif
  commands.push_back(
      {run, [args] { return commandRun(args->scenario, args->sets, args->out_dir, args->video); }});

  auto vargs = std::make_shared<Args>();
  CLI::App* validate = app.add_subcommand("validate", "check a scenario file without running it");
  validate->add_option("scenario", vargs->scenario, "scenario file or shipped world")->required();
  validate->add_option("--set", vargs->sets,
                       "override a scenario key: key.path=value (repeatable)");
  commands.push_back({validate, [vargs] { return commandValidate(vargs->scenario, vargs->sets); }});

  auto gains_of = std::make_shared<std::string>();
  CLI::App* list = app.add_subcommand("list", "list controllers and shipped worlds");
  list->add_option("--gains", *gains_of, "show the gain table (defaults, meaning) of a controller");
  commands.push_back({list, [gains_of] { return commandList(*gains_of); }});
}

}  // namespace slungsim::cli
