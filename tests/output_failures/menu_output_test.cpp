// The menu's writes through the tmbs executable: a full disk, a closed standard output and a
// reader that goes away (SIGPIPE ignored, so the write fails with EPIPE) each stop the menu
// with `tmbs menu: cannot write the output: <reason>` and status 2.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

class MenuOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tmbs_menu_output_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_input(const std::string& text) {
    const fs::path path = dir_ / "answers.in";
    std::ofstream(path) << text;
    return path.string();
  }

  /// Runs a bash command line; returns the exit status (-1 when killed by a signal).
  static int run(const std::string& command) {
    const std::string line = "bash -c '" + command + "'";
    const int status = std::system(line.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string read_err() const {
    std::ifstream file(dir_ / "err");
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }

  std::string tmbs() const { return TMBS_EXECUTABLE; }
  std::string err_path() const { return (dir_ / "err").string(); }

  fs::path dir_;
};

TEST_F(MenuOutput, AFullDiskIsReportedWithStatus2) {
  const std::string in = write_input("1\n0,0,0\n0,0,0\n6\n");
  EXPECT_EQ(run(tmbs() + " menu --no-pause < " + in + " > /dev/full 2> " + err_path()), 2);
  EXPECT_EQ(read_err(), "tmbs menu: cannot write the output: No space left on device\n");
}

TEST_F(MenuOutput, AClosedStandardOutputIsReportedWithStatus2) {
  const std::string in = write_input("6\n");
  EXPECT_EQ(run(tmbs() + " menu < " + in + " >&- 2> " + err_path()), 2);
  EXPECT_EQ(read_err(), "tmbs menu: cannot write the output: Bad file descriptor\n");
}

TEST_F(MenuOutput, ABrokenPipeStopsTheWorkWithStatus2) {
  // Option 5 with a limit of 1000 prints 1000 iterates (about 70 KB), more than a pipe holds,
  // so tmbs is still writing when the reader has gone.
  std::string answers = "5\n6*160\n1\n1000\n";
  for (int k = 0; k < 4; ++k) {
    answers += "5\n,\n,\n,\n";
  }
  answers += "6\n";
  const std::string in = write_input(answers);
  EXPECT_EQ(run("trap \"\" PIPE; " + tmbs() + " menu --no-pause < " + in + " 2> " + err_path() +
                " | head -c 1 > /dev/null; exit ${PIPESTATUS[0]}"),
            2);
  EXPECT_EQ(read_err(), "tmbs menu: cannot write the output: Broken pipe\n");
}

TEST_F(MenuOutput, AWorkingOutputEndsWithStatus0) {
  const std::string in = write_input("1\n0,0,0\n0,0,0\n6\n");
  EXPECT_EQ(run(tmbs() + " menu --no-pause < " + in + " > /dev/null 2> " + err_path()), 0);
  EXPECT_EQ(read_err(), "");
}

}  // namespace
