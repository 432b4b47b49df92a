#pragma once
// Running the built tmbs from a test: arguments, standard input, output, messages, status.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/csv_reader.hpp"

namespace tmbs::cli::testing {

/// What a run of tmbs gave.
struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// A scratch folder for the files of one test process (in static storage without a
/// destructor, so that it outlives every other static object).
inline const char* scratch_dir_path() {
  static char dir[] = "/tmp/tmbs-cli-test-XXXXXX";
  static const bool made = ::mkdtemp(dir) != nullptr;
  return made ? dir : "/tmp";
}
inline std::string scratch_dir() { return scratch_dir_path(); }

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `tmbs <arguments>` through the shell (arguments are shell words), with `input` as
/// standard input.
inline RunResult run_tmbs(const std::string& arguments, const std::string& input = "") {
  const std::string in = write_file("stdin.txt", input);
  const std::string out = scratch_dir() + "/stdout.txt";
  const std::string err = scratch_dir() + "/stderr.txt";
  // A subshell, so that `arguments` may pipe into a second tmbs.
  const std::string command = std::string("( '") + TMBS_EXECUTABLE + "' " + arguments + " ) < '" +
                              in + "' > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  return result;
}

/// A CSV table parsed back: the header titles and each row's fields.
struct CsvTable {
  std::vector<std::string> titles;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& title) const {
    for (std::size_t i = 0; i < titles.size(); ++i) {
      if (titles[i] == title || column_name(titles[i]) == title) {
        return i;
      }
    }
    ADD_FAILURE() << "no column " << title;
    return 0;
  }
  /// The number in a row and column, parsed exactly.
  double number(std::size_t row, const std::string& title) const {
    double value = 0.0;
    const std::string& field = rows.at(row).at(column(title));
    if (field == "nan") {
      return std::numeric_limits<double>::quiet_NaN();
    }
    EXPECT_EQ(parse_number(field, value), NumberParse::kOk) << title << " = " << field;
    return value;
  }
  const std::string& text(std::size_t row, const std::string& title) const {
    return rows.at(row).at(column(title));
  }
};

inline CsvTable parse_csv(const std::string& text) {
  CsvTable table;
  CsvReader reader(text);
  bool header = true;
  for (;;) {
    const CsvReadStatus status = reader.next();
    if (status == CsvReadStatus::kEnd) {
      break;
    }
    if (status == CsvReadStatus::kError) {
      ADD_FAILURE() << "CSV output does not parse: " << reader.error();
      break;
    }
    std::vector<std::string> fields(reader.fields().begin(), reader.fields().end());
    if (header) {
      table.titles = std::move(fields);
      header = false;
    } else {
      EXPECT_EQ(fields.size(), table.titles.size());
      table.rows.push_back(std::move(fields));
    }
  }
  return table;
}

}  // namespace tmbs::cli::testing
