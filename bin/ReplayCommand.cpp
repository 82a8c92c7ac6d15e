#include "ReplayCommand.hpp"

#include <filesystem>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "render/FlightLog.hpp"
#include "render/FlightRecorder.hpp"
#include "render/FlightReplay.hpp"
#include "render/ProgressBar.hpp"

namespace slungsim::cli {

void removeOldFrames(const std::string& frames_dir) {
  if (frames_dir.empty() || !std::filesystem::is_directory(frames_dir)) return;
  for (const auto& entry : std::filesystem::directory_iterator(frames_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") {
      std::filesystem::remove(entry.path());
    }
  }
}

int commandReplay(const ReplayArgs& a) {
  if (a.no_video && !a.frames) {
    throw std::invalid_argument("--no-video without --frames: nothing to render");
  }
  // Every input is read and checked before anything is created (FlightLogError: exit 2).
  const FlightLog log(a.run_dir);
  const FrameClock clock{log.logRate_hz(), "log rows", "log rate"};
  const std::string out_dir = a.out_dir.empty() ? a.run_dir : a.out_dir;
  const std::string video_path =
      a.no_video ? "" : (a.video.video_path.empty() ? out_dir + "/flight.mp4" : a.video.video_path);
  const std::string frames_dir = a.frames ? out_dir + "/frames" : "";
  validateVideoOptions(clock, a.video, !video_path.empty());
  VideoOptions resolved = a.video;
  resolved.fps = resolveFps(clock, a.video.fps);
  const std::int64_t frames = replayFrameCount(log.rows(), log.logRate_hz(), resolved.fps);

  std::filesystem::create_directories(out_dir);
  if (!video_path.empty()) {
    const std::filesystem::path parent = std::filesystem::path(video_path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
  }
  removeOldFrames(frames_dir);
  FlightRecorder recorder(renderConfigFor(resolved, video_path, frames_dir), log.scene());
  std::cerr << "replay " << log.scene().scenario_name << " from " << a.run_dir << " (" << log.rows()
            << " telemetry rows, run " << log.status() << "): " << resolved.width_px << "x"
            << resolved.height_px << ", " << resolved.fps << " fps (a frame every "
            << log.logRate_hz() / resolved.fps << " rows of the " << log.logRate_hz()
            << " Hz log, the row nearest each frame time), camera " << resolved.camera << ", aa "
            << resolved.antialias << ", GL " << recorder.backendName() << " ("
            << recorder.contextDescription()
            << (recorder.fallbackReason().empty() ? ""
                                                  : "; EGL not used: " + recorder.fallbackReason())
            << ")\n";
  if (log.nonFiniteRows() > 0) {
    std::cerr << "note: the run diverged: its last " << log.nonFiniteRows()
              << " telemetry rows (from t = " << log.nonFiniteFrom_s()
              << " s) hold NaN/Inf; rendering the " << log.rows() << " rows before them\n";
  }
  ProgressBar progress("render", frames);
  const bool complete = replayFlight(
      log, resolved.fps, recorder, [&](int done) { progress.update(done); }, &stopRequested());
  recorder.finish();
  progress.update(recorder.framesWritten());
  progress.finish();
  printRenderOutputs(video_path, frames_dir, recorder.framesWritten());
  return complete ? exit_code::kOk : exit_code::kInterrupted;
}

}  // namespace slungsim::cli
