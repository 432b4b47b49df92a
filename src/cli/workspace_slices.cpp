// tmbs workspace --slices: the constant-orientation slices and the workspace volume, as table
// rows, as text and as gnuplot contour plots of cond S.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/workspace_report.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {
namespace {

using app::plane_axis_names;
using app::plane_name;
using io::Cell;
using io::Column;

}  // namespace

void write_slice_table(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                       io::OutputFormat format, std::vector<std::size_t> shown) {
  io::TableWriter writer(stdout, format, slice_columns(), std::move(shown));
  slice_rows(slices, volume,
             [&writer](const std::vector<Cell>& cells) { writer.write_row(cells); });
  writer.finish();
}

void print_slices(std::string& text, std::span<const TracedSlice> slices,
                  const WorkspaceVolume& volume) {
  auto out = std::back_inserter(text);
  text += "\nConstant-orientation slices (boundary by bisection along rays from the centre):\n";
  fmt::format_to(out, "{:<14} {:<40} {:<18} {}\n", "slice", "area", "min cond S", "at X, Y, Z");
  for (const TracedSlice& traced : slices) {
    const auto axes = plane_axis_names(traced.slice.plane);
    const std::string name =
        fmt::format("{} {} = {:.2f}", plane_name(traced.slice.plane), axes[2], traced.level);
    if (traced.slice.status != Status::kOk) {
      fmt::format_to(out, "{:<14} centre outside the workspace\n", name);
      continue;
    }
    fmt::format_to(
        out, "{:<14} {:<40} {:<18.4f} {:.2f}, {:.2f}, {:.2f} in\n", name,
        fmt::format("{:.1f} +/- {:.1f} in^2 ({:.4f} m^2)", traced.slice.area,
                    traced.slice.area_error, traced.slice.area * app::kSquareMetrePerSquareInch),
        traced.grid.min_condition, traced.grid.min_condition_at.x(),
        traced.grid.min_condition_at.y(), traced.grid.min_condition_at.z());
  }
  if (volume.status == Status::kOk) {
    fmt::format_to(out,
                   "\nVolume at this orientation: {:.0f} +/- {:.0f} in^3 ({:.4f} +/- {:.4f} m^3), "
                   "from {} rays;\ncond S over its sampled points {:.4f} (at {:.2f}, {:.2f}, "
                   "{:.2f} in) .. {:.4f}.\n",
                   volume.volume, volume.volume_error, volume.volume * app::kCubicMetrePerCubicInch,
                   volume.volume_error * app::kCubicMetrePerCubicInch, volume.rays,
                   volume.min_condition, volume.min_condition_at.x(), volume.min_condition_at.y(),
                   volume.min_condition_at.z(), volume.max_condition);
  } else {
    fmt::format_to(out, "\nVolume: {}\n", describe(volume.status));
  }
}

namespace {

/// Appends the datablocks of slice n: $boundary<n>, the traced boundary closed on its first
/// point, and $grid<n>, cond S over the grid (NaN outside the workspace).
void append_slice_data(std::string& script, std::size_t n, const TracedSlice& traced) {
  auto out = std::back_inserter(script);
  fmt::format_to(out, "$boundary{} << EOD\n", n);
  for (const Eigen::Vector2d& point : traced.slice.boundary) {
    fmt::format_to(out, "{:.6f} {:.6f}\n", point.x(), point.y());
  }
  if (!traced.slice.boundary.empty()) {
    fmt::format_to(out, "{:.6f} {:.6f}\n", traced.slice.boundary.front().x(),
                   traced.slice.boundary.front().y());
  }
  fmt::format_to(out, "EOD\n$grid{} << EOD\n", n);
  const std::size_t count = traced.grid.u.size();
  for (std::size_t row = 0; row < traced.grid.v.size(); ++row) {
    for (std::size_t column = 0; column < count; ++column) {
      const double c = traced.grid.condition[row * count + column];
      if (std::isnan(c)) {
        fmt::format_to(out, "{:.6f} {:.6f} NaN\n", traced.grid.u[column], traced.grid.v[row]);
      } else {
        fmt::format_to(out, "{:.6f} {:.6f} {:.6f}\n", traced.grid.u[column], traced.grid.v[row], c);
      }
    }
    script += "\n";
  }
  script += "EOD\n";
}

/// Appends the x, y and colour ranges that hold every slice's grid, boundary and cond S.
void append_common_ranges(std::string& script, std::span<const TracedSlice> slices) {
  auto out = std::back_inserter(script);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  double least = low;
  double most = -low;
  for (const TracedSlice& traced : slices) {
    for (const std::vector<double>* axis : {&traced.grid.u, &traced.grid.v}) {
      for (const double value : *axis) {
        low = std::min(low, value);
        high = std::max(high, value);
      }
    }
    for (const Eigen::Vector2d& point : traced.slice.boundary) {
      low = std::min({low, point.x(), point.y()});
      high = std::max({high, point.x(), point.y()});
    }
    for (const double c : traced.grid.condition) {
      if (std::isfinite(c)) {
        least = std::min(least, c);
        most = std::max(most, c);
      }
    }
  }
  if (low < high) {
    fmt::format_to(out, "set xrange [{0:.6f}:{1:.6f}]\nset yrange [{0:.6f}:{1:.6f}]\n", low, high);
  }
  if (least < most) {
    fmt::format_to(out, "set cbrange [{:.6f}:{:.6f}]\n", least, most);
  }
}

}  // namespace

/// The contour plots of cond S over each slice with its traced boundary.
std::string slices_script(std::span<const TracedSlice> slices, PictureFormat format,
                          const std::string& title) {
  const int columns = slices.size() > 4 ? 3 : 2;
  const int rows = static_cast<int>((slices.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  std::string script = gnuplot_terminal(format, 420 * columns, 380 * rows + 40);
  auto out = std::back_inserter(script);
  script += "set output tmbs_output\n";
  std::size_t n = 0;
  for (const TracedSlice& traced : slices) {
    ++n;
    append_slice_data(script, n, traced);
  }
  // Contour lines of cond S, computed by gnuplot into tables before the plots.
  script += "set contour base\nunset surface\nset cntrparam levels auto 8\nset view map\n";
  for (std::size_t k = 1; k <= slices.size(); ++k) {
    fmt::format_to(out, "set table $contour{}\nsplot $grid{} using 1:2:3 with lines\nunset table\n",
                   k, k);
  }
  // One x, y and colour scale for every slice, so that the slices compare at a glance.
  append_common_ranges(script, slices);
  script +=
      "unset contour\nset surface\nset size ratio -1\nset key outside below horizontal "
      "font ',8'\n"
      "set palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\nset cblabel 'cond S'\n"
      "set grid front\n";
  fmt::format_to(out, "set multiplot layout {},{} title {} noenhanced\n", rows, columns,
                 gnuplot_single_quoted(title));
  n = 0;
  for (const TracedSlice& traced : slices) {
    ++n;
    const auto axes = plane_axis_names(traced.slice.plane);
    fmt::format_to(out,
                   "set title '{} slice, {} = {:.2f} in' noenhanced\nset xlabel '{} [in]'\n"
                   "set ylabel '{} [in]'\n",
                   plane_name(traced.slice.plane), axes[2], traced.level, axes[0], axes[1]);
    fmt::format_to(out,
                   "plot $grid{0} using 1:2:3 with image notitle, $contour{0} using 1:2 with "
                   "lines lc rgb '#333333' lw 1 title 'cond S contours', $boundary{0} using 1:2 "
                   "with lines lc rgb 'black' lw 2 title 'boundary'\n",
                   n);
  }
  script += "unset multiplot\nset output\n";
  return script;
}

}  // namespace tmbs::cli
