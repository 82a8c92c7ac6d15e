#pragma once
// Video of a scenario's run, shared by `slungsim render`, `slungsim run --video` and the benches:
// the options and their rules, the render period (a whole number of physics ticks) and a
// recording that plugs into RunOptions as an observer and finishes the MP4 afterwards. The CLI11
// flags that fill VideoOptions are bin/VideoOptions.hpp's.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/RunResult.hpp"
#include "engine/Simulation.hpp"
#include "render/RenderConfig.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim {
class FlightRecorder;
class ProgressBar;
}  // namespace slungsim

namespace slungsim {

struct VideoOptions {
  std::string video_path;  ///< --video; empty = none (render: DIR/flight.mp4)
  int width_px = 1280;
  int height_px = 720;
  double fps = 0.0;  ///< 0 = auto: the whole fps nearest 30 that divides the physics rate
  std::string camera = "chase";
  std::string antialias = "fxaa";  ///< none | fxaa | msaa (4x)
  std::string preset = "superfast";
  bool hud = true;
  std::string gl;  ///< --gl auto | egl | osmesa; empty = $SLUNGSIM_GL, else auto
  bool ghost = false;
};

/// --width and --height bounds [px].
constexpr int kMinVideoSize_px = 16;
constexpr int kMaxVideoSize_px = 8192;
/// The cameras `--camera` and the modes `--aa` accept.
const std::vector<std::string>& videoCameras();
const std::vector<std::string>& videoAntialiasModes();

/// The libx264 presets `--x264-preset` accepts, fastest first.
const std::vector<std::string>& x264Presets();

/// Checks every option against its rule before anything is created or simulated: --width and
/// --height in 16..8192 (even when a video is written), --fps finite, 0 (auto) or in [0.001, 1000]
/// and at most the physics rate (any value: frames are taken at the tick nearest each frame
/// time, render/FrameTimes.hpp), --camera / --aa / --x264-preset from their lists, --gl (or
/// $SLUNGSIM_GL) auto | egl | osmesa. Throws std::invalid_argument naming the option, the rule
/// and the value (exit 2).
void validateVideoOptions(const Scenario& scenario, const VideoOptions& opts, bool writes_video);

/// A frame clock: frames are taken from steps of a base rate (the physics rate when simulating,
/// the telemetry log rate when replaying), named in messages as `steps` ("physics ticks", "log
/// rows") and `rate` ("physics rate", "log rate").
struct FrameClock {
  double rate_hz;
  const char* steps;
  const char* rate;
};
FrameClock physicsClock(const Scenario& scenario);
/// The checks of validateVideoOptions against any frame clock.
void validateVideoOptions(const FrameClock& clock, const VideoOptions& opts, bool writes_video);
double resolveFps(const FrameClock& clock, double fps);
/// The period of the observer that picks the frames: rate / fps when that is a whole number of
/// steps (the observer then sees only frame ticks), else 1. Throws std::invalid_argument naming
/// --fps unless 0.001 <= fps <= min(rate, 1000).
int observerPeriod(const FrameClock& clock, double fps);

/// The GL back end: --gl if given, else $SLUNGSIM_GL if set and not empty, else auto. Throws
/// std::invalid_argument naming --gl or SLUNGSIM_GL and the bad value.
std::string resolveGlBackend(const VideoOptions& opts);

/// The frame rate to use: `fps`, or for 0 the whole number of frames per second nearest 30
/// whose period is a whole number of physics ticks (1000 Hz: 25 fps; 960 or 1200 Hz: 30 fps):
/// a replay of the 100 Hz log then takes exactly the live frames' ticks.
double resolveFps(const Scenario& scenario, double fps);

/// observerPeriod on the physics clock.
int observerPeriodTicks(const Scenario& scenario, double fps);

/// Frames a complete run gives (render/FrameTimes.hpp frameCount of the last tick): one per
/// 1 / fps from t = 0, the last one the final state.
std::int64_t expectedFrames(const Scenario& scenario, double fps);

/// The RenderConfig for these options (video_path / frames_dir as given).
RenderConfig renderConfigFor(const VideoOptions& opts, const std::string& video_path,
                             const std::string& frames_dir);

/// One video recording of one run: an observer for RunOptions::observers, a progress bar on
/// stderr (quiet when not a terminal) and finish() after the run. An interrupted or failed run
/// still finishes a valid MP4 with the frames so far; if finish() is never called (an exception),
/// nothing is left under the final name.
class VideoRecording {
 public:
  VideoRecording(const Scenario& scenario, const VideoOptions& opts, std::string video_path,
                 std::string frames_dir);
  ~VideoRecording();
  VideoRecording(const VideoRecording&) = delete;
  VideoRecording& operator=(const VideoRecording&) = delete;

  /// {period_ticks, callback} for RunOptions::observers (the callback refers to *this).
  std::pair<int, Simulation::Observer> observer();
  /// Flushes and renames the MP4; prints "wrote ..." to stderr. Returns frames written.
  int finish();
  int periodTicks() const { return period_ticks_; }
  /// Physics ticks per frame, rate / fps (not necessarily whole).
  double ticksPerFrame() const { return rate_hz_ / fps_; }
  double fps() const { return fps_; }
  /// "egl (4.5 (Core Profile) Mesa ...)" or "osmesa (...; EGL: why not)".
  std::string glDescription() const;

 private:
  void addFrame(const SimSample& s);

  double fps_;
  double rate_hz_;
  int period_ticks_;
  int width_px_, height_px_;
  std::int64_t expected_frames_;
  double last_t_s_ = -1.0;
  std::int64_t next_frame_ = 0, next_tick_ = 0;  // frame k = next_frame_ is at tick next_tick_
  SimSample final_;                              // the last sample between frame ticks
  bool has_final_ = false;
  std::string video_path_, frames_dir_;
  std::unique_ptr<FlightRecorder> recorder_;
  std::unique_ptr<ProgressBar> progress_;
};

}  // namespace slungsim
