#pragma once
/// \file
/// Numbers as tmbs reads and writes them. Two syntaxes are read:
///
/// - CSV fields, strictly: one number per field, parsed whole with std::from_chars
///   (parse_number), so that a file means the same to every tool that reads it.
/// - The menu's answers and the options' values, in the syntax of FORTRAN list-directed input
///   as gfortran reads it (parse_real, parse_values): `160.`, `.5`, `+2.5`, `1.5E3`, `1.5D-3`,
///   an exponent without its letter (`1.0+1` is 10.0), and in a list `r*c` for r copies of c.
///
/// Both report a failure as a NumberParse with the same wording (describe_number_failure; the
/// menu says it as "expected ..."). Doubles are written in their shortest round-trip form.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/common/result.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::io {

/// Result of parsing a number.
enum class NumberParse {
  kOk,
  kEmpty,       ///< nothing but blanks
  kNotANumber,  ///< not the syntax of a number
  kNonFinite,   ///< NaN or an infinity, spelled as C, FORTRAN or a spreadsheet spells them
  kOutOfRange,  ///< a number beyond double's range either way (1e309, 1e-400)
};

/// A field without surrounding blanks, tabs and carriage returns.
std::string_view trim_field(std::string_view text);

/// Parses a whole CSV field as a double with std::from_chars (surrounding spaces and a leading
/// '+' allowed). "nan", "inf" give kNonFinite; 1e999, 1e-400 kOutOfRange.
NumberParse parse_number(std::string_view field, double& value);

/// Parses one token (no blanks) as a FORTRAN real constant: an optional sign, digits with an
/// optional point, an optional exponent (E, e, D or d with an optional sign, or a sign alone).
/// `value` is set only for kOk.
NumberParse parse_real(std::string_view token, double& value);

/// One item of a list-directed list: `c`, or `r*c` for r copies of c (r a positive integer;
/// an empty c is r null values).
struct ListItem {
  std::size_t repeat = 1;
  std::string_view value;
};
/// Splits a token into its repeat count and value; false when the count before a '*' is not a
/// positive integer.
bool parse_list_item(std::string_view token, ListItem& item);

/// What was wrong with a field or value that did not parse: "is empty", "\"x\" is not a
/// number", "\"1e-400\" is not a number within double precision range", ...
std::string describe_number_failure(NumberParse result, std::string_view field);

/// Parses an option's list of numbers in the menu's syntax: values separated by commas and/or
/// blanks, `r*c` for r copies of c, each number as parse_real reads it; an empty value (two
/// commas, a comma at either end) and a null repeat (`6*`) are errors. Stores up to
/// values.size() numbers and returns how many the list holds (more than values.size() is not
/// an error here). Messages name the option and the value's position.
Result<std::size_t> parse_number_list(std::string_view text, std::string_view option,
                                      std::span<double> values);

/// Parses exactly values.size() numbers with parse_number_list ("a,b,c", "6*1000", ...).
Result<void> parse_values(std::string_view text, std::string_view option, std::span<double> values);
/// Six numbers, e.g. a pose "EUx,EUy,EUz,X,Y,Z"; the message names the option.
Result<Vector6d> parse_vector6(std::string_view text, std::string_view option);
/// Two numbers, e.g. limits "MIN,MAX"; the message names the option.
Result<std::array<double, 2>> parse_pair(std::string_view text, std::string_view option);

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
/// The same as a string ("0.1", "-2.5e-07", "inf").
std::string shortest_text(double value);

}  // namespace tmbs::io
