// `tmbs workspace --plot` without --slices: the data sheet as a chart. Per degree of freedom
// its excursion from the pose (minimum to maximum), its largest speed and its largest force or
// torque where their limits are given, each bar labelled with the actuator limit that ends it.

#include <array>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/workspace_report.hpp"

namespace tmbs::cli {
namespace {

constexpr std::array<const char*, 6> kDofs = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

std::string hit_name(const LimitHit& hit) {
  return hit.actuator >= 0 ? fmt::format("L{}", hit.actuator + 1) : std::string();
}

/// One panel: three bars (the rotations, k = 0..2, or the translations, 3..5) from low to high,
/// each end labelled with what ends it.
void bar_panel(std::string& script, const char* title, const char* unit, int first,
               const std::array<double, 6>& low, const std::array<double, 6>& high,
               const std::array<std::string, 6>& low_hit,
               const std::array<std::string, 6>& high_hit) {
  auto out = std::back_inserter(script);
  fmt::format_to(out, "unset label\nset title '{}' noenhanced\nset ylabel '[{}]' noenhanced\n",
                 title, unit);
  double least = 0.0;
  double most = 0.0;
  for (int k = first; k < first + 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    least = std::min(least, low[i]);
    most = std::max(most, high[i]);
  }
  const double span = most > least ? most - least : 1.0;
  fmt::format_to(out, "set yrange [{}:{}]\n", least - 0.15 * span, most + 0.15 * span);
  script += "$bars << EOD\n";
  for (int k = first; k < first + 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    fmt::format_to(out, "{} {} {}\n", k - first + 1, low[i], high[i]);
  }
  script += "EOD\n";
  for (int k = first; k < first + 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    for (const auto& [value, name, shift] :
         {std::tuple{high[i], &high_hit[i], "0.8"}, std::tuple{low[i], &low_hit[i], "-0.8"}}) {
      if (!name->empty() && value != 0.0) {
        fmt::format_to(out, "set label '{} {:.4g}' at {},{} center offset 0,{} font ',9'\n", *name,
                       value, k - first + 1, value, shift);
      }
    }
  }
  fmt::format_to(
      out,
      "set xtics ('{}' 1, '{}' 2, '{}' 3)\nplot $bars using 1:(($2+$3)/2):(0.3):(($3-$2)/"
      "2) with boxxyerror lc rgb '#1f77b4' notitle, 0 with lines lc rgb 'black' "
      "notitle\n",
      kDofs[static_cast<std::size_t>(first)], kDofs[static_cast<std::size_t>(first + 1)],
      kDofs[static_cast<std::size_t>(first + 2)]);
}

}  // namespace

std::string sheet_chart_script(const Sheet& sheet, PictureFormat format, const std::string& title) {
  const int rows = (sheet.excursion ? 1 : 0) + (sheet.speed ? 1 : 0) + (sheet.wrench ? 1 : 0);
  std::string script = gnuplot_terminal(format, 1100, 330 * rows + 60);
  auto out = std::back_inserter(script);
  script +=
      "set output tmbs_output\nset grid ytics\nset xrange [0.4:3.6]\n"
      "set style fill solid 0.6 border -1\n";
  fmt::format_to(out, "set multiplot layout {},2 title {} font ',12' noenhanced\n", rows,
                 gnuplot_single_quoted(title));
  std::array<double, 6> low{};
  std::array<double, 6> high{};
  std::array<std::string, 6> low_hit;
  std::array<std::string, 6> high_hit;
  // The rotations in degrees, the translations in inches.
  const auto scale = [](int k) { return k < 3 ? app::kDegPerRad : 1.0; };
  if (sheet.excursion) {
    for (int k = 0; k < 6; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const Excursion& e = sheet.excursion->dof[i];
      low[i] = e.min * scale(k);
      high[i] = e.max * scale(k);
      low_hit[i] = hit_name(e.min_limit);
      high_hit[i] = hit_name(e.max_limit);
    }
    bar_panel(script, "Excursions of the rotations (each alone)", "deg", 0, low, high, low_hit,
              high_hit);
    bar_panel(script, "Excursions of the translations (each alone)", "in", 3, low, high, low_hit,
              high_hit);
  }
  if (sheet.speed) {
    for (int k = 0; k < 6; ++k) {
      const auto i = static_cast<std::size_t>(k);
      low[i] = 0.0;
      high[i] = sheet.speed->speed(k) * scale(k);
      low_hit[i].clear();
      high_hit[i] = hit_name(sheet.speed->limit[i]);
    }
    bar_panel(script, "Largest speeds (each alone)", "deg/s", 0, low, high, low_hit, high_hit);
    bar_panel(script, "Largest speeds (each alone)", "in/s", 3, low, high, low_hit, high_hit);
  }
  if (sheet.wrench) {
    for (int k = 0; k < 6; ++k) {
      const auto i = static_cast<std::size_t>(k);
      low[i] = sheet.wrench->held_min(k);  // with the weight held, as the sheet's columns
      high[i] = sheet.wrench->held_max(k);
      low_hit[i] = hit_name(sheet.wrench->held_min_limit[i]);
      high_hit[i] = hit_name(sheet.wrench->held_max_limit[i]);
    }
    bar_panel(script, "Largest pure torques, weight held (platform frame)", "in lb", 0, low, high,
              low_hit, high_hit);
    bar_panel(script, "Largest pure forces, weight held (base frame)", "lb", 3, low, high, low_hit,
              high_hit);
  }
  script += "unset multiplot\nset output\n";
  return script;
}

}  // namespace tmbs::cli
