#pragma once
// The parts of the row engine (row_engine.cpp) that run_rows and run_rows_ahead
// (row_blocks.cpp) share: the run's input and output set up, one row filled and written, the
// end of the run.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/row_engine.hpp"
#include "tmbs/io/batch_input.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli::detail {

/// A run of rows: its input, the table (or the command's text blocks) its rows are written
/// to, and the count of the rows so far.
struct RowOutput {
  std::unique_ptr<io::BatchInput> input;
  std::string input_name;              // --input as given ("" or "-": standard input)
  std::vector<Column> result_columns;  // the command's, then status
  std::size_t passthrough_count = 0;   // the input's columns passed through, before them
  std::size_t column_count = 0;        // of a row
  bool blocks = false;                 // written as the command's text blocks, not a table
  TextBlockFunction text_block;
  std::vector<Column> block_columns;  // every column, for the text blocks
  fmt::memory_buffer block;
  std::optional<io::TableWriter> table;
  std::size_t rows = 0;  // input rows
  std::size_t failed_rows = 0;
  std::size_t first_failed_line = 0;
  std::string message;  // why the last row failed
};

/// An input row as the row's cells take it: the passed-through fields, what failed upstream
/// (kFailedRow), its status (kRow or kFailedRow) and line.
struct RowSource {
  std::span<const std::string_view> passthrough;
  const std::string& upstream_error;
  io::BatchInput::Status status;
  std::size_t line;
};

/// Opens the input and the output of a run into `out`; the exit status of a usage error.
std::optional<int> open_rows(std::string_view command, const CommonOptions& options,
                             std::span<const InputGroup> groups, std::vector<Column> result_columns,
                             const TextBlockFunction& text_block, RowOutput& out);

/// Fills a row's cells by `row` and writes them, counting the row as failed where it is; the
/// exit status where the run stops (a row that does not match the columns, a failed write).
std::optional<int> emit_row(std::string_view command, RowOutput& out, const RowSource& source,
                            const RowFunction& row, std::span<const Vector6d> values,
                            std::vector<Cell>& cells);

/// The exit status of input that cannot be read on, after the rows before it are written.
int input_failed(std::string_view command, RowOutput& out);

/// The end of a run that read all its input: the table finished, the exit status.
int finish_rows(std::string_view command, RowOutput& out);

}  // namespace tmbs::cli::detail
