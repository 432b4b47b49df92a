// The messages of bad input through the executable: a CSV byte order mark, missing columns,
// an unclosed quote, underflow, control bytes, a singular row, hold at an overflowing pose.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Messages

TEST(InputMessages, CsvByteOrderMarkIsSkipped) {
  const std::string path = write_file("bom.csv",
                                      "\xEF\xBB\xBF"
                                      "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  const RunResult run = run_tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 0) << run.err;
}

TEST(InputMessages, MissingColumnsAreNamed) {
  const std::string path = write_file("q1.csv", "Q1\n5\n");
  const RunResult run =
      run_tmbs("wrench -f csv --pose 0,0,0,0,0,0 --forces 1,1,1,1,1,1 --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "Q1,Q2,Q3,Q4,Q5,Q6")) << run.err;
  EXPECT_TRUE(contains(run.err, "Q1")) << run.err;
}

TEST(InputMessages, UnclosedQuoteIsNamed) {
  // The quote is never closed: the field runs on over many lines, past the record limit.
  std::string text = "EUx,EUy,EUz,X,Y,Z\n\"0,0,0,0,0,0\n";
  for (int i = 0; i < 40000; ++i) {
    text += "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  }
  const std::string path = write_file("quote.csv", text);
  const RunResult run = run_tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "quote")) << run.err;
  EXPECT_FALSE(contains(run.err, "longer")) << run.err;
}

TEST(InputMessages, UnderflowHasTheMenusWording) {
  const RunResult run = run_tmbs("lengths --pose 1e-400,0,0,0,0,0");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "within double precision range")) << run.err;
}

TEST(InputMessages, ControlBytesAreEscaped) {
  const RunResult run = run_tmbs("lengths --pose \"$(printf 'a\\033[2Jb')\"");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "\033")) << run.err;
  // A NUL byte inside a field; the length comes from the array (the literal holds 31 bytes).
  constexpr char kNulRow[] = "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,\0x\n";
  const std::string path = write_file("nul.csv", std::string(kNulRow, sizeof kNulRow - 1));
  const RunResult nul = run_tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(nul.status, 2);
  EXPECT_EQ(nul.err.find('\0'), std::string::npos) << nul.err;
}

TEST(InputMessages, OneRowIsSingular) {
  const std::string path = write_file("one.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n0,0,0,x,0,0\n");
  const RunResult run = run_tmbs("lengths -f csv --input '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_FALSE(contains(run.err, "1 rows")) << run.err;
}

TEST(InputMessages, HoldAtAnOverflowingPoseHasNoNan) {
  const RunResult run = run_tmbs("hold --pose 0,0,0,1e100,0,0");
  EXPECT_NE(run.status, 0);
  EXPECT_FALSE(contains(run.err, "nan")) << run.err;
  EXPECT_FALSE(contains(run.out, "nan")) << run.out;
}

}  // namespace
