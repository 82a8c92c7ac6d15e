#pragma once
// When frames are taken, at any frame rate: frame k shows the step (physics tick when simulating,
// telemetry row when replaying) nearest its time k / fps, the last frame the run's final state.
// The video gets one frame per 1 / fps whatever the steps (constant frame rate, time base 1 / fps:
// render/VideoEncoder), so a frame's state is within half a step of its timestamp. A live render
// and a replay of a log at the physics rate take the same ticks, hence the same frames.

#include <cstdint>

namespace slungsim {

/// The step nearest frame k's time: round(k * rate_hz / fps) (halves away from zero; exact when
/// fps divides the rate: k * period). Throws std::invalid_argument unless rate_hz / 1e9 <= fps
/// <= rate_hz.
std::int64_t frameStep(std::int64_t k, double rate_hz, double fps);

/// Frames of a run whose final state is step `last_step` (>= 0): frames 0 .. K with K the first
/// frame whose step reaches last_step (it shows the final state), i.e. K + 1. With fps dividing
/// the rate into periods of P steps: ceil(last_step / P) + 1.
std::int64_t frameCount(std::int64_t last_step, double rate_hz, double fps);

}  // namespace slungsim
