#pragma once
/// \file
/// Pictures drawn by gnuplot (Debian package gnuplot-nox: its pngcairo, svg and gif terminals):
/// a script with its data inline as datablocks, run in a child process.

#include <optional>
#include <string>
#include <string_view>

#include "tmbs/common/result.hpp"

namespace tmbs::cli {

/// The picture formats of gnuplot's terminals that tmbs uses.
enum class PictureFormat { kPng, kSvg, kGif };

/// The format named by a file's extension (.png, .svg or .gif, any case), if any.
std::optional<PictureFormat> picture_format_of(std::string_view path);

/// The full path of an executable found on PATH, or empty.
std::string find_on_path(std::string_view program);

/// The directory of temporary files ($TMPDIR, else /tmp).
std::string temp_directory();

/// A gnuplot single-quoted string: ' doubled, line breaks as blanks.
std::string gnuplot_single_quoted(std::string_view text);

/// The `set terminal ...` line of a format at a size in pixels (GIF: an animation with a delay
/// between frames in hundredths of a second).
std::string gnuplot_terminal(PictureFormat format, int width, int height, int gif_delay = 10);

/// How a y axis shows data over [min, max] so that neighbouring tick labels differ. gnuplot
/// puts five to ten ticks on an axis, so a label must resolve a tenth of the range against the
/// largest magnitude: that takes `digits` significant digits (6, gnuplot's %g, at least). When
/// it would take more than 12 (a range within a few thousand ulps, as the round-off drift of
/// a platform at rest), the axis shows the deviations from `offset`, the middle of the range,
/// with 6 digits, and its label says so.
struct YAxisScale {
  double offset = 0.0;  // subtracted from every value; 0 shows the values as they are
  int digits = 6;       // significant digits of the tick labels
};

YAxisScale y_axis_scale(double min, double max);

/// `set format y '%.<digits>g'` (a line).
std::string gnuplot_y_format(const YAxisScale& scale);

/// " - <offset>" (" + <|offset|>" for a negative one; shortest round-trip form) for a using
/// expression and an axis label, or "" when the offset is 0.
std::string offset_suffix(const YAxisScale& scale);

/// A temporary file (gnuplot's script, its data, a picture being written) removed when tmbs
/// is stopped by SIGINT, SIGTERM or SIGHUP as well as when it is done with it: remember_temporary
/// names it to the signal handler (installed with the first), forget_temporary once it is gone
/// or renamed. At most 16 at once; a path beyond that or longer than PATH_MAX is still removed
/// by its owner, only not on a signal.
void remember_temporary(const std::string& path);
void forget_temporary(const std::string& path);

/// Whether `bytes` end as a whole picture of the format (PNG: the IEND chunk; SVG: </svg>;
/// GIF: the trailer byte), so that a short write is found.
bool picture_is_complete(PictureFormat format, std::string_view bytes);

/// Runs gnuplot on a script that sets `set output tmbs_output`: the variable names a temporary
/// file next to `output_path` (in the same directory), renamed onto `output_path` once gnuplot
/// succeeded and the picture is complete, so that no partial picture is ever left at
/// `output_path`. An Error, with the reason, when the output is not a regular file or its
/// directory cannot take a file, gnuplot is not on PATH, cannot be run, fails (its messages
/// quoted), writes an empty or incomplete picture, or the rename fails; the temporary files are
/// removed on every path, a signal included.
Result<void> run_gnuplot(const std::string& script, const std::string& output_path);

}  // namespace tmbs::cli
