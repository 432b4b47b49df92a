#pragma once
// Command-line tests: running tmbs (run_tmbs.hpp) and reading its CSV output back.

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

#include "run_tmbs.hpp"
#include "tmbs/io/csv_reader.hpp"

namespace tmbs::cli::testing {

using namespace tmbs::io;       // NOLINT: the tests read CSV with the io library
using namespace tmbs::testing;  // NOLINT: run_tmbs, scratch files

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
