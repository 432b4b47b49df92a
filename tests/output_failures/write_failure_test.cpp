// Output that fails part-way. Each command runs through the executable with its standard output
// on a memfd sealed at N bytes (F_SEAL_GROW: a write past N fails with EPERM, as a full disk
// fails with ENOSPC), for a range of N below the size of its whole output.

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <set>
#include <string>
#include <string_view>

#include "shell_support.hpp"

namespace {

using namespace shell;

/// The descriptor the shell gives tmbs as its standard output (`>&9`: dash takes one digit).
constexpr int kOutputFd = 9;

/// What a run on an output sealed at `limit` bytes gave: its status, messages and what
/// reached the output.
struct CutRun {
  RunResult run;
  std::string written;
};

CutRun run_cut(const std::string& line, const std::string& input, std::size_t limit) {
  const int fd = ::memfd_create("tmbs-output", MFD_ALLOW_SEALING);
  EXPECT_GE(fd, 0) << std::strerror(errno);
  EXPECT_EQ(::ftruncate(fd, static_cast<off_t>(limit)), 0);
  EXPECT_EQ(::fcntl(fd, F_ADD_SEALS, F_SEAL_GROW | F_SEAL_SHRINK), 0);
  EXPECT_EQ(::dup2(fd, kOutputFd), kOutputFd);  // inherited by the shell (no FD_CLOEXEC)
  ::close(fd);
  CutRun cut;
  cut.run = run_shell(line + " >&9", input);
  const off_t end = ::lseek(kOutputFd, 0, SEEK_CUR);  // the offset tmbs's writes reached
  EXPECT_GE(end, 0);
  cut.written.resize(static_cast<std::size_t>(std::max<off_t>(end, 0)));
  EXPECT_EQ(::pread(kOutputFd, cut.written.data(), cut.written.size(), 0),
            static_cast<ssize_t>(cut.written.size()));
  ::close(kOutputFd);
  return cut;
}

/// The largest count of rows or reports a message says were written (-1 for none): each run
/// of digits followed by " row written", " rows written", " report written" or " reports
/// written". (Scanned by hand: GCC 12's <regex> does not build warning-free under the
/// sanitizers.)
long long rows_claimed(const std::string& err) {
  long long most = -1;
  std::size_t i = 0;
  while (i < err.size()) {
    if (std::isdigit(static_cast<unsigned char>(err[i])) == 0) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < err.size() && std::isdigit(static_cast<unsigned char>(err[i])) != 0) {
      ++i;
    }
    const std::string_view rest = std::string_view(err).substr(i);
    for (const std::string_view words :
         {" row written", " rows written", " report written", " reports written"}) {
      if (rest.substr(0, words.size()) == words) {
        most = std::max(most, std::stoll(err.substr(start, i - start)));
        break;
      }
    }
  }
  return most;
}

struct Case {
  std::string name;   // the command, as its messages name it
  std::string line;   // after `tmbs `
  std::string input;  // standard input
};

// Every command that writes to standard output and is not a batch command (fuzz_batch injects
// the same failures into those): for N from 0 to just below the whole output, the run ends with
// status 2 and `tmbs <command>: cannot write the output: <reason>`, what reached the output is
// the start of the whole output, and no message counts more rows than the output has lines
// after its first (the header, or JSON's "["). Against the run on an output without a limit.
TEST(WriteFailure, WritesFailingAfterNBytesStopEveryCommand) {
  const std::string trajectory = write_file(
      "still.csv", "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.02,0,0,0,0,0,0\n");
  const std::vector<Case> cases = {
      {"simulate", "simulate -f csv", ""},  // stops below the base: a message counts reports
      {"simulate", "simulate -f csv --end-time 1 --interval 0.001", ""},
      {"simulate", "simulate -f text --end-time 0.2", ""},
      {"simulate", "simulate -f json --end-time 0.2", ""},
      {"hold", "hold -f csv", ""},
      {"hold", "hold -f text", ""},
      {"servo", "servo -f csv --step Z,0.1 --end-time 0.1", ""},
      {"servo", "servo -f json --sweep Z --points 3", ""},
      {"workspace", "workspace -f csv --stroke 140,180", ""},
      {"workspace", "workspace -f text --stroke 140,180 --max-speed 10 --force -4e4,4e4", ""},
      {"workspace", "workspace -f json --stroke 140,180 --slices --rays 16 --grid 5 --cells 4", ""},
      {"trajectory", "trajectory -f csv --input '" + trajectory + "'", ""},
      {"trajectory", "trajectory -f text --summary --input '" + trajectory + "'", ""},
      {"menu", "menu --no-pause", "1\n0.349,0,0\n0,0,0\n1\n0,0.1,0\n1,2,3\n6\n"},
  };
  int runs = 0;
  for (const Case& c : cases) {
    const RunResult whole = run_tmbs(c.line, c.input);
    ASSERT_NE(whole.status, 2) << c.line << ": " << whole.err;
    ASSERT_GT(whole.out.size(), 100U) << c.line;
    const std::size_t size = whole.out.size();
    std::set<std::size_t> limits = {0, 1, 10, 100, size / 3, size / 2, size - 1};
    for (std::size_t n = 1000; n < size; n *= 4) {
      limits.insert(n);
    }
    for (const std::size_t limit : limits) {
      if (limit >= size) {
        continue;
      }
      ++runs;
      const CutRun cut = run_cut("tmbs " + c.line, c.input, limit);
      const std::string what = c.line + " at " + std::to_string(limit) + " bytes";
      EXPECT_EQ(cut.run.status, 2) << what << ": " << cut.run.err;
      const std::string said = "tmbs " + c.name + ": cannot write the output: ";
      const std::size_t at = cut.run.err.find(said);
      ASSERT_NE(at, std::string::npos) << what << ": " << cut.run.err;
      EXPECT_TRUE(contains(cut.run.err.substr(at + said.size()), std::strerror(EPERM)))
          << what << ": " << cut.run.err;
      EXPECT_LE(cut.written.size(), limit) << what;
      EXPECT_EQ(whole.out.compare(0, cut.written.size(), cut.written), 0)
          << what << ": not the start of the whole output";
      const auto lines =
          static_cast<long long>(std::count(cut.written.begin(), cut.written.end(), '\n'));
      EXPECT_LE(rows_claimed(cut.run.err), std::max(lines - 1, 0LL)) << what << ": " << cut.run.err;
    }
  }
  EXPECT_GT(runs, 100);
  // The check of claimed rows can fail: the uncut run that stops below the base counts its
  // reports, and they are the lines after the header.
  const RunResult stopped = run_tmbs("simulate -f csv");
  EXPECT_EQ(rows_claimed(stopped.err),
            static_cast<long long>(std::count(stopped.out.begin(), stopped.out.end(), '\n')) - 1)
      << stopped.err;
}

}  // namespace
