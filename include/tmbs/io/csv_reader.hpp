#pragma once
/// \file
/// Rows of a CSV file as tmbs reads them: RFC 4180 fields (quoted fields may hold commas,
/// doubled quotes and line breaks, as TableWriter writes them), `#` comment lines and blank
/// lines skipped, CRLF or LF line ends, and a cap on the length of a record so that a huge
/// line is an error, not unbounded memory. Reads a FILE* through a large buffer or a byte
/// string; never throws for any bytes (only std::bad_alloc can escape).

#include <cstddef>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/io/numbers.hpp"  // parse_number, for the fields read

namespace tmbs::io {

/// Longest record accepted [bytes].
inline constexpr std::size_t kMaxCsvRecordBytes = std::size_t{1} << 20;

/// What CsvReader::next found.
enum class CsvReadStatus {
  kRecord,  ///< fields() holds the next record
  kEnd,     ///< no more records
  kError,   ///< error() says what was wrong, at line(); reading stops
};

/// Splits CSV input into records of fields.
class CsvReader {
 public:
  /// Reads the bytes of a string (kept by reference: they must outlive the reader).
  explicit CsvReader(std::string_view bytes, std::size_t max_record_bytes = kMaxCsvRecordBytes);
  /// Reads a file (not closed by the reader), through a buffer of at least max_record_bytes.
  explicit CsvReader(std::FILE* file, std::size_t max_record_bytes = kMaxCsvRecordBytes);

  /// Reads the next record that is neither blank nor a comment.
  CsvReadStatus next();
  /// The fields of the record; valid until the next call of next().
  std::span<const std::string_view> fields() const { return fields_; }
  /// The 1-based line on which the current record (or the error) starts.
  std::size_t line() const { return record_line_; }
  /// The error message after kError.
  const std::string& error() const { return error_; }

 private:
  bool refill();
  CsvReadStatus fail(std::string message);
  bool split(std::string_view record);
  /// The state of the search for the end of a record (csv_reader.cpp).
  struct RecordScan;
  /// Finds the end of the record at begin_ into `record`, refilling the buffer as needed:
  /// kRecord, or kEnd or kError (fail()) when there is none.
  CsvReadStatus find_record_end(RecordScan& record);

  std::FILE* file_ = nullptr;
  std::size_t max_record_bytes_;
  std::vector<char> buffer_;  // file mode: bytes [begin_, end_) not yet consumed
  const char* data_ = nullptr;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  bool at_stream_start_ = true;  // a UTF-8 byte order mark there is skipped
  bool failed_ = false;
  std::size_t next_line_ = 1;
  std::size_t record_line_ = 0;
  std::vector<std::string_view> fields_;
  std::string unquoted_;  // unescaped quoted fields; reserved per record so views stay valid
  std::string error_;
};

/// The name of a header title without a trailing unit: "L1 [in]" -> "L1"; spaces trimmed.
std::string_view column_name(std::string_view title);
/// The unit of a header title: "L1 [in]" -> "in", "L1" -> "".
std::string_view column_unit(std::string_view title);

/// A header row: column names found by name, ignoring case ("eux" is EUx).
class CsvHeader {
 public:
  CsvHeader() = default;
  explicit CsvHeader(std::span<const std::string_view> titles);

  std::size_t size() const { return titles_.size(); }
  const std::string& title(std::size_t column) const { return titles_[column]; }
  const std::string& name(std::size_t column) const { return names_[column]; }
  /// The column of a name ("L1" finds "L1" and "L1 [in]"); the first if it appears twice.
  std::optional<std::size_t> find(std::string_view name) const;
  /// How many columns have this name.
  std::size_t count(std::string_view name) const;
  /// The column whose name is nearest `name` but not it (one or two letters apart, ignoring
  /// case: "EUq" for EUx), for a did-you-mean; none when no name is that near. Columns named
  /// as one of `taken` (the other columns a command reads: EUy for EUx) are not offered.
  std::optional<std::size_t> nearest(std::string_view name,
                                     std::span<const std::string_view> taken = {}) const;

 private:
  std::vector<std::string> titles_;
  std::vector<std::string> names_;
};

}  // namespace tmbs::io
