#include "tmbs/menu/fortran_format.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/core.h>

namespace tmbs::menu {
namespace {

/// Right-justifies text in a field of `width`, widening it when the text is longer.
std::string right_justify(std::string text, int width) {
  const auto length = static_cast<int>(text.size());
  if (length < width) {
    text.insert(0, static_cast<std::size_t>(width - length), ' ');
  }
  return text;
}

/// gfortran's spelling of a non-finite value.
std::string non_finite(double value) {
  if (std::isnan(value)) {
    return "NaN";
  }
  return value < 0.0 ? "-Infinity" : "Infinity";
}

/// Drops the optional zero before the point ("0.5" -> ".5", "-0.5" -> "-.5") when the text
/// would not fit otherwise, as FORTRAN does.
std::string fit_leading_zero(std::string text, int width) {
  if (static_cast<int>(text.size()) > width) {
    const std::size_t zero = text.starts_with('-') ? 1 : 0;
    if (text.size() > zero + 1 && text[zero] == '0' && text[zero + 1] == '.') {
      text.erase(zero, 1);
    }
  }
  return text;
}

}  // namespace

std::string format_f(double value, int width, int decimals) {
  decimals = decimals < 0 ? 0 : decimals;
  if (!std::isfinite(value)) {
    return right_justify(non_finite(value), width);
  }
  std::string text = fmt::format("{:.{}f}", value, decimals);
  if (decimals == 0) {
    text += '.';  // Fw.0 still writes the point: F9.0 of 2.5 is "       2."
  }
  if (std::signbit(value) && !text.starts_with('-')) {
    text.insert(0, 1, '-');  // fmt keeps the sign of -0.0 already; this is belt and braces
  }
  return right_justify(fit_leading_zero(std::move(text), width), width);
}

std::string format_e(double value, int width, int decimals) {
  decimals = decimals < 1 ? 1 : decimals;
  if (!std::isfinite(value)) {
    return right_justify(non_finite(value), width);
  }
  // FORTRAN's E form is 0.d1d2...dd E+xx: the mantissa in [0.1, 1).
  std::string text;
  if (value == 0.0) {
    text = fmt::format("{}0.{:0<{}}E+00", std::signbit(value) ? "-" : "", "", decimals);
  } else {
    // Round to `decimals` significant digits first, then read the exponent off the result,
    // so that 9.99996 with four digits becomes 0.1000E+02 and not 1.0000E+01.
    const std::string scientific = fmt::format("{:.{}e}", std::abs(value), decimals - 1);
    const std::size_t e = scientific.find('e');
    std::string digits = scientific.substr(0, e);
    digits.erase(1, digits[1] == '.' ? 1 : 0);  // "d.ddd" -> "dddd"
    const int exponent = std::atoi(scientific.c_str() + e + 1) + 1;
    const int magnitude = std::abs(exponent);
    const char sign = exponent < 0 ? '-' : '+';
    const std::string exponent_text = magnitude <= 99 ? fmt::format("E{}{:02}", sign, magnitude)
                                                      : fmt::format("{}{:03}", sign, magnitude);
    text = fmt::format("{}0.{}{}", value < 0.0 ? "-" : "", digits, exponent_text);
  }
  return right_justify(fit_leading_zero(std::move(text), width), width);
}

std::string format_i(long long value, int width) {
  return right_justify(fmt::format("{}", value), width);
}

}  // namespace tmbs::menu
