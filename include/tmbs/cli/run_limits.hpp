#pragma once
/// \file
/// What keeps the runs of `tmbs simulate` and `tmbs servo` bounded and visible: the size of the
/// table a run would write, checked before it starts (refused beyond kMaxTableBytes unless
/// --force / --large-output), and a progress line on stderr for a long run when stderr is a
/// terminal.

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {

/// The largest table a run writes without --force [bytes] (100 MB; tmbs writes about
/// 100 MB/s, so a second of output or about 97,000 CSV rows of simulate's 54 columns).
inline constexpr double kMaxTableBytes = 100e6;

/// Bytes a cell takes in an estimate of a table's size: a number in its shortest round-trip
/// form is 18 characters or fewer for most results, and a separator (CSV), padding (text) or
/// its quoted name (JSON) adds the rest.
std::size_t estimated_cell_bytes(io::OutputFormat format);

/// The number of reports of a run (0, interval, 2 interval, ... and the end time), an upper
/// bound by at most one.
double estimated_report_count(double end_time_s, double interval_s);

/// Ok when a table of `rows` rows of `columns` cells is within `max_bytes` (kMaxTableBytes
/// but where a harness sets less: CommandContext::max_table_bytes) or `force` is set; else an error
/// saying how large it would be and what to change (`force_flag`, the command's name of the flag:
/// --force for simulate, --large-output for servo, whose --force is its force saturation).
Result<void> check_table_size(double rows, std::size_t columns, io::OutputFormat format, bool force,
                              std::string_view force_flag, double max_bytes = kMaxTableBytes);

/// A line on stderr, rewritten at most once a second from two seconds into a run on, when
/// stderr is a terminal: "tmbs simulate: t = 1.25 s of 5 s, 312500 steps, 26 rows". The line
/// is transient: erased before each row (rows on the same terminal stay whole) and at the end,
/// where the command's own messages follow. Failed writes to stderr are ignored.
class RunProgress {
 public:
  RunProgress(std::string_view command, double end_time_s);
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;
  /// Erases the line if one is shown.
  ~RunProgress();

  /// Erases the line if one is shown (before a row goes to the terminal).
  void clear_line();

  /// Call as the run goes (cheap: a clock read at most every 1024 steps).
  void update(double t_s, long long step_count, long long row_count);

 private:
  using Clock = std::chrono::steady_clock;
  std::string command_;
  double end_time_s_;
  bool terminal_;
  bool shown_ = false;
  Clock::time_point start_;
  Clock::time_point last_shown_;
};

}  // namespace tmbs::cli
