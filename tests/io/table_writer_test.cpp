#include "tmbs/io/table_writer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tmbs/io/csv_reader.hpp"

namespace tmbs::io {
namespace {

/// What a stream holds from its start.
std::string read_back(std::FILE* file) {
  std::rewind(file);
  std::string text;
  char chunk[4096];
  std::size_t count = 0;
  while ((count = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    text.append(chunk, count);
  }
  return text;
}

/// Writes rows with a TableWriter into a string (`shown` as the writer takes it).
std::string write_table(OutputFormat format, std::vector<Column> columns,
                        const std::vector<std::vector<Cell>>& rows,
                        std::vector<std::size_t> shown = {}) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  {
    TableWriter writer(file.get(), format, std::move(columns), std::move(shown));
    for (const auto& row : rows) {
      writer.write_row(row);
    }
  }
  return read_back(file.get());
}

/// Doubles of every kind: random bit patterns (all exponents), subnormals, extremes, -0.
std::vector<double> awkward_doubles() {
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                1.0 / 3.0,
                                160.0033,
                                153.73 - 28.0,
                                1e300,
                                -1e-300,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                9007199254740993.0};
  std::mt19937_64 random(5);  // fixed seed
  while (values.size() < 3000) {
    const double value = std::bit_cast<double>(random());
    if (std::isfinite(value)) {
      values.push_back(value);
    }
  }
  return values;
}

TEST(TableWriter, JsonParsesBackBitForBit) {
  const std::vector<double> values = awkward_doubles();
  std::vector<std::vector<Cell>> rows;
  for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
    rows.push_back({values[i], values[i + 1], static_cast<long long>(i), std::string_view("ok")});
  }
  const std::string text = write_table(
      OutputFormat::kJson, {{"a", "in"}, {"b", "rad"}, {"n", ""}, {"status", ""}}, rows);
  const nlohmann::json json = nlohmann::json::parse(text);
  ASSERT_EQ(json.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double a = json[r].at("a").get<double>();
    const double b = json[r].at("b").get<double>();
    // Bit for bit, which also tells -0 from 0.
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(values[2 * r]))
        << values[2 * r];
    EXPECT_EQ(std::bit_cast<std::uint64_t>(b), std::bit_cast<std::uint64_t>(values[2 * r + 1]));
    EXPECT_EQ(json[r].at("n").get<long long>(), static_cast<long long>(2 * r));
  }
}

TEST(TableWriter, CsvParsesBackBitForBit) {
  const std::vector<double> values = awkward_doubles();
  std::vector<std::vector<Cell>> rows;
  for (const double value : values) {
    rows.push_back({value});
  }
  const std::string text = write_table(OutputFormat::kCsv, {{"L1", "in"}}, rows);
  CsvReader reader(text);
  ASSERT_EQ(reader.next(), CsvReadStatus::kRecord);
  EXPECT_EQ(reader.fields()[0], "L1 [in]");
  for (const double value : values) {
    ASSERT_EQ(reader.next(), CsvReadStatus::kRecord);
    double parsed = 0.0;
    ASSERT_EQ(parse_number(reader.fields()[0], parsed), NumberParse::kOk) << reader.fields()[0];
    EXPECT_EQ(std::bit_cast<std::uint64_t>(parsed), std::bit_cast<std::uint64_t>(value));
  }
  EXPECT_EQ(reader.next(), CsvReadStatus::kEnd);
}

TEST(TableWriter, JsonEscapesStringsAndWritesNullForNonFinite) {
  const std::string awkward = std::string("quote \" backslash \\ tab \t newline \n nul ") + '\0' +
                              " bell \a utf-8 \xc2\xb0";
  const std::string text =
      write_table(OutputFormat::kJson, {{"text", ""}, {"x", ""}, {"flag", ""}},
                  {{std::string_view(awkward), std::numeric_limits<double>::quiet_NaN(), true},
                   {std::string_view(""), -std::numeric_limits<double>::infinity(), false}});
  const nlohmann::json json = nlohmann::json::parse(text);
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0].at("text").get<std::string>(), awkward);
  EXPECT_TRUE(json[0].at("x").is_null());
  EXPECT_TRUE(json[1].at("x").is_null());
  EXPECT_EQ(json[0].at("flag"), true);
  EXPECT_EQ(json[1].at("flag"), false);
}

TEST(TableWriter, AnEmptyTableIsAValidDocument) {
  EXPECT_EQ(nlohmann::json::parse(write_table(OutputFormat::kJson, {{"a", ""}}, {})).size(), 0u);
  EXPECT_EQ(write_table(OutputFormat::kCsv, {{"a", "in"}, {"b", ""}}, {}), "a [in],b\n");
}

TEST(TableWriter, CsvWritesNonFiniteAsWordsAndQuotesTextThatNeedsIt) {
  const std::string text =
      write_table(OutputFormat::kCsv, {{"x", ""}, {"note", ""}},
                  {{std::numeric_limits<double>::quiet_NaN(), std::string_view("a, \"b\"")},
                   {-std::numeric_limits<double>::infinity(), std::string_view("plain")}});
  EXPECT_EQ(text, "x,note\nnan,\"a, \"\"b\"\"\"\n-inf,plain\n");
}

TEST(TableWriter, TextIsAlignedInColumns) {
  const std::string text =
      write_table(OutputFormat::kText, {{"L1", "in", 4}, {"residual", "in^2", 3, true}, {"n", ""}},
                  {{136.60191148148144, 3.6e-12, 6LL}, {-2.5, 0.0, 12LL}});
  EXPECT_EQ(text,
            "     L1 [in] residual [in^2]            n\n"
            "    136.6019       3.600e-12            6\n"
            "     -2.5000       0.000e+00           12\n");
}

// The columns shown, in the order asked, the same in every format; the cells not shown are
// still given (whole rows) and left out.
TEST(TableWriter, ShowsTheChosenColumnsInTheirOrder) {
  const std::vector<Column> columns = {{"a", "in", 2}, {"b", ""}, {"status", ""}};
  const std::vector<std::vector<Cell>> rows = {{1.5, 7LL, std::string_view("ok")},
                                               {-2.25, 8LL, std::string_view("bad")}};
  EXPECT_EQ(write_table(OutputFormat::kCsv, columns, rows, {2, 0}),
            "status,a [in]\nok,1.5\nbad,-2.25\n");
  const nlohmann::json json =
      nlohmann::json::parse(write_table(OutputFormat::kJson, columns, rows, {1}));
  ASSERT_EQ(json.size(), 2U);
  EXPECT_EQ(json[0].size(), 1U) << json;
  EXPECT_EQ(json[1].at("b").get<long long>(), 8);
  EXPECT_EQ(write_table(OutputFormat::kText, columns, rows, {2, 0}),
            "      status       a [in]\n"
            "          ok         1.50\n"
            "         bad        -2.25\n");
  // No selection (or only positions past the columns): every column.
  EXPECT_EQ(write_table(OutputFormat::kCsv, columns, rows, {}),
            write_table(OutputFormat::kCsv, columns, rows, {7}));
}

// A text column is as wide as the widest of its first rows' values, so that a long
// pass-through field or a large number keeps the columns aligned; width is counted in UTF-8
// characters, not bytes.
TEST(TableWriter, TextWidthsFitTheFirstRows) {
  const std::string label = "a label longer than twelve";
  const std::string degrees = "12\xc2\xb0";  // "12°": 4 bytes, 3 characters
  const std::string text = write_table(OutputFormat::kText, {{"label", ""}, {"x", "in", 1}},
                                       {{std::string_view("b"), 1.0},
                                        {std::string_view(label), 123456789012345.0},
                                        {std::string_view(degrees), -1.0}});
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> out;
    for (std::size_t start = 0, end = 0; (end = text.find('\n', start)) != std::string::npos;
         start = end + 1) {
      out.push_back(text.substr(start, end - start));
    }
    return out;
  }();
  ASSERT_EQ(lines.size(), 4U) << text;
  // Each line: the label right-aligned in the label's width, a space, the number in its own.
  const std::size_t label_width = label.size();
  const std::size_t x_width = std::string("123456789012345.0").size();
  EXPECT_EQ(lines[0], std::string(label_width - 5, ' ') + "label " + std::string(x_width - 6, ' ') +
                          "x [in]");
  EXPECT_EQ(lines[1],
            std::string(label_width - 1, ' ') + "b " + std::string(x_width - 3, ' ') + "1.0");
  EXPECT_EQ(lines[2], label + " 123456789012345.0");
  EXPECT_EQ(lines[3], std::string(label_width - 3, ' ') + degrees + " " +
                          std::string(x_width - 4, ' ') + "-1.0");
}

// The rows held back for the widths go out at a flush (a terminal sees each row at once), and
// those after it keep the widths then fixed; an empty text table still has its header.
TEST(TableWriter, AFlushFixesTheTextWidths) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  TableWriter writer(file.get(), OutputFormat::kText, {{"n", ""}});
  writer.write_row({7LL});
  EXPECT_EQ(read_back(file.get()), "") << "held back until a flush or kTextProbeRows rows";
  writer.flush();
  EXPECT_EQ(read_back(file.get()), "           n\n           7\n");
  writer.write_row({12345678901234567LL});  // wider than the column: written whole, unaligned
  writer.finish();
  EXPECT_EQ(read_back(file.get()), "           n\n           7\n12345678901234567\n");
  EXPECT_EQ(write_table(OutputFormat::kText, {{"a", "in"}, {"b", ""}}, {}),
            "      a [in]            b\n");
}

// Widths come from the first kTextProbeRows rows: a wider value after them is not held for.
TEST(TableWriter, TextHoldsBackAtMostTheProbeRows) {
  std::vector<std::vector<Cell>> rows(TableWriter::kTextProbeRows, std::vector<Cell>{1LL});
  rows.push_back({1234567890123456LL});
  const std::string text = write_table(OutputFormat::kText, {{"n", ""}}, rows);
  EXPECT_EQ(text.substr(0, 26), "           n\n           1\n");
  EXPECT_NE(text.find("\n1234567890123456\n"), std::string::npos) << text;
}

TEST(TableWriter, ManyRowsStreamThroughTheBuffer) {
  // More than the 64 KiB flush threshold, so the output is written in several pieces.
  std::vector<std::vector<Cell>> rows;
  for (int i = 0; i < 20000; ++i) {
    rows.push_back({static_cast<double>(i) * 0.1});
  }
  const nlohmann::json json =
      nlohmann::json::parse(write_table(OutputFormat::kJson, {{"t", "s"}}, rows));
  ASSERT_EQ(json.size(), rows.size());
  EXPECT_EQ(json[19999].at("t").get<double>(), 19999 * 0.1);
}

TEST(TableWriter, ParsesFormatNames) {
  OutputFormat format = OutputFormat::kText;
  EXPECT_TRUE(parse_output_format("json", format));
  EXPECT_EQ(format, OutputFormat::kJson);
  EXPECT_TRUE(parse_output_format("csv", format));
  EXPECT_EQ(format, OutputFormat::kCsv);
  EXPECT_FALSE(parse_output_format("xml", format));
}

// A cell with no value by design: "-" in text, an empty CSV field, JSON null; never "nan".
TEST(TableWriter, NoValueIsWrittenAsNoNumber) {
  const std::vector<std::vector<Cell>> rows = {{kNoValue, 1.5, std::string_view("ok")}};
  const std::vector<Column> columns = {{"a", "in"}, {"b", "in"}, {"status", ""}};
  EXPECT_EQ(write_table(OutputFormat::kCsv, columns, rows), "a [in],b [in],status\n,1.5,ok\n");
  const nlohmann::json json =
      nlohmann::json::parse(write_table(OutputFormat::kJson, columns, rows));
  ASSERT_EQ(json.size(), 1U);
  EXPECT_TRUE(json[0].at("a").is_null());
  EXPECT_EQ(json[0].at("b").get<double>(), 1.5);
  const std::string text = write_table(OutputFormat::kText, columns, rows);
  const std::string row = text.substr(text.find('\n') + 1);
  EXPECT_EQ(row.substr(0, row.find_first_not_of(' ')).size() + 1, 12U)
      << text;  // "-" right-aligned
  EXPECT_EQ(row[11], '-') << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

}  // namespace
}  // namespace tmbs::io
