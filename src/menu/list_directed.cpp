#include "tmbs/menu/list_directed.hpp"

#include <algorithm>
#include <charconv>
#include <streambuf>
#include <system_error>
#include <vector>

#include <fmt/core.h>

#include "tmbs/io/numbers.hpp"

namespace tmbs::menu {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMaxQuoted = 40;
  std::string quoted = "\"";
  for (const char c : token.substr(0, kMaxQuoted)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f && c != '"' && c != '\\') {
      quoted += c;
    } else if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else {
      quoted += fmt::format("\\x{:02x}", static_cast<unsigned>(byte));
    }
  }
  if (token.size() > kMaxQuoted) {
    quoted += "...";
  }
  quoted += '"';
  return quoted;
}

bool parse_fortran_integer(std::string_view token, int& value) {
  std::string_view digits = token;
  if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) {
    digits.remove_prefix(1);
  }
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), is_digit)) {
    return false;
  }
  // from_chars takes a '-' but not a '+'.
  const std::string_view text = token.starts_with('+') ? token.substr(1) : token;
  int parsed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error != std::errc{} || end != text.data() + text.size()) {
    return false;
  }
  value = parsed;
  return true;
}

ListDirectedReader::ListDirectedReader(std::istream& in, std::size_t max_line_length)
    : in_(in), max_line_length_(max_line_length) {}

ListDirectedReader::LineStatus ListDirectedReader::next_line() {
  line_.clear();
  std::streambuf* buffer = in_.rdbuf();
  if (buffer == nullptr) {
    return LineStatus::kEnd;
  }
  using Traits = std::streambuf::traits_type;
  bool read_any = false;
  for (;;) {
    const Traits::int_type next = buffer->sbumpc();
    if (Traits::eq_int_type(next, Traits::eof())) {
      in_.setstate(std::ios_base::eofbit);
      if (!read_any) {
        return LineStatus::kEnd;
      }
      break;  // a last line without a newline is still a line
    }
    read_any = true;
    const char c = Traits::to_char_type(next);
    if (c == '\n') {
      break;
    }
    if (line_.size() >= max_line_length_) {
      ++line_number_;
      line_.clear();
      return LineStatus::kTooLong;  // the rest of the line stays unread: never unbounded
    }
    line_ += c;
  }
  ++line_number_;
  // A UTF-8 byte order mark at the start of the input (editors and spreadsheets write one) is
  // not part of the first answer.
  if (line_number_ == 1 && line_.starts_with(kUtf8ByteOrderMark)) {
    line_.erase(0, kUtf8ByteOrderMark.size());
  }
  return LineStatus::kOk;
}

ReadResult ListDirectedReader::too_long() const {
  return {ReadResult::Kind::kBadInput, line_number_,
          fmt::format("line longer than {} characters", max_line_length_)};
}

namespace {

/// The list-directed scan shared by every read: calls `assign(index, token)` for each value
/// (null values skip their index) and returns the first failure.
template <typename NextLine, typename Assign>
ReadResult scan_list(std::string& line, const int& line_number, std::size_t count,
                     NextLine next_line, Assign assign) {
  if (ReadResult started = next_line(); !started.ok()) {
    return started;  // each read starts on a fresh line
  }
  std::size_t pos = 0;
  bool after_comma = true;  // the start of the read counts as a comma for null values
  std::size_t index = 0;
  while (index < count) {
    while (pos < line.size() && is_blank(line[pos])) {
      ++pos;
    }
    if (pos == line.size()) {  // the end of a line is a blank: go on to the next one
      if (ReadResult more = next_line(); !more.ok()) {
        return more;
      }
      pos = 0;
      continue;
    }
    const char c = line[pos];
    if (c == '/') {
      break;  // the remaining variables keep their values
    }
    if (c == ',') {
      if (after_comma) {
        ++index;  // a null value
      }
      after_comma = true;
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    while (pos < line.size() && !is_blank(line[pos]) && line[pos] != ',' && line[pos] != '/') {
      ++pos;
    }
    const std::string_view token(line.data() + start, pos - start);
    after_comma = false;
    io::ListItem item;
    if (!io::parse_list_item(token, item)) {
      return {ReadResult::Kind::kBadInput, line_number,
              fmt::format("expected a repeat count (a positive integer) before '*', got {}",
                          quote_token(token))};
    }
    // Repeats beyond the variables of this read are dropped like the rest of its last line.
    const std::size_t used = std::min(item.repeat, count - index);
    for (std::size_t k = 0; k < used; ++k) {
      if (!item.value.empty()) {  // `r*` alone is r null values
        if (ReadResult assigned = assign(index, item.value); !assigned.ok()) {
          return assigned;
        }
      }
      ++index;
    }
  }
  return {};
}

}  // namespace

ReadResult ListDirectedReader::read_reals(std::span<double> values,
                                          std::span<const RealField> fields) {
  std::vector<double> answers(values.begin(), values.end());
  auto next = [this] { return read_next_line(); };
  auto assign = [&](std::size_t index, std::string_view token) -> ReadResult {
    const std::string_view name = index < fields.size() ? fields[index].name : "a value";
    const RealDomain domain = index < fields.size() ? fields[index].domain : RealDomain::kAny;
    double value = 0.0;
    // The options' number syntax and wording (tmbs/io/numbers.hpp), said as "expected ...".
    switch (io::parse_real(token, value)) {
      case io::NumberParse::kOk:
        break;
      case io::NumberParse::kNonFinite:
        return {ReadResult::Kind::kBadInput, line_number_,
                fmt::format("expected a finite number for {}, got {}", name, quote_token(token))};
      case io::NumberParse::kOutOfRange:
        return {ReadResult::Kind::kBadInput, line_number_,
                fmt::format("expected a number within double precision range for {}, got {}", name,
                            quote_token(token))};
      case io::NumberParse::kEmpty:
      case io::NumberParse::kNotANumber:
        return {ReadResult::Kind::kBadInput, line_number_,
                fmt::format("expected a number for {}, got {}", name, quote_token(token))};
    }
    if (domain == RealDomain::kPositive && !(value > 0.0)) {
      return {ReadResult::Kind::kBadInput, line_number_,
              fmt::format("expected a positive number for {}, got {}", name, quote_token(token))};
    }
    answers[index] = value;
    return {};
  };
  ReadResult result = scan_list(line_, line_number_, values.size(), next, assign);
  if (result.ok()) {
    std::copy(answers.begin(), answers.end(), values.begin());
  }
  return result;
}

ReadResult ListDirectedReader::read_integer(int& value, std::string_view name) {
  int answer = value;
  auto next = [this] { return read_next_line(); };
  auto assign = [&](std::size_t, std::string_view token) -> ReadResult {
    if (!parse_fortran_integer(token, answer)) {
      return {ReadResult::Kind::kBadInput, line_number_,
              fmt::format("expected an integer for {}, got {}", name, quote_token(token))};
    }
    return {};
  };
  ReadResult result = scan_list(line_, line_number_, 1, next, assign);
  if (result.ok()) {
    value = answer;
  }
  return result;
}

ReadResult ListDirectedReader::read_next_line() {
  switch (next_line()) {
    case LineStatus::kOk:
      return {};
    case LineStatus::kEnd:
      return {ReadResult::Kind::kEndOfInput, line_number_, "input ended"};
    case LineStatus::kTooLong:
      return too_long();
  }
  return {};
}

ReadResult ListDirectedReader::read_pause() { return read_next_line(); }

}  // namespace tmbs::menu
