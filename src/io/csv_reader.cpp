#include "tmbs/io/csv_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

namespace tmbs::io {
namespace {

/// Bytes read from a file at a time [bytes].
constexpr std::size_t kReadChunkBytes = std::size_t{1} << 20;

bool is_space(char c) { return c == ' ' || c == '\t'; }

}  // namespace

CsvReader::CsvReader(std::string_view bytes, std::size_t max_record_bytes)
    : max_record_bytes_(max_record_bytes), data_(bytes.data()), end_(bytes.size()), eof_(true) {}

CsvReader::CsvReader(std::FILE* file, std::size_t max_record_bytes)
    : file_(file), max_record_bytes_(max_record_bytes) {
  buffer_.resize(max_record_bytes_ + 2 + kReadChunkBytes);
  data_ = buffer_.data();
}

CsvReadStatus CsvReader::fail(std::string message) {
  failed_ = true;
  error_ = std::move(message);
  return CsvReadStatus::kError;
}

bool CsvReader::refill() {
  if (eof_ || file_ == nullptr) {
    eof_ = true;
    return true;
  }
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  const std::size_t count = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
  end_ += count;
  if (count == 0) {
    if (std::ferror(file_) != 0) {
      error_ = std::string("read error: ") + std::strerror(errno);
      return false;
    }
    eof_ = true;
  }
  return true;
}

/// The end of a record: the first line break outside quotes (any line break, for a comment).
struct CsvReader::RecordScan {
  std::size_t line_breaks = 0;
  bool in_quotes = false;
  bool decided = false;  // whether the first non-blank character has been seen
  bool comment = false;
  bool blank = true;
  std::size_t record_end = 0;

  /// Of the bytes [scan, stop) of the record (no line break among them): the first non-blank
  /// character, until one is seen, and the quotes (outside a comment).
  void scan_segment(const char* data, std::size_t scan, std::size_t stop) {
    if (!decided) {
      for (std::size_t p = scan; p < stop; ++p) {
        if (!is_space(data[p]) && data[p] != '\r') {
          decided = true;
          blank = false;
          comment = data[p] == '#';
          break;
        }
      }
    }
    if (!comment) {
      const char* quote = data + scan;
      const char* const segment_end = data + stop;
      while (quote < segment_end &&
             (quote = static_cast<const char*>(std::memchr(
                  quote, '"', static_cast<std::size_t>(segment_end - quote)))) != nullptr) {
        in_quotes = !in_quotes;
        ++quote;
      }
    }
  }
};

CsvReadStatus CsvReader::find_record_end(RecordScan& record) {
  std::size_t scan = begin_;
  for (;;) {
    const void* found = scan < end_ ? std::memchr(data_ + scan, '\n', end_ - scan) : nullptr;
    const std::size_t stop =
        found != nullptr ? static_cast<std::size_t>(static_cast<const char*>(found) - data_) : end_;
    if (at_stream_start_ && (end_ - begin_ >= 3 || eof_)) {
      at_stream_start_ = false;
      if (end_ - begin_ >= 3 && std::string_view(data_ + begin_, 3) == "\xEF\xBB\xBF") {
        begin_ += 3;  // Excel's "CSV UTF-8" starts with a byte order mark: skip it
        scan = begin_;
      }
    }
    record.scan_segment(data_, scan, stop);
    if (stop - begin_ > max_record_bytes_) {
      record_line_ = next_line_;
      // The record runs on because a quote is open.
      if (record.in_quotes && record.line_breaks > 0) {
        return fail("line " + std::to_string(next_line_) +
                    ": a quoted field is not closed within " + std::to_string(max_record_bytes_) +
                    " bytes");
      }
      return fail("line " + std::to_string(next_line_) + " is longer than " +
                  std::to_string(max_record_bytes_) + " bytes");
    }
    if (found != nullptr) {
      record.decided = true;
      if (!record.in_quotes) {
        record.record_end = stop;
        return CsvReadStatus::kRecord;
      }
      ++record.line_breaks;
      scan = stop + 1;
      continue;
    }
    if (eof_) {
      if (begin_ == end_) {
        return CsvReadStatus::kEnd;
      }
      if (record.in_quotes) {
        record_line_ = next_line_;
        return fail("line " + std::to_string(next_line_) + ": a quoted field is not closed");
      }
      record.record_end = end_;
      return CsvReadStatus::kRecord;
    }
    const std::size_t offset = begin_;
    if (!refill()) {
      record_line_ = next_line_;
      return fail(error_);
    }
    scan = stop - offset;
  }
}

CsvReadStatus CsvReader::next() {
  if (failed_) {
    return CsvReadStatus::kError;
  }
  for (;;) {
    RecordScan record;
    if (const CsvReadStatus found = find_record_end(record); found != CsvReadStatus::kRecord) {
      return found;
    }
    const std::string_view text(data_ + begin_, record.record_end - begin_);
    record_line_ = next_line_;
    next_line_ += record.line_breaks + 1;
    begin_ = record.record_end < end_ ? record.record_end + 1 : end_;
    if (record.blank || record.comment) {
      continue;
    }
    if (!split(text)) {
      return CsvReadStatus::kError;
    }
    return CsvReadStatus::kRecord;
  }
}

bool CsvReader::split(std::string_view record) {
  if (!record.empty() && record.back() == '\r') {
    record.remove_suffix(1);
  }
  fields_.clear();
  unquoted_.clear();
  unquoted_.reserve(record.size());  // unescaped text is never longer: views stay valid
  const std::size_t n = record.size();
  std::size_t i = 0;
  for (;;) {
    std::size_t lead = i;
    while (lead < n && is_space(record[lead])) {
      ++lead;
    }
    if (lead < n && record[lead] == '"') {
      i = lead + 1;
      const std::size_t start = unquoted_.size();
      for (;;) {
        if (i >= n) {
          fail("line " + std::to_string(record_line_) + ": a quoted field is not closed");
          return false;
        }
        const char c = record[i];
        if (c == '"') {
          if (i + 1 < n && record[i + 1] == '"') {
            unquoted_.push_back('"');
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        unquoted_.push_back(c);
        ++i;
      }
      fields_.emplace_back(unquoted_.data() + start, unquoted_.size() - start);
      while (i < n && is_space(record[i])) {
        ++i;
      }
      if (i == n) {
        return true;
      }
      if (record[i] != ',') {
        fail("line " + std::to_string(record_line_) + ", field " + std::to_string(fields_.size()) +
             ": text after the closing quote");
        return false;
      }
      ++i;
      if (i == n) {
        fields_.emplace_back();
        return true;
      }
      continue;
    }
    const std::size_t comma = record.find(',', i);
    // A carriage return inside a line (outside quotes): the lines end in CR alone, as old Mac
    // files do, and the whole file reads as one line.
    if (record.substr(i, comma == std::string_view::npos ? record.npos : comma - i).find('\r') !=
        std::string_view::npos) {
      fail("line " + std::to_string(record_line_) +
           ": a carriage return inside the line: the file's lines end in CR alone (convert "
           "them to LF or CR LF line endings)");
      return false;
    }
    if (comma == std::string_view::npos) {
      fields_.push_back(record.substr(i));
      return true;
    }
    fields_.push_back(record.substr(i, comma - i));
    i = comma + 1;
  }
}

std::string_view column_name(std::string_view title) {
  title = trim_field(title);
  if (!title.empty() && title.back() == ']') {
    const std::size_t open = title.rfind('[');
    if (open != std::string_view::npos) {
      return trim_field(title.substr(0, open));
    }
  }
  return title;
}

std::string_view column_unit(std::string_view title) {
  title = trim_field(title);
  if (!title.empty() && title.back() == ']') {
    const std::size_t open = title.rfind('[');
    if (open != std::string_view::npos) {
      return trim_field(title.substr(open + 1, title.size() - open - 2));
    }
  }
  return {};
}

CsvHeader::CsvHeader(std::span<const std::string_view> titles) {
  titles_.reserve(titles.size());
  names_.reserve(titles.size());
  for (const std::string_view title : titles) {
    titles_.emplace_back(trim_field(title));
    names_.emplace_back(column_name(title));
  }
}

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (lower(a[k]) != lower(b[k])) {
      return false;
    }
  }
  return true;
}

/// The edit distance between two names, ignoring case (names are short: a header's titles).
std::size_t name_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t change = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({change, row[j - 1] + 1, above + 1});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::size_t> CsvHeader::find(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (same_name(names_[i], name)) {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t CsvHeader::count(std::string_view name) const {
  std::size_t found = 0;
  for (const std::string& column : names_) {
    found += same_name(column, name) ? std::size_t{1} : std::size_t{0};
  }
  return found;
}

std::optional<std::size_t> CsvHeader::nearest(std::string_view name,
                                              std::span<const std::string_view> taken) const {
  std::optional<std::size_t> best;
  std::size_t best_distance = name.size() <= 2 ? 1 : 2;  // at most this many edits
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (std::any_of(taken.begin(), taken.end(),
                    [&](std::string_view other) { return same_name(names_[i], other); })) {
      continue;
    }
    const std::size_t distance = name_distance(names_[i], name);
    if (distance > 0 && distance <= best_distance && (!best || distance < best_distance)) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace tmbs::io
