#pragma once
// Running the compiled listing (tests/listing/*.f) on a script of answers: its standard input
// from a scratch file, its standard output read through a pipe up to a cap, so that a run that
// never ends (option 5's epsilon mode when the epsilons are never met: the listing loops
// forever) is cut off and killed.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tmbs::listing_testing {

/// What a run of the listing gave.
struct OracleRun {
  std::string out;       // standard output (up to the cap)
  int status = -1;       // exit status; -1 when it was killed at the cap or the time limit
  bool cut_off = false;  // the output reached the cap, or the time ran out
};

/// Runs `executable` with `input` as standard input; reads at most `max_bytes` of its standard
/// output within `time_limit`, then kills it.
inline OracleRun run_oracle(const std::string& executable, const std::string& input,
                            std::size_t max_bytes = std::size_t{4} << 20,
                            std::chrono::milliseconds time_limit = std::chrono::seconds(20)) {
  char input_path[] = "/tmp/tmbs-listing-input-XXXXXX";
  const int input_fd = ::mkstemp(input_path);
  if (input_fd < 0) {
    throw std::runtime_error("run_oracle: cannot make a scratch file");
  }
  ::unlink(input_path);
  for (std::size_t written = 0; written < input.size();) {
    const ssize_t n = ::write(input_fd, input.data() + written, input.size() - written);
    if (n <= 0) {
      ::close(input_fd);
      throw std::runtime_error("run_oracle: cannot write the input");
    }
    written += static_cast<std::size_t>(n);
  }
  ::lseek(input_fd, 0, SEEK_SET);
  int out_pipe[2];
  if (::pipe(out_pipe) != 0) {
    ::close(input_fd);
    throw std::runtime_error("run_oracle: cannot make a pipe");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  char* argv[] = {const_cast<char*>(executable.c_str()), nullptr};
  char* envp[] = {nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv, envp);
  posix_spawn_file_actions_destroy(&actions);
  ::close(input_fd);
  ::close(out_pipe[1]);
  if (spawned != 0) {
    ::close(out_pipe[0]);
    throw std::runtime_error("run_oracle: cannot start " + executable);
  }
  OracleRun run;
  const auto deadline = std::chrono::steady_clock::now() + time_limit;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || run.out.size() >= max_bytes) {
      run.cut_off = true;
      break;
    }
    pollfd waiting{out_pipe[0], POLLIN, 0};
    if (::poll(&waiting, 1, static_cast<int>(left.count())) <= 0) {
      continue;  // the time ran out (or a signal): the loop's test decides
    }
    const ssize_t n = ::read(out_pipe[0], buffer, sizeof buffer);
    if (n <= 0) {
      break;  // end of its output
    }
    run.out.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out_pipe[0]);
  if (run.cut_off) {
    ::kill(pid, SIGKILL);
  }
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  run.status = !run.cut_off && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

}  // namespace tmbs::listing_testing
