#pragma once
/// \file
/// Numbers as tmbs reads and writes them: a field or an option value parsed whole with
/// std::from_chars (finite values only), and doubles written in their shortest round-trip form.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/common/result.hpp"
#include "tmbs/notation.hpp"

namespace tmbs::io {

/// Result of parsing a number field.
enum class NumberParse { kOk, kEmpty, kNotANumber, kNonFinite };

/// A field without surrounding blanks, tabs and carriage returns.
std::string_view trim_field(std::string_view text);

/// Parses a whole field as a double with std::from_chars (surrounding spaces and a leading '+'
/// allowed). Non-finite values ("nan", "inf") give kNonFinite.
NumberParse parse_number(std::string_view field, double& value);

/// What was wrong with a field that did not parse: "is empty", "\"x\" is not a number", ...
std::string describe_number_failure(NumberParse result, std::string_view field);

/// Parses "a,b,c,..." (exactly values.size() finite numbers); the message names the option.
Result<void> parse_values(std::string_view text, std::string_view option, std::span<double> values);
/// Six numbers, e.g. a pose "EUx,EUy,EUz,X,Y,Z"; the message names the option.
Result<Vector6d> parse_vector6(std::string_view text, std::string_view option);

/// Room write_shortest needs after `out` [chars]: its text is at most 24 characters
/// ("-2.2250738585072014e-308"), and it may use the rest as scratch space.
inline constexpr std::size_t kShortestRoom = 48;

/// Writes a double exactly as std::to_chars(out, last, value) does (the shortest text that
/// reads back to the same double, in fixed or exponent form, whichever is shorter, fixed on a
/// tie), NaN and infinities as "nan", "inf", "-inf", at a fraction of its cost; returns the end
/// of the text. The kShortestRoom chars from `out` must be writable.
char* write_shortest(char* out, double value);

/// Appends a double in shortest round-trip form (write_shortest).
void append_shortest(fmt::memory_buffer& buffer, double value);

}  // namespace tmbs::io
