// Regression tests of a review of tmbs as a new user and as an attacker would try it: the README's
// examples. Each runs the built executable through the shell (review_support.hpp). A test named
// DISABLED_ documents a finding whose fix has not landed yet (run it with
// --gtest_also_run_disabled_tests).

#include <algorithm>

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

// ---------------------------------------------------------------------------------------------
// The README's table of findings in "Bad input": each row's command line is run in a scratch
// folder holding a copy of data/, and its status, standard error and standard output are
// checked against the row (each `quoted` part of the error and output columns must appear;
// an error column without one means standard error stays empty).

/// The cells of a Markdown table row, `\|` read as `|`.
std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t k = 1; k < line.size(); ++k) {
    if (line[k] == '\\' && k + 1 < line.size() && line[k + 1] == '|') {
      cell += '|';
      ++k;
    } else if (line[k] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[k];
    }
  }
  return cells;
}

/// The code spans of a cell.
std::vector<std::string> code_spans(const std::string& cell) {
  std::vector<std::string> spans;
  for (std::size_t start = cell.find('`'); start != std::string::npos;) {
    const std::size_t end = cell.find('`', start + 1);
    if (end == std::string::npos) {
      break;
    }
    spans.push_back(cell.substr(start + 1, end - start - 1));
    start = cell.find('`', end + 1);
  }
  return spans;
}

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(' ');
  const std::size_t last = text.find_last_not_of(' ');
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

TEST(ReviewReadme, BadInputTableGivesWhatItSays) {
  const std::vector<std::string> lines =
      split(read_file(std::string(TMBS_SOURCE_DIR) + "/README.md"), '\n');
  const std::string header =
      "| Finding | Command line | Status | Standard error | Standard output |";
  const auto start = std::find(lines.begin(), lines.end(), header);
  ASSERT_NE(start, lines.end()) << "the README has no table of findings";
  const std::string folder = scratch() + "/readme-table";
  ASSERT_EQ(std::system(("rm -rf '" + folder + "' && mkdir -p '" + folder + "' && cp -r '" +
                         TMBS_SOURCE_DIR + "/data' '" + folder + "/'")
                            .c_str()),
            0);
  std::vector<int> findings;
  for (auto line = start + 2; line != lines.end() && line->rfind("| ", 0) == 0; ++line) {
    const std::vector<std::string> cells = table_cells(*line);
    ASSERT_EQ(cells.size(), 5U) << *line;
    const std::vector<std::string> command = code_spans(cells[1]);
    ASSERT_EQ(command.size(), 1U) << *line;
    findings.push_back(std::stoi(cells[0]));
    const RunResult run = run_shell("cd '" + folder + "' && " + command[0]);
    EXPECT_EQ(run.status, std::stoi(cells[2])) << command[0] << "\n" << run.err;
    const std::vector<std::string> said = code_spans(cells[3]);
    if (said.empty()) {
      EXPECT_EQ(run.err, "") << command[0] << " (the table says: " << trimmed(cells[3]) << ")";
    }
    for (const std::string& part : said) {
      EXPECT_TRUE(contains(run.err, part)) << command[0] << "\nsays:\n"
                                           << run.err << "the table says:\n"
                                           << part;
    }
    const std::string output = squeeze_spaces(run.out);
    for (const std::string& part : code_spans(cells[4])) {
      EXPECT_TRUE(contains(output, squeeze_spaces(part))) << command[0] << "\nwrites:\n"
                                                          << run.out << "the table says:\n"
                                                          << part;
    }
  }
  // Every finding with a command line of its own is in the table (10 and 11 are timing and
  // concurrency, 23 and 24 the examples and the install: tests of their own).
  for (int finding = 1; finding <= 24; ++finding) {
    if (finding == 10 || finding == 11 || finding == 23 || finding == 24) {
      continue;
    }
    EXPECT_NE(std::find(findings.begin(), findings.end(), finding), findings.end())
        << "finding " << finding << " has no row in the README's table";
  }
}

// tests/review/README.md names the regression test of every finding 1..24; each test it names
// exists (a TEST(Suite, Name) in tests/), so that the table cannot name a test that is gone.
TEST(ReviewReadme, EveryFindingNamesAnExistingTest) {
  const std::string table = read_file(std::string(TMBS_SOURCE_DIR) + "/tests/review/README.md");
  ASSERT_FALSE(table.empty());
  std::string sources;
  for (const char* folder :
       {"tests/review", "tests/unit", "tests/cli", "tests/edges", "tests/trajectory"}) {
    const RunResult listing =
        run_shell("cat '" + std::string(TMBS_SOURCE_DIR) + "/" + folder + "'/*.cpp '" +
                  std::string(TMBS_SOURCE_DIR) + "/" + folder + "'/*.cmake 2>/dev/null");
    sources += listing.out;
  }
  const std::string golden = std::string(TMBS_SOURCE_DIR) + "/tests/golden/cases/";
  std::vector<bool> seen(25, false);
  int names = 0;
  for (const std::string& line : split(table, '\n')) {
    const std::vector<std::string> cells = table_cells(line);
    if (cells.size() < 3 || trimmed(cells[0]).empty() ||
        trimmed(cells[0]).find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const int finding = std::stoi(trimmed(cells[0]));
    ASSERT_GE(finding, 1);
    ASSERT_LE(finding, 24);
    seen[static_cast<std::size_t>(finding)] = true;
    for (const std::string& name : code_spans(cells[2])) {
      ++names;
      if (name.rfind("golden.", 0) == 0) {  // a transcript: its input file exists
        EXPECT_FALSE(read_file(golden + name.substr(7) + ".in").empty()) << name;
        continue;
      }
      if (name == "review_install") {
        EXPECT_TRUE(contains(sources, "cmake --install")) << name;
        continue;
      }
      const std::size_t dot = name.find('.');
      ASSERT_NE(dot, std::string::npos) << "finding " << finding << ": " << name;
      std::string suite = name.substr(0, dot);
      std::string test = name.substr(dot + 1);
      const bool found = contains(sources, "TEST(" + suite + ", " + test + ")") ||
                         contains(sources, "TEST_F(" + suite + ", " + test + ")");
      EXPECT_TRUE(found) << "finding " << finding << ": no test " << name;
    }
  }
  for (int finding = 1; finding <= 24; ++finding) {
    EXPECT_TRUE(seen[static_cast<std::size_t>(finding)]) << "finding " << finding;
  }
  EXPECT_GE(names, 40);
}

}  // namespace
