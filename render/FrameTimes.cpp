#include "render/FrameTimes.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {
void checkRate(double rate_hz, double fps) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("frame times: the step rate must be > 0, got " +
                                std::to_string(rate_hz));
  }
  // rate / fps must stay far inside the int64 steps (llround of a huge or infinite k rate / fps
  // is undefined): at most 1e9 steps per frame.
  if (!(fps > 0.0 && fps <= rate_hz && rate_hz / fps <= 1e9)) {
    throw std::invalid_argument("frame times: fps must be in [rate / 1e9, " +
                                std::to_string(rate_hz) + "], got " + std::to_string(fps));
  }
}
}  // namespace

std::int64_t frameStep(std::int64_t k, double rate_hz, double fps) {
  checkRate(rate_hz, fps);
  return std::llround(static_cast<double>(k) * rate_hz / fps);
}

std::int64_t frameCount(std::int64_t last_step, double rate_hz, double fps) {
  checkRate(rate_hz, fps);
  if (last_step < 0) return 0;
  // Start from the real-valued answer and correct the rounding either way.
  auto k = static_cast<std::int64_t>(std::floor(static_cast<double>(last_step) * fps / rate_hz));
  while (frameStep(k, rate_hz, fps) < last_step) ++k;
  while (k > 0 && frameStep(k - 1, rate_hz, fps) >= last_step) --k;
  return k + 1;
}

}  // namespace slungsim
