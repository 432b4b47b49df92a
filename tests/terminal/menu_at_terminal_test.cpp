// The menu at a pseudo-terminal of 80 x 40: a bad answer's message comes after the screen that
// asks again (after its 35 blank lines, not before them), so that it is still in sight when
// the next answer is typed, and it has no line number (that is for a script read from a pipe,
// whose transcripts tests/golden keeps as they are).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "pty_session.hpp"
#include "run_tmbs.hpp"

namespace tmbs::testing {
namespace {

constexpr int kRows = 40;

/// The lines printed after `at` in `text`.
long lines_after(const std::string& text, std::size_t at) {
  return std::count(text.begin() + static_cast<long>(at), text.end(), '\n');
}

TEST(MenuAtTerminal, ABadAnswersMessageStaysInSightUntilTheNextAnswer) {
  struct Bad {
    std::string answers;  // the answers typed before the bad one (one a line)
    std::string bad;
    std::string message;  // what the menu says of it
    std::string asked;    // the question asked again, after which the message must come
  };
  const Bad cases[] = {
      {"", "x", "tmbs: expected an integer for the menu choice, got \"x\"", "ENTER 1,2,3,4,5 or 6"},
      {"", "2.5", "tmbs: expected an integer for the menu choice, got \"2.5\"",
       "ENTER 1,2,3,4,5 or 6"},
      {"1\r", "0,abc,0", "tmbs: expected a number for EUy, got \"abc\"", "(In rads)?"},
      {"1\r", "NaN", "tmbs: expected a finite number for EUx, got \"NaN\"", "(In rads)?"},
      {"5\r", "1,2,x", "tmbs: expected a number for L3, got \"x\"", "160.,160.,160."},
  };
  for (const Bad& c : cases) {
    PtySession menu({"menu", "--no-pause"}, 80, kRows);
    ASSERT_TRUE(menu.started());
    ASSERT_TRUE(menu.wait_for("ENTER 1,2,3,4,5 or 6")) << menu.text();
    std::size_t from = menu.transcript().size();
    if (!c.answers.empty()) {
      menu.type(c.answers);
      ASSERT_TRUE(menu.wait_for(c.asked, from)) << menu.text();
      from = menu.transcript().size();
    }
    menu.type(c.bad + "\r");
    ASSERT_TRUE(menu.wait_for(c.message, from)) << c.bad << "\n" << menu.text();
    menu.settle(300);  // anything more it would print before reading the next answer
    const std::string shown = menu.text();
    const std::size_t message = shown.rfind(c.message);
    // After the question asked again, and nothing after it but the line it ends.
    EXPECT_GT(message, shown.rfind(c.asked)) << shown;
    EXPECT_LE(lines_after(shown, message), 1) << shown.substr(message);
    EXPECT_LT(lines_after(shown, message), kRows);
    EXPECT_EQ(shown.find("tmbs: line "), std::string::npos) << shown;
  }  // (the session's end stops the menu)
}

TEST(MenuAtTerminal, ValidAnswersPrintTheSameScreensAsFromAPipe) {
  const std::string answers = "1\r0.349,0,0\r0,0,0\r6\r";
  PtySession menu({"menu", "--no-pause"}, 80, kRows);
  ASSERT_TRUE(menu.started());
  ASSERT_TRUE(menu.wait_for("ENTER 1,2,3,4,5 or 6"));
  menu.type(answers);
  EXPECT_EQ(menu.finish(), 0);
  const RunResult piped = run_tmbs("menu --no-pause", "1\n0.349,0,0\n0,0,0\n6\n");
  ASSERT_EQ(piped.status, 0);
  // The terminal echoes the answers; less those lines, the same text.
  std::string shown = menu.text();
  for (const std::string& echo : std::vector<std::string>{"1\n", "0.349,0,0\n", "0,0,0\n", "6\n"}) {
    const std::size_t at = shown.find("\n" + echo);
    ASSERT_NE(at, std::string::npos) << echo;
    shown.erase(at + 1, echo.size());
  }
  EXPECT_EQ(shown, piped.out);
}

}  // namespace
}  // namespace tmbs::testing
