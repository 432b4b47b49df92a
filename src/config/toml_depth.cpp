#include "tmbs/config/toml_depth.hpp"

#include <vector>

namespace tmbs::config {
namespace {

/// Where the scan is: in a key (counting its dots) or in a value (ignoring them).
enum class Place { kKey, kValue };

}  // namespace

std::optional<std::size_t> find_too_deep_key(std::string_view text) {
  std::size_t line = 1;
  std::size_t parts = 1;
  Place place = Place::kKey;
  bool line_start = true;
  bool in_header = false;
  std::vector<char> open;  // the arrays '[' and inline tables '{' around the scan point
  const std::size_t size = text.size();
  for (std::size_t at = 0; at < size; ++at) {
    const char c = text[at];
    if (c == '\n') {
      ++line;
      if (open.empty()) {
        place = Place::kKey;
        parts = 1;
        line_start = true;
        in_header = false;
      }
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      continue;
    }
    const bool first_on_line = line_start;
    line_start = false;
    if (c == '#') {  // a comment runs to the end of the line
      while (at + 1 < size && text[at + 1] != '\n') {
        ++at;
      }
      continue;
    }
    if (c == '"' || c == '\'') {  // a string: skip it, counting its lines
      const bool multiline = text.substr(at, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
      at += multiline ? 3 : 1;
      for (; at < size; ++at) {
        if (c == '"' && text[at] == '\\') {
          ++at;
          if (at < size && text[at] == '\n') {
            ++line;
          }
          continue;
        }
        if (text[at] == '\n') {
          ++line;
          if (!multiline) {
            break;  // an unclosed string: the parser will say so
          }
        }
        if (text[at] == c &&
            (!multiline || text.substr(at, 3).find_first_not_of(c) == std::string_view::npos)) {
          if (multiline) {
            at += 2;
            while (at + 1 < size && text[at + 1] == c) {
              ++at;  // up to two quotes of the content may end a multi-line string
            }
          }
          break;
        }
      }
      continue;
    }
    if (place == Place::kKey) {
      if (c == '.') {
        if (++parts > kMaxKeyParts) {
          return line;
        }
      } else if (c == '=' && !in_header) {
        place = Place::kValue;
      } else if (c == '[' && open.empty() && (first_on_line || in_header)) {
        in_header = true;
      } else if (c == ']' && in_header) {
        place = Place::kValue;  // nothing after a header but a comment
      } else if (c == '}' && !open.empty() && open.back() == '{') {
        open.pop_back();  // an empty inline table {}
        place = Place::kValue;
      }
      continue;
    }
    switch (c) {
      case '[':
      case '{':
        open.push_back(c);
        if (c == '{') {
          place = Place::kKey;
          parts = 1;
        }
        break;
      case ']':
      case '}':
        if (!open.empty()) {
          open.pop_back();
        }
        break;
      case ',':
        if (!open.empty() && open.back() == '{') {
          place = Place::kKey;
          parts = 1;
        }
        break;
      default:
        break;
    }
  }
  return std::nullopt;
}

}  // namespace tmbs::config
