#pragma once
// `slungsim render --from RUN_DIR`: renders a finished run from its telemetry.csv and
// summary.json alone, no physics (render/FlightLog.hpp, render/FlightReplay.hpp).

#include <string>
#include <vector>

#include "VideoOptions.hpp"

namespace slungsim::cli {

struct ReplayArgs {
  std::string run_dir;
  std::string out_dir;  ///< empty = run_dir
  VideoOptions video;
  bool frames = false;
  bool no_video = false;
};

int commandReplay(const ReplayArgs& args);

/// Removes the frame_*.png files of an earlier (longer) render in `frames_dir`, which would
/// otherwise trail this one's; nothing else the folder may hold.
void removeOldFrames(const std::string& frames_dir);

}  // namespace slungsim::cli
