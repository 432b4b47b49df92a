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

Result<std::string> envelope_script(const std::vector<EnvelopePoint>& points,
                                    std::string_view dof_name, std::string_view unit,
                                    PlotFormat format, const std::string& title,
                                    const EnvelopeLoop& loop) {
  std::string script = plot_terminal(format) + "\nset output tmbs_output\n$envelope << EOD\n";
  auto out = std::back_inserter(script);
  int drawn = 0;
  for (const EnvelopePoint& point : points) {
    if (drawable(point)) {
      fmt::format_to(out, "{} {} {} {} {}", shortest(point.frequency_hz), shortest(point.amplitude),
                     shortest(point.stroke), shortest(point.flow), shortest(point.force));
      if (loop.shown) {
        // The amplitude the loop delivers of the envelope, and 1 where it limits (below -3 dB).
        const bool finite = std::isfinite(point.loop_gain_db);
        fmt::format_to(out, " {} {}",
                       finite ? shortest(point.amplitude * std::pow(10.0, point.loop_gain_db / 20))
                              : std::string("NaN"),
                       finite && point.loop_gain_db < -3.0 ? 1 : 0);
      }
      script += '\n';
      ++drawn;
    }
  }
  if (drawn == 0) {
    return Error{"no frequency has a finite envelope to draw"};
  }
  fmt::format_to(out,
                 "EOD\nset title {} noenhanced\nset logscale xy\nset grid xtics ytics mxtics "
                 "mytics\nset xlabel 'frequency [Hz]'\nset ylabel '{} amplitude [{}]' "
                 "noenhanced\nset key outside right top vertical\n",
                 plot_double_quoted(loop.shown ? title + "\nclosed loop: " + loop.label : title),
                 dof_name, unit);
  const bool band = loop.shown && std::isfinite(loop.band_hz);
  if (band) {
    fmt::format_to(out,
                   "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead lw 2 dt 4 lc rgb "
                   "'#2ca02c'\nset label 1 'loop -3 dB: {1:.4g} Hz' at {0}, graph 0.04 left "
                   "offset 0.5,0 tc rgb '#2ca02c'\n",
                   shortest(loop.band_hz), loop.band_hz);
  }
  script +=
      "plot $envelope using 1:2 with lines lw 3 lc rgb '#000000' title 'envelope', "
      "'' using 1:3 with lines lw 1.5 dt 2 lc rgb '#1f77b4' title 'stroke', "
      "'' using 1:4 with lines lw 1.5 dt 2 lc rgb '#ff7f0e' title 'valve flow', "
      "'' using 1:5 with lines lw 1.5 dt 2 lc rgb '#d62728' title 'force'";
  if (loop.shown) {
    script +=
        ", '' using 1:6 with lines lw 1.5 dt 3 lc rgb '#2ca02c' title 'the loop delivers', "
        "'' using 1:($7 > 0 ? $2 : 1/0) with points pt 7 ps 0.9 lc rgb '#2ca02c' "
        "title 'limited by the loop (gain < -3 dB)'";
    if (band) {
      script += ", NaN with lines lw 2 dt 4 lc rgb '#2ca02c' title 'loop -3 dB limit'";
    }
  }
  script += '\n';
  return script;
}

Result<void> render_envelope(const std::vector<EnvelopePoint>& points, std::string_view dof_name,
                             std::string_view unit, const std::string& output_path,
                             PlotFormat format, const std::string& title,
                             const EnvelopeLoop& loop) {
  Result<std::string> script = envelope_script(points, dof_name, unit, format, title, loop);
  if (!script) {
    return Error{script.message()};
  }
  return run_gnuplot(*script, output_path);
}

}  // namespace tmbs::cli
