#include "engine/RunResult.hpp"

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
  }
  return "unknown";
}

}  // namespace slungsim
