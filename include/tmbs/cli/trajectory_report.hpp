#pragma once
/// \file
/// `tmbs trajectory`'s plots: the rows against time and the summary as a chart.

#include <string>

#include "tmbs/app/trajectory_summary.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs::cli {

using app::kTrajectoryQuantityCount;
using app::TrajectoryQuantity;
using app::TrajectorySummary;

/// The plotted columns of every row, streamed to a temporary file, and the picture drawn from
/// them by gnuplot: lengths, rates, forces and power against time, the limits as lines and the
/// rows outside them shaded.
class TrajectoryPlot {
 public:
  /// Creates the temporary file, or an Error saying what failed.
  Result<void> open() { return file_.open("tmbs-trajectory-plot"); }
  /// Appends t, L1..L6, LD1..LD6, Q1..Q6, P1..P6 and 1 when the row violates a limit.
  void add(double time_s, const InverseDynamicsResult& result, bool violates);
  /// Draws the picture, or an Error saying what failed (no rows, gnuplot missing, its exit
  /// status).
  Result<void> render(const std::string& output_path, const ActuatorLimits& limits,
                      const std::string& title);

 private:
  PlotDataFile file_;
};

/// The gnuplot script of the summary as a chart (--summary --plot): a panel per quantity, each
/// actuator's values from their minimum to their maximum as a bar (red when a row went beyond
/// a limit) against the limits as dashed, labelled lines; the least margin to a limit, as a
/// share of the limits' span, named in the title and marked by an arrow.
std::string summary_chart_script(const TrajectorySummary& summary, PictureFormat format,
                                 const std::string& title);

/// Draws that chart into `output_path`, or an Error saying what failed (not a .png or .svg
/// file, no rows, gnuplot).
Result<void> render_summary_chart(const TrajectorySummary& summary, const std::string& output_path,
                                  const std::string& title);

}  // namespace tmbs::cli
