#pragma once
// Scanning printed text by hand. The tests read numbers and fields out of what tmbs prints;
// they do it with these few functions rather than <regex>, which GCC 12 does not compile
// warning-free (-Wmaybe-uninitialized inside std::function) under the sanitizers' -O2, where the
// suite builds with -Werror (tests/layout/no_regex.cmake keeps it out).

#include <cctype>
#include <cstddef>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tmbs::testing {

/// Whether `text` has the shape `shape`, character for character: '#' in the shape stands for
/// a decimal digit, '~' for a sign ('+' or '-'), every other character for itself.
inline bool has_shape(std::string_view text, std::string_view shape) {
  if (text.size() != shape.size()) {
    return false;
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (shape[i]) {
      case '#':
        if (std::isdigit(static_cast<unsigned char>(c)) == 0) {
          return false;
        }
        break;
      case '~':
        if (c != '+' && c != '-') {
          return false;
        }
        break;
      default:
        if (c != shape[i]) {
          return false;
        }
    }
  }
  return true;
}

/// The text between `before` and the first `after` that follows it, searched from `from`;
/// nullopt when either is missing. `end`, when given, is set past `after`.
inline std::optional<std::string> text_between(std::string_view text, std::string_view before,
                                               std::string_view after, std::size_t from = 0,
                                               std::size_t* end = nullptr) {
  const std::size_t start = text.find(before, from);
  if (start == std::string_view::npos) {
    return std::nullopt;
  }
  const std::size_t first = start + before.size();
  const std::size_t stop = text.find(after, first);
  if (stop == std::string_view::npos) {
    return std::nullopt;
  }
  if (end != nullptr) {
    *end = stop + after.size();
  }
  return std::string(text.substr(first, stop - first));
}

/// Every text between `before` and the next `after`, in order.
inline std::vector<std::string> all_between(std::string_view text, std::string_view before,
                                            std::string_view after) {
  std::vector<std::string> found;
  std::size_t from = 0;
  while (auto field = text_between(text, before, after, from, &from)) {
    found.push_back(*field);
  }
  return found;
}

/// The number that `text` is, whole (strtod's syntax, no blanks around); nullopt otherwise.
inline std::optional<double> whole_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) {
    return std::nullopt;
  }
  return value;
}

/// Every occurrence of `pattern` in `text` replaced by `replacement`.
inline std::string replace_all(std::string text, std::string_view pattern,
                               std::string_view replacement) {
  std::size_t at = 0;
  while ((at = text.find(pattern, at)) != std::string::npos) {
    text.replace(at, pattern.size(), replacement);
    at += replacement.size();
  }
  return text;
}

}  // namespace tmbs::testing
