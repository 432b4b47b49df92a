#pragma once
/// \file
/// The input rows of a batch command: groups of six numbers (a pose, six lengths, six forces,
/// six rates) from options (`--pose 0.349,0,0,0,0,0`) or from the named columns of a CSV file
/// or standard input (`--input poses.csv`, `--input -`, or piped input without --input), with
/// the other columns passed through. Column names match ignoring case; a header's units are
/// converted to tmbs's (tmbs/io/units.hpp), and with `degrees` the angles and angular rates of
/// the options and of the columns without a unit are in degrees.

#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/common/result.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::io {

/// Six values that a command reads: their column names and, when given, the option's value.
struct InputGroup {
  std::array<std::string_view, 6> columns;  // e.g. EUx, EUy, EUz, X, Y, Z
  std::string_view option;                  // e.g. "--pose", for messages
  std::optional<Vector6d> value;            // the option's value, if given
};

/// Rows of input: one from the options alone, or one per data row of a CSV source.
class BatchInput {
 public:
  /// Opens `path` ("-" is standard input; "" means the options alone, or standard input when
  /// an option is missing and standard input is not a terminal) and reads its header. An
  /// Error if the file cannot be opened, the header lacks a column that no option supplies
  /// (with the nearest name in the header) or names a unit that is not the column's.
  static Result<std::unique_ptr<BatchInput>> open(const std::string& path,
                                                  std::span<const InputGroup> groups,
                                                  bool degrees = false);
  ~BatchInput();
  BatchInput(const BatchInput&) = delete;
  BatchInput& operator=(const BatchInput&) = delete;

  /// Titles of the passed-through columns, in input order.
  const std::vector<std::string>& passthrough_titles() const { return passthrough_titles_; }

  /// What next() found.
  /// kFailedRow: a row that failed where it was made (its `status` column is not ok, or a
  /// number is nan or inf as tmbs writes them); error() says why, and the passed-through
  /// fields are valid, but not the values.
  enum class Status { kRow, kEnd, kError, kFailedRow };
  /// Reads the next row: `values[g]` for group g and the passed-through fields (valid until the
  /// next call). On kError, error() names the line and the column.
  Status next(std::span<Vector6d> values);
  std::span<const std::string_view> passthrough() const { return passthrough_; }
  const std::string& error() const { return error_; }
  /// The line of the current row (0 for the options alone).
  std::size_t line() const { return reader_ ? reader_->line() : 0; }

 private:
  BatchInput() = default;

  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  std::unique_ptr<CsvReader> reader_;  // none: one row from the options
  bool options_row_done_ = false;
  CsvHeader header_;
  std::vector<InputGroup> groups_;
  std::vector<std::array<std::size_t, 6>> group_columns_;    // per group; empty -> option value
  std::vector<std::array<UnitScale, 6>> group_scales_;       // to tmbs's units, per column
  std::vector<std::array<bool, 6>> group_implicit_radians_;  // angles in radians by default
  std::vector<bool> group_from_file_;
  std::vector<std::size_t> passthrough_columns_;
  std::vector<std::string> passthrough_titles_;
  std::vector<std::string_view> passthrough_;
  std::optional<std::size_t> status_column_;  // an upstream command's `status` column
  std::string error_;
};

}  // namespace tmbs::io
