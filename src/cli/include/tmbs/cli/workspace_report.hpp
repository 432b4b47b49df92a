#pragma once
// tmbs workspace's output: the data sheet at a pose (src/cli/workspace_sheet.cpp) and the
// constant-orientation slices with the volume (src/cli/workspace_slices.cpp), as a table
// (CSV, JSON), as text for people and as a gnuplot script.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/workspace.hpp"

namespace tmbs::cli {

/// The options of `tmbs workspace` as given (on the command line, or by the Python module's
/// keyword arguments), before validation.
struct WorkspaceOptions {
  std::string pose;
  std::string stroke;
  std::string force;
  std::optional<double> max_speed;
  bool slices = false;
  std::string levels;
  int rays = 256;
  int grid = 41;
  int cells = 32;
  /// The options that shape the slices and were given (--levels, --rays, --grid, --cells):
  /// refused without --slices, where nothing would use them.
  std::vector<std::string> slice_settings_given;
  std::string plot;
  std::string format = "auto";
  std::string columns;   // --columns (choose_columns)
  bool degrees = false;  // --degrees: the pose's angles, and the table's angular rows, in deg
};

/// A row of a table, for the writer or another consumer (the Python module).
using RowSink = std::function<void(const std::vector<io::Cell>&)>;

/// The limits in force: each from its option, else from the configuration.
struct WorkspaceLimits {
  std::optional<StrokeLimits> stroke;
  std::optional<double> max_speed;  // [in/s]
  std::optional<ForceLimits> force;
};

/// Everything computed at the pose.
struct Sheet {
  Pose pose;
  WorkspaceLimits limits;
  std::optional<Excursions> excursion;
  std::optional<Speeds> speed;
  std::optional<PureWrenches> wrench;
  double weight_lb = 0.0;  // the platform's weight, mass_dynamics * gravity [lb]
  bool degrees = false;    // the table's EUx..EUz rows in deg and deg/s
};

/// The data sheet's columns: dof, unit, min, max, ..., status.
std::vector<io::Column> sheet_columns();

/// The payload row's status: "ok" for a positive payload, else why there is none ("no
/// payload: the force limits hold at most ... lb here, not the platform's own ... lb").
std::string payload_status(const Sheet& sheet);

/// The data sheet's rows: one per degree of freedom, then the payload (with force limits).
void sheet_rows(const Sheet& sheet, const RowSink& sink);

/// The data sheet's rows (CSV, JSON, or text with --columns); `shown` as io::TableWriter takes
/// it (a failed write is for io::finish_output to report).
void write_sheet_table(const Sheet& sheet, io::OutputFormat format, std::vector<std::size_t> shown);

/// The data sheet for people: in, deg, in/s, deg/s, lb, with SI beside.
void print_sheet(std::string& text, const Sheet& sheet);

/// A slice with its grid, for the table, the text and the plot.
struct TracedSlice {
  Slice slice;
  SliceGrid grid;
  double level = 0.0;
};

/// The slices' columns: plane, level, size, ..., status.
std::vector<io::Column> slice_columns();

/// The slices' rows, then the volume's.
void slice_rows(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                const RowSink& sink);

/// The slices' and the volume's rows (CSV, JSON, or text with --columns); `shown` as
/// io::TableWriter takes it (a failed write is for io::finish_output).
void write_slice_table(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                       io::OutputFormat format, std::vector<std::size_t> shown);

/// The slices and the volume for people.
void print_slices(std::string& text, std::span<const TracedSlice> slices,
                  const WorkspaceVolume& volume);

/// The contour plots of cond S over each slice with its traced boundary, every slice on the
/// same x and y ranges and colour scale, the legends below the slices.
std::string slices_script(std::span<const TracedSlice> slices, PictureFormat format,
                          const std::string& title);

/// The data sheet as a chart (--plot without --slices): per degree of freedom its excursion,
/// and its largest speed and pure force or torque where those limits are given, each bar's end
/// labelled with the actuator that ends it.
std::string sheet_chart_script(const Sheet& sheet, PictureFormat format, const std::string& title);

/// Everything `tmbs workspace` computes for its options.
struct WorkspaceReport {
  Sheet sheet;
  std::vector<TracedSlice> slices;  // with --slices
  WorkspaceVolume volume;           // with --slices
  std::optional<PictureFormat> plot_format;
  std::string failure;  // a computation that failed (exit status 1), else empty
};

/// Checks the options (the configuration's limits under them) and computes the data sheet and
/// the slices; what is wrong with the options (exit status 2) as an error.
Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceOptions& options);

}  // namespace tmbs::cli
