// The documents say what tmbs does, and these tests hold them to it: every example of README.md
// and docs/*.md, and every row of the table of docs/input-errors.md, is run through the shell
// with the built executable (shell_support.hpp) and its output compared with what is shown.

#include <algorithm>

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// The examples of README.md and docs/*.md: each `    $ ` line of an indented block is run (a
// line ending in a backslash goes on with the next), in order, in a scratch folder of the
// document's own that holds a copy of data/, so that one example may write a file that the next
// reads. Each must exit with status 0, and the lines shown under it must appear in its output in
// order, `...` standing for what is left out (whitespace runs compare as one space).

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

/// A scratch folder named `name` holding a copy of data/.
std::string folder_with_data(const std::string& name) {
  const std::string folder = scratch() + "/" + name;
  const std::string copy = "rm -rf '" + folder + "' && mkdir -p '" + folder + "' && cp -r '" +
                           TMBS_SOURCE_DIR + "/data' '" + folder + "/'";
  EXPECT_EQ(std::system(copy.c_str()), 0) << copy;
  return folder;
}

/// Checks that `output` holds the fragments of `shown` between its `...` marks, in order.
void expect_shown(const std::string& document, std::size_t line, const std::string& command,
                  const std::string& shown, const std::string& output_text) {
  const std::string output = squeeze_spaces(output_text);
  const std::string sketch = squeeze_spaces(shown);
  std::size_t at = 0;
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
          << document << " line " << line << ": " << command << "\nshows \"" << fragment
          << "\", which its output does not have (after what came before):\n"
          << output_text;
      if (found != std::string::npos) {
        at = found + fragment.size();
      }
    }
    if (dots == std::string::npos) {
      break;
    }
    start = dots + 3;
  }
}

/// Runs the examples of one document; returns how many it has.
int run_examples(const std::string& document) {
  const std::vector<std::string> lines =
      split(read_file(std::string(TMBS_SOURCE_DIR) + "/" + document), '\n');
  std::string name = document;
  std::replace(name.begin(), name.end(), '/', '-');
  const std::string folder = folder_with_data("examples-" + name);
  int examples = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("    $ ", 0) != 0) {
      continue;
    }
    const std::size_t first_line = i + 1;
    std::string command = lines[i].substr(6);
    while (!command.empty() && command.back() == '\\' && i + 1 < lines.size()) {
      command += "\n" + lines[++i];
    }
    std::string shown;
    std::size_t j = i + 1;
    for (; j < lines.size() && lines[j].rfind("    ", 0) == 0 && lines[j].rfind("    $", 0) != 0;
         ++j) {
      shown += lines[j] + "\n";
    }
    ++examples;
    const RunResult run = run_shell("cd '" + folder + "' && " + command);
    EXPECT_EQ(run.status, 0) << document << " line " << first_line << ": " << command << "\n"
                             << run.err;
    expect_shown(document, first_line, command, shown, run.out);
    i = j - 1;
  }
  return examples;
}

TEST(Documents, ExamplesGiveWhatTheDocumentsShow) {
  EXPECT_GE(run_examples("README.md"), 5) << "the README's quick start";
  int in_docs = 0;
  const RunResult listing = run_shell("cd '" + std::string(TMBS_SOURCE_DIR) + "' && ls docs/*.md");
  ASSERT_EQ(listing.status, 0);
  for (const std::string& document : split(listing.out, '\n')) {
    if (!document.empty()) {
      in_docs += run_examples(document);
    }
  }
  EXPECT_GE(in_docs, 8);
}

// ---------------------------------------------------------------------------------------------
// The table of docs/input-errors.md: each row's command line is run in a scratch folder holding
// a copy of data/, and its status, standard error and standard output are checked against the
// row (each `quoted` part of the error and output columns must appear;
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

TEST(Documents, InputErrorTableGivesWhatItSays) {
  const std::vector<std::string> lines =
      split(read_file(std::string(TMBS_SOURCE_DIR) + "/docs/input-errors.md"), '\n');
  const std::string header = "| Case | Command line | Status | Standard error | Standard output |";
  const auto start = std::find(lines.begin(), lines.end(), header);
  ASSERT_NE(start, lines.end()) << "docs/input-errors.md has no table of cases";
  const std::string folder = folder_with_data("input-errors-table");
  int rows = 0;
  for (auto line = start + 2; line != lines.end() && line->rfind("| ", 0) == 0; ++line) {
    const std::vector<std::string> cells = table_cells(*line);
    ASSERT_EQ(cells.size(), 5U) << *line;
    const std::vector<std::string> command = code_spans(cells[1]);
    ASSERT_EQ(command.size(), 1U) << *line;
    ++rows;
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
  EXPECT_GE(rows, 30) << "the table's rows were not all read";
}

}  // namespace
