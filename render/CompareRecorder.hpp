#pragma once
// `slungsim render --compare`: 2–4 finished runs in one video on one time base
// (render/CompareLayout.hpp: the grid and the frame times). Each pane is its run rendered by its
// own FlightRecorder at the pane's size — the replay path of `render --from`, camera, HUD and all
// — whose frames come back through FlightRecorder::FrameSink and are pasted into one canvas; a
// label strip above each pane names its run, and a bar across the bottom shows the time and each
// run's α. A pane whose row does not change from one frame to the next (its run has ended, or is
// logged more slowly than the video's rate) is not rendered again: it holds its last picture.
// The canvas is encoded (VideoEncoder: FILE.tmp, renamed by finish()) and/or written as PNG
// frames on a worker thread while the next frame renders.
//
// Memory: the rows the frames show are held as samples (one per frame and pane at most, ~1 kB
// each: 0.2 MB for two 8 s runs at 25 fps, 45 MB per pane for 30 min), not the whole log.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/CompareLayout.hpp"
#include "render/FlightLog.hpp"
#include "render/RenderConfig.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

/// One run of a comparison: what its pane draws.
struct ComparePane {
  SceneInfo scene;
  std::string label;
  std::vector<SimSample> samples;             ///< the rows the frames show, in row order
  std::vector<std::int64_t> sample_of_frame;  ///< per frame: the index into `samples`
  double end_s = 0.0;                         ///< time of the run's last (finite) row
};

/// The times of a log's rows (one streaming pass).
std::vector<double> rowTimes(const FlightLog& log);

/// The pane of `log` for `frames` frames at `fps` (rows by nearestRows), from its row times; a
/// second streaming pass keeps only the rows shown.
ComparePane comparePane(const FlightLog& log, const std::vector<double>& row_times,
                        std::string label, double fps, std::int64_t frames);

class CompareRecorder {
 public:
  /// `config`: the whole frame (size, fps, video_path, frames_dir) and every pane's camera, aa,
  /// HUD, GL back end and ghost. Every pane must have the same frame count. Throws
  /// std::invalid_argument (a bad layout or config) before any file is created.
  CompareRecorder(const RenderConfig& config, std::vector<ComparePane> panes);
  ~CompareRecorder();  ///< without finish(): the video's temporary file is deleted
  CompareRecorder(const CompareRecorder&) = delete;
  CompareRecorder& operator=(const CompareRecorder&) = delete;

  /// Renders every frame, calling progress(frames so far); returns false, having stopped,
  /// once `stop` is set.
  bool render(const std::function<void(int)>& progress = {},
              const std::atomic<bool>* stop = nullptr);
  /// Waits for the writer, finishes the MP4 (renamed into place). Idempotent.
  void finish();
  std::int64_t frames() const;
  int framesWritten() const;
  const CompareLayout& layout() const;
  /// The GL back end and context of the panes ("egl", "4.5 (Core Profile) Mesa ...").
  std::string backendName() const;
  std::string contextDescription() const;

  /// The bottom bar's text at frame k: "t 1.20 s   1 α +3.4°   2 α -0.5° (ended)".
  std::string hudLine(std::int64_t frame) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
