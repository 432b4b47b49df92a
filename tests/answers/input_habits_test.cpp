// The habits of a shell user: piped input read without --input, column names in any case
// with a did-you-mean for one that does not exist, and completions that offer the values of
// the options taking a fixed set.

// GCC 12 warns falsely (-Wrestrict) in std::string's operator+ of a literal and a temporary
// when it inlines it here; the warning is off for this file (before <string> is included).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "answers_support.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr std::uint64_t kSeed = 20260103;

TEST(PipedInput, IsReadWhenInputIsAbsent) {
  const auto poses = generated_poses(5, kSeed);
  const std::string csv = poses_csv(poses);
  const std::string path = write_file("piped_poses.csv", csv);
  const RunResult named = run_tmbs("lengths -f csv -i " + path);
  ASSERT_EQ(named.status, 0) << named.err;
  const RunResult piped = run_shell("{tmbs} lengths -f csv < '" + path + "'");
  EXPECT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(piped.out, named.out);
  EXPECT_EQ(parse_csv(piped.out).rows.size(), poses.size());
  // Through a pipe from another command, and for the commands of a motion.
  const RunResult chained =
      run_shell("{tmbs} lengths -f csv < '" + path + "' | {tmbs} pose -f csv --columns EUx,X");
  EXPECT_EQ(chained.status, 0) << chained.err;
  EXPECT_TRUE(close(parse_csv(chained.out).number(2, "X"), poses[2][3], 1e-9));
  const Motion motion = generated_motion(10, kSeed);
  const std::string motion_path = write_file("piped_motion.csv", motion_csv(motion));
  const RunResult trajectory = run_shell("{tmbs} trajectory -f csv < '" + motion_path + "'");
  EXPECT_EQ(trajectory.status, 0) << trajectory.err;
  EXPECT_EQ(trajectory.out, run_tmbs("trajectory -f csv -i " + motion_path).out);
  // An option given: standard input is not read.
  const RunResult option = run_shell("{tmbs} lengths -f csv --pose 0,0,0,0,0,0 < '" + path + "'");
  EXPECT_EQ(parse_csv(option.out).rows.size(), 1u);
  // Empty standard input: the old message, with the reason.
  const RunResult empty = run_tmbs("lengths");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("give --pose or --input FILE (standard input is empty)"),
            std::string::npos)
      << empty.err;
}

/// `name` with each letter's case flipped at random.
std::string scrambled(const std::string& name, std::mt19937_64& generator) {
  std::string out = name;
  for (char& c : out) {
    if ((generator() & 1U) != 0) {
      c = static_cast<char>(std::isupper(static_cast<unsigned char>(c))
                                ? std::tolower(static_cast<unsigned char>(c))
                                : std::toupper(static_cast<unsigned char>(c)));
    }
  }
  return out;
}

TEST(ColumnNames, MatchInAnyCase) {
  std::mt19937_64 generator(kSeed);
  const auto poses = generated_poses(4, kSeed + 1);
  const RunResult base = run_tmbs("lengths -f csv -i -", poses_csv(poses));
  const Motion motion = generated_motion(8, kSeed + 1);
  const RunResult motion_base = run_tmbs("trajectory -f csv -i -", motion_csv(motion));
  for (int round = 0; round < 4; ++round) {
    std::string titles;
    for (const std::string name : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      titles += (titles.empty() ? "" : ",") + scrambled(name, generator);
    }
    const RunResult result = run_tmbs("lengths -f csv -i -", poses_csv(poses, titles));
    EXPECT_EQ(result.status, 0) << titles << ": " << result.err;
    expect_same_table(parse_csv(base.out), parse_csv(result.out), titles);
    std::array<std::string, 7> header;
    std::size_t k = 0;
    for (const std::string name : {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      header[k++] = scrambled(name, generator) + (name == "T" ? " [s]" : "");
    }
    const RunResult moved = run_tmbs("trajectory -f csv -i -", motion_csv(motion, header));
    EXPECT_EQ(moved.status, 0) << moved.err;
    expect_same_table(parse_csv(motion_base.out), parse_csv(moved.out), "trajectory");
    const RunResult servo = run_tmbs("servo -f csv --end-time 0.05 --interval 0.05 --command " +
                                     write_file("case.csv", motion_csv(motion, header)));
    EXPECT_EQ(servo.status, 0) << servo.err;
  }
  // A name in lower case: eux for EUx.
  const RunResult lower = run_tmbs("lengths -f csv -i -", "eux,euy,euz,x,y,z\n0.349,0,0,0,0,0\n");
  EXPECT_EQ(lower.status, 0) << lower.err;
  EXPECT_EQ(parse_csv(lower.out).text(0, "status"), "ok");
}

TEST(ColumnNames, AMissingColumnGetsTheNearestNameInTheHeader) {
  const struct {
    std::string command;
    std::string header;
    std::string message;
  } cases[] = {
      {"lengths -i -", "EUq,EUy,EUz,X,Y,Z", "the header has \"EUq\": did you mean EUx?"},
      {"lengths -i -", "EUx,EUy,EZz,X,Y,Z", "the header has \"EZz\": did you mean EUz?"},
      {"pose -i -", "L1,L2,L3,L4,L5,K6", "the header has \"K6\": did you mean L6?"},
      {"trajectory -i -", "T,EUx,EUy,EUz,X,Y,Zz", "the header has \"Zz\": did you mean Z?"},
      {"trajectory -i -", "Time,EUx,EUy,EUz,X,Y,Z", "no column T"},
  };
  for (const auto& test : cases) {
    const RunResult result = run_tmbs(
        test.command, test.header + "\n1,2,3,4,5,6" + (test.command[0] == 't' ? ",7\n" : "\n"));
    EXPECT_EQ(result.status, 2) << test.header;
    EXPECT_NE(result.err.find(test.message), std::string::npos) << result.err;
  }
  const RunResult servo =
      run_tmbs("servo --command " + write_file("near.csv", "T,EUx,EUy,EUw,X,Y,Z\n0,0,0,0,0,0,0\n"));
  EXPECT_NE(servo.err.find("did you mean EUz?"), std::string::npos) << servo.err;
  // Far from every name: no guess.
  const RunResult far = run_tmbs("lengths -i -", "EUx,EUy,EUz,X,Y,Height\n0,0,0,0,0,0\n");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

/// What bash completion offers for the words of a command line (the last one being typed;
/// "tmbs" stands for the built executable).
std::string bash_completions(const std::string& words) {
  std::string line = words;
  line.replace(0, 4, std::string("'") + TMBS_EXECUTABLE + "'");
  const std::string script = write_file(
      "complete.sh", "source '" + std::string(TMBS_SOURCE_DIR) + "/completions/tmbs.bash'\n" +
                         "COMP_WORDS=(" + line + ")\nCOMP_CWORD=$((${#COMP_WORDS[@]} - 1))\n" +
                         "_tmbs\necho \"${COMPREPLY[*]}\"\n");
  return run_shell("bash '" + script + "'").out;
}

TEST(Completions, OfferTheValuesOfOptionsThatTakeAFixedSet) {
  EXPECT_EQ(bash_completions("tmbs servo --actuator ''"), "ideal lag hydraulic\n");
  EXPECT_EQ(bash_completions("tmbs servo --actuator h"), "hydraulic\n");
  EXPECT_EQ(bash_completions("tmbs servo --control ''"), "decoupled decentralized\n");
  EXPECT_EQ(bash_completions("tmbs servo --feedforward ''"), "motion weight\n");
  EXPECT_EQ(bash_completions("tmbs lengths --format ''"), "auto text csv json\n");
  EXPECT_EQ(bash_completions("tmbs simulate --integrator ''"), "dopri5 rk4\n");
  EXPECT_EQ(bash_completions("tmbs pose --solver ''"), "fast faithful\n");
  EXPECT_EQ(bash_completions("tmbs servo --sweep ''"), "EUx EUy EUz X Y Z\n");
  // Options are still offered where an option goes, --degrees among them.
  EXPECT_NE(bash_completions("tmbs lengths --de").find("--degrees"), std::string::npos);
  // The zsh script offers the same values.
  const std::string zsh = read_file(std::string(TMBS_SOURCE_DIR) + "/completions/_tmbs");
  for (const char* line :
       {"--actuator) compadd ideal lag hydraulic", "--control) compadd decoupled decentralized",
        "--integrator) compadd dopri5 rk4", "--solver) compadd fast faithful"}) {
    EXPECT_NE(zsh.find(line), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
