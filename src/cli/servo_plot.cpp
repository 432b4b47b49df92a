#include "tmbs/cli/servo_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <string_view>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

std::string shortest(double value) { return io::shortest_text(value); }

constexpr const char* kLineTypes =
    "set linetype 1 lc rgb '#1f77b4' lw 2\nset linetype 2 lc rgb '#ff7f0e' lw 2\n"
    "set linetype 3 lc rgb '#2ca02c' lw 2\nset linetype 4 lc rgb '#d62728' lw 2\n"
    "set linetype 5 lc rgb '#9467bd' lw 2\nset linetype 6 lc rgb '#8c564b' lw 2\n"
    "set linetype 7 lc rgb '#000000' lw 1.5 dt 2\n";

/// A panel whose values span less than `threshold`: a grey line at the value, the axis a unit
/// either side, and the words "no motion"; an empty string for a panel that moves.
std::string no_motion_panel(const std::array<double, 2>& range, double threshold, const char* unit,
                            const std::string& line) {
  if (!std::isfinite(range[0]) || range[1] - range[0] >= threshold) {
    return {};
  }
  const double middle = 0.5 * (range[0] + range[1]);
  return fmt::format(
      "set format y '%g'\nset yrange [{0} - 1 : {0} + 1]\n"
      "set label 1 \"no motion at {3} {2}\\n(range {4} {2}, below {1} {2})\" at graph 0.5, "
      "graph 0.7 center front font ',10' noenhanced\n"
      "plot {5}\nunset label 1\nset yrange [*:*]\n",
      shortest(middle), threshold, unit, fmt::format("{:.6g}", middle),
      fmt::format("{:.2g}", range[1] - range[0]), line);
}

}  // namespace

std::string servo_command_title(const ServoArguments& arguments) {
  const app::ServoSettings& settings = arguments.settings;
  std::string command = "hold at neutral";
  if (!arguments.step.empty()) {
    command = "--step " + arguments.step;
  } else if (!arguments.sine.empty()) {
    command = "--sine " + arguments.sine;
  } else if (!settings.command_file.empty()) {
    command = "--command " + settings.command_file;
  } else if (settings.command_samples) {
    command = "a commanded trajectory";
  }
  if (!arguments.sweep.empty()) {
    command = "--sweep " + arguments.sweep;
  }
  return fmt::format("tmbs servo {}: --control {}, --actuator {}, wn/2pi {:g} Hz, zeta {:g}{}",
                     command, settings.control, settings.actuator, settings.frequency_hz,
                     settings.damping,
                     arguments.force.empty() ? "" : ", --force " + arguments.force);
}

void ServoPlot::add(const sim::ServoSample& sample, const sim::ServoCommand& command) {
  std::array<double, 25> values{};
  values[0] = sample.time_s;
  const Pose commanded = sim::commanded_motion(command, sample.time_s).pose;
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    values[1 + i] = commanded.euler(k) * app::kDegPerRad;
    values[4 + i] = commanded.offset(k);
    values[7 + i] = sample.report.euler(k) * app::kDegPerRad;
    values[10 + i] = sample.report.offset(k);
  }
  for (int k = 0; k < kActuatorCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    values[13 + i] = sample.loop.error(k);
    values[19 + i] = sample.loop.force_lb(k);
  }
  file_.write_values(values);
}

namespace {

/// Appends the panel of degree of freedom k: the commanded against the actual pose, or "no
/// motion" when both stay within kNoMotionDeg or kNoMotionIn.
void append_dof_panel(std::string& script, const PlotDataFile& file, std::size_t k) {
  auto out = std::back_inserter(script);
  const char* unit = k < 3 ? "deg" : "in";
  const int command_column = static_cast<int>(k) + 2;  // gnuplot's, 1-based
  const int actual_column = command_column + 6;
  std::array<double, 2> range = file.range(1 + k, 1);
  const std::array<double, 2> actual = file.range(7 + k, 1);
  range = {std::min(range[0], actual[0]), std::max(range[1], actual[1])};
  if (std::isnan(actual[0])) {
    range = actual;
  }
  fmt::format_to(out, "set title '{} commanded and actual' noenhanced\nset ylabel '{} [{}]'\n",
                 sim::kDofNames[k], sim::kDofNames[k], unit);
  const std::string still = no_motion_panel(
      range, k < 3 ? kNoMotionDeg : kNoMotionIn, unit,
      fmt::format("data using 1:{} with lines lc rgb '#aaaaaa' title 'command, actual'",
                  actual_column));
  if (!still.empty()) {
    script += still;
    return;
  }
  const YAxisScale scale = y_axis_scale(range[0], range[1]);
  const std::string offset = offset_suffix(scale);
  script += gnuplot_y_format(scale);
  fmt::format_to(out,
                 "set ylabel '{}{} [{}]'\nplot data using 1:(column({}){}) with lines lt 7 "
                 "title 'command', data using 1:(column({}){}) with lines lt 1 title 'actual'\n",
                 sim::kDofNames[k], offset, unit, command_column, offset, actual_column, offset);
}

/// Appends the panel of the length errors, one curve per actuator, or "no motion".
void append_error_panel(std::string& script, const PlotDataFile& file) {
  const std::array<double, 2> errors = file.range(13, 6);
  script += "set title 'Length errors e_i = L_{cmd,i} - L_i'\nset ylabel 'error [in]'\n";
  const std::string still = no_motion_panel(
      errors, kNoMotionIn, "in",
      "for [i=1:6] data using 1:(column(13+i)) with lines lc rgb '#aaaaaa' notitle");
  if (!still.empty()) {
    script += still;
  } else {
    script += gnuplot_y_format(y_axis_scale(errors[0], errors[1]));
    script +=
        "plot for [i=1:6] data using 1:(column(13+i)) with lines lt i title sprintf('ERR%d', i)\n";
  }
}

/// Appends the panel of the applied forces, one curve per actuator, with the saturation as
/// labelled, dashed lines where it is finite.
void append_force_panel(std::string& script, const PlotDataFile& file, double force_min_lb,
                        double force_max_lb) {
  auto out = std::back_inserter(script);
  std::array<double, 2> forces = file.range(19, 6);
  std::string limits;
  script += "set title 'Applied forces Q_i'\nunset label\n";
  for (const double bound : {force_min_lb, force_max_lb}) {
    if (std::isfinite(bound)) {
      forces = {std::min(forces[0], bound), std::max(forces[1], bound)};
      const bool low = bound == force_min_lb;
      fmt::format_to(out,
                     "set label {} 'saturation {} {} lb' at graph 0.01, first {} offset 0,{} "
                     "left front font ',9'\n",
                     low ? 2 : 3, low ? "min" : "max", shortest(bound), shortest(bound),
                     low ? "-0.7" : "0.7");
      limits += fmt::format(", {} with lines lt 7 notitle", shortest(bound));
    }
  }
  const YAxisScale scale = y_axis_scale(forces[0], forces[1]);
  const std::string offset = offset_suffix(scale);
  script += gnuplot_y_format(scale);
  if (!limits.empty() && std::isfinite(forces[0])) {
    const double span = forces[1] > forces[0] ? forces[1] - forces[0] : 1.0;
    fmt::format_to(out, "set yrange [{} : {}]\n", forces[0] - 0.08 * span - scale.offset,
                   forces[1] + 0.08 * span - scale.offset);
  }
  if (!offset.empty()) {
    limits.clear();  // (the saturation is far outside a range of round-off)
  }
  fmt::format_to(out,
                 "set ylabel 'force{} [lb]'\nplot for [i=1:6] data using 1:(column(19+i){}) with "
                 "lines lt i title sprintf('Q%d', i){}\n",
                 offset, offset, limits);
}

}  // namespace

std::string ServoPlot::script(PlotFormat format, const std::string& title, double force_min_lb,
                              double force_max_lb) const {
  std::string script;
  auto out = std::back_inserter(script);
  script += plot_terminal(format, 1500, 1100);
  script += "set output tmbs_output\n";
  fmt::format_to(out, "data = {}\n", gnuplot_single_quoted(file_.path()));
  script += "set grid\nset xlabel 'time t [s]'\nset key outside right top vertical font ',9'\n";
  script += kLineTypes;
  fmt::format_to(out, "set multiplot layout 3,3 title {} font ',12' noenhanced\n",
                 plot_double_quoted(title));
  for (std::size_t k = 0; k < 6; ++k) {
    append_dof_panel(script, file_, k);
  }
  // The length errors and the forces, one curve per actuator.
  append_error_panel(script, file_);
  append_force_panel(script, file_, force_min_lb, force_max_lb);
  script += "unset multiplot\nset output\n";
  return script;
}

Result<void> ServoPlot::render(const std::string& output_path, PlotFormat format,
                               const std::string& title, double force_min_lb, double force_max_lb) {
  if (Result<void> closed = file_.close(); !closed) {
    return closed;
  }
  if (file_.rows() < 2) {
    return Error{fmt::format("a time history needs at least two reports to draw (the run gave {})",
                             file_.rows())};
  }
  return run_gnuplot(script(format, title, force_min_lb, force_max_lb), output_path);
}

std::string bode_script(const sim::SweepResult& result, int dof, PlotFormat format,
                        const std::string& title) {
  std::string script = format == PlotFormat::kPng
                           ? "set terminal pngcairo size 1000,1050 enhanced font 'sans,11'\n"
                           : "set terminal svg size 1000,1050 enhanced font 'sans,11' "
                             "background 'white'\n";
  auto out = std::back_inserter(script);
  script += "set output tmbs_output\n$bode << EOD\n";
  bool coupled = false;
  for (const sim::SweepPoint& point : result.points) {
    if (point.status != Status::kOk) {
      continue;
    }
    fmt::format_to(out, "{} {} {}", shortest(point.frequency_hz), shortest(point.gain_db),
                   shortest(point.phase_deg));
    for (int j = 0; j < 6; ++j) {
      const double db = point.response_db[static_cast<std::size_t>(j)];
      const bool floor = j == dof || !(db > sim::kResponseFloorDb);
      coupled = coupled || !floor;
      // Appended in two steps: GCC 12 at -O3 sees a false overlap in " " + shortest(db).
      script += floor ? std::string_view(" NaN") : std::string_view(" ");
      if (!floor) {
        script += shortest(db);
      }
    }
    script += "\n";
  }
  script += "EOD\n";
  script += kLineTypes;
  fmt::format_to(
      out,
      "set multiplot layout 3,1 title {} noenhanced\n"
      "set logscale x\nset grid\nset xlabel 'frequency [Hz]'\n"
      "set key outside right top vertical\n"
      "set title 'Gain of {}'\nset ylabel 'gain [dB]'\n"
      "plot $bode using 1:2 with linespoints lt 1 title '{}', -3 with lines lt 7 "
      "title '-3 dB'\n"
      "set title 'Phase of {}'\nset ylabel 'phase [deg]'\n"
      "plot $bode using 1:3 with linespoints lt 1 title '{}'\n"
      "set title 'Cross-coupling: the other degrees of freedom per unit amplitude of "
      "{}'\nset ylabel 'response [dB]'\n",
      plot_double_quoted(title), sim::kDofNames[static_cast<std::size_t>(dof)],
      sim::kDofNames[static_cast<std::size_t>(dof)], sim::kDofNames[static_cast<std::size_t>(dof)],
      sim::kDofNames[static_cast<std::size_t>(dof)], sim::kDofNames[static_cast<std::size_t>(dof)]);
  if (!coupled) {
    script +=
        "set yrange [-1:1]\nset label 1 'no cross-coupling: every other dof moves by round-off "
        "only' at graph 0.5, graph 0.5 center\nplot 0 with lines lc rgb '#aaaaaa' notitle\n";
  } else {
    script += "plot";
    for (int j = 0, line = 0; j < 6; ++j) {
      if (j != dof) {
        fmt::format_to(out, "{} $bode using 1:{} with linespoints lt {} title 'to {}'",
                       line == 0 ? "" : ",", 4 + j, line + 2,
                       sim::kDofNames[static_cast<std::size_t>(j)]);
        ++line;
      }
    }
    script += "\n";
  }
  script += "unset multiplot\nset output\n";
  return script;
}

Result<void> render_bode(const sim::SweepResult& result, int dof, const std::string& output_path,
                         PlotFormat format, const std::string& title) {
  return run_gnuplot(bode_script(result, dof, format, title), output_path);
}

}  // namespace tmbs::cli
