#pragma once
/// \file
/// Results as rows of named columns, written as aligned text, CSV or JSON. CSV and JSON carry
/// every number in its shortest round-trip form, so nothing is lost between tools; text is for
/// people. Rows are streamed: memory stays bounded however many rows are written.

#include <cstdio>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"  // append_shortest, for the numbers written

namespace tmbs::io {

/// --format text|csv|json.
enum class OutputFormat { kText, kCsv, kJson };

/// Parses "text", "csv" or "json".
bool parse_output_format(std::string_view name, OutputFormat& format);

/// A column: its name (the report's, e.g. "L1"), its unit ("in", "rad/s", "" for none), the
/// decimals it shows in text output, and whether text shows it in exponent form (for values
/// such as residuals that span many orders of magnitude).
struct Column {
  std::string name;
  std::string unit;
  int text_decimals = 6;
  bool text_exponent = false;
};

/// One value of a row. Strings are passed-through fields and words such as a status.
using Cell = std::variant<double, long long, bool, std::string_view>;

/// Writes a table to a FILE*, buffered.
class TableWriter {
 public:
  TableWriter(std::FILE* out, OutputFormat format, std::vector<Column> columns);
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;
  ~TableWriter();

  /// The columns, as given.
  const std::vector<Column>& columns() const { return columns_; }

  /// Writes one row; `cells` has one value per column.
  void write_row(const std::vector<Cell>& cells);
  /// Writes one row from a pointer to columns().size() cells (no allocation).
  void write_row(const Cell* cells);
  /// Ends the table (closes the JSON array) and flushes. Called by the destructor if needed.
  void finish();
  /// Writes out the rows so far (whole rows, in one write call where the stream has a file
  /// descriptor, so that appends from several processes keep lines whole).
  void flush();
  /// Whether a write failed (then nothing more is written), and its errno.
  bool failed() const { return failed_; }
  int error_number() const { return error_number_; }

 private:
  void write_header();
  void write_cell_text(const Cell& cell, std::size_t column);
  /// A CSV or JSON cell: numbers in shortest round-trip form (JSON: null where not finite,
  /// -0.0 for negative zero), true/false, strings quoted as the format quotes them.
  void write_cell_data(const Cell& cell);
  void flush_if_full();

  std::FILE* out_;
  OutputFormat format_;
  std::vector<Column> columns_;
  std::vector<std::size_t> text_widths_;
  fmt::memory_buffer buffer_;
  bool header_written_ = false;
  bool finished_ = false;
  bool any_row_ = false;
  bool failed_ = false;
  int error_number_ = 0;
};

/// Writes all of `text` to `out` (after what stdio holds for it) with as few write calls as
/// the system allows; false, with errno set, on a failed write.
bool write_whole(std::FILE* out, std::string_view text);

}  // namespace tmbs::io
