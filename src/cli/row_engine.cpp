#include "tmbs/cli/row_engine.hpp"

#include "row_engine_parts.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::cli {

void add_common_options(CLI::App* command, CommonOptions& options, CommandContext& context) {
  command->add_option("-i,--input", options.input,
                      "CSV file of input rows (a header row names the columns, with units such as "
                      "[deg] or [mm] where they are not tmbs's), - for standard input (read "
                      "without --input when it is piped)");
  add_degrees_option(command, options.degrees);
  add_format_option(command, options.format);
  add_columns_option(command, options.columns);
  add_config_option(command, context);
}

void add_columns(std::vector<Column>& columns, std::span<const std::string_view> names,
                 std::string_view unit, int decimals) {
  for (const std::string_view name : names) {
    columns.push_back({std::string(name), std::string(unit), decimals});
  }
}

std::vector<Column> pose_columns() {
  std::vector<Column> columns;
  add_columns(columns, std::span(kPoseColumns).first(3), "rad", 6);
  add_columns(columns, std::span(kPoseColumns).last(3), "in", 4);
  return columns;
}

void add_stroke_column(std::vector<Column>& columns, const ActuatorLimits& limits) {
  if (has_length_limit(limits)) {
    columns.push_back({"within_stroke", "", 0});
  }
}

void put_certificate(CellCursor& cells, const app::ReportedCertificate& certificate) {
  cells.put(certificate.certified);
  if (certificate.certified) {
    cells.put(certificate.unique_within);
    cells.put(certificate.error_bound);
  } else {
    cells.put(io::kNoValue);
    cells.put(io::kNoValue);
  }
}

bool put_stroke(CellCursor& cells, const ActuatorLimits& limits, const Vector6d& length,
                std::string& message) {
  if (!has_length_limit(limits)) {
    return true;
  }
  std::string problem = stroke_problem(limits, length);
  cells.put(problem.empty());
  if (problem.empty()) {
    return true;
  }
  message = std::move(problem);
  return false;
}

Result<std::optional<app::GivenPair>> parse_stroke_option(const std::string& text) {
  if (text.empty()) {
    return std::optional<app::GivenPair>();
  }
  app::GivenPair stroke{{}, text};
  if (auto parsed = io::parse_values(text, "--stroke", stroke.values); !parsed) {
    return parsed.error();
  }
  return std::optional<app::GivenPair>(stroke);
}

Result<std::optional<Vector6d>> parse_optional_six(const std::string& text,
                                                   std::string_view option) {
  if (text.empty()) {
    return std::optional<Vector6d>();
  }
  auto parsed = io::parse_vector6(text, option);
  if (!parsed) {
    return parsed.error();
  }
  return std::optional<Vector6d>(*parsed);
}

namespace {

/// The table's columns: the input's passed-through columns, then `result_columns` (in degrees
/// where asked, each marked when it echoes an input column) and status, which it gains;
/// `passthrough_count` is set to the number of passed-through columns.
std::vector<Column> table_columns(const io::BatchInput& input, std::span<const InputGroup> groups,
                                  bool degrees, std::vector<Column>& result_columns,
                                  std::size_t& passthrough_count) {
  if (degrees) {
    io::show_in_degrees(result_columns);
  }
  // A result column named as an input column echoes it: a narrow text table leaves it out
  // before the answer (the lengths of `lengths`, the pose of `pose`).
  for (Column& column : result_columns) {
    column.text_echo = std::ranges::any_of(groups, [&column](const InputGroup& group) {
      return std::ranges::find(group.columns, column.name) != group.columns.end();
    });
  }
  result_columns.push_back({"status", "", 0});
  // No header repeats a name: a passed-through column named as a result (or as an earlier
  // passed-through one) becomes in_<name>, then in2_<name>, in3_<name>, ...
  UniqueColumnNames unique_name(result_columns);
  std::vector<Column> columns;
  columns.reserve(input.passthrough_titles().size() + result_columns.size());
  for (const std::string& title : input.passthrough_titles()) {
    columns.push_back({unique_name(io::column_name(title)), std::string(io::column_unit(title)), 0,
                       false, 1.0, true});
  }
  passthrough_count = columns.size();
  columns.insert(columns.end(), result_columns.begin(), result_columns.end());
  return columns;
}

/// The results of a row by `row` into `cells` after the passed-through ones: whether the row
/// is ok (`message` saying why not: a row is ok only when every number in it is finite), or
/// nothing when the row did not fill its columns.
std::optional<bool> row_results(const RowFunction& row, std::span<const Vector6d> values,
                                const std::vector<Column>& result_columns,
                                std::size_t passthrough_count, std::vector<Cell>& cells,
                                std::string& message) {
  CellCursor cursor(cells.data() + passthrough_count, cells.data() + cells.size() - 1);
  bool ok = row(values, cursor, message);
  if (!cursor.complete()) {
    return std::nullopt;
  }
  for (std::size_t c = passthrough_count; ok && c + 1 < cells.size(); ++c) {
    if (const double* value = std::get_if<double>(&cells[c]); value && !std::isfinite(*value)) {
      ok = false;
      message =
          fmt::format("{} is not a finite number", result_columns[c - passthrough_count].name);
    }
  }
  return ok;
}

/// Writes a row as the command's text block, which formats the numbers itself: in the
/// columns' units (degrees). False when the write failed (errno says why).
bool write_text_block(const TextBlockFunction& text_block, const std::vector<Column>& block_columns,
                      std::size_t passthrough_count, std::vector<Cell>& cells,
                      fmt::memory_buffer& block) {
  for (std::size_t c = passthrough_count; c + 1 < cells.size(); ++c) {
    if (double* value = std::get_if<double>(&cells[c])) {
      *value *= block_columns[c].scale;
    }
  }
  block.clear();
  const std::span<const Cell> all(cells);
  text_block(block, RowView{std::span(block_columns).first(passthrough_count),
                            all.first(passthrough_count), all.subspan(passthrough_count),
                            std::span(block_columns).subspan(passthrough_count)});
  return io::write_whole(stdout, std::string_view(block.data(), block.size()));
}

/// The exit status of a failed write (the table's end, or the output's flush), or nothing
/// when the output is complete; `table` is empty where text blocks were written.
std::optional<int> finish_table(std::string_view command, std::optional<io::TableWriter>& table) {
  if (table) {
    table->finish();
    if (table->failed()) {
      return usage_error(command, fmt::format("cannot write the output: {}",
                                              std::strerror(table->error_number())));
    }
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error(command, written.message());
  }
  return std::nullopt;
}

/// The exit status of input that cannot be read on: the rows before it are written first (if
/// they could not be, that is the failure to report, with no count of rows that never reached
/// the output), then what is wrong with the input.
int report_input_failure(std::string_view command, const std::string& input_name,
                         const io::BatchInput& input, std::size_t rows,
                         std::optional<io::TableWriter>& table) {
  if (const std::optional<int> failed = finish_table(command, table)) {
    return *failed;
  }
  tmbs::io::message(
      "tmbs {}: input {}: {} ({} {} written before it)", command,
      input_name.empty() || input_name == "-" ? std::string("standard input") : input_name,
      input.error(), rows, rows == 1 ? "row" : "rows");
  return kExitUsage;
}

/// Fills the cells of one output row: the passed-through fields, the results by `row` (NaN for
/// a row that failed upstream, `status`), and the status, "ok" or `message`. Whether the row is
/// ok, or nothing when the row did not fill its columns.
std::optional<bool> fill_row(std::span<const std::string_view> passthrough,
                             const std::string& upstream_error, io::BatchInput::Status status,
                             const RowFunction& row, std::span<const Vector6d> values,
                             const std::vector<Column>& result_columns,
                             std::size_t passthrough_count, std::vector<Cell>& cells,
                             std::string& message) {
  for (std::size_t p = 0; p < passthrough_count; ++p) {
    cells[p] = passthrough[p];
  }
  message.clear();
  bool ok = false;
  if (status == io::BatchInput::Status::kFailedRow) {
    // A row that failed upstream: passed on as failed, with no results.
    for (std::size_t c = passthrough_count; c + 1 < cells.size(); ++c) {
      cells[c] = std::numeric_limits<double>::quiet_NaN();
    }
    message = upstream_error;
  } else if (const std::optional<bool> computed =
                 row_results(row, values, result_columns, passthrough_count, cells, message)) {
    ok = *computed;
  } else {
    return std::nullopt;
  }
  cells.back() = ok ? std::string_view("ok") : std::string_view(message);
  return ok;
}

/// Writes a row's cells, as the command's text block (`blocks`) or to the table; the errno of
/// a failed write (a broken pipe or a full disk stops the work), or nothing.
std::optional<int> write_cells(bool blocks, const TextBlockFunction& text_block,
                               const std::vector<Column>& block_columns,
                               std::size_t passthrough_count, std::vector<Cell>& cells,
                               fmt::memory_buffer& block, std::optional<io::TableWriter>& table) {
  if (blocks) {
    if (!write_text_block(text_block, block_columns, passthrough_count, cells, block)) {
      return errno;
    }
  } else {
    table->write_row(cells.data());
    if (table->failed()) {
      return table->error_number();
    }
  }
  return std::nullopt;
}

/// The exit status of rows that were all written: 1, saying how many failed and the first's
/// line (or the one message of a single value given by an option), when some did; else 0.
int rows_status(std::string_view command, const io::BatchInput& input, const std::string& message,
                std::size_t rows, std::size_t failed_rows, std::size_t first_failed_line) {
  if (failed_rows > 0) {
    if (input.line() == 0) {
      tmbs::io::message("tmbs {}: {}", command, message);
    } else {
      tmbs::io::message("tmbs {}: {} of {} {} failed (the first on line {}); see the status column",
                        command, failed_rows, rows, rows == 1 ? "row" : "rows", first_failed_line);
    }
    return kExitSomeRowsFailed;
  }
  return kExitOk;
}

}  // namespace

namespace detail {

std::optional<int> open_rows(std::string_view command, const CommonOptions& options,
                             std::span<const InputGroup> groups, std::vector<Column> result_columns,
                             const TextBlockFunction& text_block, RowOutput& out) {
  const Result<io::OutputFormat> chosen = choose_format(options.format);
  if (!chosen) {
    return usage_error(command, chosen.message());
  }
  const io::OutputFormat format = *chosen;
  Result<std::unique_ptr<io::BatchInput>> opened =
      io::BatchInput::open(options.input, groups, options.degrees);
  if (!opened) {
    return usage_error(command, opened.message());
  }
  out.input = std::move(*opened);
  out.input_name = options.input;
  std::vector<Column> columns =
      table_columns(*out.input, groups, options.degrees, result_columns, out.passthrough_count);
  out.result_columns = std::move(result_columns);
  Result<std::vector<std::size_t>> shown =
      choose_columns(command, options.columns, columns, format, options.terminal_columns);
  if (!shown) {
    return usage_error(command, shown.message());
  }
  out.column_count = columns.size();
  // A command's own text blocks show every column: --columns makes it a table.
  out.blocks = format == io::OutputFormat::kText && text_block && options.columns.empty();
  out.text_block = text_block;
  // Text blocks are written as they are made: no table writer then (its end would add an
  // empty header line after the last block, unchecked).
  if (out.blocks) {
    out.block_columns = std::move(columns);
  } else {
    out.table.emplace(stdout, format, std::move(columns), std::move(*shown));
  }
  return std::nullopt;
}

std::optional<int> emit_row(std::string_view command, RowOutput& out, const RowSource& source,
                            const RowFunction& row, std::span<const Vector6d> values,
                            std::vector<Cell>& cells) {
  const std::optional<bool> ok =
      fill_row(source.passthrough, source.upstream_error, source.status, row, values,
               out.result_columns, out.passthrough_count, cells, out.message);
  if (!ok) {
    tmbs::io::message("tmbs {}: internal error: a row does not match the columns", command);
    return kExitUsage;
  }
  if (!*ok) {
    if (out.failed_rows == 0) {
      out.first_failed_line = source.line;
    }
    ++out.failed_rows;
  }
  if (const std::optional<int> error_number =
          write_cells(out.blocks, out.text_block, out.block_columns, out.passthrough_count, cells,
                      out.block, out.table)) {
    return usage_error(command,
                       fmt::format("cannot write the output: {}", std::strerror(*error_number)));
  }
  return std::nullopt;
}

int input_failed(std::string_view command, RowOutput& out) {
  return report_input_failure(command, out.input_name, *out.input, out.rows, out.table);
}

int finish_rows(std::string_view command, RowOutput& out) {
  if (const std::optional<int> failed = finish_table(command, out.table)) {
    return *failed;
  }
  return rows_status(command, *out.input, out.message, out.rows, out.failed_rows,
                     out.first_failed_line);
}

}  // namespace detail

int run_rows(std::string_view command, const CommonOptions& options,
             std::span<const InputGroup> groups, std::vector<Column> result_columns,
             const RowFunction& row, const TextBlockFunction& text_block,
             const RowCountFunction& count) {
  detail::RowOutput out;
  if (const std::optional<int> failed =
          detail::open_rows(command, options, groups, std::move(result_columns), text_block, out)) {
    return *failed;
  }
  io::BatchInput& input = *out.input;
  std::vector<Cell> cells(out.column_count);
  std::vector<Vector6d> values(groups.size());
  for (;;) {
    const io::BatchInput::Status status = input.next(values);
    if (status == io::BatchInput::Status::kEnd) {
      break;
    }
    if (status == io::BatchInput::Status::kError) {
      return detail::input_failed(command, out);
    }
    ++out.rows;
    // A failed row upstream has no values to count its results by: one row.
    const std::size_t repeats = count && status != io::BatchInput::Status::kFailedRow
                                    ? std::max<std::size_t>(count(values), 1)
                                    : 1;
    const detail::RowSource source{input.passthrough(), input.error(), status, input.line()};
    for (std::size_t repeat = 0; repeat < repeats; ++repeat) {
      if (const std::optional<int> stop =
              detail::emit_row(command, out, source, row, values, cells)) {
        return *stop;
      }
    }
  }
  return detail::finish_rows(command, out);
}

}  // namespace tmbs::cli
