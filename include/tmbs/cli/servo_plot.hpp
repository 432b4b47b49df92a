#pragma once
/// \file
/// `tmbs servo --plot`: what a servo engineer looks at. A run: the commanded against the actual
/// pose per degree of freedom, the length errors and the applied forces (with the saturation
/// when given); a panel whose values stay within round-off says "no motion" instead of
/// magnifying it. A sweep: the Bode diagram and the cross-coupling into the other degrees of
/// freedom.

#include <string>

#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/cli/servo_arguments.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {

/// A panel of the pose or the length errors whose values span less than this is drawn as
/// "no motion": 1e-6 deg and 1e-6 in are a thousand times below what the TMBS's transducers
/// resolve and a million times above double's round-off on its poses.
inline constexpr double kNoMotionDeg = 1e-6;
inline constexpr double kNoMotionIn = 1e-6;

/// The command of a run or a sweep in words, for the picture's title: "--step Z,1",
/// "--sine EUx,0.01,2", "--command FILE", "hold", the control law, the actuator and the loop.
std::string servo_command_title(const ServoArguments& arguments);

/// The plotted columns of a run, streamed to a temporary file: t, the commanded pose and the
/// actual pose (EUx, EUy, EUz [deg], X, Y, Z [in]), ERR1..6 [in] and Q1..6 [lb].
class ServoPlot {
 public:
  /// Creates the temporary file, or an Error saying what failed.
  Result<void> open() { return file_.open("tmbs-servo-plot"); }
  void add(const sim::ServoSample& sample, const sim::ServoCommand& command);
  /// Draws the picture, or an Error saying what failed (a failed open() or write, fewer than
  /// two reports, gnuplot).
  Result<void> render(const std::string& output_path, PlotFormat format, const std::string& title,
                      double force_min_lb, double force_max_lb);
  /// The script render() hands gnuplot.
  std::string script(PlotFormat format, const std::string& title, double force_min_lb,
                     double force_max_lb) const;

 private:
  PlotDataFile file_;
};

/// The script of a sweep's picture: gain and phase of the swept dof, and the response of each
/// other dof per unit amplitude [dB] (values at the round-off floor left out).
std::string bode_script(const sim::SweepResult& result, int dof, PlotFormat format,
                        const std::string& title);

/// Draws it into `output_path`, or an Error saying what failed (gnuplot).
Result<void> render_bode(const sim::SweepResult& result, int dof, const std::string& output_path,
                         PlotFormat format, const std::string& title);

}  // namespace tmbs::cli
