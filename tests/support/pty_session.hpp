#pragma once
// Running the built tmbs at a pseudo-terminal from a test: its standard input, output and
// error are the terminal (of a given size), so that tmbs sees what a person's screen is.
// Linux (forkpty from libutil).

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

namespace tmbs::testing {

/// One run of tmbs at a pseudo-terminal of `columns` x `rows` characters; COLUMNS and LINES
/// are removed from its environment (the terminal's size is what it reads) unless `columns_env`
/// is given.
class PtySession {
 public:
  PtySession(const std::vector<std::string>& arguments, int columns, int rows,
             const std::string& columns_env = "") {
    struct winsize size {};
    size.ws_col = static_cast<unsigned short>(columns);
    size.ws_row = static_cast<unsigned short>(rows);
    pid_ = ::forkpty(&master_, nullptr, nullptr, &size);
    if (pid_ == 0) {
      ::unsetenv("LINES");
      if (columns_env.empty()) {
        ::unsetenv("COLUMNS");
      } else {
        ::setenv("COLUMNS", columns_env.c_str(), 1);
      }
      std::vector<char*> argv;
      std::string program = TMBS_EXECUTABLE;
      argv.push_back(program.data());
      std::vector<std::string> copies = arguments;
      for (std::string& argument : copies) {
        argv.push_back(argument.data());
      }
      argv.push_back(nullptr);
      ::execv(TMBS_EXECUTABLE, argv.data());
      ::_exit(127);
    }
  }
  PtySession(const PtySession&) = delete;
  PtySession& operator=(const PtySession&) = delete;
  ~PtySession() {
    if (pid_ > 0 && status_ < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) {
      ::close(master_);
    }
  }

  bool started() const { return pid_ > 0 && master_ >= 0; }

  /// Reads what the terminal shows until `text` has appeared after `from` (an offset in
  /// transcript()), the program ends or `seconds` pass; whether it appeared.
  bool wait_for(const std::string& text, std::size_t from = 0, double seconds = 20.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (transcript_.find(text, from) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) {
        return transcript_.find(text, from) != std::string::npos;
      }
    }
    return true;
  }

  /// Reads for `milliseconds` more (or until the program ends): what arrives unasked.
  void settle(int milliseconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) {
        return;
      }
    }
  }

  /// Types `text` (a line ends with "\r", as the Return key sends it).
  void type(const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ::ssize_t n = ::write(master_, text.data() + done, text.size() - done);
      if (n <= 0) {
        return;
      }
      done += static_cast<std::size_t>(n);
    }
  }

  /// Reads to the end and waits for the program: its exit status (-1 when killed).
  int finish(double seconds = 60.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) {
        break;
      }
    }
    int raw = 0;
    if (::waitpid(pid_, &raw, WNOHANG) == 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &raw, 0);
    }
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return status_;
  }

  /// Everything the terminal showed so far, with its "\r\n" line ends as "\n".
  std::string text() const {
    std::string out;
    for (const char c : transcript_) {
      if (c != '\r') {
        out.push_back(c);
      }
    }
    return out;
  }
  const std::string& transcript() const { return transcript_; }

 private:
  /// One read within `milliseconds`; false at the end of the output or on a timeout.
  bool read_some(int milliseconds) {
    struct pollfd poll_fd {
      master_, POLLIN, 0
    };
    if (::poll(&poll_fd, 1, milliseconds) <= 0) {
      return false;
    }
    char buffer[4096];
    const ::ssize_t n = ::read(master_, buffer, sizeof buffer);
    if (n <= 0) {
      return false;  // EIO: the program closed the terminal
    }
    transcript_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  int master_ = -1;
  pid_t pid_ = -1;
  int status_ = -1;
  std::string transcript_;
};

}  // namespace tmbs::testing
