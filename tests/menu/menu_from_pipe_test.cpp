// The menu through the executable with its answers from a file or a pipe: a byte order mark,
// end of input before any task, an out-of-range choice.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// The menu through the executable (the golden transcripts have more)

// A UTF-8 byte order mark before the first answer is skipped: the session is the one without.
TEST(MenuFromPipe, ByteOrderMarkOfAnAnswerFileIsSkipped) {
  const std::string answers = "1\n0.349,0,0\n0,0,0\n6\n";
  const RunResult plain = run_tmbs("menu --no-pause", answers);
  const RunResult marked = run_tmbs("menu --no-pause", "\xEF\xBB\xBF" + answers);
  EXPECT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(marked.status, 0) << marked.err;
  EXPECT_EQ(marked.out, plain.out);
  EXPECT_TRUE(contains(marked.out, "ACTUATOR LEG COMMAND")) << marked.out;  // option 1 ran
}

// End of input before any task (at the first pause of the introduction, or at once) is a
// normal end; inside a task it is not.
TEST(MenuFromPipe, EndOfInputBeforeAnyTaskIsANormalEnd) {
  for (const std::string& input : {std::string(), std::string("\n"), std::string("\n\n\n\n")}) {
    const RunResult run = run_tmbs("menu", input);
    EXPECT_EQ(run.status, 0) << input.size() << " lines: " << run.err;
    EXPECT_FALSE(contains(run.err, "in the middle of a task")) << run.err;
  }
  const RunResult in_task = run_tmbs("menu --no-pause", "1\n0,0,0\n");
  EXPECT_EQ(in_task.status, 2);
  EXPECT_TRUE(contains(in_task.err, "in the middle of a task")) << in_task.err;
}

// From a pipe an out-of-range choice is a bad answer (status 2, the line named), as "abc" is,
// so that a typo does not shift the later answers.
TEST(MenuFromPipe, OutOfRangeChoiceFromAPipeIsABadAnswer) {
  for (const std::string& choice : {std::string("0"), std::string("7"), std::string("-1")}) {
    const RunResult run = run_tmbs("menu --no-pause", choice + "\n6\n");
    EXPECT_EQ(run.status, 2) << choice;
    EXPECT_TRUE(contains(run.err,
                         "tmbs: line 1: expected 1, 2, 3, 4, 5 or 6 for the menu choice, "
                         "got \"" +
                             choice + "\""))
        << run.err;
  }
  const RunResult mode = run_tmbs("menu --no-pause", "5\n6*160\n3\n1\n0\n6\n");
  EXPECT_EQ(mode.status, 2);
  EXPECT_TRUE(contains(mode.err, "expected 1 or 2 for how the iterations are governed, got \"3\""))
      << mode.err;
}

}  // namespace
