// tmbs replay --plot: six panels of target, response and drive, and the error per iteration.

#include "tmbs/cli/replay_plot.hpp"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

std::string shortest(double value) { return io::shortest_text(value); }

/// The samples drawn: at most about 4000 of a record.
std::size_t plot_stride(std::size_t samples) { return std::max<std::size_t>(1, samples / 4000); }

}  // namespace

Result<void> render_replay(const std::string& output_path, PlotFormat format,
                           const app::ReplayTarget& target, const sim::ReplayResult& result,
                           const sim::ReplayOptions& options) {
  std::string script = plot_terminal(format, 1400, 1300);
  auto out = std::back_inserter(script);
  script += "set output tmbs_output\n$motion << EOD\n";
  const bool drawn =
      result.drive.size() == target.pose.size() && result.response.size() == target.pose.size();
  const std::size_t stride = plot_stride(target.pose.size());
  for (std::size_t k = 0; k < target.pose.size(); k += stride) {
    script += shortest(target.time_s[k]);
    for (int j = 0; j < 6; ++j) {
      fmt::format_to(out, " {} {} {}", shortest(target.pose[k](j)),
                     drawn ? shortest(result.response[k](j)) : std::string("NaN"),
                     drawn ? shortest(result.drive[k](j)) : std::string("NaN"));
    }
    script += "\n";
  }
  script += "EOD\n$errors << EOD\n";
  for (const sim::ReplayIteration& iteration : result.iterations) {
    if (iteration.status != Status::kOk) {
      continue;
    }
    fmt::format_to(out, "{} {}", iteration.index, shortest(100.0 * iteration.worst_share));
    for (int j = 0; j < 6; ++j) {
      fmt::format_to(out, " {}", shortest(100.0 * std::max(iteration.share(j), 1e-12)));
    }
    script += "\n";
  }
  script += "EOD\n";
  fmt::format_to(out,
                 "set multiplot layout 4,2 title {} noenhanced\nset grid\n"
                 "set key top right\n",
                 plot_double_quoted(fmt::format("tmbs replay: target, response (iteration {}) "
                                                "and drive",
                                                result.best)));
  for (int j = 0; j < 6; ++j) {
    const char* unit = j < 3 ? "rad" : "in";
    const int column = 2 + 3 * j;
    fmt::format_to(out,
                   "set title '{}'\nset xlabel 't [s]'\nset ylabel '{} [{}]'\n"
                   "plot $motion using 1:{} with lines lw 2 lc rgb '#1f77b4' title 'target', "
                   "$motion using 1:{} with lines lc rgb '#d62728' title 'response', "
                   "$motion using 1:{} with lines dt 2 lc rgb '#7f7f7f' title 'drive'\n",
                   sim::kDofNames[static_cast<std::size_t>(j)],
                   sim::kDofNames[static_cast<std::size_t>(j)], unit, column, column + 1,
                   column + 2);
  }
  fmt::format_to(out,
                 "set title 'RMS error per iteration (0: the target as the command)'\n"
                 "set xlabel 'iteration'\nset ylabel 'share of the target [%]'\nset logscale y\n"
                 "set key outside right top vertical\n"
                 "plot $errors using 1:2 with linespoints lw 2 lc rgb 'black' title 'worst', "
                 "{} with lines dt 2 lc rgb '#2ca02c' title 'tolerance'",
                 shortest(100.0 * options.tolerance));
  for (int j = 0; j < 6; ++j) {
    fmt::format_to(out, ", $errors using 1:{} with linespoints title '{}'", 3 + j,
                   sim::kDofNames[static_cast<std::size_t>(j)]);
  }
  script += "\nunset multiplot\nset output\n";
  return run_gnuplot(script, output_path);
}

}  // namespace tmbs::cli
