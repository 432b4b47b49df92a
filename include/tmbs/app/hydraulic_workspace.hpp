#pragma once
/// \file
/// The lowest oil-column mode over the workspace: the modes with the valves blocked
/// (oil_column_modes) at every reachable pose of a grid about a pose, and the lowest of them,
/// its shape and where it is. A pose is reachable when every length keeps within the stroke
/// (the configuration's length limits and each cylinder's own room, L_mid +- Vt / (2A)) and the
/// platform's origin is above the base.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/common/result.hpp"
#include "tmbs/control/hydraulics.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::app {

/// The grid: `points` nodes per degree of freedom from pose - span to pose + span (points^6
/// poses); without a span from each degree of freedom's excursion below the pose to its
/// excursion above, alone within the stroke (the workspace's excursions). An odd count puts
/// half the other nodes evenly on either side of the pose, so that the pose is one of them; an
/// even count spaces them evenly.
struct ModeGridSettings {
  int points = 5;
  std::optional<Vector6d> span;  // half-widths EUx, EUy, EUz [rad], X, Y, Z [in]
};

/// Most nodes per degree of freedom: 11^6 = 1.8e6 poses.
inline constexpr int kMaxModeGridPoints = 11;

/// Success, or what is wrong: points not 1 to kMaxModeGridPoints, a span negative or not
/// finite. `points_name` and `span_name` name the settings as the front end spells them.
Result<void> check_mode_grid(const ModeGridSettings& settings, std::string_view points_name,
                             std::string_view span_name);

/// The stroke a pose of the hydraulic platform keeps: the configuration's length limits, within
/// every cylinder's own room, L_mid_i +- Vt / (2A) [in].
StrokeLimits hydraulic_stroke(const Platform& platform, const HydraulicParameters& hydraulic);

/// The lowest mode over the grid.
struct LowestOilMode {
  Status status = Status::kOk;  // kOutsideStroke: the pose has no excursions to span (it is
                                // outside), or no pose of the grid is reachable
  Vector6d grid_min = Vector6d::Zero();  // the grid's first node per degree of freedom
  Vector6d grid_max = Vector6d::Zero();  // its last
  long long checked = 0;                 // the grid's poses
  long long reachable = 0;               // those within the stroke, whose modes were computed
  Vector6d pose = Vector6d::Zero();      // where the lowest mode is (the first such node)
  double frequency_hz = 0.0;             // the lowest mode's frequency [Hz]
  Vector6d shape = Vector6d::Zero();     // its shares of the energy (OilColumnModes)
};

/// The lowest oil-column mode over the reachable poses of the grid about `center` (report Eq
/// 6-9 for the lengths, the modes of oil_column_modes).
LowestOilMode lowest_oil_mode(const Platform& platform, const HydraulicParameters& hydraulic,
                              const Pose& center, const ModeGridSettings& settings);

/// The answer's columns after the pose's (where the lowest mode is): frequency [Hz], its shape
/// M_EUx..M_Z, checked and reachable (the grid's poses, those with modes), then status.
std::vector<io::Column> lowest_mode_columns();

/// The status column's text: "ok", or why there is no lowest mode.
std::string lowest_mode_status(const LowestOilMode& lowest);

/// The answer's cells of the pose's and those columns, `status` (lowest_mode_status, kept by
/// the caller: a cell refers to it) last.
void lowest_mode_cells(const LowestOilMode& lowest, std::string_view status,
                       std::vector<io::Cell>& cells);

/// Why there is no lowest mode.
std::string lowest_mode_failure(const LowestOilMode& lowest);

/// The answer in words, e.g. "the lowest oil-column mode over 9913 reachable of 15625 poses (5
/// per degree of freedom) is 5.93 Hz, mostly X (0.99), at EUx = 0 ...".
std::string describe_lowest_mode(const LowestOilMode& lowest, int points, bool degrees);

}  // namespace tmbs::app
