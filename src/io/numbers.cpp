#include "tmbs/io/numbers.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace tmbs::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_exponent_letter(char c) { return c == 'e' || c == 'E' || c == 'd' || c == 'D'; }
/// What separates the values of an option's list, besides a comma.
bool is_list_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// Whether a token spells NaN or Inf the way C, FORTRAN or a spreadsheet would.
bool looks_non_finite(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) {
    token.remove_prefix(1);
  }
  std::string lower;
  for (const char c : token.substr(0, 3)) {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return lower == "nan" || lower == "inf";
}

/// Whether the token has the form of a FORTRAN real constant (finite or not in value).
bool is_fortran_real_syntax(std::string_view token) {
  std::size_t i = 0;
  const std::size_t n = token.size();
  const auto is_sign = [&](std::size_t k) { return k < n && (token[k] == '+' || token[k] == '-'); };
  if (is_sign(i)) {
    ++i;
  }
  std::size_t mantissa_digits = 0;
  while (i < n && is_digit(token[i])) {
    ++i;
    ++mantissa_digits;
  }
  if (i < n && token[i] == '.') {
    ++i;
    while (i < n && is_digit(token[i])) {
      ++i;
      ++mantissa_digits;
    }
  }
  if (mantissa_digits == 0) {
    return false;
  }
  // The exponent: a letter E or D with an optional sign, or (as gfortran and VAX FORTRAN read
  // list-directed input) a sign alone: `1.0+1` is 10.0, `1.0-1` is 0.1.
  const bool letter = i < n && is_exponent_letter(token[i]);
  if (letter || is_sign(i)) {
    if (letter) {
      ++i;
    }
    if (is_sign(i)) {
      ++i;
    }
    std::size_t exponent_digits = 0;
    while (i < n && is_digit(token[i])) {
      ++i;
      ++exponent_digits;
    }
    if (exponent_digits == 0) {
      return false;
    }
  }
  return i == n;
}

/// The first value's position (1-based) of a list item and what was wrong with it.
Error list_error(std::string_view option, std::size_t position, std::string_view what) {
  return Error{fmt::format("{}: value {} {}", option, position, what)};
}

}  // namespace

std::string_view trim_field(std::string_view text) {
  while (!text.empty() && (is_space(text.front()) || text.front() == '\r')) {
    text.remove_prefix(1);
  }
  while (!text.empty() && (is_space(text.back()) || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

NumberParse parse_number(std::string_view field, double& value) {
  field = trim_field(field);
  if (field.empty()) {
    return NumberParse::kEmpty;
  }
  if (field.front() == '+') {
    field.remove_prefix(1);
    if (field.empty() || field.front() == '-' || field.front() == '+') {
      return NumberParse::kNotANumber;
    }
  }
  const char* const last = field.data() + field.size();
  const auto [end, error] = std::from_chars(field.data(), last, value);
  if (error == std::errc::result_out_of_range && end == last) {
    return NumberParse::kOutOfRange;  // beyond the range of a double, either way
  }
  if (error != std::errc() || end != last) {
    return NumberParse::kNotANumber;
  }
  if (!std::isfinite(value)) {
    return NumberParse::kNonFinite;
  }
  return NumberParse::kOk;
}

NumberParse parse_real(std::string_view token, double& value) {
  if (token.empty()) {
    return NumberParse::kEmpty;
  }
  if (!is_fortran_real_syntax(token)) {
    return looks_non_finite(token) ? NumberParse::kNonFinite : NumberParse::kNotANumber;
  }
  // std::from_chars takes neither a '+', a D exponent nor an exponent without its letter:
  // hand it the C spelling.
  const std::string_view unsigned_token = token.starts_with('+') ? token.substr(1) : token;
  std::string text;
  text.reserve(unsigned_token.size() + 1);
  for (std::size_t k = 0; k < unsigned_token.size(); ++k) {
    const char c = unsigned_token[k];
    if (c == 'd' || c == 'D') {
      text += 'e';
    } else if ((c == '+' || c == '-') && k > 0 && !is_exponent_letter(unsigned_token[k - 1])) {
      text += 'e';  // a sign after the mantissa starts the exponent
      text += c;
    } else {
      text += c;
    }
  }
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error == std::errc::result_out_of_range || (error == std::errc{} && !std::isfinite(parsed))) {
    return NumberParse::kOutOfRange;
  }
  if (error != std::errc{} || end != text.data() + text.size()) {
    return NumberParse::kNotANumber;  // not reached: the syntax was checked
  }
  value = parsed;
  return NumberParse::kOk;
}

bool parse_list_item(std::string_view token, ListItem& item) {
  const std::size_t star = token.find('*');
  if (star == std::string_view::npos) {
    item = ListItem{1, token};
    return true;
  }
  const std::string_view count = token.substr(0, star);
  if (count.empty() || !std::all_of(count.begin(), count.end(), is_digit)) {
    return false;
  }
  std::size_t repeat = 0;
  const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), repeat);
  if (error != std::errc{} || end != count.data() + count.size() || repeat < 1) {
    return false;
  }
  item = ListItem{repeat, token.substr(star + 1)};
  return true;
}

std::string describe_number_failure(NumberParse result, std::string_view field) {
  switch (result) {
    case NumberParse::kEmpty:
      return "is empty";
    case NumberParse::kNonFinite:
      return fmt::format("\"{}\" is not a finite number", field);
    case NumberParse::kOutOfRange:
      return fmt::format("\"{}\" is not a number within double precision range", field);
    case NumberParse::kNotANumber:
    case NumberParse::kOk:
      break;
  }
  return fmt::format("\"{}\" is not a number", field);
}

Result<std::size_t> parse_number_list(std::string_view text, std::string_view option,
                                      std::span<double> values) {
  std::size_t count = 0;    // values in the list so far (repeats expanded)
  bool after_comma = true;  // the start counts as a comma: `,1` has an empty first value
  std::size_t pos = 0;
  for (;;) {
    while (pos < text.size() && is_list_blank(text[pos])) {
      ++pos;
    }
    if (pos == text.size()) {
      if (after_comma && count > 0) {
        return list_error(option, count + 1, "is empty");  // a comma at the end
      }
      return count;
    }
    if (text[pos] == ',') {
      if (after_comma) {
        return list_error(option, count + 1, "is empty");
      }
      after_comma = true;
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    while (pos < text.size() && !is_list_blank(text[pos]) && text[pos] != ',') {
      ++pos;
    }
    const std::string_view token = text.substr(start, pos - start);
    after_comma = false;
    ListItem item;
    if (!parse_list_item(token, item)) {
      return list_error(
          option, count + 1,
          fmt::format("\"{}\" needs a positive integer repeat count before '*'", token));
    }
    if (item.value.empty()) {
      return list_error(option, count + 1,
                        fmt::format("\"{}\" has no number after '*' (null values are for the "
                                    "menu's answers)",
                                    token));
    }
    double value = 0.0;
    if (const NumberParse parsed = parse_real(item.value, value); parsed != NumberParse::kOk) {
      return list_error(option, count + 1, describe_number_failure(parsed, item.value));
    }
    for (std::size_t k = 0; k < item.repeat && count + k < values.size(); ++k) {
      values[count + k] = value;
    }
    // A repeat count beyond any list's length saturates rather than wraps.
    count = item.repeat > std::numeric_limits<std::size_t>::max() - count
                ? std::numeric_limits<std::size_t>::max()
                : count + item.repeat;
  }
}

Result<void> parse_values(std::string_view text, std::string_view option,
                          std::span<double> values) {
  const Result<std::size_t> count = parse_number_list(text, option, values);
  if (!count) {
    return count.error();
  }
  if (*count != values.size()) {
    return Error{fmt::format("{}: expected {} numbers, found {}", option, values.size(), *count)};
  }
  return success();
}

Result<Vector6d> parse_vector6(std::string_view text, std::string_view option) {
  Vector6d values;
  if (auto parsed = parse_values(text, option, std::span<double>(values.data(), 6)); !parsed) {
    return parsed.error();
  }
  return values;
}

Result<std::array<double, 2>> parse_pair(std::string_view text, std::string_view option) {
  std::array<double, 2> values{};
  if (auto parsed = parse_values(text, option, std::span<double>(values)); !parsed) {
    return parsed.error();
  }
  return values;
}

}  // namespace tmbs::io
