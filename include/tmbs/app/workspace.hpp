#pragma once
// tmbs workspace's computation: the limits in force, the data sheet at a pose and the
// constant-orientation slices with the volume (src/app/workspace.cpp), and their tables as
// rows (src/app/workspace_rows.cpp), shared with the Python module (tmbs.workspace).

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tmbs/app/given.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/workspace/workspace.hpp"

namespace tmbs::app {

/// The options of `tmbs workspace` as given (by the command line, or by the Python module's
/// keyword arguments), before validation.
struct WorkspaceSettings {
  Given<Vector6d> pose;             // EUx, EUy, EUz [rad; deg with degrees], X, Y, Z [in]
  Given<GivenPair> stroke;          // MIN, MAX [in]
  Given<GivenPair> force;           // MIN, MAX [lb]
  std::optional<double> max_speed;  // [in/s]
  bool slices = false;
  Given<std::vector<double>> levels;  // the heights of the X-Y slices [in]
  int rays = 256;
  int grid = 41;
  int cells = 32;
  /// The settings that shape the slices and were given (rays, grid, cells): refused without
  /// slices, where nothing would use them.
  std::vector<Setting> slice_settings_given;
  bool degrees = false;  // the pose's angles, and the table's angular rows, in deg
  Spelling spelling = Spelling::command_line();  // how the messages name the settings
};

/// At most this many levels.
inline constexpr std::size_t kMaxLevels = 50;

/// The degrees of freedom of the data sheet's rows, and their words.
inline constexpr std::array<const char*, 6> kDofNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
inline constexpr std::array<const char*, 6> kDofWords = {"roll",  "pitch", "yaw",
                                                         "surge", "sway",  "heave"};

/// A row of a table, for the writer or another consumer (the Python module).
using RowSink = std::function<void(const std::vector<io::Cell>&)>;

/// The limits in force: each from its option, else from the configuration.
struct WorkspaceLimits {
  std::optional<StrokeLimits> stroke;
  std::optional<double> max_speed;  // [in/s]
  std::optional<ForceLimits> force;
};

/// Everything computed at the pose.
struct Sheet {
  Pose pose;
  WorkspaceLimits limits;
  std::optional<Excursions> excursion;
  std::optional<Speeds> speed;
  std::optional<PureWrenches> wrench;
  double weight_lb = 0.0;  // the platform's weight, mass_dynamics * gravity [lb]
  bool degrees = false;    // the table's EUx..EUz rows in deg and deg/s
};

/// What stops an excursion, a speed or a force: "L3 max_length", "max_speed", "" for none.
std::string limit_text(const LimitHit& hit);

/// The data sheet's columns: dof, unit, min, max, ..., status.
std::vector<io::Column> sheet_columns();

/// The payload row's status: "ok" for a positive payload, else why there is none ("no
/// payload: the force limits hold at most ... lb here, not the platform's own ... lb").
std::string payload_status(const Sheet& sheet);

/// The data sheet's rows: one per degree of freedom, then the payload (with force limits).
void sheet_rows(const Sheet& sheet, const RowSink& sink);

/// A slice with its grid, for the table, the text and the plot.
struct TracedSlice {
  Slice slice;
  SliceGrid grid;
  double level = 0.0;
};

/// "XY", "XZ" or "YZ".
const char* plane_name(SlicePlane plane);

/// The slice's two axes, then the one it is level in ("X", "Z", "Y" for X-Z).
std::array<const char*, 3> plane_axis_names(SlicePlane plane);

/// The slices' columns: plane, level, size, ..., status.
std::vector<io::Column> slice_columns();

/// The slices' rows, then the volume's.
void slice_rows(std::span<const TracedSlice> slices, const WorkspaceVolume& volume,
                const RowSink& sink);

/// Everything `tmbs workspace` computes for its options.
struct WorkspaceReport {
  Sheet sheet;
  std::vector<TracedSlice> slices;  // with slices
  WorkspaceVolume volume;           // with slices
  std::string failure;              // a computation that failed (exit status 1), else empty
};

/// Checks the limits (the configuration's under the options), the pose and the options of the
/// slices that depend on no count: the sheet's limits and pose, or what is wrong (exit status
/// 2).
Result<Sheet> workspace_sheet(const Platform& platform, const WorkspaceSettings& settings);

/// Checks the counts of the slices (rays, grid, cells) and computes the data sheet at the pose
/// of `sheet` (from workspace_sheet) and the slices; what is wrong (exit status 2) as an error.
Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceSettings& settings, Sheet sheet);

/// Both: every check, then the computation.
Result<WorkspaceReport> compute_workspace(const Platform& platform,
                                          const WorkspaceSettings& settings);

}  // namespace tmbs::app
