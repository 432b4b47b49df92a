#pragma once
// What `tmbs menu` deliberately prints otherwise than the compiled listing, in one table, and
// the comparison of the two transcripts that allows exactly these differences and no other
// (tests/listing/README.md). Each entry says what differs, where, and why; the comparison names
// the entries it used, and the generated sessions must use every entry marked `exercised`.

#include <array>
#include <cctype>
#include <cstddef>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace tmbs::listing_testing {

enum class Difference {
  kTopViews,
  kTrailingBlanks,
  kWidenedFields,
  kOption5Tables,
  kCertificateLine,
  kBelowBaseWords,
  kToleranceCap,
  kSingularT,
  kDiverged,
  kSingularS,
  kOverflow,
  kRefusedAnswer,
};

struct DeliberateDifference {
  Difference id;
  std::string_view name;
  std::string_view what;    // what differs, and how the comparison allows it
  std::string_view reason;  // why tmbs does it
  bool exercised;           // the generated sessions reach it (else: why not, in `reason`)
};

// clang-format off
inline constexpr std::array<DeliberateDifference, 12> kDeliberateDifferences{{
    {Difference::kTopViews, "top views",
     "CONFIG's two top views (everything before the first pause, and between the second and "
     "third pauses) are not compared.",
     "The OCR keeps only fragments of FORMATs 669 and 667; tmbs draws the views from the "
     "geometry, which a configuration file may change (README, The menu).", true},
    {Difference::kTrailingBlanks, "trailing blanks",
     "Blanks at the end of a line are not compared.",
     "A FORMAT's literal that ends in a blank (' ENTER 1,2,3,4,5 or 6 ', ' INSTANTANIOUS "
     "TORQUE ', the pause prompts) prints it; tmbs ends its lines at the last visible "
     "character (README, Deliberate changes 12).", true},
    {Difference::kWidenedFields, "widened fields",
     "Where the listing prints a field of asterisks, tmbs prints the number in full: the "
     "comparison takes any number longer than the field in its place.",
     "A number too wide for its edit descriptor is printed, not hidden (README, Formats).",
     true},
    {Difference::kOption5Tables, "option 5's actuator tables",
     "Each TMATRIX call of option 5 prints ACTUATOR's SWIVEL POINT VECTORS and ACTUATOR "
     "VECTORS tables in the listing: they are removed from its transcript.",
     "Two tables per iteration bury the trace (README, Option 5).", true},
    {Difference::kCertificateLine, "certificate line",
     "tmbs's line after option 5's result (CERTIFIED: ... or NOT CERTIFIED: ...; the other "
     "real assembly modes) is removed from its transcript.",
     "Krawczyk's test and the other assembly modes say whether the printed w is a pose and "
     "which (README, Option 5).", true},
    {Difference::kBelowBaseWords, "below the base",
     "tmbs's words after a result with VERT <= 0 (THE SOLUTION HAS THE PLATFORM BELOW THE "
     "BASE ...) are removed from its transcript.",
     "Such a w is the mirror image of a pose across the base plane, not a pose.", true},
    {Difference::kToleranceCap, "the epsilon mode's cap",
     "Option 5, mode 2, epsilons never met: the listing iterates forever; tmbs stops after "
     "100 iterations with its result and THE EPSILON LIMIT WAS NOT MET. Compared up to the "
     "result (the 100 iterations' trace); the session ends there.",
     "A script must end (spec, section 3, option 5).", true},
    {Difference::kSingularT, "a singular T",
     "Option 5, an update from a T with a zero pivot (the listing's LUDCMP divides by TINY = "
     "1E-20 in its place; lengths never answered, zero, give one): tmbs makes that update, "
     "prints it as the result and says THE T MATRIX IS SINGULAR; the listing iterates on. "
     "Compared up to the result; where the listing stops there too (mode 1, the last update) "
     "only the words differ.",
     "An update divided by 1E-20 is meaningless (spec, section 3, option 5).", true},
    {Difference::kDiverged, "a non-finite update",
     "Option 5, an update that is not a finite number: tmbs does not make it, prints the "
     "last finite w as the result and says THE ITERATION DIVERGED; the listing prints NaN "
     "and iterates on. Compared up to the result.",
     "No number computed from overflowed arithmetic is printed (spec, input.md). Not reached "
     "by the generated sessions: lengths that overflow are refused before the first update "
     "(overflow), and the TMBS's T is regular away from lengths never answered.", false},
    {Difference::kSingularS, "a singular S",
     "Option 4 at a pose where S is singular (a zero pivot, or a reciprocal condition below "
     "1e-12): tmbs prints S, its pause, THE S MATRIX IS SINGULAR and a pause, and returns to "
     "the PLAY MENU; the listing prints an S inverse of round-off and goes on. Compared up to "
     "the words; the session ends there.",
     "S^-1 and D of a singular S are noise (README, Option 4).", true},
    {Difference::kOverflow, "overflow",
     "Numbers beyond double precision (|L|^2 overflows): tmbs prints THE NUMBERS OVERFLOW AT "
     "THIS INPUT where the listing prints Infinity and NaN. Compared up to the words; the "
     "session ends there.",
     "No number computed from overflowed arithmetic is printed (spec, input.md).", true},
    {Difference::kRefusedAnswer, "a refused answer",
     "From a pipe tmbs refuses what the listing takes or asks again (a choice out of range, a "
     "length or epsilon not positive, an iteration limit outside 0..1000, NaN): it says so "
     "on stderr and ends with status 2. Compared up to that question; the session ends "
     "there.",
     "A script that went wrong stops where it went wrong (spec, input.md).", true},
}};
// clang-format on

inline const DeliberateDifference& difference(Difference id) {
  return kDeliberateDifferences[static_cast<std::size_t>(id)];
}

/// The outcome of a comparison.
struct Comparison {
  bool same = false;          // no difference but the allowed ones
  std::set<Difference> used;  // the allowed differences that occurred
  std::string report;         // where the first other difference is, when !same
};

namespace detail {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    lines.push_back(line);
  }
  return lines;
}

inline bool is_pause_prompt(const std::string& line) {
  return line == " HIT RETURN TO CONTINUE" || line == " Hit Return To Continue" ||
         line == " Hit Return to Continue";
}

inline bool starts_with(const std::string& line, std::string_view prefix) {
  return line.rfind(prefix, 0) == 0;
}

/// Blanks at the ends of lines removed; the top views replaced by a marker.
inline std::vector<std::string> common_form(const std::string& text, std::set<Difference>& used,
                                            bool& trailing_blanks) {
  std::vector<std::string> lines = lines_of(text);
  for (std::string& line : lines) {
    const std::size_t end = line.find_last_not_of(' ');
    const std::size_t kept = end == std::string::npos ? 0 : end + 1;
    trailing_blanks = trailing_blanks || kept != line.size();
    line.resize(kept);
  }
  std::vector<std::size_t> pauses;
  for (std::size_t i = 0; i < lines.size() && pauses.size() < 3; ++i) {
    if (is_pause_prompt(lines[i])) {
      pauses.push_back(i);
    }
  }
  if (pauses.size() < 3) {
    return lines;
  }
  std::vector<std::string> out{"<top view of the base>"};
  out.insert(out.end(), lines.begin() + static_cast<std::ptrdiff_t>(pauses[0]),
             lines.begin() + static_cast<std::ptrdiff_t>(pauses[1]) + 1);
  out.emplace_back("<top view of the platform>");
  out.insert(out.end(), lines.begin() + static_cast<std::ptrdiff_t>(pauses[2]), lines.end());
  used.insert(Difference::kTopViews);
  return out;
}

/// The listing's transcript without option 5's per-iteration actuator tables.
inline std::vector<std::string> without_option5_tables(const std::vector<std::string>& lines,
                                                       std::set<Difference>& used) {
  std::vector<std::string> out;
  bool in_option5 = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line == " Enter limit on iterations" || line == " (EUx,EUy,EUz,X,Y,Z)") {
      in_option5 = true;
    } else if (starts_with(line, " ITERATION =")) {
      in_option5 = false;
    }
    if (in_option5 && starts_with(line, "  SWIVEL POINT VECTORS")) {
      while (!out.empty() && out.back().empty()) {
        out.pop_back();
      }
      int rows = 0;
      while (i + 1 < lines.size() && rows < 12) {
        ++i;
        rows += starts_with(lines[i], " ACTUATOR(") ? 1 : 0;
      }
      used.insert(Difference::kOption5Tables);
      continue;
    }
    out.push_back(line);
  }
  return out;
}

/// A message tmbs adds: its first line's prefix, its lines, what it is.
struct PortMessage {
  std::string_view prefix;
  int lines;
  Difference id;
  bool stops;            // the session is compared up to it (then it ends)
  bool stops_at_result;  // ... up to the result before it (option 5's " ITERATION =")
};

inline constexpr std::array<PortMessage, 6> kPortMessages{{
    {" THE SOLUTION HAS THE PLATFORM BELOW THE BASE", 3, Difference::kBelowBaseWords, false, false},
    {" THE EPSILON LIMIT WAS NOT MET IN", 2, Difference::kToleranceCap, true, true},
    {" THE T MATRIX IS SINGULAR", 3, Difference::kSingularT, true, true},
    {" THE ITERATION DIVERGED", 3, Difference::kDiverged, true, true},
    {" THE S MATRIX IS SINGULAR", 4, Difference::kSingularS, true, false},
    {" THE NUMBERS OVERFLOW AT THIS INPUT", 2, Difference::kOverflow, true, false},
}};

/// tmbs's transcript without its certificate lines and its messages; `stop` is set to the
/// first line from which the listing may differ, and `stop_reason` to why.
inline std::vector<std::string> without_port_additions(const std::vector<std::string>& lines,
                                                       std::set<Difference>& used,
                                                       std::optional<std::size_t>& stop,
                                                       std::optional<Difference>& stop_reason) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (starts_with(line, " CERTIFIED:") || starts_with(line, " NOT CERTIFIED:")) {
      used.insert(Difference::kCertificateLine);
      continue;
    }
    const PortMessage* message = nullptr;
    for (const PortMessage& candidate : kPortMessages) {
      if (starts_with(line, candidate.prefix)) {
        message = &candidate;
      }
    }
    if (message == nullptr) {
      out.push_back(line);
      continue;
    }
    if (!out.empty() && out.back().empty()) {
      out.pop_back();  // the blank line before the words
    }
    i += static_cast<std::size_t>(message->lines - 1);
    used.insert(message->id);
    if (message->stops && !stop) {
      std::size_t at = out.size();
      if (message->stops_at_result) {
        for (std::size_t k = out.size(); k-- > 0;) {
          if (starts_with(out[k], " ITERATION =")) {
            at = k;
            break;
          }
        }
      }
      stop = at;
      stop_reason = message->id;
    }
  }
  return out;
}

inline bool is_number_char(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '+' ||
         c == 'E';
}

/// Whether tmbs's line equals the listing's, where each run of asterisks in the listing's
/// may stand for a number longer than the run.
inline bool same_line(const std::string& port, const std::string& listing, bool& widened) {
  if (port == listing) {
    return true;
  }
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < port.size() && j < listing.size()) {
    if (listing[j] == '*') {
      std::size_t width = 0;
      while (j + width < listing.size() && listing[j + width] == '*') {
        ++width;
      }
      std::size_t length = 0;
      while (i + length < port.size() && is_number_char(port[i + length])) {
        ++length;
      }
      if (length <= width) {
        return false;
      }
      widened = true;
      i += length;
      j += width;
      continue;
    }
    if (port[i] != listing[j]) {
      return false;
    }
    ++i;
    ++j;
  }
  return i == port.size() && j == listing.size();
}

}  // namespace detail

/// Compares tmbs's transcript (`port_status` its exit status) with the listing's.
inline Comparison compare_transcripts(const std::string& port_out, int port_status,
                                      const std::string& listing_out, bool listing_cut_off) {
  Comparison result;
  bool trailing_blanks = false;
  std::optional<std::size_t> stop;
  std::optional<Difference> stop_reason;
  std::vector<std::string> port = detail::without_port_additions(
      detail::common_form(port_out, result.used, trailing_blanks), result.used, stop, stop_reason);
  const std::vector<std::string> listing = detail::without_option5_tables(
      detail::common_form(listing_out, result.used, trailing_blanks), result.used);
  if (trailing_blanks) {
    result.used.insert(Difference::kTrailingBlanks);
  }
  if (port_status == 2 && !stop) {
    stop = port.size();  // tmbs refused an answer (stderr says which) and ended
    stop_reason = Difference::kRefusedAnswer;
  }
  const std::size_t common = std::min(port.size(), listing.size());
  std::size_t first_difference = common;
  bool widened = false;
  for (std::size_t k = 0; k < common; ++k) {
    if (!detail::same_line(port[k], listing[k], widened)) {
      first_difference = k;
      break;
    }
  }
  if (widened) {
    result.used.insert(Difference::kWidenedFields);
  }
  const bool ran_to_the_end = first_difference == common && port.size() == listing.size();
  if (ran_to_the_end && !listing_cut_off) {
    result.same = true;
    return result;
  }
  if (stop && first_difference >= *stop && listing.size() >= *stop) {
    result.used.insert(*stop_reason);
    result.same = true;
    return result;
  }
  std::ostringstream report;
  report << "first difference at line " << first_difference + 1 << " of the compared transcripts"
         << " (tmbs " << port.size() << " lines, the listing " << listing.size() << " lines"
         << (listing_cut_off ? ", cut off" : "") << (stop ? ", tmbs stops at line " : "");
  if (stop) {
    report << *stop + 1 << " (" << difference(*stop_reason).name << ")";
  }
  report << "):\n";
  const std::size_t from = first_difference >= 6 ? first_difference - 6 : 0;
  for (std::size_t k = from; k < first_difference + 4; ++k) {
    report << (k == first_difference ? ">" : " ") << " tmbs    |"
           << (k < port.size() ? port[k] : "<end>") << "\n"
           << (k == first_difference ? ">" : " ") << " listing |"
           << (k < listing.size() ? listing[k] : "<end>") << "\n";
  }
  result.report = report.str();
  return result;
}

}  // namespace tmbs::listing_testing
