#pragma once
// Running the built tmbs from a test: arguments, standard input, output, messages, status.
// The one way tests run the executable (TMBS_EXECUTABLE, defined by tmbs_add_test for every
// test source that includes this header).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace tmbs::testing {

/// What a run of tmbs gave.
struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// A scratch folder for the files of one test process (in static storage without a
/// destructor, so that it outlives every other static object), removed with its files when
/// the process exits.
inline const char* scratch_dir_path() {
  static char dir[] = "/tmp/tmbs-cli-test-XXXXXX";
  static const bool made = [] {
    if (::mkdtemp(dir) == nullptr) {
      return false;
    }
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    });
    return true;
  }();
  return made ? dir : "/tmp";
}
inline std::string scratch_dir() { return scratch_dir_path(); }

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs a shell command line in a subshell, with `{tmbs}` standing for the built tmbs and
/// `input` as standard input, capturing its standard output and error; `status` is that of the
/// last command of a pipeline.
inline RunResult run_shell(std::string command, const std::string& input = "") {
  const std::string tmbs = std::string("'") + TMBS_EXECUTABLE + "'";
  for (std::size_t at = command.find("{tmbs}"); at != std::string::npos;
       at = command.find("{tmbs}", at + tmbs.size())) {
    command.replace(at, 6, tmbs);
  }
  const std::string in = write_file("stdin.txt", input);
  const std::string out = scratch_dir() + "/stdout.txt";
  const std::string err = scratch_dir() + "/stderr.txt";
  const std::string line = "( " + command + " ) < '" + in + "' > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(line.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_file(out);
  result.err = read_file(err);
  return result;
}

/// Runs `tmbs <arguments>` (arguments are shell words, and may pipe into a second tmbs), with
/// `input` as standard input.
inline RunResult run_tmbs(const std::string& arguments, const std::string& input = "") {
  return run_shell("{tmbs} " + arguments, input);
}

}  // namespace tmbs::testing
