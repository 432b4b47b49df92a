#include "tmbs/cli/trajectory_run.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/cli/trajectory_input.hpp"
#include "tmbs/cli/trajectory_report.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"
#include "tmbs/motion/sampled_motion.hpp"

namespace tmbs::cli {
namespace {

using app::kTrajectoryTerminalColumns;
using app::limits_note;
using app::result_cells;
using app::result_columns;
using app::TrajectoryEngine;
using app::TrajectoryRow;
using app::TrajectoryRowHandler;

constexpr std::string_view kCommand = "trajectory";

/// One run of the command: reads the samples, derives what the input does not give, writes
/// the rows (or the summary) and the plot.
class TrajectoryRun {
 public:
  TrajectoryRun(const TrajectoryArguments& arguments, const Platform& platform,
                const ActuatorLimits& limits, const TableChoice& table)
      : arguments_(arguments), platform_(platform), table_(table), limits_(limits) {}
  TrajectoryRun(const TrajectoryRun&) = delete;
  TrajectoryRun& operator=(const TrajectoryRun&) = delete;

  int run();

 private:
  Result<void> open();
  Result<void> read_rows(const TrajectoryRowHandler& handler);
  void write_row(const TrajectoryRow& row);
  bool draw_plot(long long rows, long long bad_rows);

  const TrajectoryArguments& arguments_;
  const Platform& platform_;
  TableChoice table_;
  ActuatorLimits limits_;
  std::optional<TrajectoryEngine> engine_;
  std::optional<PlotFormat> plot_format_;
  TrajectoryPlot plot_;
  TrajectoryInput input_;
  std::vector<PendingRow> pending_;  // a ring of the engine's window, by sample index
  std::unique_ptr<io::TableWriter> writer_;
  std::size_t passthrough_count_ = 0;
  std::vector<io::Cell> cells_;
  std::size_t first_bad_line_ = 0;
};

Result<void> TrajectoryRun::open() {
  if (Result<void> opened =
          input_.open(arguments_.input, arguments_.degrees, arguments_.settings.from_poses);
      !opened) {
    return opened;
  }
  std::vector<io::Column> results = result_columns();
  if (arguments_.degrees) {
    io::show_in_degrees(results);
  }
  UniqueColumnNames unique_name(results);
  std::vector<io::Column> columns;
  for (const std::size_t c : input_.passthrough_columns()) {
    const std::string& title = input_.title(c);
    columns.push_back(
        {unique_name(io::column_name(title)), std::string(io::column_unit(title)), 0});
  }
  passthrough_count_ = columns.size();
  columns.insert(columns.end(), results.begin(), results.end());
  cells_.resize(columns.size());
  if (!arguments_.summary) {
    Result<std::vector<std::size_t>> shown = choose_columns(
        kCommand, arguments_.columns, columns, table_.format, kTrajectoryTerminalColumns);
    if (!shown) {
      return shown.error();
    }
    writer_ = std::make_unique<io::TableWriter>(stdout, table_.format, std::move(columns),
                                                std::move(*shown));
  }
  engine_.emplace(platform_, limits_, arguments_.settings, input_.exact_given());
  // Only a summary that is written (--summary, a terminal's stderr, a plot's title) needs the
  // peaks of every row.
  engine_->set_summary_collecting(!writer_ || ::isatty(STDERR_FILENO) == 1 ||
                                  plot_format_.has_value());
  if (auto checked = engine_->check(); !checked) {
    return checked;
  }
  pending_.resize(engine_->window());
  return success();
}

void TrajectoryRun::write_row(const TrajectoryRow& result) {
  const PendingRow& row = pending_[static_cast<std::size_t>(result.index) % pending_.size()];
  const bool failed = result.failed;
  if ((failed || result.violates) && first_bad_line_ == 0) {
    first_bad_line_ = row.line;
  }
  if (plot_format_) {
    plot_.add(result.time_s, *result.result, failed || result.violates);
  }
  if (!writer_) {
    return;
  }
  std::size_t c = 0;
  std::size_t begin = 0;
  for (const std::size_t end : row.field_ends) {
    cells_[c++] = std::string_view(row.passthrough).substr(begin, end - begin);
    begin = end;
  }
  result_cells(result, cells_.data() + c);
  writer_->write_row(cells_.data());
}

/// Reads the samples and hands each to the engine, which writes the rows as they are ready;
/// an Error when the input stops early (it cannot be read, or a sample is wrong).
Result<void> TrajectoryRun::read_rows(const TrajectoryRowHandler& handler) {
  long long engine_rows = 0;  // the samples the engine took
  for (;;) {
    const io::CsvReadStatus status = input_.reader().next();
    if (status == io::CsvReadStatus::kEnd) {
      break;
    }
    if (status == io::CsvReadStatus::kError) {
      return Error{input_.reader().error()};
    }
    ReadSample sample;
    PendingRow& row = pending_[static_cast<std::size_t>(engine_rows) % pending_.size()];
    if (auto read = input_.read_sample(input_.reader().fields(), sample, row); !read) {
      return read;
    }
    if (auto pushed = engine_->push(sample.time_s, sample.pose, sample.exact, handler); !pushed) {
      return Error{fmt::format("line {}: {}", row.line, pushed.message())};
    }
    ++engine_rows;
  }
  return success();
}

/// Draws the plot into --plot's file: the rows against time, or with --summary the summary's
/// chart; false, saying why on stderr, when it could not be drawn.
bool TrajectoryRun::draw_plot(long long rows, long long bad_rows) {
  const std::string title =
      limits_.empty()
          ? fmt::format("tmbs trajectory: {} rows from {} s to {} s, no limits checked", rows,
                        engine_->summary().first_time(), engine_->summary().last_time())
          : fmt::format("tmbs trajectory: {} rows from {} s to {} s, {} outside the limits", rows,
                        engine_->summary().first_time(), engine_->summary().last_time(), bad_rows);
  const Result<void> drawn = arguments_.summary
                                 ? render_summary_chart(engine_->summary(), arguments_.plot, title)
                                 : plot_.render(arguments_.plot, limits_, title);
  if (!drawn) {
    fmt::print(stderr, "tmbs trajectory: no plot written to {}: {}; the table was written\n",
               arguments_.plot, drawn.message());
    return false;
  }
  return true;
}

int TrajectoryRun::run() {
  if (!arguments_.plot.empty()) {
    plot_format_ = plot_format_of(arguments_.plot);
    if (!plot_format_) {
      return usage_error(kCommand,
                         fmt::format("--plot needs a file name ending in .png or .svg (got \"{}\")",
                                     arguments_.plot));
    }
    if (auto opened = plot_.open(); !opened) {
      return usage_error(kCommand, "--plot: " + opened.message());
    }
  }
  if (auto opened = open(); !opened) {
    return usage_error(kCommand, opened.message());
  }
  const TrajectoryRowHandler handler = [this](const TrajectoryRow& row) { write_row(row); };
  Result<void> input = read_rows(handler);
  // The rows so far are written even when the input stops with an error.
  if (Result<void> finished = engine_->finish(handler); !finished && input) {
    input = finished;
  }
  // A summary is of the whole input: none after an input error, none of no rows.
  const bool summary_written = !writer_ && input && engine_->rows() > 0;
  if (writer_) {
    writer_->finish();
  } else if (summary_written) {
    engine_->summary().write(stdout, table_.format, table_.summary_columns);
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error(kCommand, written.message());
  }
  if (!input) {
    return usage_error(
        kCommand,
        fmt::format("input {}: {} ({} rows {} before it{})",
                    arguments_.input.empty() || arguments_.input == "-" ? "standard input"
                                                                        : arguments_.input,
                    input.message(), engine_->rows(), writer_ ? "written" : "read",
                    writer_ ? "" : "; no summary written"));
  }
  if (!writer_ && !summary_written) {
    tmbs::io::message("tmbs trajectory: the input has no rows: no summary written");
  }
  const long long rows = engine_->rows();
  const long long bad_rows = engine_->failed_rows() + engine_->outside_rows();
  int exit_status = bad_rows > 0 ? kExitSomeRowsFailed : kExitOk;
  if (writer_ && ::isatty(STDERR_FILENO) == 1 && rows > 0) {
    engine_->summary().write(stderr, io::OutputFormat::kText);
  }
  if (const std::string note = limits_note(limits_, arguments_.settings.spelling); !note.empty()) {
    fmt::print(stderr, "tmbs trajectory: {}\n", note);
  }
  if (plot_format_ && !draw_plot(rows, bad_rows)) {
    exit_status = kExitSomeRowsFailed;
  }
  if (bad_rows > 0) {
    fmt::print(stderr,
               "tmbs trajectory: {} of {} rows outside the limits or without forces (the first "
               "on line {}); see the status column\n",
               bad_rows, rows, first_bad_line_);
  }
  return exit_status;
}

}  // namespace

int run_trajectory(const TrajectoryArguments& arguments, const Platform& platform,
                   const ActuatorLimits& limits, const TableChoice& table) {
  TrajectoryRun run(arguments, platform, limits, table);
  return run.run();
}

}  // namespace tmbs::cli
