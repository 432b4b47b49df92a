#include "tmbs/io/numbers.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace tmbs::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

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
  if (error == std::errc::result_out_of_range) {
    return NumberParse::kNonFinite;  // beyond the range of a double
  }
  if (error != std::errc() || end != last) {
    return NumberParse::kNotANumber;
  }
  if (!std::isfinite(value)) {
    return NumberParse::kNonFinite;
  }
  return NumberParse::kOk;
}

std::string describe_number_failure(NumberParse result, std::string_view field) {
  switch (result) {
    case NumberParse::kEmpty:
      return "is empty";
    case NumberParse::kNonFinite:
      return fmt::format("\"{}\" is not a finite number", field);
    case NumberParse::kNotANumber:
    case NumberParse::kOk:
      break;
  }
  return fmt::format("\"{}\" is not a number", field);
}

Result<void> parse_values(std::string_view text, std::string_view option,
                          std::span<double> values) {
  std::size_t count = 0;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string_view field = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (count < values.size()) {
      const NumberParse result = parse_number(field, values[count]);
      if (result != NumberParse::kOk) {
        return Error{fmt::format("{}: value {} {}", option, count + 1,
                                 describe_number_failure(result, field))};
      }
    }
    ++count;
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  if (count != values.size()) {
    return Error{fmt::format("{}: expected {} comma-separated numbers, found {}", option,
                             values.size(), count)};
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

}  // namespace tmbs::io
