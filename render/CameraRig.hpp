#pragma once
// Turns the frames' samples into a Camera for each frame (render/CameraFraming.hpp does the
// geometry). Every mode frames a sphere around the vehicle(s) and the whole payload (rod, chain
// links, a slack cable's curve, the load) over the frame and the frames of the next
// kLookAhead_s, smoothed over simulated time (deterministic: it depends only on the samples
// given), never smaller than the frame's own bodies and never so large that the vehicle is drawn
// under kMinVehicleFraction of the image height. Modes differ in where they look from:
//   chase      behind and to the right of the vehicle, following its (smoothed) yaw
//   side       the paper's planar view: looks along +y at the x-z plane, x to the right, z up
//   side-ortho the same with an orthographic projection, at least RenderConfig::ortho_height_m
//   fixed      a fixed direction (from -y, a little -x, above); it frames the reference positions
//              of the window (the ghost) too when they fit within the size limit
// The look-ahead is why frames come out kLookAhead_s of simulated time after their sample:
// LookAheadQueue holds them until their window has arrived (a replay and a live render both go
// through it in FlightRecorder, so they frame the same).

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/Camera.hpp"
#include "render/CameraFraming.hpp"
#include "render/RenderConfig.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

enum class CameraMode { Chase, Side, SideOrtho, Fixed };

/// "chase" | "side" | "side-ortho" | "fixed"; throws std::invalid_argument naming the options.
CameraMode parseCameraMode(const std::string& name);
const char* cameraModeName(CameraMode mode);

class CameraRig {
 public:
  /// Simulated time after a frame whose bodies it frames too.
  static constexpr double kLookAhead_s = 0.6;
  /// Time constant of the framed sphere's centre (the radius: CameraFraming.hpp smoothSphere).
  /// Half the look-ahead: at a constant velocity v the window's centre leads the vehicle by
  /// v L / 2 and the filter lags by v tau, so the vehicle stays centred.
  static constexpr double kSmoothing_s = 0.5 * kLookAhead_s;

  CameraRig(const RenderConfig& config, const SceneInfo& scene);
  /// Advances the smoothing to now.t_s and returns the camera for this frame; `ahead` are the
  /// frames after it up to kLookAhead_s later (fewer at the end of a run).
  Camera update(const SimSample& now, std::span<const SimSample> ahead = {});
  CameraMode mode() const { return mode_; }
  /// The sphere the last camera framed.
  const Ball& framedSphere() const { return sphere_; }
  const FramingLens& lens() const { return lens_; }

 private:
  Camera makeCamera(const CameraPose& pose) const;
  Eigen::Vector3d viewDirection(const SimSample& now, double dt_s);

  CameraMode mode_;
  SceneInfo scene_;
  FramingLens lens_;
  double mass_radius_m_;
  bool initialised_ = false;
  double last_t_s_ = 0.0;
  double yaw_rad_ = 0.0;
  Ball sphere_;
  std::vector<Ball> balls_, context_;  // scratch
};

/// Frames wait here until the frames kLookAhead_s after them have arrived (or the run ended):
///   queue.push(sample); while (queue.ready()) { rig.update(queue.front(), queue.ahead());
///   queue.pop(); }   ... and at the end queue.close() and the same loop.
class LookAheadQueue {
 public:
  explicit LookAheadQueue(double look_ahead_s = CameraRig::kLookAhead_s);
  /// Queues a frame (times increasing; a sample not after the last one is ignored).
  void push(const SimSample& sample);
  /// No more frames: every queued frame is ready.
  void close() { closed_ = true; }
  bool ready() const;
  bool empty() const { return head_ == frames_.size(); }
  const SimSample& front() const { return frames_[head_]; }
  /// The frames after front() up to look_ahead_s later.
  std::span<const SimSample> ahead() const;
  void pop();

 private:
  double look_ahead_s_;
  bool closed_ = false;
  std::vector<SimSample> frames_;
  std::size_t head_ = 0;
};

}  // namespace slungsim
