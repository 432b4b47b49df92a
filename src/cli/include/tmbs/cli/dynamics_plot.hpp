#pragma once
/// \file
/// `tmbs simulate --plot FILE.png|FILE.svg`: the time histories drawn by gnuplot (actuator
/// lengths, actuator rates, position and Euler angles in four panels).

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli {

/// The picture formats gnuplot is asked for.
enum class PlotFormat { kPng, kSvg };

/// The format named by a file's extension (.png or .svg, any case), if any.
std::optional<PlotFormat> plot_format_of(std::string_view path);

/// The full path of an executable found on PATH, or empty.
std::string find_on_path(std::string_view program);

/// The directory of temporary files ($TMPDIR, else /tmp).
std::string plot_temp_directory();
/// A new empty temporary file named after `stem`; its path (and its open descriptor in `fd`),
/// or empty on failure.
std::string make_plot_temp_file(const std::string& stem, int& fd);
/// A gnuplot single-quoted string: the only escape is '' for '.
std::string plot_quoted(std::string_view text);
/// A gnuplot double-quoted string (\\ and \" escaped), where a line break becomes \n.
std::string plot_double_quoted(std::string_view text);
/// The `set terminal` line of a picture format (1400 x 1000, white background).
std::string plot_terminal(PlotFormat format);
/// Runs gnuplot on a script that writes `output_path`; an empty string, or what failed
/// (gnuplot missing from PATH, its exit status, an empty picture).
std::string run_plot_script(const std::string& script, const std::string& output_path);

/// The plotted columns of every report, streamed to a temporary file as the run goes.
class PlotData {
 public:
  PlotData() = default;
  PlotData(const PlotData&) = delete;
  PlotData& operator=(const PlotData&) = delete;
  ~PlotData();

  /// Creates the temporary file; an empty string, or a message saying what failed.
  std::string open();
  /// Appends t, L1..L6, LD1..LD6, X, Y, Z, EUx, EUy, EUz [deg] of one report.
  void add(const sim::Sample& sample);
  /// Flushes and closes the file; an empty string, or a message saying what failed.
  std::string close();

  const std::string& path() const { return path_; }
  long long rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  long long rows_ = 0;
  bool write_failed_ = false;
};

/// Runs gnuplot on the data into `output_path`; an empty string, or a message saying what
/// failed (gnuplot missing from PATH, its exit status, an empty picture).
std::string render_plot(const PlotData& data, const std::string& output_path, PlotFormat format,
                        const std::string& title);

}  // namespace tmbs::cli
