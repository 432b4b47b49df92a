// tmbs servo at a terminal: a run that lasts more than 2 s shows the progress line that
// simulate shows ("tmbs servo: t = ... s of ... s, ... steps, ... rows"), rewritten in place
// on stderr (the terminal) while its rows are written.

#include <gtest/gtest.h>

#include <string>

#include "pty_session.hpp"

namespace tmbs::testing {
namespace {

// A run of 2,000 simulated seconds (2,001 rows, several seconds of work) at an 80 x 40
// terminal: the progress line appears after its first 2 s. Without RunProgress in servo
// (src/cli/commands/servo.cpp) no such line ever appears and the wait times out.
TEST(ServoAtTerminal, ALongRunShowsItsProgressLine) {
  PtySession session(
      {"servo", "--sine", "Z,0.5,2", "--end-time", "2000", "--interval", "1", "-f", "csv"}, 80, 40);
  ASSERT_TRUE(session.started());
  // 60 s: the run's rows are written as they come, the line shown from 2 s on (a loaded
  // machine may be several times slower than an idle one).
  EXPECT_TRUE(session.wait_for("tmbs servo: t = ", 0, 60.0)) << session.text();
  const std::string shown = session.transcript();
  const std::size_t at = shown.find("tmbs servo: t = ");
  ASSERT_NE(at, std::string::npos);
  // Rewritten in place: it begins with a carriage return and names the end time.
  EXPECT_EQ(shown[at - 1], '\r');
  EXPECT_NE(shown.find(" s of 2000 s, ", at), std::string::npos) << shown.substr(at, 80);
  // Rows were written before it, to the same terminal (flushed as they come).
  EXPECT_NE(shown.find("T [s]"), std::string::npos);
}

}  // namespace
}  // namespace tmbs::testing
