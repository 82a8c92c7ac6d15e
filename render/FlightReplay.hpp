#pragma once
// Renders a finished run from its log (FlightLog) through the same FlightRecorder as a live
// render: frame k is the telemetry row nearest k / fps (render/FrameTimes.hpp), the last frame
// the last row. A log at the physics rate gives the ticks, hence the frames, of a live render at
// the same fps; a coarser log the row nearest each frame time (within half a log period).

#include <atomic>
#include <cstdint>
#include <functional>

#include "render/FlightLog.hpp"
#include "render/FlightRecorder.hpp"

namespace slungsim {

/// Frames a replay of `rows` rows logged at `log_rate_hz` gives at `fps` (<= the log rate).
std::int64_t replayFrameCount(std::int64_t rows, double log_rate_hz, double fps);

/// Feeds the selected rows of `log` to `recorder` (not finished here). Calls progress(frames so
/// far) after each frame; stops early, returning false, once `stop` is set. Rows whose time does
/// not advance are skipped, as the live recorder skips a repeated final sample.
bool replayFlight(const FlightLog& log, double fps, FlightRecorder& recorder,
                  const std::function<void(int)>& progress = {},
                  const std::atomic<bool>* stop = nullptr);

}  // namespace slungsim
