// Headers of any width: repeated pass-through names are renamed uniquely in linear time, by
// lengths (the batch row engine) and trajectory (its own reader), and --columns names any of
// them.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// The names a header of `count` pass-through columns all named c gets: c, in_c, in2_c, ...
std::vector<std::string> expected_copies(std::size_t count) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < count; ++k) {
    names.push_back(k == 0 ? "c" : (k == 1 ? "in_c" : fmt::format("in{}_c", k)));
  }
  return names;
}

/// The fields of line `index` of a CSV output whose fields have no commas or quotes (a header
/// of 10^5 titles is longer than the CSV reader's default record bound).
std::vector<std::string> line_fields(const std::string& out, std::size_t index) {
  std::size_t start = 0;
  for (std::size_t k = 0; k < index; ++k) {
    start = out.find('\n', start) + 1;
  }
  const std::string line = out.substr(start, out.find('\n', start) - start);
  std::vector<std::string> fields;
  for (std::size_t at = 0;;) {
    const std::size_t comma = line.find(',', at);
    fields.push_back(line.substr(at, comma == std::string::npos ? comma : comma - at));
    if (comma == std::string::npos) {
      return fields;
    }
    at = comma + 1;
  }
}

/// The header fields of a CSV output (its first line).
std::vector<std::string> header_of(const std::string& out) { return line_fields(out, 0); }

constexpr std::size_t kRepeated = 100000;

// Breaks when the renaming goes back to searching the copies from in_c on for every column
// (O(n^2): 10^5 columns took minutes, beyond the test's timeout), or when it gives a name
// twice or other names than c, in_c, in2_c, ...
TEST(ColumnNames, LengthsRenamesTenToTheFiveRepeatedNamesUniquely) {
  std::string header = "EUx,EUy,EUz,X,Y,Z";
  std::string row = "0.1,0,0,0,0,0";
  for (std::size_t k = 0; k < kRepeated; ++k) {
    header.append(",c");
    row.append(",").append(std::to_string(k));
  }
  const std::string input = write_file("wide.csv", header + "\n" + row + "\n");
  const RunResult wide = run_tmbs("lengths --input '" + input + "' --format csv");
  ASSERT_EQ(wide.status, 0) << wide.err;
  const std::vector<std::string> titles = header_of(wide.out);
  ASSERT_EQ(titles.size(), kRepeated + 19);  // pass-through, pose, L1..L6, CMD1..6, status
  const std::vector<std::string> expected = expected_copies(kRepeated);
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), titles.begin()));
  EXPECT_EQ(std::set<std::string>(titles.begin(), titles.end()).size(), titles.size());
  // The row is the narrow row's, its pass-through fields in place.
  const RunResult narrow = run_tmbs("lengths --pose 0.1,0,0,0,0,0 --format csv");
  ASSERT_EQ(narrow.status, 0) << narrow.err;
  const std::string wide_row = wide.out.substr(wide.out.find('\n') + 1);
  const std::string narrow_row = narrow.out.substr(narrow.out.find('\n') + 1);
  EXPECT_EQ(wide_row.substr(0, 2), "0,");
  EXPECT_TRUE(wide_row.ends_with(narrow_row)) << narrow_row;
  EXPECT_NE(wide_row.find(fmt::format(",{},", kRepeated - 1)), std::string::npos);
}

// Breaks as the test above, for trajectory's own reader (shared renaming), and when its
// pass-through fields leave their columns.
TEST(ColumnNames, TrajectoryRenamesTenToTheFiveRepeatedNamesUniquely) {
  std::string header = "T,EUx,EUy,EUz,X,Y,Z";
  std::string tail;
  for (std::size_t k = 0; k < kRepeated; ++k) {
    header.append(k % 2 == 0 ? ",c" : ",c [in]");
    tail.append(",x");
  }
  std::string input_text = header + "\n";
  for (int r = 0; r < 5; ++r) {
    input_text.append(fmt::format("{},0,0,0,0,0,{}{}\n", 0.01 * r, 0.1 * r, tail));
  }
  const std::string input = write_file("wide_motion.csv", input_text);
  const RunResult run = run_tmbs("trajectory --input '" + input + "' --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> titles = header_of(run.out);
  std::set<std::string> names;
  for (const std::string& title : titles) {
    names.insert(std::string(column_name(title)));
  }
  EXPECT_EQ(names.size(), titles.size());
  const std::vector<std::string> expected = expected_copies(kRepeated);
  for (std::size_t k = 0; k < kRepeated; ++k) {
    ASSERT_EQ(std::string(column_name(titles[k])), expected[k]) << k;
  }
  EXPECT_EQ(titles[1], "in_c [in]");  // the unit stays with its column
  EXPECT_EQ(titles[kRepeated], "T [s]");
  const std::vector<std::string> row = line_fields(run.out, 3);
  ASSERT_EQ(row.size(), titles.size());
  EXPECT_EQ(row[kRepeated - 1], "x");
  EXPECT_EQ(row[kRepeated], "0.02");
  EXPECT_EQ(row.back(), "unchecked");  // computed; no limits were given
}

// Breaks when --columns looks each name up by a linear search (O(n^2) for n names) or
// forgets the names already shown (a name twice is refused).
TEST(ColumnNames, ColumnsOptionNamesTenThousandColumns) {
  std::string header = "EUx,EUy,EUz,X,Y,Z";
  std::string row = "0,0,0,0,0,0";
  std::string wanted;
  constexpr std::size_t kCount = 10000;  // a --columns of 90 kB: within one argument's 128 kB
  const std::vector<std::string> names = expected_copies(kCount);
  for (std::size_t k = 0; k < kCount; ++k) {
    header.append(",c");
    row.append(",").append(std::to_string(k));
  }
  for (std::size_t k = kCount; k-- > 0;) {  // every pass-through column, backwards
    wanted.append(wanted.empty() ? "" : ",").append(names[k]);
  }
  const std::string input = write_file("wide_columns.csv", header + "\n" + row + "\n");
  const std::string columns = write_file("columns.txt", wanted);
  const RunResult run = run_tmbs("lengths --input '" + input +
                                 "' --format csv --columns \"$(cat '" + columns + "'),L1\"");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.titles.size(), kCount + 1);
  EXPECT_EQ(table.titles.front(), names.back());
  EXPECT_EQ(table.rows.at(0).front(), std::to_string(kCount - 1));
  EXPECT_EQ(table.rows.at(0).at(kCount - 1), "0");
  const RunResult twice = run_tmbs("lengths --input '" + input + "' --columns in_c,L1,in_c");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("in_c is named twice"), std::string::npos) << twice.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
