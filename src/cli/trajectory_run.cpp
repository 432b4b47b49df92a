#include "tmbs/cli/trajectory_run.hpp"

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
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

using app::ExactMotion;
using app::kTrajectoryTerminalColumns;
using app::limits_note;
using app::result_cells;
using app::result_columns;
using app::TrajectoryEngine;
using app::TrajectoryRow;
using app::TrajectoryRowHandler;

constexpr std::string_view kCommand = "trajectory";

/// The input columns: the time, the pose and the optional exact rates and accelerations.
constexpr std::array<std::string_view, 7> kSampleColumns = {"T", "EUx", "EUy", "EUz",
                                                            "X", "Y",   "Z"};
constexpr std::array<std::array<std::string_view, 3>, 4> kExactColumns = {{
    {"WX", "WY", "WZ"},     // w_BP_P [rad/s]
    {"VX", "VY", "VZ"},     // v_BPo_B [in/s]
    {"WDX", "WDY", "WDZ"},  // wd_BP_P [rad/s^2]
    {"AX", "AY", "AZ"},     // a_BPo_B [in/s^2]
}};

/// The input line of a sample and its passed-through fields, kept until its row is written.
struct PendingRow {
  std::size_t line = 0;
  std::string passthrough;              // the passed-through fields, back to back
  std::vector<std::size_t> field_ends;  // where each field ends in `passthrough`
};

/// A sample as read from a row.
struct ReadSample {
  double time_s = 0.0;
  Pose pose;
  ExactMotion exact;  // w, V, w', A where the input gives them
};

/// One run of the command: reads the samples, derives what the input does not give, writes
/// the rows (or the summary) and the plot.
class TrajectoryRun {
 public:
  TrajectoryRun(const TrajectoryArguments& arguments, const Platform& platform,
                const ActuatorLimits& limits, const TableChoice& table)
      : arguments_(arguments), platform_(platform), table_(table), limits_(limits) {}
  ~TrajectoryRun() {
    if (owns_file_ && file_ != nullptr) {
      std::fclose(file_);
    }
  }
  TrajectoryRun(const TrajectoryRun&) = delete;
  TrajectoryRun& operator=(const TrajectoryRun&) = delete;

  int run();

 private:
  Result<void> open();
  Result<void> read_sample(std::span<const std::string_view> fields, ReadSample& sample,
                           PendingRow& row);
  void write_row(const TrajectoryRow& row);

  const TrajectoryArguments& arguments_;
  const Platform& platform_;
  TableChoice table_;
  ActuatorLimits limits_;
  std::optional<TrajectoryEngine> engine_;
  std::optional<PlotFormat> plot_format_;
  TrajectoryPlot plot_;
  std::FILE* file_ = nullptr;
  bool owns_file_ = false;
  std::unique_ptr<io::CsvReader> reader_;
  std::array<std::size_t, 7> sample_columns_{};
  std::array<io::UnitScale, 7> sample_scales_{};  // to s, rad, in from the header's units
  std::array<bool, 3> implicit_radians_{};        // EUx, EUy, EUz without a unit nor --degrees
  std::array<std::array<io::UnitScale, 3>, 4> exact_scales_{};
  std::array<std::optional<std::array<std::size_t, 3>>, 4> exact_columns_{};
  std::vector<std::size_t> passthrough_columns_;
  std::vector<PendingRow> pending_;  // a ring of the engine's window, by sample index
  std::unique_ptr<io::TableWriter> writer_;
  std::size_t passthrough_count_ = 0;
  std::size_t header_size_ = 0;      // the fields every row has
  std::vector<std::string> titles_;  // the header's titles, for messages
  std::vector<io::Cell> cells_;
  std::size_t first_bad_line_ = 0;
};

Result<void> TrajectoryRun::open() {
  // Without --input, piped input is read.
  if (arguments_.input.empty() && ::isatty(STDIN_FILENO) == 1) {
    return Error{"--input FILE (or - for standard input) is required"};
  }
  if (arguments_.input.empty() || arguments_.input == "-") {
    file_ = stdin;
  } else {
    file_ = std::fopen(arguments_.input.c_str(), "rb");
    if (file_ == nullptr) {
      return Error{fmt::format("cannot open the input \"{}\"", arguments_.input)};
    }
    owns_file_ = true;
  }
  reader_ = std::make_unique<io::CsvReader>(file_);
  const io::CsvReadStatus status = reader_->next();
  if (status == io::CsvReadStatus::kError) {
    return Error{reader_->error()};  // the reader's messages name the line
  }
  if (status == io::CsvReadStatus::kEnd) {
    return Error{"the input has no header row (T, EUx, EUy, EUz, X, Y, Z)"};
  }
  const io::CsvHeader header(reader_->fields());
  header_size_ = header.size();
  std::vector<bool> used(header.size(), false);
  // A column read as input appears once: a second X would be passed through unread.
  const auto once = [&](std::string_view name) -> Result<void> {
    if (header.count(name) > 1) {
      return Error{fmt::format("column {} appears more than once", name)};
    }
    return success();
  };
  // A header's unit is converted where tmbs knows it for the column, refused otherwise.
  const auto scale_of = [&](std::string_view name, std::size_t column) {
    return io::input_scale(io::quantity_of_column(name), io::column_unit(header.title(column)),
                           arguments_.degrees, header.title(column));
  };
  for (std::size_t k = 0; k < kSampleColumns.size(); ++k) {
    const std::optional<std::size_t> column = header.find(kSampleColumns[k]);
    if (!column) {
      const std::optional<std::size_t> near = header.nearest(kSampleColumns[k], kSampleColumns);
      return Error{fmt::format(
          "the input has no column {}{} (it needs T [s] and the pose EUx, EUy, EUz [rad], X, Y, "
          "Z [in])",
          kSampleColumns[k],
          near ? fmt::format(" (the header has \"{}\": did you mean {}?)", header.title(*near),
                             kSampleColumns[k])
               : std::string())};
    }
    const Result<io::UnitScale> scale = scale_of(kSampleColumns[k], *column);
    if (!scale) {
      return scale.error();
    }
    if (auto single = once(kSampleColumns[k]); !single) {
      return single;
    }
    sample_columns_[k] = *column;
    sample_scales_[k] = *scale;
    if (k >= 1 && k <= 3) {
      implicit_radians_[k - 1] =
          !arguments_.degrees && io::column_unit(header.title(*column)).empty();
    }
    used[*column] = true;
  }
  std::array<bool, 4> exact_given{};
  for (std::size_t g = 0; g < kExactColumns.size(); ++g) {
    std::array<std::size_t, 3> columns{};
    int found = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      if (const std::optional<std::size_t> column = header.find(kExactColumns[g][k])) {
        if (auto single = once(kExactColumns[g][k]); !single) {
          return single;
        }
        columns[k] = *column;
        ++found;
      }
    }
    if (found != 0 && found != 3) {
      return Error{
          fmt::format("the input has only some of the columns {}, {}, {}: give all "
                      "three or none",
                      kExactColumns[g][0], kExactColumns[g][1], kExactColumns[g][2])};
    }
    if (found == 3 && !arguments_.settings.from_poses) {
      for (std::size_t k = 0; k < 3; ++k) {
        const Result<io::UnitScale> scale = scale_of(kExactColumns[g][k], columns[k]);
        if (!scale) {
          return scale.error();
        }
        exact_scales_[g][k] = *scale;
      }
      exact_columns_[g] = columns;
      exact_given[g] = true;
      for (const std::size_t column : columns) {
        used[column] = true;
      }
    }
  }
  std::vector<io::Column> results = result_columns();
  if (arguments_.degrees) {
    io::show_in_degrees(results);
  }
  UniqueColumnNames unique_name(results);
  std::vector<io::Column> columns;
  titles_.reserve(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    titles_.push_back(header.title(c));
    if (!used[c]) {
      passthrough_columns_.push_back(c);
      columns.push_back({unique_name(io::column_name(header.title(c))),
                         std::string(io::column_unit(header.title(c))), 0});
    }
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
  engine_.emplace(platform_, limits_, arguments_.settings, exact_given);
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

Result<void> TrajectoryRun::read_sample(std::span<const std::string_view> fields,
                                        ReadSample& sample, PendingRow& row) {
  // Every row has the header's fields: a short or long row is misaligned data.
  if (fields.size() != header_size_) {
    return Error{fmt::format("line {}: {} fields, but the header has {} columns", reader_->line(),
                             fields.size(), header_size_)};
  }
  const auto number = [&](std::size_t column, double& value) -> Result<void> {
    const io::NumberParse parsed = io::parse_number(fields[column], value);
    if (parsed != io::NumberParse::kOk) {
      return Error{fmt::format("line {}, column {}: {}", reader_->line(), titles_[column],
                               io::describe_number_failure(parsed, fields[column]))};
    }
    return success();
  };
  row.line = reader_->line();
  Vector6d pose;
  if (auto parsed = number(sample_columns_[0], sample.time_s); !parsed) {
    return parsed;
  }
  sample.time_s = sample_scales_[0](sample.time_s);
  for (int k = 0; k < 6; ++k) {
    const auto column = static_cast<std::size_t>(k + 1);
    if (auto parsed = number(sample_columns_[column], pose(k)); !parsed) {
      return parsed;
    }
    pose(k) = sample_scales_[column](pose(k));
    if (k < 3 && implicit_radians_[column - 1] && io::radians_note_due(pose(k))) {
      io::note_angle_in_radians(pose(k),
                                fmt::format("line {}, {}", row.line, kSampleColumns[column]));
    }
  }
  sample.pose = Pose::from_vector(pose);
  for (std::size_t g = 0; g < exact_columns_.size(); ++g) {
    if (exact_columns_[g]) {
      for (std::size_t k = 0; k < 3; ++k) {
        if (auto parsed = number((*exact_columns_[g])[k], sample.exact[g](static_cast<int>(k)));
            !parsed) {
          return parsed;
        }
        double& value = sample.exact[g](static_cast<int>(k));
        value = exact_scales_[g][k](value);
      }
    }
  }
  if (row.field_ends.capacity() < passthrough_columns_.size()) {
    row.field_ends.reserve(passthrough_columns_.size());
  }
  row.passthrough.clear();
  row.field_ends.clear();
  for (const std::size_t column : passthrough_columns_) {
    if (column < fields.size()) {
      row.passthrough.append(fields[column]);
    }
    row.field_ends.push_back(row.passthrough.size());
  }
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
  std::string input_error;
  const TrajectoryRowHandler handler = [this](const TrajectoryRow& row) { write_row(row); };
  long long engine_rows = 0;  // the samples the engine took
  for (;;) {
    const io::CsvReadStatus status = reader_->next();
    if (status == io::CsvReadStatus::kEnd) {
      break;
    }
    if (status == io::CsvReadStatus::kError) {
      input_error = reader_->error();
      break;
    }
    ReadSample sample;
    PendingRow& row = pending_[static_cast<std::size_t>(engine_rows) % pending_.size()];
    if (auto read = read_sample(reader_->fields(), sample, row); !read) {
      input_error = read.message();
      break;
    }
    if (auto pushed = engine_->push(sample.time_s, sample.pose, sample.exact, handler); !pushed) {
      input_error = fmt::format("line {}: {}", row.line, pushed.message());
      break;
    }
    ++engine_rows;
  }
  // The rows so far are written even when the input stops with an error.
  if (auto finished = engine_->finish(handler); !finished && input_error.empty()) {
    input_error = finished.message();
  }
  // A summary is of the whole input: none after an input error, none of no rows.
  const bool summary_written = !writer_ && input_error.empty() && engine_->rows() > 0;
  if (writer_) {
    writer_->finish();
  } else if (summary_written) {
    engine_->summary().write(stdout, table_.format, table_.summary_columns);
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error(kCommand, written.message());
  }
  if (!input_error.empty()) {
    return usage_error(
        kCommand,
        fmt::format("input {}: {} ({} rows {} before it{})",
                    arguments_.input.empty() || arguments_.input == "-" ? "standard input"
                                                                        : arguments_.input,
                    input_error, engine_->rows(), writer_ ? "written" : "read",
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
  if (const std::string note = limits_note(limits_); !note.empty()) {
    fmt::print(stderr, "tmbs trajectory: {}\n", note);
  }
  if (plot_format_) {
    const std::string title =
        limits_.empty()
            ? fmt::format("tmbs trajectory: {} rows from {} s to {} s, no limits checked", rows,
                          engine_->summary().first_time(), engine_->summary().last_time())
            : fmt::format("tmbs trajectory: {} rows from {} s to {} s, {} outside the limits", rows,
                          engine_->summary().first_time(), engine_->summary().last_time(),
                          bad_rows);
    const Result<void> drawn =
        arguments_.summary ? render_summary_chart(engine_->summary(), arguments_.plot, title)
                           : plot_.render(arguments_.plot, limits_, title);
    if (!drawn) {
      fmt::print(stderr, "tmbs trajectory: no plot written to {}: {}; the table was written\n",
                 arguments_.plot, drawn.message());
      exit_status = kExitSomeRowsFailed;
    }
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
