// A picture is written whole or not at all: a directory that takes no file, an output that is
// a device, a short write and a failing gnuplot are errors with the reason and leave no file;
// SIGINT and SIGTERM, during gnuplot or during a run that streams its plot data, leave neither
// the picture nor gnuplot's temporary files.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "picture_support.hpp"
#include "run_tmbs.hpp"

namespace tmbs::pictures::testing {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder under the scratch folder.
std::string fresh_folder(const std::string& name) {
  const std::string folder = scratch_dir() + "/" + name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::size_t files_in(const std::string& folder) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) {
    ++count;
  }
  return count;
}

const char* const kPictures[] = {"draw --output", "simulate -f csv --end-time 0.2 --plot",
                                 "servo -f csv --step Z,1 --end-time 0.2 --plot"};

TEST(PictureWrite, ADirectoryThatTakesNoFileIsAnErrorWithTheReason) {
  for (const char* command : kPictures) {
    // /proc/self takes no new file, whoever runs the test (root included).
    const RunResult run = run_tmbs(std::string(command) + " /proc/self/tmbs-picture.png");
    EXPECT_EQ(run.status, 1) << command << ": " << run.err;
    EXPECT_TRUE(contains(run.err,
                         "cannot write /proc/self/tmbs-picture.png: cannot create a file "
                         "in /proc/self/"))
        << command << ": " << run.err;
    EXPECT_FALSE(fs::exists("/proc/self/tmbs-picture.png"));
  }
}

TEST(PictureWrite, AnOutputThatIsADeviceIsRefusedAndLeftAlone) {
  const std::string folder = fresh_folder("device");
  const std::string link = folder + "/full.png";
  fs::create_symlink("/dev/full", link);
  for (const char* command : kPictures) {
    const RunResult run = run_tmbs(std::string(command) + " '" + link + "'");
    EXPECT_EQ(run.status, 1) << command << ": " << run.err;
    EXPECT_TRUE(contains(run.err, "is not a regular file")) << command << ": " << run.err;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
    EXPECT_EQ(files_in(folder), 1u) << command;  // the link alone
  }
}

TEST(PictureWrite, AShortWriteOrAFailingGnuplotLeavesNoFile) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const std::string out = "out=$(sed -n \"s/^tmbs_output = '\\(.*\\)'$/\\1/p\" \"$1\")\n";
  std::string real = "'";  // (not "'" + ...: GCC 12's false -Wrestrict)
  real += tmbs::cli::find_on_path("gnuplot");
  real += "' \"$1\" || exit 1\n";
  struct Case {
    std::string body;
    const char* says;
  };
  const Case cases[] = {
      {real + out + "truncate -s 300 \"$out\"\n", "incomplete"},  // a disk that filled up
      {out + "printf partial > \"$out\"\necho 'no room' >&2\nexit 1\n", "no room"},
      {"exit 0\n", "wrote no picture"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const std::string folder = fresh_folder("short-" + std::to_string(++n));
    const std::string bin =
        stand_in_gnuplot("gnuplot-short-" + std::to_string(n), scratch_dir() + "/short.gp", c.body);
    for (const char* command : kPictures) {
      for (const char* name : {"/picture.png", "/picture.svg"}) {
        const RunResult run = run_with(bin, std::string(command) + " '" + folder + name + "'");
        EXPECT_EQ(run.status, 1) << command << name << ": " << run.err;
        EXPECT_TRUE(contains(run.err, c.says)) << command << name << ": " << run.err;
        EXPECT_EQ(files_in(folder), 0u) << command << name << ": " << c.says;
      }
    }
  }
}

/// Starts `tmbs <arguments>` in the background (TMPDIR and PATH as given), sends it `signal`
/// once `ready` exists, and returns how it ended.
int interrupt(const std::string& arguments, const std::string& tmpdir, const std::string& path,
              const std::string& ready, int signal_number) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string command = "exec env TMPDIR='" + tmpdir + "' PATH='" + path + "':\"$PATH\" '" +
                                TMBS_EXECUTABLE + "' " + arguments + " > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int k = 0; k < 2000 && !fs::exists(ready); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(fs::exists(ready)) << arguments;
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(PictureWrite, SigintAndSigtermLeaveNeitherThePictureNorTemporaryFiles) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    // During gnuplot: it has begun the picture (at its temporary name), then waits.
    const std::string folder = fresh_folder("signal-out");
    const std::string tmpdir = fresh_folder("signal-tmp");
    const std::string ready = scratch_dir() + "/gnuplot-started";
    fs::remove(ready);
    const std::string bin = stand_in_gnuplot(
        "gnuplot-waits", scratch_dir() + "/waits.gp",
        "out=$(sed -n \"s/^tmbs_output = '\\(.*\\)'$/\\1/p\" \"$1\")\nprintf partial > "
        "\"$out\"\ntouch '" +
            ready + "'\nexec sleep 30\n");
    for (const char* command : kPictures) {
      fs::remove(ready);
      const int status = interrupt(std::string(command) + " '" + folder + "/picture.png'", tmpdir,
                                   bin, ready, signal_number);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << command;
      EXPECT_EQ(files_in(folder), 0u) << command;
      EXPECT_EQ(files_in(tmpdir), 0u) << command;
    }
    // During a run that streams its plot data to TMPDIR: stopped once the data file is there.
    const std::string data_ready = scratch_dir() + "/data-started";
    const pid_t watcher = ::fork();
    if (watcher == 0) {
      for (int k = 0; k < 4000; ++k) {
        if (!fs::is_empty(tmpdir)) {
          std::system(("touch '" + data_ready + "'").c_str());
          ::_exit(0);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      ::_exit(1);
    }
    fs::remove(data_ready);
    const int status =
        interrupt("servo -f csv --end-time 1000 --interval 0.05 --plot '" + folder + "/long.png'",
                  tmpdir, bin, data_ready, signal_number);
    ::waitpid(watcher, nullptr, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number);
    EXPECT_EQ(files_in(folder), 0u);
    EXPECT_EQ(files_in(tmpdir), 0u);
  }
}

}  // namespace
}  // namespace tmbs::pictures::testing
