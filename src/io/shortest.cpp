// Doubles in their shortest round-trip text, laid out as std::to_chars lays them, without its
// cost: the digits from Dragonbox (fmt's, as fmt uses it for "{}"), turned into characters
// eight at a time in one 64-bit register and stored as whole words.

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the digit words are stored with their first character at the lowest address");

__extension__ using Word128 = unsigned __int128;  // 16 characters, the first in the low byte

/// Below 2^53 every integer is a double, so an integer's shortest digits are its exact digits
/// and std::to_chars makes the choices write_shortest makes; from there on it decides itself.
constexpr double kFastLimit = 9007199254740992.0;

/// The number of decimal digits of value >= 1.
int decimal_digit_count(std::uint64_t value) {
  static constexpr std::array<std::uint64_t, 20> kPowers = [] {
    std::array<std::uint64_t, 20> powers{};
    std::uint64_t power = 1;
    for (std::uint64_t& entry : powers) {
      entry = power;
      power *= 10;
    }
    return powers;
  }();
  // At least floor(bits log10(2)) digits (1233 / 4096 ~ log10(2)); one more from 10^that on.
  const int bits = 64 - std::countl_zero(value);
  const int at_least = (bits * 1233) >> 12;
  return at_least + (value >= kPowers[static_cast<std::size_t>(at_least)] ? 1 : 0);
}

/// The 8 digits of value < 10^8 (leading zeros included) as characters, the first in the low
/// byte. Each step splits every lane of the word in two: 4 + 4 digits in 32-bit lanes, 2 + 2
/// in 16-bit lanes, 1 + 1 in bytes. The quotients are multiplications by reciprocals, exact in
/// these ranges: floor(x / 100) = (x 10486) >> 20 for x < 10^4 (the error x 2.3e-7 stays below
/// the 0.01 gap to the next integer), floor(y / 10) = (y 103) >> 10 for y < 100 (error
/// y 5.9e-4 below 0.1); no lane carries into the next.
std::uint64_t digit_word(std::uint32_t value) {
  const std::uint64_t fours = (value / 10000) | (std::uint64_t{value % 10000} << 32);
  const std::uint64_t hundreds = ((fours * 10486) >> 20) & 0x0000007F0000007FULL;
  const std::uint64_t twos = hundreds | ((fours - hundreds * 100) << 16);
  const std::uint64_t tens = ((twos * 103) >> 10) & 0x000F000F000F000FULL;
  const std::uint64_t ones = tens | ((twos - tens * 10) << 8);
  return ones | 0x3030303030303030ULL;
}

void store(char* out, Word128 word) { std::memcpy(out, &word, sizeof word); }

}  // namespace

char* write_shortest(char* out, double value) {
  if (std::isnan(value)) {
    std::memcpy(out, "nan", 3);
    return out + 3;
  }
  if (std::signbit(value)) {
    *out++ = '-';
    value = -value;
  }
  if (value == 0.0) {
    *out = '0';
    return out + 1;
  }
  if (!(value < kFastLimit)) {  // large numbers and infinity: rare
    return std::to_chars(out, out + kShortestRoom - 1, value).ptr;
  }
  // The shortest decimal significand and exponent that read back to `value` (the closest to
  // it of those): value = significand 10^exponent, with at most 17 digits.
  const auto decimal = fmt::detail::dragonbox::to_decimal(value);
  std::uint64_t significand = decimal.significand;
  int exponent = decimal.exponent;
  while (significand % 10 == 0) {
    significand /= 10;
    ++exponent;
  }
  const int count = decimal_digit_count(significand);
  // The digits: the first character `lead` and the other count - 1 in `rest`.
  constexpr std::uint64_t kTen8 = 100000000;
  const std::uint64_t top = significand / kTen8;
  const Word128 sixteen =
      Word128{digit_word(static_cast<std::uint32_t>(top % kTen8))} |
      (Word128{digit_word(static_cast<std::uint32_t>(significand % kTen8))} << 64);
  char lead = static_cast<char>('0' + top / kTen8);
  Word128 rest = sixteen;
  if (count <= 16) {
    const Word128 digits = sixteen >> (8 * (16 - count));  // the leading zeros dropped
    lead = static_cast<char>(digits & 0xFF);
    rest = digits >> 8;
  }
  const int point = exponent + count - 1;  // the exponent of d.ddd...e+X
  const int exponent_length = count + (count > 1 ? 1 : 0) + (std::abs(point) >= 100 ? 5 : 4);
  const int fixed_length = exponent >= 0 ? count + exponent   // ddd000
                           : point >= 0  ? count + 1          // ddd.ddd
                                         : count + 1 - point;  // 0.000ddd
  if (fixed_length <= exponent_length) {                      // a tie goes to the fixed form
    if (exponent >= 0) {
      out[0] = lead;
      store(out + 1, rest);
      std::memcpy(out + count, "00000000", 8);  // at most 5 zeros: else the exponent is shorter
    } else if (point >= 0) {
      out[0] = lead;
      store(out + 1, rest);
      store(out + point + 2, rest >> (8 * point));
      out[point + 1] = '.';
    } else {
      std::memcpy(out, "0.000000", 8);  // at most 3 zeros: else the exponent is shorter
      out[1 - point] = lead;
      store(out + 2 - point, rest);
    }
    return out + fixed_length;
  }
  out[0] = lead;
  out[1] = '.';
  store(out + 2, rest);
  out += count > 1 ? count + 1 : 1;
  out[0] = 'e';
  out[1] = point < 0 ? '-' : '+';
  const int magnitude = std::abs(point);
  if (magnitude >= 100) {
    out[2] = static_cast<char>('0' + magnitude / 100);
    ++out;
  }
  out[2] = static_cast<char>('0' + magnitude % 100 / 10);
  out[3] = static_cast<char>('0' + magnitude % 10);
  return out + 4;
}

void append_shortest(fmt::memory_buffer& buffer, double value) {
  const std::size_t size = buffer.size();
  buffer.resize(size + kShortestRoom);
  char* const end = write_shortest(buffer.data() + size, value);
  buffer.resize(static_cast<std::size_t>(end - buffer.data()));
}

std::string shortest_text(double value) {
  char text[kShortestRoom];
  return std::string(text, write_shortest(text, value));
}

}  // namespace tmbs::io
