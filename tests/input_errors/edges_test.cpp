// The built tmbs at numerical edges and on huge input: singular, unreachable, mirrored and
// absurd poses and lengths through the batch commands and the menu, a 100 MB line with no
// newline, a CSV of 200,000 rows streamed in bounded memory, a configuration file of 10 MB.
// The messages and exit statuses checked here are those README "Bad input" lists.
#include <sys/resource.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>

#include "cli_support.hpp"
#include "singular_screen.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TMBS_EDGES_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TMBS_EDGES_SANITIZED 1
#endif
#endif

namespace tmbs::cli::testing {
namespace {

/// The largest resident set of any finished child process of this test so far [MiB].
double peak_child_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

bool sanitized() {
#ifdef TMBS_EDGES_SANITIZED
  return true;  // ASan's shadow memory and quarantine make RSS no measure of the program
#else
  return false;
#endif
}

// --- batch commands at numerical edges --------------------------------------------------------

TEST(EdgesCli, PoseOfUnreachableLengthsSaysSoWithStatus1) {
  // Lengths the joints allow but no pose reaches iterate to the limit; lengths whose
  // differences break a triangle inequality of the joints are refused before iterating.
  const std::pair<std::string, std::string> cases[] = {
      {"10,10,10,10,10,10", "tmbs pose: no pose: did not converge after 100 iterations\n"},
      {"100,300,100,300,100,300",
       "tmbs pose: no pose: L2 - L3 = 200 in exceeds 181.502 in, the distance its joints allow\n"}};
  for (const auto& [lengths, message] : cases) {
    const RunResult r = run_tmbs("pose --lengths " + lengths + " -f csv");
    EXPECT_EQ(r.status, 1) << lengths;
    EXPECT_EQ(r.err, message) << lengths;
    const CsvTable table = parse_csv(r.out);
    ASSERT_EQ(table.rows.size(), 1U);
    EXPECT_EQ(table.text(0, "converged"), "false");
  }
}

TEST(EdgesCli, PoseOfTheMirrorSolutionIsRefusedAsBelowTheBase) {
  // The neutral lengths from a guess below the base converge to the neutral pose mirrored
  // across the base plane (VERT = -HGT).
  const RunResult r = run_tmbs(
      "pose --lengths 160.0033,160.0033,160.0033,160.0033,160.0033,160.0033 "
      "--initial-guess 0,0,0,0,0,-250 -f csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "tmbs pose: no pose: the solution has the platform at or below the base plane\n");
  const CsvTable table = parse_csv(r.out);
  ASSERT_EQ(table.rows.size(), 1U);
  // A refused row carries no pose: the mirror is not a TMBS pose and must not be read as one.
  EXPECT_TRUE(std::isnan(table.number(0, "Z")));
}

TEST(EdgesCli, PoseFromAGimbalLockedGuessReportsTheSingularT) {
  const RunResult r = run_tmbs(
      "pose --lengths 160,160,160,160,160,160 --initial-guess 0,1.5707963267948966,0,0,0,0 "
      "-f csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "tmbs pose: no pose: singular matrix after 0 iterations\n");
}

TEST(EdgesCli, JacobianAtTheSingularityGivesTheConditionNumberAndNoInverse) {
  const RunResult r = run_tmbs("jacobian --pose 0,0,1.5707963267948966,0,0,0 -f csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("tmbs jacobian: S is singular (condition number ", 0), 0U) << r.err;
  EXPECT_NE(r.err.find("): no S^-1 or D\n"), std::string::npos) << r.err;
  const CsvTable table = parse_csv(r.out);
  ASSERT_EQ(table.rows.size(), 1U);
  // Refused only beyond the documented threshold: rcond < 1e-12 means cond_2 > 1e12 / 6.
  EXPECT_GT(table.number(0, "cond_S"), 1e12 / 6.0);
  EXPECT_TRUE(std::isnan(table.number(0, "Sinv11")));
  EXPECT_TRUE(std::isnan(table.number(0, "D66")));
}

TEST(EdgesCli, OverflowingPosesAreRefusedNotPrintedAsNumbers) {
  RunResult r = run_tmbs("lengths --pose 0,0,0,1e308,0,0 -f csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "tmbs lengths: the lengths are not finite numbers\n");
  r = run_tmbs("jacobian --pose 0,0,0,0,0,1e200 -f csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "tmbs jacobian: the lengths are not finite numbers: no S, S^-1 or D\n");
}

TEST(EdgesCli, NegativeZeroAndDenormalsAreOrdinaryNumbers) {
  const RunResult zero = run_tmbs("lengths --pose 0,0,0,0,0,0 -f csv");
  const RunResult tiny = run_tmbs("lengths --pose -0,4.9e-324,-4.9e-324,-0,0,5e-324 -f csv");
  EXPECT_EQ(tiny.status, 0);
  EXPECT_EQ(tiny.err, "");
  const CsvTable a = parse_csv(zero.out);
  const CsvTable b = parse_csv(tiny.out);
  ASSERT_EQ(b.rows.size(), 1U);
  for (const std::string name : {"L1", "L2", "L3", "L4", "L5", "L6"}) {
    EXPECT_EQ(a.number(0, name), b.number(0, name)) << name;  // bitwise: see edge_numerics
  }
}

TEST(EdgesCli, SimulateFromBeyondTheEulerLimitStopsAtOnceSayingWhy) {
  // 1.75 rad = 100.3 deg: past the Euler-rate singularity at 90 deg, outside the model.
  const RunResult r = run_tmbs("simulate --pose 0,1.75,0,0,0,0 --end-time 0.1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "tmbs simulate: stopped at t = 0 s: |EUy| reached the limit of 89.9 deg (the "
            "Euler-rate singularity is at 90 deg); the initial state is outside the model\n");
  EXPECT_EQ(parse_csv(r.out).rows.size(), 0U);  // only the header: no state outside the model
}

// --- the menu at numerical edges ----------------------------------------------------------------

TEST(EdgesCli, MenuAtTheSingularityAndWithAnOverflowingPose) {
  RunResult r = run_tmbs("menu --no-pause", "4\n0,0,1.5707963267948966\n0,0,0\n6\n");
  EXPECT_EQ(r.status, 0);
  tmbs::testing::expect_singular_s_screen(r.out);
  EXPECT_EQ(r.out.find("S INVERSE MATRIX"), std::string::npos);
  r = run_tmbs("menu --no-pause", "1\n0,0,0\n1e308,0,0\n6\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("THE NUMBERS OVERFLOW AT THIS INPUT"), std::string::npos);
  EXPECT_EQ(r.out.find("Infinity"), std::string::npos);
}

// --- resource bounds
// ------------------------------------------------------------------------------

TEST(EdgesCli, AHundredMegabyteLineWithoutANewlineEndsTheMenuAtTheCap) {
  const RunResult r =
      run_shell("head -c 100000000 /dev/zero | tr '\\0' 7 | {tmbs} menu --no-pause");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tmbs: line 1: line longer than 1048576 characters\n");
  if (!sanitized()) {
    // The 1 MiB cap, not the 100 MB line: a few MiB of code and buffers.
    EXPECT_LT(peak_child_rss_mib(), 32.0);
  }
}

TEST(EdgesCli, AHugeCsvRecordIsAnErrorNamingTheLine) {
  const RunResult r = run_shell(
      "{ echo EUx,EUy,EUz,X,Y,Z; head -c 5000000 /dev/zero | tr '\\0' 1; echo; } | "
      "{tmbs} lengths --input - -f csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 2 is longer than 1048576 bytes"), std::string::npos) << r.err;
}

TEST(EdgesCli, TwoHundredThousandRowsStreamInBoundedMemory) {
  constexpr int kRows = 200000;
  const std::string path = scratch_dir() + "/edge-rows.csv";
  {
    std::ofstream file(path, std::ios::binary);
    // A 100-byte pass-through column makes the input 25 MB and the output larger still.
    const std::string note(100, 'n');
    file << "EUx,EUy,EUz,X,Y,Z,note\n";
    for (int k = 0; k < kRows; ++k) {
      file << "0.01,0,0,0,0," << (k % 1000) * 1e-3 << ',' << note << '\n';
    }
  }
  const RunResult r = run_shell("{tmbs} lengths --input '" + path + "' -f csv | wc -l | tr -d ' '");
  std::remove(path.c_str());
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, std::to_string(kRows + 1) + "\n");  // every row and the header
  if (!sanitized()) {
    // Far below the 25 MB of input and the output: rows are streamed, not held.
    EXPECT_LT(peak_child_rss_mib(), 20.0);
  }
}

TEST(EdgesCli, ATenMegabyteConfigurationFileIsRefusedWithStatus2) {
  const std::string path = scratch_dir() + "/edge-big.toml";
  {
    std::ofstream file(path, std::ios::binary);
    const std::string comment = "# " + std::string(1022, 'x') + "\n";
    for (int k = 0; k < 10 * 1024; ++k) {
      file << comment;
    }
  }
  const RunResult r = run_tmbs("lengths --pose 0,0,0,0,0,0 --config '" + path + "'");
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is larger than 1048576 bytes"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace tmbs::cli::testing
