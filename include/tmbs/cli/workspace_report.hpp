#pragma once
// tmbs workspace's output: the data sheet at a pose (src/cli/workspace_sheet.cpp) and the
// constant-orientation slices with the volume (src/cli/workspace_slices.cpp), computed by the
// application layer (tmbs/app/workspace.hpp), as a table (CSV, JSON), as text for people and
// as a gnuplot script.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tmbs/app/workspace.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/workspace/workspace.hpp"

namespace tmbs::cli {

// The computation and the tables' rows, as the application layer defines them.
using app::payload_status;
using app::RowSink;
using app::Sheet;
using app::sheet_columns;
using app::sheet_rows;
using app::slice_columns;
using app::slice_rows;
using app::TracedSlice;
using app::WorkspaceLimits;
using app::WorkspaceReport;

/// The options of `tmbs workspace` as CLI11 parses them, before validation.
struct WorkspaceOptions {
  app::WorkspaceSettings settings;  // the numbers and the flags
  std::string pose;                 // --pose EUx,EUy,EUz,X,Y,Z
  std::string stroke;               // --stroke MIN,MAX
  std::string force;                // --force MIN,MAX
  std::string levels;               // --levels Z1,Z2,...
  std::string plot;
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
};

/// The data sheet's rows (CSV, JSON, or text with --columns); `shown` as io::TableWriter takes
/// it (a failed write is for io::finish_output to report).
void write_sheet_table(const Sheet& sheet, io::OutputFormat format, std::vector<std::size_t> shown);

/// The data sheet for people: in, deg, in/s, deg/s, lb, with SI beside.
void print_sheet(std::string& text, const Sheet& sheet);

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

}  // namespace tmbs::cli
