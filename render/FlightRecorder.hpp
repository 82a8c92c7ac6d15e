#pragma once
// Renders a run: one frame per addSample() (the simulation calls it at the physics tick nearest
// each frame time k / fps), written as PNG and/or encoded to H.264 MP4 on a worker thread while
// the next frame renders. A frame is rendered once the frames CameraRig::kLookAhead_s after it
// have been added (the cameras frame that window), the rest in finish(). Keeps the trail and the
// blade angles itself; the cameras' smoothing depends only on the sample sequence, so the same
// run gives the same frames, live or replayed.
//
//   FlightRecorder rec(config, scene);
//   for each render tick: rec.addSample(sample);
//   rec.finish();  // flushes; the MP4 appears under its final name only now

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/Camera.hpp"
#include "render/Image.hpp"
#include "render/RenderConfig.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

class FlightRecorder {
 public:
  /// Receives every finished frame on the worker thread, after the PNG and the encoder (its
  /// index counts from 0): how `render --compare` (render/CompareRecorder.hpp) collects panes.
  using FrameSink = std::function<void(const Image& frame, int frame_index)>;

  /// Validates the config (throws std::invalid_argument naming the field) and creates the
  /// context, renderer, HUD, encoder and frames directory; `sink` (optional) gets each frame.
  FlightRecorder(const RenderConfig& config, const SceneInfo& scene, FrameSink sink = {});
  /// Without finish(): stops the worker and deletes the temporary video file.
  ~FlightRecorder();
  FlightRecorder(const FlightRecorder&) = delete;
  FlightRecorder& operator=(const FlightRecorder&) = delete;

  /// Adds this sample's frame; renders (and queues for PNG writing / encoding) every frame whose
  /// look-ahead window is now complete.
  void addSample(const SimSample& sample);
  /// Renders the frames still waiting for their window, waits for the worker, flushes the encoder,
  /// writes the MP4 trailer and renames FILE.tmp to FILE. Idempotent. Rethrows any error from the
  /// worker.
  void finish();
  /// Frames fully written (PNG and/or encoded); equals the number of samples after finish().
  int framesWritten() const;
  int framesRendered() const;
  /// Camera of the last rendered frame (throws std::logic_error before the first).
  const Camera& lastCamera() const;
  /// Triangles submitted for the last frame.
  long lastTriangleCount() const;
  /// GL version / renderer string of the context.
  std::string contextDescription() const;
  /// The GL back end in use: "egl" or "osmesa" (RenderConfig::gl = auto picks one).
  const char* backendName() const;
  /// With gl = auto on OSMesa: why EGL was not used; otherwise empty.
  const std::string& fallbackReason() const;

  /// Blade rotation drawn per radian of real rotor rotation: real rotors turn ~1000 rad/s,
  /// which would alias at video rates; drawn blades turn at this fraction, signed and
  /// proportional to rotor speed.
  static constexpr double kBladeSpinRatio = 0.02;

 private:
  void renderReady();
  void renderFrame(const SimSample& sample, std::span<const SimSample> ahead);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
