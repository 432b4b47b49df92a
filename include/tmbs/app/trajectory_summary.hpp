#pragma once
/// \file
/// `tmbs trajectory`: the columns of its rows and the summary of a run (the peaks of L, LD, LDD,
/// Q and P per actuator with their times, the first violation of each limit, the share within
/// the limits), shared with the Python module (tmbs.trajectory).

#include <array>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/limits.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs::app {

/// The result columns of a row: T, the pose, L, CMD, LD, LDD, Q, P and status.
std::vector<io::Column> result_columns();

/// Those shown by text on a terminal without --columns: T, L, Q and status.
inline constexpr std::array<std::string_view, 14> kTrajectoryTerminalColumns = {
    "T", "L1", "L2", "L3", "L4", "L5", "L6", "Q1", "Q2", "Q3", "Q4", "Q5", "Q6", "status"};

/// The summary's columns: quantity, actuator, unit, min, T_min, ..., share_within (no value
/// where no limit was given), checked (the limits given on the quantity, or none).
std::vector<io::Column> summary_columns();

/// The status of a row: "ok" or its violations, e.g. "L6<min_length; Q2>max_force".
void describe_violations(const LimitViolations& violations, std::string& status);

/// The quantities the summary and the plot follow.
enum class TrajectoryQuantity { kLength, kRate, kAccel, kForce, kPower };
inline constexpr int kTrajectoryQuantityCount = 5;

/// The limits on a quantity (a TrajectoryQuantity) as lower and upper bounds (NaN where there is
/// none).
std::array<double, 2> quantity_bounds(const ActuatorLimits& limits, int quantity);

/// Peaks and violations of the rows so far.
class TrajectorySummary {
 public:
  explicit TrajectorySummary(const ActuatorLimits& limits);

  /// Whether add() keeps the rows (true until set): only a summary that is written needs them
  /// (--summary, the table on a terminal, a plot's title), and its peaks cost a twentieth of
  /// a row of `tmbs trajectory`.
  void set_collecting(bool collecting) { collecting_ = collecting; }

  /// Adds a row: its time, its result and the limits it violates (nothing when not collecting).
  void add(double time_s, const InverseDynamicsResult& result, const LimitViolations& violations);

  /// Writes the table: one row per quantity and actuator, then the row "all"; `shown` as
  /// io::TableWriter takes it.
  void write(std::FILE* out, io::OutputFormat format, std::vector<std::size_t> shown = {}) const;

  /// The table's rows (summary_columns().size() cells each) to `sink`.
  void table_rows(const std::function<void(const io::Cell*)>& sink) const;

  long long rows() const { return rows_; }
  long long rows_within() const { return rows_within_; }
  double first_time() const { return first_t_; }
  double last_time() const { return last_t_; }

 private:
  struct Peak {
    double min = 0.0, t_min = 0.0, max = 0.0, t_max = 0.0;
    double first_violation_t = 0.0;
    long long violating_rows = 0;
  };
  ActuatorLimits limits_;
  std::string all_checked_;  // the names of the limits given, "min_length,max_speed,..."
  std::array<std::string, kTrajectoryQuantityCount> quantity_checked_;  // per quantity, or ""
  std::array<std::array<Peak, kActuatorCount>, kTrajectoryQuantityCount> peaks_{};
  long long rows_ = 0;
  long long rows_within_ = 0;
  double first_t_ = 0.0;
  double last_t_ = 0.0;
  bool last_within_ = true;
  double time_within_s_ = 0.0;
  double first_violation_t_ = 0.0;
  bool collecting_ = true;
};

}  // namespace tmbs::app
