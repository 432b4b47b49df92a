#pragma once
/// \file
/// FORTRAN list-directed input, READ(5,*), as the original program read the menu's answers.
///
/// Each read starts on a fresh line and takes as many lines as it needs; what is left on the
/// last line it used is thrown away. Values are separated by commas and/or blanks; the end of
/// a line counts as a blank. `r*c` repeats c r times, `r*` is r null values, a null value
/// (nothing between two commas, or a comma before the first value) keeps the variable's
/// previous value, and `/` ends the read keeping the remaining values. This follows gfortran:
/// a comma that opens a continuation line after a value is a separator, not a null value.
/// Reals take FORTRAN's forms (`160.`, `.5`, `-1`, `1.5E3`, `1.5D-3`), read by
/// tmbs::io::parse_real as the options' values are; NaN, Inf and anything else are rejected
/// with a message that names the field and quotes the token. A line longer than the cap is an
/// error, so no input can make the reader hold unbounded memory.

#include <cstddef>
#include <istream>
#include <span>
#include <string>
#include <string_view>

namespace tmbs::menu {

/// Longest input line accepted [characters].
inline constexpr std::size_t kMaxLineLength = std::size_t{1} << 20;

/// What a real answer may be, beyond finite.
enum class RealDomain {
  kAny,       ///< any finite number
  kPositive,  ///< a finite number > 0 (lengths, epsilons)
};

/// One real variable of a read: the name used in messages and its domain.
struct RealField {
  std::string_view name;  // e.g. "EUx", "L3"
  RealDomain domain = RealDomain::kAny;
};

/// Outcome of one read.
struct ReadResult {
  enum class Kind {
    kOk,          ///< every variable was read (or kept by a null value or `/`)
    kEndOfInput,  ///< the input ended before the read was complete
    kBadInput,    ///< a token was not acceptable; `message` says why
  };
  Kind kind = Kind::kOk;
  int line = 0;         // line of the offending token, or the last line read at end of input
  std::string message;  // e.g. `expected a number for EUy, got "abc"`

  bool ok() const { return kind == Kind::kOk; }
};

/// A list-directed reader over an input stream, counting lines from 1.
class ListDirectedReader {
 public:
  explicit ListDirectedReader(std::istream& in, std::size_t max_line_length = kMaxLineLength);

  /// Reads values.size() reals. On success the values hold the new answers (null values and
  /// `/` keep the old ones); on failure they are unchanged.
  ReadResult read_reals(std::span<double> values, std::span<const RealField> fields);

  /// Reads one integer (`name` for messages). A null value or `/` keeps `value`. Integers
  /// accept only an optional sign and digits, within the range of int.
  ReadResult read_integer(int& value, std::string_view name);

  /// A pause: reads one whole line, whatever it holds.
  ReadResult read_pause();

  /// Number of lines read so far (the line of the last answer).
  int line_number() const { return line_number_; }

 private:
  enum class LineStatus { kOk, kEnd, kTooLong };
  LineStatus next_line();
  ReadResult too_long() const;
  /// Reads the next line: ok, the end of input, or a line over the cap, as a ReadResult.
  ReadResult read_next_line();

  std::istream& in_;
  std::size_t max_line_length_;
  std::string line_;
  int line_number_ = 0;
};

/// A token quoted for a message: at most 40 characters, non-printable bytes as \xNN.
std::string quote_token(std::string_view token);

/// Parses an optionally signed decimal integer within the range of int.
bool parse_fortran_integer(std::string_view token, int& value);

}  // namespace tmbs::menu
