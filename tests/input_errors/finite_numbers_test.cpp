// One finiteness rule for every command: a row is ok only when every number it writes is
// finite, and the exit status says when one is not. Generated cases put non-finite and huge
// values into every numeric option and input column of the commands, one position at a time.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

/// Values that are not numbers, not finite, or finite and so large that what is computed
/// from them overflows (1e160 squared, 1e308 times anything), or subnormal.
const std::vector<std::string> kBadValues = {"nan",   "inf",   "-inf",  "1e308",  "-1e308",
                                             "1e300", "1e200", "1e160", "-1e160", "4e-320"};

/// A command with its numeric positions: `base` holds one value per position, `text` the
/// command line with {} for each.
struct NumericCommand {
  std::string text;
  std::vector<std::string> base;
};

/// The command line with `value` at `position` and the base values elsewhere.
std::string with_value(const NumericCommand& command, std::size_t position,
                       const std::string& value) {
  std::string line = command.text;
  for (std::size_t k = 0; k < command.base.size(); ++k) {
    const std::size_t at = line.find("{}");
    line.replace(at, 2, k == position ? value : command.base[k]);
  }
  return line;
}

bool is_non_finite_number(const std::string& field) {
  double value = 0.0;
  const NumberParse parsed = parse_number(field, value);
  return parsed == NumberParse::kNonFinite || (parsed == NumberParse::kOk && !std::isfinite(value));
}

/// The rule, checked on one run: exit 0, 1 or 2 (2 with a message); in a table with a status
/// column every row marked ok holds finite numbers only, in one without (simulate, servo)
/// every row does; exit 0 only when every row is ok.
void expect_finite_rule(const std::string& line, const RunResult& run) {
  SCOPED_TRACE(line);
  ASSERT_TRUE(run.status == 0 || run.status == 1 || run.status == 2) << run.status << run.err;
  if (run.status == 2) {
    EXPECT_FALSE(run.err.empty());
    return;
  }
  const CsvTable table = parse_csv(run.out);
  std::size_t status = table.titles.size();
  for (std::size_t c = 0; c < table.titles.size(); ++c) {
    if (table.titles[c] == "status") {
      status = c;
    }
  }
  for (const std::vector<std::string>& row : table.rows) {
    // A row computed in full: ok, or unchecked (trajectory without limits).
    const bool ok =
        status == table.titles.size() || row.at(status) == "ok" || row.at(status) == "unchecked";
    if (run.status == 0 && status < table.titles.size()) {
      EXPECT_TRUE(ok) << "exit 0 with a failed row: " << row.at(status);
    }
    if (!ok) {
      continue;
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      EXPECT_FALSE(is_non_finite_number(row[c]))
          << table.titles[c] << " = " << row[c] << " in a row marked ok";
    }
  }
}

void check_every_position(const NumericCommand& command, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::size_t> pick(0, kBadValues.size() - 1);
  for (std::size_t position = 0; position < command.base.size(); ++position) {
    const std::string line = with_value(command, position, kBadValues[pick(random)]);
    expect_finite_rule(line, run_tmbs(line + " --format csv"));
  }
}

const std::vector<std::string> kPose = {"0.1", "0.05", "0.02", "1", "2", "3"};
const std::vector<std::string> kLengths = {"150", "152", "151", "149", "150", "153"};

std::vector<std::string> joined(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> all;
  for (const auto& part : parts) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

// Breaks when an option's non-finite or overflowing value reaches a row marked ok (the
// TableWriter's rule, or a command's own check, removed), or exits 0 with a failed row.
TEST(FiniteNumbers, EveryNumericOptionOfTheRowCommands) {
  const std::string pose = "{},{},{},{},{},{}";
  check_every_position({"lengths --pose " + pose, kPose}, 1);
  check_every_position({"jacobian --pose " + pose, kPose}, 2);
  check_every_position({"hold --pose " + pose, kPose}, 3);
  check_every_position(
      {"rates --pose " + pose + " --rates " + pose + "," + pose, joined({kPose, kPose, kPose})}, 4);
  check_every_position({"wrench --pose " + pose + " --forces " + pose,
                        joined({kPose, {"100", "200", "300", "400", "500", "600"}})},
                       5);
  check_every_position({"pose --lengths " + pose, kLengths}, 6);
}

// Breaks when the data sheet writes an overflowing speed, force or payload as a number
// (--force -1e308,1e308 gave -inf, inf and "payload inf lb"; --max-speed 10 at X = 1e200 a
// speed of inf), in a table or in the text sheet.
TEST(FiniteNumbers, EveryNumericOptionOfTheDataSheet) {
  check_every_position(
      {"workspace --pose {},{},{},{},{},{} --stroke {},{} --max-speed {} "
       "--force {},{}",
       joined({{"0", "0", "0", "0", "0", "0"}, {"130", "190"}, {"10"}, {"-5000", "5000"}})},
      7);
  for (const std::string options : {"--force -1e308,1e308", "--max-speed 10 --pose 0,0,0,1e200,0,0",
                                    "--force -1e308,1e308 --stroke 130,190"}) {
    for (const std::string format : {"csv", "text"}) {
      const RunResult run = run_tmbs("workspace " + options + " --format " + format);
      SCOPED_TRACE(options + " " + format);
      EXPECT_NE(run.status, 0) << run.out;
      EXPECT_EQ(run.out.find("inf"), std::string::npos) << run.out;
      EXPECT_FALSE(run.err.empty());
    }
  }
}

/// A motion of five rows with the exact rate columns, the bad value in row 3.
std::string exact_motion(std::size_t column, const std::string& value) {
  const std::vector<std::string> names = {"T",   "EUx", "EUy", "EUz", "X",  "Y",  "Z",
                                          "WX",  "WY",  "WZ",  "VX",  "VY", "VZ", "WDX",
                                          "WDY", "WDZ", "AX",  "AY",  "AZ"};
  std::string text = fmt::format("{}\n", fmt::join(names, ","));
  for (int row = 0; row < 5; ++row) {
    std::vector<std::string> fields;
    for (std::size_t c = 0; c < names.size(); ++c) {
      fields.push_back(c == 0 ? fmt::format("{}", 0.01 * row)
                              : fmt::format("{}", 0.001 * static_cast<double>(c)));
    }
    if (row == 2) {
      fields[column] = value;
    }
    text += fmt::format("{}\n", fmt::join(fields, ","));
  }
  return text;
}

// Breaks when trajectory marks ok a row whose exact rates overflow in its accelerations,
// forces or powers (WX = 1e160 gave "LDD1": null, "status": "ok", exit 0), or names no
// quantity for it.
TEST(FiniteNumbers, EveryInputColumnOfTrajectory) {
  std::mt19937 random(8);
  std::uniform_int_distribution<std::size_t> pick(0, kBadValues.size() - 1);
  for (std::size_t column = 0; column < 19; ++column) {
    for (const std::string& value : {kBadValues[pick(random)], std::string("1e160")}) {
      const std::string input = write_file("exact.csv", exact_motion(column, value));
      const std::string line = "trajectory --input '" + input + "'";
      expect_finite_rule(line + " col " + std::to_string(column) + "=" + value,
                         run_tmbs(line + " --format csv"));
    }
  }
  const std::string input = write_file("exact_wx.csv", exact_motion(7, "1e160"));
  const RunResult run = run_tmbs("trajectory --input '" + input + "' --format json");
  EXPECT_EQ(run.status, 1) << run.err;
  const nlohmann::json rows = nlohmann::json::parse(run.out);
  const std::string status = rows.at(2).at("status");
  EXPECT_NE(status, "ok");
  EXPECT_NE(status.find("not a finite number"), std::string::npos) << status;
  EXPECT_EQ(rows.at(1).at("status"), "unchecked");  // no limits were given
}

// Breaks when simulate or servo write a non-finite number in a row (their tables have no
// status: every row must be finite), or accept a non-finite option.
TEST(FiniteNumbers, EveryNumericOptionOfTheRuns) {
  const std::string six = "{},{},{},{},{},{}";
  check_every_position({"simulate --end-time 0.02 --interval 0.01 --pose " + six + " --rates " +
                            six + " --forces " + six,
                        joined({{"0", "0", "0", "0", "0", "0"},
                                {"0", "0", "0", "0", "0", "0"},
                                {"-3000", "-3000", "-3000", "-3000", "-3000", "-3000"}})},
                       9);
  check_every_position({"servo --end-time 0.02 --interval 0.01 --step Z,{} --frequency {} "
                        "--damping {} --force {},{}",
                        {"1", "5", "0.7", "-1e5", "1e5"}},
                       10);
}

}  // namespace
}  // namespace tmbs::cli::testing
