#include "tmbs/cli/dynamics_plot.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iterator>
#include <numbers>

#include <fmt/format.h>

#include "tmbs/cli/units.hpp"
#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {
namespace {

std::string gnuplot_script(const std::string& data_path, const std::string& output_path,
                           PlotFormat format, const std::string& title) {
  std::string script;
  auto out = std::back_inserter(script);
  fmt::format_to(out, "{}\n", plot_terminal(format));
  fmt::format_to(out, "set output {}\n", gnuplot_single_quoted(output_path));
  fmt::format_to(out, "data = {}\n", gnuplot_single_quoted(data_path));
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
  script +=
      "set title 'Actuator lengths'\n"
      "set ylabel 'length L_i [in]'\n"
      "plot for [i=1:6] data using 1:(column(1+i)) with lines title sprintf('L%d', i)\n"
      "set title 'Actuator rates'\n"
      "set ylabel 'rate LD_i [in/s]'\n"
      "plot for [i=1:6] data using 1:(column(7+i)) with lines title sprintf('LD%d', i)\n"
      "set title 'Platform origin from neutral (base frame)'\n"
      "set ylabel 'position [in]'\n"
      "plot data using 1:14 with lines title 'X', '' using 1:15 with lines title 'Y', "
      "'' using 1:16 with lines title 'Z'\n"
      "set title 'Euler angles'\n"
      "set ylabel 'angle [deg]'\n"
      "plot data using 1:17 with lines title 'EUx', '' using 1:18 with lines title 'EUy', "
      "'' using 1:19 with lines title 'EUz'\n"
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
  }
}

std::string PlotDataFile::open(std::string_view stem) {
  std::string path = fmt::format("{}/{}-XXXXXX", temp_directory(), stem);
  const int fd = ::mkstemp(path.data());
  if (fd < 0) {
    return fmt::format("cannot create a temporary file in {}: {}", temp_directory(),
                       std::strerror(errno));
  }
  path_ = std::move(path);
  file_ = ::fdopen(fd, "w");
  if (file_ == nullptr) {
    ::close(fd);
    return fmt::format("cannot write the temporary file {}", path_);
  }
  return {};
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

std::string PlotDataFile::close() {
  if (file_ == nullptr) {
    return "the plot data file is not open";
  }
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed || write_failed_) {
    return fmt::format("cannot write the temporary file {}", path_);
  }
  return {};
}

void PlotData::add(const sim::Sample& sample) {
  if (!file_.is_open()) {
    return;
  }
  fmt::memory_buffer line;
  io::append_shortest(line, sample.time_s);
  const auto add_value = [&line](double value) {
    line.push_back(' ');
    io::append_shortest(line, value);
  };
  const DynamicsReport& report = sample.report;
  for (int i = 0; i < kActuatorCount; ++i) {
    add_value(report.actuators.length(i));
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    add_value(report.length_rate(i));
  }
  for (int i = 0; i < 3; ++i) {
    add_value(report.offset(i));
  }
  for (int i = 0; i < 3; ++i) {
    add_value(report.euler(i) * kDegPerRad);
  }
  line.push_back('\n');
  file_.write_line(std::string_view(line.data(), line.size()));
}

std::string render_plot(const PlotData& data, const std::string& output_path, PlotFormat format,
                        const std::string& title) {
  if (data.rows() == 0) {
    return "there is nothing to plot (no reports)";
  }
  const Result<void> drawn =
      run_gnuplot(gnuplot_script(data.path(), output_path, format, title), output_path);
  return drawn ? std::string() : drawn.message();
}

}  // namespace tmbs::cli
