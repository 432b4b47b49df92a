// tmbs pose against outputs stored before its row policy sent rows far from the previous one
// straight to the cold solve (tests/commands/data/pose_rows/README.md): seeded scattered rows,
// a random walk, a 1 kHz trajectory, --cold, --solver faithful, JSON and refused lengths. Such a
// row used to try the warm start first, fail its continuity test and be solved again from the
// initial guess ("restarted", with the updates of both solves); now it is solved from the
// initial guess only ("cold"). Its pose, residual, certificate, branch and status are those of
// the same cold solve, so every cell must be the same bytes as stored but `start` (restarted
// may read cold) and, on those rows only, `iterations` (fewer: the warm solve's are not made).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

const std::string kData = std::string(TMBS_SOURCE_DIR) + "/tests/commands/data/pose_rows/";

/// How the rows' starts moved from the stored output to today's.
struct StartChanges {
  std::size_t rows = 0;
  std::size_t now_cold = 0;  // restarted before, cold now
};

/// One row's start and iterations (as written: a count, or nan on a row the input refused)
/// against the stored ones: the same, or restarted -> cold with fewer iterations (at least one:
/// a converged row made an update).
void expect_start_and_iterations(const std::string& stored_start, const std::string& start,
                                 const std::string& stored_iterations,
                                 const std::string& iterations, const std::string& where,
                                 StartChanges& changes) {
  ++changes.rows;
  if (start == stored_start) {
    EXPECT_EQ(iterations, stored_iterations) << where;
    return;
  }
  EXPECT_EQ(stored_start, "restarted") << where << ": start " << start;
  EXPECT_EQ(start, "cold") << where << ": stored start " << stored_start;
  EXPECT_LT(std::stoll(iterations), std::stoll(stored_iterations)) << where;
  EXPECT_GE(std::stoll(iterations), 1) << where;
  ++changes.now_cold;
}

/// `tmbs pose --input <lengths> -f csv <options>` against the stored CSV.
StartChanges compare_csv(const std::string& lengths, const std::string& options,
                         const std::string& stored_name) {
  const RunResult run = run_tmbs("pose -f csv --input " + kData + lengths + " " + options);
  const std::string stored_text = read_file(kData + stored_name);
  EXPECT_FALSE(stored_text.empty()) << stored_name;
  const CsvTable stored = parse_csv(stored_text);
  const CsvTable table = parse_csv(run.out);
  EXPECT_EQ(table.titles, stored.titles);
  EXPECT_EQ(table.rows.size(), stored.rows.size()) << run.err;
  StartChanges changes;
  const std::size_t start = stored.column("start");
  const std::size_t iterations = stored.column("iterations");
  for (std::size_t row = 0; row < std::min(table.rows.size(), stored.rows.size()); ++row) {
    const std::string where = stored_name + " row " + std::to_string(row);
    const auto& now = table.rows[row];
    const auto& was = stored.rows[row];
    if (now.size() != was.size()) {
      ADD_FAILURE() << where << ": " << now.size() << " fields, stored " << was.size();
      continue;
    }
    for (std::size_t k = 0; k < was.size(); ++k) {
      if (k != start && k != iterations) {
        EXPECT_EQ(now[k], was[k]) << where << " " << stored.titles[k];
      }
    }
    expect_start_and_iterations(was[start], now[start], was[iterations], now[iterations], where,
                                changes);
  }
  return changes;
}

/// A JSON value as the CSV writes it: a string's text, else the value (null on a row the input
/// refused).
std::string json_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

/// The same for `-f json`: every key's value equal (numbers as the exact doubles they print).
StartChanges compare_json(const std::string& lengths, const std::string& options,
                          const std::string& stored_name) {
  const RunResult run = run_tmbs("pose -f json --input " + kData + lengths + " " + options);
  const nlohmann::json stored = nlohmann::json::parse(read_file(kData + stored_name));
  const nlohmann::json now = nlohmann::json::parse(run.out);
  EXPECT_EQ(now.size(), stored.size()) << run.err;
  StartChanges changes;
  for (std::size_t row = 0; row < std::min(now.size(), stored.size()); ++row) {
    const std::string where = stored_name + " row " + std::to_string(row);
    const nlohmann::json& was = stored[row];
    const nlohmann::json& is = now[row];
    if (is.size() != was.size()) {
      ADD_FAILURE() << where << ": " << is.size() << " keys, stored " << was.size();
      continue;
    }
    for (const auto& [key, value] : was.items()) {
      if (key != "start" && key != "iterations") {
        EXPECT_EQ(is.at(key), value) << where << " " << key;
      }
    }
    expect_start_and_iterations(json_text(was.at("start")), json_text(is.at("start")),
                                was.at("iterations").dump(), is.at("iterations").dump(), where,
                                changes);
  }
  return changes;
}

TEST(PoseRowsStored, ScatteredRowsGoStraightToTheColdSolveWithTheSamePoses) {
  for (const bool faithful : {false, true}) {
    const StartChanges changes =
        compare_csv("scattered.lengths.csv", faithful ? "--solver faithful" : "",
                    faithful ? "scattered.faithful.pose.csv" : "scattered.pose.csv");
    EXPECT_EQ(changes.rows, 303U);
    // Random poses within +-0.35 rad and +-30 in: most pairs of rows differ by more than the
    // 21 to 24 in beyond which no warm start can be proven (the stored output restarted all).
    EXPECT_GT(changes.now_cold, 250U);
  }
  const StartChanges json =
      compare_json("scattered.lengths.csv", "--solver faithful", "scattered.faithful.pose.json");
  EXPECT_GT(json.now_cold, 250U);
}

TEST(PoseRowsStored, ColdRowsAreUnchanged) {
  EXPECT_EQ(compare_csv("scattered.lengths.csv", "--cold", "scattered.cold.pose.csv").now_cold, 0U);
}

TEST(PoseRowsStored, NearbyRowsAndTrajectoriesAreUnchanged) {
  // Steps of at most 0.01 rad and 1 in change the lengths by far less than the bound: every
  // row still tries its warm start (warm where proven, else restarted).
  EXPECT_EQ(compare_csv("steps.lengths.csv", "", "steps.pose.csv").now_cold, 0U);
  EXPECT_EQ(
      compare_csv("steps.lengths.csv", "--solver faithful", "steps.faithful.pose.csv").now_cold,
      0U);
  EXPECT_EQ(compare_csv("trajectory.lengths.csv", "", "trajectory.pose.csv").now_cold, 0U);
  EXPECT_EQ(compare_json("trajectory.lengths.csv", "", "trajectory.pose.json").now_cold, 0U);
}

}  // namespace
}  // namespace tmbs::cli::testing
