#include "tmbs/cli/dynamics_plot.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

std::string gnuplot_script(const PlotData& data, PlotFormat format, const std::string& title) {
  // Each panel: its tick format, and the deviations from an offset when its range is within
  // the round-off of its values (see y_axis_scale).
  struct Panel {
    const char* title;
    const char* label;  // before its unit
    const char* unit;
    std::size_t first;  // first column of add's line (0 = t)
    std::size_t count;
    const char* names;  // the curves' titles, comma-separated, or "" for name + index
    const char* name;
  };
  const Panel panels[] = {
      {"Actuator lengths", "length L_i", "in", 1, 6, "", "L"},
      {"Actuator rates", "rate LD_i", "in/s", 7, 6, "", "LD"},
      {"Platform origin from neutral (base frame)", "position", "in", 13, 3, "X,Y,Z", ""},
      {"Euler angles", "angle", "deg", 16, 3, "EUx,EUy,EUz", ""},
  };
  std::string script;
  auto out = std::back_inserter(script);
  fmt::format_to(out, "{}\n", plot_terminal(format));
  script += "set output tmbs_output\n";
  fmt::format_to(out, "data = {}\n", gnuplot_single_quoted(data.path()));
  script +=
      "set grid\n"
      "set key top left box opaque font ',9'\n"
      "set xlabel 'time t [s]'\n"
      "set linetype 1 lc rgb '#1f77b4' lw 2\n"
      "set linetype 2 lc rgb '#ff7f0e' lw 2\n"
      "set linetype 3 lc rgb '#2ca02c' lw 2\n"
      "set linetype 4 lc rgb '#d62728' lw 2\n"
      "set linetype 5 lc rgb '#9467bd' lw 2\n"
      "set linetype 6 lc rgb '#8c564b' lw 2\n";
  fmt::format_to(out, "set multiplot layout 2,2 title {} font ',12'\n", plot_double_quoted(title));
  for (const Panel& panel : panels) {
    const std::array<double, 2> range = data.range(panel.first, panel.count);
    const YAxisScale scale = y_axis_scale(range[0], range[1]);
    const std::string offset = offset_suffix(scale);
    script += gnuplot_y_format(scale);
    fmt::format_to(out, "set title '{}'\nset ylabel '{}{} [{}]'\n", panel.title, panel.label,
                   offset, panel.unit);
    if (*panel.names == '\0') {
      fmt::format_to(out,
                     "plot for [i=1:{}] data using 1:(column({}+i){}) with lines title "
                     "sprintf('{}%d', i)\n",
                     panel.count, panel.first, offset, panel.name);
    } else {
      const std::string_view names(panel.names);
      script += "plot";
      std::size_t start = 0;
      for (std::size_t k = 0; k < panel.count; ++k) {
        const std::size_t comma = names.find(',', start);
        const std::string_view curve = names.substr(start, comma - start);
        fmt::format_to(out, "{} data using 1:(column({}){}) with lines title '{}'",
                       k == 0 ? "" : ",", panel.first + k + 1, offset, curve);
        start = comma + 1;
      }
      script += "\n";
    }
  }
  script +=
      "unset multiplot\n"
      "set output\n";
  return script;
}

}  // namespace

std::string plot_double_quoted(std::string_view text) {
  std::string quoted;
  quoted.push_back('"');
  for (const char c : text) {
    if (c == '\\' || c == '"') {
      quoted.push_back('\\');
      quoted.push_back(c);
    } else if (c == '\n') {
      quoted += "\\n";
    } else if (c != '\r') {
      quoted.push_back(c);
    }
  }
  quoted.push_back('"');
  return quoted;
}

std::string plot_terminal(PlotFormat format) {
  return format == PlotFormat::kPng
             ? "set terminal pngcairo size 1400,1000 enhanced font 'sans,11'"
             : "set terminal svg size 1400,1000 enhanced font 'sans,11' background 'white'";
}

std::string plot_terminal(PlotFormat format, int width, int height) {
  return gnuplot_terminal(format == PlotFormat::kPng ? PictureFormat::kPng : PictureFormat::kSvg,
                          width, height);
}

std::optional<PlotFormat> plot_format_of(std::string_view path) {
  const std::optional<PictureFormat> format = picture_format_of(path);
  if (format == PictureFormat::kPng) {
    return PlotFormat::kPng;
  }
  if (format == PictureFormat::kSvg) {
    return PlotFormat::kSvg;
  }
  return std::nullopt;  // (no animation of a time history)
}

PlotDataFile::~PlotDataFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
  if (!path_.empty()) {
    std::remove(path_.c_str());
    forget_temporary(path_);
  }
}

Result<void> PlotDataFile::open(std::string_view stem) {
  std::string path = fmt::format("{}/{}-XXXXXX", temp_directory(), stem);
  const int fd = ::mkstemp(path.data());
  if (fd < 0) {
    open_error_ = fmt::format("cannot create a temporary file in {}: {}", temp_directory(),
                              std::strerror(errno));
    return Error{open_error_};
  }
  path_ = std::move(path);
  remember_temporary(path_);
  file_ = ::fdopen(fd, "w");
  if (file_ == nullptr) {
    ::close(fd);
    open_error_ = fmt::format("cannot write the temporary file {}", path_);
    return Error{open_error_};
  }
  return success();
}

void PlotDataFile::write_line(std::string_view line) {
  if (file_ == nullptr) {
    return;
  }
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
    write_failed_ = true;
  }
  ++rows_;
}

Result<void> PlotDataFile::close() {
  if (file_ == nullptr) {
    return Error{open_error_.empty() ? std::string("the plot data file is not open") : open_error_};
  }
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed || write_failed_) {
    return Error{fmt::format("cannot write the temporary file {}", path_)};
  }
  return success();
}

void PlotDataFile::write_values(std::span<const double> values) {
  if (file_ == nullptr) {
    return;
  }
  if (min_.size() < values.size()) {
    min_.resize(values.size(), std::numeric_limits<double>::infinity());
    max_.resize(values.size(), -std::numeric_limits<double>::infinity());
  }
  fmt::memory_buffer line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) {
      line.push_back(' ');
    }
    io::append_shortest(line, values[k]);
    if (std::isfinite(values[k])) {
      min_[k] = std::min(min_[k], values[k]);
      max_[k] = std::max(max_[k], values[k]);
    }
  }
  line.push_back('\n');
  write_line(std::string_view(line.data(), line.size()));
}

std::array<double, 2> PlotDataFile::range(std::size_t first, std::size_t count) const {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k < first + count && k < min_.size(); ++k) {
    low = std::min(low, min_[k]);
    high = std::max(high, max_[k]);
  }
  if (!(low <= high)) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  return {low, high};
}

void PlotData::add(const sim::Sample& sample) {
  std::array<double, 19> values{};
  values[0] = sample.time_s;
  const DynamicsReport& report = sample.report;
  for (int i = 0; i < kActuatorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    values[1 + k] = report.actuators.length(i);
    values[7 + k] = report.length_rate(i);
  }
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    values[13 + k] = report.offset(i);
    values[16 + k] = report.euler(i) * app::kDegPerRad;
  }
  file_.write_values(values);
}

Result<std::optional<PlotFormat>> plot_request_of(const std::string& path) {
  if (path.empty()) {
    return std::optional<PlotFormat>();
  }
  const std::optional<PlotFormat> format = plot_format_of(path);
  if (!format) {
    return Error{fmt::format("--plot needs a file name ending in .png or .svg (got \"{}\")", path)};
  }
  return format;
}

Result<std::optional<PlotFormat>> time_history_plot(const std::string& path, double end_time_s) {
  Result<std::optional<PlotFormat>> format = plot_request_of(path);
  if (!format || !*format) {
    return format;
  }
  if (!(end_time_s > 0.0)) {
    return Error{fmt::format(
        "--plot needs a run longer than 0 s (the end time is {} s: one report, no line)",
        end_time_s)};
  }
  return format;
}

bool draw_time_history(PlotData& data, std::string_view command, const std::string& path,
                       PlotFormat format, const std::string& title) {
  Result<void> drawn = data.close();
  if (drawn) {
    drawn = render_plot(data, path, format, title);
  }
  if (!drawn) {
    tmbs::io::message("tmbs {}: no plot written to {}: {}; the table was written", command, path,
                      drawn.message());
    return false;
  }
  return true;
}

Result<void> render_plot(const PlotData& data, const std::string& output_path, PlotFormat format,
                         const std::string& title) {
  if (data.rows() < 2) {
    return Error{fmt::format("a time history needs at least two reports to draw (the run gave {})",
                             data.rows())};
  }
  return run_gnuplot(gnuplot_script(data, format, title), output_path);
}

}  // namespace tmbs::cli
