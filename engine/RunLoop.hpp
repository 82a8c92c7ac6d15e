#pragma once
// The outer loop shared by Simulation and TeamSimulation: step until the run ends, or until the
// stop flag is seen (then interrupt()); returns the wall time it took [s].

#include <atomic>
#include <chrono>

namespace slungsim {

template <class Loop>
double stepUntilDone_s(Loop& loop, const std::atomic<bool>* stop_requested) {
  const auto start = std::chrono::steady_clock::now();
  while (loop.step()) {
    if (stop_requested != nullptr && stop_requested->load(std::memory_order_relaxed)) {
      loop.interrupt();
      break;
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace slungsim
