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
  double loop_gain_db = 0.0;  // the closed loop's gain there (EnvelopeLoop::shown) [dB]
};

/// The closed loop on the picture (when one is given): its -3 dB limit, a vertical line at the
/// first -3 dB crossing, the amplitude it delivers of the envelope (amplitude |H|), and the
/// envelope's points where its gain is below -3 dB marked as limited by the loop.
struct EnvelopeLoop {
  bool shown = false;
  double band_hz = 0.0;  // the first -3 dB crossing (NaN: none within the band)
  std::string label;     // the loop in words (app::describe_loop)
};

/// The gnuplot script of the envelope (its finite points) of `dof_name` [unit]: the amplitude
/// against the frequency, the stroke's, the valves' and the force's amplitudes dashed beside
/// it, and the loop's limit with `loop.shown`; an error when no point is finite.
Result<std::string> envelope_script(const std::vector<EnvelopePoint>& points,
                                    std::string_view dof_name, std::string_view unit,
                                    PlotFormat format, const std::string& title,
                                    const EnvelopeLoop& loop);

/// Draws envelope_script into `output_path`; what failed (no finite point, gnuplot) otherwise.
Result<void> render_envelope(const std::vector<EnvelopePoint>& points, std::string_view dof_name,
                             std::string_view unit, const std::string& output_path,
                             PlotFormat format, const std::string& title,
                             const EnvelopeLoop& loop = {});

}  // namespace tmbs::cli
