#pragma once
/// \file
/// The picture of `tmbs hydraulics --envelope DOF --plot FILE`: the performance envelope on
/// log-log axes, as motion-base data sheets draw it, with the three limits it is the least of.

#include <string>
#include <vector>

#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/control/hydraulics.hpp"

namespace tmbs::cli {

/// One frequency of the envelope: its amplitude and the three limits [rad or in, as `unit`].
struct EnvelopePoint {
  double frequency_hz = 0.0;
  double amplitude = 0.0;
  double stroke = 0.0;
  double flow = 0.0;
  double force = 0.0;
};

/// Draws the envelope (its finite points) of `dof_name` [unit] into `output_path`: the
/// amplitude against the frequency, the stroke's, the valves' and the force's amplitudes
/// dashed beside it; what failed (no finite point, gnuplot) otherwise.
Result<void> render_envelope(const std::vector<EnvelopePoint>& points, std::string_view dof_name,
                             std::string_view unit, const std::string& output_path,
                             PlotFormat format, const std::string& title);

}  // namespace tmbs::cli
