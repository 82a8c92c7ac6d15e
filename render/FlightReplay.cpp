#include "render/FlightReplay.hpp"

#include "render/FrameTimes.hpp"

namespace slungsim {

std::int64_t replayFrameCount(std::int64_t rows, double log_rate_hz, double fps) {
  return frameCount(rows - 1, log_rate_hz, fps);
}

bool replayFlight(const FlightLog& log, double fps, FlightRecorder& recorder,
                  const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  const double rate_hz = log.logRate_hz();
  const std::int64_t last = log.rows() - 1;
  std::int64_t k = 0, next = frameStep(0, rate_hz, fps);
  bool any = false, interrupted = false;
  double last_t_s = 0.0;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    if (stop && stop->load()) {
      interrupted = true;
      return false;
    }
    if (i != next && i != last) return true;
    while (next <= i) next = frameStep(++k, rate_hz, fps);
    if (any && !(s.t_s > last_t_s)) return true;
    any = true;
    last_t_s = s.t_s;
    recorder.addSample(s);
    if (progress) progress(recorder.framesRendered());
    return true;
  });
  return !interrupted;
}

}  // namespace slungsim
