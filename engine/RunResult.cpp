#include "engine/RunResult.hpp"

#include <stdexcept>
#include <string>

namespace slungsim {

std::string_view toString(RunStatus status) {
  switch (status) {
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Diverged:
      return "diverged";
    case RunStatus::RodLimitHit:
      return "rod_limit_hit";
    case RunStatus::Interrupted:
      return "interrupted";
    case RunStatus::ControllerError:
      return "controller_error";
    case RunStatus::Crashed:
      return "crashed";
  }
  return "unknown";
}

RunStatus runStatusFromString(std::string_view text) {
  for (RunStatus s : {RunStatus::Completed, RunStatus::Diverged, RunStatus::RodLimitHit,
                      RunStatus::Interrupted, RunStatus::ControllerError, RunStatus::Crashed}) {
    if (toString(s) == text) return s;
  }
  throw std::invalid_argument("unknown run status '" + std::string(text) + "'");
}

}  // namespace slungsim
