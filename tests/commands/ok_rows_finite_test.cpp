// The property that no row marked ok holds a non-finite number, over random input to every
// command. Each runs the built executable through the shell (shell_support.hpp).

#include "shell_support.hpp"

namespace {

using namespace shell;

std::string fmt_pose(double eux, double euy, double euz, double x, double y, double z) {
  std::string text = " --pose ";
  for (const double value : {eux, euy, euz, x, y, z}) {
    text += std::to_string(value) + ",";
  }
  text.pop_back();
  return text;
}

// ---------------------------------------------------------------------------------------------
// Property: no command writes inf, nan or null in a row marked ok, over random input.

TEST(OkRowsFinite, NoOkRowHasANonFiniteNumber) {
  std::string poses = "EUx,EUy,EUz,X,Y,Z,Q1,Q2,Q3,Q4,Q5,Q6,WX,WY,WZ,VX,VY,VZ\n";
  unsigned state = 12345U;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state;
  };
  // Magnitudes from 1e-300 to 1e300, signs and zeros: the edges where products overflow.
  const auto value = [&next]() -> std::string {
    const unsigned r = next();
    if (r % 7U == 0U) {
      return "0";
    }
    const int exponent = static_cast<int>(next() % 601U) - 300;
    std::string text = r % 2U == 0U ? "-1.5e" : "1.5e";
    text += std::to_string(exponent);
    return text;
  };
  for (int row = 0; row < 300; ++row) {
    for (int i = 0; i < 18; ++i) {
      if (i > 0) {
        poses += ',';
      }
      poses += value();
    }
    poses += "\n";
  }
  const std::string path = write_file("random.csv", poses);
  for (const char* command : {"lengths", "wrench", "wrench --weight", "rates", "jacobian"}) {
    const RunResult run = run_tmbs(command + std::string(" -f csv --input '") + path + "'");
    EXPECT_NE(run.status, 2) << command << ": " << run.err;
    expect_ok_rows_finite(run.out, command);
    // JSON writes a non-finite number as null.
    const RunResult json = run_tmbs(command + std::string(" -f json --input '") + path + "'");
    ASSERT_TRUE(nlohmann::json::accept(json.out)) << command;
    for (const auto& row : nlohmann::json::parse(json.out)) {
      if (row.value("status", std::string()) != "ok") {
        continue;
      }
      for (const auto& [key, field] : row.items()) {
        EXPECT_FALSE(field.is_null()) << command << ": ok row with " << key << " = null";
        EXPECT_TRUE(!field.is_number() || std::isfinite(field.get<double>())) << command;
      }
    }
  }
  // The configurations at the edges of the physical range, and the commands without rows.
  for (const std::string& line :
       {std::string("mass_dynamics = 1e-300"), std::string("mass_dynamics = 1e300")}) {
    const std::string config = write_file("edge.toml", config_with("mass_dynamics = 192.0", line));
    for (const std::string& command :
         {"hold -f csv --config '" + config + "'",
          "simulate -f csv --end-time 0.05 --config '" + config + "'"}) {
      const RunResult run = run_tmbs(command);
      if (run.status != 2) {
        for (const std::string& field : split(run.out, ',')) {
          EXPECT_FALSE(is_non_finite_text(field)) << line << ": " << command;
        }
      }
    }
  }
}

// workspace over random poses and limits (each of stroke, speed and force given or not, with
// slices or not): a row marked ok has only finite numbers, and where it has nothing to say (a
// limit not given, the payload's excursions, the volume's level) an empty CSV field and JSON
// null, both in the same cells. Checked against the CSV and JSON of the same run: a nan, an
// inf or a null in an ok row, or a null where CSV has a number, fails.
TEST(OkRowsFinite, WorkspaceOkRowsHaveNoNonFiniteNumber) {
  unsigned state = 2024U;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state >> 8U;
  };
  const auto uniform = [&next](double low, double high) {
    return low + (high - low) * static_cast<double>(next() % 100000U) / 100000.0;
  };
  int ok_rows = 0;
  int empty_cells = 0;
  for (int run = 0; run < 40; ++run) {
    std::string options = fmt_pose(uniform(-0.2, 0.2), uniform(-0.2, 0.2), uniform(-0.2, 0.2),
                                   uniform(-10, 10), uniform(-10, 10), uniform(-10, 10));
    const unsigned limits = 1U + next() % 7U;  // at least one limit
    if ((limits & 1U) != 0U) {
      options += " --stroke " + std::to_string(uniform(120, 150)) + "," +
                 std::to_string(uniform(170, 200));
    }
    if ((limits & 2U) != 0U) {
      options += " --max-speed " + std::to_string(uniform(0.1, 50));
    }
    if ((limits & 4U) != 0U) {
      options += " --force " + std::to_string(uniform(-60000, -100)) + "," +
                 std::to_string(uniform(100, 60000));
    }
    if ((limits & 1U) != 0U && next() % 3U == 0U) {
      options += " --slices --rays 16 --grid 5 --cells 4";
    }
    const RunResult csv = run_tmbs("workspace -f csv" + options);
    const RunResult json = run_tmbs("workspace -f json" + options);
    ASSERT_EQ(csv.status, json.status) << options;
    if (csv.status == 2) {
      EXPECT_FALSE(csv.err.empty()) << options;  // a pose outside the stroke: said so
      continue;
    }
    expect_ok_rows_finite(csv.out, "workspace" + options);
    const Table table = parse_table(csv.out);
    ASSERT_TRUE(nlohmann::json::accept(json.out)) << options;
    const nlohmann::json rows = nlohmann::json::parse(json.out);
    ASSERT_EQ(rows.size(), table.rows.size()) << options;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      if (rows[r].value("status", std::string()) != "ok") {
        continue;
      }
      ++ok_rows;
      ASSERT_EQ(table.rows[r].size(), table.header.size()) << options;
      for (std::size_t c = 0; c < table.header.size(); ++c) {
        const std::string name = table.header[c].substr(0, table.header[c].find(" ["));
        const nlohmann::json& field = rows[r].at(name);
        const bool empty = table.rows[r][c].empty();
        empty_cells += empty ? 1 : 0;
        EXPECT_EQ(field.is_null(), empty) << options << ": " << name << " = " << field;
        EXPECT_TRUE(!field.is_number() || std::isfinite(field.get<double>())) << options;
      }
    }
  }
  // The runs reached ok rows, and rows with something left out by design.
  EXPECT_GT(ok_rows, 100);
  EXPECT_GT(empty_cells, 100);
}

// trajectory over random motions (X and Y offsets from tiny to 1e15 in, angles and Z within
// 0.1, times that rise by random steps) and servo over random steps: trajectory's rows marked ok
// hold only finite numbers; servo's rows (no status column: a run stops instead) hold none at all.
TEST(OkRowsFinite, TrajectoryAndServoRowsHaveNoNonFiniteNumber) {
  unsigned state = 777U;
  int ok_rows = 0;
  const auto next = [&state] {
    state = state * 1664525U + 1013904223U;
    return state >> 8U;
  };
  for (int run = 0; run < 8; ++run) {
    std::string motion = "T,EUx,EUy,EUz,X,Y,Z\n";
    double t = 0.0;
    const int exponent = static_cast<int>(next() % 320U) - 10;  // 1e-10 .. 1e309 (overflow)
    for (int row = 0; row < 40; ++row) {
      t += 0.001 * static_cast<double>(1U + next() % 20U);
      motion += std::to_string(t);
      for (int k = 0; k < 6; ++k) {
        const double unit = static_cast<double>(next() % 2001U) / 1000.0 - 1.0;
        motion += ',';  // (appended piece by piece: GCC 12's false -Wrestrict on "," + ...)
        motion += std::to_string(unit);
        motion += 'e';
        motion += std::to_string(k < 3 || k == 5 ? -1 : exponent / 20);  // Z within 0.1 in
      }
      motion += "\n";
    }
    const std::string path = write_file("motion.csv", motion);
    const RunResult table = run_tmbs("trajectory -f csv --input '" + path + "'");
    EXPECT_NE(table.status, 2) << table.err;
    expect_ok_rows_finite(table.out, "trajectory");
    const Table rows = parse_table(table.out);
    const int status = column(rows, "status");
    for (const auto& row : rows.rows) {
      // No limits given: the computed rows are unchecked (never ok).
      ok_rows += status >= 0 && row[static_cast<std::size_t>(status)] == "unchecked" ? 1 : 0;
    }
    const std::string dof = std::string(1, "XYZ"[next() % 3U]);
    const std::string size = std::to_string(static_cast<double>(next() % 1000U) / 100.0);
    const RunResult servo = run_tmbs("servo -f csv --end-time 0.05 --step " + dof + "," + size);
    EXPECT_NE(servo.status, 2) << servo.err;
    for (const std::string& line : split(servo.out, '\n')) {
      for (const std::string& field : split(line, ',')) {
        EXPECT_FALSE(is_non_finite_text(field)) << "servo --step " << dof << "," << size;
      }
    }
  }
  EXPECT_GT(ok_rows, 40);  // the motions reached ok rows, not only failed ones
}

}  // namespace
