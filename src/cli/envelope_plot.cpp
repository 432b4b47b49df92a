// The envelope's picture: amplitude against frequency on log-log axes, with its three limits.

#include "tmbs/cli/envelope_plot.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

std::string shortest(double value) { return io::shortest_text(value); }

bool drawable(const EnvelopePoint& point) {
  return point.frequency_hz > 0.0 && point.amplitude > 0.0 && std::isfinite(point.amplitude) &&
         point.stroke > 0.0 && point.flow > 0.0 && point.force > 0.0 &&
         std::isfinite(point.stroke) && std::isfinite(point.flow) && std::isfinite(point.force);
}

}  // namespace

Result<void> render_envelope(const std::vector<EnvelopePoint>& points, std::string_view dof_name,
                             std::string_view unit, const std::string& output_path,
                             PlotFormat format, const std::string& title) {
  std::string script = plot_terminal(format) + "\nset output tmbs_output\n$envelope << EOD\n";
  auto out = std::back_inserter(script);
  int drawn = 0;
  for (const EnvelopePoint& point : points) {
    if (drawable(point)) {
      fmt::format_to(out, "{} {} {} {} {}\n", shortest(point.frequency_hz),
                     shortest(point.amplitude), shortest(point.stroke), shortest(point.flow),
                     shortest(point.force));
      ++drawn;
    }
  }
  if (drawn == 0) {
    return Error{"no frequency has a finite envelope to draw"};
  }
  fmt::format_to(out,
                 "EOD\nset title {} noenhanced\nset logscale xy\nset grid xtics ytics mxtics "
                 "mytics\nset xlabel 'frequency [Hz]'\nset ylabel '{} amplitude [{}]' "
                 "noenhanced\nset key outside right top vertical\n"
                 "plot $envelope using 1:2 with lines lw 3 lc rgb '#000000' title 'envelope', "
                 "'' using 1:3 with lines lw 1.5 dt 2 lc rgb '#1f77b4' title 'stroke', "
                 "'' using 1:4 with lines lw 1.5 dt 2 lc rgb '#ff7f0e' title 'valve flow', "
                 "'' using 1:5 with lines lw 1.5 dt 2 lc rgb '#d62728' title 'force'\n",
                 plot_double_quoted(title), dof_name, unit);
  return run_gnuplot(script, output_path);
}

}  // namespace tmbs::cli
