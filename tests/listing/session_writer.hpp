#pragma once
// The writer of the scripted sessions (sessions.hpp): a seeded source of random choices and
// the FORTRAN list-directed spellings of the answers (number forms, repeat counts, null
// values, values spread over lines). Session k of a seed is the same on every machine: its own
// mt19937_64, whose output the standard fixes, and no library distribution.

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace tmbs::listing_testing {

/// One scripted session: the answers, and what the generator meant by them.
struct Session {
  std::string input;
  std::string plan;  // the options and their kinds, for a failure message
  bool uses_option5 = false;
};

class SessionWriter {
 public:
  explicit SessionWriter(std::uint64_t seed) : random_(seed) {}

  /// Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(random_() >> 11) * 0x1p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  int integer(int low, int high) {  // in [low, high]
    return low + static_cast<int>(uniform() * (high - low + 1));
  }
  bool chance(double p) { return uniform() < p; }

  /// A real as a FORTRAN list-directed token, in one of its forms.
  std::string real_text(double value) {
    const int digits = integer(1, 12);
    const double r = uniform();
    std::string text;
    if (value == 0.0) {
      const std::array<const char*, 5> zeros{"0", "0.", ".0", "0.0", "0D0"};
      text = zeros[static_cast<std::size_t>(integer(0, 4))];
    } else if (r < 0.5) {
      text = fmt::format("{:.{}g}", value, digits);
    } else if (r < 0.65 && value == std::floor(value) && std::abs(value) < 1e15) {
      text = fmt::format("{:.0f}.", value);  // 160.
    } else if (r < 0.8) {
      text = fmt::format("{:.{}E}", value, digits - 1);
      const std::size_t e = text.find('E');
      text[e] = chance(0.5) ? 'D' : (chance(0.5) ? 'd' : 'e');
    } else if (r < 0.87) {
      // An exponent without its letter, as gfortran reads it: 1.25+1 is 12.5.
      text = fmt::format("{:.{}e}", value, digits - 1);
      const std::size_t e = text.find('e');
      text.erase(e, 1);
    } else {
      text = fmt::format("{:.{}f}", value, integer(0, 9));
      if (std::strtod(text.c_str(), nullptr) == 0.0) {
        text = fmt::format("{:.{}g}", value, digits);  // not a zero the value is not
      }
    }
    const auto digit_at = [&](std::size_t k) {
      return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) != 0;
    };
    if (text.starts_with("0.") && digit_at(2) && chance(0.3)) {
      text.erase(0, 1);  // .5
    } else if (text.starts_with("-0.") && digit_at(3) && chance(0.3)) {
      text.erase(1, 1);  // -.5
    }
    if (value > 0.0 && chance(0.1)) {
      text.insert(0, 1, '+');
    }
    return text;
  }

  /// The answer to a read of `values.size()` reals: `keep[k]` leaves value k as it was (a null
  /// value), in one of the listing's layouts (commas, blanks, repeat counts, r* nulls, a slash,
  /// several lines, values past the last discarded).
  std::vector<std::string> reals(const std::vector<double>& values, const std::vector<bool>& keep) {
    const std::size_t n = values.size();
    // A slash may end the answer where every value after it is kept.
    std::size_t end = n;
    while (end > 0 && keep[end - 1]) {
      --end;
    }
    const bool slash = end < n && (end > 0 || chance(0.5)) && chance(0.7);
    const std::size_t written = slash ? end : n;
    bool any_null = false;
    for (std::size_t k = 0; k < written; ++k) {
      any_null = any_null || keep[k];
    }
    // Nulls need commas; otherwise commas, blanks or both.
    const int style = any_null ? 0 : integer(0, 3);
    std::vector<std::string> tokens;
    for (std::size_t k = 0; k < written;) {
      std::size_t run = 1;
      while (k + run < written && keep[k + run] == keep[k] &&
             (keep[k] || values[k + run] == values[k])) {
        ++run;
      }
      if (keep[k]) {
        if (run > 1 && chance(0.5)) {
          tokens.push_back(fmt::format("{}*", run));
        } else {
          for (std::size_t r = 0; r < run; ++r) {
            tokens.emplace_back();
          }
        }
      } else if (run > 1 && chance(0.7)) {
        tokens.push_back(fmt::format("{}*{}", run, real_text(values[k])));
      } else {
        for (std::size_t r = 0; r < run; ++r) {
          tokens.push_back(real_text(values[k + r]));
        }
      }
      k += run;
    }
    // A value past the last, on the last line: thrown away (on a line of its own it would be
    // the next read's).
    const bool extra = !slash && !any_null && chance(0.1);
    if (extra) {
      tokens.push_back(real_text(uniform(-9.0, 9.0)));
    }
    const std::array<const char*, 4> separators{",", " ", ", ", " , "};
    const std::string separator = separators[static_cast<std::size_t>(style)];
    // Line breaks between tokens (never after a null: a comma ending a line does not end the
    // answer in either program, but a null there would need the next line to say so).
    std::vector<std::string> lines(1);
    for (std::size_t t = 0; t < tokens.size(); ++t) {
      if (t > 0) {
        const bool after_null = tokens[t - 1].empty() || tokens[t - 1].ends_with('*');
        const bool is_extra = extra && t + 1 == tokens.size();
        if (!after_null && !is_extra && !tokens[t].empty() && chance(0.15)) {
          if (chance(0.2)) {
            lines.emplace_back();  // a blank line inside the answer
          }
          lines.emplace_back(chance(0.2) ? "  " : "");
        } else {
          lines.back() += separator;
        }
      }
      lines.back() += tokens[t];
    }
    if (slash) {
      lines.back() += chance(0.5) ? "/" : " /";
    } else if (!tokens.empty() && tokens.back().empty()) {
      lines.back() += ",";  // a null last value: end its field
    }
    if (chance(0.1)) {
      lines.front().insert(0, " ");
    }
    return lines;
  }

  std::string integer_text(int value) {
    const std::string text = std::to_string(value);
    const double r = uniform();
    return r < 0.8 ? text : (r < 0.9 ? " " + text : text + ",");
  }

  std::string pause_line() {
    const std::array<const char*, 6> lines{"", "", "", " ", "x", "go on"};
    return lines[static_cast<std::size_t>(integer(0, 5))];
  }

 private:
  std::mt19937_64 random_;
};

}  // namespace tmbs::listing_testing
