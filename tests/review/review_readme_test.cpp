// Regression tests of a review of tmbs as a new user and as an attacker would try it: the README's
// examples. Each runs the built executable through the shell (review_support.hpp). A test named
// DISABLED_ documents a finding whose fix has not landed yet (run it with
// --gtest_also_run_disabled_tests).

#include "review_support.hpp"

namespace {

using namespace review;

// ---------------------------------------------------------------------------------------------
// The README's examples: each `    $ tmbs ...` line of an indented block is run, and the lines
// shown under it must appear in its output in order, `...` standing for what is left out
// (whitespace runs compare as one space).

std::string squeeze_spaces(std::string_view text) {
  std::string squeezed;
  bool space = false;
  for (const char c : text) {
    if (c == ' ' || c == '\n' || c == '\t') {
      space = true;
      continue;
    }
    if (space && !squeezed.empty()) {
      squeezed += ' ';
    }
    space = false;
    squeezed += c;
  }
  return squeezed;
}

TEST(ReviewReadme, ExamplesGiveWhatTheReadmeShows) {
  const std::vector<std::string> lines =
      split(read_file(std::string(TMBS_SOURCE_DIR) + "/README.md"), '\n');
  int examples = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("    $ tmbs ", 0) != 0) {
      continue;
    }
    const std::string command = lines[i].substr(6);
    std::string shown;
    std::size_t j = i + 1;
    for (; j < lines.size() && lines[j].rfind("    ", 0) == 0 && lines[j].rfind("    $", 0) != 0;
         ++j) {
      shown += lines[j] + "\n";
    }
    if (shown.empty()) {
      continue;  // a command line without output shown (it needs files of the reader's own)
    }
    ++examples;
    const RunResult run = run_shell(command);
    EXPECT_EQ(run.status, 0) << command << "\n" << run.err;
    const std::string output = squeeze_spaces(run.out);
    std::size_t at = 0;
    const std::string sketch = squeeze_spaces(shown);
    std::size_t start = 0;
    for (;;) {
      const std::size_t dots = sketch.find("...", start);
      std::string fragment =
          sketch.substr(start, dots == std::string::npos ? std::string::npos : dots - start);
      const std::size_t first = fragment.find_first_not_of(" ,");
      const std::size_t last = fragment.find_last_not_of(" ,");
      if (first != std::string::npos) {
        fragment = fragment.substr(first, last - first + 1);
        const std::size_t found = output.find(fragment, at);
        EXPECT_NE(found, std::string::npos)
            << "README line " << i + 1 << ": " << command << "\nshows \"" << fragment
            << "\", which its output does not have (after what came before):\n"
            << run.out;
        if (found != std::string::npos) {
          at = found + fragment.size();
        }
      }
      if (dots == std::string::npos) {
        break;
      }
      start = dots + 3;
    }
    i = j - 1;
  }
  EXPECT_GE(examples, 5);
}

}  // namespace
