#include "tmbs/io/csv_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tmbs/io/table_writer.hpp"

namespace tmbs::io {
namespace {

using Records = std::vector<std::vector<std::string>>;

/// Every record of the reader, or the error message as a one-field record "ERROR <line>: ...".
Records read_all(CsvReader& reader) {
  Records records;
  for (;;) {
    const CsvReadStatus status = reader.next();
    if (status == CsvReadStatus::kEnd) {
      return records;
    }
    if (status == CsvReadStatus::kError) {
      records.push_back({"ERROR " + std::to_string(reader.line()) + ": " + reader.error()});
      return records;
    }
    records.emplace_back(reader.fields().begin(), reader.fields().end());
  }
}

Records read_all(std::string_view text, std::size_t max_record_bytes = kMaxCsvRecordBytes) {
  CsvReader reader(text, max_record_bytes);
  return read_all(reader);
}

TEST(CsvReader, SplitsFieldsAndSkipsCommentsAndBlankLines) {
  const Records records = read_all("# poses\nEUx,EUy\n\n   \n  # indented comment\n1,2\r\n3,\n");
  EXPECT_EQ(records, (Records{{"EUx", "EUy"}, {"1", "2"}, {"3", ""}}));
}

TEST(CsvReader, ReportsTheLineOfEachRecord) {
  CsvReader reader("# c\n\nA\n\"x\ny\"\nB");
  std::vector<std::size_t> lines;
  while (reader.next() == CsvReadStatus::kRecord) {
    lines.push_back(reader.line());
  }
  EXPECT_EQ(lines, (std::vector<std::size_t>{3, 4, 6}));
}

TEST(CsvReader, ReadsQuotedFields) {
  const Records records =
      read_all("\"a,b\",\"say \"\"hi\"\"\",plain\n\"two\nlines\",\"\",\"# not a comment\"\n");
  EXPECT_EQ(records,
            (Records{{"a,b", "say \"hi\"", "plain"}, {"two\nlines", "", "# not a comment"}}));
}

TEST(CsvReader, AQuoteInAnUnquotedFieldIsText) {
  EXPECT_EQ(read_all("a\"b\"c,d\n"), (Records{{"a\"b\"c", "d"}}));
}

TEST(CsvReader, AQuoteInACommentDoesNotSwallowTheNextLines) {
  EXPECT_EQ(read_all("# the \"odd quote\nA\nB\n"), (Records{{"A"}, {"B"}}));
}

TEST(CsvReader, RefusesMalformedQuotes) {
  EXPECT_EQ(read_all("A\n\"open,1\n2\n"),
            (Records{{"A"}, {"ERROR 2: line 2: a quoted field is not closed"}}));
  EXPECT_EQ(read_all("\"a\"b,c\n"),
            (Records{{"ERROR 1: line 1, field 1: text after the closing quote"}}));
}

TEST(CsvReader, ALineLongerThanTheCapIsAnError) {
  const std::string text = "A\n" + std::string(100, '1') + "\nB\n";
  EXPECT_EQ(read_all(text, 64), (Records{{"A"}, {"ERROR 2: line 2 is longer than 64 bytes"}}));
  // A line of exactly the cap is accepted.
  EXPECT_EQ(read_all(std::string(64, 'x'), 64), (Records{{std::string(64, 'x')}}));
}

TEST(CsvReader, ReadsEmptyInput) {
  EXPECT_TRUE(read_all("").empty());
  EXPECT_TRUE(read_all("\n\n# only comments\n").empty());
}

TEST(CsvReader, ReadsAFileLargerThanItsBufferAcrossRefills) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  ASSERT_TRUE(file);
  constexpr int kRows = 200000;  // about 3 MiB: three refills of the 1 MiB chunk
  std::fputs("i,text\n", file.get());
  for (int i = 0; i < kRows; ++i) {
    std::fprintf(file.get(), "%d,\"row, %d\"\n", i, i);
  }
  std::rewind(file.get());
  CsvReader reader(file.get());
  ASSERT_EQ(reader.next(), CsvReadStatus::kRecord);
  int rows = 0;
  while (reader.next() == CsvReadStatus::kRecord) {
    ASSERT_EQ(reader.fields().size(), 2u);
    ASSERT_EQ(reader.fields()[0], std::to_string(rows));
    ASSERT_EQ(reader.fields()[1], "row, " + std::to_string(rows));
    ASSERT_EQ(reader.line(), static_cast<std::size_t>(rows) + 2);
    ++rows;
  }
  EXPECT_EQ(rows, kRows);
  EXPECT_TRUE(reader.error().empty()) << reader.error();
}

TEST(CsvReader, ALongLineInAFileIsAnErrorNotUnboundedMemory) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  ASSERT_TRUE(file);
  const std::string line(3u << 20, '7');  // 3 MiB without a line break
  std::fputs("A\n", file.get());
  std::fputs(line.c_str(), file.get());
  std::rewind(file.get());
  CsvReader reader(file.get());
  ASSERT_EQ(reader.next(), CsvReadStatus::kRecord);
  ASSERT_EQ(reader.next(), CsvReadStatus::kError);
  EXPECT_EQ(reader.error(), "line 2 is longer than 1048576 bytes");
  EXPECT_EQ(reader.next(), CsvReadStatus::kError);  // reading stays stopped
}

TEST(CsvReader, ReadsBackWhatTableWriterWrites) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  ASSERT_TRUE(file);
  const std::vector<std::string> texts = {"plain", "a,b", "say \"hi\"", "two\nlines", "", " x "};
  {
    TableWriter writer(file.get(), OutputFormat::kCsv, {{"id", ""}, {"note", ""}, {"L1", "in"}});
    for (std::size_t i = 0; i < texts.size(); ++i) {
      writer.write_row({static_cast<long long>(i), std::string_view(texts[i]), 0.1 * double(i)});
    }
  }
  std::rewind(file.get());
  CsvReader reader(file.get());
  ASSERT_EQ(reader.next(), CsvReadStatus::kRecord);
  const CsvHeader header(reader.fields());
  EXPECT_EQ(header.find("L1"), 2u);
  EXPECT_EQ(header.title(2), "L1 [in]");
  for (std::size_t i = 0; i < texts.size(); ++i) {
    ASSERT_EQ(reader.next(), CsvReadStatus::kRecord) << reader.error();
    ASSERT_EQ(reader.fields().size(), 3u);
    EXPECT_EQ(reader.fields()[1], texts[i]);
    double value = 0.0;
    ASSERT_EQ(parse_number(reader.fields()[2], value), NumberParse::kOk);
    EXPECT_EQ(value, 0.1 * double(i));  // shortest round-trip form: bit for bit
  }
  EXPECT_EQ(reader.next(), CsvReadStatus::kEnd);
}

TEST(CsvHeader, FindsColumnsByNameWithOrWithoutUnits) {
  const std::vector<std::string_view> titles = {"t [s]", " EUx [rad] ", "L1", "L1 [in]", "x[a]b"};
  const CsvHeader header(titles);
  EXPECT_EQ(header.find("t"), 0u);
  EXPECT_EQ(header.find("EUx"), 1u);
  EXPECT_EQ(header.find("L1"), 2u);
  EXPECT_EQ(header.count("L1"), 2u);
  EXPECT_EQ(header.find("x[a]b"), 4u);
  EXPECT_FALSE(header.find("EUy").has_value());
  EXPECT_EQ(column_unit(" EUx [rad] "), "rad");
  EXPECT_EQ(column_unit("EUx"), "");
  EXPECT_EQ(column_name("LD1 [in/s]"), "LD1");
}

TEST(ParseNumber, ParsesWholeFieldsOnly) {
  double value = 0.0;
  EXPECT_EQ(parse_number("0.349", value), NumberParse::kOk);
  EXPECT_EQ(value, 0.349);
  EXPECT_EQ(parse_number("  -1e-3 ", value), NumberParse::kOk);
  EXPECT_EQ(value, -1e-3);
  EXPECT_EQ(parse_number("+30", value), NumberParse::kOk);
  EXPECT_EQ(value, 30.0);
  EXPECT_EQ(parse_number("160.\r", value), NumberParse::kOk);
  EXPECT_EQ(value, 160.0);
  EXPECT_EQ(parse_number("", value), NumberParse::kEmpty);
  EXPECT_EQ(parse_number("  ", value), NumberParse::kEmpty);
  EXPECT_EQ(parse_number("abc", value), NumberParse::kNotANumber);
  EXPECT_EQ(parse_number("1.5x", value), NumberParse::kNotANumber);
  EXPECT_EQ(parse_number("1 2", value), NumberParse::kNotANumber);
  EXPECT_EQ(parse_number("+-1", value), NumberParse::kNotANumber);
  EXPECT_EQ(parse_number("0x10", value), NumberParse::kNotANumber);
  EXPECT_EQ(parse_number("nan", value), NumberParse::kNonFinite);
  EXPECT_EQ(parse_number("-inf", value), NumberParse::kNonFinite);
  EXPECT_EQ(parse_number("1e999", value), NumberParse::kOutOfRange);
  EXPECT_EQ(parse_number("1e-400", value), NumberParse::kOutOfRange);
}

}  // namespace
}  // namespace tmbs::io

namespace tmbs::io {
namespace {

TEST(CsvReader, AnyBytesGiveRecordsOrAnErrorAndAnEnd) {
  // Random strings over the characters that matter to the reader (fixed seed): every one is
  // read to its end or to an error, with lines that never go back.
  std::mt19937 random(7);
  const std::string alphabet = std::string(",\"\n\r# a1.") + '\0';
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  std::uniform_int_distribution<std::size_t> length(0, 300);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text(length(random), ' ');
    for (char& c : text) {
      c = alphabet[pick(random)];
    }
    CsvReader reader(text, 64);
    std::size_t last_line = 0;
    std::size_t records = 0;
    CsvReadStatus status;
    while ((status = reader.next()) == CsvReadStatus::kRecord) {
      ASSERT_GT(reader.line(), last_line);
      last_line = reader.line();
      ASSERT_LE(++records, text.size() + 1);
    }
    if (status == CsvReadStatus::kError) {
      EXPECT_FALSE(reader.error().empty());
      EXPECT_EQ(reader.next(), CsvReadStatus::kError);
    }
  }
}

}  // namespace
}  // namespace tmbs::io
