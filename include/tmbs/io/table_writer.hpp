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
/// such as residuals, errors and bounds that span many orders of magnitude: 3 decimals, four
/// significant digits as in 7.870e-01, is the rule for them; CSV and JSON keep every digit), and
/// the factor its numbers are written with (180/pi for an angle computed in radians and shown in
/// degrees; else 1), and whether it echoes the input (the pose `lengths` was given, the lengths
/// `pose` was given, a passed-through column): a text table too wide for the terminal leaves
/// those out first, keeping the answer.
struct Column {
  std::string name;
  std::string unit;
  int text_decimals = 6;
  bool text_exponent = false;
  double scale = 1.0;
  bool text_echo = false;
};

/// A cell that has no value by design (a limit the command was not given, the level of a
/// volume): not a number, so not a non-finite one. Text writes "-", CSV an empty field, JSON
/// null. A row marked ok holds no NaN or infinity; where it has nothing to say it says NoValue.
struct NoValue {};
inline constexpr NoValue kNoValue{};

/// One value of a row. Strings are passed-through fields and words such as a status.
using Cell = std::variant<double, long long, bool, std::string_view, NoValue>;

/// The width [characters] that text tables fit on `out`: COLUMNS when the environment sets it
/// to a positive number (asked for, whatever `out` is), else the terminal's width when `out`
/// is a terminal, else 0 (no limit: a pipe or a file gets every column).
std::size_t text_width_limit(std::FILE* out);

/// The shown columns (positions `shown` in `columns`, `widths` [characters] each) that a text
/// table keeps within `limit` characters (0: no limit), a space between columns: a last status
/// column always, and at least one other; the echoes of the input (Column::text_echo) are left
/// out first, then the answer's own columns, each from the right. Returns the positions in
/// `shown` of the columns kept, increasing.
std::vector<std::size_t> text_columns_within(const std::vector<Column>& columns,
                                             const std::vector<std::size_t>& shown,
                                             const std::vector<std::size_t>& widths,
                                             std::size_t limit);

/// Turns off the fitting of text tables to text_width_limit for the rest of the process (a
/// command whose --columns names the columns: they are written as asked).
void keep_text_columns();

/// Writes a table to a FILE*, buffered. The rows are given whole (a cell per column); `shown`
/// picks the columns written and their order (positions in `columns`; empty: every column),
/// the same in every format. Text is aligned: each column as wide as its title, 12
/// characters, or the widest of its values in the first kTextProbeRows rows (or the rows
/// before the first flush), whichever is wider; so those rows are held back until then. A text
/// table wider than text_width_limit(out) loses columns (text_columns_within) until it fits, with
/// a note on stderr saying how many are shown and naming those left out.
class TableWriter {
 public:
  /// Rows whose text widths set the columns' widths.
  static constexpr std::size_t kTextProbeRows = 50;

  TableWriter(std::FILE* out, OutputFormat format, std::vector<Column> columns,
              std::vector<std::size_t> shown = {});
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;
  ~TableWriter();

  /// The columns, as given (shown or not).
  const std::vector<Column>& columns() const { return columns_; }

  /// Writes one row; `cells` has one value per column (shown or not). A row whose status
  /// column says ok but which holds a NaN or an infinity is written failed instead
  /// (non_finite_status), and counted (non_finite_rows).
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
  /// A text cell without padding.
  void append_cell_text(fmt::memory_buffer& out, const Cell& cell, std::size_t column) const;
  /// The text rows held back: their widths fix the columns', then they go out after the header.
  void settle_text();
  void append_text_row(const std::string_view* texts);
  /// Drops shown columns until the text fits the width limit; the positions (in the shown
  /// columns before) of those kept.
  std::vector<std::size_t> fit_text_width();
  /// A CSV or JSON cell: numbers in shortest round-trip form (JSON: null where not finite,
  /// -0.0 for negative zero), true/false, strings quoted as the format quotes them, NoValue
  /// as an empty field (CSV) or null (JSON).
  void write_cell_data(const Cell& cell, double scale = 1.0);
  void flush_if_full();

  std::FILE* out_;
  OutputFormat format_;
  std::size_t status_column_ = 0;  // the column named status (columns_.size(): none)
  std::vector<Cell> guarded_;      // a row marked failed for a non-finite number
  std::string guarded_status_;     // its status
  std::vector<Column> columns_;
  std::vector<std::size_t> shown_;        // positions in columns_, in the order written
  std::vector<std::size_t> text_widths_;  // per shown column
  fmt::memory_buffer buffer_;
  fmt::memory_buffer cell_text_;        // one cell's text, before its padding
  fmt::memory_buffer held_text_;        // the held-back text rows' cells, back to back
  std::vector<std::size_t> held_ends_;  // where each of their cells ends in held_text_
  bool text_settled_ = false;
  bool header_written_ = false;
  bool finished_ = false;
  bool any_row_ = false;
  bool failed_ = false;
  int error_number_ = 0;
};

/// The rows any TableWriter of this process marked failed because a number in a row marked
/// ok was not finite (see TableWriter::write_row).
long long non_finite_rows();

/// The position of the column named "status" (columns.size() if none).
std::size_t status_column(const std::vector<Column>& columns);

/// The status of a row marked ok (its cell at `status`, from status_column) whose cells are
/// not all finite numbers: "<column> is not a finite number", naming the first such column;
/// empty if the row is finite or not ok. One rule for every table: a row is ok only when its
/// numbers are.
std::string non_finite_status(const std::vector<Column>& columns, const Cell* cells,
                              std::size_t status);

/// Writes all of `text` to `out` (after what stdio holds for it) with as few write calls as
/// the system allows; false, with errno set, on a failed write.
bool write_whole(std::FILE* out, std::string_view text);

}  // namespace tmbs::io
