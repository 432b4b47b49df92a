// The bounds and the progress line of the runs of tmbs simulate and tmbs servo.

#include "tmbs/cli/run_limits.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace tmbs::cli {

std::size_t estimated_cell_bytes(io::OutputFormat format) {
  switch (format) {
    case io::OutputFormat::kText:
      return 16;  // right-aligned columns of 12 to 20 characters
    case io::OutputFormat::kCsv:
      return 19;  // the number and a comma
    case io::OutputFormat::kJson:
      return 28;  // "name": number,
  }
  return 28;
}

double estimated_report_count(double end_time_s, double interval_s) {
  return std::floor(end_time_s / interval_s) + 2.0;
}

Result<void> check_table_size(double rows, std::size_t columns, io::OutputFormat format, bool force,
                              std::string_view force_flag, double max_bytes) {
  const double bytes =
      rows * static_cast<double>(columns) * static_cast<double>(estimated_cell_bytes(format));
  if (force || bytes <= max_bytes) {
    return success();
  }
  const bool gigabytes = bytes >= 1e9;
  return Error{fmt::format(
      "the run would write about {:.3g} {} ({:.0f} rows of {} columns); more than {:.3g} MB "
      "needs {} (or a longer --interval, a shorter --end-time)",
      gigabytes ? bytes / 1e9 : bytes / 1e6, gigabytes ? "GB" : "MB", rows, columns,
      max_bytes / 1e6, force_flag)};
}

RunProgress::RunProgress(std::string_view command, double end_time_s)
    : command_(command),
      end_time_s_(end_time_s),
      terminal_(::isatty(::fileno(stderr)) == 1),
      start_(Clock::now()),
      last_shown_(start_) {}

RunProgress::~RunProgress() { clear_line(); }

void RunProgress::clear_line() {
  if (shown_) {
    std::fputs("\r\x1b[K", stderr);  // back to the start of the line, erased to its end
    std::fflush(stderr);
    shown_ = false;
  }
}

void RunProgress::update(double t_s, long long step_count, long long row_count) {
  if (!terminal_ || (step_count & 1023) != 0) {
    return;
  }
  const Clock::time_point now = Clock::now();
  if (now - start_ < std::chrono::seconds(2) || now - last_shown_ < std::chrono::seconds(1)) {
    return;
  }
  last_shown_ = now;
  shown_ = true;
  // \r and the erase-to-end-of-line code rewrite the line in place.
  const std::string line = fmt::format(
      "\rtmbs {}: t = {:.6g} s of {:.6g} s, {} step{}, {} row{}\x1b[K", command_, t_s, end_time_s_,
      step_count, step_count == 1 ? "" : "s", row_count, row_count == 1 ? "" : "s");
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace tmbs::cli
