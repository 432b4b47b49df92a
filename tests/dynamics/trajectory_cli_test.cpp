// tmbs trajectory through the executable: the round trip with tmbs simulate, hold at rest, the
// power balance, the limits on exactly the rows that cross them, the summary against the rows,
// the plot and the input errors.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr std::array<const char*, 6> kPose = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

/// Q1..Q6 of a row.
std::array<double, 6> forces(const CsvTable& table, std::size_t row) {
  std::array<double, 6> q{};
  for (int i = 0; i < 6; ++i) {
    q[static_cast<std::size_t>(i)] = table.number(row, fmt::format("Q{}", i + 1));
  }
  return q;
}

/// A sinusoidal motion sampled at the given times: T and the pose, as CSV.
std::string sinusoid_csv(const std::vector<double>& times, double scale = 1.0) {
  std::string csv = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (const double t : times) {
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{}\n", t,
                   scale * 0.05 * std::sin(1.3 * t), scale * 0.04 * std::sin(2.1 * t + 1.0),
                   scale * 0.06 * std::sin(0.9 * t - 0.4), scale * 8.0 * std::sin(1.7 * t + 2.0),
                   scale * 6.0 * std::sin(2.6 * t - 1.2), scale * 10.0 * std::sin(3.1 * t + 0.7));
  }
  return csv;
}

std::vector<double> uniform_times(double end_s, double step_s) {
  std::vector<double> times;
  for (int k = 0; k * step_s <= end_s + 1e-12; ++k) {
    times.push_back(k * step_s);
  }
  return times;
}

TEST(Trajectory, SimulatedRunGivesBackItsForcesFromTheExactColumns) {
  // The report's run and one with other forces and initial rates: simulate integrates Eq 77-84
  // with constant Q; trajectory solves the same Newton-Euler equations for Q at each report.
  const std::vector<std::pair<std::string, std::array<double, 6>>> runs = {
      {"--end-time 2", {16735.55, 16735.55, 16735.55, 16735.55, 16735.55, 14735.55}},
      {"--end-time 1 --forces 15000,17000,16000,15500,16500,15800 --rates "
       "0.05,-0.03,0.08,2,-3,1.5",
       {15000, 17000, 16000, 15500, 16500, 15800}},
  };
  for (const auto& [options, expected] : runs) {
    const RunResult result = run_shell("{tmbs} simulate --format csv --interval 0.01 " + options +
                                       " | {tmbs} trajectory --input - --format csv");
    ASSERT_EQ(result.status, 0) << options << "\n" << result.err;
    const CsvTable table = parse_csv(result.out);
    ASSERT_GT(table.rows.size(), 90U);
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      const std::array<double, 6> q = forces(table, row);
      for (int i = 0; i < 6; ++i) {
        // The shortest round-trip numbers of simulate give the state exactly; the solve with W
        // (cond ~1e2..1e3) loses ~1e-13 relative: 1e-8 relative is the bound asked for.
        EXPECT_NEAR(q[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)],
                    1e-8 * expected[static_cast<std::size_t>(i)])
            << options << " row " << row << " Q" << i + 1;
      }
      EXPECT_EQ(table.text(row, "status"), "unchecked");  // no limits were given
    }
  }
}

/// The largest force error of the report's run from its poses alone, at reports every h, over
/// the interior rows and over the two rows at each end.
std::pair<double, double> force_errors_from_poses(double interval_s) {
  const RunResult result = run_shell(fmt::format(
      "{{tmbs}} simulate --format csv --end-time 0.6 --rtol 1e-13 --atol 1e-13 --interval {} | "
      "{{tmbs}} trajectory --input - --from-poses --format csv",
      interval_s));
  EXPECT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  const std::array<double, 6> expected = {16735.55, 16735.55, 16735.55,
                                          16735.55, 16735.55, 14735.55};
  double interior = 0.0;
  double ends = 0.0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const std::array<double, 6> q = forces(table, row);
    const bool end = row < 2 || row + 2 >= table.rows.size();
    for (std::size_t i = 0; i < 6; ++i) {
      double& largest = end ? ends : interior;
      largest = std::max(largest, std::abs(q[i] - expected[i]));
    }
  }
  return {interior, ends};
}

TEST(Trajectory, ForcesFromPosesAloneConvergeWithTheStatedOrder) {
  // Rates and accelerations from five samples: accelerations O(h^4) at interior rows of
  // uniform samples and O(h^3) at the two rows of each end (README, Trajectory). The forces
  // follow the accelerations (m A and I w' dominate Q's change). The report's run to 0.6 s
  // (before it tips far: past 0.8 s EUx reaches -70 deg and W grows ill-conditioned). The
  // integrator (tolerances 1e-13) leaves ~1e-13 in the poses, ~1e-13 / h^2 ~ 4e-9 in/s^2 in
  // the accelerations: far below these errors (~1e-4 lb and more) at h = 0.01 and 0.005 s,
  // where the observed orders are 3.8 and 2.9; 0.5 is the allowance for the pre-asymptotic
  // rest.
  const auto [interior_coarse, ends_coarse] = force_errors_from_poses(0.01);
  const auto [interior_fine, ends_fine] = force_errors_from_poses(0.005);
  std::cout << "force errors from poses: interior " << interior_coarse << " -> " << interior_fine
            << " lb, ends " << ends_coarse << " -> " << ends_fine << " lb\n";
  EXPECT_NEAR(std::log2(interior_coarse / interior_fine), 4.0, 0.5);
  EXPECT_NEAR(std::log2(ends_coarse / ends_fine), 3.0, 0.5);
}

TEST(Trajectory, AtRestItIsHoldAtAnyPose) {
  std::mt19937_64 generator(20261213);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  std::uniform_real_distribution<double> offset(-20.0, 20.0);
  for (int trial = 0; trial < 5; ++trial) {
    const std::string pose =
        fmt::format("{},{},{},{},{},{}", angle(generator), angle(generator), angle(generator),
                    offset(generator), offset(generator), offset(generator));
    std::string csv = "T,EUx,EUy,EUz,X,Y,Z\n";
    for (const double t : {0.0, 0.1, 0.25, 0.3, 0.5, 0.8}) {  // non-uniform times
      csv += fmt::format("{},{}\n", t, pose);
    }
    const RunResult moved = run_tmbs("trajectory --input - --format csv", csv);
    const RunResult hold = run_tmbs("hold --format csv --pose " + pose);
    ASSERT_EQ(moved.status, 0) << moved.err;
    ASSERT_EQ(hold.status, 0) << hold.err;
    const CsvTable rows = parse_csv(moved.out);
    const CsvTable held = parse_csv(hold.out);
    ASSERT_EQ(rows.rows.size(), 6U);
    for (std::size_t row = 0; row < rows.rows.size(); ++row) {
      for (int i = 1; i <= 6; ++i) {
        const std::string q = fmt::format("Q{}", i);
        // Same samples: R_k^T R_j is the identity to round-off, so the derived rates are
        // eps-sized (1e-16 rad over ~0.1 s times 100 in of moment arm ~ 1e-13 in/s), and the
        // solve is hold's with accelerations of that size: agreement to 1e-9 relative.
        EXPECT_NEAR(rows.number(row, q), held.number(0, q), 1e-9 * std::abs(held.number(0, q)));
        EXPECT_NEAR(rows.number(row, fmt::format("LD{}", i)), 0.0, 1e-12);
        EXPECT_NEAR(rows.number(row, fmt::format("P{}", i)), 0.0, 1e-12 * 3e4);
      }
    }
  }
}

TEST(Trajectory, PowerOfTheActuatorsIsTheRateOfEnergyAlongASimulatedRun) {
  // sum Q_i LD_i = d/dt (1/2 w.I w + 1/2 m V^2 + m g Z) (Eq 78 conserves it: w x Iw does no
  // work). The energy of each report from its rates, differenced over the reports 1 ms apart.
  const std::string run = scratch_dir() + "/energy_run.csv";
  const RunResult result = run_shell(
      "{tmbs} simulate --format csv --end-time 1 --interval 0.001 --rtol 1e-12 --atol 1e-12 "
      "--rates 0.05,-0.03,0.08,2,-3,1.5 > " +
      run + " && {tmbs} trajectory --format csv --input " + run);
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  const CsvTable states = parse_csv(read_file(run));  // the same rows, with WX.. and VX..
  ASSERT_EQ(states.rows.size(), table.rows.size());
  const double m = 192.0;
  const double g = 386.40000000000003;
  const std::array<double, 3> inertia = {59000.0, 59000.0, 118000.0};
  const auto energy = [&](std::size_t row) {
    double e = m * g * states.number(row, "Z");
    for (std::size_t k = 0; k < 3; ++k) {
      const double w = states.number(row, std::string("W") + "XYZ"[k]);
      const double v = states.number(row, std::string("V") + "XYZ"[k]);
      e += 0.5 * inertia[k] * w * w + 0.5 * m * v * v;
    }
    return e;
  };
  for (std::size_t row = 2; row + 2 < table.rows.size(); row += 37) {
    double power = 0.0;
    for (int i = 1; i <= 6; ++i) {
      power += table.number(row, fmt::format("P{}", i));
    }
    const double h = table.number(row + 1, "T") - table.number(row, "T");
    const double rate =
        (energy(row - 2) - 8.0 * energy(row - 1) + 8.0 * energy(row + 1) - energy(row + 2)) /
        (12.0 * h);
    // Fourth-order central differences over 1 ms: h^4 |E^(5)| / 30 with |E^(5)| / |E'| below
    // 1e4 s^-4 in this run: ~1e-9 relative; the integrator (tolerances 1e-12 on states of
    // order 1..100) and the round-off of the energy (eps * 1e7 / h ~ 1e-6 in lb/s) are
    // smaller still. 1e-6 relative would not pass with any term missing from Q.
    EXPECT_NEAR(power, rate, 1e-6 * std::abs(rate) + 1.0) << "row " << row;
  }
}

/// The rows of a run without limits: L, LD, LDD and Q of each actuator.
struct RowValues {
  double t;
  std::array<double, 6> L, LD, LDD, Q;
};

std::vector<RowValues> row_values(const CsvTable& table) {
  std::vector<RowValues> values;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    RowValues v{};
    v.t = table.number(row, "T");
    for (std::size_t i = 0; i < 6; ++i) {
      v.L[i] = table.number(row, fmt::format("L{}", i + 1));
      v.LD[i] = table.number(row, fmt::format("LD{}", i + 1));
      v.LDD[i] = table.number(row, fmt::format("LDD{}", i + 1));
      v.Q[i] = table.number(row, fmt::format("Q{}", i + 1));
    }
    values.push_back(v);
  }
  return values;
}

TEST(Trajectory, EachLimitIsFlaggedOnExactlyTheRowsThatCrossIt) {
  const std::string path = write_file("sinusoid.csv", sinusoid_csv(uniform_times(4.0, 0.01), 2.0));
  const RunResult free = run_tmbs("trajectory --format csv --input " + path);
  ASSERT_EQ(free.status, 0) << free.err;
  const std::vector<RowValues> rows = row_values(parse_csv(free.out));
  // Limits inside the range the motion covers, so that some rows cross each and others not.
  const double min_length = 150.0, max_length = 172.0, max_speed = 25.0, max_accel = 80.0;
  const double min_force = 12000.0, max_force = 22000.0;
  const RunResult limited = run_tmbs(fmt::format(
      "trajectory --format csv --input {} --stroke {},{} --max-speed {} --max-acceleration {} "
      "--force {},{}",
      path, min_length, max_length, max_speed, max_accel, min_force, max_force));
  const CsvTable table = parse_csv(limited.out);
  ASSERT_EQ(table.rows.size(), rows.size());
  std::array<int, 6> seen{};
  bool any = false;
  for (std::size_t row = 0; row < rows.size(); ++row) {
    std::string expected;
    const auto flag = [&](bool violated, const char* quantity, std::size_t i, const char* what) {
      if (violated) {
        expected += fmt::format("{}{}{}{}", expected.empty() ? "" : "; ", quantity, i + 1, what);
      }
    };
    // The order of the status: by limit, then by actuator.
    const RowValues& v = rows[row];
    for (std::size_t i = 0; i < 6; ++i) flag(v.L[i] < min_length, "L", i, "<min_length");
    for (std::size_t i = 0; i < 6; ++i) flag(v.L[i] > max_length, "L", i, ">max_length");
    for (std::size_t i = 0; i < 6; ++i) flag(std::abs(v.LD[i]) > max_speed, "LD", i, ">max_speed");
    for (std::size_t i = 0; i < 6; ++i)
      flag(std::abs(v.LDD[i]) > max_accel, "LDD", i, ">max_acceleration");
    for (std::size_t i = 0; i < 6; ++i) flag(v.Q[i] < min_force, "Q", i, "<min_force");
    for (std::size_t i = 0; i < 6; ++i) flag(v.Q[i] > max_force, "Q", i, ">max_force");
    EXPECT_EQ(table.text(row, "status"), expected.empty() ? "ok" : expected) << "row " << row;
    any = any || !expected.empty();
    for (std::size_t i = 0; i < 6; ++i) {
      seen[0] += v.L[i] < min_length;
      seen[1] += v.L[i] > max_length;
      seen[2] += std::abs(v.LD[i]) > max_speed;
      seen[3] += std::abs(v.LDD[i]) > max_accel;
      seen[4] += v.Q[i] < min_force;
      seen[5] += v.Q[i] > max_force;
    }
  }
  for (const int count : seen) {
    EXPECT_GT(count, 0);  // every limit is crossed somewhere, and not everywhere
    EXPECT_LT(count, static_cast<int>(6 * rows.size()));
  }
  EXPECT_EQ(limited.status, any ? 1 : 0);
  EXPECT_NE(limited.err.find("rows outside the limits"), std::string::npos);
}

TEST(Trajectory, SummaryPeaksAndViolationsMatchTheRows) {
  const std::string path = write_file("summary.csv", sinusoid_csv(uniform_times(3.0, 0.02), 2.0));
  const std::string limits = "--stroke 150,172 --force 12000,22000";
  const RunResult rows_run = run_tmbs("trajectory --format csv --input " + path + " " + limits);
  const RunResult summary_run =
      run_tmbs("trajectory --summary --format csv --input " + path + " " + limits);
  EXPECT_EQ(rows_run.status, 1);
  EXPECT_EQ(summary_run.status, 1);
  const CsvTable rows = parse_csv(rows_run.out);
  const CsvTable summary = parse_csv(summary_run.out);
  ASSERT_EQ(summary.rows.size(), 5U * 6U + 1U);
  for (std::size_t s = 0; s + 1 < summary.rows.size(); ++s) {
    const std::string column = summary.text(s, "quantity") + summary.text(s, "actuator");
    double min = INFINITY, max = -INFINITY, t_min = 0, t_max = 0;
    for (std::size_t row = 0; row < rows.rows.size(); ++row) {
      const double value = rows.number(row, column);
      if (value < min) {
        min = value;
        t_min = rows.number(row, "T");
      }
      if (value > max) {
        max = value;
        t_max = rows.number(row, "T");
      }
    }
    // The same doubles, written and read in shortest round-trip form: exact.
    EXPECT_EQ(summary.number(s, "min"), min) << column;
    EXPECT_EQ(summary.number(s, "max"), max) << column;
    EXPECT_EQ(summary.number(s, "T_min"), t_min) << column;
    EXPECT_EQ(summary.number(s, "T_max"), t_max) << column;
    long long violating = 0;
    double first = std::numeric_limits<double>::quiet_NaN();
    const std::string prefix = column;
    for (std::size_t row = 0; row < rows.rows.size(); ++row) {
      const std::string& status = rows.text(row, "status");
      // "L3<min_length" and not "L3 ..." of LDD3: the quantity and actuator then < or >.
      bool hit = false;
      for (std::size_t at = status.find(prefix); at != std::string::npos;
           at = status.find(prefix, at + 1)) {
        const bool starts = at == 0 || status[at - 1] == ' ';
        const char next = at + prefix.size() < status.size() ? status[at + prefix.size()] : ' ';
        hit = hit || (starts && (next == '<' || next == '>'));
      }
      if (hit) {
        if (violating == 0) {
          first = rows.number(row, "T");
        }
        ++violating;
      }
    }
    EXPECT_EQ(std::stoll(summary.text(s, "violating_rows")), violating) << column;
    if (violating > 0) {
      EXPECT_EQ(summary.number(s, "T_first_violation"), first) << column;
    }
  }
  long long outside = 0;
  for (std::size_t row = 0; row < rows.rows.size(); ++row) {
    outside += rows.text(row, "status") != "ok";
  }
  const std::size_t all = summary.rows.size() - 1;
  EXPECT_EQ(summary.text(all, "quantity"), "all");
  EXPECT_EQ(std::stoll(summary.text(all, "violating_rows")), outside);
  EXPECT_GT(outside, 0);
  // Uniform samples: the share of time within is the share of intervals, each half to each
  // of its rows; between the share of rows within +- 1 / rows.
  const double share = summary.number(all, "share_within");
  const double n = static_cast<double>(rows.rows.size());
  EXPECT_NEAR(share, 1.0 - static_cast<double>(outside) / n, 1.0 / n);
}

TEST(Trajectory, PlotsLengthsRatesForcesAndPower) {
  const std::string path = write_file("plot.csv", sinusoid_csv(uniform_times(2.0, 0.01), 2.0));
  const std::string picture = scratch_dir() + "/trajectory.svg";
  const RunResult result = run_tmbs("trajectory --format csv --input " + path +
                                    " --stroke 150,172 --force 12000,22000 --plot " + picture);
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.err.find("gnuplot was not found"), std::string::npos);
    return;
  }
  EXPECT_EQ(result.status, 1) << result.err;  // rows outside the limits
  const std::string svg = read_file(picture);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const char* title : {"Actuator lengths", "Actuator rates", "Actuator forces",
                            "Actuator power", "beyond the L limit", "max 22000 lb"}) {
    EXPECT_NE(svg.find(title), std::string::npos) << title;
  }
}

TEST(Trajectory, InputErrorsNameTheLineAndExitWithStatusTwo) {
  struct Case {
    std::string csv;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n",
       "line 4: the time T = 0.1 s is not after the previous row's"},
      {"T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n",
       "2 rows: rates and accelerations "
       "need 3 or more"},
      {"T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,-200\n0.2,0,0,0,0,0,0\n",
       "line 3: the pose puts the platform origin at or below the base plane"},
      {"T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,nan,0,0,0,0\n", "line 3, column EUy"},
      {"T,EUx,EUy,EUz,X,Y\n0,0,0,0,0,0\n", "no column Z"},
      {"T,EUx,EUy,EUz,X,Y,Z,WX,WY\n0,0,0,0,0,0,0,0,0\n", "only some of the columns WX, WY, WZ"},
  };
  for (const Case& c : cases) {
    const RunResult result = run_tmbs("trajectory --format csv --input -", c.csv);
    EXPECT_EQ(result.status, 2) << c.csv;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
  }
  EXPECT_EQ(run_tmbs("trajectory --input - --stroke 190,130", "").status, 2);
  EXPECT_EQ(run_tmbs("trajectory --input - --max-speed -1", "").status, 2);
  EXPECT_EQ(run_tmbs("trajectory --input - --smooth 1", "").status, 2);
}

TEST(Trajectory, RowsBeforeAnInputErrorAreWritten) {
  const RunResult result = run_tmbs(
      "trajectory --format csv --input -",
      "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,1\n0.2,0,0,0,0,0,2\n0.3,0,0,0,0,0,3\n"
      "0.3,0,0,0,0,0,4\n");
  EXPECT_EQ(result.status, 2);
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 4U);
  EXPECT_NE(result.err.find("4 rows written before it"), std::string::npos) << result.err;
  // The rows written are those of the input: heave k in at t = 0.1 k s, with its lengths.
  const Geometry geometry = tmbs_geometry();
  const double times[4] = {0.0, 0.1, 0.2, 0.3};
  for (std::size_t row = 0; row < 4; ++row) {
    const double k = static_cast<double>(row);
    EXPECT_EQ(table.number(row, "T"), times[row]);
    EXPECT_EQ(table.number(row, "Z"), k);
    const Vector6d length = actuator_lengths(geometry, Pose::from_vector(Vector6d::Unit(5) * k));
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(table.number(row, fmt::format("L{}", i + 1)), length(i), 1e-12 * length(i));
    }
  }
}

TEST(Trajectory, ConfigurationLimitsApplyAndOptionsWin) {
  const std::string config = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml") +
                             "\n[limits]\nmax_force = 16000.0\n";
  const std::string config_path = write_file("limits.toml", config);
  const std::string csv = sinusoid_csv(uniform_times(1.0, 0.05), 0.0);  // at rest, neutral
  // At rest at neutral every actuator holds 15735.37 lb: within 16000, over 15000. By the
  // symmetry each carries a sixth of the weight m g along its axis, whose vertical part is
  // HGT / L: Q = m g L / (6 HGT), with m = 192, g = 386.4 and HGT = 125.73 of data/tmbs.toml.
  const auto expect_within = [](const RunResult& run) {
    EXPECT_EQ(run.status, 0) << run.err;
    const CsvTable table = parse_csv(run.out);
    ASSERT_EQ(table.rows.size(), 21U);
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      EXPECT_EQ(table.text(row, "status"), "ok") << "row " << row;
      for (int i = 1; i <= 6; ++i) {
        const double length = table.number(row, fmt::format("L{}", i));
        EXPECT_NEAR(table.number(row, fmt::format("Q{}", i)),
                    192.0 * 386.4 * length / (6.0 * 125.73), 1e-6)
            << "row " << row;
      }
    }
  };
  expect_within(run_tmbs("trajectory --format csv --input - --config " + config_path, csv));
  const std::string tight =
      write_file("tight.toml", read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml") +
                                   "\n[limits]\nmax_force = 15000.0\n");
  const RunResult flagged = run_tmbs("trajectory --format csv --input - --config " + tight, csv);
  EXPECT_EQ(flagged.status, 1);
  EXPECT_NE(flagged.out.find("Q1>max_force; Q2>max_force"), std::string::npos);
  expect_within(
      run_tmbs("trajectory --format csv --input - --force 0,16000 --config " + tight, csv));
}

}  // namespace
}  // namespace tmbs::cli::testing
