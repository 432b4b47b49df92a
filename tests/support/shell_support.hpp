#pragma once
// Support of the tests that run the built executable through the shell as a user (and an
// attacker) would, and check its exit status, its messages and its rows: the command line
// with `tmbs` naming the built executable, and the tables it writes read back.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_tmbs.hpp"

namespace shell {

using tmbs::testing::read_file;
using tmbs::testing::RunResult;
using tmbs::testing::write_file;

/// The scratch folder of this test process (run_tmbs.hpp's).
inline std::string scratch() { return tmbs::testing::scratch_dir(); }

/// Runs a shell command line in which `tmbs` names the built executable; standard output and
/// standard error go to files unless the line redirects them itself (inside the subshell).
inline RunResult run_shell(const std::string& line, const std::string& input = "") {
  std::string expanded;
  for (std::size_t at = 0; at < line.size();) {
    if (line.compare(at, 5, "tmbs ") == 0 &&
        (at == 0 || line[at - 1] == ' ' || line[at - 1] == '(' || line[at - 1] == '|')) {
      expanded += "{tmbs} ";  // run_tmbs.hpp's name of the built executable
      at += 5;
    } else {
      expanded += line[at++];
    }
  }
  return tmbs::testing::run_shell(expanded, input);
}

/// Runs `tmbs <arguments>`.
inline RunResult run_tmbs(const std::string& arguments, const std::string& input = "") {
  return run_shell("tmbs " + arguments, input);
}

inline std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end - start));
    if (end == std::string_view::npos) {
      return parts;
    }
    start = end + 1;
  }
}

/// CSV output without quoted fields (tmbs's numeric tables): the header and the rows.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

inline Table parse_table(const std::string& text) {
  Table table;
  for (const std::string& line : split(text, '\n')) {
    if (line.empty()) {
      continue;
    }
    if (table.header.empty()) {
      table.header = split(line, ',');
    } else {
      table.rows.push_back(split(line, ','));
    }
  }
  return table;
}

/// The index of the column whose title (without its unit) is `name`, or -1.
inline int column(const Table& table, const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    const std::string& title = table.header[i];
    if (title == name || title.rfind(name + " [", 0) == 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

inline bool is_non_finite_text(std::string field) {
  for (char& c : field) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return field.find("inf") != std::string::npos || field.find("nan") != std::string::npos ||
         field == "null";
}

/// Every row whose status column says ok holds only finite numbers (and there is a status
/// column whenever there are rows).
inline void expect_ok_rows_finite(const std::string& csv, const std::string& what) {
  const Table table = parse_table(csv);
  const int status = column(table, "status");
  ASSERT_GE(status, 0) << what << ": no status column in\n" << csv;
  for (const auto& row : table.rows) {
    ASSERT_GT(row.size(), static_cast<std::size_t>(status)) << what;
    // A row computed in full: ok, or unchecked (trajectory without limits).
    if (row[static_cast<std::size_t>(status)] != "ok" &&
        row[static_cast<std::size_t>(status)] != "unchecked") {
      continue;
    }
    for (const std::string& field : row) {
      EXPECT_FALSE(is_non_finite_text(field)) << what << ": ok row with " << field;
    }
  }
}

inline std::string default_config() {
  return read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
}

/// The default configuration with one line replaced (the line must exist).
inline std::string config_with(const std::string& old_line, const std::string& new_line) {
  std::string text = default_config();
  const std::size_t at = text.find(old_line);
  EXPECT_NE(at, std::string::npos) << old_line;
  if (at != std::string::npos) {
    text.replace(at, old_line.size(), new_line);
  }
  return text;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline constexpr const char* kNeutral = "0,0,0,0,0,0";

}  // namespace shell
