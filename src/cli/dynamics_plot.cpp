#include "tmbs/cli/dynamics_plot.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

extern char** environ;

namespace tmbs::cli {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::string gnuplot_script(const std::string& data_path, const std::string& output_path,
                           PlotFormat format, const std::string& title) {
  std::string script;
  auto out = std::back_inserter(script);
  fmt::format_to(out, "{}\n", plot_terminal(format));
  fmt::format_to(out, "set output {}\n", plot_quoted(output_path));
  fmt::format_to(out, "data = {}\n", plot_quoted(data_path));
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

bool write_file(const std::string& path, int fd, const std::string& text) {
  std::FILE* file = ::fdopen(fd, "w");
  if (file == nullptr) {
    ::close(fd);
    return false;
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  return std::fclose(file) == 0 && written && !path.empty();
}

}  // namespace

std::string plot_temp_directory() {
  const char* tmpdir = std::getenv("TMPDIR");
  return (tmpdir != nullptr && *tmpdir != '\0') ? std::string(tmpdir) : std::string("/tmp");
}

std::string make_plot_temp_file(const std::string& stem, int& fd) {
  std::string path = fmt::format("{}/{}-XXXXXX", plot_temp_directory(), stem);
  fd = ::mkstemp(path.data());
  return fd < 0 ? std::string() : path;
}

std::string plot_quoted(std::string_view text) {
  std::string quoted;
  quoted.push_back('\'');
  for (const char c : text) {
    if (c == '\'') {
      quoted += "''";
    } else if (c == '\n' || c == '\r') {
      quoted += ' ';
    } else {
      quoted += c;
    }
  }
  quoted.push_back('\'');
  return quoted;
}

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
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos) {
    return std::nullopt;
  }
  std::string extension(path.substr(dot + 1));
  for (char& c : extension) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (extension == "png") {
    return PlotFormat::kPng;
  }
  if (extension == "svg") {
    return PlotFormat::kSvg;
  }
  return std::nullopt;
}

std::string find_on_path(std::string_view program) {
  const char* path_variable = std::getenv("PATH");
  if (path_variable == nullptr) {
    return {};
  }
  std::string_view rest(path_variable);
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view field = rest.substr(0, colon);
    const std::string_view directory = field.empty() ? std::string_view(".") : field;
    const std::string candidate = fmt::format("{}/{}", directory, program);
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string_view::npos) {
      return {};
    }
    rest.remove_prefix(colon + 1);
  }
}

PlotData::~PlotData() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
  if (!path_.empty()) {
    std::remove(path_.c_str());
  }
}

std::string PlotData::open() {
  int fd = -1;
  path_ = make_plot_temp_file("tmbs-plot-data", fd);
  if (path_.empty()) {
    return fmt::format("cannot create a temporary file in {}: {}", plot_temp_directory(),
                       std::strerror(errno));
  }
  file_ = ::fdopen(fd, "w");
  if (file_ == nullptr) {
    ::close(fd);
    return fmt::format("cannot write the temporary file {}", path_);
  }
  return {};
}

void PlotData::add(const sim::Sample& sample) {
  if (file_ == nullptr) {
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
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
    write_failed_ = true;
  }
  ++rows_;
}

std::string PlotData::close() {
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

std::string render_plot(const PlotData& data, const std::string& output_path, PlotFormat format,
                        const std::string& title) {
  if (data.rows() == 0) {
    return "there is nothing to plot (no reports)";
  }
  return run_plot_script(gnuplot_script(data.path(), output_path, format, title), output_path);
}

std::string run_plot_script(const std::string& script, const std::string& output_path) {
  const std::string gnuplot = find_on_path("gnuplot");
  if (gnuplot.empty()) {
    return "gnuplot was not found on PATH (Debian package gnuplot-nox)";
  }
  int fd = -1;
  const std::string script_path = make_plot_temp_file("tmbs-plot-script", fd);
  if (script_path.empty()) {
    return fmt::format("cannot create a temporary file in {}: {}", plot_temp_directory(),
                       std::strerror(errno));
  }
  const bool written = write_file(script_path, fd, script);
  std::string error;
  if (!written) {
    error = fmt::format("cannot write the temporary file {}", script_path);
  } else {
    std::string arg0 = "gnuplot";
    std::string arg1 = script_path;
    char* argv[] = {arg0.data(), arg1.data(), nullptr};
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, gnuplot.c_str(), nullptr, nullptr, argv, environ);
    if (spawned != 0) {
      error = fmt::format("cannot run {}: {}", gnuplot, std::strerror(spawned));
    } else {
      int wait_status = 0;
      while (::waitpid(pid, &wait_status, 0) < 0 && errno == EINTR) {
      }
      if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
        error = fmt::format("gnuplot failed (exit status {})",
                            WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1);
      }
    }
  }
  std::remove(script_path.c_str());
  if (error.empty()) {
    struct stat info {};
    if (::stat(output_path.c_str(), &info) != 0 || info.st_size == 0) {
      error = fmt::format("gnuplot wrote no picture to {}", output_path);
    }
  }
  return error;
}

}  // namespace tmbs::cli
