#pragma once
// `slungsim render --compare RUN_DIR RUN_DIR... --out DIR`: 2–4 finished runs side by side in
// one video (render/CompareRecorder.hpp), each pane labelled as `slungsim compare` labels the run
// (studies/RunComparison.hpp: runLabels).

#include <string>
#include <vector>

#include "VideoOptions.hpp"

namespace slungsim::cli {

struct RenderCompareArgs {
  std::vector<std::string> run_dirs;
  std::string out_dir;  ///< required
  VideoOptions video;   ///< video_path empty = OUT/compare.mp4
  bool frames = false;
  bool no_video = false;
};

int commandRenderCompare(const RenderCompareArgs& args);

}  // namespace slungsim::cli
