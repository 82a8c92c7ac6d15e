#pragma once
// The CLI's exit codes (documented in the README).
#include "engine/RunResult.hpp"

namespace slungsim::exit_code {
constexpr int kOk = 0;
constexpr int kInternalError = 1;    ///< I/O failure or a bug
constexpr int kBadInput = 2;         ///< usage error, bad scenario file, bad --set
constexpr int kDiverged = 3;         ///< NaN/Inf or state out of bounds; telemetry kept
constexpr int kRodLimitHit = 4;      ///< rod hit its stop with payload.alpha_limit.fatal = true
constexpr int kControllerError = 5;  ///< the controller threw; telemetry up to then is written
constexpr int kCrashed = 6;          ///< an impact faster than its limit (engine/Impacts.hpp)
constexpr int kInterrupted = 130;    ///< SIGINT/SIGTERM; telemetry up to then is written
}  // namespace slungsim::exit_code

namespace slungsim {
/// The exit code of a finished run.
inline int exitCodeFor(RunStatus status) {
  switch (status) {
    case RunStatus::Completed:
      return exit_code::kOk;
    case RunStatus::Diverged:
      return exit_code::kDiverged;
    case RunStatus::RodLimitHit:
      return exit_code::kRodLimitHit;
    case RunStatus::Interrupted:
      return exit_code::kInterrupted;
    case RunStatus::ControllerError:
      return exit_code::kControllerError;
    case RunStatus::Crashed:
      return exit_code::kCrashed;
  }
  return exit_code::kInternalError;
}
}  // namespace slungsim
