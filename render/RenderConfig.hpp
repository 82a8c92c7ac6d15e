#pragma once
// How a run is rendered: resolution, frame rate, camera, antialiasing and where the output goes.

#include <string>

namespace slungsim {

struct RenderConfig {
  int width_px = 1280;  ///< even (yuv420p needs even dimensions when a video is written)
  int height_px = 720;
  double fps = 30.0;             ///< frames per simulated second (the sim calls addSample at it)
  std::string camera = "chase";  ///< chase | side | side-ortho | fixed
  double fov_deg = 60.0;         ///< vertical field of view of the perspective cameras
  double ortho_height_m = 2.0;   ///< visible height of the side-ortho camera
  bool antialias = true;         ///< FXAA pass (msaa_samples == 0) or MSAA (msaa_samples > 1)
  int msaa_samples = 0;          ///< 0 = FXAA-style post pass when antialias is on
  bool hud = true;               ///< text overlay (time, speed, altitude, alpha, wind, names)
  std::string video_path;        ///< empty = no video; H.264 MP4, yuv420p, faststart
  std::string frames_dir;        ///< empty = no PNGs; frame_000000.png, ...
  std::string video_preset = "superfast";  ///< libx264 preset (README: >= 60 fps with FXAA)
  int video_crf = 20;                      ///< libx264 constant rate factor (0..51)
  int video_threads = 1;                   ///< encoder threads (VideoEncoder::Options::threads)
  int trail_max_points = 2000;             ///< oldest trail points are dropped beyond this
  std::string font_path;                   ///< empty = the built-in DejaVuSans path
  std::string gl = "auto";  ///< GL back end: auto (EGL if possible, else OSMesa) | egl | osmesa
  bool ghost = false;       ///< a translucent vehicle at the reference position
};

}  // namespace slungsim
