// slungsim render: simulate a scenario and render it (MP4 and/or PNG frames) in one pass; also
// writes telemetry.csv and summary.json like `run`. With --from RUN_DIR: render a finished run
// from its telemetry instead (ReplayCommand.cpp).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "RenderCompare.hpp"
#include "ReplayCommand.hpp"
#include "VideoOptions.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim::cli {
namespace {

struct RenderArgs {
  std::string scenario, out_dir, from;
  std::vector<std::string> sets;
  std::vector<std::string> compare;  ///< --compare RUN_DIR...
  VideoOptions video;
  bool frames = false;
  bool no_video = false;
};

int replay(const RenderArgs& a) {
  if (!a.scenario.empty()) {
    throw std::invalid_argument("render: give a SCENARIO or --from RUN_DIR, not both");
  }
  if (!a.sets.empty()) {
    throw std::invalid_argument("--set with --from: a replay draws the run as it was logged");
  }
  return commandReplay({a.from, a.out_dir, a.video, a.frames, a.no_video});
}

int compare(const RenderArgs& a) {
  if (!a.scenario.empty() || !a.from.empty() || !a.sets.empty()) {
    throw std::invalid_argument(
        "render --compare: runs are drawn as logged (no SCENARIO, --from, --set)");
  }
  return commandRenderCompare({a.compare, a.out_dir, a.video, a.frames, a.no_video});
}

int commandRender(const RenderArgs& args) {
  if (!args.compare.empty()) return compare(args);
  if (!args.from.empty()) return replay(args);
  if (args.scenario.empty()) {
    throw std::invalid_argument("render: give a SCENARIO to simulate, or --from RUN_DIR");
  }
  RenderArgs a = args;
  if (a.out_dir.empty()) a.out_dir = "out";
  const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve(a.scenario), a.sets);
  if (a.no_video && !a.frames) {
    throw std::invalid_argument("--no-video without --frames: nothing to render");
  }
  const std::string video_path =
      a.no_video ? ""
                 : (a.video.video_path.empty() ? a.out_dir + "/flight.mp4" : a.video.video_path);
  const std::string frames_dir = a.frames ? a.out_dir + "/frames" : "";
  // Every option is checked before the output folder exists or a frame is deleted.
  validateVideoOptions(sc, a.video, !video_path.empty());
  std::filesystem::create_directories(a.out_dir);
  removeOldFrames(frames_dir);

  VideoRecording recording(sc, a.video, video_path, frames_dir);
  const auto& rates = sc.setup.sim.rates;
  std::cerr << "render " << sc.name << ": " << a.video.width_px << "x" << a.video.height_px << ", "
            << recording.fps() << " fps (a frame every " << recording.ticksPerFrame()
            << " ticks of " << rates.physics_rate_hz << " Hz physics), camera " << a.video.camera
            << ", aa " << a.video.antialias << ", GL " << recording.glDescription() << "\n";
  RunOptions options;
  options.out_dir = a.out_dir;
  options.stop_requested = &stopRequested();
  options.keep_samples = false;  // streamed to disk: memory does not grow with the duration
  options.observers.push_back(recording.observer());
  const RunOutput out = runScenario(sc, options);
  recording.finish();
  std::cerr << "status " << toString(out.result.status)
            << (out.result.message.empty() ? "" : " (" + out.result.message + ")") << " | "
            << out.result.t_end_s << " s simulated in " << out.result.wall_time_s
            << " s (incl. rendering)\n"
            << "wrote " << a.out_dir << "/telemetry.csv and " << a.out_dir << "/summary.json\n";
  return exitCodeFor(out.result.status);
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand(
      "render",
      "simulate a scenario and render it: DIR/flight.mp4 (H.264), optional PNG frames, plus "
      "telemetry.csv and summary.json; or, with --from RUN_DIR, render a finished run from its "
      "telemetry (no physics)");
  render->add_option("scenario", args->scenario,
                     "scenario file, or the name of a shipped world (required unless --from)");
  render->add_option("--from", args->from,
                     "render this run folder (telemetry.csv + summary.json) instead of simulating");
  render->add_option(
      "--compare", args->compare,
      "render 2-4 run folders side by side in one video, OUT/compare.mp4 (needs --out)");
  render->add_option("--set", args->sets, "override a scenario key: key.path=value (repeatable)");
  render->add_option("--out", args->out_dir, "output folder (default: out; with --from: RUN_DIR)");
  render->add_option("--video", args->video.video_path,
                     "MP4 file to write (default: DIR/flight.mp4)");
  render->add_flag("--no-video", args->no_video, "no MP4 (with --frames)");
  render->add_flag("--frames", args->frames, "also write PNG frames to DIR/frames/");
  addVideoOptions(*render, args->video, /*with_video=*/false);
  commands.push_back({render, [args] { return commandRender(*args); }});
}

}  // namespace slungsim::cli
