// Which columns a text table keeps when the terminal is narrow: the answer's own columns (the
// lengths of `lengths`, the pose of `pose`) and the status before the echo of the input, with
// a note naming those left out. Widths 60, 80, 100 and 200, through COLUMNS.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "run_tmbs.hpp"

namespace tmbs::testing {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, separator);) {
    parts.push_back(part);
  }
  return parts;
}

std::string bare_name(const std::string& title) { return title.substr(0, title.find(" [")); }

/// A table of a command, the input columns it echoes and the columns it computes.
struct Table {
  std::string arguments;
  std::set<std::string> echo;  // the input's columns
};

const std::vector<Table> kTables = {
    {"lengths --pose 0.1,-0.05,0.2,3,-4,5", {"EUx", "EUy", "EUz", "X", "Y", "Z"}},
    {"lengths --pose 0.1,-0.05,0.2,3,-4,5 --stroke 100,250", {"EUx", "EUy", "EUz", "X", "Y", "Z"}},
    {"pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9", {"L1", "L2", "L3", "L4", "L5", "L6"}},
    {"rates --pose 0.1,0,0,0,0,0 --rates 0.1,0.2,0.3,1,2,3",
     {"EUx", "EUy", "EUz", "X", "Y", "Z", "WX", "WY", "WZ", "VX", "VY", "VZ"}},
    {"wrench --pose 0.1,0,0,0,0,1 --forces 1e4,1e4,1e4,1e4,1e4,1e4",
     {"EUx", "EUy", "EUz", "X", "Y", "Z", "Q1", "Q2", "Q3", "Q4", "Q5", "Q6"}},
};

TEST(TerminalColumnPriority, KeepsTheAnswerBeforeTheEchoOfTheInputAtEachWidth) {
  for (const Table& table : kTables) {
    const RunResult csv = run_shell("env -u COLUMNS {tmbs} " + table.arguments + " -f csv");
    const RunResult full = run_shell("env -u COLUMNS {tmbs} " + table.arguments + " -f text");
    ASSERT_EQ(full.status, 0) << table.arguments << full.err;
    const std::vector<std::string> titles = split(split(csv.out, '\n').front(), ',');
    const std::vector<std::string> full_lines = split(full.out, '\n');
    ASSERT_GE(full_lines.size(), 2U);
    ASSERT_EQ(bare_name(titles.back()), "status") << table.arguments;
    // Each column's width in the full text table: the titles are right-aligned, so a title
    // ends where its column ends (one space between columns).
    std::vector<std::size_t> widths;
    for (std::size_t k = 0, end = 0; k < titles.size(); ++k) {
      const std::size_t at = full_lines[0].find(titles[k], end);
      ASSERT_NE(at, std::string::npos) << titles[k] << " in " << full_lines[0];
      const std::size_t column_end = at + titles[k].size();
      widths.push_back(column_end - end - (k == 0 ? 0 : 1));
      end = column_end;
    }
    // The order of priority: status, the computed columns from the left, then the echoes.
    std::vector<std::size_t> priority = {titles.size() - 1};
    for (const bool echo : {false, true}) {
      for (std::size_t k = 0; k + 1 < titles.size(); ++k) {
        if (table.echo.contains(bare_name(titles[k])) == echo) {
          priority.push_back(k);
        }
      }
    }
    for (const std::size_t width : {60U, 80U, 100U, 200U}) {
      // The longest prefix of the priority order that fits, at least one column and status.
      std::set<std::size_t> expected;
      std::size_t used = 0;
      for (const std::size_t k : priority) {
        const std::size_t more = used + widths[k] + (expected.empty() ? 0 : 1);
        if (more > width && expected.size() >= 2) {
          break;
        }
        expected.insert(k);
        used = more;
      }
      const RunResult fitted =
          run_shell(fmt::format("COLUMNS={} {{tmbs}} {} -f text", width, table.arguments));
      ASSERT_EQ(fitted.status, 0) << table.arguments << fitted.err;
      const std::vector<std::string> lines = split(fitted.out, '\n');
      ASSERT_EQ(lines.size(), full_lines.size());
      // The header names the expected columns, in the table's order; the row has their cells.
      std::string header;
      std::string row;
      const std::vector<std::string> full_cells = [&] {
        std::vector<std::string> cells;
        std::istringstream in(full_lines[1]);
        for (std::string cell; in >> cell;) {
          cells.push_back(cell);
        }
        return cells;
      }();
      ASSERT_EQ(full_cells.size(), titles.size()) << full_lines[1];
      std::vector<std::string> left_out;
      for (std::size_t k = 0; k < titles.size(); ++k) {
        if (expected.contains(k)) {
          header += fmt::format("{}{:>{}}", header.empty() ? "" : " ", titles[k], widths[k]);
          row += fmt::format("{}{:>{}}", row.empty() ? "" : " ", full_cells[k], widths[k]);
        } else {
          left_out.push_back(bare_name(titles[k]));
        }
      }
      EXPECT_EQ(lines[0], header) << table.arguments << " at " << width;
      EXPECT_EQ(lines[1], row) << table.arguments << " at " << width;
      if (left_out.empty()) {
        EXPECT_EQ(fitted.err.find("columns fit"), std::string::npos) << fitted.err;
        continue;
      }
      // The note names how many fit and every column left out.
      const std::string note = fmt::format("tmbs: {} of the {} columns fit in {} characters",
                                           expected.size(), titles.size(), width);
      EXPECT_NE(fitted.err.find(note), std::string::npos) << fitted.err;
      EXPECT_NE(fitted.err.find(fmt::format("without {};", fmt::join(left_out, ", "))),
                std::string::npos)
          << table.arguments << " at " << width << ": " << fitted.err;
    }
  }
}

TEST(TerminalColumnPriority, LengthsAtSixtyColumnsShowLengthsNotAngles) {
  const RunResult fitted = run_shell("COLUMNS=60 {tmbs} lengths --pose 0.349,0,0,0,0,0 -f text");
  ASSERT_EQ(fitted.status, 0) << fitted.err;
  const std::string header = split(fitted.out, '\n').front();
  EXPECT_NE(header.find("L1 [in]"), std::string::npos) << header;
  EXPECT_EQ(header.find("EUx"), std::string::npos) << header;
  EXPECT_NE(header.find("status"), std::string::npos) << header;
  // Passed-through columns echo the input too: left out before the lengths.
  const RunResult piped = run_shell("COLUMNS=60 {tmbs} lengths --input - -f text",
                                    "label,EUx,EUy,EUz,X,Y,Z\nfirst,0.349,0,0,0,0,0\n");
  ASSERT_EQ(piped.status, 0) << piped.err;
  const std::string piped_header = split(piped.out, '\n').front();
  EXPECT_NE(piped_header.find("L1 [in]"), std::string::npos) << piped_header;
  EXPECT_EQ(piped_header.find("label"), std::string::npos) << piped_header;
}

}  // namespace
}  // namespace tmbs::testing
