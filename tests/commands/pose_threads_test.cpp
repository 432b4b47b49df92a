// tmbs pose on several threads (rows solved a block at a time, in chains, the block before
// written meanwhile) against `--threads 1` (every row after the one before, on one thread):
// the same bytes on standard output and standard error and the same exit status, over inputs
// of several blocks that mix every kind of row (scattered, walks, refused lengths, lengths with
// no pose, rows failed upstream, a passed-through column), in every format and solve mode, from
// a file and from a pipe, with unreadable input after several blocks and with a full disk.

#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "random_poses.hpp"
#include "run_tmbs.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::testing {
namespace {

/// Rows of `id,L1..L6,status`: runs of random walks (10 to 400 rows, steps of 0.01 rad and
/// 1 in) from random poses, and among them a negative length, lengths with no pose, a NaN
/// (failed upstream) and a row whose status says it failed upstream. More than three blocks
/// of kRowsAheadBlock (1024) rows.
std::string mixed_rows(std::size_t count) {
  const Geometry geometry = tmbs_geometry();
  std::mt19937_64 generator(test_seed());
  std::uniform_int_distribution<int> run(1, 400);
  std::uniform_int_distribution<int> kind(0, 60);
  std::string csv = "id,L1,L2,L3,L4,L5,L6,status\n";
  std::size_t row = 0;
  while (row < count) {
    Pose pose = random_poses(1, generator())[0];
    for (int k = run(generator) < 40 ? 1 : run(generator); k > 0 && row < count; --k, ++row) {
      Vector6d length = actuator_lengths(geometry, pose);
      std::string status = "ok";
      switch (kind(generator)) {
        case 0:
          length(2) = -5.0;
          break;
        case 1:
          length.setConstant(1000.0);
          break;
        case 2:
          status = "\"no pose: upstream\"";
          break;
        default:
          break;
      }
      csv += fmt::format("r{},{},{},{},{},{},{},{}\n", row, length(0), length(1), length(2),
                         length(3), length(4), length(5), status);
      pose.euler += random_vector<3>(generator, 0.01);
      pose.offset += random_vector<3>(generator, 1.0);
    }
  }
  return csv;
}

/// `tmbs pose <arguments>` with each thread count against --threads 1.
void expect_same_runs(const std::string& arguments, const std::string& input,
                      const std::string& what,
                      const std::vector<int>& thread_counts = {0, 2, 3, 64}) {
  const RunResult one = run_tmbs("pose --threads 1 " + arguments, input);
  EXPECT_FALSE(one.out.empty()) << what << one.err;
  for (const int threads : thread_counts) {  // 64: a chain of 16 rows a thread
    const RunResult run = run_tmbs(fmt::format("pose --threads {} {}", threads, arguments), input);
    EXPECT_EQ(run.status, one.status) << what << ", threads " << threads;
    EXPECT_TRUE(run.out == one.out)
        << what << ", threads " << threads << ": standard output differs";
    EXPECT_EQ(run.err, one.err) << what << ", threads " << threads;
  }
}

TEST(PoseThreads, EveryFormatAndModeWritesTheOneThreadBytes) {
  const std::string path = write_file("mixed.csv", mixed_rows(3500));
  for (const std::string options : {"", "--cold", "--solver faithful", "--degrees"}) {
    expect_same_runs("-f csv --input " + path + " " + options, "", "csv " + options);
  }
  expect_same_runs("-f json --input " + path, "", "json");
  expect_same_runs("-f text --input " + path, "", "text");
  // From a pipe, the status column left out (no row failed upstream then).
  expect_same_runs("-f csv --input - --columns L1,EUx,Z,start,branch,status", mixed_rows(2500),
                   "standard input");
}

TEST(PoseThreads, BlocksEndingWithTheInputWriteTheOneThreadBytes) {
  // No rows, a block short of full, exactly one and two full blocks (the last read finds the
  // end at once), and one row more.
  const std::string rows = mixed_rows(2049);
  for (const std::size_t count : {0UL, 1000UL, 1024UL, 2048UL, 2049UL}) {
    std::size_t end = 0;
    for (std::size_t line = 0; line <= count; ++line) {
      end = rows.find('\n', end) + 1;
    }
    const std::string path = write_file(fmt::format("blocks_{}.csv", count), rows.substr(0, end));
    if (count == 0) {
      const RunResult one = run_tmbs("pose --threads 1 -f csv --input " + path);
      const RunResult two = run_tmbs("pose --threads 2 -f csv --input " + path);
      EXPECT_EQ(two.status, one.status);
      EXPECT_EQ(two.out, one.out);
      EXPECT_EQ(two.err, one.err);
      continue;
    }
    expect_same_runs("-f csv --input " + path, "", fmt::format("{} rows", count), {2});
  }
}

TEST(PoseThreads, LongPassedThroughFieldsEndABlockEarly) {
  // A block holds at most 4 MiB of passed-through text: 1200 rows, every 150th with a note of
  // 700 KB (a block ends after the sixth), written as on one thread.
  const std::string rows = mixed_rows(1200);
  std::string csv = "note," + rows.substr(0, rows.find('\n') + 1);
  std::size_t start = rows.find('\n') + 1;  // past the header
  for (std::size_t row = 0; start < rows.size(); ++row) {
    const std::size_t end = rows.find('\n', start) + 1;
    csv += (row % 150 == 0 ? std::string(700000, 'n') : std::string("short")) + "," +
           rows.substr(start, end - start);
    start = end;
  }
  const std::string path = write_file("long_notes.csv", csv);
  expect_same_runs("-f csv --input " + path, "", "long notes", {2});
}

TEST(PoseThreads, TheRowsCountAsOnOneThread) {
  // A run with failed rows says how many and where the first was: the same on every count.
  const std::string path = write_file("mixed_count.csv", mixed_rows(2200));
  const RunResult one = run_tmbs("pose --threads 1 -f csv --input " + path);
  EXPECT_EQ(one.status, 1);
  EXPECT_NE(one.err.find(" of 2200 rows failed (the first on line "), std::string::npos) << one.err;
  expect_same_runs("-f csv --input " + path, "", "counted");
}

TEST(PoseThreads, UnreadableInputAfterSeveralBlocksStopsAsOnOneThread) {
  // A row with a field too many on line 3001: the 2999 rows before it written, then the
  // message, whichever block the line falls in.
  std::string csv = mixed_rows(3200);
  std::size_t line_start = 0;
  for (int line = 1; line < 3001; ++line) {
    line_start = csv.find('\n', line_start) + 1;
  }
  csv.insert(csv.find('\n', line_start), ",7");
  const std::string path = write_file("unreadable.csv", csv);
  const RunResult one = run_tmbs("pose --threads 1 -f csv --input " + path);
  EXPECT_EQ(one.status, 2);
  EXPECT_NE(one.err.find("line 3001: 9 fields, but the header has 8 columns (2999 rows written"),
            std::string::npos)
      << one.err;
  expect_same_runs("-f csv --input " + path, "", "unreadable line 3001");
}

TEST(PoseThreads, AFullDiskStopsTheRunAsOnOneThread) {
  const std::string path = write_file("full.csv", mixed_rows(3000));
  const RunResult one = run_tmbs("pose --threads 1 -f csv --input " + path + " > /dev/full");
  EXPECT_EQ(one.status, 2);
  EXPECT_NE(one.err.find("cannot write the output"), std::string::npos) << one.err;
  for (const int threads : {2, 3}) {
    const RunResult run =
        run_tmbs(fmt::format("pose --threads {} -f csv --input {} > /dev/full", threads, path));
    EXPECT_EQ(run.status, one.status) << threads;
    EXPECT_EQ(run.err, one.err) << threads;
  }
}

}  // namespace
}  // namespace tmbs::testing
