#pragma once
/// \file
/// Messages to standard error: one line each, control bytes and invalid UTF-8 escaped so that
/// no input can move the cursor or forge a line, and never an exception: a failed write of a
/// message is ignored (the exit status says what happened).

#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

namespace tmbs::io {

/// `text` with every byte below 0x20, 0x7F and every byte of invalid UTF-8 written as \xNN
/// (and a backslash as itself: the escapes are for people, not to be parsed back).
std::string escape_for_terminal(std::string_view text);

/// Writes `line` and a newline to `out` in one call, escaped; ignores a failed write.
void write_message(std::FILE* out, std::string_view line) noexcept;

/// Formats and writes one message line to standard error (see write_message).
template <typename... Args>
void message(fmt::format_string<Args...> format, Args&&... args) noexcept {
  try {
    write_message(stderr, fmt::format(format, std::forward<Args>(args)...));
  } catch (...) {
    // Formatting can only fail for lack of memory: there is nothing left to say it with.
  }
}

/// The number of bytes of the valid UTF-8 sequence at the start of `text`, or 0 when it does
/// not start with one (a stray continuation byte, an overlong form, a surrogate, > U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text);

}  // namespace tmbs::io
