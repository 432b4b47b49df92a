// The list-directed reader: the input rules of the original program, with the cases whose
// answers were checked against gfortran 12 (`READ(*,*) A(1:6)` with A preset to -1).

#include "tmbs/menu/list_directed.hpp"

#include <array>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tmbs::menu {
namespace {

constexpr std::array<RealField, 6> kSix{{{"A1"}, {"A2"}, {"A3"}, {"A4"}, {"A5"}, {"A6"}}};
constexpr std::array<RealField, 3> kThree{{{"EUx"}, {"EUy"}, {"EUz"}}};

/// Reads six reals (preset to -1) from the text, as gfortran's test program did.
std::vector<double> read_six(ListDirectedReader& reader, ReadResult* result = nullptr) {
  std::vector<double> values(6, -1.0);
  const ReadResult r = reader.read_reals(values, kSix);
  if (result != nullptr) {
    *result = r;
  } else {
    EXPECT_TRUE(r.ok()) << r.message;
  }
  return values;
}

using V = std::vector<double>;

TEST(ListDirectedReader, CommasAndBlanksSeparateValues) {
  std::istringstream in("1,2,3,4,5,6\n1 2 3 4 5 6\n1, 2 ,3\t4 ,  5,6\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(reader.line_number(), 3);
}

TEST(ListDirectedReader, AReadTakesLinesAsNeededAndDropsTheRestOfItsLastLine) {
  // gfortran: "1 2 / 3 / 4 5 6 7" over three lines gives 1..6; 7 is dropped.
  std::istringstream in("1 2\n3\n4 5 6 7\n8,9,10,11,12,13\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(reader.line_number(), 3);
  EXPECT_EQ(read_six(reader), V({8, 9, 10, 11, 12, 13}));  // the next read starts afresh
}

TEST(ListDirectedReader, BlankLinesInsideAReadAreSkipped) {
  std::istringstream in("1\n\n2\n3 4 5 6\n");  // gfortran: 1..6
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
}

TEST(ListDirectedReader, RepeatCounts) {
  std::istringstream in("6*160.\n2*,3*9,4\n3*\n1,2,3\n7*5\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({160, 160, 160, 160, 160, 160}));
  EXPECT_EQ(read_six(reader), V({-1, -1, 9, 9, 9, 4}));   // gfortran
  EXPECT_EQ(read_six(reader), V({-1, -1, -1, 1, 2, 3}));  // gfortran: r* is r nulls
  EXPECT_EQ(read_six(reader), V({5, 5, 5, 5, 5, 5}));     // the seventh is dropped
}

TEST(ListDirectedReader, NullValuesKeepThePreviousValues) {
  // All as gfortran reads them. A comma at the start of a read is a null value; a comma that
  // opens a continuation line after a value is only a separator; a comma that ends a line
  // followed by one that opens the next is a null value.
  std::istringstream in(
      ",1,2,3,4,5,6\n"
      "1,,2/\n"
      "1,2\n,3,4,5,6\n"
      "1,2,\n,3,4,5\n"
      ", ,1 ,, 2,3,4,5\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({-1, 1, 2, 3, 4, 5}));
  EXPECT_EQ(read_six(reader), V({1, -1, 2, -1, -1, -1}));
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(read_six(reader), V({1, 2, -1, 3, 4, 5}));
  EXPECT_EQ(read_six(reader), V({-1, -1, 1, -1, 2, 3}));
}

TEST(ListDirectedReader, ATrailingCommaContinuesOnTheNextLine) {
  // gfortran reads ",0.1," into three variables as (null, 0.1, the next line's first value);
  // ",0.1,," or ",0.1/" changes only the second.
  std::istringstream in(",0.1,\n5\n,0.1,,\n,0.1/\n");
  ListDirectedReader reader(in);
  std::array<double, 3> values{7, 8, 9};
  ASSERT_TRUE(reader.read_reals(values, kThree).ok());
  EXPECT_EQ(values, (std::array<double, 3>{7, 0.1, 5}));
  values = {7, 8, 9};
  ASSERT_TRUE(reader.read_reals(values, kThree).ok());
  EXPECT_EQ(values, (std::array<double, 3>{7, 0.1, 9}));
  values = {7, 8, 9};
  ASSERT_TRUE(reader.read_reals(values, kThree).ok());
  EXPECT_EQ(values, (std::array<double, 3>{7, 0.1, 9}));
}

TEST(ListDirectedReader, SlashEndsTheRead) {
  std::istringstream in("1/\n/\n1 2/ 3 4 5 6\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, -1, -1, -1, -1, -1}));
  EXPECT_EQ(read_six(reader), V({-1, -1, -1, -1, -1, -1}));
  EXPECT_EQ(read_six(reader), V({1, 2, -1, -1, -1, -1}));
}

TEST(ListDirectedReader, FortranRealForms) {
  std::istringstream in("160. .5 -1 +2.5 1.5E3 1.5e-3\n1.5D3 1.5d-3 1d0 -0.0 7 1.E1\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({160, 0.5, -1, 2.5, 1500, 0.0015}));
  EXPECT_EQ(read_six(reader), V({1500, 0.0015, 1, 0, 7, 10}));
}

TEST(ListDirectedReader, AnExponentWithoutItsLetterAsGfortranReadsIt) {
  // gfortran (and VAX FORTRAN) read a sign after the mantissa as the start of the exponent:
  // `1.0+1` is 10.0 (checked against gfortran 12's READ(5,*)).
  std::istringstream in("1.0+1 1.0-1 1+2 -2.5-3 +.5+0 1.0d+1\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({10, 0.1, 100, -0.0025, 0.5, 10}));
}

TEST(ListDirectedReader, AUtf8ByteOrderMarkAtTheStartIsSkipped) {
  std::istringstream in(
      "\xEF\xBB\xBF"
      "1,2,3,4,5,6\n\xEF\xBB\xBF"
      "1\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
  // Only at the start of the input: later it is an answer's bytes, and refused.
  ReadResult result;
  read_six(reader, &result);
  EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput);
  EXPECT_EQ(result.message, "expected a number for A1, got \"\\xef\\xbb\\xbf1\"");
}

TEST(ListDirectedReader, CarriageReturnsAndTabsAreBlanks) {
  std::istringstream in("1,2,3\r\n4\t5\t6\r\n");
  ListDirectedReader reader(in);
  EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
}

TEST(ListDirectedReader, RejectsGarbageNamingTheFieldAndQuotingTheToken) {
  struct Case {
    std::string input;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"0.349,abc,0\n", "expected a number for EUy, got \"abc\""},
      {"NaN 0 0\n", "expected a finite number for EUx, got \"NaN\""},
      {"0 -inf 0\n", "expected a finite number for EUy, got \"-inf\""},
      {"0 0 Infinity\n", "expected a finite number for EUz, got \"Infinity\""},
      {"1e400 0 0\n", "expected a number within double precision range for EUx, got \"1e400\""},
      {"1.5.3 0 0\n", "expected a number for EUx, got \"1.5.3\""},
      {"1e 0 0\n", "expected a number for EUx, got \"1e\""},
      {". 0 0\n", "expected a number for EUx, got \".\""},
      {"1.5++3 0 0\n", "expected a number for EUx, got \"1.5++3\""},
      {"1.5+ 0 0\n", "expected a number for EUx, got \"1.5+\""},
      {"1.5e+3+1 0 0\n", "expected a number for EUx, got \"1.5e+3+1\""},
      {"0 0 'x'\n", "expected a number for EUz, got \"'x'\""},
      {"0*5 0 0\n", "expected a repeat count (a positive integer) before '*', got \"0*5\""},
      {"x*5 0 0\n", "expected a repeat count (a positive integer) before '*', got \"x*5\""},
      {"2*abc\n", "expected a number for EUx, got \"abc\""},
      {std::string("1 \x01\xff 3\n"), "expected a number for EUy, got \"\\x01\\xff\""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.input);
    std::istringstream in(c.input);
    ListDirectedReader reader(in);
    std::array<double, 3> values{7, 8, 9};
    const ReadResult result = reader.read_reals(values, kThree);
    EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput);
    EXPECT_EQ(result.message, c.message);
    EXPECT_EQ(result.line, 1);
    EXPECT_EQ(values, (std::array<double, 3>{7, 8, 9})) << "a failed read changes nothing";
  }
}

TEST(ListDirectedReader, ReportsTheLineOfTheBadToken) {
  std::istringstream in("1 2\n\n3 x\n");
  ListDirectedReader reader(in);
  ReadResult result;
  read_six(reader, &result);
  EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput);
  EXPECT_EQ(result.line, 3);
}

TEST(ListDirectedReader, PositiveFieldsRejectZeroAndNegatives) {
  constexpr std::array<RealField, 2> fields{
      {{"L1", RealDomain::kPositive}, {"L2", RealDomain::kPositive}}};
  for (const std::string text : {"160 0\n", "160 -1\n", "160 -0.0\n"}) {
    std::istringstream in(text);
    ListDirectedReader reader(in);
    std::array<double, 2> values{1, 1};
    const ReadResult result = reader.read_reals(values, fields);
    EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput) << text;
    EXPECT_EQ(result.message.rfind("expected a positive number for L2, got ", 0), 0U)
        << result.message;
  }
  std::istringstream in("160 1e-300\n");
  ListDirectedReader reader(in);
  std::array<double, 2> values{1, 1};
  EXPECT_TRUE(reader.read_reals(values, fields).ok());
}

TEST(ListDirectedReader, EndOfInputIsAResultNotAHang) {
  {
    std::istringstream in("");
    ListDirectedReader reader(in);
    ReadResult result;
    read_six(reader, &result);
    EXPECT_EQ(result.kind, ReadResult::Kind::kEndOfInput);
  }
  {
    std::istringstream in("1 2 3\n");  // a truncated read
    ListDirectedReader reader(in);
    ReadResult result;
    const V values = read_six(reader, &result);
    EXPECT_EQ(result.kind, ReadResult::Kind::kEndOfInput);
    EXPECT_EQ(result.line, 1);
    EXPECT_EQ(values, V({-1, -1, -1, -1, -1, -1}));
  }
  {
    std::istringstream in("1 2 3 4 5 6");  // a last line without a newline is a line
    ListDirectedReader reader(in);
    EXPECT_EQ(read_six(reader), V({1, 2, 3, 4, 5, 6}));
    ReadResult result;
    read_six(reader, &result);
    EXPECT_EQ(result.kind, ReadResult::Kind::kEndOfInput);
    EXPECT_EQ(reader.read_pause().kind, ReadResult::Kind::kEndOfInput);
  }
}

TEST(ListDirectedReader, IntegersAcceptOnlyIntegers) {
  std::istringstream in("5\n+3 9\n-2,\n,\n/\n1.5\n2147483648\n1e3\n6*\n4*7\n");
  ListDirectedReader reader(in);
  int value = 0;
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());
  EXPECT_EQ(value, 5);
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());
  EXPECT_EQ(value, 3);
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());
  EXPECT_EQ(value, -2);
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());  // a null value keeps it
  EXPECT_EQ(value, -2);
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());  // so does a slash
  EXPECT_EQ(value, -2);
  for (const char* bad : {"\"1.5\"", "\"2147483648\"", "\"1e3\""}) {
    const ReadResult result = reader.read_integer(value, "the menu choice");
    EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput);
    EXPECT_EQ(result.message, std::string("expected an integer for the menu choice, got ") + bad);
    EXPECT_EQ(value, -2);
  }
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());  // 6* is six nulls
  EXPECT_EQ(value, -2);
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());
  EXPECT_EQ(value, 7);
}

TEST(ListDirectedReader, APauseReadsOneWholeLine) {
  std::istringstream in("anything at all, 1 2 3 / *\n\n4\n");
  ListDirectedReader reader(in);
  EXPECT_TRUE(reader.read_pause().ok());
  EXPECT_TRUE(reader.read_pause().ok());
  int value = 0;
  ASSERT_TRUE(reader.read_integer(value, "the menu choice").ok());
  EXPECT_EQ(value, 4);
  EXPECT_EQ(reader.line_number(), 3);
}

TEST(ListDirectedReader, ALineBeyondTheCapIsAnErrorWithBoundedMemory) {
  const std::string long_line(100, '1');
  std::istringstream in(long_line + "\n");
  ListDirectedReader reader(in, 64);
  int value = 0;
  const ReadResult result = reader.read_integer(value, "the menu choice");
  EXPECT_EQ(result.kind, ReadResult::Kind::kBadInput);
  EXPECT_EQ(result.message, "line longer than 64 characters");
  EXPECT_EQ(result.line, 1);
  std::istringstream pause_in(std::string(65, ' ') + "\n");
  ListDirectedReader pause_reader(pause_in, 64);
  EXPECT_EQ(pause_reader.read_pause().kind, ReadResult::Kind::kBadInput);
  std::istringstream fits(std::string(64, ' ') + "\n");
  ListDirectedReader fits_reader(fits, 64);
  EXPECT_TRUE(fits_reader.read_pause().ok());
}

TEST(ListDirectedReader, QuotesLongTokensShortened) {
  EXPECT_EQ(quote_token(std::string(50, 'a')), "\"" + std::string(40, 'a') + "...\"");
  EXPECT_EQ(quote_token("a\"b\\c"), "\"a\\\"b\\\\c\"");
}

TEST(FortranIntegerSyntax, TakesASignAndDigitsWithinInt) {
  int integer = 0;
  EXPECT_TRUE(parse_fortran_integer("-2147483648", integer));
  EXPECT_EQ(integer, std::numeric_limits<int>::min());
  EXPECT_FALSE(parse_fortran_integer("+-1", integer));
  EXPECT_FALSE(parse_fortran_integer("", integer));
}

}  // namespace
}  // namespace tmbs::menu
