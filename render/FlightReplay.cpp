#include "render/FlightReplay.hpp"

#include <stdexcept>

namespace slungsim {

std::int64_t replayFrameCount(std::int64_t rows, int stride_rows) {
  if (stride_rows < 1) throw std::invalid_argument("replay stride_rows must be >= 1");
  if (rows <= 0) return 0;
  const std::int64_t on_grid = (rows + stride_rows - 1) / stride_rows;
  return on_grid + ((rows - 1) % stride_rows != 0 ? 1 : 0);
}

bool replayFlight(const FlightLog& log, int stride_rows, FlightRecorder& recorder,
                  const std::function<void(int)>& progress, const std::atomic<bool>* stop) {
  if (stride_rows < 1) throw std::invalid_argument("replay stride_rows must be >= 1");
  const std::int64_t last = log.rows() - 1;
  bool any = false, interrupted = false;
  double last_t_s = 0.0;
  log.forEachSample([&](std::int64_t i, const SimSample& s) {
    if (stop && stop->load()) {
      interrupted = true;
      return false;
    }
    if (i % stride_rows != 0 && i != last) return true;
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
