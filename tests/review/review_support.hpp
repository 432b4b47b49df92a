#pragma once
// Support of the regression tests of a review of tmbs as a new user and as an attacker would
// try it: running the built executable through the shell and reading its tables. Each test
// executable (review_*_test.cpp) checks a group of findings: its exit status, its messages
// and its rows.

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

namespace review {

struct RunResult {
  int status = -1;  // the exit status, 128 + N for signal N, -1 when it did not end normally
  std::string out;
  std::string err;
};

inline const std::string& scratch() {
  static const std::string dir = [] {
    char name[] = "/tmp/tmbs-review-test-XXXXXX";
    return std::string(::mkdtemp(name) != nullptr ? name : "/tmp");
  }();
  return dir;
}

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline const std::string kTmbs = std::string("'") + TMBS_EXECUTABLE + "'";

/// Runs a shell command line in which `tmbs` names the built executable; standard output and
/// standard error go to files unless the line redirects them itself (inside the subshell).
inline RunResult run_shell(const std::string& line, const std::string& input = "") {
  std::string expanded;
  for (std::size_t at = 0; at < line.size();) {
    if (line.compare(at, 5, "tmbs ") == 0 &&
        (at == 0 || line[at - 1] == ' ' || line[at - 1] == '(' || line[at - 1] == '|')) {
      expanded += kTmbs + " ";
      at += 5;
    } else {
      expanded += line[at++];
    }
  }
  const std::string in = write_file("stdin.txt", input);
  const std::string out = scratch() + "/stdout.txt";
  const std::string err = scratch() + "/stderr.txt";
  const std::string command =
      "( " + expanded + " ) < '" + in + "' > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  return result;
}

/// Runs `tmbs <arguments>`.
inline RunResult tmbs(const std::string& arguments, const std::string& input = "") {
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
    if (row[static_cast<std::size_t>(status)] != "ok") {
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

}  // namespace review
