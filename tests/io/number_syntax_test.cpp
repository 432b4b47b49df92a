// Numbers as tmbs reads them: the FORTRAN real syntax the menu's answers and the options'
// values share (parse_real, parse_number_list), its agreement with the strict CSV syntax, and
// one wording of every failure for both.

#include "tmbs/io/numbers.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace tmbs::io {
namespace {

/// The shortest round-trip spelling of a double, e.g. "1.5e+03" (std::to_chars's guarantee:
/// it reads back to the same double).
std::string shortest(double value) {
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  return std::string(digits, result.ptr);
}

TEST(ParseReal, ReadsFortranRealConstants) {
  struct Case {
    const char* token;
    double value;
  };
  for (const Case& c :
       {Case{"160.", 160.0}, Case{".5", 0.5}, Case{"-1", -1.0}, Case{"+2.5", 2.5},
        Case{"1.5E3", 1500.0}, Case{"1.5e-3", 1.5e-3}, Case{"1.5D3", 1500.0},
        Case{"1.5d-3", 1.5e-3}, Case{"+.5D+2", 50.0}, Case{"1.0+1", 10.0}, Case{"1.0-1", 0.1},
        Case{"1+2", 100.0}, Case{"-0", -0.0}, Case{"4.9e-324", 4.9e-324}}) {
    double value = -7.0;
    EXPECT_EQ(parse_real(c.token, value), NumberParse::kOk) << c.token;
    EXPECT_EQ(value, c.value) << c.token;
    EXPECT_EQ(std::signbit(value), std::signbit(c.value)) << c.token;
  }
}

TEST(ParseReal, ClassifiesWhatItRefuses) {
  double value = -7.0;
  for (const char* bad :
       {"+",   "-",    "e5", "1e",   "1e+",   "0x10", "1,0",    " 1",  "1 ", "1.5E3.0",
        "--1", "1d5d", "1+", "1-+2", "1e1+1", "+1+",  "1.5+-3", "abc", ".",  "1*2"}) {
    EXPECT_EQ(parse_real(bad, value), NumberParse::kNotANumber) << bad;
  }
  for (const char* non_finite : {"nan", "NaN", "-inf", "+Inf", "Infinity", "nan(0x1)"}) {
    EXPECT_EQ(parse_real(non_finite, value), NumberParse::kNonFinite) << non_finite;
  }
  for (const char* beyond : {"1e309", "-1e309", "1e-400", "1D-400", "1-400", "1.0+400"}) {
    EXPECT_EQ(parse_real(beyond, value), NumberParse::kOutOfRange) << beyond;
  }
  EXPECT_EQ(parse_real("", value), NumberParse::kEmpty);
  EXPECT_EQ(value, -7.0) << "a refused token leaves the value alone";
}

// Every double, written shortest and then respelled as FORTRAN may spell it (D exponent, an
// exponent without its letter, a leading '+'), reads back to the same double; the strict CSV
// parse agrees on the plain spelling. Random bit patterns cover subnormals and both extremes.
TEST(ParseReal, EveryFortranSpellingOfADoubleReadsBackExactly) {
  const std::uint32_t seed = 20240611;
  std::mt19937_64 random(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  int checked = 0;
  while (checked < 20000) {
    const double value = std::bit_cast<double>(random());
    if (!std::isfinite(value)) {
      continue;
    }
    ++checked;
    const std::string plain = shortest(value);
    std::vector<std::string> spellings = {plain};
    if (const auto e = plain.find('e'); e != std::string::npos) {
      std::string d_form = plain;
      d_form[e] = 'D';
      spellings.push_back(d_form);
      spellings.push_back(plain.substr(0, e) + plain.substr(e + 1));  // "1.5+03"
    }
    if (plain.front() != '-') {
      spellings.push_back("+" + plain);
    }
    for (const std::string& spelling : spellings) {
      double read = 0.0;
      ASSERT_EQ(parse_real(spelling, read), NumberParse::kOk) << spelling;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(read), std::bit_cast<std::uint64_t>(value))
          << spelling;
    }
    double strict = 0.0;
    ASSERT_EQ(parse_number(plain, strict), NumberParse::kOk) << plain;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(strict), std::bit_cast<std::uint64_t>(value)) << plain;
  }
}

// The strict CSV syntax and the FORTRAN syntax classify the numbers both can spell alike, so
// that a field and an option value say the same about the same text.
TEST(ParseReal, AgreesWithTheStrictSyntaxOnTheSharedSpellings) {
  for (const char* text : {"1e309", "-1e309", "1e-400", "nan", "-inf", "Infinity", "abc", "1.5x",
                           "+-1", "0.349", "-0", "4.9e-324", "1e308"}) {
    double strict_value = 0.0;
    double fortran_value = 0.0;
    const NumberParse strict = parse_number(text, strict_value);
    const NumberParse fortran = parse_real(text, fortran_value);
    EXPECT_EQ(strict, fortran) << text;
    EXPECT_EQ(describe_number_failure(strict, text), describe_number_failure(fortran, text))
        << text;
  }
  EXPECT_EQ(describe_number_failure(NumberParse::kOutOfRange, "1e-400"),
            "\"1e-400\" is not a number within double precision range");
}

TEST(ParseListItem, SplitsARepeatCount) {
  ListItem item;
  ASSERT_TRUE(parse_list_item("6*1000", item));
  EXPECT_EQ(item.repeat, 6U);
  EXPECT_EQ(item.value, "1000");
  ASSERT_TRUE(parse_list_item("3*", item));
  EXPECT_EQ(item.repeat, 3U);
  EXPECT_EQ(item.value, "");
  ASSERT_TRUE(parse_list_item("2.5", item));
  EXPECT_EQ(item.repeat, 1U);
  EXPECT_EQ(item.value, "2.5");
  for (const char* bad : {"0*5", "x*5", "*5", "-1*5", "+2*5", "99999999999999999999999*1"}) {
    EXPECT_FALSE(parse_list_item(bad, item)) << bad;
  }
}

std::vector<double> six(std::string_view text) {
  std::array<double, 6> values{};
  const Result<void> parsed = parse_values(text, "--forces", values);
  EXPECT_TRUE(parsed) << text << ": " << (parsed ? "" : parsed.message());
  return {values.begin(), values.end()};
}

TEST(ParseValues, TakesTheMenusListSyntax) {
  const std::vector<double> thousand(6, 1000.0);
  EXPECT_EQ(six("1000,1000,1000,1000,1000,1000"), thousand);
  EXPECT_EQ(six("6*1000"), thousand);
  EXPECT_EQ(six("6*1D3"), thousand);
  EXPECT_EQ(six("2*1000,4*1.0+3"), thousand);
  EXPECT_EQ(six("1000 1000\t1000 , 1000,1000  1000"), thousand);
  EXPECT_EQ(six(" 6*1000 "), thousand);
  EXPECT_EQ(six("1,2*2,3*3"), (std::vector<double>{1, 2, 2, 3, 3, 3}));
}

TEST(ParseValues, NamesTheOptionAndTheValue) {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{"1,2,3", "--forces: expected 6 numbers, found 3"},
           Case{"7*1", "--forces: expected 6 numbers, found 7"},
           Case{"1,2,3,4,5,6,7", "--forces: expected 6 numbers, found 7"},
           Case{"   ", "--forces: expected 6 numbers, found 0"},
           Case{"1,2,x,4,5,6", "--forces: value 3 \"x\" is not a number"},
           Case{"2*1,1e-400,3*0",
                "--forces: value 3 \"1e-400\" is not a number within double "
                "precision range"},
           Case{"5*0,nan", "--forces: value 6 \"nan\" is not a finite number"},
           Case{"1,,2,3,4,5", "--forces: value 2 is empty"},
           Case{",1,2,3,4,5", "--forces: value 1 is empty"},
           Case{"1,2,3,4,5,6,", "--forces: value 7 is empty"},
           Case{"0*5,6*1",
                "--forces: value 1 \"0*5\" needs a positive integer repeat count "
                "before '*'"},
           Case{"1,5*",
                "--forces: value 2 \"5*\" has no number after '*' (null values are for "
                "the menu's answers)"},
           Case{"1,2,3,4,5,6/", "--forces: value 6 \"6/\" is not a number"},
       }) {
    std::array<double, 6> values{};
    const Result<void> parsed = parse_values(c.text, "--forces", values);
    ASSERT_FALSE(parsed) << c.text;
    EXPECT_EQ(parsed.message(), c.message) << c.text;
  }
}

TEST(ParseNumberList, CountsBeyondItsRoomWithoutWritingThere) {
  std::array<double, 3> values{-1, -1, -1};
  const Result<std::size_t> count =
      parse_number_list("2*1,18446744073709551615*2", "--levels", std::span<double>(values));
  ASSERT_TRUE(count);
  EXPECT_EQ(*count, std::numeric_limits<std::size_t>::max()) << "saturates, never wraps";
  EXPECT_EQ(values, (std::array<double, 3>{1, 1, 2}));
}

}  // namespace
}  // namespace tmbs::io
