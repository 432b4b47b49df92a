#include "tmbs/cli/row_engine.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/kinematics.hpp"

namespace tmbs::cli {

void add_common_options(CLI::App* command, CommonOptions& options, CommandContext& context) {
  command->add_option("-i,--input", options.input,
                      "CSV file of input rows (a header row names the columns), - for standard "
                      "input");
  add_format_option(command, options.format)->check(CLI::IsMember({"auto", "text", "csv", "json"}));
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

void add_stroke_column(std::vector<Column>& columns, const Geometry& geometry) {
  if (geometry.stroke) {
    columns.push_back({"in_stroke", "", 0});
  }
}

void put_stroke(CellCursor& cells, const Geometry& geometry, const Vector6d& length) {
  if (geometry.stroke) {
    cells.put(within_stroke(geometry, length));
  }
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

int run_rows(std::string_view command, const CommonOptions& options,
             std::span<const InputGroup> groups, std::vector<Column> result_columns,
             const RowFunction& row, const TextBlockFunction& text_block,
             const RowCountFunction& count) {
  const Result<io::OutputFormat> chosen = choose_format(options.format);
  if (!chosen) {
    return usage_error(command, chosen.message());
  }
  const io::OutputFormat format = *chosen;
  Result<std::unique_ptr<io::BatchInput>> opened = io::BatchInput::open(options.input, groups);
  if (!opened) {
    return usage_error(command, opened.message());
  }
  const std::unique_ptr<io::BatchInput> input = std::move(*opened);

  result_columns.push_back({"status", "", 0});
  std::vector<Column> columns;
  for (const std::string& title : input->passthrough_titles()) {
    std::string name(io::column_name(title));
    for (const Column& result : result_columns) {
      if (result.name == name) {
        name = "in_" + name;  // keep both: the input's column and the result's
        break;
      }
    }
    columns.push_back({name, std::string(io::column_unit(title)), 0});
  }
  const std::size_t passthrough_count = columns.size();
  columns.insert(columns.end(), result_columns.begin(), result_columns.end());

  std::vector<Cell> cells(columns.size());
  std::vector<Vector6d> values(groups.size());
  std::string message;
  std::size_t rows = 0;
  std::size_t failed_rows = 0;
  std::size_t first_failed_line = 0;
  const bool blocks = format == io::OutputFormat::kText && text_block;
  const std::vector<Column> block_columns = blocks ? columns : std::vector<Column>();
  fmt::memory_buffer block;
  io::TableWriter writer(stdout, blocks ? io::OutputFormat::kCsv : format,
                         blocks ? std::vector<Column>() : std::move(columns));
  for (;;) {
    const io::BatchInput::Status status = input->next(values);
    if (status == io::BatchInput::Status::kEnd) {
      break;
    }
    if (status == io::BatchInput::Status::kError) {
      if (!blocks) {
        writer.finish();
      }
      std::fflush(stdout);
      fmt::print(stderr, "tmbs {}: input {}: {} ({} rows written before it)\n", command,
                 options.input == "-" ? std::string("standard input") : options.input,
                 input->error(), rows);
      return kExitUsage;
    }
    ++rows;
    const std::size_t repeats = count ? std::max<std::size_t>(count(values), 1) : 1;
    for (std::size_t repeat = 0; repeat < repeats; ++repeat) {
      const auto passthrough = input->passthrough();
      for (std::size_t p = 0; p < passthrough_count; ++p) {
        cells[p] = passthrough[p];
      }
      message.clear();
      CellCursor cursor(cells.data() + passthrough_count, cells.data() + cells.size() - 1);
      const bool ok = row(values, cursor, message);
      if (!cursor.complete()) {
        fmt::print(stderr, "tmbs {}: internal error: a row does not match the columns\n", command);
        return kExitUsage;
      }
      cells.back() = ok ? std::string_view("ok") : std::string_view(message);
      if (!ok) {
        if (failed_rows == 0) {
          first_failed_line = input->line();
        }
        ++failed_rows;
      }
      if (blocks) {
        block.clear();
        const std::span<const Cell> all(cells);
        text_block(block, RowView{std::span(block_columns).first(passthrough_count),
                                  all.first(passthrough_count), all.subspan(passthrough_count)});
        std::fwrite(block.data(), 1, block.size(), stdout);
      } else {
        writer.write_row(cells.data());
      }
    }
  }
  if (!blocks) {
    writer.finish();
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error(command, written.message());
  }
  if (failed_rows > 0) {
    if (input->line() == 0) {
      fmt::print(stderr, "tmbs {}: {}\n", command, message);
    } else {
      fmt::print(stderr,
                 "tmbs {}: {} of {} rows failed (the first on line {}); see the status "
                 "column\n",
                 command, failed_rows, rows, first_failed_line);
    }
    return kExitSomeRowsFailed;
  }
  return kExitOk;
}

}  // namespace tmbs::cli
