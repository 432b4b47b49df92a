#include "tmbs/cli/gnuplot.hpp"

#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"

extern char** environ;

namespace tmbs::cli {
namespace {

// The temporary files a signal removes, and the gnuplot child it stops first (so that it
// writes nothing after). Only async-signal-safe calls in the handler.
constexpr int kTemporarySlots = 16;
char g_temporary[kTemporarySlots][PATH_MAX];
volatile sig_atomic_t g_temporary_used[kTemporarySlots] = {};
volatile sig_atomic_t g_child = 0;

extern "C" void remove_temporaries_and_stop(int signal_number) {
  if (g_child > 0) {
    ::kill(static_cast<pid_t>(g_child), SIGKILL);
    int ignored = 0;
    ::waitpid(static_cast<pid_t>(g_child), &ignored, 0);
  }
  for (int k = 0; k < kTemporarySlots; ++k) {
    if (g_temporary_used[k] != 0) {
      ::unlink(g_temporary[k]);
    }
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

void install_signal_handlers() {
  static const bool installed = [] {
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction previous {};
      ::sigaction(signal_number, nullptr, &previous);
      if (previous.sa_handler == SIG_IGN) {
        continue;  // ignored by whoever started tmbs (nohup, a background job): stays so
      }
      struct sigaction action {};
      action.sa_handler = remove_temporaries_and_stop;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal_number, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

/// Removes a temporary file when it goes out of scope.
struct TempFile {
  std::string path;
  int fd = -1;
  explicit TempFile(std::string_view stem)
      : path(fmt::format("{}/{}-XXXXXX", temp_directory(), stem)) {
    fd = ::mkstemp(path.data());
    if (fd < 0) {
      path.clear();
    } else {
      remember_temporary(path);
    }
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd >= 0) {
      ::close(fd);
    }
    if (!path.empty()) {
      std::remove(path.c_str());
      forget_temporary(path);
    }
  }
};

/// Writes all of `text` to a file descriptor.
bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0 && errno == EINTR) {
      continue;
    }
    if (written <= 0) {
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

/// The first lines of a file (gnuplot's messages), at most 2000 characters.
std::string read_head(const std::string& path) {
  std::string text;
  if (std::FILE* file = std::fopen(path.c_str(), "r")) {
    char buffer[2001];
    const std::size_t count = std::fread(buffer, 1, 2000, file);
    text.assign(buffer, count);
    std::fclose(file);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.pop_back();
  }
  // Nor blank lines before the first (gnuplot starts an error with one): no leading "; ".
  std::size_t first = 0;
  while (first < text.size() && std::isspace(static_cast<unsigned char>(text[first]))) {
    ++first;
  }
  text.erase(0, first);
  // One line for a message: each line break (and the blanks around it) becomes "; ".
  std::string line;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) {
        line.pop_back();
      }
      while (i + 1 < text.size() && std::isspace(static_cast<unsigned char>(text[i + 1]))) {
        ++i;
      }
      line += "; ";
    } else {
      line += text[i];
    }
  }
  return line;
}

}  // namespace

std::string temp_directory() {
  const char* tmpdir = std::getenv("TMPDIR");
  return (tmpdir != nullptr && *tmpdir != '\0') ? std::string(tmpdir) : std::string("/tmp");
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

std::optional<PictureFormat> picture_format_of(std::string_view path) {
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos) {
    return std::nullopt;
  }
  std::string extension;
  for (const char c : path.substr(dot + 1)) {
    extension.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  if (extension == "png") {
    return PictureFormat::kPng;
  }
  if (extension == "svg") {
    return PictureFormat::kSvg;
  }
  if (extension == "gif") {
    return PictureFormat::kGif;
  }
  return std::nullopt;
}

std::string gnuplot_single_quoted(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "''";
    } else if (c == '\n' || c == '\r') {
      quoted += ' ';
    } else {
      quoted += c;
    }
  }
  quoted += '\'';
  return quoted;
}

std::string gnuplot_terminal(PictureFormat format, int width, int height, int gif_delay) {
  switch (format) {
    case PictureFormat::kPng:
      return fmt::format("set terminal pngcairo size {},{} enhanced font 'sans,10'\n", width,
                         height);
    case PictureFormat::kSvg:
      return fmt::format("set terminal svg size {},{} enhanced font 'sans,10' background 'white'\n",
                         width, height);
    case PictureFormat::kGif:
      return fmt::format("set terminal gif animate delay {} loop 0 size {},{} font 'sans,9'\n",
                         gif_delay, width, height);
  }
  return {};
}

YAxisScale y_axis_scale(double min, double max) {
  constexpr int kFewest = 6;      // gnuplot's default %g
  constexpr int kMostShown = 12;  // beyond this the values' own round-off shows in the labels
  const double magnitude = std::max(std::abs(min), std::abs(max));
  const double range = max - min;
  if (!std::isfinite(magnitude) || !std::isfinite(range) || !(range > 0.0) || !(magnitude > 0.0)) {
    return {};  // a constant: gnuplot widens the axis by a percent, %g tells its ticks apart
  }
  const double needed = std::ceil(std::log10(magnitude / (range / 10.0))) + 1.0;
  if (needed > kMostShown) {
    return {.offset = min + 0.5 * range, .digits = kFewest};
  }
  return {.offset = 0.0, .digits = static_cast<int>(std::max(needed, double{kFewest}))};
}

std::string gnuplot_y_format(const YAxisScale& scale) {
  return fmt::format("set format y '%.{}g'\n", scale.digits);
}

std::string offset_suffix(const YAxisScale& scale) {
  if (scale.offset == 0.0) {
    return {};
  }
  fmt::memory_buffer number;
  io::append_shortest(number, std::abs(scale.offset));
  return fmt::format(" {} {}", scale.offset > 0.0 ? '-' : '+',
                     std::string_view(number.data(), number.size()));
}

void remember_temporary(const std::string& path) {
  install_signal_handlers();
  if (path.size() >= PATH_MAX) {
    return;
  }
  for (int k = 0; k < kTemporarySlots; ++k) {
    if (g_temporary_used[k] == 0) {
      std::memcpy(g_temporary[k], path.c_str(), path.size() + 1);
      g_temporary_used[k] = 1;
      return;
    }
  }
}

void forget_temporary(const std::string& path) {
  for (int k = 0; k < kTemporarySlots; ++k) {
    if (g_temporary_used[k] != 0 && path == g_temporary[k]) {
      g_temporary_used[k] = 0;
      return;
    }
  }
}

bool picture_is_complete(PictureFormat format, std::string_view bytes) {
  switch (format) {
    case PictureFormat::kPng:  // the IEND chunk: length 0, type, CRC
      return bytes.size() > 20 &&
             bytes.ends_with(std::string_view("\0\0\0\0IEND\xae\x42\x60\x82", 12));
    case PictureFormat::kSvg: {
      const auto end = bytes.rfind("</svg>");
      return end != std::string_view::npos &&
             bytes.find_first_not_of(" \t\r\n", end + 6) == std::string_view::npos;
    }
    case PictureFormat::kGif:
      return bytes.size() > 13 && bytes.starts_with("GIF") && bytes.back() == '\x3b';
  }
  return false;
}

namespace {

/// Creates the file gnuplot draws into, next to `output_path` (in its directory, named after
/// it), with the mode a new file would get, and names it to the signal handler; its path.
Result<std::string> create_picture_file(const std::string& output_path) {
  const auto slash = output_path.rfind('/');
  const std::string directory =
      slash == std::string::npos ? std::string(".") : output_path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? output_path : output_path.substr(slash + 1);
  std::string picture_path = fmt::format("{}/.{}-XXXXXX", directory, base);
  const int picture_fd = ::mkstemp(picture_path.data());
  if (picture_fd < 0) {
    return Error{fmt::format("cannot write {}: cannot create a file in {}: {}", output_path,
                             directory, std::strerror(errno))};
  }
  const mode_t mask = ::umask(0);  // the picture gets the mode a new file would
  ::umask(mask);
  ::fchmod(picture_fd, 0666 & ~mask);
  ::close(picture_fd);
  remember_temporary(picture_path);
  return picture_path;
}

/// Removes the picture being drawn when it goes out of scope, unless its path was cleared
/// (once renamed onto the output).
struct PictureGuard {
  std::string path;
  ~PictureGuard() {
    if (!path.empty()) {
      std::remove(path.c_str());
      forget_temporary(path);
    }
  }
};

/// Writes the line naming the picture (tmbs_output) and the script to the script file, and
/// closes it.
Result<void> write_script(TempFile& script_file, const std::string& picture_path,
                          const std::string& script) {
  const std::string preamble =
      fmt::format("tmbs_output = {}\n", gnuplot_single_quoted(picture_path));
  if (!write_all(script_file.fd, preamble) || !write_all(script_file.fd, script) ||
      ::close(script_file.fd) != 0) {
    script_file.fd = -1;
    return Error{fmt::format("cannot write the temporary file {}: {}", script_file.path,
                             std::strerror(errno))};
  }
  script_file.fd = -1;
  return success();
}

/// Runs gnuplot on the script and waits for it; an Error, with its messages, when it cannot be
/// run or fails.
Result<void> run_child(const std::string& gnuplot, const std::string& script_path,
                       const TempFile& messages) {
  // gnuplot's messages (errors, and the gif terminal's frame count) go to a file, shown only
  // when it fails.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, messages.fd, STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, messages.fd, STDOUT_FILENO);
  std::string arg0 = "gnuplot";
  std::string arg1 = script_path;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    return Error{fmt::format("cannot run {}: {}", gnuplot, std::strerror(spawned))};
  }
  g_child = pid;
  int wait_status = 0;
  while (::waitpid(pid, &wait_status, 0) < 0 && errno == EINTR) {
  }
  g_child = 0;
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
    return Error{fmt::format("gnuplot failed (exit status {}): {}",
                             WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1,
                             read_head(messages.path))};
  }
  return success();
}

/// Reads the picture gnuplot drew; an Error when it is empty or not a whole picture.
Result<void> check_picture(PictureFormat format, const std::string& picture_path,
                           const std::string& output_path, const std::string& messages_path) {
  std::string bytes;
  if (std::FILE* drawn = std::fopen(picture_path.c_str(), "rb")) {
    char buffer[65536];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, drawn)) > 0) {
      bytes.append(buffer, count);
    }
    std::fclose(drawn);
  }
  if (bytes.empty()) {
    return Error{
        fmt::format("gnuplot wrote no picture to {}: {}", output_path, read_head(messages_path))};
  }
  if (!picture_is_complete(format, bytes)) {
    return Error{fmt::format("the picture for {} is incomplete ({} bytes: a short write): {}",
                             output_path, bytes.size(), read_head(messages_path))};
  }
  return success();
}

}  // namespace

Result<void> run_gnuplot(const std::string& script, const std::string& output_path) {
  const std::optional<PictureFormat> format = picture_format_of(output_path);
  if (!format) {
    return Error{fmt::format("{} is not a .png, .svg or .gif file", output_path)};
  }
  struct stat existing {};
  if (::stat(output_path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    return Error{
        fmt::format("{} is not a regular file (a picture is only written to a file)", output_path)};
  }
  const std::string gnuplot = find_on_path("gnuplot");
  if (gnuplot.empty()) {
    return Error{"gnuplot was not found on PATH (Debian package gnuplot-nox)"};
  }
  // The picture is drawn into a temporary file in the output's directory, then renamed.
  const Result<std::string> picture_path = create_picture_file(output_path);
  if (!picture_path) {
    return picture_path.error();
  }
  PictureGuard picture{*picture_path};
  TempFile script_file("tmbs-gnuplot-script");
  TempFile messages("tmbs-gnuplot-messages");
  if (script_file.path.empty() || messages.path.empty()) {
    return Error{fmt::format("cannot create a temporary file in {}: {}", temp_directory(),
                             std::strerror(errno))};
  }
  if (Result<void> written = write_script(script_file, *picture_path, script); !written) {
    return written;
  }
  if (Result<void> ran = run_child(gnuplot, script_file.path, messages); !ran) {
    return ran;
  }
  if (Result<void> drawn = check_picture(*format, *picture_path, output_path, messages.path);
      !drawn) {
    return drawn;
  }
  if (::rename(picture_path->c_str(), output_path.c_str()) != 0) {
    return Error{fmt::format("cannot write {}: {}", output_path, std::strerror(errno))};
  }
  forget_temporary(*picture_path);
  picture.path.clear();
  return success();
}

}  // namespace tmbs::cli
