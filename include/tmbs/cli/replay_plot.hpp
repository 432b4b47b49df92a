#pragma once
// tmbs replay --plot: the target and the kept drive's response per degree of freedom with the
// drive, and the error per iteration (src/cli/replay_plot.cpp).

#include <string>

#include "tmbs/app/replay.hpp"
#include "tmbs/cli/dynamics_plot.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::cli {

/// Draws the replay into `output_path` by gnuplot, or what failed.
Result<void> render_replay(const std::string& output_path, PlotFormat format,
                           const app::ReplayTarget& target, const sim::ReplayResult& result,
                           const sim::ReplayOptions& options);

}  // namespace tmbs::cli
