#pragma once
/// \file
/// The row engine of the batch commands (lengths, wrench, rates, jacobian, pose, ...): reads
/// the input rows (one from the options, or one per row of a CSV file or standard input), runs
/// a command's function on each, passes the other input columns through and writes one result
/// row per input row, with a status column, as text, CSV or JSON.

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/batch_input.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::cli {

// The length limits and the statuses of the rows, as the application layer defines them.
using app::has_length_limit;
using app::kLengthsNotFinite;
using app::length_limits;
using app::stroke_problem;

using io::Cell;
using io::Column;
using io::InputGroup;

inline constexpr std::array<std::string_view, 6> kPoseColumns = {"EUx", "EUy", "EUz",
                                                                 "X",   "Y",   "Z"};
inline constexpr std::array<std::string_view, 6> kLengthColumns = {"L1", "L2", "L3",
                                                                   "L4", "L5", "L6"};

/// Options every batch command has.
struct CommonOptions {
  std::string input;            // --input FILE or -
  std::string format = "auto";  // --format
  std::string columns;          // --columns NAME,... (choose_columns)
  bool degrees = false;         // --degrees: angles and angular rates in degrees
  /// The command's columns shown by text on a terminal without --columns (none: all).
  std::span<const std::string_view> terminal_columns;
};

/// Adds --input, --format, --columns, --degrees and --config.
void add_common_options(CLI::App* command, CommonOptions& options, CommandContext& context);

/// Where a command writes the cells of a row: bounded, so that a command writing more or fewer
/// cells than it has columns is caught, not written past the row.
class CellCursor {
 public:
  CellCursor(Cell* begin, Cell* end) : next_(begin), end_(end) {}
  void put(Cell cell) {
    if (next_ == end_) {
      overflow_ = true;
      return;
    }
    *next_++ = cell;
  }
  /// Puts every coefficient of an Eigen vector (or row) in order.
  void put_vector(const auto& vector) {
    for (Eigen::Index k = 0; k < vector.size(); ++k) {
      put(vector(k));
    }
  }
  bool complete() const { return next_ == end_ && !overflow_; }

 private:
  Cell* next_;
  Cell* end_;
  bool overflow_ = false;
};

/// A command's work on one row: fills the result cells (all but the status) from the input
/// groups; returns false, with `message` set, when the row failed.
using RowFunction =
    std::function<bool(std::span<const Vector6d> inputs, CellCursor& cells, std::string& message)>;

/// A command's own text layout of one row, given the result columns and cells (after the
/// passed-through ones) and the passed-through columns and cells, for results that read better
/// as blocks than as one wide line.
struct RowView {
  std::span<const Column> passthrough_columns;
  std::span<const Cell> passthrough;
  std::span<const Cell> results;           // the command's cells, then the status
  std::span<const Column> result_columns;  // theirs (units [deg] with --degrees)
};
using TextBlockFunction = std::function<void(fmt::memory_buffer& out, const RowView& row)>;

/// Appends columns `names` with a unit and the decimals shown in text.
void add_columns(std::vector<Column>& columns, std::span<const std::string_view> names,
                 std::string_view unit, int decimals);
/// EUx, EUy, EUz [rad], X, Y, Z [in].
std::vector<Column> pose_columns();

/// Where a length limit is given, the per-row flag `within_stroke`.
void add_stroke_column(std::vector<Column>& columns, const ActuatorLimits& limits);
/// Puts the flag (where a length limit is given); false, with `message` naming the lengths
/// outside (stroke_problem), when the row is not within. A length on its limit is within it.
bool put_stroke(CellCursor& cells, const ActuatorLimits& limits, const Vector6d& length,
                std::string& message);

/// The certificate's cells (app::add_certificate_columns): yes/no and the two numbers, or no
/// values (an empty CSV field, JSON null, "-") when not certified.
void put_certificate(CellCursor& cells, const app::ReportedCertificate& certificate);

/// --stroke MIN,MAX read (empty text: not given).
Result<std::optional<app::GivenPair>> parse_stroke_option(const std::string& text);

/// Six numbers of an option, if it was given (empty text: none).
Result<std::optional<Vector6d>> parse_optional_six(const std::string& text,
                                                   std::string_view option);

/// For a command that writes several result rows per input row (one per assembly mode): the
/// number of result rows of an input row (at least 1); `row` is then called that many times.
using RowCountFunction = std::function<std::size_t(std::span<const Vector6d> inputs)>;

/// Reads the rows, runs `row` on each (`count` times when given) and writes the table. Returns
/// the exit status.
int run_rows(std::string_view command, const CommonOptions& options,
             std::span<const InputGroup> groups, std::vector<Column> result_columns,
             const RowFunction& row, const TextBlockFunction& text_block = nullptr,
             const RowCountFunction& count = nullptr);

/// The work of run_rows_ahead on its rows, done a block of rows ahead of their output:
/// `solve(slot, values, alongside, either)` works out the rows of a block that have values
/// (rows that failed upstream left out), in order, `values` holding each row's groups in
/// turn, and keeps the answers in `slot` (0 to kRowsAheadSlots - 1); meanwhile it runs
/// `alongside` on another thread (it writes the block before, from its slot) and `either`
/// (it reads the next block into a third slot) on whichever thread is to finish first, once
/// its share of the rows is done, or both after the rows; either may be empty. `begin(slot)`
/// is called before the RowFunction fills a block's rows, in the same order.
struct RowsAhead {
  std::function<void(int slot, std::span<const Vector6d> values,
                     const std::function<void()>& alongside, const std::function<void()>& either)>
      solve;
  std::function<void(int slot)> begin;
};

/// The blocks in flight: one written, one solved, one read.
inline constexpr std::size_t kRowsAheadSlots = 3;

/// Rows a block of run_rows_ahead holds.
inline constexpr std::size_t kRowsAheadBlock = 1024;

/// run_rows for a command whose rows are solved in blocks (`ahead`), the block before written
/// meanwhile: the same output and exit status, byte for byte. A failed write stops the run
/// after the block being solved. Notes the reading writes to standard error (angles that look
/// like degrees) come a block before the rows' (none for tmbs pose, whose input is lengths).
int run_rows_ahead(std::string_view command, const CommonOptions& options,
                   std::span<const InputGroup> groups, std::vector<Column> result_columns,
                   const RowsAhead& ahead, const RowFunction& row,
                   const TextBlockFunction& text_block = nullptr);

}  // namespace tmbs::cli
