#include "tmbs/io/messages.hpp"

#include <iterator>

namespace tmbs::io {

std::size_t utf8_sequence_length(std::string_view text) {
  if (text.empty()) {
    return 0;
  }
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) {
    return 1;
  }
  std::size_t length = 0;
  unsigned char low = 0x80;  // the range of the second byte (RFC 3629, section 4)
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    low = lead == 0xE0 ? 0xA0 : 0x80;   // no overlong forms
    high = lead == 0xED ? 0x9F : 0xBF;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    low = lead == 0xF0 ? 0x90 : 0x80;
    high = lead == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (text.size() < length || byte(1) < low || byte(1) > high) {
    return 0;
  }
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) {
      return 0;
    }
  }
  return length;
}

std::string escape_for_terminal(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  while (!text.empty()) {
    const auto lead = static_cast<unsigned char>(text.front());
    const std::size_t length = utf8_sequence_length(text);
    if (length == 0 || lead < 0x20 || lead == 0x7F) {
      fmt::format_to(std::back_inserter(escaped), "\\x{:02X}", lead);
      text.remove_prefix(1);
      continue;
    }
    escaped.append(text.substr(0, length));
    text.remove_prefix(length);
  }
  return escaped;
}

void write_message(std::FILE* out, std::string_view line) noexcept {
  try {
    std::string text = escape_for_terminal(line);
    text += '\n';
    (void)std::fwrite(text.data(), 1, text.size(), out);
    (void)std::fflush(out);
    std::clearerr(out);
  } catch (...) {
    // Only an allocation can throw here; a message that cannot be built is dropped.
  }
}

}  // namespace tmbs::io
