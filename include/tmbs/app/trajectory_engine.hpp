#pragma once
/// \file
/// The rows of `tmbs trajectory` from the samples of a motion, apart from where the samples
/// come from and where the rows go: the rates and accelerations the samples do not give,
/// derived; each row's inverse dynamics, limits and status; the summary. The command feeds it
/// the rows of a CSV file and writes the rows it gives back; the Python module feeds it arrays.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/app/spelling.hpp"
#include "tmbs/app/trajectory_summary.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"
#include "tmbs/motion/sampled_motion.hpp"

namespace tmbs::app {

/// The options of `tmbs trajectory` and tmbs.trajectory that shape its rows, as given.
struct TrajectorySettings {
  std::optional<std::array<double, 2>> stroke;  // MIN, MAX length [in]
  std::optional<std::array<double, 2>> force;   // MIN, MAX force [lb]
  std::optional<double> max_speed;              // largest |LD| [in/s]
  std::optional<double> max_acceleration;       // largest |LDD| [in/s^2]
  int smooth = 0;              // N: rates and accelerations of a cubic fitted to 2N+1 samples
  bool from_poses = false;     // derive the rates and accelerations even where they are given
  bool no_gyroscopic = false;  // drop w x (I w) (Eq 79 instead of Eq 78)
  Spelling spelling = Spelling::command_line();  // how the messages name the settings
};

/// The limits of the configuration (`platform.limits`) with those of the stroke, force,
/// max_speed and max_acceleration given over them, or what is wrong with them.
Result<ActuatorLimits> trajectory_limits(const TrajectorySettings& settings,
                                         const Platform& platform);

/// The exact parts of a sample's motion, in the order of the optional input columns: w_BP_P
/// (WX..WZ) [rad/s], v_BPo_B (VX..VZ) [in/s], wd_BP_P (WDX..WDZ) [rad/s^2], a_BPo_B (AX..AZ)
/// [in/s^2].
using ExactMotion = std::array<Eigen::Vector3d, 4>;

/// A row of the result, valid during the call of the handler that receives it.
/// The status of a row with forces when no limit was given: nothing was checked.
inline constexpr std::string_view kUncheckedStatus = "unchecked";

/// The stderr note of a run: "no limits were given ... give --stroke ..." (the settings named
/// as `spelling` does) when none was, "checked min_length, max_length; not checked (not
/// given): ..." when some were, "" when all.
std::string limits_note(const ActuatorLimits& limits, const Spelling& spelling);

struct TrajectoryRow {
  long long index = 0;  // the sample's number from 0
  double time_s = 0.0;
  const Pose* pose = nullptr;
  const InverseDynamicsResult* result = nullptr;
  std::string_view status;  // "ok", "unchecked" (no limits), the limits violated, or why the
                            // row has no forces
  bool failed = false;      // no forces
  bool violates = false;    // some limit violated
};
using TrajectoryRowHandler = std::function<void(const TrajectoryRow&)>;

/// The cells of a row in the order of result_columns() (result_columns().size() of them;
/// `row.status` must outlive them).
void result_cells(const TrajectoryRow& row, io::Cell* cells);

class TrajectoryEngine {
 public:
  /// `exact_given`: which of the four parts of ExactMotion every sample gives (ignored with
  /// from_poses).
  TrajectoryEngine(const Platform& platform, const ActuatorLimits& limits,
                   const TrajectorySettings& settings, std::array<bool, 4> exact_given);

  /// What is wrong with the arguments (--smooth out of range); check before the samples.
  Result<void> check() const;

  /// Which parts of ExactMotion are used (given, and not --from-poses).
  const std::array<bool, 4>& exact_used() const { return exact_used_; }

  /// How many samples a row may wait for: a caller's own fields of sample n kept at n % window()
  /// are there when row n is handed out.
  std::size_t window() const { return samples_.size(); }

  /// Adds the next sample and hands out every row now ready; what is wrong with the sample (a
  /// time not after the previous one, a pose at or below the base, a rotation too large between
  /// samples) as an error without its place (the caller says which line or row).
  Result<void> push(double time_s, const Pose& pose, const ExactMotion& exact,
                    const TrajectoryRowHandler& handler);

  /// Ends the samples and hands out the remaining rows; too few samples for the derivatives
  /// as an error.
  Result<void> finish(const TrajectoryRowHandler& handler);

  const TrajectorySummary& summary() const { return summary_; }
  /// Whether the summary keeps its peaks (TrajectorySummary::set_collecting; true unless set).
  void set_summary_collecting(bool collecting) { summary_.set_collecting(collecting); }
  long long rows() const { return rows_; }
  long long failed_rows() const { return failed_rows_; }
  long long outside_rows() const { return outside_rows_; }

 private:
  struct Sample {
    double time_s = 0.0;
    Pose pose;
    ExactMotion exact;
  };
  void hand_out(long long index, const PlatformMotion& derived, std::string_view problem,
                const TrajectoryRowHandler& handler);
  void drain(const TrajectoryRowHandler& handler);

  const Platform& platform_;
  ActuatorLimits limits_;
  DynamicsModel model_;
  TrajectorySummary summary_;
  std::array<bool, 4> exact_used_{};
  std::optional<MotionDifferentiator> differentiator_;
  int smooth_ = 0;
  Spelling spelling_;
  std::vector<Sample> samples_;  // a ring of one window, by sample index
  long long sample_count_ = 0;
  double last_time_s_ = 0.0;
  std::string status_;
  long long rows_ = 0;
  long long failed_rows_ = 0;
  long long outside_rows_ = 0;
};

}  // namespace tmbs::app
