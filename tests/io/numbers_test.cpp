// The number text of tmbs::io: write_shortest must give, character for character, what
// std::to_chars gives for a double (the shortest round-trip text, fixed or exponent form,
// whichever is shorter, fixed on a tie), and parse_number must read back every double it writes.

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
#include <string_view>
#include <vector>

namespace tmbs::io {
namespace {

std::string reference_text(double value) {
  if (std::isnan(value)) {
    return "nan";  // tmbs writes every NaN so (std::to_chars writes "-nan" for a negative one)
  }
  std::array<char, 64> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

std::string shortest_text(double value) {
  std::array<char, kShortestRoom> text{};
  char* const end = write_shortest(text.data(), value);
  return std::string(text.data(), end);
}

/// Counts the values whose text differs from std::to_chars's, and reports the first few.
int count_mismatches(const std::vector<double>& values) {
  int mismatches = 0;
  for (const double value : values) {
    const std::string expected = reference_text(value);
    const std::string written = shortest_text(value);
    if (written != expected && ++mismatches <= 5) {
      ADD_FAILURE() << "bits 0x" << std::hex << std::bit_cast<std::uint64_t>(value) << ": wrote \""
                    << written << "\", std::to_chars \"" << expected << "\"";
    }
  }
  return mismatches;
}

TEST(WriteShortest, MatchesToCharsOnRandomBitPatterns) {
  std::mt19937_64 random(20261213);  // fixed seed
  std::vector<double> values;
  while (values.size() < 1000000) {
    const double value = std::bit_cast<double>(random());
    if (std::isfinite(value)) {
      values.push_back(value);
    }
  }
  EXPECT_EQ(count_mismatches(values), 0);
}

TEST(WriteShortest, MatchesToCharsOnTheMagnitudesOfTmbsResults) {
  // What tables hold: lengths, rates, forces and powers of every sign from 1e-9 to 1e9, and
  // numbers of a few decimals as people type them (where the form is often a tie).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> decade(-9, 9);
  std::uniform_int_distribution<long long> integer(-99999999, 99999999);
  std::uniform_int_distribution<int> decimals(0, 12);
  std::vector<double> values;
  for (int n = 0; n < 500000; ++n) {
    values.push_back(unit(random) * std::pow(10.0, decade(random)));
    values.push_back(static_cast<double>(integer(random)) * std::pow(10.0, -decimals(random)));
  }
  EXPECT_EQ(count_mismatches(values), 0);
}

TEST(WriteShortest, MatchesToCharsAtTheEdges) {
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::epsilon(),
                                1234500000.0,  // a tie of fixed and exponent form (10 chars)
                                0.001,         // a tie (5 chars)
                                0.0001,        // exponent form is shorter
                                123456789012345.0,
                                0.1,
                                1.0 / 3.0,
                                160.0033};
  // Powers of ten and of two with their neighbours: the ends of the decimal and binary
  // intervals (2^53, where write_shortest hands over to std::to_chars, among them).
  for (int k = -325; k <= 309; ++k) {
    const double power = std::pow(10.0, k);
    values.push_back(power);
    values.push_back(std::nextafter(power, 0.0));
    values.push_back(std::nextafter(power, std::numeric_limits<double>::infinity()));
  }
  for (int k = -1074; k <= 1023; ++k) {
    const double power = std::ldexp(1.0, k);
    values.push_back(power);
    values.push_back(-std::nextafter(power, 0.0));
    values.push_back(std::nextafter(power, std::numeric_limits<double>::infinity()));
  }
  // Every integer to 10^5 and every multiple of 1e-3 to 100 (sample times, typed inputs).
  for (int k = 0; k <= 100000; ++k) {
    values.push_back(static_cast<double>(k));
    values.push_back(1e-3 * static_cast<double>(k));
    values.push_back(static_cast<double>(k) / 1000.0);
  }
  EXPECT_EQ(count_mismatches(values), 0);
}

TEST(WriteShortest, ReadsBackBitForBit) {
  std::mt19937_64 random(11);
  for (int n = 0; n < 100000; ++n) {
    const double value = std::bit_cast<double>(random());
    if (!std::isfinite(value)) {
      continue;
    }
    double read = 0.0;
    ASSERT_EQ(parse_number(shortest_text(value), read), NumberParse::kOk);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read), std::bit_cast<std::uint64_t>(value));
  }
}

TEST(AppendShortest, AppendsTheTextAfterWhatTheBufferHolds) {
  fmt::memory_buffer buffer;
  buffer.append(std::string_view("x="));
  append_shortest(buffer, -0.25);
  buffer.push_back(',');
  append_shortest(buffer, 1e-7);
  buffer.push_back(',');
  append_shortest(buffer, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(std::string_view(buffer.data(), buffer.size()), "x=-0.25,1e-07,nan");
}

}  // namespace
}  // namespace tmbs::io
