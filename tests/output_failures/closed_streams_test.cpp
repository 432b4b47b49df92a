// Standard streams that fail or are closed through the executable: a message to a full
// stderr keeps the status, closed stdout and stderr end without an abort.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Closed and failing standard streams

// A failed write to standard error is ignored: the status is what it would have been.
TEST(ClosedStreams, MessageToFullStderrKeepsTheStatus) {
  EXPECT_EQ(run_shell("tmbs lengths --pose abc 2>/dev/full").status, 2);
  const int simulate_status = run_shell("tmbs simulate >/dev/null").status;
  EXPECT_EQ(run_shell("tmbs simulate 2>/dev/full >/dev/null").status, simulate_status);
  EXPECT_EQ(run_shell("tmbs pose --lengths 10,10,10,10,10,10 2>/dev/full").status, 1);
}

// With standard output and standard error closed: no abort, status 2 (the output is lost).
TEST(ClosedStreams, ClosedStdoutAndStderr) {
  EXPECT_EQ(run_shell(std::string("tmbs lengths --pose ") + kNeutral + " >&- 2>&-").status, 2);
  EXPECT_EQ(run_shell("tmbs hold >&- 2>&-").status, 2);
}

}  // namespace
