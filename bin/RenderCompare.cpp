#include "RenderCompare.hpp"

#include <filesystem>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "ReplayCommand.hpp"
#include "render/CompareRecorder.hpp"
#include "render/FlightLog.hpp"
#include "render/ProgressBar.hpp"
#include "studies/RunComparison.hpp"

namespace slungsim::cli {
namespace {

namespace fs = std::filesystem;

/// The folder's checks `render --from` does not word for a comparison: it is there and kept its
/// telemetry (a sweep keeps it only with `outputs: telemetry`).
void checkRunFolder(const std::string& dir) {
  if (!fs::is_directory(dir)) {
    throw std::invalid_argument("render --compare: RUN_DIR '" + dir + "': no such folder");
  }
  if (!fs::exists(fs::path(dir) / "telemetry.csv")) {
    throw std::invalid_argument("render --compare: " + (fs::path(dir) / "telemetry.csv").string() +
                                ": no such file (the run kept no telemetry; a sweep keeps it "
                                "with `outputs: [summary, telemetry]`)");
  }
}

/// The runs' panes for `fps`, on the time base of the longest (every file read and checked).
std::vector<ComparePane> readPanes(const std::vector<std::unique_ptr<FlightLog>>& logs,
                                   const std::vector<std::string>& labels, double fps,
                                   double& end_s) {
  std::vector<std::vector<double>> times;
  end_s = 0.0;
  for (const auto& log : logs) {
    times.push_back(rowTimes(*log));
    if (times.back().empty()) {
      throw std::invalid_argument("render --compare: " + log->dir() + ": no finite telemetry rows");
    }
    end_s = std::max(end_s, times.back().back());
  }
  const std::int64_t frames = compareFrameCount(end_s, fps);
  std::vector<ComparePane> panes;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    panes.push_back(comparePane(*logs[i], times[i], labels[i], fps, frames));
  }
  return panes;
}

void checkArgs(const RenderCompareArgs& a) {
  if (a.run_dirs.size() < 2 || a.run_dirs.size() > 4) {
    throw std::invalid_argument("render --compare: expected 2 to 4 run folders, got " +
                                std::to_string(a.run_dirs.size()));
  }
  if (a.out_dir.empty()) throw std::invalid_argument("render --compare: give --out DIR");
  if (a.no_video && !a.frames) {
    throw std::invalid_argument("--no-video without --frames: nothing to render");
  }
}

}  // namespace

int commandRenderCompare(const RenderCompareArgs& a) {
  checkArgs(a);
  const auto n = a.run_dirs.size();
  // Every input is read and checked before anything is created (errors: exit 2).
  std::vector<std::unique_ptr<FlightLog>> logs;
  std::vector<RunIdentity> ids;
  for (const std::string& dir : a.run_dirs) {
    checkRunFolder(dir);
    logs.push_back(std::make_unique<FlightLog>(dir));
    ids.push_back(readComparedRun(dir).identity);
  }
  const std::vector<std::string> labels = runLabels(ids);
  VideoOptions video = a.video;
  video.fps = resolveFps(FrameClock{logs.front()->logRate_hz(), "log rows", "log rate"}, video.fps);
  const std::string video_path =
      a.no_video ? "" : (video.video_path.empty() ? a.out_dir + "/compare.mp4" : video.video_path);
  const std::string frames_dir = a.frames ? a.out_dir + "/frames" : "";
  // Each run is sampled at its row nearest the frame time: any rate is on the compare's own
  // clock, so the period rule is checked against a clock of the frame rate itself.
  validateVideoOptions(FrameClock{video.fps, "frames", "frame rate"}, video, !video_path.empty());
  (void)compareLayout(static_cast<int>(n), video.width_px, video.height_px);
  double end_s = 0.0;
  std::vector<ComparePane> panes = readPanes(logs, labels, video.fps, end_s);
  const auto frames = static_cast<std::int64_t>(panes.front().sample_of_frame.size());

  fs::create_directories(a.out_dir);
  if (!video_path.empty() && !fs::path(video_path).parent_path().empty()) {
    fs::create_directories(fs::path(video_path).parent_path());
  }
  removeOldFrames(frames_dir);
  CompareRecorder recorder(renderConfigFor(video, video_path, frames_dir), std::move(panes));
  const PixelRect& view = recorder.layout().views.front();
  std::cerr << "compare " << n << " runs (" << end_s << " s, " << frames
            << " frames): " << video.width_px << "x" << video.height_px << ", " << video.fps
            << " fps, panes " << view.w << "x" << view.h << ", camera " << video.camera << ", aa "
            << video.antialias << ", GL " << recorder.backendName() << " ("
            << recorder.contextDescription() << ")\n";
  for (std::size_t i = 0; i < n; ++i) {
    std::cerr << "  " << i + 1 << ": " << labels[i] << " (" << a.run_dirs[i] << ")\n";
  }
  ProgressBar progress("render", frames);
  const bool complete = recorder.render([&](int done) { progress.update(done); }, &stopRequested());
  recorder.finish();
  progress.update(recorder.framesWritten());
  progress.finish();
  printRenderOutputs(video_path, frames_dir, recorder.framesWritten());
  return complete ? exit_code::kOk : exit_code::kInterrupted;
}

}  // namespace slungsim::cli
