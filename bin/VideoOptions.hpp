#pragma once
// The CLI11 flags of `slungsim render` and `slungsim run --video`. What they fill (VideoOptions,
// its rules, the recording) is library code: render/scenario/VideoRecording.hpp.

#include <CLI/CLI.hpp>

#include "render/scenario/VideoRecording.hpp"

namespace slungsim::cli {

/// Adds --width --height --fps --camera --aa --x264-preset --no-hud --gl --ghost (and --video
/// when `with_video`) to `cmd`, bound to `opts`.
void addVideoOptions(CLI::App& cmd, VideoOptions& opts, bool with_video);
/// Tells on stderr what a render wrote: the video (if any) and the PNG frames (if any).
void printRenderOutputs(const std::string& video_path, const std::string& frames_dir,
                        int frames_written);

}  // namespace slungsim::cli
