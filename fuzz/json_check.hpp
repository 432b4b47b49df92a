#pragma once
// A small JSON checker for the fuzz targets, independent of the writers it checks: RFC 8259
// syntax (strict: no raw control bytes in strings, only the standard escapes), RFC 3629 UTF-8,
// and the shape of a tmbs table (an array of flat objects), with what the targets assert on
// its rows.

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>

namespace fuzz {

struct JsonTable {
  bool valid = false;          // JSON, UTF-8, an array of objects of scalars
  bool ok_rows_finite = true;  // no row with "status": "ok" holds a non-finite number or a
                               // null other than a cell empty by design (empty_by_design)
  bool unique_keys = true;     // no object repeats a key
  std::size_t rows = 0;        // objects in the array
};

/// The cells a row can leave empty (null) and still be "ok": `pose`'s certificate that could
/// not be computed (`unique_within`, `error_bound`, with `certified` false) and the branch of a
/// row that has none to compare with (`branch` on a cold row). Every other null on an ok row is
/// a number that should have been there.
inline bool empty_by_design(std::string_view key) {
  return key == "unique_within" || key == "error_bound" || key == "branch";
}

class JsonTableChecker {
 public:
  explicit JsonTableChecker(std::string_view text) : text_(text) {}

  JsonTable check() {
    JsonTable table;
    space();
    if (!take('[')) {
      return table;
    }
    space();
    if (!take(']')) {
      for (;;) {
        if (!object(table)) {
          return table;
        }
        ++table.rows;
        space();
        if (take(']')) {
          break;
        }
        if (!take(',')) {
          return table;
        }
        space();
      }
    }
    space();
    table.valid = at_ == text_.size();
    return table;
  }

 private:
  bool object(JsonTable& table) {
    if (!take('{')) {
      return false;
    }
    std::set<std::string> keys;
    bool ok_status = false;
    bool not_finite = false;
    space();
    if (take('}')) {
      return true;
    }
    for (;;) {
      std::string key;
      if (!string(key)) {
        return false;
      }
      if (!keys.insert(key).second) {
        table.unique_keys = false;
      }
      space();
      if (!take(':')) {
        return false;
      }
      space();
      std::string value;
      if (peek('"')) {
        if (!string(value)) {
          return false;
        }
        ok_status = ok_status || (key == "status" && value == "ok");
      } else if (word("null")) {
        // An empty cell: only the cells that are empty by design on an ok row may be.
        not_finite = not_finite || !empty_by_design(key);
      } else if (!word("true") && !word("false")) {
        double number = 0.0;
        if (!number_value(number)) {
          return false;
        }
        not_finite = not_finite || !std::isfinite(number);
      }
      space();
      if (take('}')) {
        break;
      }
      if (!take(',')) {
        return false;
      }
      space();
    }
    if (ok_status && not_finite) {
      table.ok_rows_finite = false;
    }
    return true;
  }

  bool string(std::string& out) {
    if (!take('"')) {
      return false;
    }
    while (at_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[at_]);
      if (c == '"') {
        ++at_;
        return true;
      }
      if (c < 0x20) {
        return false;  // a raw control byte
      }
      if (c == '\\') {
        if (++at_ >= text_.size()) {
          return false;
        }
        const char e = text_[at_++];
        if (e == 'u') {
          if (at_ + 4 > text_.size()) {
            return false;
          }
          for (std::size_t k = 0; k < 4; ++k) {
            if (std::string_view("0123456789abcdefABCDEF").find(text_[at_ + k]) ==
                std::string_view::npos) {
              return false;
            }
          }
          out += text_.substr(at_ - 2, 6);
          at_ += 4;
        } else if (std::string_view("\"\\/bfnrt").find(e) != std::string_view::npos) {
          out += e;
        } else {
          return false;
        }
        continue;
      }
      const std::size_t length = utf8_length();
      if (length == 0) {
        return false;
      }
      out += text_.substr(at_, length);
      at_ += length;
    }
    return false;
  }

  /// The length of the UTF-8 sequence at at_, 0 if it is not one (RFC 3629's table).
  std::size_t utf8_length() const {
    const auto byte = [this](std::size_t k) {
      return at_ + k < text_.size() ? static_cast<unsigned char>(text_[at_ + k]) : 0U;
    };
    const unsigned lead = byte(0);
    const auto tail = [&](std::size_t k, unsigned low, unsigned high) {
      return byte(k) >= low && byte(k) <= high;
    };
    if (lead < 0x80) {
      return 1;
    }
    if (lead >= 0xC2 && lead <= 0xDF) {
      return tail(1, 0x80, 0xBF) ? 2 : 0;
    }
    if (lead >= 0xE0 && lead <= 0xEF) {
      const unsigned low = lead == 0xE0 ? 0xA0 : 0x80;
      const unsigned high = lead == 0xED ? 0x9F : 0xBF;
      return tail(1, low, high) && tail(2, 0x80, 0xBF) ? 3 : 0;
    }
    if (lead >= 0xF0 && lead <= 0xF4) {
      const unsigned low = lead == 0xF0 ? 0x90 : 0x80;
      const unsigned high = lead == 0xF4 ? 0x8F : 0xBF;
      return tail(1, low, high) && tail(2, 0x80, 0xBF) && tail(3, 0x80, 0xBF) ? 4 : 0;
    }
    return 0;
  }

  /// -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  bool number_value(double& number) {
    const std::size_t start = at_;
    take('-');
    if (take('0')) {
    } else if (!digits()) {
      return false;
    }
    if (take('.') && !digits()) {
      return false;
    }
    if (take('e') || take('E')) {
      if (!take('+')) {
        take('-');
      }
      if (!digits()) {
        return false;
      }
    }
    number = std::strtod(std::string(text_.substr(start, at_ - start)).c_str(), nullptr);
    return true;
  }

  bool digits() {
    const std::size_t start = at_;
    while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') {
      ++at_;
    }
    return at_ > start;
  }

  void space() {
    while (at_ < text_.size() &&
           std::string_view(" \t\r\n").find(text_[at_]) != std::string_view::npos) {
      ++at_;
    }
  }
  bool peek(char c) const { return at_ < text_.size() && text_[at_] == c; }
  bool take(char c) {
    if (peek(c)) {
      ++at_;
      return true;
    }
    return false;
  }
  bool word(std::string_view w) {
    if (text_.substr(at_, w.size()) == w) {
      at_ += w.size();
      return true;
    }
    return false;
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

inline JsonTable check_json_table(std::string_view text) { return JsonTableChecker(text).check(); }

}  // namespace fuzz
