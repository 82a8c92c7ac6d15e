#include "render/scenario/VideoRecording.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "render/FlightRecorder.hpp"
#include "render/FrameTimes.hpp"
#include "render/ProgressBar.hpp"
#include "render/RenderContext.hpp"
#include "render/scenario/ScenarioScene.hpp"

namespace slungsim {

namespace {

constexpr int kMinSize_px = kMinVideoSize_px;
constexpr int kMaxSize_px = kMaxVideoSize_px;
constexpr double kMaxFps = 1000.0;
/// One frame per 1000 s of simulated time at the least: below, the frame times are not worth a
/// video (and a frame period in ticks must stay a finite integer: 1e-300 fps would not).
constexpr double kMinFps = 1e-3;

[[noreturn]] void badOption(const std::string& option, const std::string& rule,
                            const std::string& value) {
  throw std::invalid_argument(option + ": expected " + rule + ", got " + value);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " | ") + n;
  return out;
}

void requireMember(const std::string& option, const std::string& value,
                   const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    badOption(option, "one of " + joined(allowed), "'" + value + "'");
  }
}

void requireSize(const std::string& option, int value_px, bool even) {
  if (value_px < kMinSize_px || value_px > kMaxSize_px) {
    badOption(
        option,
        "a size in " + std::to_string(kMinSize_px) + ".." + std::to_string(kMaxSize_px) + " px",
        std::to_string(value_px));
  }
  if (even && value_px % 2 != 0) {
    badOption(option, "an even number of pixels (H.264 yuv420p video)", std::to_string(value_px));
  }
}

}  // namespace

const std::vector<std::string>& videoCameras() {
  static const std::vector<std::string> cameras = {"chase", "side", "side-ortho", "fixed"};
  return cameras;
}

const std::vector<std::string>& videoAntialiasModes() {
  static const std::vector<std::string> modes = {"none", "fxaa", "msaa"};
  return modes;
}

const std::vector<std::string>& x264Presets() {
  static const std::vector<std::string> presets = {"ultrafast", "superfast", "veryfast", "faster",
                                                   "fast",      "medium",    "slow",     "slower",
                                                   "veryslow",  "placebo"};
  return presets;
}

void validateVideoOptions(const Scenario& scenario, const VideoOptions& opts, bool writes_video) {
  validateVideoOptions(physicsClock(scenario), opts, writes_video);
}

void validateVideoOptions(const FrameClock& clock, const VideoOptions& opts, bool writes_video) {
  requireSize("--width", opts.width_px, writes_video);
  requireSize("--height", opts.height_px, writes_video);
  requireMember("--camera", opts.camera, videoCameras());
  requireMember("--aa", opts.antialias, videoAntialiasModes());
  requireMember("--x264-preset", opts.preset, x264Presets());
  (void)resolveGlBackend(opts);
  if (opts.fps != 0.0 && !(opts.fps >= kMinFps && opts.fps <= kMaxFps)) {
    badOption("--fps", "0 (auto) or a number in [0.001, 1000]", numberText(opts.fps));
  }
  (void)observerPeriod(clock, resolveFps(clock, opts.fps));
}

FrameClock physicsClock(const Scenario& scenario) {
  return {scenario.setup.sim.rates.physics_rate_hz, "physics ticks", "physics rate"};
}

std::string resolveGlBackend(const VideoOptions& opts) {
  if (!opts.gl.empty()) return glBackendName(parseGlBackend(opts.gl, "--gl"));
  const char* env = std::getenv("SLUNGSIM_GL");
  if (env && *env) return glBackendName(parseGlBackend(env, "SLUNGSIM_GL"));
  return "auto";
}

double resolveFps(const Scenario& scenario, double fps) {
  return resolveFps(physicsClock(scenario), fps);
}

double resolveFps(const FrameClock& clock, double fps) {
  if (fps != 0.0) return fps;
  const double base_hz = clock.rate_hz;
  double best = 0.0;
  for (int f = 1; f <= 240; ++f) {
    const double ratio = base_hz / f;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) continue;
    if (best == 0.0 || std::abs(f - 30.0) < std::abs(best - 30.0)) best = f;
  }
  if (best == 0.0) {
    throw std::invalid_argument(std::string("--fps: no whole frame rate divides the ") +
                                clock.rate + " " + numberText(base_hz) +
                                " Hz; give --fps explicitly");
  }
  return best;
}

int observerPeriodTicks(const Scenario& scenario, double fps) {
  return observerPeriod(physicsClock(scenario), fps);
}

int observerPeriod(const FrameClock& clock, double fps) {
  const double base_hz = clock.rate_hz;
  if (!(fps >= kMinFps && fps <= kMaxFps)) {
    badOption("--fps", "a number in [0.001, 1000]", numberText(fps));
  }
  if (!(fps <= base_hz)) {
    badOption("--fps",
              std::string("at most the ") + clock.rate + " " + numberText(base_hz) +
                  " Hz (at most one frame per step of " + clock.steps + ")",
              numberText(fps));
  }
  // Frame k is step round(k base / fps) (render/FrameTimes.hpp). When fps divides the rate the
  // frames are every `ratio` steps, else the observer sees every step and picks them.
  const double ratio = base_hz / fps;
  const double whole = std::round(ratio);
  const bool divides = whole <= INT_MAX && std::abs(ratio - whole) <= 1e-9 * ratio;
  return divides ? static_cast<int>(whole) : 1;
}

std::int64_t expectedFrames(const Scenario& scenario, double fps) {
  const auto total = static_cast<std::int64_t>(
      std::llround(scenario.setup.sim.duration_s * scenario.setup.sim.rates.physics_rate_hz));
  return frameCount(total, scenario.setup.sim.rates.physics_rate_hz, fps);
}

RenderConfig renderConfigFor(const VideoOptions& o, const std::string& video_path,
                             const std::string& frames_dir) {
  RenderConfig c;
  c.width_px = o.width_px;
  c.height_px = o.height_px;
  c.fps = o.fps;
  c.camera = o.camera;
  c.antialias = o.antialias != "none";
  c.msaa_samples = o.antialias == "msaa" ? 4 : 0;
  c.hud = o.hud;
  c.video_preset = o.preset;
  c.video_path = video_path;
  c.frames_dir = frames_dir;
  c.gl = resolveGlBackend(o);
  c.ghost = o.ghost;
  return c;
}

VideoRecording::VideoRecording(const Scenario& scenario, const VideoOptions& opts,
                               std::string video_path, std::string frames_dir)
    : fps_(resolveFps(scenario, opts.fps)),
      rate_hz_(scenario.setup.sim.rates.physics_rate_hz),
      period_ticks_(observerPeriodTicks(scenario, fps_)),
      width_px_(opts.width_px),
      height_px_(opts.height_px),
      expected_frames_(expectedFrames(scenario, fps_)),
      video_path_(std::move(video_path)),
      frames_dir_(std::move(frames_dir)) {
  validateVideoOptions(scenario, opts, !video_path_.empty());
  if (!video_path_.empty()) {
    const std::filesystem::path parent = std::filesystem::path(video_path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
  }
  VideoOptions resolved = opts;
  resolved.fps = fps_;
  recorder_ = std::make_unique<FlightRecorder>(renderConfigFor(resolved, video_path_, frames_dir_),
                                               sceneInfoFor(scenario));
  progress_ = std::make_unique<ProgressBar>("render", expected_frames_);
}

VideoRecording::~VideoRecording() = default;

std::string VideoRecording::glDescription() const {
  std::string d = std::string(recorder_->backendName()) + " (" + recorder_->contextDescription();
  if (!recorder_->fallbackReason().empty()) d += "; EGL not used: " + recorder_->fallbackReason();
  return d + ")";
}

std::pair<int, Simulation::Observer> VideoRecording::observer() {
  return {period_ticks_, [this](const SimSample& s) {
            if (s.t_s <= last_t_s_) return;  // a repeated final sample is not a new frame
            if (s.tick < next_tick_) {
              // Between frame ticks: kept in case the run ends here (its final state).
              final_ = s;
              has_final_ = true;
              return;
            }
            has_final_ = false;
            addFrame(s);
            while (next_tick_ <= s.tick) next_tick_ = frameStep(++next_frame_, rate_hz_, fps_);
          }};
}

void VideoRecording::addFrame(const SimSample& s) {
  last_t_s_ = s.t_s;
  recorder_->addSample(s);
  progress_->update(recorder_->framesRendered());
}

int VideoRecording::finish() {
  // A run that ended between two frame ticks: its final state is the last frame.
  if (has_final_ && final_.t_s > last_t_s_) addFrame(final_);
  has_final_ = false;
  recorder_->finish();
  progress_->update(recorder_->framesWritten());
  progress_->finish();
  const int frames = recorder_->framesWritten();
  if (!video_path_.empty()) {
    std::cerr << "wrote " << video_path_ << " (" << frames << " frames, " << width_px_ << "x"
              << height_px_ << ", " << fps_ << " fps = a frame every " << ticksPerFrame()
              << " physics ticks, at the tick nearest each frame time)\n";
  }
  if (!frames_dir_.empty()) {
    std::cerr << "wrote " << frames << " PNG frames to " << frames_dir_ << "/\n";
  }
  return frames;
}

}  // namespace slungsim
