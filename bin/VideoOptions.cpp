#include "VideoOptions.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace slungsim::cli {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " | ") + n;
  return out;
}

}  // namespace

void addVideoOptions(CLI::App& cmd, VideoOptions& opts, bool with_video) {
  CLI::Option* video = nullptr;
  if (with_video) {
    video =
        cmd.add_option("--video", opts.video_path, "write an H.264 MP4 of the flight to this file");
  }
  std::vector<CLI::Option*> options;
  options.push_back(cmd.add_option("--width", opts.width_px, "video width [px] (even, 16..8192)")
                        ->check(CLI::Range(kMinVideoSize_px, kMaxVideoSize_px))
                        ->capture_default_str());
  options.push_back(cmd.add_option("--height", opts.height_px, "video height [px] (even, 16..8192)")
                        ->check(CLI::Range(kMinVideoSize_px, kMaxVideoSize_px))
                        ->capture_default_str());
  options.push_back(cmd.add_option(
      "--fps", opts.fps,
      "frames per simulated second, any value up to the physics rate (with --from: the log "
      "rate) and 1000; each frame is the tick nearest its time k/fps, the video a constant "
      "fps. Default: the whole rate nearest 30 that divides the rate (1000 Hz: 25)"));
  options.push_back(cmd.add_option("--camera", opts.camera, joined(videoCameras()))
                        ->check(CLI::IsMember(videoCameras()))
                        ->capture_default_str());
  options.push_back(cmd.add_option("--aa", opts.antialias, "antialiasing: none | fxaa | msaa (4x)")
                        ->check(CLI::IsMember(videoAntialiasModes()))
                        ->capture_default_str());
  options.push_back(
      cmd.add_option("--x264-preset", opts.preset, "libx264 preset: " + joined(x264Presets()))
          ->check(CLI::IsMember(x264Presets()))
          ->capture_default_str());
  // A callback flag: "!--no-hud" bound to `hud` would print its default as "--no-hud{false}".
  options.push_back(cmd.add_flag_callback(
      "--no-hud", [&opts] { opts.hud = false; }, "no text overlay"));
  options.push_back(cmd.add_option("--gl", opts.gl,
                                   "GL back end: auto (surfaceless EGL if it works, else OSMesa) | "
                                   "egl | osmesa. Default: $SLUNGSIM_GL, else auto"));
  options.push_back(
      cmd.add_flag("--ghost", opts.ghost, "draw a translucent vehicle at the reference position"));
  // On `run`, video settings without --video would be silently ignored: make that a usage error.
  if (video != nullptr) {
    for (CLI::Option* option : options) option->needs(video);
  }
}

void printRenderOutputs(const std::string& video_path, const std::string& frames_dir,
                        int frames_written) {
  if (!video_path.empty()) {
    std::cerr << "wrote " << video_path << " (" << frames_written << " frames)\n";
  }
  if (!frames_dir.empty()) {
    std::cerr << "wrote " << frames_written << " PNG frames to " << frames_dir << "/\n";
  }
}

}  // namespace slungsim::cli
