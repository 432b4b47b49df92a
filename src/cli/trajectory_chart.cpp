// `tmbs trajectory --summary --plot`: the summary drawn as a chart, a panel per quantity with
// each actuator's range of values (its minimum to its maximum) against the limits, the least
// margin to a limit marked.

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/cli/trajectory_report.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

double number_of(const io::Cell& cell) {
  return std::visit(
      [](const auto& value) -> double {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, double>) {
          return value;
        } else if constexpr (std::is_same_v<T, long long>) {
          return static_cast<double>(value);
        } else {
          return std::numeric_limits<double>::quiet_NaN();
        }
      },
      cell);
}

std::string_view text_of(const io::Cell& cell) {
  return std::visit(
      [](const auto& value) -> std::string_view {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string_view>) {
          return value;
        } else {
          return {};
        }
      },
      cell);
}

std::string shortest(double value) { return io::shortest_text(value); }

/// One actuator's row of the summary for one quantity.
struct Bar {
  double min = 0.0, max = 0.0, limit_min = 0.0, limit_max = 0.0;
  long long violating_rows = 0;
};

/// The margin of a bar to its limits (negative beyond one) and that margin as a share of the
/// limits' span (or of the one limit's magnitude); NaN without a limit.
std::array<double, 2> margin_of(const Bar& bar) {
  double margin = std::numeric_limits<double>::infinity();
  if (std::isfinite(bar.limit_min)) {
    margin = std::min(margin, bar.min - bar.limit_min);
  }
  if (std::isfinite(bar.limit_max)) {
    margin = std::min(margin, bar.limit_max - bar.max);
  }
  if (!std::isfinite(margin)) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  const double scale = std::isfinite(bar.limit_min) && std::isfinite(bar.limit_max)
                           ? bar.limit_max - bar.limit_min
                           : std::abs(std::isfinite(bar.limit_min) ? bar.limit_min : bar.limit_max);
  return {margin, scale > 0.0 ? margin / scale : margin};
}

using QuantityBars = std::array<Bar, kActuatorCount>;

/// The summary's rows by quantity and actuator, and each quantity's unit.
struct SummaryBars {
  std::array<QuantityBars, kTrajectoryQuantityCount> bars{};
  std::array<std::string, kTrajectoryQuantityCount> units;
};

SummaryBars read_bars(const TrajectorySummary& summary) {
  SummaryBars read;
  auto& bars = read.bars;
  auto& units = read.units;
  summary.table_rows([&](const io::Cell* cells) {
    const std::string_view name = text_of(cells[0]);
    const auto actuator = static_cast<int>(number_of(cells[1]));
    if (name.empty() || name == "all" || actuator < 1 || actuator > kActuatorCount) {
      return;
    }
    static constexpr std::array<std::string_view, kTrajectoryQuantityCount> kNames = {
        "L", "LD", "LDD", "Q", "P"};
    for (std::size_t q = 0; q < kNames.size(); ++q) {
      if (kNames[q] == name) {
        units[q] = std::string(text_of(cells[2]));
        bars[q][static_cast<std::size_t>(actuator - 1)] =
            Bar{number_of(cells[3]), number_of(cells[5]), number_of(cells[7]), number_of(cells[8]),
                static_cast<long long>(number_of(cells[9]))};
      }
    }
  });
  return read;
}

/// The bar with the least margin of all as a share of its limits: its quantity (q =
/// kTrajectoryQuantityCount without a limit), its actuator (0-based) and that share.
struct LeastMargin {
  std::size_t q = kTrajectoryQuantityCount;
  std::size_t i = 0;
  double share = std::numeric_limits<double>::infinity();
};

LeastMargin least_margin(const std::array<QuantityBars, kTrajectoryQuantityCount>& bars) {
  LeastMargin worst;
  for (std::size_t q = 0; q < bars.size(); ++q) {
    for (std::size_t i = 0; i < bars[q].size(); ++i) {
      const double share = margin_of(bars[q][i])[1];
      if (share < worst.share) {
        worst.share = share;
        worst.q = q;
        worst.i = i;
      }
    }
  }
  return worst;
}

/// The least margin in words, for the title.
std::string describe_least_margin(const SummaryBars& read, const LeastMargin& worst) {
  static constexpr std::array<std::string_view, kTrajectoryQuantityCount> kShort = {
      "L", "LD", "LDD", "Q", "P"};
  if (worst.q >= read.bars.size()) {
    return "no limits given";
  }
  const double margin = margin_of(read.bars[worst.q][worst.i])[0];
  return fmt::format("least margin {} {}{}: {:.4g} {} ({:.1f}% of the limits' span)",
                     margin < 0.0 ? "(beyond the limit)" : "to a limit", kShort[worst.q],
                     worst.i + 1, margin, read.units[worst.q], 100.0 * worst.share);
}

/// Appends the datablock $q<q> of a quantity's bars: x, the range's middle, half a bar's
/// width, half the range, a colour (red beyond a limit, blue within); the smallest and largest
/// finite value of the bars and their limits.
std::array<double, 2> append_bar_data(std::string& script, std::size_t q,
                                      const QuantityBars& quantity_bars) {
  auto out = std::back_inserter(script);
  fmt::format_to(out, "$q{} << EOD\n", q);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (std::size_t i = 0; i < quantity_bars.size(); ++i) {
    const Bar& bar = quantity_bars[i];
    fmt::format_to(out, "{} {} {} {} {}\n", i + 1, shortest(bar.min), shortest(bar.max),
                   bar.violating_rows, bar.violating_rows > 0 ? "0xd62728" : "0x1f77b4");
    for (const double value : {bar.min, bar.max, bar.limit_min, bar.limit_max}) {
      if (std::isfinite(value)) {
        low = std::min(low, value);
        high = std::max(high, value);
      }
    }
  }
  script += "EOD\nunset label\nunset arrow\n";
  return {low, high};
}

/// Appends the arrow from a bar's peak to its nearer limit, and the words beside it.
void append_least_margin_arrow(std::string& script, const Bar& bar, std::size_t worst_i) {
  const bool at_max =
      std::isfinite(bar.limit_max) &&
      (!std::isfinite(bar.limit_min) || bar.limit_max - bar.max <= bar.min - bar.limit_min);
  const double y = at_max ? bar.max : bar.min;
  const double limit = at_max ? bar.limit_max : bar.limit_min;
  // The arrow from the peak to the limit, the words beside it (right of the bar).
  fmt::format_to(std::back_inserter(script),
                 "set arrow from {0},{1} to {0},{2} lc rgb 'black' lw 2 front\n"
                 "set label 'least margin' at {3},{4} left front font ',9'\n",
                 worst_i + 1, shortest(y), shortest(limit), static_cast<double>(worst_i) + 1.33,
                 shortest(0.5 * (y + limit)));
}

/// Appends the panel of quantity `q`: its bars against its limits, the least margin marked
/// when it is this quantity's.
void append_quantity_panel(std::string& script, std::size_t q, const SummaryBars& read,
                           const LeastMargin& worst) {
  constexpr std::array<std::string_view, kTrajectoryQuantityCount> kTitles = {
      "Actuator lengths L", "Actuator rates LD", "Actuator accelerations LDD", "Actuator forces Q",
      "Actuator power P"};
  auto out = std::back_inserter(script);
  const std::string& unit = read.units[q];
  const auto [low, high] = append_bar_data(script, q, read.bars[q]);
  fmt::format_to(out, "set title '{}' noenhanced\nset ylabel '[{}]' noenhanced\n", kTitles[q],
                 unit);
  if (low <= high) {
    const double span = high > low ? high - low : std::abs(high) + 1.0;
    fmt::format_to(out, "set yrange [{}:{}]\n", shortest(low - 0.12 * span),
                   shortest(high + 0.12 * span));
  } else {
    script += "set yrange [*:*]\n";
  }
  const Bar& first = read.bars[q][0];
  std::string limits;
  for (const auto& [bound, name] :
       {std::pair{first.limit_min, "min"}, std::pair{first.limit_max, "max"}}) {
    if (std::isfinite(bound)) {
      fmt::format_to(out,
                     "set label '{} {} {}' at graph 0.01, first {} offset 0,{} left front "
                     "font ',9' noenhanced\n",
                     name, shortest(bound), unit, shortest(bound),
                     std::string_view(name) == "min" ? "-0.7" : "0.7");
      limits += fmt::format(", {} with lines lc rgb 'black' dt 2 lw 1.5 notitle", shortest(bound));
    }
  }
  if (q == worst.q) {
    append_least_margin_arrow(script, read.bars[q][worst.i], worst.i);
  }
  fmt::format_to(out,
                 "plot $q{0} using 1:(($2+$3)/2):(0.3):(($3-$2)/2 > 0 ? ($3-$2)/2 : 0):5 with "
                 "boxxyerror lc rgb variable title 'min..max (red: beyond a limit)'{1}\n",
                 q, limits);
}

}  // namespace

std::string summary_chart_script(const TrajectorySummary& summary, PictureFormat format,
                                 const std::string& title) {
  const SummaryBars read = read_bars(summary);
  // The least margin of all, as a share of its limits, named in the title and marked.
  const LeastMargin worst = least_margin(read.bars);
  const std::string least = describe_least_margin(read, worst);
  std::string script = gnuplot_terminal(format, 1400, 900);
  script +=
      "set output tmbs_output\nset grid ytics\nset xrange [0.4:6.6]\nset xtics 1,1,6\n"
      "set xlabel 'actuator'\nset style fill solid 0.6 border -1\nset key outside below "
      "horizontal font ',9'\n";
  fmt::format_to(std::back_inserter(script),
                 "set multiplot layout 2,3 title {} font ',12' noenhanced\n",
                 plot_double_quoted(title + "\n" + least));
  for (std::size_t q = 0; q < read.bars.size(); ++q) {
    append_quantity_panel(script, q, read, worst);
  }
  script += "unset multiplot\nset output\n";
  return script;
}

Result<void> render_summary_chart(const TrajectorySummary& summary, const std::string& output_path,
                                  const std::string& title) {
  const std::optional<PictureFormat> format = picture_format_of(output_path);
  if (!format || *format == PictureFormat::kGif) {
    return Error{"the chart needs a .png or .svg file"};
  }
  if (summary.rows() == 0) {
    return Error{"there is nothing to plot (no rows)"};
  }
  return run_gnuplot(summary_chart_script(summary, *format, title), output_path);
}

}  // namespace tmbs::cli
