// The y axes of the plots: tick labels that tell neighbouring ticks apart whatever the range
// (a panel whose values span a few ulps must not have every label alike).
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tmbs/cli/gnuplot.hpp"

namespace {

using tmbs::cli::offset_suffix;
using tmbs::cli::y_axis_scale;
using tmbs::cli::YAxisScale;

// The labels of eleven ticks a tenth of the axis apart, as gnuplot's '%.<digits>g' prints
// them (printf's %g and fmt's {:.Ng} round the same way). The axis is that of the plotted
// values, the data less the offset: gnuplot puts its ticks on [min - offset, max - offset]
// (both differences exact: the offset lies within a range of a few ulps).
std::set<std::string> tick_labels(double min, double max, const YAxisScale& scale) {
  std::set<std::string> labels;
  const double low = min - scale.offset;
  const double high = max - scale.offset;
  for (int k = 0; k <= 10; ++k) {
    const double tick = low + (high - low) * k / 10.0;
    labels.insert(fmt::format("{:.{}g}", tick, scale.digits));
  }
  return labels;
}

TEST(PlotAxis, OrdinaryRangesKeepGnuplotsSixDigits) {
  const YAxisScale scale = y_axis_scale(-3.0, 12.5);
  EXPECT_EQ(scale.digits, 6);
  EXPECT_EQ(scale.offset, 0.0);
  EXPECT_EQ(offset_suffix(scale), "");
}

TEST(PlotAxis, ConstantsAndMissingDataKeepTheDefault) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (const auto& [min, max] : {std::pair{160.0, 160.0}, std::pair{0.0, 0.0},
                                 std::pair{kNaN, kNaN}, std::pair{1.0, kInfinity}}) {
    const YAxisScale scale = y_axis_scale(min, max);
    EXPECT_EQ(scale.digits, 6) << min << " " << max;
    EXPECT_EQ(scale.offset, 0.0) << min << " " << max;
  }
}

// The property itself, over ranges from a tenth of the magnitude down to a few ulps: the
// eleven tick labels are all different. A range of k ulps has k + 1 representable values, so
// the test starts at 16 ulps, where a tenth of the range is still more than one ulp.
TEST(PlotAxis, NeighbouringTicksHaveDifferentLabels) {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  std::uniform_real_distribution<double> relative_width(-15.0, -1.0);
  std::bernoulli_distribution negative(0.3);
  for (int trial = 0; trial < 20000; ++trial) {
    const double magnitude = std::pow(10.0, exponent(random)) * (negative(random) ? -1.0 : 1.0);
    double width = std::abs(magnitude) * std::pow(10.0, relative_width(random));
    width = std::max(width, 16.0 * (std::nextafter(std::abs(magnitude),
                                                   std::numeric_limits<double>::infinity()) -
                                    std::abs(magnitude)));
    const double min = magnitude;
    const double max = magnitude + width;
    const YAxisScale scale = y_axis_scale(min, max);
    EXPECT_GE(scale.digits, 6);
    EXPECT_LE(scale.digits, 12);
    EXPECT_EQ(tick_labels(min, max, scale).size(), 11U)
        << fmt::format("[{}, {}] digits {} offset {}", min, max, scale.digits, scale.offset);
  }
}

TEST(PlotAxis, RangesWithinRoundOffAreShownAsDeviations) {
  // The lengths of the TMBS held at rest: 160.0032867602752x with drift in the last digits.
  const double min = 160.00328676027520;
  const double max = 160.00328676027527;
  const YAxisScale scale = y_axis_scale(min, max);
  EXPECT_NE(scale.offset, 0.0);
  EXPECT_GE(scale.offset, min);
  EXPECT_LE(scale.offset, max);
  EXPECT_EQ(offset_suffix(scale).substr(0, 13), " - 160.003286");
  EXPECT_EQ(tick_labels(min, max, scale).size(), 11U);
}

TEST(PlotAxis, ANegativeOffsetIsAdded) {
  // A roll angle held near -2 degrees, drifting in its last digits: the labels show x + 2.
  const double min = -2.0000000000000004;
  const double max = -1.9999999999999998;
  const YAxisScale scale = y_axis_scale(min, max);
  EXPECT_LT(scale.offset, 0.0);
  EXPECT_EQ(offset_suffix(scale).substr(0, 4), " + 2");
  EXPECT_EQ(tick_labels(min, max, scale).size(), 11U);
}

}  // namespace
