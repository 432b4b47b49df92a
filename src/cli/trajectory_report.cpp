// tmbs trajectory's plot: the plotted columns of every row and the picture gnuplot draws of them.

#include "tmbs/cli/trajectory_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {

using app::quantity_bounds;

void TrajectoryPlot::add(double time_s, const InverseDynamicsResult& result, bool violates) {
  if (!file_.is_open()) {
    return;
  }
  std::array<double, 26> values{};
  values[0] = time_s;
  const Vector6d* const parts[] = {&result.actuators.length, &result.rates.length_rate,
                                   &result.force_lb, &result.power_in_lb_s};
  std::size_t k = 1;
  for (const Vector6d* part : parts) {
    for (int i = 0; i < kActuatorCount; ++i) {
      values[k++] = (*part)(i);
    }
  }
  values[k] = violates ? 1.0 : 0.0;
  file_.write_values(values);  // and each column's range, for the tick labels
}

namespace {

/// A panel of the picture: a quantity of the six actuators against time.
struct Panel {
  const char* title;
  const char* label;  // before its unit
  const char* unit;
  const char* name;
  int first_column;
  int quantity;
};

const Panel kPanels[] = {
    {"Actuator lengths", "length L_i", "in", "L", 2, static_cast<int>(TrajectoryQuantity::kLength)},
    {"Actuator rates", "rate LD_i", "in/s", "LD", 8, static_cast<int>(TrajectoryQuantity::kRate)},
    {"Actuator forces", "force Q_i", "lb", "Q", 14, static_cast<int>(TrajectoryQuantity::kForce)},
    {"Actuator power", "power P_i = Q_i LD_i", "in lb/s", "P", 20,
     static_cast<int>(TrajectoryQuantity::kPower)},
};

/// The script's terminal, output, data file, line types and the multiplot's title.
std::string script_head(const std::string& output_path, const std::string& data_path,
                        const std::string& title) {
  std::string script;
  auto out = std::back_inserter(script);
  fmt::format_to(out, "{}\n", plot_terminal(*plot_format_of(output_path)));
  script += "set output tmbs_output\n";
  fmt::format_to(out, "data = {}\n", gnuplot_single_quoted(data_path));
  script +=
      "set grid\n"
      "set key outside right top vertical Left reverse font ',9'\n"
      "set xlabel 'time t [s]'\n"
      "set y2range [0:1]\n"
      "unset y2tics\n"
      "set style fill solid 1.0 noborder\n"
      "set linetype 1 lc rgb '#1f77b4' lw 2\n"
      "set linetype 2 lc rgb '#ff7f0e' lw 2\n"
      "set linetype 3 lc rgb '#2ca02c' lw 2\n"
      "set linetype 4 lc rgb '#d62728' lw 2\n"
      "set linetype 5 lc rgb '#9467bd' lw 2\n"
      "set linetype 6 lc rgb '#8c564b' lw 2\n"
      "set linetype 7 lc rgb '#000000' lw 1.5 dt 2\n";
  fmt::format_to(out, "set multiplot layout 2,2 title {} font ',12'\n", plot_double_quoted(title));
  return script;
}

/// Labels each finite limit of a panel at its left end; the panel's rows beyond the limits, as
/// a gnuplot test ("" without a limit).
std::string append_limit_labels(std::string& script, const Panel& panel,
                                const std::array<double, 2>& bounds, const std::string& offset) {
  auto out = std::back_inserter(script);
  std::string outside;
  for (int end = 0; end < 2; ++end) {
    const double bound = bounds[static_cast<std::size_t>(end)];
    if (!std::isfinite(bound)) {
      continue;
    }
    fmt::memory_buffer number;
    io::append_shortest(number, bound);
    const std::string_view text(number.data(), number.size());
    fmt::format_to(out,
                   "set label {} '{} {} {}' at graph 0.01, first {}{} offset 0,{} left "
                   "front font ',9'\n",
                   end + 1, end == 0 ? "min" : "max", text, panel.unit, text, offset,
                   end == 0 ? "-0.7" : "0.7");
    for (int i = 1; i <= kActuatorCount; ++i) {
      fmt::format_to(std::back_inserter(outside), "{}column({}) {} {}",
                     outside.empty() ? "" : " || ", panel.first_column - 1 + i,
                     end == 0 ? "<" : ">", text);
    }
  }
  return outside;
}

/// Appends one panel: its tick format, y range, limit labels, the shaded rows beyond the limits,
/// the six curves and the limits as dashed lines. `range` is of the panel's curves.
void append_panel(std::string& script, const Panel& panel, const std::array<double, 2>& bounds,
                  std::array<double, 2> range) {
  auto out = std::back_inserter(script);
  // The tick labels have the digits the panel's range needs, the curves and the limits drawn
  // alike; deviations from mid-range where the range is within the values' round-off (see
  // y_axis_scale).
  for (const double bound : bounds) {
    if (std::isfinite(bound)) {
      range[0] = std::isnan(range[0]) ? bound : std::min(range[0], bound);
      range[1] = std::isnan(range[1]) ? bound : std::max(range[1], bound);
    }
  }
  const YAxisScale scale = y_axis_scale(range[0], range[1]);
  const std::string offset = offset_suffix(scale);
  script += gnuplot_y_format(scale);
  fmt::format_to(out, "set title '{}'\nset ylabel '{}{} [{}]'\n", panel.title, panel.label, offset,
                 panel.unit);
  // The y range holds the curves and the limits with a margin, so that a limit line is
  // inside the frame, labelled at its left end.
  script += "unset label\n";
  const bool has_limit = std::isfinite(bounds[0]) || std::isfinite(bounds[1]);
  if (has_limit && std::isfinite(range[0]) && std::isfinite(range[1])) {
    const double span = range[1] > range[0] ? range[1] - range[0] : std::abs(range[0]) + 1.0;
    fmt::format_to(out, "set yrange [{} : {}]\n", range[0] - 0.08 * span - scale.offset,
                   range[1] + 0.08 * span - scale.offset);
  } else {
    script += "set yrange [*:*]\n";
  }
  const std::string outside = append_limit_labels(script, panel, bounds, offset);
  // Rows outside this panel's limits shaded behind the curves (y2 in [0, 1]), then the six
  // curves, then the limits as dashed lines.
  script += "plot";
  if (!outside.empty()) {
    fmt::format_to(out,
                   " data using 1:(({}) ? 1 : 0) axes x1y2 with fillsteps fc rgb "
                   "'#ffd0d0' title 'beyond the {} limit',",
                   outside, panel.name);
  }
  fmt::format_to(out,
                 " for [i=1:6] data using 1:(column({}+i){}) with lines lt i title "
                 "sprintf('{}%d', i)",
                 panel.first_column - 1, offset, panel.name);
  for (const double bound : bounds) {
    if (std::isfinite(bound)) {
      fmt::memory_buffer number;
      io::append_shortest(number, bound);
      fmt::format_to(out, ", {}{} with lines lt 7 notitle",
                     std::string_view(number.data(), number.size()), offset);
    }
  }
  script += "\n";
}

}  // namespace

Result<void> TrajectoryPlot::render(const std::string& output_path, const ActuatorLimits& limits,
                                    const std::string& title) {
  if (Result<void> closed = file_.close(); !closed) {
    return closed;
  }
  if (file_.rows() == 0) {
    return Error{"there is nothing to plot (no rows)"};
  }
  std::string script = script_head(output_path, file_.path(), title);
  for (const Panel& panel : kPanels) {
    append_panel(script, panel, quantity_bounds(limits, panel.quantity),
                 file_.range(static_cast<std::size_t>(panel.first_column - 1),
                             static_cast<std::size_t>(kActuatorCount)));
  }
  script += "unset multiplot\nset output\n";
  return run_gnuplot(script, output_path);
}

}  // namespace tmbs::cli
