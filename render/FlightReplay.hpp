#pragma once
// Renders a finished run from its log (FlightLog) through the same FlightRecorder as a live
// render, so a replay at the log rate gives the frames a live render at that rate gives: one
// frame every `stride_rows` telemetry rows from the first, plus the last row (a live render adds
// the final state the same way).

#include <atomic>
#include <cstdint>
#include <functional>

#include "render/FlightLog.hpp"
#include "render/FlightRecorder.hpp"

namespace slungsim {

/// Frames a replay of `rows` rows every `stride_rows` gives (rows 0, s, 2s, ..., and the last).
std::int64_t replayFrameCount(std::int64_t rows, int stride_rows);

/// Feeds the selected rows of `log` to `recorder` (not finished here). Calls progress(frames so
/// far) after each frame; stops early, returning false, once `stop` is set. Rows whose time does
/// not advance are skipped, as the live recorder skips a repeated final sample.
bool replayFlight(const FlightLog& log, int stride_rows, FlightRecorder& recorder,
                  const std::function<void(int)>& progress = {},
                  const std::atomic<bool>* stop = nullptr);

}  // namespace slungsim
