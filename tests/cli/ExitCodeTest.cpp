// The run statuses' exit codes are the README's table ("Exit codes"): 0 completed, 3 diverged,
// 4 rod_limit_hit, 5 controller_error, 6 crashed, 130 interrupted. The CLI tests provoke 0, 2,
// 3, 4 and 130 through the binary; no built-in controller throws from its update (their gains
// are validated at load and non-finite input gives the fail-safe command), so no scenario reaches
// 5 from the command line: the engine's ControllerError is tested with a throwing law
// (SimState.AControllerThatThrows...) and the Python controller (python/tests), and its code
// here.

#include "bin/ExitCodes.hpp"

#include <gtest/gtest.h>

namespace slungsim {
namespace {

TEST(ExitCodes, EveryRunStatusHasTheReadmesCode) {
  EXPECT_EQ(exitCodeFor(RunStatus::Completed), 0);
  EXPECT_EQ(exitCodeFor(RunStatus::Diverged), 3);
  EXPECT_EQ(exitCodeFor(RunStatus::RodLimitHit), 4);
  EXPECT_EQ(exitCodeFor(RunStatus::ControllerError), 5);
  EXPECT_EQ(exitCodeFor(RunStatus::Crashed), 6);
  EXPECT_EQ(exitCodeFor(RunStatus::Interrupted), 130);
}

}  // namespace
}  // namespace slungsim
