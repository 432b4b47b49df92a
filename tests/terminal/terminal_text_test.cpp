// Text for a terminal through the executable: tables that fit the width (COLUMNS, or the
// terminal's size at a pseudo-terminal) with a note when columns are left out, pipes and
// --columns untouched, errors printed with four significant digits, help wrapped to the
// width with placeholders that say what goes there, and a man page that reads at 80 columns.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pty_session.hpp"
#include "run_tmbs.hpp"
#include "text_scan.hpp"

namespace tmbs::testing {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

/// The widest line, in characters (UTF-8 continuation bytes not counted).
std::size_t widest(const std::string& text) {
  std::size_t most = 0;
  for (const std::string& line : lines_of(text)) {
    std::size_t width = 0;
    for (const char c : line) {
      width += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    }
    most = std::max(most, width);
  }
  return most;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;) {
    out.push_back(word);
  }
  return out;
}

/// The commands of `tmbs --help`, and the wide tables they write.
const std::vector<std::string> kCommands = {
    "menu",     "lengths", "wrench",     "rates", "jacobian",  "pose", "assemblies",
    "simulate", "hold",    "trajectory", "servo", "workspace", "draw"};
const std::vector<std::string> kTables = {"lengths --pose 0.1,-0.05,0.2,3,-4,5",
                                          "pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9",
                                          "rates --pose 0.1,0,0,0,0,0 --rates 0.1,0.2,0.3,1,2,3",
                                          "servo --step Z,1 --end-time 0.02 --interval 0.01"};

TEST(TerminalTables, FitTheWidthThatCOLUMNSGivesWithANoteOfTheColumnsShown) {
  for (const std::string& table : kTables) {
    const RunResult full = run_shell("env -u COLUMNS {tmbs} " + table + " -f text");
    ASSERT_EQ(full.status, 0) << table << full.err;
    const std::vector<std::string> all_columns = lines_of(full.out);
    // Without COLUMNS a pipe gets every column (the header names every CSV column).
    const RunResult csv = run_shell("env -u COLUMNS {tmbs} " + table + " -f csv");
    const std::size_t column_count =
        lines_of(csv.out).front().empty()
            ? 0
            : static_cast<std::size_t>(std::count(
                  csv.out.begin(), csv.out.begin() + static_cast<long>(csv.out.find('\n')), ',')) +
                  1;
    EXPECT_EQ(full.err.find("columns fit"), std::string::npos) << table << full.err;
    for (const int width : {60, 80, 100, 200}) {
      const RunResult fitted =
          run_shell(fmt::format("COLUMNS={} {{tmbs}} {} -f text", width, table));
      ASSERT_EQ(fitted.status, 0) << table << fitted.err;
      EXPECT_LE(widest(fitted.out), static_cast<std::size_t>(width)) << table << "\n" << fitted.out;
      const std::vector<std::string> lines = lines_of(fitted.out);
      ASSERT_EQ(lines.size(), all_columns.size()) << table;
      // The cells kept are the full table's, in its order (which ones: column_priority_test),
      // and a last status stays.
      const std::vector<std::string> kept = words(lines[1]);
      const std::vector<std::string> every = words(all_columns[1]);
      const bool status_last = words(all_columns[0]).back() == "status";
      auto next = every.begin();
      for (const std::string& cell : kept) {
        next = std::find(next, every.end(), cell);
        ASSERT_NE(next, every.end()) << table << " at " << width << ": " << cell;
        ++next;
      }
      if (status_last) {
        EXPECT_EQ(kept.back(), every.back()) << table;
      }
      if (kept.size() < every.size()) {
        const std::string note = fmt::format("tmbs: {} of the {} columns fit in {} characters",
                                             kept.size(), column_count, width);
        EXPECT_NE(fitted.err.find(note), std::string::npos) << table << ": " << fitted.err;
      } else {
        EXPECT_EQ(fitted.err.find("columns fit"), std::string::npos) << fitted.err;
      }
      if (width == 60) {
        EXPECT_LT(kept.size(), every.size()) << table;
      }
    }
    // --columns names what is written, whatever the width.
    const RunResult asked = run_shell("COLUMNS=60 {tmbs} " + table + " -f text --columns all");
    EXPECT_EQ(asked.out, full.out) << table;
  }
}

TEST(TerminalTables, FitAPseudoTerminalOfEachWidth) {
  for (const int width : {60, 80, 100, 200}) {
    for (const std::string& table : kTables) {
      std::vector<std::string> arguments = words(table);
      PtySession session(arguments, width, 40);
      ASSERT_TRUE(session.started());
      EXPECT_EQ(session.finish(), 0) << table << session.text();
      // The table's lines (stderr's notes, "tmbs ...: ...", are messages, not table rows).
      std::string shown;
      for (const std::string& line : lines_of(session.text())) {
        if (!line.starts_with("tmbs")) {
          shown += line + "\n";
        }
      }
      EXPECT_LE(widest(shown), static_cast<std::size_t>(width)) << table << "\n" << shown;
      EXPECT_NE(shown.find(table.starts_with("servo") ? "T [s]" : "status"), std::string::npos)
          << shown;
    }
  }
}

TEST(TerminalNumbers, ErrorsPrintWithFourSignificantDigits) {
  const RunResult text = run_shell(
      "env -u COLUMNS {tmbs} servo --step Z,1 --end-time 0.02 "
      "--interval 0.01 -f text --columns T,ERR6");
  const RunResult csv = run_shell(
      "{tmbs} servo --step Z,1 --end-time 0.02 --interval 0.01 "
      "-f csv --columns T,ERR6");
  ASSERT_EQ(text.status, 0) << text.err;
  const std::vector<std::string> rows = lines_of(text.out);
  const std::vector<std::string> csv_rows = lines_of(csv.out);
  ASSERT_EQ(rows.size(), 4U) << text.out;
  ASSERT_EQ(csv_rows.size(), 4U) << csv.out;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::string error = words(rows[k]).at(1);
    // Four significant digits: [-]d.ddde±dd.
    EXPECT_TRUE(has_shape(error.starts_with('-') ? error.substr(1) : error, "#.###e~##")) << error;
    // The CSV keeps every digit of the same number.
    const double exact = std::stod(csv_rows[k].substr(csv_rows[k].find(',') + 1));
    EXPECT_EQ(error, fmt::format("{:.3e}", exact));
  }
}

TEST(TerminalHelp, IsWrappedToTheWidthWithPlaceholdersThatSayWhatGoesThere) {
  for (const std::string& command : kCommands) {
    for (const int width : {60, 80, 100, 200}) {
      const RunResult help =
          run_shell(fmt::format("COLUMNS={} {{tmbs}} {} --help", width, command));
      ASSERT_EQ(help.status, 0) << command;
      EXPECT_LE(widest(help.out), static_cast<std::size_t>(width)) << command << "\n" << help.out;
    }
    const RunResult piped = run_shell("env -u COLUMNS {tmbs} " + command + " --help");
    EXPECT_LE(widest(piped.out), 80U) << command;
    EXPECT_EQ(piped.out.find(" TEXT"), std::string::npos) << command << "\n" << piped.out;
    // Nothing of the text is lost: the same words as at 200 columns (less the continuations).
    const RunResult wide = run_shell("COLUMNS=200 {tmbs} " + command + " --help");
    std::vector<std::string> narrow_words = words(piped.out);
    std::erase(narrow_words, "\\");
    std::vector<std::string> wide_words = words(wide.out);
    std::erase(wide_words, "\\");
    EXPECT_EQ(narrow_words, wide_words) << command;
  }
  const RunResult lengths = run_tmbs("lengths --help");
  EXPECT_NE(lengths.out.find("--pose EUx,EUy,EUz,X,Y,Z"), std::string::npos) << lengths.out;
  EXPECT_NE(lengths.out.find("--input FILE"), std::string::npos) << lengths.out;
  const RunResult trajectory = run_tmbs("trajectory --help");
  // --input may be left out (piped standard input is then read): its placeholder says FILE.
  EXPECT_NE(trajectory.out.find("-i,--input FILE "), std::string::npos) << trajectory.out;
  // A pseudo-terminal's width, without COLUMNS.
  PtySession session({"simulate", "--help"}, 70, 40);
  ASSERT_TRUE(session.started());
  EXPECT_EQ(session.finish(), 0);
  EXPECT_LE(widest(session.text()), 70U) << session.text();
}

TEST(TerminalManPage, ReadsAtEightyColumnsWithOneExampleALine) {
  const RunResult man = run_shell(std::string("MANWIDTH=80 MAN_KEEP_FORMATTING= man -P cat -l '") +
                                  TMBS_MAN_PAGE + "' | col -bx");
  ASSERT_EQ(man.status, 0) << man.err;
  EXPECT_LE(widest(man.out), 80U) << man.out;
  for (const std::string& line : lines_of(man.out)) {
    // Each example command on its own line (help2man would join lines of a paragraph).
    EXPECT_FALSE(line.find("tmbs lengths --pose") != std::string::npos &&
                 line.find("printf") != std::string::npos)
        << line;
  }
  EXPECT_NE(man.out.find("tmbs pose"), std::string::npos);
}

}  // namespace
}  // namespace tmbs::testing
