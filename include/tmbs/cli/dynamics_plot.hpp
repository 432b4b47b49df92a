#pragma once
/// \file
/// `tmbs simulate --plot FILE.png|FILE.svg`: the time histories drawn by gnuplot (actuator
/// lengths, actuator rates, position and Euler angles in four panels).

#include <array>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli {

/// The picture formats gnuplot is asked for.
enum class PlotFormat { kPng, kSvg };

/// The format named by a file's extension (.png or .svg, any case), if any.
std::optional<PlotFormat> plot_format_of(std::string_view path);

/// A gnuplot double-quoted string (\\ and \" escaped), where a line break becomes \n.
std::string plot_double_quoted(std::string_view text);
/// The `set terminal` line of a picture format (1400 x 1000, white background).
std::string plot_terminal(PlotFormat format);
/// The `set terminal` line (and its line break) of a picture format at a size in pixels, as
/// gnuplot_terminal writes it (font sans 10, white background).
std::string plot_terminal(PlotFormat format, int width, int height);

/// A temporary file of plot rows, written line by line as a run goes and removed when it is
/// destroyed (the data of gnuplot's `plot` commands).
class PlotDataFile {
 public:
  PlotDataFile() = default;
  PlotDataFile(const PlotDataFile&) = delete;
  PlotDataFile& operator=(const PlotDataFile&) = delete;
  ~PlotDataFile();

  /// Creates the file, named after `stem`, or an Error saying what failed.
  Result<void> open(std::string_view stem);
  /// Appends one line (with its line break); a failed write is remembered for close().
  void write_line(std::string_view line);
  /// Appends one line of numbers (shortest round-trip form, blank-separated) and widens each
  /// column's range by its finite values.
  void write_values(std::span<const double> values);
  /// The smallest and largest finite values of the columns [first, first + count) (0-based,
  /// as passed to write_values) so far; NaNs when there are none.
  std::array<double, 2> range(std::size_t first, std::size_t count) const;
  /// Flushes and closes the file, or an Error saying what failed (a failed open() or write).
  Result<void> close();

  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }
  long long rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  long long rows_ = 0;
  bool write_failed_ = false;
  std::string open_error_;   // why open() failed, for close()
  std::vector<double> min_;  // per column of write_values
  std::vector<double> max_;
};

/// The plotted columns of every report, streamed to a temporary file as the run goes.
class PlotData {
 public:
  /// Creates the temporary file, or an Error saying what failed.
  Result<void> open() { return file_.open("tmbs-plot-data"); }
  /// Appends t, L1..L6, LD1..LD6, X, Y, Z, EUx, EUy, EUz [deg] of one report.
  void add(const sim::Sample& sample);
  /// Flushes and closes the file, or an Error saying what failed.
  Result<void> close() { return file_.close(); }

  const std::string& path() const { return file_.path(); }
  long long rows() const { return file_.rows(); }
  /// The range of the columns [first, first + count) of add's line (0 = t).
  std::array<double, 2> range(std::size_t first, std::size_t count) const {
    return file_.range(first, count);
  }

 private:
  PlotDataFile file_;
};

/// What `--plot PATH` asks for: nothing (no path), the picture format, or an Error for a file
/// name without .png or .svg.
Result<std::optional<PlotFormat>> plot_request_of(const std::string& path);

/// What `--plot PATH` asks of a run that ends at `end_time_s`: nothing (no path), the picture
/// format, or an Error for a usage error (a file name without .png or .svg; a run of 0 s, whose
/// one report draws no line).
Result<std::optional<PlotFormat>> time_history_plot(const std::string& path, double end_time_s);

/// After the run (the table written): closes the data and draws it into `path`. When that
/// fails (the temporary file could not be made or written, too few reports, gnuplot) it says
/// so on stderr, "tmbs <command>: no plot written to <path>: <why>; the table was written",
/// and returns false.
bool draw_time_history(PlotData& data, std::string_view command, const std::string& path,
                       PlotFormat format, const std::string& title);

/// Runs gnuplot on the data into `output_path`, or an Error saying what failed (fewer than two
/// reports, gnuplot missing from PATH, its exit status and messages, an empty picture). Each
/// panel's tick labels have the digits its range needs.
Result<void> render_plot(const PlotData& data, const std::string& output_path, PlotFormat format,
                         const std::string& title);

}  // namespace tmbs::cli
