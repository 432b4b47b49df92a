// gnuplot's messages in tmbs's: a gnuplot that fails with several lines on its stderr is
// reported in one line, its lines joined by "; " (the message writer would otherwise show
// each newline as the escape \x0A).

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

// A stand-in gnuplot on PATH that writes two lines (and blanks around them) to its stderr and
// exits 1. Without the joining in read_head (src/cli/gnuplot.cpp) the message has "\x0A";
// without its trimming of the leading blank line it starts "; ".
TEST(GnuplotMessages, SeveralLinesAreJoinedInOneMessage) {
  const std::string folder = scratch_dir() + "/failing-gnuplot";
  ASSERT_EQ(std::system(("mkdir -p '" + folder + "'").c_str()), 0);
  write_file("failing-gnuplot/gnuplot",
             "#!/bin/sh\nprintf '\\n  line 3: unknown terminal  \\n\\n  second line\\n' >&2\n"
             "exit 1\n");
  ASSERT_EQ(std::system(("chmod +x '" + folder + "/gnuplot'").c_str()), 0);
  const std::string input =
      write_file("gnuplot-motion.csv",
                 "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,1\n0.2,0,0,0,0,0,2\n");
  const RunResult run =
      run_shell("PATH='" + folder + "':\"$PATH\" {tmbs} trajectory -f csv --input '" + input +
                "' --plot '" + scratch_dir() + "/never.png'");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("gnuplot failed (exit status 1): line 3: unknown terminal; second line;"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("\\x0A"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
